// The closures in reduced1d (segregationVelocity, dragCoefficient,
// diffusivityModel): exact zero-sum face fluxes, conservation, 2-class
// steady states against their analytic forms, DQMOM against the
// class-resolved method, and the local-D DQMOM sources against the moment
// equations.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "helpers.hpp"
#include "r1d/faceFlux.hpp"
#include "r1d/prediction.hpp"
#include "r1d/transientSolver.hpp"

using namespace r1d;
using namespace r1dtest;

namespace
{

const char* const closures[3] = {"marks2012", "harmonic", "logRatio"};

double bisect(const std::function<double(double)>& h, double lo, double hi, int iterations = 200)
{
    for (int it = 0; it < iterations; ++it)
    {
        const double mid = 0.5 * (lo + hi);
        (h(mid) > 0.0 ? hi : lo) = mid;
    }
    return 0.5 * (lo + hi);
}

// The paper's chute with closure `name` and variant 0: as it is, 1: power
// drag in p and I, 2: shear-scaled D with a floor, 3: startup flow with a
// power drag in I.
ModelParameters closureVariant(const char* name, int variant)
{
    ModelParameters p = paperChute();
    p.segregationVelocity = name;
    if (variant == 1)
    {
        p.drag = "power";
        p.betaP = 0.5;
        p.betaI = 0.3;
        p.p0 = 80.0;
    }
    if (variant == 2)
    {
        p.diffusivityModel = "shearScaled";
        p.diffusivityA = 0.05;
        p.diffusivityFloor = 1e-7;
    }
    if (variant == 3)
    {
        p.flow = FlowModel::startup;
        p.drag = "power";
        p.betaI = 0.5;
    }
    return p;
}

} // namespace

TEST_CASE("closures: the face flux of every size potential sums to zero at its root U", "[closures]")
{
    // At the root U of sum_a F_a(U) every face conserves M0 exactly: the
    // discrete counterpart of sum_a phi_a v_a = 0. Checked for each closure's
    // potential f(xi), drift of both signs, with and without diffusion.
    const std::vector<double> xi = {0.6, 0.8, 1.0, 1.3, 1.7, 2.0};
    const int n = static_cast<int>(xi.size());
    std::vector<double> phiL(n), phiR(n), A(n), Bc(2 * n), f(n);
    for (int a = 0; a < n; ++a)
    {
        phiL[a] = (a + 1.0) / 21.0;
        phiR[a] = (n - a) / 21.0;
    }
    for (const char* name : closures)
    {
        ModelParameters p = paperChute();
        p.segregationVelocity = name;
        const ChuteModel model(p, 1.4);
        for (int a = 0; a < n; ++a)
        {
            f[a] = model.potentialOf(xi[a]);
        }
        for (double g : {0.02, -0.05})
        {
            for (double D : {1.2e-5, 0.0})
            {
                double U = 0.0;
                faceMixtureCoefficients(n, g, f.data(), phiL.data(), phiR.data(), D, 1e-4, 100, 0.0,
                                        U, A.data(), Bc.data(), Bc.data() + n);
                double sum = 0.0, scale = 0.0;
                for (int a = 0; a < n; ++a)
                {
                    const double F = A[a] * phiL[a] - Bc[a] * phiR[a];
                    sum += F;
                    scale += std::fabs(F);
                }
                INFO(name << " g " << g << " D " << D);
                CHECK(scale > 0.0);
                CHECK(std::fabs(sum) <= 1e-14 * scale);
            }
        }
    }
}

TEST_CASE("closures: class totals and M0 = 1 conserved to round-off for every closure and flow", "[closures]")
{
    const std::vector<double> sizes = {0.6, 0.9, 1.2, 1.6, 2.0};
    const std::vector<double> X(sizes.size(), 0.2);
    for (const char* name : closures)
    {
        for (int variant = 0; variant < 4; ++variant)
        {
            const ChuteModel model(closureVariant(name, variant), 1.4);
            const Grid grid(0.015, 60);
            TransientSolver s(model, grid, Population::uniform(X, sizes, 60), Closure::classes);
            s.advance(2.0, 0.02);
            INFO(name << " variant " << variant);
            CHECK(maxConservationError(s.state(), X, grid) < 1e-12);
            CHECK(maxAbsM0Error(s.state()) < 1e-12);
            CHECK(minWeight(s.state()) >= 0.0);
            // segregation happened: the bottom cell lost large grains
            CHECK(s.state().w(4, 0) < 0.15);
        }
    }
}

