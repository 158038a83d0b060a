// mu(I) rheology: limits, inverse, derivative, partial regularisation,
// well-posedness ranges (Barker et al. 2015), inertial number, viscosity.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <limits>
#include <vector>

#include "seg/errors.hpp"
#include "seg/muI.hpp"
#include "testSupport.hpp"

using seg::FrictionLaw;
using seg::MuILaw;
using seg::MuIParameters;

namespace
{

const MuIParameters paperValues = {0.176, 0.643, 0.279};
const MuIParameters glassBeads = {0.382, 0.643, 0.279};

std::vector<double> logGrid(double from, double to, int points)
{
    std::vector<double> I(static_cast<std::size_t>(points));
    for (int i = 0; i < points; ++i)
    {
        I[static_cast<std::size_t>(i)] =
            from * std::pow(to / from, static_cast<double>(i) / (points - 1));
    }
    return I;
}

// Barker et al. 2015 criterion from a central finite difference of mu: an
// independent evaluation of n = I mu'/mu.
double criterionByDifferences(const MuILaw& law, double I)
{
    const double h = 1e-6 * I;
    const double dmu = (law.mu(I + h) - law.mu(I - h)) / (2.0 * h);
    const double mu = law.mu(I);
    const double n = I * dmu / mu;
    return 4.0 * n * n - 4.0 * n + mu * mu * (1.0 - 0.5 * n) * (1.0 - 0.5 * n);
}

} // namespace

TEST_CASE("Jop law limits: mu_s at I = 0, mu_2 as I -> infinity", "[muI]")
{
    const MuILaw law(paperValues);
    CHECK(law.mu(0.0) == 0.176);
    CHECK(law.mu(1e-12) == Approx(0.176).epsilon(1e-11));
    CHECK(law.mu(1e12) == Approx(0.643).epsilon(1e-11));
    CHECK(law.mu(std::numeric_limits<double>::infinity()) == 0.643);
    // At I = I_0 the law is half-way: (mu_s + mu_2) / 2.
    CHECK(law.mu(0.279) == Approx(0.5 * (0.176 + 0.643)).epsilon(1e-15));
}

TEST_CASE("inverse(mu(I)) = I for both laws", "[muI]")
{
    const MuILaw jop(paperValues);
    const MuILaw partial(paperValues, FrictionLaw::barkerGray2017Partial);
    for (double I : logGrid(1e-6, 1e3, 61))
    {
        INFO("I = " << I);
        // Closed-form inverses: only round-off, amplified by 1/(mu_2 - mu)
        // near mu_2 (I = 1e3: factor ~ 4e3), hence 1e-11.
        CHECK(jop.inverse(jop.mu(I)) == Approx(I).epsilon(1e-11));
        CHECK(partial.inverse(partial.mu(I)) == Approx(I).epsilon(1e-11));
    }
}

TEST_CASE("Analytic dmu/dI equals a central finite difference", "[muI]")
{
    const MuILaw jop(paperValues);
    const MuILaw partial(paperValues, FrictionLaw::barkerGray2017Partial);
    const double IN = partial.regularisationThreshold();
    // Step h = 1e-4 I: truncation error ~ (h / I)^2 = 1e-8 relative;
    // round-off eps mu / (h mu') stays below 3e-9 for the Jop law when
    // I >= 1e-4 (mu' -> 1.67 as I -> 0 while mu -> 0.176) and below 1e-9
    // for the regularised branch (mu' ~ mu / (2 I ln(A/I))).
    for (double I : logGrid(1e-4, 1e2, 31))
    {
        INFO("I = " << I);
        const double h = 1e-4 * I;
        const double fd = (jop.mu(I + h) - jop.mu(I - h)) / (2.0 * h);
        CHECK(jop.dmudI(I) == Approx(fd).epsilon(1e-6));
    }
    for (double I : logGrid(1e-9, 1e2, 56))
    {
        if (std::fabs(I / IN - 1.0) < 1e-3)
        {
            continue;   // the kink at I_N (mu' jumps there)
        }
        INFO("I = " << I);
        const double h = 1e-4 * I;
        const double fd = (partial.mu(I + h) - partial.mu(I - h)) / (2.0 * h);
        CHECK(partial.dmudI(I) == Approx(fd).epsilon(1e-6));
    }
}

