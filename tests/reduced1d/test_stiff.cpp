// Stiff cases the solver promises to handle (benchmarks/stability/result.md
// maps them): with every method (DQMOM 2 and 3 nodes, classes) and every
// time scheme each stays bounded and conservative and converges: its layer
// M1 lies within a stated tolerance of the same method refined (twice the
// cells, a quarter of the step, bdf2), and halving the step brings it
// closer to the refined run.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "helpers.hpp"
#include "r1d/prediction.hpp"

using namespace r1d;
using namespace r1dtest;

namespace
{

const double pi = 3.14159265358979323846;

PredictionOptions stiffBase()
{
    PredictionOptions o = paperOptions();
    o.maxStep = 0.01;
    o.maxStepGiven = true;   // adaptive: steps capped at 0.01 s as well
    return o;
}

// Largest |M1 / M1_ref - 1| over every output time and layer.
double m1Error(const Prediction& run, const Prediction& ref)
{
    REQUIRE(run.history.size() == ref.history.size());
    double e = 0.0;
    for (std::size_t t = 0; t < ref.history.size(); ++t)
    {
        for (std::size_t L = 0; L < ref.history[t].layers.size(); ++L)
        {
            e = std::max(e, std::fabs(run.history[t].layers[L].meanDiameter()
                                      / ref.history[t].layers[L].meanDiameter() - 1.0));
        }
    }
    return e;
}

// Weights in [0, 1] in every cell at the end and in every layer at every
// output; every member's total volume and every cell's M0 to round-off.
void checkBoundedConservative(const Prediction& p)
{
    for (double w : p.state.weight)
    {
        REQUIRE(std::isfinite(w));
        CHECK(w >= 0.0);
        CHECK(w <= 1.0 + 1e-14);
    }
    for (const LayerRecord& r : p.history)
    {
        for (const LayerStatistics& L : r.layers)
        {
            for (double f : L.memberFraction)
            {
                CHECK(f >= 0.0);
                CHECK(f <= 1.0 + 1e-14);
            }
        }
    }
    // 1e-12: the solver restores the totals to round-off every step (the
    // map's largest over 285 runs of 600 steps: 7e-15)
    CHECK(p.conservationError < 1e-12);
    CHECK(p.maxM0Error < 1e-12);
}

struct Variant
{
    const char* name;
    Method method;
    int nodes;
};

const Variant variants[] = {{"dqmom 2", Method::dqmom, 2}, {"dqmom 3", Method::dqmom, 3},
                            {"classes", Method::classes, 0}};

// Every method and scheme on the case: bounded, conservative, within tol
// of the refined run, and closer to it at half the step. Returns the
// largest error found.
double checkCase(PredictionOptions o, double tol, bool adaptive = true)
{
    double worst = 0.0;
    for (const Variant& v : variants)
    {
        o.method = v.method;
        o.nodes = v.nodes > 0 ? v.nodes : 2;
        o.nodesGiven = v.method == Method::dqmom;
        const Prediction r = predict(refinedOptions(o));
        checkBoundedConservative(r);
        for (TimeScheme s : {TimeScheme::euler, TimeScheme::bdf2, TimeScheme::adaptive})
        {
            if (s == TimeScheme::adaptive && !adaptive)
            {
                continue;
            }
            INFO(v.name << ", " << timeSchemeName(s));
            PredictionOptions run = o;
            run.timeScheme = s;
            const Prediction p = predict(run);
            checkBoundedConservative(p);
            const double e = m1Error(p, r);
            CHECK(e < tol);
            worst = std::max(worst, e);
            if (s != TimeScheme::adaptive)
            {
                // convergent: half the step, no farther from the refined run
                // (1e-9: errors at round-off level, a converged case)
                run.maxStep = 0.5 * o.maxStep;
                const double eHalf = m1Error(predict(run), r);
                CHECK(eHalf <= e + 1e-9);
            }
        }
    }
    return worst;
}

} // namespace

// The tolerance of layer M1 against the refined run: 0.5 % (0.006 mm of the
// paper's 1.25 mm mean), about the DEM calibration's data noise sigma_M1
// = 0.005 mm (cases/demChute/calibration): a numerical error below what the
// data resolve. The map (benchmarks/stability) finds at most 0.15 % in these
// cases at 100 cells and dt 0.01 s.

TEST_CASE("stiff: segregation faster than a step (c 600, t_seg / dt 0.6), every method and scheme",
          "[stiff]")
{
    PredictionOptions o = stiffBase();
    o.model.c = 600.0;
    checkCase(o, 5e-3);
}

TEST_CASE("stiff: sizes 10:1 (0.5, 2 and 5 mm), every method and scheme", "[stiff]")
{
    PredictionOptions o = stiffBase();
    // three sizes: dqmom 3 needs three distinct classes
    o.psdDiameterMm = {0.5, 2.0, 5.0};
    o.psdFraction = {0.4, 0.2, 0.4};
    // the 5 mm grains in 100 cells of a 15 mm bed: the front's width is
    // set by the cells; 2 % (1.3 % found here to 2 s, the map's 10:1 pair
    // 1.4 % to 6 s at 100 cells), and convergent
    checkCase(o, 2e-2);
}

TEST_CASE("stiff: theta 32.7 deg, within 0.05 deg of atan(mu_2): the shear rate near its divergence",
          "[stiff]")
{
    PredictionOptions o = stiffBase();
    o.model.chute.theta = 32.7 * pi / 180.0;
    checkCase(o, 5e-3);
}

TEST_CASE("stiff: power drag at the calibrated edges (betaP 0.5 and 1.75, betaI 0.4 and 1)", "[stiff]")
{
    for (double bP : {0.5, 1.75})
    {
        for (double bI : {0.4, 1.0})
        {
            INFO("betaP " << bP << ", betaI " << bI);
            PredictionOptions o = stiffBase();
            o.model.drag = "power";
            o.model.c = 4e4;
            o.model.p0 = 80.0;
            o.model.Ir = 0.1;
            o.model.betaP = bP;
            o.model.betaI = bI;
            checkCase(o, 5e-3);
        }
    }
}

TEST_CASE("stiff: the flow from rest with c 600 (euler and bdf2)", "[stiff]")
{
    PredictionOptions o = stiffBase();
    o.model.flow = FlowModel::startup;
    o.model.c = 600.0;
    // The shear of the end of each step drives the whole step (first order
    // in time whatever the scheme): 0.6-1.2 % at dt 0.01 s (the map, and
    // here to 2 s); 2 % bounds it, and the half step must come closer
    checkCase(o, 2e-2, false);
}

TEST_CASE("stiff: a segregation too fast for any step fails naming the remedy", "[stiff]")
{
    PredictionOptions o = stiffBase();
    o.model.c = 1.0;
    o.method = Method::classes;
    o.timeScheme = TimeScheme::bdf2;
    REQUIRE_THROWS_WITH(predict(o), Catch::Contains("step halvings") && Catch::Contains("a larger --D"));
    // the remedy works: the same run with the larger D the message names,
    // to 6 s (with 1e-3 the classes fail at 4.6 s: benchmarks/stability)
    o.model.diffusivity = 3e-3;
    o.tEnd = 6.0;
    checkBoundedConservative(predict(o));
}
