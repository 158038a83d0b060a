// reduced1d-calibrate's fitting: synthetic data made by reduced1d with known
// parameters plus Gaussian noise of the DEM's size (0.005 mm on layer M1,
// fixed seed) are fitted back within two reported standard errors, for each
// closure; parameters the data cannot see are flagged.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "helpers.hpp"
#include "r1d/calibration.hpp"

using namespace r1d;
using namespace r1dtest;

namespace
{

PredictionOptions fastOptions(const ModelParameters& m)
{
    PredictionOptions o;
    o.model = m;
    const seg::Psd psd = paperPsd();
    o.psdDiameterMm = psd.diameters();
    o.psdFraction = psd.fractions();
    o.cells = 60;
    o.maxStep = 0.02;
    o.tEnd = 6.0;
    return o;
}

// Layer M1 every 0.1 s to 6 s from the truth, plus noise.
DataSet synthetic(const ModelParameters& truth, double noise, unsigned long seed)
{
    DataSet ds;
    ds.name = "synthetic";
    ds.options = fastOptions(truth);
    const Prediction p = predict(ds.options);
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, seed);
    ds.hasLayers = true;
    for (std::size_t k = 1; k < p.history.size(); ++k)
    {
        ds.layers.t.push_back(p.history[k].t);
        std::vector<double> m(3);
        for (int L = 0; L < 3; ++L)
        {
            m[L] = p.history[k].layers[L].meanDiameter() + gsl_ran_gaussian(rng, noise);
        }
        ds.layers.M1.push_back(m);
        ds.layers.phi.push_back(std::vector<std::vector<double>>(3));
    }
    gsl_rng_free(rng);
    return ds;
}

CalibrationResult fitBack(const ModelParameters& truth, ModelParameters start,
                          const std::vector<std::string>& names)
{
    DataSet ds = synthetic(truth, 0.005, 20261215UL);
    ds.options.model = start;
    CalibrationOptions o;
    for (const std::string& n : names)
    {
        o.parameters.push_back(parameterSpec(n));
    }
    return calibrate({ds}, o);
}

void checkRecovered(const CalibrationResult& r, const ModelParameters& truth)
{
    for (std::size_t k = 0; k < r.names.size(); ++k)
    {
        const double exact = parameterValue(truth, r.names[k]);
        INFO(r.names[k] << ": fitted " << r.value[k] << " +- " << r.standardError[k] << ", true " << exact
             << " (" << (r.value[k] - exact) / r.standardError[k] << " standard errors)");
        CHECK(std::fabs(r.value[k] - exact) < 2.0 * r.standardError[k]);
        CHECK(r.determined[k]);
        // and the error bar is informative: well below the value
        CHECK(r.standardError[k] < 0.2 * std::fabs(exact));
    }
    for (const LayerFit& lf : r.layerFits)
    {
        // residuals at the noise level
        INFO(lf.layer << " RMS " << lf.rms);
        CHECK(lf.rms == Approx(0.005).epsilon(0.25));
    }
}

} // namespace

TEST_CASE("calibration: c and D recovered within 2 standard errors, every segregation velocity", "[calibration]")
{
    for (const char* name : {"marks2012", "harmonic", "logRatio"})
    {
        ModelParameters truth = paperChute();
        truth.segregationVelocity = name;
        ModelParameters start = truth;
        start.c = 3.5e4;
        start.diffusivity = 2.5e-5;
        const CalibrationResult r = fitBack(truth, start, {"c", "D"});
        INFO(name << ": " << r.modelEvaluations << " evaluations");
        checkRecovered(r, truth);
        CHECK(r.warnings.empty());
    }
}

TEST_CASE("calibration: power drag (c0, betaP) and shear-scaled D (a, D0) recovered", "[calibration]")
{
    ModelParameters truth = paperChute();
    truth.drag = "power";
    truth.c = 5e4;
    truth.p0 = 80.0;
    truth.betaP = 0.6;
    ModelParameters start = truth;
    start.c = 8e4;
    start.betaP = 0.0;
    checkRecovered(fitBack(truth, start, {"c0", "betaP", "D"}), truth);

    ModelParameters shear = paperChute();
    shear.diffusivityModel = "shearScaled";
    shear.diffusivityA = 0.04;
    shear.diffusivityFloor = 2e-6;
    ModelParameters s0 = shear;
    s0.c = 4e4;
    s0.diffusivityA = 0.1;
    checkRecovered(fitBack(shear, s0, {"c", "a"}), shear);
}

