// Marks et al. (2012) size-conditioned segregation velocity (paper Eqs. 6-10)
#include "seg/segregation.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "seg/errors.hpp"
#include "seg/numberText.hpp"

namespace seg
{

void validate(const SegregationParameters& p)
{
    if (!(p.c > 0.0) || !std::isfinite(p.c))
    {
        throw InputError("segregation: drag coefficient c = " + numberText(p.c)
                         + " s^-2 (expected a finite c > 0)");
    }
    if (!(p.g > 0.0) || !std::isfinite(p.g))
    {
        throw InputError("segregation: gravity g = " + numberText(p.g)
                         + " m/s^2 (expected a finite g > 0)");
    }
    if (!std::isfinite(p.theta))
    {
        throw InputError("segregation: inclination theta is not finite");
    }
}

// Called per cell and node: no validation here (validate() once at set-up).
double segregationVelocityNormal(double gammaDot, double xi, double M1,
                                 const SegregationParameters& p)
{
    return gammaDot * (p.g * std::cos(p.theta) / p.c) * sizeRatioExcess(xi, M1);
}

double segregationVelocityStreamwise(double gammaDot, double xi, double M1,
                                     const SegregationParameters& p)
{
    return gammaDot * (p.g * std::sin(p.theta) / p.c) * sizeRatioExcess(xi, M1);
}

} // namespace seg
