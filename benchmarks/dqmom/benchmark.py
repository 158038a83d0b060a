#!/usr/bin/python3
"""Cost of the dqmomSegregation function object in interFoam (a benchmark,
not a test: it prints a table and asserts nothing).

The periodic chute of cases/periodicChute (mu(I) bed under air, chute slope
force, started from the Bagnold state) is copied to WORK and meshed with
NX x 30 cells (NX = 500: the paper's chute size, 15 000 cells); interFoam
runs STEPS fixed time steps without the function object and with it (DQMOM
1, 2, 3 nodes, the 10 sieve classes), each with transportInterval N
for the N of --intervals (default 1 and 10). The time per step is measured from
the ExecutionTime lines (CPU time), after the first WARMUP steps; "added to
'none'" compares it with the run without the function object. On a shared
machine that difference is noisy: the last column is the wall time of the
function object's execute() per step in % of interFoam's own time-step
loop, both from OpenFOAM's profiling of the same run; "loop ms" is that
loop (interFoam without the function objects' execute()). The row
"fieldMinMax only" runs a trivial OpenFOAM function object instead: what
any function object adds to the loop apart from its own work.

Writes OUT/result.csv and OUT/result.md.

Usage (with the OpenFOAM environment of scripts/foam-env.sh):
  benchmarks/dqmom/benchmark.py [--work DIR] [--out DIR] [--lib LIB] [--nx 500]
                                [--steps 200] [--intervals 1,10]
"""

import argparse
import os
import re
import shutil
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(TOP, "python"))
from granseg import bench, foamcase, foamdict, runcase  # noqa: E402

FUNCTION = """
segregation
{
    type            dqmomSegregation;
    libs            ("%(lib)s");
    alpha           alpha.solid;
    method          %(method)s;
    nodes           %(nodes)d;
    transportInterval %(interval)d;
    psdFile         "<constant>/psd.csv";
    c               6e4;
    D               1.2e-5;
    layers
    {
        centre      0.5;
        halfWidth   0.1;
        thickness   4e-3;
    }
    writeControl    adjustableRunTime;
    writeInterval   1;
}
"""


MINMAX = """
minMax
{
    type            fieldMinMax;
    libs            (fieldFunctionObjects);
    fields          (alpha.solid);
    writeControl    timeStep;
    writeInterval   100000;
}
"""


def prepare(args):
    base = foamcase.copy_case(os.path.join(TOP, "cases", "periodicChute"),
                              os.path.join(args.work, "base"))
    shutil.copytree(os.path.join(base, "0.orig"), os.path.join(base, "0"))
    shutil.copy(os.path.join(TOP, "data", "seed_psd_10class.csv"),
                os.path.join(base, "constant", "psd.csv"))
    bm = os.path.join(base, "system", "blockMeshDict")
    text = foamcase.read_text(bm)
    if "(1 1 $cellsZ)" not in text:
        raise ValueError("%s: no block '(1 1 $cellsZ)' to widen" % bm)
    bench.write_atomic(bm, text.replace("(1 1 $cellsZ)", "(%d 1 $cellsZ)" % args.nx))
    foamdict.set_entry(bm, "lengthX", "%g" % (0.002 * args.nx))
    foamdict.set_entry(bm, "cellsZ", "30")
    cd = os.path.join(base, "system", "controlDict")
    # Written once, at the end: the profiling of that time holds the
    # function object's share measured within the same run
    for key, value in (("startFrom", "startTime"), ("adjustTimeStep", "no"),
                       ("deltaT", "2e-4"), ("endTime", "%g" % (2e-4 * args.steps)),
                       ("writeControl", "timeStep"), ("writeInterval", "%d" % args.steps)):
        foamdict.set_entry(cd, key, value)
    runcase.enable_profiling(cd)
    # The case's fvSchemes and fvSolution hold the function object's
    # entries; its system/functions is replaced by each variant's
    open(os.path.join(base, "system", "functions"), "w").write(
        "FoamFile { version 2.0; format ascii; class dictionary; object functions; }\n")
    runcase.run(["blockMesh"], base)
    runcase.run(["postProcess", "-func", "writeCellCentres", "-time", "0"], base,
                "log.writeCellCentres")
    runcase.run(["setFields"], base)
    runcase.run(["/usr/bin/python3", "initBagnold.py", "."], base, "log.initBagnold")
    return base


def time_per_step(case, warmup):
    cpu = runcase.solver_cost(runcase.read_log(case))["cpu"]
    return runcase.per_step(cpu, warmup), len(cpu)


