// Error against run time: sweeps the method (DQMOM with 1..5 nodes, class-
// resolved), the cells and steady/transient on the paper's chute, timing
// each run in process (median of repeats, wall and CPU) and measuring its
// error in the layer mean diameters and in the layers' two-node quadratures
// against the grid-converged class-resolved solution:
//   steady runs:    the steady class-resolved state on referenceCells cells;
//   transient runs: the class-resolved transient on transientReferenceCells
//                   cells, BDF2 at referenceStep and its half, Richardson-
//                   extrapolated ((4 fine - coarse) / 3: O(dt^3) left),
//                   compared at every output time (every 0.1 s to 6 s);
//                   optionally checked against the same from backward Euler
//                   (2 fine - coarse), an independent scheme.
// The transient method sweep uses reduced1d's default time scheme; the
// scheme sweep runs the class-resolved transient on schemeCells cells with
// every time scheme (euler and bdf2 over fixedSteps, adaptive over
// tolerances). The target table picks, per scheme, the fastest run within
// the layer-M1 error target.
//
// The process table: the whole reduced1d process (exec to exit, without
// figures), median of processRuns runs, wall and CPU (the child's rusage),
// beside /bin/true, the machine's floor for starting any process.
#ifndef R1D_BENCHMARK_HPP
#define R1D_BENCHMARK_HPP

#include <ostream>
#include <string>
#include <vector>

#include "r1d/prediction.hpp"

namespace r1d
{

struct BenchmarkOptions
{
    std::vector<int> cells = {25, 50, 100, 200, 400, 800, 1600};
    int repeats = 3;
    int referenceCells = 6400;
    int transientReferenceCells = 1600;
    double referenceStep = 0.0025;   // [s], and half of it
    bool checkReference = true;      // the Euler-Richardson cross-check
    int schemeCells = 200;
    std::vector<double> fixedSteps = {0.04, 0.02, 0.01, 0.005, 0.0025};
    std::vector<double> tolerances = {1e-4, 3e-5, 1e-5, 3e-6, 1e-6};
    // issue 12 section 3: classes, schemeCells cells, 6 s
    double targetError = 1e-4;
    double targetMs = 20.0;
};

struct BenchmarkRow
{
    std::string method;   // dqmom or classes
    int nodes;            // DQMOM nodes, or the number of classes
    int cells;
    bool steady;
    std::string scheme;   // time scheme ("-" for steady)
    std::string sweep;    // "cells" (method x cells) or "scheme" (scheme sweep)
    double dt;            // largest time step [s] (euler, bdf2), 0 otherwise
    double tolerance;     // adaptive: local error tolerance, 0 otherwise
    long steps;           // time steps, or Newton iterations (steady)
    double runtimeMs;     // median solver wall time
    double cpuMs;         // median solver CPU time
    double errMeanDiameter;   // max relative error of the layer M1/M0
    double errNodes;          // max relative error of the layer nodes
    double errWeights;        // max absolute error of the layer weights
};

// Runs the sweep; progress lines go to log.
std::vector<BenchmarkRow> runBenchmark(const PredictionOptions& base, const BenchmarkOptions& b,
                                       std::ostream& log);

void writeBenchmarkCsv(const std::vector<BenchmarkRow>& rows, std::ostream& os);
void printBenchmarkTable(const std::vector<BenchmarkRow>& rows, std::ostream& os);
// Per scheme of the scheme sweep: the fastest run meeting the target, and
// reduced1d's default (adaptive at its default tolerance).
void printTargetTable(const std::vector<BenchmarkRow>& rows, const BenchmarkOptions& b, std::ostream& os);

struct ProcessTiming
{
    std::string command;
    double wallMs, wallMinMs, cpuMs;   // medians (and the fastest wall)
};

// Runs argv (argv[0] the executable) runs times, stdout and stderr to
// /dev/null; throws std::runtime_error if it cannot start or exits non-zero.
ProcessTiming timeProcess(const std::vector<std::string>& argv, int runs);
// target: the index of the command the target is about
void printProcessTable(const std::vector<ProcessTiming>& t, std::size_t target, double targetMs, std::ostream& os);

} // namespace r1d

#endif
