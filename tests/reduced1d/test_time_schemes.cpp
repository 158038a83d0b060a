// The time schemes of the transient solver (transientSolver.hpp): observed
// order in time, conservation by the scheme itself, positivity, and the
// adaptive steps' error control. The reference of the order test is the
// semi-discrete solution on the same grid (the time error alone), from BDF2
// at steps 16 and 32 times smaller, Richardson-extrapolated (its remaining
// error is O(dt^3), far below the errors measured); the self-convergence
// ratio needs no reference at all.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "helpers.hpp"
#include "r1d/transientSolver.hpp"

using namespace r1d;
using namespace r1dtest;

namespace
{

struct Setup
{
    seg::Psd psd = paperPsd();
    ChuteModel model{paperChute(), psd.maxDiameter() - psd.minDiameter()};
    Grid grid;
    explicit Setup(int cells) : grid(0.015, cells) {}
    Population initial() const { return Population::uniform(psd.fractions(), psd.diameters(), grid.cells()); }
};

Population run(const Setup& s, TimeScheme scheme, double tEnd, double dt)
{
    TransientSolver solver(s.model, s.grid, s.initial(), Closure::classes, scheme);
    solver.advance(tEnd, dt);
    return solver.state();
}

// (4 fine - coarse) / 3: BDF2's leading O(dt^2) error removed
Population richardson(const Population& coarse, const Population& fine)
{
    Population r = fine;
    for (std::size_t k = 0; k < r.weight.size(); ++k)
    {
        r.weight[k] = (4.0 * fine.weight[k] - coarse.weight[k]) / 3.0;
    }
    return r;
}

} // namespace

TEST_CASE("time schemes: observed order in time, BDF2 about 2, backward Euler about 1", "[transient][order]")
{
    // 10 classes, 40 cells, the fast first 0.4 s of segregation (the phase
    // that holds the time error), steps 0.02, 0.01, 0.005 s. Band: +-0.25
    // around the formal order; at these steps the next error term (dt^3 for
    // BDF2, dt^2 for Euler) shifts the observed order by about 0.1
    // (measured 2.0-2.1 and 0.9-1.0).
    const Setup s(40);
    const double T = 0.4, dt = 0.02;
    const Population ref = richardson(run(s, TimeScheme::bdf2, T, dt / 16), run(s, TimeScheme::bdf2, T, dt / 32));
    for (TimeScheme scheme : {TimeScheme::bdf2, TimeScheme::euler})
    {
        const double expected = scheme == TimeScheme::bdf2 ? 2.0 : 1.0;
        const Population y1 = run(s, scheme, T, dt);
        const Population y2 = run(s, scheme, T, dt / 2);
        const Population y4 = run(s, scheme, T, dt / 4);
        const double e1 = maxDifference(y1, ref), e2 = maxDifference(y2, ref), e4 = maxDifference(y4, ref);
        const double order12 = std::log2(e1 / e2), order24 = std::log2(e2 / e4);
        const double selfOrder = std::log2(maxDifference(y1, y2) / maxDifference(y2, y4));
        INFO(timeSchemeName(scheme) << ": max weight errors " << e1 << ", " << e2 << ", " << e4
             << "; observed orders " << order12 << ", " << order24 << "; self-convergence " << selfOrder);
        CHECK(std::fabs(order12 - expected) < 0.25);
        CHECK(std::fabs(order24 - expected) < 0.25);
        CHECK(std::fabs(selfOrder - expected) < 0.25);
    }
}

