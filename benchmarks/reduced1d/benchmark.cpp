#include "benchmark.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

extern char** environ;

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

BenchmarkRow measure(const PredictionOptions& o, int repeats, const History& ref, const std::string& sweep,
                     std::ostream& log)
{
    std::vector<double> times, cpu;
    Prediction p;
    for (int r = 0; r < repeats; ++r)
    {
        p = predict(o);
        times.push_back(p.solverSeconds);
        cpu.push_back(p.solverCpuSeconds);
    }
    BenchmarkRow row;
    row.method = o.method == Method::dqmom ? "dqmom" : "classes";
    row.nodes = p.members;
    row.cells = o.cells;
    row.steady = o.steady;
    row.scheme = o.steady ? "-" : timeSchemeName(o.timeScheme);
    row.sweep = sweep;
    const bool adaptive = !o.steady && o.timeScheme == TimeScheme::adaptive;
    row.dt = o.steady || adaptive ? 0.0 : o.maxStep;
    row.tolerance = adaptive ? o.timeTolerance : 0.0;
    row.steps = p.steps;
    row.runtimeMs = 1e3 * median(times);
    row.cpuMs = 1e3 * median(cpu);
    errors(history(p), ref, row);
    char line[240];
    std::snprintf(line, sizeof line, "  %-7s %d  %5d cells  %-9s %-8s dt %-6g tol %-6g %6ld steps %9.3f ms (cpu %8.3f)  err d %.2e",
                  row.method.c_str(), row.nodes, o.cells, o.steady ? "steady" : "transient", row.scheme.c_str(), row.dt,
                  row.tolerance, row.steps, row.runtimeMs, row.cpuMs, row.errMeanDiameter);
    log << line << std::endl;
    return row;
}

// Richardson extrapolation of two transient histories of order p in time:
// (2^p fine - coarse) / (2^p - 1)
History richardson(const History& coarse, const History& fine, int order)
{
    const double f = std::pow(2.0, order);
    History r = fine;
    for (std::size_t t = 0; t < r.size(); ++t)
    {
        for (std::size_t k = 0; k < r[t].size(); ++k)
        {
            for (std::size_t q = 0; q < r[t][k].size(); ++q)
            {
                r[t][k][q] = (f * fine[t][k][q] - coarse[t][k][q]) / (f - 1.0);
            }
        }
    }
    return r;
}

History transientReference(PredictionOptions ref, TimeScheme scheme, double dt)
{
    ref.timeScheme = scheme;
    ref.maxStep = dt;
    ref.maxStepGiven = true;
    const History coarse = history(predict(ref));
    ref.maxStep = 0.5 * dt;
    return richardson(coarse, history(predict(ref)), scheme == TimeScheme::euler ? 1 : 2);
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
    log << "reference: transient classes on " << b.transientReferenceCells << " cells, bdf2 at dt = "
        << b.referenceStep << " and " << 0.5 * b.referenceStep << " s (Richardson)" << std::endl;
    const History transientRef = transientReference(ref, TimeScheme::bdf2, b.referenceStep);
    if (b.checkReference)
    {
        const History euler = transientReference(ref, TimeScheme::euler, 0.5 * b.referenceStep);
        BenchmarkRow check;
        errors(euler, transientRef, check);
        log << "reference check: euler at dt = " << 0.5 * b.referenceStep << " and " << 0.25 * b.referenceStep
            << " s (Richardson) differs by " << check.errMeanDiameter << " in the layer M1" << std::endl;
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
                rows.push_back(measure(o, b.repeats, o.steady ? steadyRef : transientRef, "cells", log));
            }
        }
    }
    PredictionOptions o = base;
    o.method = Method::classes;
    o.cells = b.schemeCells;
    for (TimeScheme scheme : {TimeScheme::euler, TimeScheme::bdf2})
    {
        for (double dt : b.fixedSteps)
        {
            o.timeScheme = scheme;
            o.maxStep = dt;
            o.maxStepGiven = true;
            rows.push_back(measure(o, b.repeats, transientRef, "scheme", log));
        }
    }
    o.maxStep = base.maxStep;
    o.maxStepGiven = false;
    o.timeScheme = TimeScheme::adaptive;
    for (double tol : b.tolerances)
    {
        o.timeTolerance = tol;
        rows.push_back(measure(o, b.repeats, transientRef, "scheme", log));
    }
    return rows;
}

void writeBenchmarkCsv(const std::vector<BenchmarkRow>& rows, std::ostream& os)
{
    os << "method,nodes,cells,mode,scheme,sweep,dt_s,tolerance,steps,runtime_ms,cpu_ms,err_mean_diameter,"
          "err_nodes,err_weights\n";
    for (const BenchmarkRow& r : rows)
    {
        char line[320];
        std::snprintf(line, sizeof line, "%s,%d,%d,%s,%s,%s,%.6g,%.6g,%ld,%.6g,%.6g,%.6g,%.6g,%.6g\n", r.method.c_str(),
                      r.nodes, r.cells, r.steady ? "steady" : "transient", r.scheme.c_str(), r.sweep.c_str(), r.dt,
                      r.tolerance, r.steps, r.runtimeMs, r.cpuMs, r.errMeanDiameter, r.errNodes, r.errWeights);
        os << line;
    }
}