TEST_CASE("calibration: c and D from layer M1 and class fractions (--fractions)", "[calibration]")
{
    // class-resolved runs: the layers' class fractions are data too
    // (noise 0.005 mm on M1, 0.01 on every fraction)
    ModelParameters truth = paperChute();
    DataSet ds;
    ds.name = "fractions";
    ds.options = fastOptions(truth);
    ds.options.method = Method::classes;
    ds.options.cells = 40;
    const Prediction p = predict(ds.options);
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 3UL);
    ds.hasLayers = true;
    ds.layers.classDiameterMm = p.initialSize;
    for (std::size_t k = 1; k < p.history.size(); ++k)
    {
        ds.layers.t.push_back(p.history[k].t);
        std::vector<double> m(3);
        std::vector<std::vector<double>> phi(3);
        for (int L = 0; L < 3; ++L)
        {
            m[L] = p.history[k].layers[L].meanDiameter() + gsl_ran_gaussian(rng, 0.005);
            for (double f : p.history[k].layers[L].memberFraction)
            {
                phi[L].push_back(f + gsl_ran_gaussian(rng, 0.01));
            }
        }
        ds.layers.M1.push_back(m);
        ds.layers.phi.push_back(phi);
    }
    gsl_rng_free(rng);
    ds.options.model.c = 3e4;
    ds.options.model.diffusivity = 3e-5;
    CalibrationOptions o;
    o.parameters = {parameterSpec("c"), parameterSpec("D")};
    o.fitFractions = true;
    const CalibrationResult r = calibrate({ds}, o);
    CHECK(r.residuals == 60 * 3 * 11);
    for (std::size_t k = 0; k < 2; ++k)
    {
        const double exact = parameterValue(truth, r.names[k]);
        INFO(r.names[k] << ": " << r.value[k] << " +- " << r.standardError[k] << ", true " << exact);
        CHECK(std::fabs(r.value[k] - exact) < 2.0 * r.standardError[k]);
    }
    // the chi^2 per residual is about 1 when both noise levels are right
    CHECK(r.chi2 / (r.residuals - 2) == Approx(1.0).epsilon(0.15));
}

TEST_CASE("calibration: parameters the data cannot see are flagged", "[calibration]")
{
    // (1) D -> 0: below the numerical diffusion nothing changes with D
    ModelParameters truth = paperChute();
    truth.diffusivity = 1e-11;
    ModelParameters start = truth;
    start.c = 4e4;
    start.diffusivity = 3e-11;
    const CalibrationResult r = fitBack(truth, start, {"c", "D"});
    INFO("D: " << r.value[1] << " +- " << r.standardError[1]);
    CHECK(r.determined[0]);
    CHECK_FALSE(r.determined[1]);
    bool named = false;
    for (const std::string& w : r.warnings)
    {
        named = named || w.compare(0, 2, "D ") == 0;
    }
    CHECK(named);
    // (2) in the steady flow I = I_theta everywhere: betaI only rescales c0
    ModelParameters power = paperChute();
    power.drag = "power";
    power.betaI = 0.3;
    ModelParameters p0 = power;
    p0.betaI = 0.1;
    const CalibrationResult q = fitBack(power, p0, {"c0", "betaI"});
    CHECK_FALSE(q.determined[0]);
    CHECK_FALSE(q.determined[1]);
    CHECK(std::fabs(q.correlation[0][1]) > 0.99);
}

