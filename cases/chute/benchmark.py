#!/usr/bin/python3
"""Cost per time step of the chute case (a benchmark: it asserts nothing).

Restarts copies of a finished or running cases/chute run from one of its
written times and runs a fixed number of fixed time steps with
  ranks 1 and 2 (the parallel speed-up), each without and with the
  segregation function object (when the library has it), and, on 2 ranks,
  the function object with transportInterval 5 and the solver variants
  below (nCorrectors, U solver),
then prints a Markdown table: wall time per step, core-microseconds per
cell and step, speed-up against 1 rank, and the function object's share of
the step from OpenFOAM's profiling of the same run (its execute() against
interFoam's own time-step loop). Numbers depend on what else the
machine runs: the table says how loaded it was (load average).

Usage (OpenFOAM environment of scripts/foam-env.sh):
  benchmark.py --from CASE --time T --work DIR [--steps N] [--dt S] [--out FILE]
"""

import argparse
import os
import re
import shutil
import subprocess
import sys
import time

VARIANTS = [
    # name, ranks, fvSolution edits, segregation
    ("1 rank", 1, {}, False),
    ("1 rank, with dqmomSegregation", 1, {}, True),
    ("2 ranks", 2, {}, False),
    ("2 ranks, with dqmomSegregation", 2, {}, True),
    ("2 ranks, with dqmomSegregation, transportInterval 5", 2, {"transportInterval": 5}, True),
    ("2 ranks, nCorrectors 2", 2, {"nCorrectors": "2"}, False),
    ("2 ranks, U: PBiCGStab/DILU", 2, {"Usolver": True}, False),
]


def profiled_share(case, end_time):
    """The function object's execute() per call in % of interFoam's own
    time-step loop (OpenFOAM profiling of the same run, rank 0), or None."""
    for root in (case, os.path.join(case, "processor0")):
        names = [d for d in os.listdir(root) if re.match(r"^[0-9.eE+-]+$", d)] \
            if os.path.isdir(root) else []
        if not names:
            continue
        last = max(names, key=float)
        path = os.path.join(root, last, "uniform", "profiling")
        if abs(float(last) - end_time) > 1e-9 or not os.path.isfile(path):
            continue
        entries = {}
        for m in re.finditer(r'description\s+"([^"]*)";\s*calls\s+(\d+);'
                             r'\s*totalTime\s+([0-9.eE+-]+);', open(path).read()):
            entries[m.group(1)] = float(m.group(3)) / int(m.group(2))
        step = [t for name, t in entries.items() if name.startswith("time.run()")]
        fo = entries.get("functionObject::segregation::execute")
        if step and fo is not None:
            return 100 * fo / step[0]
    return None


def set_entry(path, key, value):
    text = open(path).read()
    new, n = re.subn(r"^(\s*)%s\s[^;]*;" % re.escape(key),
                     lambda m: "%s%s %s;" % (m.group(1), key, value), text, count=1, flags=re.M)
    if n != 1:
        sys.exit("benchmark: %s: no entry '%s'" % (path, key))
    open(path, "w").write(new)


