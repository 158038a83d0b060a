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

Usage (with the OpenFOAM environment of scripts/foam-env.sh):
  benchmark_dqmom.py --top REPO --work DIR [--lib LIB] [--nx 500] [--steps 200]
                     [--intervals 1,10]
"""

import argparse
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))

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


def sub(path, pattern, replacement):
    text = open(path).read()
    new, count = re.subn(pattern, replacement, text, count=1, flags=re.M)
    if count != 1:
        raise SystemExit("error: %s: '%s' not found" % (path, pattern))
    open(path, "w").write(new)


def run(cmd, cwd, log):
    with open(os.path.join(cwd, log), "w") as f:
        if subprocess.call(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT) != 0:
            raise SystemExit("error: %s failed, see %s" % (" ".join(cmd), os.path.join(cwd, log)))


def prepare(args):
    base = os.path.join(args.work, "base")
    if os.path.exists(base):
        shutil.rmtree(base)
    shutil.copytree(os.path.join(args.top, "cases", "periodicChute"), base,
                    ignore=shutil.ignore_patterns("log.*", "postProcessing", "processor*"))
    for d in os.listdir(base):
        try:
            float(d)
            shutil.rmtree(os.path.join(base, d))
        except ValueError:
            pass
    shutil.copytree(os.path.join(base, "0.orig"), os.path.join(base, "0"))
    shutil.copy(os.path.join(args.top, "data", "seed_psd_10class.csv"),
                os.path.join(base, "constant", "psd.csv"))
    bm = os.path.join(base, "system", "blockMeshDict")
    sub(bm, r"^lengthX\s.*$", "lengthX     %g;" % (0.002 * args.nx))
    sub(bm, r"\(1 1 \$cellsZ\)", "(%d 1 $cellsZ)" % args.nx)
    sub(bm, r"^cellsZ\s.*$", "cellsZ      30;")
    cd = os.path.join(base, "system", "controlDict")
    sub(cd, r"^startFrom\s.*$", "startFrom       startTime;")
    sub(cd, r"^adjustTimeStep\s.*$", "adjustTimeStep  no;")
    sub(cd, r"^deltaT\s.*$", "deltaT          2e-4;")
    sub(cd, r"^endTime\s.*$", "endTime         %g;" % (2e-4 * args.steps))
    # Written once, at the end: the profiling of that time holds the
    # function object's share measured within the same run
    sub(cd, r"^writeControl\s.*$", "writeControl    timeStep;")
    sub(cd, r"^writeInterval\s.*$", "writeInterval   %d;" % args.steps)
    with open(cd, "a") as f:
        f.write("\nprofiling\n{\n    active true;\n    cpuInfo false;\n"
                "    memInfo false;\n    sysInfo false;\n}\n")
    # The case's fvSchemes and fvSolution hold the function object's
    # entries; its system/functions is replaced by each variant's
    open(os.path.join(base, "system", "functions"), "w").write(
        "FoamFile { version 2.0; format ascii; class dictionary; object functions; }\n")
    run(["blockMesh"], base, "log.blockMesh")
    run(["postProcess", "-func", "writeCellCentres", "-time", "0"], base, "log.writeCellCentres")
    run(["setFields"], base, "log.setFields")
    run(["/usr/bin/python3", "initBagnold.py", "."], base, "log.initBagnold")
    return base


def time_per_step(case, warmup):
    times = [float(t) for t in re.findall(r"^ExecutionTime = ([0-9.eE+-]+) s",
                                          open(os.path.join(case, "log.interFoam")).read(), re.M)]
    if len(times) <= warmup + 1:
        raise SystemExit("error: %s: only %d steps" % (case, len(times)))
    return (times[-1] - times[warmup]) / (len(times) - 1 - warmup), len(times)


def profiled(case, fo_name):
    """interFoam's own time-step loop body [ms per step] and the wall time
    of the function object fo_name's execute() per call in % of it, from
    the OpenFOAM profiling of the last time: both measured in the same run,
    so less sensitive to the load of a shared machine than the difference
    of two runs (share None without the function object)."""
    last = max((d for d in os.listdir(case) if re.match(r"^[0-9.eE+-]+$", d)), key=float)
    text = open(os.path.join(case, last, "uniform", "profiling")).read()
    entries = {}
    for m in re.finditer(r'description\s+"([^"]*)";\s*calls\s+(\d+);\s*totalTime\s+([0-9.eE+-]+);',
                         text):
        entries[m.group(1)] = float(m.group(3)) / int(m.group(2))
    step = [t for name, t in entries.items() if name.startswith("time.run()")]
    if not step:
        raise SystemExit("error: %s: no time.run() entry in the profiling" % case)
    fo = entries.get("functionObject::%s::execute" % fo_name)
    return 1e3 * step[0], (100 * fo / step[0] if fo is not None else None)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--top", required=True)
    parser.add_argument("--work", required=True)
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
    args.top = os.path.abspath(args.top)
    args.work = os.path.abspath(args.work)
    args.lib = args.lib or os.path.join(os.environ["FOAM_USER_LIBBIN"], "libgranularSegregation.so")
    os.makedirs(args.work, exist_ok=True)

    base = prepare(args)
    # A trivial OpenFOAM function object: what any function object costs
    # interFoam's own loop, apart from its work
    variants = [("none", None, 0, 1), ("fieldMinMax only", "fieldMinMax", 0, 1)]
    for interval in args.intervals:
        variants += [("dqmom 1 node", "dqmom", 1, interval), ("dqmom 2 nodes", "dqmom", 2, interval),
                     ("dqmom 3 nodes", "dqmom", 3, interval), ("classes (10)", "classes", 2, interval)]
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
        run(["interFoam"], case, "log.interFoam")
        log = open(os.path.join(case, "log.interFoam")).read()
        if dqmom and "dqmomSegregation segregation: segregation Co" not in log:
            raise SystemExit("error: %s: the function object did not run" % case)
        loop, share = profiled(case, "minMax" if method == "fieldMinMax" else "segregation")
        if method and share is None:
            raise SystemExit("error: %s: no profiling entry of the function object" % case)
        rows.append((label,) + time_per_step(case, args.warmup) + (loop, share))

    cells = args.nx * 30
    ref = rows[0][1]
    print("interFoam, periodic mu(I) chute, %d cells, %d steps of 2e-4 s (first %d not timed)"
          % (cells, args.steps, args.warmup))
    print("N = transportInterval (flow time steps per population-balance step)")
    print("%-24s %12s %14s %16s %18s %22s" % ("variant", "s per step", "us/cell/step",
                                               "added to 'none'", "loop ms (prof.)",
                                               "FO/step (profiling)"))
    for label, t, n, loop, share in rows:
        print("%-24s %12.4g %14.3g %15.1f%% %18.2f %21.1f%%"
              % (label, t, 1e6 * t / cells, 100 * (t - ref) / ref, loop, share or 0.0))
    return 0


if __name__ == "__main__":
    sys.exit(main())
