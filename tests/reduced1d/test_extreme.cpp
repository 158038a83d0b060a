// Stiff and extreme cases of the issue: each gives finite, bounded and
// conservative results, or a clear InputError. Recorded in README.md.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "helpers.hpp"
#include "r1d/prediction.hpp"
#include "r1d/transientSolver.hpp"

using namespace r1d;
using namespace r1dtest;

namespace
{

// finite, fractions in [0, 1], M0 = 1 and every member's total to 1e-12,
// nodes within the PSD's range, layer statistics finite
void checkSane(const Prediction& p)
{
    const double dMin = *std::min_element(p.options.psdDiameterMm.begin(), p.options.psdDiameterMm.end());
    const double dMax = *std::max_element(p.options.psdDiameterMm.begin(), p.options.psdDiameterMm.end());
    for (double w : p.state.weight)
    {
        REQUIRE(std::isfinite(w));
        CHECK(w >= 0.0);
        CHECK(w <= 1.0 + 1e-14);   // M0 = 1 to round-off
    }
    for (double x : p.state.size)
    {
        CHECK(x >= dMin * (1.0 - 1e-12));
        CHECK(x <= dMax * (1.0 + 1e-12));
    }
    CHECK(p.conservationError < 1e-12);
    CHECK(p.maxM0Error < 1e-12);
    for (const LayerRecord& r : p.history)
    {
        for (const LayerStatistics& L : r.layers)
        {
            CHECK(std::isfinite(L.meanDiameter()));
            CHECK(L.meanDiameter() >= dMin * (1.0 - 1e-12));
            CHECK(L.meanDiameter() <= dMax * (1.0 + 1e-12));
        }
    }
}

const LayerStatistics& finalLayer(const Prediction& p, int k)
{
    return p.history.back().layers[k];
}

} // namespace

TEST_CASE("extreme: near-monodisperse PSD (spread 1e-6 of the mean), 2 nodes", "[extreme]")
{
    PredictionOptions o = paperOptions();
    o.psdDiameterMm = {1.0 - 5e-7, 1.0 + 5e-7};
    o.psdFraction = {0.5, 0.5};
    for (bool steady : {false, true})
    {
        o.steady = steady;
        const Prediction p = predict(o);
        checkSane(p);
        // the two nodes are the two classes (Stieltjes fallback)
        CHECK(p.initialSize[0] == Approx(1.0 - 5e-7).epsilon(1e-12));
        CHECK(p.initialSize[1] == Approx(1.0 + 5e-7).epsilon(1e-12));
        // segregation velocities scale with the spread: layers stay at 1 mm
        CHECK(std::fabs(finalLayer(p, 0).meanDiameter() - 1.0) < 1e-6);
    }
}

TEST_CASE("extreme: exactly monodisperse PSD: one node, nothing to segregate", "[extreme]")
{
    PredictionOptions o = paperOptions();
    o.psdDiameterMm = {1.25};
    o.psdFraction = {1.0};
    const Prediction p = predict(o);
    checkSane(p);
    CHECK(p.members == 1);
    REQUIRE(!p.notes.empty());
    CHECK(p.notes[0].find("nothing to segregate") != std::string::npos);
    for (int k = 0; k < 3; ++k)
    {
        CHECK(finalLayer(p, k).meanDiameter() == Approx(1.25).epsilon(1e-14));
        CHECK_FALSE(finalLayer(p, k).twoNodes);
    }
    // asking for two nodes explicitly is an error naming --nodes
    o.nodes = 2;
    o.nodesGiven = true;
    try
    {
        predict(o);
        FAIL("expected an InputError");
    }
    catch (const seg::InputError& e)
    {
        CHECK(std::string(e.what()).find("--nodes 2") != std::string::npos);
    }
}

TEST_CASE("extreme: D = 1e-9 m2/s, steady and transient agree", "[extreme]")
{
    PredictionOptions o = paperOptions();
    o.model.diffusivity = 1e-9;
    o.method = Method::classes;
    o.tEnd = 6.0;
    const Prediction t = predict(o);
    checkSane(t);
    o.steady = true;
    const Prediction s = predict(o);
    checkSane(s);
    // nearly perfectly segregated: the bottom layer is finer than the well-
    // mixed mean by far, and both routes agree on the layer means (the
    // transient has reached its end state within 6 s up to 1e-6)
    CHECK(finalLayer(s, 0).meanDiameter() < 0.95);
    for (int k = 0; k < 3; ++k)
    {
        CHECK(finalLayer(t, k).meanDiameter() == Approx(finalLayer(s, k).meanDiameter()).epsilon(1e-6));
    }
    o.steady = false;
    o.method = Method::dqmom;
    checkSane(predict(o));
}

