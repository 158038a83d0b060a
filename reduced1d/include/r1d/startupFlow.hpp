// The 1D momentum balance of a bed on an incline set flowing from rest
// (`reduced1d --flow startup`):
//     rho_b du/dt = rho_b g sin(theta) + d tau / dz,   0 < z < H,
//     u(0, t) = 0 (no slip at the base),  tau(H, t) = 0 (free surface),
//     u(z, 0) = 0,
// with rho_b = phi rho_p the bulk density, the lithostatic pressure
// p = rho_b g cos(theta) (H - z) and the shear stress tau(gammaDot, p, d) of
// a rheology: the mu(I) law, tau = mu(I) p, I = d gammaDot / sqrt(p / rho_p),
// in the partially regularised form of Barker & Gray (2017)
// (core/include/seg/muI.hpp), which makes the problem well posed down to
// I -> 0 (and has mu(0) = 0: a bed at rest on a slope starts to move); or,
// for tests, a Newtonian stress tau = eta gammaDot.
//
// Discretisation: u at the cell centres of the reduced1d grid, tau at the
// faces from the two-point shear rate (u_0 / (dz/2) at the base), backward
// Euler in time, Newton iterations on the nonlinear stress with the exact
// tangent d tau / d gammaDot (evaluated at max(gammaDot, gammaDotMin) where
// the partially regularised law's tangent is infinite at gammaDot = 0) and
// a backtracking line search on the residual norm; a step whose Newton
// iteration does not converge is redone as two half steps, and a step that
// does not converge down to 2^-30 of it is redone with the stress's sign
// regularised, tau gammaDot / sqrt(gammaDot^2 + w^2) with w = 1e-3 /s (at
// rest the stress rises from 0 to about mu_s p within a vanishing shear
// rate: the first steps from rest of about 2e-4 s and below; a relative
// change of 5e-7 at 1 /s).
// At long times the solution is the steady Bagnold profile of the same law
// (seg::BagnoldFlow), to the O(dz^1.5) error of the discrete shear near the
// free surface, where gammaDot ~ sqrt(H - z).
//
// References:
//   Barker, T., Gray, J.M.N.T. (2017). Partial regularisation of the
//   incompressible mu(I)-rheology for granular flow. J. Fluid Mech. 828,
//   5-32.
//   Jop, P., Forterre, Y., Pouliquen, O. (2006). A constitutive law for
//   dense granular flows. Nature 441, 727-730.
#ifndef R1D_STARTUP_FLOW_HPP
#define R1D_STARTUP_FLOW_HPP

#include <vector>

#include "seg/bagnold.hpp"
#include "seg/muI.hpp"

namespace r1d
{

class Rheology
{
public:
    virtual ~Rheology() {}
    // Shear stress [Pa] at shear rate gammaDot >= 0 [1/s], pressure p > 0
    // [Pa] and mean diameter d [m]; slope = d tau / d gammaDot.
    virtual double stress(double gammaDot, double p, double d, double& slope) const = 0;
};

class MuIRheology : public Rheology
{
public:
    MuIRheology(const seg::MuILaw& law, double rhoP) : law_(law), rhoP_(rhoP) {}
    double stress(double gammaDot, double p, double d, double& slope) const;

private:
    seg::MuILaw law_;
    double rhoP_;
};

class NewtonianRheology : public Rheology
{
public:
    explicit NewtonianRheology(double eta) : eta_(eta) {}
    double stress(double gammaDot, double, double, double& slope) const
    {
        slope = eta_;
        return eta_ * gammaDot;
    }

private:
    double eta_;
};

class StartupFlow
{
public:
    // The rheology must outlive the flow. cells >= 2.
    StartupFlow(const seg::ChuteParameters& chute, const Rheology& rheology, int cells);

    // Advance by dt > 0 with the mean diameter d [m] of every cell (the
    // mu(I) law's inertial number uses it; a Newtonian stress ignores it).
    // Throws seg::InputError when even 2^-30 dt does not converge, with the
    // law's stress and with its sign regularised.
    void advance(double dt, const std::vector<double>& dCell);

    double time() const { return time_; }
    int cells() const { return N_; }
    // Cell-centre velocities [m/s].
    const std::vector<double>& velocity() const { return u_; }
    // u(z): linear between the base (u = 0) and the cell centres; above the
    // top centre extrapolated with the shear rate of the top interior face.
    double velocityAt(double z) const;
    // Shear rate at face j = 0..N (N: the surface, that of face N - 1).
    double faceShearRate(int j) const;
    // Shear rate at z: linear between faces.
    double shearRate(double z) const;
    // Newton iterations and step halvings so far.
    long iterations() const { return iterations_; }
    // Steps solved with the stress's sign regularised so far.
    long regularisedSteps() const { return regularisedSteps_; }

private:
    // regularised: the stress's sign regularised over signWidth (advance)
    bool tryStep(double dt, const std::vector<double>& dCell, bool regularised);
    // |R|^2 of the backward-Euler residual at u (fills r_, tau_, slope_).
    double residual(double dt, const std::vector<double>& dCell, const std::vector<double>& u,
                    bool regularised);
    void stepWithin(double dt, const std::vector<double>& dCell, int depth, bool regularised);

    seg::ChuteParameters chute_;
    const Rheology& rheology_;
    int N_;
    double dz_;
    double rhoB_;
    double time_ = 0.0;
    long iterations_ = 0;
    long regularisedSteps_ = 0;
    std::vector<double> u_, uOld_, p_, tau_, slope_, a_, b_, c_, r_, delta_, trial_;
};

} // namespace r1d

#endif
