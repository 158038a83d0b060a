// reduced1d-bench: error against run time on the paper's chute (see
// benchmark.hpp). Usage: reduced1d-bench [--out DIR] [--repeats N] [--quick]
// Writes DIR/error_vs_runtime.csv, DIR/result.md (the table, the command,
// the date and the machine) and the figure DIR/error_vs_runtime.png.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <exception>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <sys/stat.h>

#include "benchmark.hpp"
#include "r1d/commandLine.hpp"
#include "r1d/figures.hpp"

namespace
{

// "N core(s), CPU model; load average L" of this machine
std::string machine()
{
    std::string model = "unknown CPU";
    std::ifstream cpuinfo("/proc/cpuinfo");
    for (std::string line; std::getline(cpuinfo, line);)
    {
        if (line.compare(0, 10, "model name") == 0 && line.find(':') != std::string::npos)
        {
            model = line.substr(line.find(':') + 2);
            break;
        }
    }
    double load[1] = {-1.0};
    std::ostringstream os;
    os << std::thread::hardware_concurrency() << " core(s), " << model;
    if (getloadavg(load, 1) == 1)
    {
        os << "; load average " << load[0];
    }
    return os.str();
}

std::string utcNow()
{
    char buf[32];
    const std::time_t t = std::time(nullptr);
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M", std::gmtime(&t));
    return buf;
}

} // namespace

int main(int argc, char** argv)
{
    try
    {
        std::string out = R1D_BENCH_OUT;
        std::string command = "reduced1d-bench";
        for (int k = 1; k < argc; ++k)
        {
            command += std::string(" ") + argv[k];
        }
        r1d::BenchmarkOptions b;
        for (int k = 1; k < argc; ++k)
        {
            const std::string a = argv[k];
            if (a == "--out" && k + 1 < argc)
            {
                out = argv[++k];
            }
            else if (a == "--repeats" && k + 1 < argc)
            {
                b.repeats = std::atoi(argv[++k]);
                if (b.repeats < 1)
                {
                    throw std::runtime_error("--repeats: expected an integer >= 1");
                }
            }
            else if (a == "--quick")
            {
                b.cells = {25, 50, 100, 200, 400};
                b.referenceCells = 1600;
                b.transientReferenceCells = 400;
                b.repeats = 1;
            }
            else if (a == "--help")
            {
                std::cout << "Usage: reduced1d-bench [--out DIR (" R1D_BENCH_OUT ")] [--repeats N (3)] [--quick]\n"
                             "Sweeps dqmom n = 1..5 and classes, cells 25..1600, steady and transient on\n"
                             "the paper's chute; writes DIR/error_vs_runtime.csv and .png, prints a table.\n";
                return 0;
            }
            else
            {
                throw std::runtime_error("unknown option " + a + " (see reduced1d-bench --help)");
            }
        }
        const r1d::CommandLine cl = r1d::parseCommandLine({}, R1D_DEFAULT_PSD);
        const std::vector<r1d::BenchmarkRow> rows = r1d::runBenchmark(cl.options, b, std::cerr);
        r1d::printBenchmarkTable(rows, std::cout);
        if (::mkdir(out.c_str(), 0777) != 0 && errno != EEXIST)
        {
            throw std::runtime_error("--out " + out + ": cannot create the folder (" + std::strerror(errno) + ")");
        }
        std::ofstream csv((out + "/error_vs_runtime.csv").c_str());
        r1d::writeBenchmarkCsv(rows, csv);
        csv.close();
        if (!csv)
        {
            throw std::runtime_error("--out " + out + ": cannot write error_vs_runtime.csv");
        }
        {
            const std::string md = out + "/result.md";
            std::ofstream os((md + ".tmp").c_str());
            os << "# reduced1d: error against run time\n\nCommand: `" << command << "`\n\nRun " << utcNow()
               << " UTC on " << machine() << ".\n\n```\n";
            r1d::printBenchmarkTable(rows, os);
            os << "```\n";
            os.close();
            if (!os || std::rename((md + ".tmp").c_str(), md.c_str()) != 0)
            {
                throw std::runtime_error("--out " + out + ": cannot write result.md");
            }
        }
        const std::string why = r1d::makeFigures(R1D_PYTHON, R1D_BENCH_PLOT_SCRIPT, out);
        std::cout << "wrote " << out << "/error_vs_runtime.csv" << (why.empty() ? " and .png" : "; " + why) << "\n";
        return 0;
    }
    catch (const std::exception& e)
    {
        std::cerr << "reduced1d-bench: error: " << e.what() << "\n";
        return 1;
    }
}
