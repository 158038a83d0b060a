// Segregation-velocity closures: the size dependence of the percolation
// velocity of grains of size xi_a in a mixture of sizes xi_b with volume
// fractions phi_b (M_k = sum_b phi_b xi_b^k, M0 = sum_b phi_b).
//
// Every closure has the pair form
//     v_a = gammaDot (g cos(theta) / c) s(M) sum_b phi_b k(xi_a, xi_b)
// with an antisymmetric pair kernel k(xi_a, xi_b) = -k(xi_b, xi_a) and a
// mixture scale s = 1 / M_q (q = scaleMomentOrder()). The net flux
// sum_a phi_a v_a = s sum_a sum_b phi_a phi_b k(xi_a, xi_b) is therefore
// zero for any weights (also when M0 != 1), and a finite-volume scheme that
// exchanges volume pair by pair, G_ab = kappa s_f k(xi_a, xi_b) phi_a phi_b,
// conserves every class exactly. The size excess returned by sizeExcess()
// is v_a / (gammaDot g cos(theta) / c):
//
//   marks2012  k = xi_a - xi_b,          s = 1/M1:  xi_a/dbar - 1,
//              dbar = M1/M0 (Marks et al. 2012; the paper's Eqs. 7-10)
//   harmonic   k = 1/xi_b - 1/xi_a,      s = 1/M_-1: 1 - dbar_h/xi_a,
//              dbar_h = M0/M_-1 (the harmonic mean of Marks' polydisperse code)
//   logRatio   k = ln xi_a - ln xi_b,        s = 1/M0:  ln(xi_a/dbar_g),
//              ln dbar_g = sum_b phi_b ln xi_b / M0 (Schlick et al. 2016)
//
// Sizes may be in any unit (the excess is dimensionless), as long as one
// unit is used throughout.
//
// References:
//   Marks, B., Rognon, P., Einav, I. (2012). Grainsize dynamics of
//   polydisperse granular segregation down inclined planes. J. Fluid Mech.
//   690, 499-511.
//   Schlick, C.P., Isner, A.B., Freireich, B.J., Fan, Y., Umbanhowar, P.B.,
//   Ottino, J.M., Lueptow, R.M. (2016). A continuum approach for predicting
//   segregation in flowing polydisperse granular materials. J. Fluid Mech.
//   797, 95-109.
//   Volpato et al. CFD-PBE coupled model for size-driven segregation in
//   polydisperse granular flows (the project's specification; its text
//   gives no journal or year).
#ifndef SEG_SEGREGATION_VELOCITY_HPP
#define SEG_SEGREGATION_VELOCITY_HPP

#include <memory>
#include <string>
#include <vector>

namespace seg
{

class SegregationVelocityModel
{
public:
    virtual ~SegregationVelocityModel() {}

    // The closure's name as selected by users (e.g. "marks2012").
    virtual std::string name() const = 0;

    // Antisymmetric pair kernel k(xi_a, xi_b); sizes > 0.
    virtual double pairKernel(double xiA, double xiB) const = 0;

    // q of the mixture scale s = 1 / M_q: 1, -1 or 0.
    virtual int scaleMomentOrder() const = 0;

    // M_q = sum_b phi_b xi_b^q of the n sizes xi with weights phi.
    double scaleMoment(const double* xi, const double* phi, int n) const;

    // v_a / (gammaDot g cos(theta) / c) = s sum_b phi_b k(xi_a, xi_b) for
    // size xiA in the mixture (xi, phi); 0 where the mixture is empty.
    double sizeExcess(double xiA, const double* xi, const double* phi, int n) const;

    // Run-time selection by name; throws InputError naming the valid types.
    static std::unique_ptr<SegregationVelocityModel> New(const std::string& name);
    static std::vector<std::string> typeNames();
};

class Marks2012SegregationVelocity : public SegregationVelocityModel
{
public:
    std::string name() const { return "marks2012"; }
    double pairKernel(double xiA, double xiB) const { return xiA - xiB; }
    int scaleMomentOrder() const { return 1; }
};

class HarmonicSegregationVelocity : public SegregationVelocityModel
{
public:
    std::string name() const { return "harmonic"; }
    double pairKernel(double xiA, double xiB) const { return 1.0/xiB - 1.0/xiA; }
    int scaleMomentOrder() const { return -1; }
};

class LogRatioSegregationVelocity : public SegregationVelocityModel
{
public:
    std::string name() const { return "logRatio"; }
    double pairKernel(double xiA, double xiB) const;
    int scaleMomentOrder() const { return 0; }
};

} // namespace seg

#endif
