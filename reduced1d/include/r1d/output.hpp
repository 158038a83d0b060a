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

namespace r1d
{

void writeLayersCsv(const Prediction& p, std::ostream& os);
void writeProfileCsv(const Prediction& p, std::ostream& os);

// Writes both CSVs into dir (created if missing; existing files of the same
// names replaced). Throws seg::InputError naming the path on failure.
void writeOutputs(const Prediction& p, const std::string& dir);

// Writes the (name, content) files into dir through a temporary folder
// beside it (nothing written on failure); flag names the option in errors.
void writeFilesAtomically(const std::string& dir,
                          const std::vector<std::pair<std::string, std::string>>& files,
                          const std::string& flag);

// "%.12g", with inf spelled out.
std::string csvNumber(double v);

// The stdout summary (method, cells, run time, layer means, conservation).
void printSummary(const Prediction& p, std::ostream& os);

} // namespace r1d

#endif
