#include "r1d/steadySolver.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "seg/errors.hpp"

namespace r1d
{

namespace
{

// Softmax of the active classes at potential psi: fractions, mean, variance.
struct Softmax
{
    const std::vector<double>& xi;
    const std::vector<double>& logC;
    std::vector<double> f;

    Softmax(const std::vector<double>& x, const std::vector<double>& lc)
        : xi(x), logC(lc), f(x.size()) {}

    void evaluate(double psi, double& mean, double& variance)
    {
        const std::size_t K = xi.size();
        double top = -HUGE_VAL;
        for (std::size_t a = 0; a < K; ++a)
        {
            f[a] = logC[a] + xi[a] * psi;
            top = std::max(top, f[a]);
        }
        double Z = 0.0;
        for (std::size_t a = 0; a < K; ++a)
        {
            f[a] = std::exp(f[a] - top);
            Z += f[a];
        }
        mean = 0.0;
        double second = 0.0;
        for (std::size_t a = 0; a < K; ++a)
        {
            f[a] /= Z;
            mean += f[a] * xi[a];
            second += f[a] * xi[a] * xi[a];
        }
        variance = std::max(0.0, second - mean * mean);
    }
};

// Gaussian elimination with partial pivoting, in place (m x m, row major).
bool solveDense(std::vector<double>& J, std::vector<double>& b, int m)
{
    for (int k = 0; k < m; ++k)
    {
        int p = k;
        for (int r = k + 1; r < m; ++r)
        {
            if (std::fabs(J[r * m + k]) > std::fabs(J[p * m + k]))
            {
                p = r;
            }
        }
        if (!(std::fabs(J[p * m + k]) > 0.0))
        {
            return false;
        }
        if (p != k)
        {
            for (int c = 0; c < m; ++c)
            {
                std::swap(J[k * m + c], J[p * m + c]);
            }
            std::swap(b[k], b[p]);
        }
        for (int r = k + 1; r < m; ++r)
        {
            const double l = J[r * m + k] / J[k * m + k];
            for (int c = k; c < m; ++c)
            {
                J[r * m + c] -= l * J[k * m + c];
            }
            b[r] -= l * b[k];
        }
    }
    for (int k = m - 1; k >= 0; --k)
    {
        double s = b[k];
        for (int c = k + 1; c < m; ++c)
        {
            s -= J[k * m + c] * b[c];
        }
        b[k] = s / J[k * m + k];
        if (!std::isfinite(b[k]))
        {
            return false;
        }
    }
    return true;
}

double norm2(const std::vector<double>& r)
{
    double s = 0.0;
    for (double v : r)
    {
        s += v * v;
    }
    return s;
}

} // namespace

SteadySolver::SteadySolver(const ChuteModel& model, const Grid& grid) : model_(model), grid_(grid) {}

SteadyResult SteadySolver::solve(const std::vector<double>& sizes,
                                 const std::vector<double>& fractions,
                                 double tolerance, int maxIterations) const
{
    if (model_.potential() != SizePotential::linear || !model_.diffusivityUniform()
        || model_.timeDependentFlow())
    {
        const ModelParameters& p = model_.parameters();
        throw seg::InputError("--steady: the direct steady solver supports --segregation-velocity "
                              "marks2012 with --diffusivity constant under --flow bagnold (given "
                              + p.segregationVelocity + ", " + p.diffusivityModel + ", "
                              + (p.flow == FlowModel::bagnold ? "bagnold"
                                 : (p.flow == FlowModel::startup ? "startup" : "kinematics"))
                              + "); expected a transient run (--t-end) for the others");
    }
    const double D = model_.diffusivity();
    if (!(D > 0.0))
    {
        throw seg::InputError("steady solver: D = 0 has no steady state with remixing "
                              "(perfectly segregated); expected --D > 0 or a transient run");
    }
    if (sizes.size() != fractions.size() || sizes.empty())
    {
        throw seg::InputError("steady solver: sizes and fractions must have the same, non-zero length");
    }
    const int N = grid_.cells();
    const double dz = grid_.dz();
    const double H = grid_.depth();

    std::vector<int> active;
    for (std::size_t a = 0; a < sizes.size(); ++a)
    {
        if (fractions[a] > 0.0)
        {
            active.push_back(static_cast<int>(a));
        }
    }
    const int K = static_cast<int>(active.size());
    std::vector<double> xi(K), target(K), logC(K);
    int ref = 0;
    for (int k = 0; k < K; ++k)
    {
        xi[k] = sizes[active[k]];
        target[k] = H * fractions[active[k]];
        logC[k] = std::log(fractions[active[k]]);
        if (target[k] > target[ref])
        {
            ref = k;
        }
    }
    const double xMin = *std::min_element(xi.begin(), xi.end());
    const double xMax = *std::max_element(xi.begin(), xi.end());

    SteadyResult result;
    result.state = Population(static_cast<int>(sizes.size()), N);
    result.potential.assign(N, 0.0);
    std::vector<double> f(K * N);     // [k * N + i]
    std::vector<double> dpsi(K * N);  // d psi_i / d log C_b  [b * N + i]
    std::vector<double> dM1(K), M1cell(N);
    std::vector<double> total(K), residual(K);

    Softmax soft(xi, logC);
    std::vector<double> faceK(N, 0.0);
    const int exponent = model_.driftExponent();
    for (int j = 1; j < N; ++j)
    {
        faceK[j] = model_.driftCoefficient(grid_.face(j));
    }
    bool haveGuess = false;
    std::vector<double> increment(N, 0.0);
    std::vector<double> trialStart;
    // psi march and totals for the current logC; returns max |residual|
    auto march = [&]() -> double
    {
        double psi = 0.0, M1 = 0.0, var = 0.0;
        soft.evaluate(psi, M1, var);
        for (int k = 0; k < K; ++k)
        {
            f[k * N] = soft.f[k];
        }
        result.potential[0] = 0.0;
        M1cell[0] = M1;
        for (int b = 0; b < K; ++b)
        {
            dpsi[b * N] = 0.0;
            dM1[b] = soft.f[b] * (xi[b] - M1);
        }
        for (int j = 1; j < N; ++j)
        {
            const double Kf = faceK[j];
            const double M1prev = M1;
            const double psiPrev = psi;
            const double scale = dz / D;
            // g_d decreases with M1 (or is constant): the root is bracketed
            // by the drift of the extreme means
            double lo = psiPrev + scale * separatedDrift(Kf, exponent, 0.5 * (M1prev + xMax)).g;
            double hi = psiPrev + scale * separatedDrift(Kf, exponent, 0.5 * (M1prev + xMin)).g;
            // start from the previous iterate's potential increment
            const double guess = haveGuess ? psiPrev + increment[j]
                                           : psiPrev + scale * separatedDrift(Kf, exponent, M1prev).g;
            psi = std::min(std::max(guess, lo), hi);
            for (int it = 0; it < 100; ++it)
            {
                soft.evaluate(psi, M1, var);
                const Drift d = separatedDrift(Kf, exponent, 0.5 * (M1prev + M1));
                const double h = psi - psiPrev - scale * d.g;
                if (h > 0.0)
                {
                    hi = psi;
                }
                else
                {
                    lo = psi;
                }
                const double dh = 1.0 - scale * d.dgdM1 * 0.5 * var;
                if (h == 0.0)
                {
                    break;
                }
                double next = psi - h / dh;
                if (!(next >= lo && next <= hi))
                {
                    next = 0.5 * (lo + hi);
                }
                const double step = std::fabs(next - psi);
                psi = next;
                if (step <= 1e-15 * std::max(1.0, std::fabs(psi)) || hi - lo <= 1e-15 * std::max(1.0, std::fabs(psi)))
                {
                    break;
                }
            }
            soft.evaluate(psi, M1, var);
            // forward sensitivities of psi_j and M1_j to log C
            const Drift d = separatedDrift(Kf, exponent, 0.5 * (M1prev + M1));
            const double c = 0.5 * scale * d.dgdM1;
            for (int b = 0; b < K; ++b)
            {
                const double G = soft.f[b] * (xi[b] - M1);
                const double dp = (dpsi[b * N + j - 1] + c * (dM1[b] + G)) / (1.0 - c * var);
                dpsi[b * N + j] = dp;
                dM1[b] = var * dp + G;
            }
            result.potential[j] = psi;
            increment[j] = psi - psiPrev;
            M1cell[j] = M1;
            for (int k = 0; k < K; ++k)
            {
                f[k * N + j] = soft.f[k];
            }
        }
        haveGuess = true;
        double worst = 0.0;
        for (int k = 0; k < K; ++k)
        {
            double s = 0.0;
            for (int i = 0; i < N; ++i)
            {
                s += f[k * N + i];
            }
            total[k] = s * dz;
            residual[k] = std::log(total[k] / target[k]);
            if (!std::isfinite(residual[k]))
            {
                residual[k] = total[k] > target[k] ? 700.0 : -700.0;
            }
            worst = std::max(worst, std::fabs(residual[k]));
        }
        return worst;
    };

    // Two initial guesses, the better one kept: well mixed (C_a = X_a) and
    // perfectly segregated (classes stacked by size, interfaces where the
    // cumulative volume says, psi integrated with that stack's mean size),
    // which is close to the answer when D is small.
    double worst = march();
    if (K > 1)
    {
        std::vector<int> order(K);
        for (int k = 0; k < K; ++k)
        {
            order[k] = k;
        }
        std::sort(order.begin(), order.end(), [&](int p, int q) { return xi[p] < xi[q]; });
        std::vector<double> top(K);   // upper interface height of each stacked class
        double cum = 0.0;
        for (int k = 0; k < K; ++k)
        {
            cum += target[order[k]];
            top[k] = cum;
        }
        auto stackSize = [&](double z) {
            int k = 0;
            while (k + 1 < K && z > top[k])
            {
                ++k;
            }
            return xi[order[k]];
        };
        std::vector<double> psiSeg(N, 0.0);
        for (int j = 1; j < N; ++j)
        {
            psiSeg[j] = psiSeg[j - 1] + dz / D * separatedDrift(faceK[j], exponent, stackSize(grid_.face(j))).g;
        }
        auto psiAt = [&](double z) {
            const double x = z / dz - 0.5;
            if (x <= 0.0)
            {
                return psiSeg[0];
            }
            if (x >= N - 1)
            {
                return psiSeg[N - 1];
            }
            const int i = static_cast<int>(x);
            return psiSeg[i] + (x - i) * (psiSeg[i + 1] - psiSeg[i]);
        };
        trialStart = logC;
        const double mixedNorm = norm2(residual);
        logC[order[0]] = 0.0;
        for (int k = 0; k + 1 < K; ++k)
        {
            logC[order[k + 1]] = logC[order[k]] - (xi[order[k + 1]] - xi[order[k]]) * psiAt(top[k]);
        }
        double segWorst = march();
        double segNorm = norm2(residual);
        std::vector<double> best = logC;
        // re-place the interfaces with the marched potential (a fixed point
        // that settles in a few sweeps); once the stack is already 10 times
        // closer than the well-mixed start, two sweeps in a row that do not
        // improve it end them (the Newton iterations take over: a third of
        // the paper chute's steady solve was sweeps that only got worse)
        int worse = 0;
        for (int sweep = 0; sweep < 6 && !(worse >= 2 && 10.0 * segNorm < mixedNorm); ++sweep)
        {
            psiSeg = result.potential;
            logC[order[0]] = 0.0;
            for (int k = 0; k + 1 < K; ++k)
            {
                logC[order[k + 1]] = logC[order[k]] - (xi[order[k + 1]] - xi[order[k]]) * psiAt(top[k]);
            }
            const double w = march();
            const double n2 = norm2(residual);
            if (n2 < segNorm)
            {
                segNorm = n2;
                segWorst = w;
                best = logC;
                worse = 0;
            }
            else
            {
                ++worse;
            }
        }
        if (segNorm < mixedNorm)
        {
            logC = best;
        }
        else
        {
            logC = trialStart;
        }
        worst = march();
        (void)segWorst;
    }
    int iterations = 0;
    const int m = K - 1;

    // Fallback for strongly segregated states (cell Peclet numbers >> 1),
    // where the totals are a staircase in log C and Newton stalls on a
    // plateau: Gauss-Seidel sweeps over the interfaces of the size-ordered
    // stack. For interface k all classes above it are shifted together by
    // delta; the volume below the interface decreases monotonically with
    // delta, and its root is bracketed and found by the Illinois method.
    std::vector<int> bySize(K);
    for (int k = 0; k < K; ++k)
    {
        bySize[k] = k;
    }
    std::sort(bySize.begin(), bySize.end(), [&](int p, int q) { return xi[p] < xi[q]; });
    bool sweepsDone = false;
    auto interfaceSweeps = [&]() -> double
    {
        std::vector<double> base;
        for (int sweep = 0; sweep < 20; ++sweep)
        {
            double cumTarget = 0.0;
            for (int k = 0; k + 1 < K; ++k)
            {
                cumTarget += target[bySize[k]];
                base = logC;
                auto below = [&](double delta) {
                    for (int b = k + 1; b < K; ++b)
                    {
                        logC[bySize[b]] = base[bySize[b]] + delta;
                    }
                    march();
                    double v = 0.0;
                    for (int b = 0; b <= k; ++b)
                    {
                        v += total[bySize[b]];
                    }
                    return std::log(std::max(v, 1e-300) / cumTarget);
                };
                double a = 0.0, fa = below(a);
                double step = 1.0;
                double b = fa > 0.0 ? step : -step;
                double fb = below(b);
                while (fa * fb > 0.0 && std::fabs(b) < 1e9)
                {
                    a = b;
                    fa = fb;
                    step *= 2.0;
                    b = fa > 0.0 ? b + step : b - step;
                    fb = below(b);
                }
                int side = 0;
                for (int it = 0; it < 200 && std::fabs(fb) > 1e-15 && std::fabs(b - a) > 1e-14 * (1.0 + std::fabs(b)); ++it)
                {
                    const double c = (a * fb - b * fa) / (fb - fa);
                    const double fc = below(c);
                    if (fc * fb < 0.0)
                    {
                        a = b;
                        fa = fb;
                        side = 0;
                    }
                    else if (side == -1)
                    {
                        fa *= 0.5;
                    }
                    else
                    {
                        side = -1;
                    }
                    b = c;
                    fb = fc;
                }
                below(b);
            }
            const double w = march();
            if (w <= tolerance)
            {
                return w;
            }
        }
        return march();
    };
    std::vector<double> J(std::max(1, m * m)), rhs(std::max(1, m)), trial(K);
    while (worst > tolerance && K > 1)
    {
        if (iterations >= maxIterations)
        {
            std::ostringstream os;
            os << "steady solver: no convergence after " << iterations
               << " Newton iterations (class volume residual " << worst
               << "); try more cells or a transient run";
            throw seg::InputError(os.str());
        }
        ++iterations;
        // Jacobian of log(total_a) in log C_b, without the
        // reference class (the totals sum to H: one equation is redundant)
        int r = 0;
        for (int a = 0; a < K; ++a)
        {
            if (a == ref)
            {
                continue;
            }
            int c = 0;
            for (int b = 0; b < K; ++b)
            {
                if (b == ref)
                {
                    continue;
                }
                double s = 0.0;
                for (int i = 0; i < N; ++i)
                {
                    s += f[a * N + i] * ((xi[a] - M1cell[i]) * dpsi[b * N + i] - f[b * N + i]);
                }
                J[r * m + c] = (a == b ? 1.0 : 0.0) + s * dz / total[a];
                ++c;
            }
            rhs[r] = -residual[a];
            ++r;
        }
        if (!solveDense(J, rhs, m))
        {
            if (!sweepsDone)
            {
                sweepsDone = true;
                worst = interfaceSweeps();
                continue;
            }
            std::ostringstream os;
            os << "steady solver: singular Newton system at class volume residual " << worst
               << " (classes fully separated)";
            throw seg::InputError(os.str());
        }
        // trust region: a Newton step that moves an interface by far more
        // than a cell is not trusted in full
        double largest = 0.0;
        for (int q = 0; q < m; ++q)
        {
            largest = std::max(largest, std::fabs(rhs[q]));
        }
        const double maxStep = 10.0;
        if (largest > maxStep)
        {
            for (int q = 0; q < m; ++q)
            {
                rhs[q] *= maxStep / largest;
            }
        }
        trial = logC;
        const double merit = norm2(residual);
        double lambda = 1.0;
        double next = worst;
        double nextMerit = merit;
        for (int halving = 0; halving < 40; ++halving)
        {
            int q = 0;
            for (int a = 0; a < K; ++a)
            {
                if (a != ref)
                {
                    logC[a] = trial[a] + lambda * rhs[q++];
                }
            }
            next = march();
            nextMerit = norm2(residual);
            if (std::isfinite(nextMerit) && nextMerit < merit)
            {
                break;
            }
            lambda *= 0.5;
        }
        if (!(nextMerit < merit))
        {
            // no descent left: accept at the round-off level of the
            // potentials (|psi| reaches 1e6 at D = 1e-9, so lc_a + xi_a psi
            // carries absolute errors of 1e-10); the polish below restores
            // the totals
            if (worst < 1e-9)
            {
                break;
            }
            if (!sweepsDone)
            {
                sweepsDone = true;
                logC = trial;
                worst = interfaceSweeps();
                continue;
            }
            std::ostringstream os;
            os << "steady solver: Newton line search failed at class volume residual " << worst;
            throw seg::InputError(os.str());
        }
        worst = next;
    }
    // Polish (Sinkhorn scaling): alternately scale every class to its exact
    // total and every cell to M0 = 1. It moves the state by the size of the
    // remaining residual (round-off, <= 1e-9) and leaves both constraints
    // at round-off.
    result.residual = worst;
    for (int sweep = 0; sweep < 50; ++sweep)
    {
        double change = 0.0;
        for (int k = 0; k < K; ++k)
        {
            double s = 0.0;
            for (int i = 0; i < N; ++i)
            {
                s += f[k * N + i];
            }
            const double factor = target[k] / (s * dz);
            change = std::max(change, std::fabs(factor - 1.0));
            for (int i = 0; i < N; ++i)
            {
                f[k * N + i] *= factor;
            }
        }
        for (int i = 0; i < N; ++i)
        {
            double s = 0.0;
            for (int k = 0; k < K; ++k)
            {
                s += f[k * N + i];
            }
            change = std::max(change, std::fabs(s - 1.0));
            for (int k = 0; k < K; ++k)
            {
                f[k * N + i] /= s;
            }
        }
        if (change < 1e-15)
        {
            break;
        }
    }
    for (int k = 0; k < K; ++k)
    {
        for (int i = 0; i < N; ++i)
        {
            result.state.w(active[k], i) = f[k * N + i];
        }
    }
    for (std::size_t a = 0; a < sizes.size(); ++a)
    {
        for (int i = 0; i < N; ++i)
        {
            result.state.xi(static_cast<int>(a), i) = sizes[a];
        }
    }
    result.iterations = iterations;
    return result;
}

} // namespace r1d
