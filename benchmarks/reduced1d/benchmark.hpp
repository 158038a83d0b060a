// Error against run time: sweeps the method (DQMOM with 1..5 nodes, class-
// resolved), the cells and steady/transient on the paper's chute, timing
// each run in process (median of repeats) and measuring its error in the
// layer mean diameters and in the layers' two-node quadratures against the
// grid-converged class-resolved solution:
//   steady runs:    the steady class-resolved state on referenceCells cells;
//   transient runs: the class-resolved transient on transientReferenceCells
//                   cells, Richardson-extrapolated in time from dt and dt/2
//                   (backward Euler is first order), compared at every
//                   output time (every 0.1 s to 6 s).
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
    // extra transient class-resolved runs on 200 cells with these steps [s]
    std::vector<double> extraSteps = {0.04, 0.02, 0.005, 0.0025};
};

struct BenchmarkRow
{
    std::string method;   // dqmom or classes
    int nodes;            // DQMOM nodes, or the number of classes
    int cells;
    bool steady;
    double dt;            // largest time step [s] (transient)
    double runtimeMs;     // median solver time
    double errMeanDiameter;   // max relative error of the layer M1/M0
    double errNodes;          // max relative error of the layer nodes
    double errWeights;        // max absolute error of the layer weights
};

// Runs the sweep; progress lines go to log.
std::vector<BenchmarkRow> runBenchmark(const PredictionOptions& base, const BenchmarkOptions& b,
                                       std::ostream& log);

void writeBenchmarkCsv(const std::vector<BenchmarkRow>& rows, std::ostream& os);
void printBenchmarkTable(const std::vector<BenchmarkRow>& rows, std::ostream& os);

} // namespace r1d

#endif
