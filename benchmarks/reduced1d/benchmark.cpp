#include "benchmark.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace r1d
{

namespace
{

// Layer histories as plain numbers: per record, per layer, (d, xi1, xi2, w1, w2).
typedef std::vector<std::vector<std::vector<double> > > History;

History history(const Prediction& p)
{
    History h;
    for (const LayerRecord& r : p.history)
    {
        std::vector<std::vector<double> > layers;
        for (const LayerStatistics& L : r.layers)
        {
            layers.push_back({L.meanDiameter(), L.xi[0], L.xi[1], L.w[0], L.w[1]});
        }
        h.push_back(layers);
    }
    return h;
}

void errors(const History& run, const History& ref, BenchmarkRow& row)
{
    row.errMeanDiameter = row.errNodes = row.errWeights = 0.0;
    const std::size_t n = std::min(run.size(), ref.size());
    for (std::size_t t = 0; t < n; ++t)
    {
        for (std::size_t k = 0; k < ref[t].size(); ++k)
        {
            const std::vector<double>& a = run[t][k];
            const std::vector<double>& b = ref[t][k];
            row.errMeanDiameter = std::max(row.errMeanDiameter, std::fabs(a[0] / b[0] - 1.0));
            row.errNodes = std::max(row.errNodes, std::max(std::fabs(a[1] / b[1] - 1.0), std::fabs(a[2] / b[2] - 1.0)));
            row.errWeights = std::max(row.errWeights, std::max(std::fabs(a[3] - b[3]), std::fabs(a[4] - b[4])));
        }
    }
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

BenchmarkRow measure(const PredictionOptions& o, int repeats, const History& ref, std::ostream& log)
{
    std::vector<double> times;
    Prediction p;
    for (int r = 0; r < repeats; ++r)
    {
        p = predict(o);
        times.push_back(p.solverSeconds);
    }
    BenchmarkRow row;
    row.method = o.method == Method::dqmom ? "dqmom" : "classes";
    row.nodes = p.members;
    row.cells = o.cells;
    row.steady = o.steady;
    row.dt = o.steady ? 0.0 : o.maxStep;
    row.runtimeMs = 1e3 * median(times);
    errors(history(p), ref, row);
    char line[200];
    std::snprintf(line, sizeof line, "  %-7s %d  %5d cells  %-9s dt %-6g %9.3f ms  err d %.2e", row.method.c_str(),
                  row.nodes, o.cells, o.steady ? "steady" : "transient", row.dt, row.runtimeMs, row.errMeanDiameter);
    log << line << std::endl;
    return row;
}

} // namespace

std::vector<BenchmarkRow> runBenchmark(const PredictionOptions& base, const BenchmarkOptions& b,
                                       std::ostream& log)
{
    PredictionOptions ref = base;
    ref.method = Method::classes;
    ref.steady = true;
    ref.cells = b.referenceCells;
    log << "reference: steady classes on " << b.referenceCells << " cells" << std::endl;
    const History steadyRef = history(predict(ref));

    ref.steady = false;
    ref.cells = b.transientReferenceCells;
    ref.maxStep = b.referenceStep;
    log << "reference: transient classes on " << b.transientReferenceCells << " cells, dt = "
        << b.referenceStep << " and " << 0.5 * b.referenceStep << " s (Richardson)" << std::endl;
    const History coarse = history(predict(ref));
    ref.maxStep = 0.5 * b.referenceStep;
    History transientRef = history(predict(ref));
    for (std::size_t t = 0; t < transientRef.size(); ++t)
    {
        for (std::size_t k = 0; k < transientRef[t].size(); ++k)
        {
            for (std::size_t q = 0; q < transientRef[t][k].size(); ++q)
            {
                transientRef[t][k][q] = 2.0 * transientRef[t][k][q] - coarse[t][k][q];
            }
        }
    }

    std::vector<BenchmarkRow> rows;
    for (int steady = 1; steady >= 0; --steady)
    {
        for (int m = 1; m <= 6; ++m)
        {
            for (int N : b.cells)
            {
                PredictionOptions o = base;
                o.steady = steady != 0;
                o.cells = N;
                o.method = m <= 5 ? Method::dqmom : Method::classes;
                o.nodes = m <= 5 ? m : 2;
                o.nodesGiven = m <= 5;
                rows.push_back(measure(o, b.repeats, o.steady ? steadyRef : transientRef, log));
            }
        }
    }
    for (double dt : b.extraSteps)
    {
        PredictionOptions o = base;
        o.method = Method::classes;
        o.cells = 200;
        o.maxStep = dt;
        rows.push_back(measure(o, b.repeats, transientRef, log));
    }
    return rows;
}

void writeBenchmarkCsv(const std::vector<BenchmarkRow>& rows, std::ostream& os)
{
    os << "method,nodes,cells,mode,dt_s,runtime_ms,err_mean_diameter,err_nodes,err_weights\n";
    for (const BenchmarkRow& r : rows)
    {
        char line[256];
        std::snprintf(line, sizeof line, "%s,%d,%d,%s,%.6g,%.6g,%.6g,%.6g,%.6g\n", r.method.c_str(), r.nodes, r.cells,
                      r.steady ? "steady" : "transient", r.dt, r.runtimeMs, r.errMeanDiameter, r.errNodes,
                      r.errWeights);
        os << line;
    }
}

void printBenchmarkTable(const std::vector<BenchmarkRow>& rows, std::ostream& os)
{
    os << "method   n   cells  mode       dt [s]   time [ms]   err M1/M0   err nodes   err weights\n";
    for (const BenchmarkRow& r : rows)
    {
        char line[256];
        std::snprintf(line, sizeof line, "%-7s %2d %7d  %-9s %7.4g %11.3f   %9.2e   %9.2e   %9.2e\n", r.method.c_str(),
                      r.nodes, r.cells, r.steady ? "steady" : "transient", r.dt, r.runtimeMs, r.errMeanDiameter,
                      r.errNodes, r.errWeights);
        os << line;
    }
}

} // namespace r1d