namespace
{

// Zero-flux 2-class state under a constant drift scale G [m/s] and constant
// D: the small-class fraction f obeys  A ln f - B ln(1 - f) = C - R z  with
//   marks2012: A = x2, B = x1, R = G (x2 - x1) / D   (v_1 = -G (x2-x1)(1-f)/M1)
//   harmonic:  A = x1, B = x2, R = G (x2 - x1) / D   (v_1 = -G (x2-x1)(1-f)/(f x2 + (1-f) x1))
//   logRatio:  A = 1,  B = 1,  R = G ln(x2/x1) / D   (the logistic)
// C from the small class's total H X1. Bisection + Simpson, no finite volumes.
struct TwoClassSteady
{
    double A, B, R, H, X1;

    double F(double f) const { return A * std::log(f) - B * std::log1p(-f); }
    double fAt(double z, double C) const
    {
        return bisect([&](double f) { return F(f) - (C - R * z); }, 1e-300, 1.0 - 1e-16, 120);
    }
    double total(double C) const
    {
        const int n = 400;   // Simpson: h = H/400, error ~ (h / profile width)^4
        const double h = H / n;
        double s = fAt(0.0, C) + fAt(H, C);
        for (int k = 1; k < n; ++k)
        {
            s += (k % 2 ? 4.0 : 2.0) * fAt(k * h, C);
        }
        return s * h / 3.0;
    }
    double solveC() const
    {
        return bisect([&](double C) { return total(C) - H * X1; }, F(1e-12), F(0.5) + R * H, 70);
    }
};

} // namespace

TEST_CASE("closures: 2-class steady state of each closure = its analytic profile", "[closures][oracle]")
{
    const double x1 = 1.0, x2 = 2.0, X1 = 0.4;
    for (const char* name : closures)
    {
        ModelParameters p = paperChute();
        p.segregationVelocity = name;
        p.shear = ShearModel::constantShear;
        p.constantShearRate = 100.0;
        const ChuteModel model(p, 1.0);
        const double G = p.constantShearRate * p.chute.g * std::cos(p.chute.theta) / p.c;
        const double D = p.diffusivity;
        const std::string v = name;
        TwoClassSteady o{v == "marks2012" ? x2 : (v == "harmonic" ? x1 : 1.0),
                         v == "marks2012" ? x1 : (v == "harmonic" ? x2 : 1.0),
                         v == "logRatio" ? G * std::log(x2 / x1) / D : G * (x2 - x1) / D,
                         p.chute.depth, X1};
        const double C = o.solveC();
        std::vector<double> err;
        for (int N : {100, 200})
        {
            const Grid grid(p.chute.depth, N);
            TransientSolver s(model, grid, Population::uniform({X1, 1.0 - X1}, {x1, x2}, N),
                              Closure::classes);
            s.advance(300.0, 1.0);   // ~15 diffusion times H^2 / D
            double e = 0.0;
            for (int i = 0; i < N; ++i)
            {
                e = std::fmax(e, std::fabs(s.state().w(0, i) - o.fAt(grid.centre(i), C)));
            }
            err.push_back(e);
        }
        INFO(name << ": max |f - f_exact| " << err[0] << " (100 cells), " << err[1] << " (200 cells)");
        // second-order scheme: halving dz divides the error by about 4
        CHECK(err[1] < 2e-5);
        CHECK(err[0] / err[1] > 3.0);
    }
}

TEST_CASE("closures: DQMOM with n nodes on an n-class PSD = class-resolved run, every closure", "[closures][dqmom]")
{
    const std::vector<double> d = {0.6, 1.0, 1.5};
    const std::vector<double> f = {0.3, 0.45, 0.25};
    const seg::Psd psd(d, f);
    std::vector<double> w, xi;
    initialQuadrature(psd, 3, w, xi);
    for (const char* name : closures)
    {
        for (int variant = 0; variant < 4; ++variant)
        {
            const ChuteModel model(closureVariant(name, variant), 0.9);
            const Grid grid(0.015, 60);
            TransientSolver dq(model, grid, Population::uniform(w, xi, 60), Closure::dqmom);
            TransientSolver cl(model, grid, Population::uniform(psd.fractions(), d, 60), Closure::classes);
            dq.advance(2.0, 0.02);
            cl.advance(2.0, 0.02);
            INFO(name << " variant " << variant);
            // uniform nodes stay uniform: no sources, the same discrete equations
            CHECK(maxDifference(dq.state(), cl.state()) < 1e-9);
        }
    }
}

