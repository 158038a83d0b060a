// reduced1d-bench: error against run time on the paper's chute and the
// whole reduced1d process's time (see benchmark.hpp and --help). Writes
// DIR/error_vs_runtime.csv, DIR/result.md (the tables, the command, the
// date, the machine and its load) and the figure DIR/error_vs_runtime.png.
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
        std::string exe = R1D_BENCH_REDUCED1D;
        std::string only;
        int processRuns = 31;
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
            else if ((a == "--repeats" || a == "--process-runs") && k + 1 < argc)
            {
                const int n = std::atoi(argv[++k]);
                if (n < 1)
                {
                    throw std::runtime_error(a + " " + argv[k] + ": expected an integer >= 1");
                }
                (a == "--repeats" ? b.repeats : processRuns) = n;
            }
            else if (a == "--reduced1d" && k + 1 < argc)
            {
                exe = argv[++k];
            }
            else if (a == "--only" && k + 1 < argc)
            {
                only = argv[++k];
                if (only != "accuracy" && only != "process")
                {
                    throw std::runtime_error("--only " + only + ": expected accuracy or process");
                }
            }
            else if (a == "--quick")
            {
                b.cells = {25, 50, 100, 200, 400};
                b.referenceCells = 1600;
                b.transientReferenceCells = 400;
                b.checkReference = false;
                b.repeats = 1;
                processRuns = 5;
            }
            else if (a == "--help")
            {
                std::cout << "Usage: reduced1d-bench [--out DIR (" R1D_BENCH_OUT ")] [--repeats N (3)] [--quick]\n"
                             "                       [--only accuracy|process] [--process-runs N (31)]\n"
                             "                       [--reduced1d EXE (" R1D_BENCH_REDUCED1D ")]\n"
                             "accuracy: sweeps dqmom n = 1..5 and classes, cells 25..1600, steady and transient,\n"
                             "and the time schemes (euler, bdf2, adaptive) on the paper's chute: error against\n"
                             "solver time, the target table; writes DIR/error_vs_runtime.csv and .png.\n"
                             "process: the whole reduced1d process (exec to exit, no figures), median of N runs.\n"
                             "Both tables, the command, date, machine and load in DIR/result.md (with --only,\n"
                             "DIR/result_<part>.md).\n";
                return 0;
            }
            else
            {
                throw std::runtime_error("unknown option " + a + " (see reduced1d-bench --help)");
            }
        }
        if (::mkdir(out.c_str(), 0777) != 0 && errno != EEXIST)
        {
            throw std::runtime_error("--out " + out + ": cannot create the folder (" + std::strerror(errno) + ")");
        }
        const std::string before = machine();
        std::ostringstream tables;
        if (only != "process")
        {
            const r1d::CommandLine cl = r1d::parseCommandLine({}, R1D_DEFAULT_PSD);
            const std::vector<r1d::BenchmarkRow> rows = r1d::runBenchmark(cl.options, b, std::cerr);
            r1d::printBenchmarkTable(rows, tables);
            tables << "\n";
            r1d::printTargetTable(rows, b, tables);
            const std::string csvName = out + "/error_vs_runtime.csv";
            std::ofstream csv((csvName + ".tmp").c_str());
            r1d::writeBenchmarkCsv(rows, csv);
            csv.close();
            if (!csv || std::rename((csvName + ".tmp").c_str(), csvName.c_str()) != 0)
            {
                throw std::runtime_error("--out " + out + ": cannot write error_vs_runtime.csv");
            }
        }
        if (only != "accuracy")
        {
            // the command, the default command and the class-resolved
            // transient, beside the machine's floor for any process
            const std::vector<std::vector<std::string> > commands = {
                {"/bin/true"},
                {exe, "--method", "classes", "--steady", "--no-plots"},
                {exe, "--no-plots"},
                {exe, "--method", "classes", "--no-plots"}};
            std::vector<r1d::ProcessTiming> timings;
            for (const std::vector<std::string>& c : commands)
            {
                timings.push_back(r1d::timeProcess(c, processRuns));
                std::cerr << "  process: " << timings.back().command << ": " << timings.back().wallMs << " ms"
                          << std::endl;
            }
            if (only.empty())
            {
                tables << "\n";
            }
            r1d::printProcessTable(timings, 1, 5.0, tables);
        }
        std::cout << tables.str();
        {
            const std::string md = out + (only.empty() ? "/result.md" : "/result_" + only + ".md");
            std::ofstream os((md + ".tmp").c_str());
            os << "# reduced1d: error against run time, whole-process time\n\nCommand: `" << command << "`\n\nRun "
               << utcNow() << " UTC on " << before << " (before); " << machine() << " (after).\n\n```\n"
               << tables.str() << "```\n";
            os.close();
            if (!os || std::rename((md + ".tmp").c_str(), md.c_str()) != 0)
            {
                throw std::runtime_error("--out " + out + ": cannot write " + md);
            }
        }
        if (only != "process")
        {
            const std::string why = r1d::makeFigures(R1D_PYTHON, R1D_BENCH_PLOT_SCRIPT, out);
            std::cout << "wrote " << out << "/error_vs_runtime.csv" << (why.empty() ? " and .png" : "; " + why) << "\n";
        }
        return 0;
    }
    catch (const std::exception& e)
    {
        std::cerr << "reduced1d-bench: error: " << e.what() << "\n";
        return 1;
    }
}
