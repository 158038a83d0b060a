// Where the shear rate of a reduced1d run comes from when it changes in
// time (--flow startup, --kinematics FILE); the steady Bagnold flow needs no
// state and is evaluated by ChuteModel directly.
#ifndef R1D_FLOW_FIELD_HPP
#define R1D_FLOW_FIELD_HPP

#include <memory>

#include "r1d/grid.hpp"
#include "r1d/model.hpp"
#include "r1d/population.hpp"

namespace r1d
{

class FlowField
{
public:
    virtual ~FlowField() {}
    // Move the flow to time t (>= time()); the population gives the mean
    // diameters the mu(I) law of the startup flow uses.
    virtual void advanceTo(double t, const Population& s) = 0;
    virtual double time() const = 0;
    virtual double shearRate(double z) const = 0;   // [1/s], >= 0
    virtual double velocity(double z) const = 0;    // [m/s]

    // The flow of the model's FlowModel; null for the steady Bagnold flow.
    static std::unique_ptr<FlowField> New(const ChuteModel& model, const Grid& grid);
};

} // namespace r1d

#endif
