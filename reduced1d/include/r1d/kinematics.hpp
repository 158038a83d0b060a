// A measured velocity field u(z, t) for `reduced1d --kinematics FILE`: the
// shear rate that drives segregation and sets a shear-scaled diffusivity is
// taken from it, so that the segregation closures can be calibrated apart
// from the rheology (the approach of Fan et al. 2014, who measure the
// kinematics in DEM).
//
// File: CSV with header columns t_s,z_m,u_m_s (others, e.g. the DEM's
// solid_fraction, are ignored), rows grouped by time: times >= 0 and
// non-decreasing, z [m] from the base strictly increasing within a time, at
// least two points per time. Rows whose u is nan (empty DEM bins) are
// skipped. Depth: the largest z of the file unless given (--depth); a
// --depth beyond the largest z or not above the smallest is an error.
//
// Interpolation: at each stored time the shear rate is the slope of the
// piecewise-linear u(z) between neighbouring points, placed at their
// midpoint and interpolated linearly in z between midpoints (held constant
// below the first and above the last midpoint); in time linearly between
// the stored times, held before the first and after the last. |du/dz| is
// used (segregation depends on the shear magnitude).
//
// Reference: Fan, Y., Schlick, C.P., Umbanhowar, P.B., Ottino, J.M.,
// Lueptow, R.M. (2014). Modelling size segregation of granular materials:
// the roles of segregation, advection and diffusion. J. Fluid Mech. 741,
// 252-279.
#ifndef R1D_KINEMATICS_HPP
#define R1D_KINEMATICS_HPP

#include <string>
#include <vector>

namespace r1d
{

class Kinematics
{
public:
    // Throws seg::InputError naming the file, line and what was expected.
    static Kinematics readCsv(const std::string& path);

    // From profiles in memory (times ascending, z strictly ascending each).
    Kinematics(const std::vector<double>& times,
               const std::vector<std::vector<double>>& z,
               const std::vector<std::vector<double>>& u,
               const std::string& source = "kinematics");

    const std::string& source() const { return source_; }
    double depth() const { return depth_; }      // the largest z [m]
    double lowestPoint() const { return zMin_; }  // the smallest z [m]

    // Throws seg::InputError naming `flag` and the file's range of z when a
    // bed of this depth is not covered by the data: deeper than the largest
    // z (the shear above it would be the last slope held, made up) or not
    // above the smallest z (the whole bed extrapolated below the data).
    void requireDepth(double depth, const std::string& flag) const;
    double firstTime() const { return t_.front(); }
    double lastTime() const { return t_.back(); }
    std::size_t times() const { return t_.size(); }

    double shearRate(double z, double t) const;   // |du/dz| [1/s]
    double velocity(double z, double t) const;    // u [m/s]

private:
    double interpolate(double z, double t, bool shear) const;
    double atTime(std::size_t k, double z, bool shear) const;

    std::string source_;
    std::vector<double> t_;
    std::vector<std::vector<double>> z_, u_, zMid_, slope_;
    double depth_;
    double zMin_;
};

} // namespace r1d

#endif
