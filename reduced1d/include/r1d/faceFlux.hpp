// Zero-sum, monotone face fluxes of the segregation-remixing equation.
//
// At an interior face between cells L (below) and R (above) each member a
// has the drift velocity V_a = g_d xi_a,f - U with g_d the drift factor at
// the face (see model.hpp) and U a face "mixture velocity". Its flux is the
// Scharfetter-Gummel (exponentially fitted) flux
//     F_a = (D/dz) [ B(-P_a) phi_a,L - B(P_a) phi_a,R ],   P_a = V_a dz / D,
// with the Bernoulli function B(x) = x / (exp(x) - 1); for D = 0 it is the
// upwind flux. Both coefficients are >= 0, so an implicit step is an
// M-matrix (monotone, positivity preserving) for any time step.
//
// The continuous model has U = g_d M1, for which sum_a phi_a v_a = 0. The
// discrete counterpart chosen here: U is the root of sum_a F_a(U) = 0, so
// the face fluxes of all members sum to zero exactly (M0 stays 1). With U
// so chosen, a zero-flux steady state has phi_a,R / phi_a,L = exp(P_a): the
// exponential family f_a ~ C_a exp(xi_a psi(z)) that the steady solver
// (steadySolver.hpp) computes directly.
#ifndef R1D_FACE_FLUX_HPP
#define R1D_FACE_FLUX_HPP

namespace r1d
{

// std::fmax(a, b) inlined (the library call is a few per cent of a
// transient run): the larger, the one that is not NaN if one is, and b for
// equal values (+0 and -0), bit for bit the x86-64 libm's (maxsd).
inline double larger(double a, double b)
{
    return a > b ? a : (b == b ? b : a);
}

// B(x) = x / expm1(x) and B'(x), stable for all x.
void bernoulli(double x, double& B, double& dB);

// Coefficients of F = A phi_L - Bc phi_R for velocity V, diffusivity D,
// spacing dz; dA, dBc are the derivatives with respect to V.
void faceCoefficients(double V, double D, double dz,
                      double& A, double& Bc, double& dA, double& dBc);

// Face coefficients of n members for drift factor g and face sizes xiFace,
// with the mixture velocity U updated by Newton iterations (warm-started
// with the value passed in) towards sum_a F_a = 0; at most maxIterations
// iterations, fewer when |dU| <= tolerance (|U| + max_a |g xi_a|). Writes
// A, Bc of the last evaluated U (before the final, converged update).
// Needs 2n doubles of workspace. Uses
// exp(P_a) = exp(q xi_a) exp(-U dz / D), q = g dz / D: n exponentials per
// face and one per iteration.
void faceMixtureCoefficients(int n, double g, const double* xiFace,
                             const double* phiL, const double* phiR,
                             double D, double dz, int maxIterations, double tolerance,
                             double& U, double* A, double* Bc, double* work);

} // namespace r1d

#endif
