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

// A result folder built beside its target (DIR.tmp-PID) and swapped in
// whole by commit(): an earlier result in DIR is replaced at once (atomic
// rename exchange) or not at all; without commit() (an error) the staging
// folder is removed. The constructor refuses a DIR holding anything but
// regular .csv/.png files (a subfolder, a link: the user's, not an earlier
// result). A trailing slash in DIR is accepted. Errors: seg::InputError
// naming flag and DIR.
class StagedOutput
{
public:
    StagedOutput(const std::string& dir, const std::string& flag);
    ~StagedOutput();
    StagedOutput(const StagedOutput&) = delete;
    StagedOutput& operator=(const StagedOutput&) = delete;
    // the staging folder (figures are drawn into it before commit)
    const std::string& path() const { return staging_; }
    const std::string& target() const { return dir_; }
    void write(const std::string& name, const std::string& content);
    void commit();

private:
    std::string dir_, flag_, staging_;
    bool committed_;
};

// case.csv: key,value rows of the inputs that define the run and the flow
// (theta_deg, depth_m, psd, method, t_end_s, layer_thickness_m, closures,
// surface velocity, flux per width, I_theta), read by the figures.
std::string caseCsv(const Prediction& p);

// Writes layers.csv, profile.csv, case.csv and input_psd.csv into the
// staged result.
void writeOutputs(const Prediction& p, StagedOutput& out);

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
