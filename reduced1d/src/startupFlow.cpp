#include "r1d/startupFlow.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "seg/errors.hpp"

namespace r1d
{

namespace
{

// Below this shear rate the tangent of the partially regularised law is
// evaluated here (it is infinite at gammaDot = 0); the stress itself is not
// regularised, except in a step that does not converge without (advance).
constexpr double gammaDotMin = 1e-3;   // [1/s]
// Width of the sign regularisation of such a step: tau gammaDot /
// sqrt(gammaDot^2 + w^2), a relative change of w^2 / (2 gammaDot^2), 5e-7
// at 1 /s.
constexpr double signWidth = 1e-3;     // [1/s]
constexpr int maxNewton = 60;
constexpr double newtonTolerance = 1e-11;

} // namespace

double MuIRheology::stress(double gammaDot, double p, double d, double& slope) const
{
    const double scale = d / std::sqrt(p / rhoP_);   // I / gammaDot
    const double I = gammaDot * scale;
    const double Ir = std::max(gammaDot, gammaDotMin) * scale;
    slope = p * law_.dmudI(Ir) * scale;
    return law_.mu(I) * p;
}

StartupFlow::StartupFlow(const seg::ChuteParameters& chute, const Rheology& rheology, int cells)
    : chute_(chute), rheology_(rheology), N_(cells), dz_(chute.depth / cells),
      rhoB_(chute.phi * chute.rhoP), u_(cells, 0.0), uOld_(cells), p_(cells + 1), tau_(cells + 1),
      slope_(cells + 1), a_(cells), b_(cells), c_(cells), r_(cells),
      delta_(cells), trial_(cells)
{
    if (cells < 2)
    {
        throw seg::InputError("startup flow: expected at least 2 cells");
    }
    for (int j = 0; j <= N_; ++j)
    {
        p_[j] = rhoB_ * chute.g * std::cos(chute.theta) * (chute.depth - j * dz_);
    }
}

double StartupFlow::faceShearRate(int j) const
{
    if (j <= 0)
    {
        return u_[0] / (0.5 * dz_);
    }
    if (j >= N_)
    {
        j = N_ - 1;
    }
    return (u_[j] - u_[j - 1]) / dz_;
}

double StartupFlow::shearRate(double z) const
{
    const double x = std::min(std::max(z / dz_, 0.0), static_cast<double>(N_));
    const int j = std::min(static_cast<int>(x), N_ - 1);
    const double s = x - j;
    return std::fabs((1.0 - s) * faceShearRate(j) + s * faceShearRate(j + 1));
}

double StartupFlow::velocityAt(double z) const
{
    if (z <= 0.5 * dz_)
    {
        return u_[0] * std::max(z, 0.0) / (0.5 * dz_);
    }
    const double x = z / dz_ - 0.5;   // centre index coordinate
    if (x >= N_ - 1)
    {
        return u_[N_ - 1] + (x - (N_ - 1)) * dz_ * faceShearRate(N_ - 1);
    }
    const int i = static_cast<int>(x);
    const double s = x - i;
    return (1.0 - s) * u_[i] + s * u_[i + 1];
}

double StartupFlow::residual(double dt, const std::vector<double>& d, const std::vector<double>& u,
                             bool regularised)
{
    const double drive = rhoB_ * chute_.g * std::sin(chute_.theta);
    const double inertia = rhoB_ / dt;
    // face stresses and tangents (face N: the free surface, tau = 0)
    for (int j = 0; j < N_; ++j)
    {
        const double gd = j == 0 ? u[0] / (0.5 * dz_) : (u[j] - u[j - 1]) / dz_;
        const double dFace = j == 0 ? d[0] : 0.5 * (d[j - 1] + d[j]);
        double slope;
        double t = rheology_.stress(std::fabs(gd), p_[j], dFace, slope);
        if (regularised)
        {
            // t rises over signWidth, not over a vanishing shear rate
            const double root = std::sqrt(gd * gd + signWidth * signWidth);
            const double sign = std::fabs(gd) / root;
            slope = slope * sign + t * signWidth * signWidth / (root * root * root);
            t *= sign;
        }
        tau_[j] = gd < 0.0 ? -t : t;
        slope_[j] = slope;
    }
    tau_[N_] = 0.0;
    slope_[N_] = 0.0;
    double norm = 0.0;
    for (int i = 0; i < N_; ++i)
    {
        // R_i = rho_b (u_i - u_i^n)/dt - rho_b g sin(theta) - (tau_{i+1} - tau_i)/dz
        r_[i] = inertia * (u[i] - uOld_[i]) - drive - (tau_[i + 1] - tau_[i]) / dz_;
        norm += r_[i] * r_[i];
    }
    return norm;
}

bool StartupFlow::tryStep(double dt, const std::vector<double>& d, bool regularised)
{
    const double inertia = rhoB_ / dt;
    double norm = residual(dt, d, u_, regularised);
    for (int it = 0; it < maxNewton; ++it)
    {
        ++iterations_;
        double uMax = 0.0;
        for (int i = 0; i < N_; ++i)
        {
            const double kDown = (i == 0 ? 2.0 : 1.0) * slope_[i] / (dz_ * dz_);
            const double kUp = slope_[i + 1] / (dz_ * dz_);
            a_[i] = i > 0 ? -kDown : 0.0;
            b_[i] = inertia + kDown + kUp;
            c_[i] = i + 1 < N_ ? -kUp : 0.0;
            delta_[i] = -r_[i];
            uMax = std::max(uMax, std::fabs(u_[i]));
        }
        // Thomas
        for (int i = 1; i < N_; ++i)
        {
            const double m = a_[i] / b_[i - 1];
            b_[i] -= m * c_[i - 1];
            delta_[i] -= m * delta_[i - 1];
        }
        delta_[N_ - 1] /= b_[N_ - 1];
        for (int i = N_ - 2; i >= 0; --i)
        {
            delta_[i] = (delta_[i] - c_[i] * delta_[i + 1]) / b_[i];
        }
        // backtracking line search on |R|^2: the stress of the partially
        // regularised law rises steeply near gammaDot = 0 (like a yield
        // stress), where full Newton steps can cycle
        double step = 1.0, trialNorm = 0.0, change = 0.0;
        for (int k = 0; k < 30; ++k, step *= 0.5)
        {
            change = 0.0;
            for (int i = 0; i < N_; ++i)
            {
                trial_[i] = u_[i] + step * delta_[i];
                change = std::max(change, std::fabs(step * delta_[i]));
            }
            trialNorm = residual(dt, d, trial_, regularised);
            if (trialNorm <= (1.0 - 1e-4 * step) * norm || change <= newtonTolerance * (uMax + chute_.g * dt))
            {
                break;
            }
        }
        if (!std::isfinite(trialNorm))
        {
            return false;
        }
        u_.swap(trial_);
        norm = trialNorm;
        if (change <= newtonTolerance * (uMax + chute_.g * dt))
        {
            return true;
        }
    }
    return false;
}

void StartupFlow::stepWithin(double dt, const std::vector<double>& d, int depth, bool regularised)
{
    const std::vector<double> start = u_;
    uOld_ = start;
    if (tryStep(dt, d, regularised))
    {
        return;
    }
    if (depth >= 30)
    {
        std::ostringstream os;
        os << "startup flow: the momentum balance did not converge down to a step of " << dt
           << " s (check --theta, --mu-s, --mu-2, --I0)";
        throw seg::InputError(os.str());
    }
    u_ = start;
    stepWithin(0.5 * dt, d, depth + 1, regularised);
    stepWithin(0.5 * dt, d, depth + 1, regularised);
}

void StartupFlow::advance(double dt, const std::vector<double>& dCell)
{
    if (!(dt > 0.0 && std::isfinite(dt)) || static_cast<int>(dCell.size()) != N_)
    {
        throw seg::InputError("startup flow: expected a step > 0 and one diameter per cell");
    }
    const std::vector<double> start = u_;
    try
    {
        stepWithin(dt, dCell, 0, false);
    }
    catch (const seg::InputError&)
    {
        // From a bed at rest every shear rate is 0, where the stress rises
        // from 0 to about mu_s p within a vanishing shear rate (the partially
        // regularised law; a jump between -mu_s p and +mu_s p for a law with
        // mu(0) = mu_s): for steps of about 2e-4 s and below Newton then
        // finds no step that lowers the residual, at any step length, and
        // halving the step makes it worse. The same step with the sign
        // regularised over signWidth converges; later steps have the law's
        // stress again, and a run whose steps all converge without it is
        // unchanged to the last bit.
        u_ = start;
        stepWithin(dt, dCell, 0, true);
        ++regularisedSteps_;
    }
    time_ += dt;
}

} // namespace r1d
