// Figures of the command-line programs (reduced1d, reduced1d-bench): a
// plotting script run by the system's python. Not part of the reduced1d
// library, which computes and writes CSV files only.
#ifndef R1D_FIGURES_HPP
#define R1D_FIGURES_HPP

#include <string>

namespace r1d
{

// Runs "python script dir"; returns an empty string on success or the
// one-line reason why no figures were made.
std::string makeFigures(const std::string& python, const std::string& script,
                        const std::string& dir);

} // namespace r1d

#endif
