// Layer statistics (paper section 6) against hand-computed averages.
#include <catch2/catch.hpp>

#include <cmath>

#include "helpers.hpp"
#include "r1d/layers.hpp"
#include "r1d/prediction.hpp"
#include "seg/quadrature.hpp"

using namespace r1d;
using namespace r1dtest;

TEST_CASE("layers: uniform bed gives the PSD's moments and its 2-node quadrature", "[layers]")
{
    const seg::Psd psd = paperPsd();
    const Grid grid(0.015, 37);   // 4 mm layer edges fall inside cells
    const std::vector<LayerStatistics> L =
        layerStatistics(grid, Population::uniform(psd.fractions(), psd.diameters(), 37));
    const seg::Quadrature q = seg::wheeler(psd.moments(4), 2);
    REQUIRE(L.size() == 3);
    CHECK(L[0].name == "bottom");
    CHECK(L[1].name == "middle");
    CHECK(L[2].name == "top");
    CHECK(L[1].zLow == Approx(0.0055));
    CHECK(L[1].zHigh == Approx(0.0095));
    for (const LayerStatistics& s : L)
    {
        for (int k = 0; k < 4; ++k)
        {
            CHECK(s.M[k] == Approx(psd.moment(k)).epsilon(1e-13));
        }
        CHECK(s.xi[0] == Approx(q.nodes[0]).epsilon(1e-12));
        CHECK(s.xi[1] == Approx(q.nodes[1]).epsilon(1e-12));
        CHECK(s.w[0] == Approx(q.weights[0]).epsilon(1e-12));
        CHECK(s.twoNodes);
    }
}

TEST_CASE("layers: partial cells are weighted by their overlap", "[layers]")
{
    // 3 cells of 5 mm; the bottom layer [0, 4] mm lies in cell 0, the middle
    // [5.5, 9.5] mm in cell 1, the top [11, 15] mm in cell 2. With 6 cells of
    // 2.5 mm the bottom layer is cell 0 + 0.6 of cell 1.
    const Grid grid(0.015, 6);
    Population p(2, 6);
    for (int i = 0; i < 6; ++i)
    {
        p.w(0, i) = 1.0 - i / 10.0;   // small fraction 1.0, 0.9, ... 0.5
        p.w(1, i) = i / 10.0;
        p.xi(0, i) = 1.0;
        p.xi(1, i) = 2.0;
    }
    const std::vector<LayerStatistics> L = layerStatistics(grid, p);
    // bottom: (2.5 * 1.0 + 1.5 * 0.9) / 4 small fraction = 0.9625
    const double fb = (2.5 * 1.0 + 1.5 * 0.9) / 4.0;
    CHECK(L[0].M[1] == Approx(fb * 1.0 + (1.0 - fb) * 2.0).epsilon(1e-14));
    CHECK(L[0].w[0] == Approx(fb).epsilon(1e-12));
    CHECK(L[0].xi[0] == Approx(1.0).epsilon(1e-12));
    CHECK(L[0].xi[1] == Approx(2.0).epsilon(1e-12));
    // middle [5.5, 9.5] mm: cells 2 (5-7.5: 2.0 mm) and 3 (7.5-10: 2.0 mm)
    const double fm = (2.0 * 0.8 + 2.0 * 0.7) / 4.0;
    CHECK(L[1].w[0] == Approx(fm).epsilon(1e-12));
    // top [11, 15]: cell 4 (10-12.5: 1.5 mm), cell 5 (2.5 mm)
    const double ft = (1.5 * 0.6 + 2.5 * 0.5) / 4.0;
    CHECK(L[2].w[0] == Approx(ft).epsilon(1e-12));
}

TEST_CASE("layers: a monodisperse layer has one node", "[layers]")
{
    const Grid grid(0.015, 10);
    const std::vector<LayerStatistics> L = layerStatistics(grid, Population::uniform({1.0}, {1.3}, 10));
    for (const LayerStatistics& s : L)
    {
        CHECK_FALSE(s.twoNodes);
        CHECK(s.xi[0] == Approx(1.3));
        CHECK(s.w[0] == Approx(1.0));
        CHECK(s.w[1] == 0.0);
    }
}

