// reduced1d: the quick 1D chute prediction (see reduced1d --help, README.md).
#include <exception>
#include <iostream>
#include <string>
#include <vector>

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
        const r1d::Prediction p = r1d::predict(cl.options);
        if (!cl.outDir.empty())
        {
            r1d::writeOutputs(p, cl.outDir);
        }
        r1d::printSummary(p, std::cout);
        if (!cl.outDir.empty())
        {
            std::cout << "  wrote " << cl.outDir << "/layers.csv, " << cl.outDir << "/profile.csv\n";
            if (cl.plots)
            {
                const std::string why = r1d::makeFigures(R1D_PYTHON, R1D_PLOT_SCRIPT, cl.outDir);
                std::cout << "  " << (why.empty() ? "figures written to " + cl.outDir : why) << "\n";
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