TEST_CASE("extreme: D = 0 transient is monotone: shocks without over- or undershoot", "[extreme]")
{
    // Gray & Thornton (2005): from a uniform small fraction f0 with the
    // Gray-Chugunov flux and no diffusion, a pure-small layer grows from the
    // base behind a shock at z = q f0 t, a pure-large layer from the surface
    // at z = H - q (1 - f0) t, the middle stays at f0 until they meet at
    // t = H / q. The scheme must keep 0 <= f <= 1, f non-increasing in z,
    // and put the shocks where the theory says (within a few cells).
    ModelParameters p = paperChute();
    p.diffusivity = 0.0;
    p.flux = FluxModel::grayChugunov;
    p.grayChugunovQ = 0.01;
    const double H = p.chute.depth, q = p.grayChugunovQ, f0 = 0.4;
    const int N = 400;
    const ChuteModel model(p, 1.0);
    const Grid grid(H, N);
    TransientSolver s(model, grid, Population::uniform({f0, 1.0 - f0}, {1.0, 2.0}, N), Closure::classes);
    const double t = 0.5 * H / q;
    s.advance(t, 0.002);   // CFL q dt / dz = 0.53
    const Population& st = s.state();
    for (int i = 0; i < N; ++i)
    {
        CHECK(st.w(0, i) >= 0.0);
        CHECK(st.w(0, i) <= 1.0);
        if (i > 0)
        {
            CHECK(st.w(0, i) <= st.w(0, i - 1) + 1e-12);
        }
    }
    // shock positions: first cell (from below) under (1 + f0)/2 and first
    // cell under f0/2
    int lower = -1, upper = -1;
    for (int i = 0; i < N; ++i)
    {
        if (lower < 0 && st.w(0, i) < 0.5 * (1.0 + f0))
        {
            lower = i;
        }
        if (upper < 0 && st.w(0, i) < 0.5 * f0)
        {
            upper = i;
        }
    }
    const double dz = grid.dz();
    // first-order implicit upwind smears shocks over a few cells; the
    // position error is a few cells
    CHECK(std::fabs(grid.centre(lower) - q * f0 * t) < 4.0 * dz);
    CHECK(std::fabs(grid.centre(upper) - (H - q * (1.0 - f0) * t)) < 4.0 * dz);
    CHECK(maxAbsM0Error(st) < 1e-12);
    CHECK(maxConservationError(st, {f0, 1.0 - f0}, grid) < 1e-12);
    // and the paper's chute with D = 0 (both methods)
    PredictionOptions o = paperOptions();
    o.model.diffusivity = 0.0;
    checkSane(predict(o));
    o.method = Method::classes;
    checkSane(predict(o));
}

TEST_CASE("extreme: c = 10 s-2 (fast, stiff segregation) with large time steps", "[extreme]")
{
    PredictionOptions o = paperOptions();
    o.model.c = 10.0;
    o.maxStep = 0.5;     // thousands of segregation times per step
    o.tEnd = 3.0;
    for (Method m : {Method::classes, Method::dqmom})
    {
        o.method = m;
        o.steady = false;
        const Prediction t = predict(o);
        checkSane(t);
        o.steady = true;
        const Prediction s = predict(o);
        checkSane(s);
        // the segregation is complete within the first step: the transient
        // ends on the steady state
        for (int k = 0; k < 3; ++k)
        {
            CHECK(finalLayer(t, k).meanDiameter() == Approx(finalLayer(s, k).meanDiameter()).epsilon(1e-6));
        }
    }
}

