// The reduced1d-calibrate command line and its report (see README.md):
//   reduced1d-calibrate [model flags of reduced1d] --fit c,D [--bound NAME LO HI]
//       --data layers.csv [--velocity velocity.csv] [per-data-set flags] [--data ...]
//       [--sigma-M1 MM] [--sigma-phi X] [--sigma-u M_S] [--fractions] [--out DIR] [--no-plots]
// Flags after a --data (or a --velocity that starts a data set) up to the
// next --data belong to that data set (--theta, --depth, --psd,
// --kinematics, --t-max, --velocity-from, and any other reduced1d model
// flag); flags before the first one are shared by all.
#ifndef R1D_CALIBRATE_COMMAND_HPP
#define R1D_CALIBRATE_COMMAND_HPP

#include <ostream>
#include <string>
#include <vector>

#include "r1d/calibration.hpp"
#include "r1d/stagedOutput.hpp"

namespace r1d
{

struct CalibrateCommandLine
{
    std::vector<DataSet> data;
    CalibrationOptions options;
    std::string outDir;
    std::vector<RunInput> inputs;   // every data file and every data set's --psd/--kinematics
    bool plots = true;
    bool help = false;
    bool version = false;   // --version: print the release (VERSION) and exit
};

// Throws seg::InputError with one line naming the flag or file.
CalibrateCommandLine parseCalibrateCommandLine(const std::vector<std::string>& args,
                                               const std::string& defaultPsd);
std::string calibrateHelpText();

// The model as reduced1d flags and as the function object's dictionary entries.
std::string reduced1dFlags(const ModelParameters& m);
std::string dictionaryEntries(const ModelParameters& m);

void printCalibration(const CalibrationResult& r, const std::vector<DataSet>& data, std::ostream& os);
// fit.csv (parameters), fit_layers.csv, fit_velocity.csv, correlation.csv.
std::vector<std::pair<std::string, std::string>> calibrationFiles(const CalibrationResult& r,
                                                                  const std::vector<DataSet>& data);

} // namespace r1d

#endif