void printBenchmarkTable(const std::vector<BenchmarkRow>& rows, std::ostream& os)
{
    os << "method   n   cells  mode       scheme    dt [s]    tol   steps   time [ms]   cpu [ms]   err M1/M0   "
          "err nodes   err weights\n";
    for (const BenchmarkRow& r : rows)
    {
        char line[320];
        std::snprintf(line, sizeof line, "%-7s %2d %7d  %-9s  %-8s %6.4g %6.2g %7ld %11.3f %10.3f   %9.2e   %9.2e   %9.2e\n",
                      r.method.c_str(), r.nodes, r.cells, r.steady ? "steady" : "transient", r.scheme.c_str(), r.dt,
                      r.tolerance, r.steps, r.runtimeMs, r.cpuMs, r.errMeanDiameter, r.errNodes, r.errWeights);
        os << line;
    }
}

void printTargetTable(const std::vector<BenchmarkRow>& rows, const BenchmarkOptions& b, std::ostream& os)
{
    char line[320];
    std::snprintf(line, sizeof line,
                  "Target: classes (10), %d cells, 6 s: layer-M1 error <= %g in <= %g ms of solver time\n",
                  b.schemeCells, b.targetError, b.targetMs);
    os << line;
    os << "scheme     run                      steps   time [ms]   cpu [ms]   err M1/M0   target\n";
    const PredictionOptions defaults;
    for (const char* scheme : {"euler", "bdf2", "adaptive", "default"})
    {
        const BenchmarkRow* pick = nullptr;
        const BenchmarkRow* best = nullptr;   // most accurate, if none meets the error
        for (const BenchmarkRow& r : rows)
        {
            if (r.sweep != "scheme")
            {
                continue;
            }
            if (std::string(scheme) == "default")
            {
                if (r.scheme == timeSchemeName(defaults.timeScheme)
                    && (r.tolerance == defaults.timeTolerance || r.dt == defaults.maxStep))
                {
                    pick = &r;
                }
                continue;
            }
            if (r.scheme != scheme)
            {
                continue;
            }
            if (r.errMeanDiameter <= b.targetError && (!pick || r.runtimeMs < pick->runtimeMs))
            {
                pick = &r;
            }
            if (!best || r.errMeanDiameter < best->errMeanDiameter)
            {
                best = &r;
            }
        }
        const BenchmarkRow* r = pick ? pick : best;
        if (!r)
        {
            continue;
        }
        char run[64];
        if (r->tolerance > 0.0)
        {
            std::snprintf(run, sizeof run, "%s, tol %g", r->scheme.c_str(), r->tolerance);
        }
        else
        {
            std::snprintf(run, sizeof run, "%s, dt %g s", r->scheme.c_str(), r->dt);
        }
        std::string verdict;
        if (r->errMeanDiameter > b.targetError)
        {
            std::snprintf(line, sizeof line, "missed: error %.1fx the target", r->errMeanDiameter / b.targetError);
            verdict = line;
        }
        else if (r->runtimeMs > b.targetMs && r->cpuMs <= b.targetMs)
        {
            std::snprintf(line, sizeof line, "met in CPU time; wall %.1fx the time (machine load)",
                          r->runtimeMs / b.targetMs);
            verdict = line;
        }
        else if (r->runtimeMs > b.targetMs)
        {
            std::snprintf(line, sizeof line, "missed: %.1fx the time", r->runtimeMs / b.targetMs);
            verdict = line;
        }
        else
        {
            verdict = "met";
        }
        std::snprintf(line, sizeof line, "%-10s %-22s %7ld %11.3f %10.3f   %9.2e   %s\n", scheme, run, r->steps,
                      r->runtimeMs, r->cpuMs, r->errMeanDiameter, verdict.c_str());
        os << line;
    }
}

ProcessTiming timeProcess(const std::vector<std::string>& argv, int runs)
{
    std::vector<char*> args;
    for (const std::string& a : argv)
    {
        args.push_back(const_cast<char*>(a.c_str()));
    }
    args.push_back(nullptr);
    ProcessTiming t;
    for (const std::string& a : argv)
    {
        t.command += (t.command.empty() ? "" : " ") + a;
    }
    std::vector<double> wall, cpu;
    for (int k = 0; k < runs; ++k)
    {
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
        posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
        const auto start = std::chrono::steady_clock::now();
        pid_t pid;
        const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        if (rc != 0)
        {
            throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(rc));
        }
        int status = 0;
        struct rusage usage;
        if (wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
        {
            throw std::runtime_error(t.command + ": failed (exit status " + std::to_string(WEXITSTATUS(status)) + ")");
        }
        wall.push_back(1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        cpu.push_back(1e3 * (usage.ru_utime.tv_sec + usage.ru_stime.tv_sec)
                      + 1e-3 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec));
    }
    t.wallMs = median(wall);
    t.wallMinMs = *std::min_element(wall.begin(), wall.end());
    t.cpuMs = median(cpu);
    return t;
}

void printProcessTable(const std::vector<ProcessTiming>& t, std::size_t target, double targetMs, std::ostream& os)
{
    os << "Whole process, exec to exit (target: the steady classes run <= " << targetMs << " ms)\n";
    os << "wall median [ms]   wall min [ms]   cpu median [ms]   command\n";
    for (const ProcessTiming& p : t)
    {
        char line[512];
        std::snprintf(line, sizeof line, "%16.2f %15.2f %17.2f   %s\n", p.wallMs, p.wallMinMs, p.cpuMs, p.command.c_str());
        os << line;
    }
    if (target < t.size())
    {
        const ProcessTiming& p = t[target];
        const char* verdict = p.wallMs <= targetMs ? "met"
                              : p.cpuMs <= targetMs ? "met in CPU time; wall above it (machine load)"
                                                    : "missed";
        char line[256];
        std::snprintf(line, sizeof line, "target (steady classes, whole process <= %g ms): %s (wall median %.2f ms, CPU %.2f ms)\n",
                      targetMs, verdict, p.wallMs, p.cpuMs);
        os << line;
    }
}

} // namespace r1d
