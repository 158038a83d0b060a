#include "r1d/faceFlux.hpp"

#include <cmath>

namespace r1d
{

void bernoulli(double x, double& B, double& dB)
{
    const double ax = std::fabs(x);
    if (ax < 1e-5)
    {
        // Taylor series: the direct formula loses digits to cancellation
        B = 1.0 - 0.5 * x + x * x / 12.0;
        dB = -0.5 + x / 6.0;
    }
    else if (x > 700.0)
    {
        const double e = std::exp(-x);
        B = x * e;
        dB = (1.0 - x) * e;
    }
    else if (x < -700.0)
    {
        B = -x;
        dB = -1.0;
    }
    else
    {
        const double em1 = std::expm1(x);
        B = x / em1;
        dB = (em1 - x * (em1 + 1.0)) / (em1 * em1);
    }
}

void faceCoefficients(double V, double D, double dz,
                      double& A, double& Bc, double& dA, double& dBc)
{
    if (D == 0.0)
    {
        A = V > 0.0 ? V : 0.0;
        Bc = V < 0.0 ? -V : 0.0;
        // at the kink V = 0 both one-sided slopes count, so that the Newton
        // iteration for U never sees a zero slope there and stalls
        dA = V >= 0.0 ? 1.0 : 0.0;
        dBc = V <= 0.0 ? -1.0 : 0.0;
        return;
    }
    const double P = V * dz / D;
    double B, dB;
    bernoulli(P, B, dB);
    // B(-P) = B(P) + P and B'(-P) = -B'(P) - 1: one exponential per face
    const double k = D / dz;
    A = k * (B + P);
    Bc = k * B;
    dA = dB + 1.0;     // d/dV [k B(-P)] = -B'(-P)
    dBc = dB;          // d/dV [k B(P)]  = B'(P)
}

namespace
{

// B(P) and B'(P) from e = exp(P) computed elsewhere (P moderate).
inline void bernoulliFromExp(double P, double e, double& B, double& dB)
{
    if (std::fabs(P) < 1e-5)
    {
        B = 1.0 - 0.5 * P + P * P / 12.0;
        dB = -0.5 + P / 6.0;
        return;
    }
    const double em1 = e - 1.0;
    const double inv = 1.0 / em1;
    B = P * inv;
    dB = (em1 - P * e) * inv * inv;
}

} // namespace

void faceMixtureCoefficients(int n, double g, const double* xiFace,
                             const double* phiL, const double* phiR,
                             double D, double dz, int maxIterations, double tolerance,
                             double& U, double* A, double* Bc, double* work)
{
    double scale = 0.0;
    for (int a = 0; a < n; ++a)
    {
        scale = larger(scale, std::fabs(g * xiFace[a]));
    }
    const double k = D > 0.0 ? D / dz : 0.0;
    const double q = D > 0.0 ? g * dz / D : 0.0;
    // factorised exponentials unless a Peclet number is too large for them
    const bool factorised = D > 0.0 && std::fabs(q) * scale / std::fmax(std::fabs(g), 1e-300) < 300.0;
    double* E = work;
    if (factorised)
    {
        // equally spaced sizes (sieve classes usually are): a geometric
        // sequence, two exponentials instead of n
        bool spaced = n > 2;
        const double step = n > 1 ? xiFace[1] - xiFace[0] : 0.0;
        for (int a = 2; a < n && spaced; ++a)
        {
            spaced = std::fabs(xiFace[a] - xiFace[a - 1] - step) <= 1e-12 * xiFace[a];
        }
        if (spaced)
        {
            E[0] = std::exp(q * xiFace[0]);
            const double ratio = std::exp(q * step);
            for (int a = 1; a < n; ++a)
            {
                E[a] = E[a - 1] * ratio;
            }
        }
        else
        {
            for (int a = 0; a < n; ++a)
            {
                E[a] = std::exp(q * xiFace[a]);
            }
        }
    }
    for (int it = 0;; ++it)
    {
        double F = 0.0;
        double dFdU = 0.0;
        const double u = D > 0.0 ? U * dz / D : 0.0;
        const bool useE = factorised && std::fabs(u) < 300.0;
        const double eu = useE ? std::exp(-u) : 0.0;
        for (int a = 0; a < n; ++a)
        {
            double dA, dBc;
            if (useE)
            {
                const double P = q * xiFace[a] - u;
                double B, dB;
                bernoulliFromExp(P, E[a] * eu, B, dB);
                A[a] = k * (B + P);
                Bc[a] = k * B;
                dA = dB + 1.0;
                dBc = dB;
            }
            else
            {
                faceCoefficients(g * xiFace[a] - U, D, dz, A[a], Bc[a], dA, dBc);
            }
            F += A[a] * phiL[a] - Bc[a] * phiR[a];
            dFdU -= dA * phiL[a] - dBc * phiR[a];
        }
        if (it == maxIterations || !(dFdU < 0.0))
        {
            return;
        }
        const double dU = -F / dFdU;
        U += dU;
        if (std::fabs(dU) <= tolerance * (std::fabs(U) + scale))
        {
            // converged: the coefficients of the previous iterate are kept
            // (their flux sum is off by O(dU), which the M0 correction
            // absorbs and which vanishes at a steady state, where dU = 0)
            return;
        }
    }
}

} // namespace r1d
