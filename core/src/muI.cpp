// mu(I) rheology: Jop et al. (2006) friction law (paper Eq. 40), the
// Barker & Gray (2017) partially regularised law, the Barker et al. (2015)
// well-posedness criterion, the inertial number (Eqs. 39, 41) and the
// regularised effective viscosity (Eq. 38).
//
// Partially regularised law (Barker, T. & Gray, J.M.N.T. 2017, J. Fluid
// Mech. 828, 5-32, Eqs. 6.3-6.4):
//   mu(I) = sqrt(alpha / ln(A / I))       for I <  I_N
//   mu(I) = mu_Jop(I)                     for I >= I_N
//   alpha = 1.9, I_N = lower root of the Barker et al. (2015) criterion of
//   the Jop law, A = I_N exp(alpha / mu_Jop(I_N)^2) (mu continuous at I_N).
// On the low branch n = I mu'/mu = 1 / (2 ln(A/I)) = mu^2 / (2 alpha), and the
// criterion reduces to 0.95 n^2 + 0.2 n - 0.2 < 0: well-posed for mu < 1.18.
#include "seg/muI.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "seg/errors.hpp"
#include "seg/numberText.hpp"

namespace seg
{

namespace
{

double jopMu(const MuIParameters& p, double I)
{
    if (I == 0.0)
    {
        return p.muS;
    }
    // (mu_2 - mu_s) / (I_0 / I + 1): I = inf gives mu_2 without inf/inf.
    return p.muS + (p.mu2 - p.muS) / (p.I0 / I + 1.0);
}

double jopDmudI(const MuIParameters& p, double I)
{
    if (std::isinf(I))
    {
        return 0.0;
    }
    const double s = p.I0 + I;
    return (p.mu2 - p.muS) * p.I0 / (s * s);
}

// Barker et al. (2015): C = 4 n^2 - 4 n + mu^2 (1 - n/2)^2, well-posed iff C < 0.
double criterion(double mu, double dmudI, double I)
{
    const double n = I * dmudI / mu;
    const double h = 1.0 - 0.5 * n;
    return 4.0 * n * n - 4.0 * n + mu * mu * h * h;
}

template<class Crit>
double bisectLog(const Crit& wellPosedAt, double goodI, double badI)
{
    // Invariant: wellPosedAt(goodI), !wellPosedAt(badI); geometric midpoints.
    for (int it = 0; it < 200 && std::fabs(goodI - badI) > 1e-13 * goodI; ++it)
    {
        const double mid = std::sqrt(goodI * badI);
        if (wellPosedAt(mid))
        {
            goodI = mid;
        }
        else
        {
            badI = mid;
        }
    }
    return goodI;
}

// Interval in which wellPosedAt(I) holds, scanned on 1e-12 <= I <= 1e8.
template<class Crit>
std::pair<double, double> wellPosedInterval(const Crit& wellPosedAt)
{
    const double logLow = -12.0;
    const double logHigh = 8.0;
    const int points = 801;   // 0.025 decades: wider than any gap seen in practice
    int first = -1;
    int last = -1;
    for (int i = 0; i < points; ++i)
    {
        const double I = std::pow(10.0, logLow + (logHigh - logLow) * i / (points - 1));
        if (wellPosedAt(I))
        {
            if (first < 0)
            {
                first = i;
            }
            last = i;
        }
    }
    if (first < 0)
    {
        return std::make_pair(0.0, 0.0);
    }
    const auto gridI = [&](int i)
    { return std::pow(10.0, logLow + (logHigh - logLow) * i / (points - 1)); };
    const double low = first == 0 ? 0.0 : bisectLog(wellPosedAt, gridI(first), gridI(first - 1));
    const double high = last == points - 1 ? std::numeric_limits<double>::infinity()
                                           : bisectLog(wellPosedAt, gridI(last), gridI(last + 1));
    return std::make_pair(low, high);
}

void requireFinite(double v, const char* name)
{
    if (!std::isfinite(v))
    {
        throw InputError(std::string("mu(I) law: ") + name + " = " + numberText(v)
                         + " is not finite");
    }
}

} // namespace

MuILaw::MuILaw(const MuIParameters& p, FrictionLaw law)
:
    p_(p),
    law_(law),
    IN_(0.0),
    alpha_(0.0),
    A_(0.0)
{
    requireFinite(p.muS, "mu_s");
    requireFinite(p.mu2, "mu_2");
    requireFinite(p.I0, "I_0");
    if (!(p.muS > 0.0))
    {
        throw InputError("mu(I) law: mu_s = " + numberText(p.muS) + " (expected mu_s > 0)");
    }
    if (!(p.mu2 > p.muS))
    {
        throw InputError("mu(I) law: mu_2 = " + numberText(p.mu2) + " with mu_s = "
                         + numberText(p.muS) + " (expected mu_2 > mu_s)");
    }
    if (!(p.I0 > 0.0))
    {
        throw InputError("mu(I) law: I_0 = " + numberText(p.I0) + " (expected I_0 > 0)");
    }
    if (law == FrictionLaw::barkerGray2017Partial)
    {
        const MuIParameters q = p_;
        const std::pair<double, double> jopRange = wellPosedInterval(
            [&q](double I) { return criterion(jopMu(q, I), jopDmudI(q, I), I) < 0.0; });
        if (!(jopRange.first > 0.0))
        {
            throw InputError("mu(I) law barkerGray2017Partial: the Jop law with mu_s = "
                             + numberText(p.muS) + ", mu_2 = " + numberText(p.mu2) + ", I_0 = "
                             + numberText(p.I0)
                             + " is nowhere well-posed (expected a threshold I_N to exist)");
        }
        IN_ = jopRange.first;
        alpha_ = barkerGray2017Alpha;
        const double muN = jopMu(p_, IN_);
        A_ = IN_ * std::exp(alpha_ / (muN * muN));
    }
}

double MuILaw::mu(double I) const
{
    if (!(I >= 0.0))
    {
        throw InputError("mu(I): inertial number " + numberText(I) + " (expected I >= 0)");
    }
    if (law_ == FrictionLaw::barkerGray2017Partial && I < IN_)
    {
        if (I == 0.0)
        {
            return 0.0;
        }
        return std::sqrt(alpha_ / std::log(A_ / I));
    }
    return jopMu(p_, I);
}

double MuILaw::dmudI(double I) const
{
    if (!(I >= 0.0))
    {
        throw InputError("dmu/dI: inertial number " + numberText(I) + " (expected I >= 0)");
    }
    if (law_ == FrictionLaw::barkerGray2017Partial && I < IN_)
    {
        if (I == 0.0)
        {
            return std::numeric_limits<double>::infinity();
        }
        const double L = std::log(A_ / I);
        // mu^2 = alpha / L  =>  mu' = mu / (2 I L)
        return std::sqrt(alpha_ / L) / (2.0 * I * L);
    }
    return jopDmudI(p_, I);
}

std::pair<double, double> MuILaw::flowingRange() const
{
    if (law_ == FrictionLaw::barkerGray2017Partial)
    {
        return std::make_pair(0.0, p_.mu2);
    }
    return std::make_pair(p_.muS, p_.mu2);
}

double MuILaw::inverse(double mu) const
{
    const std::pair<double, double> range = flowingRange();
    if (!(mu > range.first && mu < range.second))
    {
        throw InputError("mu(I) inverse: mu = " + numberText(mu) + " (expected "
                         + numberText(range.first) + " < mu < " + numberText(range.second)
                         + " for a finite positive I)");
    }
    if (law_ == FrictionLaw::barkerGray2017Partial && mu < jopMu(p_, IN_))
    {
        return A_ * std::exp(-alpha_ / (mu * mu));
    }
    return p_.I0 * (mu - p_.muS) / (p_.mu2 - mu);
}

bool MuILaw::wellPosed(double I) const
{
    if (!(I > 0.0))
    {
        throw InputError("mu(I) well-posedness: inertial number " + numberText(I)
                         + " (expected I > 0)");
    }
    if (std::isinf(I))
    {
        return false;   // n -> 0, criterion -> mu_2^2 > 0
    }
    return criterion(mu(I), dmudI(I), I) < 0.0;
}

std::pair<double, double> MuILaw::wellPosedRange() const
{
    return wellPosedInterval([this](double I) { return wellPosed(I); });
}

double inertialNumber(double d, double gammaDot, double p, double rhoP)
{
    if (!(p > 0.0) || !std::isfinite(p))
    {
        throw InputError("inertial number: pressure " + numberText(p) + " Pa (expected p > 0)");
    }
    if (!(rhoP > 0.0) || !std::isfinite(rhoP))
    {
        throw InputError("inertial number: grain density " + numberText(rhoP)
                         + " kg/m^3 (expected rho_p > 0)");
    }
    if (!(d >= 0.0) || !std::isfinite(d))
    {
        throw InputError("inertial number: diameter " + numberText(d) + " m (expected d >= 0)");
    }
    if (!(gammaDot >= 0.0) || !std::isfinite(gammaDot))
    {
        throw InputError("inertial number: shear rate " + numberText(gammaDot)
                         + " 1/s (expected gammaDot >= 0)");
    }
    return d * gammaDot / std::sqrt(p / rhoP);
}

double localMeanDiameter(double fieldValue, double d)
{
    if (!std::isfinite(fieldValue))
    {
        throw InputError("mean diameter field value " + numberText(fieldValue)
                         + " m (expected a finite value; <= 0 where there are no grains)");
    }
    return fieldValue > 0.0 ? fieldValue : d;
}

double effectiveViscosity(const MuILaw& law, double d, double gammaDot, double p,
                          double rhoP, const ViscosityRegularisation& reg)
{
    if (!(reg.gammaDotMin > 0.0) || !std::isfinite(reg.gammaDotMin))
    {
        throw InputError("effective viscosity: gammaDotMin = " + numberText(reg.gammaDotMin)
                         + " (expected > 0)");
    }
    if (!(reg.pMin > 0.0) || !std::isfinite(reg.pMin))
    {
        throw InputError("effective viscosity: pMin = " + numberText(reg.pMin)
                         + " (expected > 0)");
    }
    if (!(reg.etaMax > 0.0) || std::isnan(reg.etaMax))
    {
        throw InputError("effective viscosity: etaMax = " + numberText(reg.etaMax)
                         + " (expected > 0)");
    }
    if (!std::isfinite(gammaDot) || std::isnan(p))
    {
        throw InputError("effective viscosity: shear rate " + numberText(gammaDot)
                         + " or pressure " + numberText(p) + " is not a number");
    }
    const double gammaDotR = std::sqrt(gammaDot * gammaDot + reg.gammaDotMin * reg.gammaDotMin);
    const double pR = p > reg.pMin ? p : reg.pMin;
    const double I = inertialNumber(d, gammaDotR, pR, rhoP);
    const double eta = law.mu(I) * pR / gammaDotR;
    return eta < reg.etaMax ? eta : reg.etaMax;
}

} // namespace seg
