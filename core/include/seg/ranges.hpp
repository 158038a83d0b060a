// The admissible range of every closure and material parameter, in one
// table shared by reduced1d's command line and the OpenFOAM adapters
// (lib/segregationClosures, lib/viscosityModels/muI): both accept and
// refuse the same values. A range is where the parameter still means what
// the model assumes (a dense granular flow of grains on Earth-like scales);
// each entry says why its bounds are where they are.
#ifndef SEG_RANGES_HPP
#define SEG_RANGES_HPP

#include <string>
#include <vector>

namespace seg
{

struct ParameterRange
{
    const char* name;        // the function object's / muI's entry name: "D", "muS", ...
    const char* what;        // "a diffusivity"
    const char* unit;        // "m^2/s", "" for dimensionless
    double lower;            // inclusive bounds
    double upper;
    const char* reason;      // why the bounds: the physics past them
};

// The table, one entry per parameter (names unique).
const std::vector<ParameterRange>& parameterRanges();

// The entry named `name`; throws std::logic_error for an unknown name (a
// programming error, not an input error).
const ParameterRange& parameterRange(const std::string& name);

// "" when value is finite and within the range of `name`, else the reason:
// "expected a diffusivity in [0, 1] m^2/s: ...".
std::string rangeViolation(const std::string& name, double value);

// Throws InputError "<label> <value>: expected ... in [lo, hi] unit: reason"
// when value is outside the range of `name`; label defaults to the name
// (reduced1d passes its flag, "--D"; the adapters "Entry 'D'").
void checkRange(const std::string& name, double value, const std::string& label = "");

// The range as text: "[0, 1] m^2/s".
std::string rangeText(const ParameterRange& r);

} // namespace seg

#endif
