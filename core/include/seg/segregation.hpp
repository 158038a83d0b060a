// Size-conditioned segregation velocity (Marks et al. 2012, paper Eqs. 6-10)
// (the diffusivity closures are in diffusivity.hpp, the other segregation-
// velocity closures in segregationVelocity.hpp).
//
// In the chute frame (x downslope, z normal to the base, pointing up):
//   v_s,x = gammaDot (g sin(theta) / c) (f_c - 1)        (Eq. 7)
//   v_s,z = gammaDot (g cos(theta) / c) (f_c - 1)        (Eq. 8)
//   f_c   = xi / M_1                                      (Eq. 10)
// with c the inter-particle drag coefficient [s^-2] and M_1 the first moment
// of the void-free VDF (M_0 = 1). Larger-than-mean grains move up and
// downstream. Note sum_a phi_a (f_c,a - 1) = 1 - M_0: the net segregation
// flux vanishes only where the weights sum to one.
#ifndef SEG_SEGREGATION_HPP
#define SEG_SEGREGATION_HPP

#include "seg/diffusivity.hpp"

namespace seg
{

struct SegregationParameters
{
    double c;       // drag coefficient [s^-2], > 0
    double g;       // gravity magnitude [m/s^2], > 0
    double theta;   // inclination [rad]
};

// Throws InputError unless c > 0 and g > 0 (finite).
void validate(const SegregationParameters& p);

// f_c - 1 = xi / M1 - 1
inline double sizeRatioExcess(double xi, double M1) { return xi / M1 - 1.0; }

// Eq. 8 (normal, positive up) and Eq. 7 (downslope) components [m/s].
double segregationVelocityNormal(double gammaDot, double xi, double M1,
                                 const SegregationParameters& p);
double segregationVelocityStreamwise(double gammaDot, double xi, double M1,
                                     const SegregationParameters& p);

} // namespace seg

#endif