TEST_CASE("layers: a given layer thickness averages a known profile over that thickness", "[layers]")
{
    // Small-grain fraction f(z) = exp(-z / lambda) on 1000 cells of 15 um,
    // each cell holding its exact cell average; layers of h = 2.5 mm (edges
    // inside cells). Exact layer averages of f over [a, b]:
    //   lambda (exp(-a / lambda) - exp(-b / lambda)) / (b - a).
    // The only error is the partial cells' piecewise-constant value:
    // at most dz |f'| dz / h ~ 6e-6 relative; tolerance 2e-5.
    const double H = 0.015, lambda = 0.004, h = 0.0025;
    const int N = 1000;
    const Grid grid(H, N);
    Population p(2, N);
    for (int i = 0; i < N; ++i)
    {
        const double a = grid.face(i), b = grid.face(i + 1);
        const double f = lambda * (std::exp(-a / lambda) - std::exp(-b / lambda)) / (b - a);
        p.w(0, i) = f;
        p.w(1, i) = 1.0 - f;
        p.xi(0, i) = 1.0;
        p.xi(1, i) = 2.0;
    }
    const auto exact = [&](double a, double b) {
        return lambda * (std::exp(-a / lambda) - std::exp(-b / lambda)) / (b - a);
    };
    const std::vector<LayerStatistics> L = layerStatistics(grid, p, h);
    CHECK(L[0].zHigh == Approx(h));
    CHECK(L[1].zLow == Approx(0.5 * (H - h)));
    CHECK(L[2].zLow == Approx(H - h));
    const double fb = exact(0.0, h), fm = exact(0.5 * (H - h), 0.5 * (H + h)), ft = exact(H - h, H);
    CHECK(L[0].memberFraction[0] == Approx(fb).epsilon(2e-5));
    CHECK(L[1].memberFraction[0] == Approx(fm).epsilon(2e-5));
    CHECK(L[2].memberFraction[0] == Approx(ft).epsilon(2e-5));
    // M1 = f * 1 + (1 - f) * 2 mm
    CHECK(L[0].M[1] == Approx(2.0 - fb).epsilon(2e-5));
    CHECK(L[2].M[1] == Approx(2.0 - ft).epsilon(2e-5));
    // the paper's 4 mm layers give a different (smaller) bottom fraction
    CHECK(layerStatistics(grid, p)[0].memberFraction[0] == Approx(exact(0.0, 0.004)).epsilon(2e-5));
}

TEST_CASE("layers: --layer-thickness reaches the prediction (a layer of the whole depth is the PSD)",
          "[layers]")
{
    // After 1 s of segregation a layer as thick as the bed is the whole bed,
    // whose moments are the PSD's by conservation (to the solver's 1e-12).
    PredictionOptions o;
    const seg::Psd psd = paperPsd();
    o.psdDiameterMm = psd.diameters();
    o.psdFraction = psd.fractions();
    o.method = Method::classes;
    o.cells = 60;
    o.tEnd = 1.0;
    o.layerThickness = o.model.chute.depth;
    const Prediction p = predict(o);
    const LayerStatistics& bottom = p.history.back().layers[0];
    CHECK(bottom.zHigh == Approx(o.model.chute.depth));
    CHECK(bottom.M[1] == Approx(psd.moment(1)).epsilon(1e-10));
    CHECK(bottom.M[3] == Approx(psd.moment(3)).epsilon(1e-10));
    // and a 2 mm bottom layer is finer than the 4 mm one (fines sink)
    o.layerThickness = 0.002;
    const double thin = predict(o).history.back().layers[0].meanDiameter();
    o.layerThickness = 0.004;
    const double paper = predict(o).history.back().layers[0].meanDiameter();
    CHECK(thin < paper - 1e-3);
}
