// Shared set-up of the calibration tests.
#ifndef R1D_TEST_CALIBRATION_HELPERS_HPP
#define R1D_TEST_CALIBRATION_HELPERS_HPP

#include <string>
#include <vector>

#include "helpers.hpp"
#include "r1d/calibration.hpp"

namespace r1dtest
{

// The paper's PSD with the model m: cells, the largest step [s], the end
// time [s] and the time scheme (the calibration tests' fast runs).
inline r1d::PredictionOptions fastRun(const r1d::ModelParameters& m, int cells,
                                      double maxStep, double tEnd,
                                      r1d::TimeScheme scheme = r1d::PredictionOptions().timeScheme)
{
    r1d::PredictionOptions o;
    o.model = m;
    const seg::Psd psd = paperPsd();
    o.psdDiameterMm = psd.diameters();
    o.psdFraction = psd.fractions();
    o.cells = cells;
    o.timeScheme = scheme;
    o.maxStep = maxStep;
    o.tEnd = tEnd;
    return o;
}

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