TEST_CASE("time schemes: a diffusing cosine mode (equal sizes, no drift) against its exact decay", "[transient][order]")
{
    // Two classes of the same size have no drift (v_a = 0), so each weight
    // diffuses, dphi/dt = D d2phi/dz2 with zero flux at both ends. The
    // cell-centred mode cos(pi (i + 1/2) / N) is an eigenvector of the
    // discrete (SG flux at P = 0: D/dz differences) Neumann Laplacian with
    // eigenvalue lambda = -(4 D / dz^2) sin^2(pi / (2 N)): the exact
    // semi-discrete solution is phi_1 = 1/2 + A exp(lambda t) cos(...).
    // Steps 0.2, 0.1, 0.05 s over 2 s (|lambda| dt = 0.1 at the middle step);
    // band as above.
    const int N = 40;
    const Grid grid(0.015, N);
    const ChuteModel model(paperChute(), 1.0);
    const double D = paperChute().diffusivity, dz = grid.dz(), A = 0.4, T = 2.0;
    const double pi = std::acos(-1.0);
    const double lambda = -4.0 * D / (dz * dz) * std::pow(std::sin(pi / (2.0 * N)), 2);
    Population initial(2, N);
    for (int i = 0; i < N; ++i)
    {
        initial.w(0, i) = 0.5 + A * std::cos(pi * (i + 0.5) / N);
        initial.w(1, i) = 1.0 - initial.w(0, i);
        initial.xi(0, i) = initial.xi(1, i) = 1.0;
    }
    for (TimeScheme scheme : {TimeScheme::bdf2, TimeScheme::euler})
    {
        const double expected = scheme == TimeScheme::bdf2 ? 2.0 : 1.0;
        double e[3];
        for (int k = 0; k < 3; ++k)
        {
            TransientSolver solver(model, grid, initial, Closure::classes, scheme);
            solver.advance(T, 0.2 / (1 << k));
            e[k] = 0.0;
            for (int i = 0; i < N; ++i)
            {
                const double exact = 0.5 + A * std::exp(lambda * T) * std::cos(pi * (i + 0.5) / N);
                e[k] = std::fmax(e[k], std::fabs(solver.state().w(0, i) - exact));
            }
        }
        const double order12 = std::log2(e[0] / e[1]), order24 = std::log2(e[1] / e[2]);
        INFO(timeSchemeName(scheme) << ": lambda " << lambda << " 1/s; max errors " << e[0] << ", " << e[1]
             << ", " << e[2] << "; observed orders " << order12 << ", " << order24);
        CHECK(std::fabs(order12 - expected) < 0.25);
        CHECK(std::fabs(order24 - expected) < 0.25);
    }
}

TEST_CASE("time schemes: BDF2 and adaptive conserve every total by the scheme, before the round-off rescaling",
          "[transient][conservation]")
{
    // The scheme's own totals (maxTotalsDrift, before the rescaling that
    // removes round-off) stay within round-off of the exact ones: 1e-13 is
    // ~500 ulp of sums over 200 cells of ~1000 steps. Classes: constant
    // totals; DQMOM: the totals' own BDF2 recurrence with the sources.
    const Setup s(200);
    for (Closure closure : {Closure::classes, Closure::dqmom})
    {
        for (TimeScheme scheme : {TimeScheme::bdf2, TimeScheme::adaptive})
        {
            std::vector<double> w = s.psd.fractions(), xi = s.psd.diameters();
            if (closure == Closure::dqmom)
            {
                w = {0.394045986383, 0.605954013617};   // the PSD's two-node quadrature (Table 1)
                xi = {0.919050381725, 1.47098354952};
            }
            TransientSolver solver(s.model, s.grid, Population::uniform(w, xi, 200), closure, scheme);
            for (int k = 0; k < 30; ++k)
            {
                solver.advance(0.1, scheme == TimeScheme::bdf2 ? 0.02 : 1.0);
            }
            INFO((closure == Closure::dqmom ? "dqmom " : "classes ") << timeSchemeName(scheme) << ": "
                 << solver.steps() << " steps, drift " << solver.maxTotalsDrift());
            CHECK(solver.steps() > 30);
            CHECK(solver.maxTotalsDrift() < 1e-13);
            CHECK(maxAbsM0Error(solver.state()) < 1e-12);
            CHECK(minWeight(solver.state()) >= 0.0);
            if (closure == Closure::classes)
            {
                CHECK(maxConservationError(solver.state(), w, s.grid) < 1e-12);
            }
        }
    }
}

