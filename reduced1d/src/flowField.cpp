#include "r1d/flowField.hpp"

#include <algorithm>

#include "r1d/kinematics.hpp"
#include "r1d/startupFlow.hpp"

namespace r1d
{

namespace
{

class StartupFlowField : public FlowField
{
public:
    StartupFlowField(const ChuteModel& model, const Grid& grid)
        : model_(model), rheology_(model.law(), model.parameters().chute.rhoP),
          flow_(model.parameters().chute, rheology_, grid.cells()), d_(grid.cells())
    {
    }

    void advanceTo(double t, const Population& s)
    {
        if (!(t > flow_.time()))
        {
            return;
        }
        for (int i = 0; i < s.cells; ++i)
        {
            d_[i] = 1e-3 * model_.inertialDiameter(s.moment(i, 1) / s.moment(i, 0));
        }
        flow_.advance(t - flow_.time(), d_);
    }
    double time() const { return flow_.time(); }
    double shearRate(double z) const { return flow_.shearRate(z); }
    double velocity(double z) const { return flow_.velocityAt(z); }

private:
    const ChuteModel& model_;
    MuIRheology rheology_;
    StartupFlow flow_;
    std::vector<double> d_;
};

class MeasuredFlowField : public FlowField
{
public:
    explicit MeasuredFlowField(std::shared_ptr<const Kinematics> k) : k_(k), t_(0.0) {}
    void advanceTo(double t, const Population&) { t_ = std::max(t_, t); }
    double time() const { return t_; }
    double shearRate(double z) const { return k_->shearRate(z, t_); }
    double velocity(double z) const { return k_->velocity(z, t_); }

private:
    std::shared_ptr<const Kinematics> k_;
    double t_;
};

} // namespace

std::unique_ptr<FlowField> FlowField::New(const ChuteModel& model, const Grid& grid)
{
    std::unique_ptr<FlowField> f;
    switch (model.parameters().flow)
    {
    case FlowModel::bagnold:
        break;
    case FlowModel::startup:
        f.reset(new StartupFlowField(model, grid));
        break;
    case FlowModel::kinematics:
        f.reset(new MeasuredFlowField(model.parameters().kinematics));
        break;
    }
    return f;
}

} // namespace r1d