def run(cmd, cwd, log):
    with open(os.path.join(cwd, log), "w") as f:
        r = subprocess.run(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        sys.exit("benchmark: %s failed in %s (see %s)" % (" ".join(cmd), cwd, log))


def prepare(src, time_name, work, name, ranks, edits, segregation, steps, dt):
    case = os.path.join(work, re.sub(r"[^A-Za-z0-9]+", "_", name))
    if os.path.exists(case):
        shutil.rmtree(case)
    os.makedirs(case)
    for d in ("system", "constant"):
        shutil.copytree(os.path.join(src, d), os.path.join(case, d))
    shutil.copytree(os.path.join(src, time_name), os.path.join(case, time_name))
    t0 = float(time_name)
    variant = os.path.join(case, "constant", "runVariant")
    with open(variant, "a") as f:
        # written once, at the end: the profiling of the function object's
        # share within the same run
        f.write("endTime %.10g;\nwriteInterval %.10g;\nnProcs %d;\nsegregation %s;\n"
                % (t0 + steps * dt, steps * dt, ranks, "true" if segregation else "false"))
        if "transportInterval" in edits:
            f.write("transportInterval %d;\n" % edits["transportInterval"])
    control = os.path.join(case, "system", "controlDict")
    set_entry(control, "adjustTimeStep", "no")
    set_entry(control, "deltaT", repr(dt))
    set_entry(control, "startFrom", "latestTime")
    with open(control, "a") as f:
        f.write("\nprofiling\n{\n    active true;\n    cpuInfo false;\n"
                "    memInfo false;\n    sysInfo false;\n}\n")
    solution = os.path.join(case, "system", "fvSolution")
    if "nCorrectors" in edits:
        set_entry(solution, "nCorrectors", edits["nCorrectors"])
    if edits.get("Usolver"):
        text = open(solution).read()
        text = re.sub(r'("U\.\*"\s*\{)[^}]*\}', r'\1\n        solver PBiCGStab;\n'
                      r'        preconditioner DILU;\n        tolerance 1e-7;\n'
                      r'        relTol 0;\n    }', text)
        open(solution, "w").write(text)
    if ranks > 1:
        run(["decomposePar", "-force"], case, "log.decomposePar")
    return case


def cost(case, ranks, steps):
    log = os.path.join(case, "log.interFoam")
    text = open(log).read()
    clocks = [float(v) for v in re.findall(r"ClockTime = ([0-9.]+) s", text)]
    n = len(re.findall(r"^Time = ", text, flags=re.M))
    if n < steps or len(clocks) < 2:
        sys.exit("benchmark: %s: %d of %d steps" % (log, n, steps))
    # the first step (start-up, first-touch) is left out; ClockTime is
    # printed in whole seconds: use a few hundred steps
    cpus = [float(v) for v in re.findall(r"^ExecutionTime = ([0-9.]+) s", text, flags=re.M)]
    return (clocks[-1] - clocks[0]) / (n - 1), (cpus[-1] - cpus[0]) / (n - 1)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--from", dest="src", required=True, help="a cases/chute run")
    ap.add_argument("--time", required=True, help="its written time to restart from")
    ap.add_argument("--work", required=True)
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--dt", type=float, default=5e-4)
    ap.add_argument("--out", help="also write the table to this file")
    args = ap.parse_args()
    src = os.path.abspath(args.src)
    if not os.path.isdir(os.path.join(src, args.time)) \
            and os.path.isdir(os.path.join(src, "processor0", args.time)):
        run(["reconstructPar", "-time", args.time], src, "log.reconstructPar.benchmark")
    if not os.path.isdir(os.path.join(src, args.time)):
        sys.exit("benchmark: %s has no time folder %s" % (src, args.time))
    os.makedirs(args.work, exist_ok=True)
    lib = os.path.join(os.environ.get("FOAM_USER_LIBBIN", ""), "libgranularSegregation.so")
    has_fo = os.path.isfile(lib) and b"dqmomSegregation" in open(lib, "rb").read()
    cells = None
    owner = os.path.join(src, "constant", "polyMesh", "owner")
    m = re.search(r"nCells:\s*(\d+)", open(owner, errors="replace").read(4000))
    cells = int(m.group(1)) if m else None
    rows = []
    base = None
    load0 = os.getloadavg()[0]
    for name, ranks, edits, segregation in VARIANTS:
        if segregation and not has_fo:
            rows.append("| %s | - | - | - | - | - | not run: the library has no dqmomSegregation |"
                        % name)
            continue
        case = prepare(src, args.time, args.work, name, ranks, edits, segregation,
                       args.steps, args.dt)
        cmd = ["interFoam"] if ranks == 1 else ["mpirun", "-np", str(ranks), "interFoam", "-parallel"]
        start = time.time()
        run(cmd, case, "log.interFoam")
        per_step, cpu_step = cost(case, ranks, args.steps)
        share = profiled_share(case, float(args.time) + args.steps * args.dt) \
            if segregation else None
        if base is None and ranks == 1:
            base = per_step
        core_us = 1e6 * per_step * ranks / cells if cells else float("nan")
        speedup = "%.2f" % (base / per_step) if base else "-"
        rows.append("| %s | %.1f | %.1f | %.1f | %s | %s | %.0f s in all |"
                    % (name, 1e3 * per_step, 1e3 * cpu_step, core_us, speedup,
                       "%.1f %%" % share if share is not None else "-",
                       time.time() - start))
        print(rows[-1], flush=True)
    table = ["Restart of %s at t = %s s, %d fixed steps of %g s, %s cells; load average "
             "%.1f at the start, %.1f at the end (%d cores)."
             % (src, args.time, args.steps, args.dt, cells, load0, os.getloadavg()[0],
                os.cpu_count()), "",
             "| variant | wall ms/step | CPU ms/step (rank 0) | core-us per cell-step (wall) "
             "| speed-up vs 1 rank | function object / interFoam step (profiling, same run) | |",
             "|---|---|---|---|---|---|---|"] + rows
    print("\n".join(table))
    if args.out:
        with open(args.out, "w") as f:
            f.write("\n".join(table) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
