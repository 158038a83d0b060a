// The mu(I) rheology (paper Eqs. 38-41).
//
// Jop et al. (2006), Eq. 40:   mu(I) = mu_s + (mu_2 - mu_s) / (I_0 / I + 1)
// Inertial number, Eq. 39/41:  I = d gammaDot / sqrt(p / rho_p)
//   with d the mean diameter M_1/M_0 (Eq. 42) and rho_p the grain density.
// Effective dynamic viscosity, Eq. 38: eta = mu(I) p / gammaDot.
//
// Barker & Gray (2017) partially regularised law (option): below a
// threshold I_N the Jop law is replaced by mu = sqrt(alpha / ln(A / I)),
// with A chosen for continuity of mu at I_N, which keeps the law well-posed
// for I -> 0 (and mu(0) = 0: flow arrest is handled by the pressure).
// Constants (Barker, T. & Gray, J.M.N.T. 2017, "Partial regularisation of
// the incompressible mu(I)-rheology for granular flow", J. Fluid Mech. 828,
// 5-32, Sec. 6, Eqs. 6.3-6.4):
//   alpha = 1.9 (< 2, so that the low-I branch is well-posed: there
//                n = I mu'/mu = mu^2 / (2 alpha) and the criterion below
//                becomes 0.95 n^2 + 0.2 n - 0.2 < 0, true for n < 0.366,
//                i.e. for every mu < 1.18),
//   I_N   = the lower root of the well-posedness criterion of the Jop law
//           (the smallest I at which Eq. 40 becomes well-posed),
//   A     = I_N exp(alpha / mu_Jop(I_N)^2)   (continuity of mu at I_N).
// Above I_N the Jop law is kept unchanged, so the law stays ill-posed at
// high I (hence "partial"). mu is continuous at I_N, mu' is not.
//
// Well-posedness (Barker et al. 2015, 2D): with n = I mu'(I) / mu(I) the
// incompressible law is well-posed where
//     4 n^2 - 4 n + mu^2 (1 - n/2)^2 < 0 .
#ifndef SEG_MUI_HPP
#define SEG_MUI_HPP

#include <utility>

namespace seg
{

struct MuIParameters
{
    double muS;   // static friction coefficient mu_s [-]
    double mu2;   // limiting friction coefficient mu_2 [-]
    double I0;    // I_0 [-]
};

// alpha of the Barker & Gray (2017) partially regularised law.
constexpr double barkerGray2017Alpha = 1.9;

enum class FrictionLaw
{
    jop2006,                     // Eq. 40
    barkerGray2017Partial        // partially regularised (Barker & Gray 2017)
};

class MuILaw
{
public:
    // Validates 0 < mu_s < mu_2, I_0 > 0 (all finite); throws InputError
    // naming the coefficient otherwise (also, for barkerGray2017Partial,
    // when the Jop law of these coefficients is nowhere well-posed, so that
    // I_N does not exist).
    explicit MuILaw(const MuIParameters& p, FrictionLaw law = FrictionLaw::jop2006);

    const MuIParameters& parameters() const { return p_; }
    FrictionLaw law() const { return law_; }

    // I >= 0 (I = +inf gives mu_2); throws InputError for I < 0 or NaN.
    double mu(double I) const;
    // Analytic derivative (one-sided at I_N, from above; +inf at I = 0 for
    // the partially regularised law).
    double dmudI(double I) const;

    // I with mu(I) = mu for this law; throws InputError unless
    // mu_s < mu < mu_2 (Jop law) or 0 < mu < mu_2 (partially regularised).
    double inverse(double mu) const;

    // Range of friction coefficients inverse() accepts (open interval):
    // (mu_s, mu_2) for the Jop law, (0, mu_2) for the partial law.
    std::pair<double, double> flowingRange() const;

    // Partially regularised law: its threshold I_N and constant A (0 for
    // the Jop law).
    double regularisationThreshold() const { return IN_; }
    double regularisationA() const { return A_; }

    // Barker et al. 2015 2D criterion at I (> 0).
    bool wellPosed(double I) const;

    // The interval (I_low, I_high) in which the law is well-posed
    // (scan of 1e-12 <= I <= 1e8, then bisection on the criterion to a
    // relative 1e-12). For the paper's values about (8e-4, 2.0). Returns
    // (0, 0) if nowhere well-posed; I_low = 0 when the law is well-posed
    // down to I -> 0 (the partially regularised law).
    std::pair<double, double> wellPosedRange() const;

private:
    MuIParameters p_;
    FrictionLaw law_;
    double IN_;     // threshold of the partially regularised law
    double alpha_;  // its constants
    double A_;
};

// I = d gammaDot / sqrt(p / rho_p); p > 0, rho_p > 0, d >= 0, gammaDot >= 0
// (all finite), else InputError.
double inertialNumber(double d, double gammaDot, double p, double rhoP);

// The diameter of mu(I) at a cell or face from a mean-diameter field's
// value: the value where it is > 0, the constant d where it is <= 0 (no
// grains there: M0 = 0, the air). A non-finite value (NaN, inf) is an
// InputError naming it: a diverged population balance must not pass for
// the constant d.
double localMeanDiameter(double fieldValue, double d);

// Regularisation of eta = mu(I) p / gammaDot where gammaDot -> 0 (plug,
// rest) and p -> 0 (free surface):
//   gammaDot_r = sqrt(gammaDot^2 + gammaDotMin^2),  p_r = max(p, pMin),
//   eta = min(mu(I(d, gammaDot_r, p_r)) p_r / gammaDot_r, etaMax).
struct ViscosityRegularisation
{
    double gammaDotMin;   // [1/s]   > 0
    double pMin;          // [Pa]    > 0
    double etaMax;        // [Pa s]  > 0
};

// Dynamic viscosity [Pa s] for mean diameter d [m], shear rate [1/s],
// granular pressure p [Pa] and grain density rho_p [kg/m^3]. Throws
// InputError unless the three regularisation constants are > 0, d >= 0 and
// rho_p > 0. Limits: gammaDot -> 0 gives mu(I(d, gammaDotMin, p_r)) p_r / gammaDotMin;
// p <= pMin uses pMin; never above etaMax.
double effectiveViscosity(const MuILaw& law, double d, double gammaDot, double p,
                          double rhoP, const ViscosityRegularisation& reg);

} // namespace seg

#endif
