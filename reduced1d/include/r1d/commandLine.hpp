// Command-line parsing of reduced1d: every flag, its unit, default and range.
#ifndef R1D_COMMAND_LINE_HPP
#define R1D_COMMAND_LINE_HPP

#include <memory>
#include <string>
#include <vector>

#include "r1d/fitFile.hpp"
#include "r1d/material.hpp"
#include "r1d/prediction.hpp"
#include "r1d/stagedOutput.hpp"

namespace r1d
{

struct CommandLine
{
    PredictionOptions options;
    std::string psdPath;     // empty: the shipped default
    std::string outDir;      // empty: no files
    std::vector<RunInput> inputs;   // the files the run reads (--psd, --kinematics, the default PSD)
    bool plots = true;
    bool help = false;
    bool version = false;           // --version: print the release (VERSION) and exit
    bool printEntries = false;      // --print-entries: the closures as dictionary entries
    bool timeSchemeGiven = false;   // --time-scheme on the command line
    // --material: "material NAME (FILE), segregation set S", each value's
    // origin and the material's sources (printed before the run)
    std::string materialText;
    std::vector<ValueSource> valueSources;
    std::vector<std::string> materialSources;
    std::shared_ptr<FitFile> fit;   // --fit-file: predict with intervals
};

// Throws seg::InputError with a one-line message naming the flag (or the
// PSD file and line) and what was expected. defaultPsd is the shipped PSD.
CommandLine parseCommandLine(const std::vector<std::string>& args,
                             const std::string& defaultPsd);

std::string helpText(const std::string& defaultPsd);

// The whole of text as a finite number; InputError "FLAG TEXT: not a
// number, expected EXPECTED" otherwise.
double parseNumber(const std::string& flag, const std::string& text, const char* expected);

} // namespace r1d

#endif