TEST_CASE("closures: DQMOM sources with a depth-varying D reproduce the moment diffusion", "[closures][dqmom]")
{
    // No segregation (c -> infinity): the moments obey d M_k/dt =
    // d/dz(D(z) dM_k/dz) exactly when D depends on depth but not on size
    // (transientSolver.hpp). D = a gammaDot(z) d^2 with a fixed d is a given
    // D(z): M2 and M3 of a 2-node DQMOM run with non-uniform nodes (where the
    // Eq. 18 sources act) are compared with a direct backward-Euler diffusion
    // of M2 and M3 with the same face D. The two differ by the explicit,
    // lagged sources: first order in dt, so the difference must halve with
    // dt (the spatial part, second order, is far smaller at 100 cells).
    std::vector<double> err;
    const int N = 100;
    for (double DT : {0.002, 0.001})
    {
        ModelParameters p = paperChute();
        p.c = 1e15;
        p.shear = ShearModel::bagnoldFixedDiameter;
        p.fixedDiameterMm = 1.25;
        p.diffusivityModel = "shearScaled";
        p.diffusivityA = 0.5;
        const ChuteModel model(p, 1.0);
        const Grid grid(p.chute.depth, N);
        Population s0(2, N);
        for (int i = 0; i < N; ++i)
        {
            const double z = grid.centre(i) / p.chute.depth;
            s0.w(0, i) = 0.4;
            s0.w(1, i) = 0.6;
            s0.xi(0, i) = 0.7 + 0.2 * z;
            s0.xi(1, i) = 1.5 + 0.4 * z * z;
        }
        const double dt = DT, T = 0.2;
        TransientSolver dq(model, grid, s0, Closure::dqmom);
        dq.advance(T, dt);
        // direct moment diffusion of M1, M2, M3 with the face D of the
        // solver, D = a gammaDot(z) M1_f^2 lagged by one step (M1 itself is
        // diffused with it: D depends on the mean diameter, never on size)
        const double dz = grid.dz();
        std::vector<std::vector<double>> M(4, std::vector<double>(N));
        for (int k = 1; k <= 3; ++k)
        {
            for (int i = 0; i < N; ++i)
            {
                M[k][i] = s0.moment(i, k);
            }
        }
        std::vector<double> Df(N + 1, 0.0), a(N), b(N), c(N), r(N);
        for (int step = 0; step < static_cast<int>(std::lround(T / dt)); ++step)
        {
            for (int j = 1; j < N; ++j)
            {
                const double M1f = 0.5 * (M[1][j - 1] + M[1][j]);
                Df[j] = model.diffusivityAt(model.shearRate(grid.face(j), 1.25), M1f);
            }
            for (int k = 1; k <= 3; ++k)
            {
                for (int i = 0; i < N; ++i)
                {
                    const double lo = i > 0 ? Df[i] * dt / (dz * dz) : 0.0;
                    const double hi = i + 1 < N ? Df[i + 1] * dt / (dz * dz) : 0.0;
                    a[i] = -lo;
                    b[i] = 1.0 + lo + hi;
                    c[i] = -hi;
                    r[i] = M[k][i];
                }
                for (int i = 1; i < N; ++i)
                {
                    const double m = a[i] / b[i - 1];
                    b[i] -= m * c[i - 1];
                    r[i] -= m * r[i - 1];
                }
                M[k][N - 1] = r[N - 1] / b[N - 1];
                for (int i = N - 2; i >= 0; --i)
                {
                    M[k][i] = (r[i] - c[i] * M[k][i + 1]) / b[i];
                }
            }
        }
        // mean relative difference (the boundary cells' one-sided node
        // gradients are first order: a max norm would see only them)
        double e = 0.0;
        for (int k = 2; k <= 3; ++k)
        {
            for (int i = 0; i < N; ++i)
            {
                e += std::fabs(dq.state().moment(i, k) - M[k][i]) / M[k][i] / (2.0 * N);
            }
        }
        err.push_back(e);
    }
    INFO("mean relative |M_k,DQMOM - M_k,diffusion|, k = 2, 3: " << err[0] << " (dt 2 ms), "
         << err[1] << " (dt 1 ms)");
    CHECK(err[1] < 2e-4);
    CHECK(err[0] / err[1] > 1.7);
}
