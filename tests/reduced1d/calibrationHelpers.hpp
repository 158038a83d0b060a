// Shared set-up of the calibration tests.
#ifndef R1D_TEST_CALIBRATION_HELPERS_HPP
#define R1D_TEST_CALIBRATION_HELPERS_HPP

#include <string>
#include <vector>

#include "r1d/calibration.hpp"

namespace r1dtest
{

// Options fitting the named parameters (their default bounds).
inline r1d::CalibrationOptions fitting(const std::vector<std::string>& names)
{
    r1d::CalibrationOptions o;
    for (const std::string& n : names)
    {
        o.parameters.push_back(r1d::parameterSpec(n));
    }
    return o;
}

// Whether any of the lines holds text.
inline bool anyContains(const std::vector<std::string>& lines, const std::string& text)
{
    for (const std::string& l : lines)
    {
        if (l.find(text) != std::string::npos)
        {
            return true;
        }
    }
    return false;
}

} // namespace r1dtest

#endif
