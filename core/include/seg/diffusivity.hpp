// Diffusivity closures of the remixing flux -D grad(phi_a) (paper Eq. 11):
//
//   constant      D = D0                          (the paper's, D0 >= 0)
//   shearScaled   D = a gammaDot d^2 + D0         (Utter & Behringer 2004;
//                 a >= 0 dimensionless, d the local mean diameter M1/M0,
//                 D0 >= 0 an optional floor, 0 by default)
//
// D is the same for every size class, which keeps the DQMOM sources of
// Eq. 18 those of a size-independent diffusivity at every point.
//
// References:
//   Utter, B., Behringer, R.P. (2004). Self-diffusion in dense granular
//   shear flows. Phys. Rev. E 69, 031308.
//   Volpato et al. CFD-PBE coupled model for size-driven segregation in
//   polydisperse granular flows (the project's specification).
#ifndef SEG_DIFFUSIVITY_HPP
#define SEG_DIFFUSIVITY_HPP

#include <string>
#include <vector>

namespace seg
{

class Diffusivity
{
public:
    // Throw InputError naming the parameter unless finite and >= 0.
    static Diffusivity constant(double D0);
    static Diffusivity shearScaled(double a, double D0 = 0.0);

    // D [m^2/s] at shear rate gammaDot [1/s] and mean diameter d [m].
    double operator()(double gammaDot, double d) const
    {
        return shear_ ? a_ * gammaDot * d * d + floor_ : floor_;
    }
    std::string name() const { return shear_ ? "shearScaled" : "constant"; }
    bool isShearScaled() const { return shear_; }
    bool isZero() const { return a_ == 0.0 && floor_ == 0.0; }
    // a for shearScaled, D0 for constant
    double coefficient() const { return shear_ ? a_ : floor_; }
    double floor() const { return floor_; }

    static std::vector<std::string> typeNames();

private:
    Diffusivity(bool shear, double a, double D0) : shear_(shear), a_(a), floor_(D0) {}
    bool shear_;
    double a_;
    double floor_;
};

} // namespace seg

#endif
