// reduced1d-calibrate: fit reduced1d's parameters to layer and velocity data
// (see reduced1d-calibrate --help, README.md).
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "r1d/calibrateCommand.hpp"
#include "r1d/figures.hpp"
#include "r1d/output.hpp"

int main(int argc, char** argv)
{
    const std::vector<std::string> args(argv + 1, argv + argc);
    try
    {
        const r1d::CalibrateCommandLine cl = r1d::parseCalibrateCommandLine(args, R1D_DEFAULT_PSD);
        if (cl.help)
        {
            std::cout << r1d::calibrateHelpText();
            return 0;
        }
        const r1d::CalibrationResult r = r1d::calibrate(cl.data, cl.options);
        if (!cl.outDir.empty())
        {
            r1d::writeFilesAtomically(cl.outDir, r1d::calibrationFiles(r, cl.data), "--out");
        }
        r1d::printCalibration(r, cl.data, std::cout);
        if (!cl.outDir.empty())
        {
            std::cout << "  wrote " << cl.outDir << "/fit.csv, correlation.csv, fit_layers.csv, fit_velocity.csv\n";
            if (cl.plots)
            {
                const std::string why = r1d::makeFigures(R1D_PYTHON, R1D_CALIBRATION_PLOT_SCRIPT, cl.outDir);
                std::cout << "  " << (why.empty() ? "figures written to " + cl.outDir : why) << "\n";
            }
        }
        return 0;
    }
    catch (const std::exception& e)
    {
        std::cerr << "reduced1d-calibrate: error: " << e.what() << "\n";
        return 1;
    }
}