TEST_CASE("Partial law: threshold is the Jop law's lower well-posed limit", "[muI]")
{
    const MuILaw jop(paperValues);
    const MuILaw partial(paperValues, FrictionLaw::barkerGray2017Partial);
    const double IN = partial.regularisationThreshold();
    CHECK(IN == Approx(jop.wellPosedRange().first).epsilon(1e-10));
    CHECK_FALSE(jop.wellPosed(IN * 0.999));
    CHECK(jop.wellPosed(IN * 1.001));
    // A = I_N exp(alpha / mu(I_N)^2), alpha = 1.9.
    const double muN = jop.mu(IN);
    CHECK(partial.regularisationA() == Approx(IN * std::exp(1.9 / (muN * muN))).epsilon(1e-12));
    CHECK(jop.regularisationThreshold() == 0.0);
}

TEST_CASE("Partial law is continuous at its threshold", "[muI]")
{
    for (const MuIParameters& p : {paperValues, glassBeads})
    {
        const MuILaw partial(p, FrictionLaw::barkerGray2017Partial);
        const MuILaw jop(p);
        const double IN = partial.regularisationThreshold();
        const double below = partial.mu(IN * (1.0 - 1e-10));
        const double at = partial.mu(IN);
        // mu' ~ 1e2 at I_N ~ 1e-3: a 1e-10 relative step moves mu by ~1e-11.
        CHECK(std::fabs(below - at) < 1e-9);
        CHECK(at == jop.mu(IN));
        CHECK(partial.mu(2.0 * IN) == jop.mu(2.0 * IN));
    }
}

TEST_CASE("Partial law below the threshold: below mu_s, to 0 at I = 0, increasing", "[muI]")
{
    const MuILaw partial(paperValues, FrictionLaw::barkerGray2017Partial);
    const double IN = partial.regularisationThreshold();
    CHECK(partial.mu(0.0) == 0.0);
    CHECK(partial.mu(1e-300) < 0.06);   // sqrt(1.9 / ln(A / 1e-300)) = 0.0533
    CHECK(partial.mu(1e-300) == Approx(std::sqrt(1.9 / std::log(partial.regularisationA() / 1e-300))).epsilon(1e-12));
    double previous = 0.0;
    for (double I : logGrid(1e-12, IN * 0.999, 40))
    {
        const double mu = partial.mu(I);
        CHECK(mu > previous);
        CHECK(mu < partial.mu(IN));
        previous = mu;
    }
}

TEST_CASE("Well-posed range for the paper's values is about (8e-4, 2.0)", "[muI]")
{
    const MuILaw law(paperValues);
    const std::pair<double, double> r = law.wellPosedRange();
    // model-notes: "about 8e-4 < I < 2.0" (two significant figures).
    CHECK(r.first > 7.5e-4);
    CHECK(r.first < 8.5e-4);
    CHECK(r.second > 1.95);
    CHECK(r.second < 2.05);
    CHECK_FALSE(law.wellPosed(r.first * 0.99));
    CHECK(law.wellPosed(r.first * 1.01));
    CHECK(law.wellPosed(r.second * 0.99));
    CHECK_FALSE(law.wellPosed(r.second * 1.01));
}

TEST_CASE("Well-posed range for glass beads is about (0.019, 0.85)", "[muI]")
{
    const MuILaw law(glassBeads);
    const std::pair<double, double> r = law.wellPosedRange();
    CHECK(r.first > 0.0185);
    CHECK(r.first < 0.0195);
    CHECK(r.second > 0.84);
    CHECK(r.second < 0.86);
}

TEST_CASE("Range ends are roots of the independently evaluated criterion", "[muI]")
{
    for (const MuIParameters& p : {paperValues, glassBeads})
    {
        const MuILaw law(p);
        const std::pair<double, double> r = law.wellPosedRange();
        // The criterion from finite differences changes sign across each
        // end within 0.1 % of I.
        CHECK(criterionByDifferences(law, r.first * 0.999) > 0.0);
        CHECK(criterionByDifferences(law, r.first * 1.001) < 0.0);
        CHECK(criterionByDifferences(law, r.second * 0.999) < 0.0);
        CHECK(criterionByDifferences(law, r.second * 1.001) > 0.0);
    }
}

TEST_CASE("Partial law is well-posed from I -> 0 up to the Jop upper limit", "[muI]")
{
    const MuILaw jop(paperValues);
    const MuILaw partial(paperValues, FrictionLaw::barkerGray2017Partial);
    const std::pair<double, double> r = partial.wellPosedRange();
    CHECK(r.first == 0.0);
    CHECK(r.second == Approx(jop.wellPosedRange().second).epsilon(1e-10));
    for (double I : logGrid(1e-14, 0.999 * r.second, 80))
    {
        INFO("I = " << I);
        CHECK(partial.wellPosed(I));
        CHECK(criterionByDifferences(partial, I) < 0.0);
    }
    CHECK_FALSE(partial.wellPosed(1.01 * r.second));
}

