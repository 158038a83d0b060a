// reduced1d-calibrate's fit file and reduced1d's intervals (r1d/fitFile.hpp):
// synthetic layer data from known parameters (c 6e4, D 1.2e-5, 30 deg)
// with Gaussian noise are fitted, the fit written and read back as the fit
// file, and the 95 % intervals of the layer means predicted at another
// angle and time (26 deg, 1 s) must cover the truth (the model at the true
// parameters) in about 95 % of the draws. The 200-draw version:
// benchmarks/predictionCoverage (result.md).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "calibrationHelpers.hpp"
#include "helpers.hpp"
#include "r1d/calibration.hpp"
#include "r1d/fitFile.hpp"

using namespace r1d;
using namespace r1dtest;

namespace
{

PredictionOptions fast(const ModelParameters& m, double thetaDeg, double tEnd)
{
    PredictionOptions o = fastRun(m, 30, 0.05, tEnd, TimeScheme::bdf2);
    o.model.chute.theta = thetaDeg * M_PI / 180.0;
    return o;
}

// layer M1 every 0.1 s to 2 s at 30 deg, plus noise
DataSet noisyData(const ModelParameters& truth, double noise, gsl_rng* rng)
{
    DataSet ds;
    ds.name = "synthetic";
    ds.options = fast(truth, 30.0, 2.0);
    const Prediction p = predict(ds.options);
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
    return ds;
}

} // namespace

TEST_CASE("fit file: written and read back with the fit's values, covariance and closures", "[fitfile]")
{
    const ModelParameters truth = paperChute();
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 7UL);
    DataSet ds = noisyData(truth, 0.005, rng);
    gsl_rng_free(rng);
    ds.options.model.c = 4e4;
    ds.options.model.diffusivity = 2e-5;
    CalibrationOptions o;
    o.parameters = {parameterSpec("c"), parameterSpec("D")};
    const CalibrationResult r = calibrate({ds}, o);
    const std::string path = "fit_intervals_test_fitParameters";
    std::ofstream(path.c_str()) << fitFileText(r, o, {ds}, "test");
    const FitFile f = readFitFile(path);
    REQUIRE(f.names == r.names);
    for (std::size_t k = 0; k < 2; ++k)
    {
        CHECK(f.value[k] == r.value[k]);   // 17 digits: the same double
        CHECK(f.standardError[k] == r.standardError[k]);
        CHECK(f.logScale[k]);
        for (std::size_t l = 0; l < 2; ++l)
        {
            CHECK(f.covariance[k][l] ==
                  Approx(r.correlation[k][l] * r.standardError[k] * r.standardError[l]).epsilon(1e-15));
        }
    }
    CHECK(f.model.c == r.value[0]);
    CHECK(f.model.diffusivity == r.value[1]);
    CHECK(f.model.drag == "constant");
    CHECK(f.model.segregationVelocity == "marks2012");
    CHECK(f.degreesOfFreedom == r.degreesOfFreedom);
    CHECK(f.reducedChi2 == r.reducedChi2);
    std::remove(path.c_str());
}

TEST_CASE("fit file: the 95 % intervals cover the truth in about 95 % of 40 noisy draws", "[fitfile]")
{
    // Tolerances: each draw is independent, so the misses of a quantity are
    // Binomial(40, 0.05) if the intervals are right: P(misses >= 7) =
    // 0.0034 (asserted: at most 6). Intervals half as wide as they should be
    // (coverage 67 %) pass that with probability 0.0099. Two-sided: the sum
    // over the draws of z^2, z = (prediction - truth) / standard error, is
    // chi^2 with 40 degrees of freedom (t with the fit's 58 for z: mean
    // 1.04): asserted in [20, 68] (each tail 0.004), which intervals 1.5x
    // too wide (sum ~ 18) or too narrow (sum ~ 90) fail.
    const ModelParameters truth = paperChute();
    const PredictionOptions target = fast(truth, 26.0, 1.0);
    const Prediction exact = predict(target);
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 20261223UL);
    const int draws = 40;
    std::vector<int> misses(3, 0);
    std::vector<double> z2(3, 0.0);
    const std::string path = "fit_coverage_test_fitParameters";
    for (int k = 0; k < draws; ++k)
    {
        DataSet ds = noisyData(truth, 0.005, rng);
        ds.options.model.c = 4e4;
        ds.options.model.diffusivity = 2e-5;
        CalibrationOptions o;
        o.parameters = {parameterSpec("c"), parameterSpec("D")};
        const CalibrationResult r = calibrate({ds}, o);
        std::ofstream(path.c_str()) << fitFileText(r, o, {ds}, "test");
        const FitFile f = readFitFile(path);
        PredictionOptions po = target;
        po.model = f.model;
        po.model.chute = target.model.chute;
        const IntervalResult iv = predictionIntervals(po, f);
        REQUIRE(iv.intervals.size() == 4);
        for (int L = 0; L < 3; ++L)
        {
            const Interval& i = iv.intervals[L];
            const double t = exact.history.back().layers[L].meanDiameter();
            REQUIRE(i.standardError > 0.0);
            misses[L] += std::fabs(i.value - t) > i.halfWidth ? 1 : 0;
            z2[L] += (i.value - t) * (i.value - t) / (i.standardError * i.standardError);
        }
    }
    gsl_rng_free(rng);
    std::remove(path.c_str());
    for (int L = 0; L < 3; ++L)
    {
        INFO("layer " << L << ": " << misses[L] << " misses of " << draws << ", sum z^2 " << z2[L]);
        CHECK(misses[L] <= 6);
        CHECK(z2[L] >= 20.0);
        CHECK(z2[L] <= 68.0);
    }
}
