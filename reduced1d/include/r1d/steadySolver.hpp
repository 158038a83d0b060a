// Direct solution of the t -> infinity state of the class-resolved scheme.
//
// At a steady state with zero flux at the base, every face flux of every
// member vanishes. With the exponentially fitted fluxes of faceFlux.hpp that
// means phi_a,R / phi_a,L = exp(xi_a dpsi - dz U / D) at each face, with
// dpsi = dz g_d(z_f, M1_f) / D. Since sum_a phi_a = 1 in every cell, the
// state is a softmax in one scalar potential psi_i per cell:
//     phi_a,i = C_a exp(xi_a psi_i) / sum_b C_b exp(xi_b psi_b),
//     psi_0 = 0,  psi_{i+1} = psi_i + (dz / D) g_d(z_{i+1}, (M1_i + M1_{i+1}) / 2).
// The unknowns reduce to the K constants C_a (one redundant), fixed by the
// total volume of each class, sum_i phi_a,i dz = H X_a. Solved by Newton on
// log C_a with the exact Jacobian (forward sensitivities of the psi march;
// each psi_{i+1} is a safeguarded scalar Newton solve) and a line search. Everything
// is evaluated in log space, so D -> 0 (Peclet numbers of 1e5 and more) is
// finite. D = 0 has no steady state of this form: InputError.
// Restricted to the marks2012 closure (linear size potential) with a
// constant D under the steady Bagnold flow (any drag coefficient: in the
// steady flow c depends on z only and is part of the tabulated drift); the
// other closures have a softmax in f(xi_a) psi whose drift depends on other
// moments than M1, and a shear-scaled D makes dz / D depend on M1: for them
// solve() throws InputError and a long transient run gives the steady state.
#ifndef R1D_STEADY_SOLVER_HPP
#define R1D_STEADY_SOLVER_HPP

#include <vector>

#include "r1d/grid.hpp"
#include "r1d/model.hpp"
#include "r1d/population.hpp"

namespace r1d
{

struct SteadyResult
{
    Population state;
    int iterations = 0;
    double residual = 0.0;    // max_a |log(total_a / target_a)|
    std::vector<double> potential;   // psi_i
};

class SteadySolver
{
public:
    SteadySolver(const ChuteModel& model, const Grid& grid);

    // sizes xi_a [mm] (distinct), fractions X_a >= 0 (sum 1). Members with
    // X_a = 0 get phi = 0. Throws seg::InputError if D = 0 or the Newton
    // iteration does not converge (naming the residual).
    SteadyResult solve(const std::vector<double>& sizes,
                       const std::vector<double>& fractions,
                       double tolerance = 1e-13, int maxIterations = 200) const;

private:
    const ChuteModel& model_;
    Grid grid_;
};

} // namespace r1d

#endif
