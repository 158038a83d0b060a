// Inter-particle drag coefficient c [s^-2] of the segregation velocity
// v_a = gammaDot (g cos(theta) / c) (size excess) (paper Eqs. 7-8):
//
//   constant   c = c0                                   (the paper's)
//   power      c = c0 (p / p0)^betaP (I / Ir)^betaI
//
// with p the lithostatic granular pressure [Pa] and I the inertial number.
// betaP > 0 slows segregation under overburden (the direction measured by
// Fry et al. 2018); betaI changes the segregation per unit strain with I.
// betaP = betaI = 0 gives back `constant`. The pressure and inertial number
// are bounded below by pMin and IMin (numerical knobs) so that c stays
// finite and positive at a free surface (p -> 0) and in a bed at rest.
//
// References:
//   Fry, A.M., Umbanhowar, P.B., Ottino, J.M., Lueptow, R.M. (2018). Effect
//   of pressure on segregation in granular shear flows. Phys. Rev. E 97,
//   062906.
//   Volpato et al. CFD-PBE coupled model for size-driven segregation in
//   polydisperse granular flows (the project's specification).
#ifndef SEG_DRAG_COEFFICIENT_HPP
#define SEG_DRAG_COEFFICIENT_HPP

#include <memory>
#include <string>
#include <vector>

namespace seg
{

struct PowerDragParameters
{
    double c0;              // reference drag [s^-2], > 0
    double p0;              // reference pressure [Pa], > 0
    double betaP;           // pressure exponent [-]
    double Ir;              // reference inertial number [-], > 0
    double betaI;           // inertial-number exponent [-]
    double pMin;            // lower bound of p [Pa], > 0
    double IMin;            // lower bound of I [-], > 0

    PowerDragParameters(double c0_, double p0_, double betaP_, double Ir_,
                        double betaI_, double pMin_ = 1.0, double IMin_ = 1e-4)
        : c0(c0_), p0(p0_), betaP(betaP_), Ir(Ir_), betaI(betaI_),
          pMin(pMin_), IMin(IMin_) {}
};

class DragCoefficientModel
{
public:
    virtual ~DragCoefficientModel() {}
    virtual std::string name() const = 0;

    // c [s^-2] at granular pressure p [Pa] and inertial number I [-].
    virtual double operator()(double p, double I) const = 0;

    // True when c depends on neither p nor I (lets callers skip p and I).
    virtual bool isUniform() const = 0;

    static std::vector<std::string> typeNames();
};

class ConstantDragCoefficient : public DragCoefficientModel
{
public:
    // Throws InputError unless c0 is finite and > 0.
    explicit ConstantDragCoefficient(double c0);
    std::string name() const { return "constant"; }
    double operator()(double, double) const { return c0_; }
    bool isUniform() const { return true; }
    double c0() const { return c0_; }

private:
    double c0_;
};

class PowerDragCoefficient : public DragCoefficientModel
{
public:
    // Throws InputError naming the first invalid parameter.
    explicit PowerDragCoefficient(const PowerDragParameters& p);
    std::string name() const { return "power"; }
    double operator()(double p, double I) const;
    bool isUniform() const { return p_.betaP == 0.0 && p_.betaI == 0.0; }
    const PowerDragParameters& parameters() const { return p_; }

private:
    PowerDragParameters p_;
};

} // namespace seg

#endif