TEST_CASE("extreme: c = 10 s-2, the transient solver with 1 s steps", "[extreme]")
{
    // predict() caps the step at the 0.1 s output interval; the solver
    // itself takes any step (substeps where the lagged coefficients are off)
    const seg::Psd psd = paperPsd();
    ModelParameters p = paperChute();
    p.c = 10.0;
    const ChuteModel model(p, psd.maxDiameter() - psd.minDiameter());
    const Grid grid(0.015, 100);
    TransientSolver s(model, grid, Population::uniform(psd.fractions(), psd.diameters(), 100), Closure::classes);
    s.advance(6.0, 1.0);
    CHECK(s.steps() == 6);
    CHECK(s.substeps() >= 6);
    CHECK(maxConservationError(s.state(), psd.fractions(), grid) < 1e-12);
    CHECK(maxAbsM0Error(s.state()) < 1e-12);
    CHECK(minWeight(s.state()) >= 0.0);
    CHECK(maxWeight(s.state()) <= 1.0 + 1e-14);
    // perfectly segregated to the cell: the bottom cell is all fines
    CHECK(s.state().w(0, 0) > 0.99);
}

TEST_CASE("extreme: theta within 0.1 degree of atan(mu_s) and of atan(mu_2)", "[extreme]")
{
    const double deg = M_PI / 180.0;
    for (double thetaDeg : {std::atan(0.176) / deg + 0.1, std::atan(0.643) / deg - 0.1})
    {
        PredictionOptions o = paperOptions();
        o.model.chute.theta = thetaDeg * deg;
        for (bool steady : {false, true})
        {
            o.steady = steady;
            o.method = Method::classes;
            checkSane(predict(o));
            o.method = Method::dqmom;
            checkSane(predict(o));
        }
    }
    // near atan(mu_s) the flow (and the segregation) nearly stops
    PredictionOptions o = paperOptions();
    o.model.chute.theta = (std::atan(0.176) / deg + 0.1) * deg;
    const Prediction slow = predict(o);
    CHECK(std::fabs(finalLayer(slow, 0).meanDiameter() - 1.2535) < 0.01);
}

TEST_CASE("extreme: theta outside (atan(mu_s), atan(mu_2)) is a clear error", "[extreme]")
{
    for (double thetaDeg : {5.0, 33.0})
    {
        PredictionOptions o = paperOptions();
        o.model.chute.theta = thetaDeg * M_PI / 180.0;
        CHECK_THROWS_AS(predict(o), seg::InputError);
    }
}

TEST_CASE("extreme: bimodal PSD, size ratio 10, a class of volume fraction 1e-6", "[extreme]")
{
    PredictionOptions o = paperOptions();
    o.psdDiameterMm = {0.2, 2.0};
    o.psdFraction = {1.0 - 1e-6, 1e-6};
    for (Method m : {Method::classes, Method::dqmom})
    {
        for (bool steady : {false, true})
        {
            o.method = m;
            o.steady = steady;
            const Prediction p = predict(o);
            checkSane(p);
            // the rare coarse grains end up at the free surface
            CHECK(p.state.w(1, o.cells - 1) > 50.0 * 1e-6);
        }
    }
}

TEST_CASE("extreme: a bed of 3 mean diameters (layers thicker than the bed)", "[extreme]")
{
    PredictionOptions o = paperOptions();
    o.model.chute.depth = 3.0 * 1.2535e-3;
    for (bool steady : {false, true})
    {
        o.steady = steady;
        const Prediction p = predict(o);
        checkSane(p);
        // all three layers are clipped to the bed: the whole-bed average,
        // which is the PSD's mean by conservation
        for (int k = 0; k < 3; ++k)
        {
            CHECK(finalLayer(p, k).zLow == 0.0);
            CHECK(finalLayer(p, k).zHigh == Approx(o.model.chute.depth).epsilon(1e-15));
            CHECK(finalLayer(p, k).meanDiameter() == Approx(1.25352).epsilon(1e-4));
        }
    }
}

TEST_CASE("extreme: more nodes than distinct classes is a clear error", "[extreme]")
{
    PredictionOptions o = paperOptions();
    o.psdDiameterMm = {0.8, 1.2, 1.6};
    o.psdFraction = {0.3, 0.0, 0.7};   // two distinct classes
    o.nodes = 3;
    o.nodesGiven = true;
    try
    {
        predict(o);
        FAIL("expected an InputError");
    }
    catch (const seg::InputError& e)
    {
        CHECK(std::string(e.what()).find("distinct classes") != std::string::npos);
    }
}