def profiled(case, fo_name):
    """interFoam's own time-step loop body [ms per step] and the wall time
    of the function object fo_name's execute() per call in % of it, from
    the OpenFOAM profiling of the last time: both measured in the same run,
    so less sensitive to the load of a shared machine than the difference
    of two runs (share None without the function object)."""
    entries = runcase.profiling(case)
    loop = runcase.time_step_loop(entries or {})
    if not loop:
        raise ValueError("%s: no time.run() entry in the profiling" % case)
    return 1e3 * loop, runcase.function_object_share(entries, fo_name)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--work", default=os.path.join(TOP, "build", "benchmarks", "dqmom"))
    parser.add_argument("--out", default=HERE, help="result.csv, result.md (default: %(default)s)")
    parser.add_argument("--lib")
    parser.add_argument("--nx", type=int, default=500)
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--intervals", default="1,10",
                        help="transportInterval values (flow steps per population-balance step)")
    parser.add_argument("--warmup", type=int, default=10)
    args = parser.parse_args()
    args.intervals = [int(v) for v in args.intervals.split(",")]
    if min(args.intervals) < 1:
        parser.error("--intervals: values >= 1 expected")
    args.work = os.path.abspath(args.work)
    if not args.lib and not os.environ.get("FOAM_USER_LIBBIN"):
        parser.error("no --lib and no FOAM_USER_LIBBIN: source scripts/foam-env.sh")
    args.lib = args.lib or os.path.join(os.environ["FOAM_USER_LIBBIN"], "libgranularSegregation.so")
    os.makedirs(args.work, exist_ok=True)
    load0, t0 = os.getloadavg()[0], time.time()

    base = prepare(args)
    # A trivial OpenFOAM function object: what any function object costs
    # interFoam's own loop, apart from its work
    variants = [("none", None, 0, 1), ("fieldMinMax only", "fieldMinMax", 0, 1)]
    for interval in args.intervals:
        variants += [("dqmom 1 node", "dqmom", 1, interval),
                     ("dqmom 2 nodes", "dqmom", 2, interval),
                     ("dqmom 3 nodes", "dqmom", 3, interval),
                     ("classes (10)", "classes", 2, interval)]
    rows = []
    for label, method, nodes, interval in variants:
        dqmom = method in ("dqmom", "classes")
        if dqmom:
            label += ", N = %d" % interval
        case = os.path.join(args.work, re.sub(r"[^A-Za-z0-9]+", "_", label).strip("_"))
        if os.path.exists(case):
            shutil.rmtree(case)
        shutil.copytree(base, case)
        if dqmom:
            with open(os.path.join(case, "system", "functions"), "a") as f:
                f.write(FUNCTION % {"lib": args.lib, "method": method, "nodes": nodes,
                                    "interval": interval})
        elif method == "fieldMinMax":
            with open(os.path.join(case, "system", "functions"), "a") as f:
                f.write(MINMAX)
        runcase.run(["interFoam"], case)
        if dqmom and "dqmomSegregation segregation: segregation Co" not in runcase.read_log(case):
            raise ValueError("%s: the function object did not run" % case)
        loop, share = profiled(case, "minMax" if method == "fieldMinMax" else "segregation")
        if method and share is None:
            raise ValueError("%s: no profiling entry of the function object" % case)
        rows.append((label,) + time_per_step(case, args.warmup) + (loop, share))

    cells = args.nx * 30
    ref = rows[0][1]
    title = ("interFoam, periodic mu(I) chute, %d cells, %d steps of 2e-4 s (first %d not timed)"
             % (cells, args.steps, args.warmup))
    print(title)
    print("N = transportInterval (flow time steps per population-balance step)")
    print("%-24s %12s %14s %16s %18s %22s" % (
        "variant", "s per step", "us/cell/step", "added to 'none'", "loop ms (prof.)",
        "FO/step (profiling)"))
    table = []
    for label, t, n, loop, share in rows:
        print("%-24s %12.4g %14.3g %15.1f%% %18.2f %21.1f%%"
              % (label, t, 1e6 * t / cells, 100 * (t - ref) / ref, loop, share or 0.0))
        table.append((label, "%.4g" % t, "%.3g" % (1e6 * t / cells),
                      "%.1f" % (100 * (t - ref) / ref), "%.2f" % loop,
                      "%.1f" % share if share is not None else "-"))
    bench.write_result(args.out, "dqmomSegregation: cost in interFoam",
                       ["variant", "s_per_step", "us_per_cell_step", "added_to_none_pct",
                        "loop_ms_profiling", "fo_share_of_step_pct"], table,
                       notes=[title + "; N = transportInterval (flow time steps per "
                              "population-balance step); CPU time per step from ExecutionTime; "
                              "the function object's share and the loop from OpenFOAM's "
                              "profiling of the same run."],
                       load_before=load0, wall=time.time() - t0)
    return 0


if __name__ == "__main__":
    bench.run_main(main)
