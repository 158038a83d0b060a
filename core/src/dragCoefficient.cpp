// Drag-coefficient closures (see the header).
#include "seg/dragCoefficient.hpp"

#include <algorithm>
#include <cmath>

#include "seg/errors.hpp"
#include "seg/numberText.hpp"

namespace seg
{

namespace
{

void requirePositive(double v, const std::string& what, const std::string& unit)
{
    if (!(v > 0.0) || !std::isfinite(v))
    {
        throw InputError("drag coefficient: " + what + " = " + numberText(v)
                         + unit + " (expected a finite value > 0)");
    }
}

void requireFinite(double v, const std::string& what)
{
    if (!std::isfinite(v))
    {
        throw InputError("drag coefficient: " + what + " = " + numberText(v)
                         + " (expected a finite value)");
    }
}

} // namespace

std::vector<std::string> DragCoefficientModel::typeNames()
{
    return {"constant", "power"};
}

ConstantDragCoefficient::ConstantDragCoefficient(double c0) : c0_(c0)
{
    requirePositive(c0, "c", " s^-2");
}

PowerDragCoefficient::PowerDragCoefficient(const PowerDragParameters& p) : p_(p)
{
    requirePositive(p.c0, "c0", " s^-2");
    requirePositive(p.p0, "p0", " Pa");
    requireFinite(p.betaP, "betaP");
    requirePositive(p.Ir, "Ir", "");
    requireFinite(p.betaI, "betaI");
    requirePositive(p.pMin, "pMin", " Pa");
    requirePositive(p.IMin, "IMin", "");
}

double PowerDragCoefficient::operator()(double p, double I) const
{
    double c = p_.c0;
    if (p_.betaP != 0.0)
    {
        c *= std::pow(std::max(p, p_.pMin)/p_.p0, p_.betaP);
    }
    if (p_.betaI != 0.0)
    {
        c *= std::pow(std::max(I, p_.IMin)/p_.Ir, p_.betaI);
    }
    return c;
}

} // namespace seg