TEST_CASE("time schemes: BDF2 keeps the weights >= 0 where one would turn negative (redone with Euler)",
          "[transient][positivity]")
{
    // Steps of 0.04 s: in the first tenths of a second the fines leave the
    // top cells faster than BDF2's history term (2 y^n - y^(n-1)/2) allows,
    // so some steps would give negative weights; they are redone with
    // backward Euler (M-matrix) and every weight stays >= 0.
    const Setup s(200);
    TransientSolver solver(s.model, s.grid, s.initial(), Closure::classes, TimeScheme::bdf2);
    double lowest = 1.0;
    for (int k = 0; k < 20; ++k)
    {
        solver.advance(0.04, 0.04);
        lowest = std::fmin(lowest, minWeight(solver.state()));
    }
    CHECK(solver.schemeFallbacks() > 0);
    CHECK(lowest >= 0.0);
    CHECK(maxConservationError(solver.state(), s.psd.fractions(), s.grid) < 1e-12);
}

TEST_CASE("time schemes: adaptive steps, error falling with the tolerance, long steps near steady state",
          "[transient][adaptive]")
{
    // Error control per step of a second-order method: the global error
    // scales as tol^(2/3), a factor 21.5 over two decades of tolerance;
    // required: at least 5 (and monotone). Error: the largest over the 0.1 s
    // records to 6 s against the converged semi-discrete solution (as
    // above) on 40 cells.
    const Setup s(40);
    const int records = 60;
    std::vector<Population> ref;
    {
        TransientSolver coarse(s.model, s.grid, s.initial(), Closure::classes, TimeScheme::bdf2);
        TransientSolver fine(s.model, s.grid, s.initial(), Closure::classes, TimeScheme::bdf2);
        for (int k = 0; k < records; ++k)
        {
            coarse.advance(0.1, 1.25e-3);
            fine.advance(0.1, 6.25e-4);
            ref.push_back(richardson(coarse.state(), fine.state()));
        }
    }
    double previous = 1.0, first = 0.0, last = 0.0;
    for (double tol : {1e-4, 1e-5, 1e-6})
    {
        TransientSolver solver(s.model, s.grid, s.initial(), Closure::classes, TimeScheme::adaptive);
        solver.setTolerance(tol);
        double e = 0.0;
        for (int k = 0; k < records; ++k)
        {
            solver.advance(0.1, 1e9);
            e = std::fmax(e, maxDifference(solver.state(), ref[k]));
        }
        INFO("tolerance " << tol << ": " << solver.steps() << " steps (" << solver.rejectedSteps()
             << " rejected), largest " << solver.largestStep() << " s, max weight error " << e);
        CHECK(e < previous);
        // the estimate's scale: on this damped problem the global error is
        // a few tens of local tolerances (measured 8, 18, 46); 100 catches an
        // estimate off by a factor of about 10
        CHECK(e < 100.0 * tol);
        // once segregated the steps reach the 0.1 s record interval
        CHECK(solver.largestStep() == Approx(0.1));
        previous = e;
        (tol == 1e-4 ? first : last) = e;
    }
    CHECK(first / last > 5.0);
}

TEST_CASE("time schemes: names and bad values", "[transient]")
{
    CHECK(timeSchemeFromName("bdf2", "--time-scheme") == TimeScheme::bdf2);
    CHECK(timeSchemeFromName("adaptive", "--time-scheme") == TimeScheme::adaptive);
    CHECK(std::string(timeSchemeName(TimeScheme::euler)) == "euler");
    CHECK_THROWS_WITH(timeSchemeFromName("trbdf2", "--time-scheme"),
                      "--time-scheme trbdf2: expected euler, bdf2 or adaptive");
}
