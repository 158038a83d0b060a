// reduced1d-calibrate: fit reduced1d's parameters to layer and velocity data
// (see reduced1d-calibrate --help, README.md).
#include <exception>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "r1d/calibrateCommand.hpp"
#include "r1d/figures.hpp"
#include "r1d/fitFile.hpp"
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
        if (cl.version)
        {
            std::cout << "reduced1d-calibrate " << SEG_VERSION << "\n";
            return 0;
        }
        std::unique_ptr<r1d::StagedOutput> out;
        if (!cl.outDir.empty())
        {
            out.reset(new r1d::StagedOutput(cl.outDir, "--out", "reduced1d-calibrate", cl.inputs));
            for (const std::string& n : out->notes())
            {
                std::cout << "reduced1d-calibrate: note: " << n << "\n";
            }
        }
        const r1d::CalibrationResult r = r1d::calibrate(cl.data, cl.options);
        std::string figures;
        if (out)
        {
            for (const auto& f : r1d::calibrationFiles(r, cl.data))
            {
                out->write(f.first, f.second);
            }
            // the machine-readable fit (reduced1d --fit-file)
            out->write("fitParameters", r1d::fitFileText(r, cl.options, cl.data, SEG_VERSION));
            if (cl.plots)
            {
                figures = r1d::makeFigures(R1D_PYTHON, R1D_CALIBRATION_PLOT_SCRIPT, out->path());
            }
            const std::size_t before = out->notes().size();
            out->commit();
            for (std::size_t k = before; k < out->notes().size(); ++k)
            {
                std::cout << "reduced1d-calibrate: note: " << out->notes()[k] << "\n";
            }
        }
        r1d::printCalibration(r, cl.data, std::cout);
        if (out)
        {
            const std::string& dir = out->target();
            std::cout << "  wrote " << dir << "/fit.csv, correlation.csv, fit_layers.csv, fit_velocity.csv, fitParameters\n";
            if (cl.plots)
            {
                std::cout << "  " << (figures.empty() ? "figures written to " + dir : figures) << "\n";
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
