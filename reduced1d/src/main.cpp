// reduced1d: the quick 1D chute prediction (see reduced1d --help, README.md).
#include <exception>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "r1d/calibrateCommand.hpp"
#include "r1d/commandLine.hpp"
#include "r1d/figures.hpp"
#include "r1d/output.hpp"
#include "r1d/prediction.hpp"

int main(int argc, char** argv)
{
    const std::vector<std::string> args(argv + 1, argv + argc);
    try
    {
        const r1d::CommandLine cl = r1d::parseCommandLine(args, R1D_DEFAULT_PSD);
        if (cl.help)
        {
            std::cout << r1d::helpText(R1D_DEFAULT_PSD);
            return 0;
        }
        if (cl.version)
        {
            std::cout << "reduced1d " << SEG_VERSION << "\n";
            return 0;
        }
        if (cl.printEntries)
        {
            std::cout << r1d::dictionaryEntries(cl.options.model);
            return 0;
        }
        if (!cl.materialText.empty())
        {
            // where each value came from: the material, a flag or the default
            std::cout << "reduced1d: " << cl.materialText << "\n  values:";
            for (std::size_t k = 0; k < cl.valueSources.size(); ++k)
            {
                const r1d::ValueSource& v = cl.valueSources[k];
                std::cout << (k == 0 ? " " : ", ") << v.name << " " << v.value << " (" << v.source << ")";
            }
            std::cout << "\n";
            for (const std::string& s : cl.materialSources)
            {
                std::cout << "  source of " << s << "\n";
            }
        }
        // the output folder checked before the solve, written whole after it
        std::unique_ptr<r1d::StagedOutput> out;
        if (!cl.outDir.empty())
        {
            out.reset(new r1d::StagedOutput(cl.outDir, "--out", "reduced1d", cl.inputs));
            for (const std::string& n : out->notes())
            {
                std::cout << "reduced1d: note: " << n << "\n";
            }
        }
        const r1d::Prediction p = r1d::predict(cl.options);
        r1d::IntervalResult iv;
        if (cl.fit)
        {
            iv = r1d::predictionIntervals(cl.options, *cl.fit);
        }
        std::string figures;
        if (out)
        {
            r1d::writeOutputs(p, *out);
            if (cl.fit)
            {
                out->write("intervals.csv", r1d::intervalsCsv(iv));
            }
            if (cl.plots)
            {
                figures = r1d::makeFigures(R1D_PYTHON, R1D_PLOT_SCRIPT, out->path());
            }
            const std::size_t before = out->notes().size();
            out->commit();
            for (std::size_t k = before; k < out->notes().size(); ++k)
            {
                std::cout << "reduced1d: note: " << out->notes()[k] << "\n";
            }
        }
        r1d::printSummary(p, std::cout);
        if (cl.fit)
        {
            r1d::printIntervals(iv, std::cout);
        }
        if (out)
        {
            const std::string& dir = out->target();
            std::cout << "  wrote " << dir << "/layers.csv, profile.csv, case.csv, input_psd.csv"
                      << (cl.fit ? ", intervals.csv" : "") << "\n";
            if (cl.plots)
            {
                std::cout << "  " << (figures.empty() ? "figures written to " + dir : figures) << "\n";
            }
        }
        return 0;
    }
    catch (const std::exception& e)
    {
        std::cerr << "reduced1d: error: " << e.what() << "\n";
        return 1;
    }
}
