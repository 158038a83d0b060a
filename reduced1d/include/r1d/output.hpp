// Writing a prediction: layers.csv and profile.csv, written into a fresh
// temporary folder beside the target and then moved into place, so a
// failure leaves nothing half-written (figures: r1d/figures.hpp, in the
// command-line programs only).
#ifndef R1D_OUTPUT_HPP
#define R1D_OUTPUT_HPP

#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "r1d/prediction.hpp"
#include "r1d/stagedOutput.hpp"

namespace r1d
{

void writeLayersCsv(const Prediction& p, std::ostream& os);
void writeProfileCsv(const Prediction& p, std::ostream& os);

// case.csv: key,value rows of the inputs that define the run and the flow
// (theta_deg, depth_m, psd, method, t_end_s, layer_thickness_m, closures,
// surface velocity, flux per width, I_theta), read by the figures.
std::string caseCsv(const Prediction& p);

// Writes layers.csv, profile.csv, case.csv and input_psd.csv into the
// staged result.
void writeOutputs(const Prediction& p, StagedOutput& out);

// "%.12g", with inf spelled out.
std::string csvNumber(double v);

// The stdout summary (method, cells, run time, layer means, conservation).
void printSummary(const Prediction& p, std::ostream& os);

} // namespace r1d

#endif
