// Diffusivity closures (see the header).
#include "seg/diffusivity.hpp"

#include <cmath>

#include "seg/errors.hpp"
#include "seg/numberText.hpp"

namespace seg
{

namespace
{

void requireNonNegative(double v, const std::string& what, const std::string& unit)
{
    if (!(v >= 0.0) || !std::isfinite(v))
    {
        throw InputError("diffusivity: " + what + " = " + numberText(v) + unit
                         + " (expected a finite value >= 0)");
    }
}

} // namespace

std::vector<std::string> Diffusivity::typeNames()
{
    return {"constant", "shearScaled"};
}

Diffusivity Diffusivity::constant(double D0)
{
    requireNonNegative(D0, "D0", " m^2/s");
    return Diffusivity(false, 0.0, D0);
}

Diffusivity Diffusivity::shearScaled(double a, double D0)
{
    requireNonNegative(a, "shear-scaled coefficient a", "");
    requireNonNegative(D0, "floor D0", " m^2/s");
    return Diffusivity(true, a, D0);
}

} // namespace seg