TEST_CASE("Inertial number I = d gammaDot / sqrt(p / rho_p)", "[muI]")
{
    // 1e-3 m * 100 /s / sqrt(1000 Pa / 2000 kg/m^3) = 0.1 / sqrt(0.5)
    CHECK(seg::inertialNumber(1e-3, 100.0, 1000.0, 2000.0) == Approx(0.1 * std::sqrt(2.0)).epsilon(1e-15));
    CHECK(seg::inertialNumber(1e-3, 0.0, 1000.0, 2000.0) == 0.0);
}

TEST_CASE("Effective viscosity: unregularised value where the caps are far", "[muI]")
{
    const MuILaw law(paperValues);
    const seg::ViscosityRegularisation reg = {1e-6, 1e-6, 1e9};
    const double d = 1.25e-3;
    const double gammaDot = 50.0;
    const double p = 100.0;
    const double eta = seg::effectiveViscosity(law, d, gammaDot, p, 2000.0, reg);
    const double I = seg::inertialNumber(d, gammaDot, p, 2000.0);
    // sqrt(gammaDot^2 + 1e-12) differs from gammaDot by 2e-16 relative.
    CHECK(eta == Approx(law.mu(I) * p / gammaDot).epsilon(1e-13));
}

TEST_CASE("Effective viscosity is finite at gammaDot = 0 and p = 0, and capped", "[muI]")
{
    const MuILaw law(paperValues);
    const seg::ViscosityRegularisation reg = {1e-3, 10.0, 1e3};
    const double d = 1.25e-3;
    const double rho = 2000.0;
    // gammaDot = 0: gammaDot_r = gammaDotMin.
    const double atRest = seg::effectiveViscosity(law, d, 0.0, 50.0, rho, reg);
    const double Irest = seg::inertialNumber(d, 1e-3, 50.0, rho);
    CHECK(std::isfinite(atRest));
    CHECK(atRest == Approx(std::min(law.mu(Irest) * 50.0 / 1e-3, 1e3)).epsilon(1e-14));
    CHECK(atRest == 1e3);   // 0.176 * 50 / 1e-3 = 8800 > cap
    // p = 0 and p < 0: p_r = pMin.
    const double atSurface = seg::effectiveViscosity(law, d, 20.0, 0.0, rho, reg);
    const double Isurf = seg::inertialNumber(d, std::sqrt(400.0 + 1e-6), 10.0, rho);
    CHECK(atSurface == Approx(law.mu(Isurf) * 10.0 / std::sqrt(400.0 + 1e-6)).epsilon(1e-14));
    CHECK(seg::effectiveViscosity(law, d, 20.0, -5.0, rho, reg) == atSurface);
    // Both zero: finite and capped.
    const double both = seg::effectiveViscosity(law, d, 0.0, 0.0, rho, reg);
    CHECK(std::isfinite(both));
    CHECK(both <= 1e3);
    CHECK(both > 0.0);
}

TEST_CASE("Effective viscosity decreases with shear rate (shear thinning)", "[muI]")
{
    const MuILaw law(paperValues);
    const seg::ViscosityRegularisation reg = {1e-3, 1.0, 1e6};
    double previous = std::numeric_limits<double>::infinity();
    for (double gd : {0.1, 1.0, 10.0, 100.0, 1000.0})
    {
        const double eta = seg::effectiveViscosity(law, 1e-3, gd, 100.0, 2000.0, reg);
        CHECK(eta < previous);
        // eta gammaDot / p = mu in (mu_s, mu_2)
        CHECK(eta * gd / 100.0 > 0.176);
        CHECK(eta * gd / 100.0 < 0.643);
        previous = eta;
    }
}

TEST_CASE("mu(I) diameter of a field value: d where <= 0, an error where not finite",
          "[muI]")
{
    // The muI viscosity's rule (lib/viscosityModels/muI): a NaN dMean of a
    // diverged population balance must not pass for the constant d
    CHECK(seg::localMeanDiameter(1.2e-3, 1e-3) == 1.2e-3);
    CHECK(seg::localMeanDiameter(0.0, 1e-3) == 1e-3);
    CHECK(seg::localMeanDiameter(-2e-4, 1e-3) == 1e-3);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (double v : {nan, inf, -inf})
    {
        try
        {
            seg::localMeanDiameter(v, 1e-3);
            FAIL("no InputError for a mean diameter of " << v);
        }
        catch (const seg::InputError& err)
        {
            CHECK(std::string(err.what()).find("mean diameter field value") != std::string::npos);
            CHECK(std::string(err.what()).find("expected a finite value") != std::string::npos);
        }
    }
}