TEST_CASE("calibration: mu(I) from steady profiles at three angles; one angle leaves it undetermined", "[calibration]")
{
    // Bagnold profiles of the glass-bead values (Jop et al. 2006) at three
    // angles with 0.02 m/s noise. (A start far off, mu_s = 0.3, walks mu_s
    // up to tan(22 deg), where the 22 deg bed stops and every further step
    // fails: a local minimum on that wall; users start near their material.)
    ModelParameters truth = paperChute();
    truth.muI = {0.382, 0.643, 0.279};
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 7UL);
    std::vector<DataSet> sets;
    for (double deg : {22.0, 27.0, 31.5})
    {
        DataSet ds;
        ds.name = "profile";
        ModelParameters m = truth;
        m.chute.theta = deg * M_PI / 180.0;
        ds.options = fastOptions(m);
        ds.hasVelocity = true;
        for (int k = 1; k <= 30; ++k)
        {
            ds.velocity.z.push_back(m.chute.depth * k / 30.0);
        }
        ds.velocity.u = steadyVelocity(ds.options, ds.velocity.z);
        for (double& u : ds.velocity.u)
        {
            u += gsl_ran_gaussian(rng, 0.02);
        }
        ds.options.model.muI = {0.36, 0.67, 0.35};
        sets.push_back(ds);
    }
    gsl_rng_free(rng);
    CalibrationOptions o;
    for (const char* n : {"muS", "mu2", "I0"})
    {
        o.parameters.push_back(parameterSpec(n));
    }
    const CalibrationResult r = calibrate(sets, o);
    const double exact[3] = {0.382, 0.643, 0.279};
    for (int k = 0; k < 3; ++k)
    {
        INFO(r.names[k] << " " << r.value[k] << " +- " << r.standardError[k] << " (chi^2 " << r.chi2 << ")");
        CHECK(std::fabs(r.value[k] - exact[k]) < 2.0 * r.standardError[k]);
    }
    // one angle fixes only I_theta: the three are not determined
    const CalibrationResult one = calibrate({sets[0]}, o);
    int undetermined = 0;
    for (bool d : one.determined)
    {
        undetermined += d ? 0 : 1;
    }
    CHECK(undetermined >= 2);
}

TEST_CASE("calibration: --base-slip fits the shear of a profile that slips at the base", "[calibration]")
{
    // a Bagnold profile (I0 = 0.15) plus a slip of 0.5 m/s, as over a DEM's
    // rough base: relative to the lowest height I0 comes back exactly; the
    // absolute profile cannot be matched by a no-slip model
    ModelParameters truth = paperChute();
    truth.muI.I0 = 0.15;
    DataSet ds;
    ds.name = "slip";
    ds.options = fastOptions(truth);
    ds.hasVelocity = true;
    for (int k = 1; k <= 30; ++k)
    {
        ds.velocity.z.push_back(truth.chute.depth * (k - 0.5) / 30.0);
    }
    ds.velocity.u = steadyVelocity(ds.options, ds.velocity.z);
    for (double& u : ds.velocity.u)
    {
        u += 0.5;
    }
    ds.options.model.muI.I0 = 0.3;
    CalibrationOptions o;
    o.parameters = {parameterSpec("I0")};
    ds.velocityRelative = true;
    const CalibrationResult r = calibrate({ds}, o);
    CHECK(r.value[0] == Approx(0.15).epsilon(1e-6));
    ds.velocityRelative = false;
    const CalibrationResult a = calibrate({ds}, o);
    CHECK(std::fabs(a.value[0] / 0.15 - 1.0) > 0.05);
}

TEST_CASE("calibration: bad requests are refused with one clear message", "[calibration]")
{
    ModelParameters truth = paperChute();
    DataSet ds = synthetic(truth, 0.005, 1UL);
    CalibrationOptions o;
    o.parameters.push_back(parameterSpec("betaP"));
    CHECK_THROWS_WITH(calibrate({ds}, o), Catch::Contains("--fit betaP") && Catch::Contains("--drag power"));
    CHECK_THROWS_WITH(parameterSpec("cee"), Catch::Contains("unknown parameter 'cee'") && Catch::Contains("c0"));
    // fewer data than parameters: one time, 3 layers, 3 parameters
    ds.layers.t.resize(1);
    ds.layers.M1.resize(1);
    ds.layers.phi.resize(1);
    CalibrationOptions three;
    for (const char* n : {"c", "D", "muS"})
    {
        three.parameters.push_back(parameterSpec(n));
    }
    CHECK_THROWS_WITH(calibrate({ds}, three), Catch::Contains("3 data values for 3 parameters"));
}
