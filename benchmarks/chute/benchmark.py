#!/usr/bin/python3
"""Cost per time step of the chute case (a benchmark: it asserts nothing).

Restarts copies of a finished or running cases/chute run from one of its
written times and runs a fixed number of fixed time steps with
  ranks 1 and 2 (the parallel speed-up), each without the segregation
  function object (with glibc's default heap policy and with the function
  object's mallocTuning policy through MALLOC_* variables), with it
  (transportInterval 1, the paper's scheme, and auto, the shipped setting),
  and, on 2 ranks, with transportInterval 5 and the solver variants below
  (nCorrectors, U solver),
then prints a Markdown table: wall time per step, core-microseconds per
cell and step, speed-up against 1 rank, the 2-rank parallel efficiency of
each configuration run on both, and the function object's share of
the step from OpenFOAM's profiling of the same run (its execute() against
interFoam's own time-step loop). Numbers depend on what else the
machine runs: the table says how loaded it was (load average). Writes
OUT/result.csv and OUT/result.md. Exit status 77 (ctest: skipped) when the
case has no run to restart from (run ./Allrun or cases/chute/Allrun first).

Usage (OpenFOAM environment of scripts/foam-env.sh):
  benchmarks/chute/benchmark.py [--from CASE] [--time T] [--work DIR]
                                [--steps N] [--dt S] [--out DIR]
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
from granseg import bench, foamdict, runcase  # noqa: E402

# glibc's heap policy of the function object's mallocTuning, given to a run
# without it through the environment: timings then compare like with like
# (README "How fast", heap trimming)
MALLOC_ENV = {"MALLOC_TRIM_THRESHOLD_": "1073741824", "MALLOC_TOP_PAD_": "67108864",
              "MALLOC_MMAP_THRESHOLD_": "1073741824"}
SAME_HEAP = "same heap policy (MALLOC_*)"

VARIANTS = [
    # name, ranks, fvSolution edits, segregation
    ("1 rank", 1, {}, False),
    ("1 rank, " + SAME_HEAP, 1, {"malloc": True}, False),
    ("1 rank, with dqmomSegregation", 1, {"transportInterval": 1}, True),
    ("1 rank, with dqmomSegregation, transportInterval auto", 1,
     {"transportInterval": "auto"}, True),
    ("2 ranks", 2, {}, False),
    ("2 ranks, " + SAME_HEAP, 2, {"malloc": True}, False),
    ("2 ranks, with dqmomSegregation", 2, {"transportInterval": 1}, True),
    ("2 ranks, with dqmomSegregation, transportInterval 5", 2, {"transportInterval": 5}, True),
    ("2 ranks, with dqmomSegregation, transportInterval auto", 2,
     {"transportInterval": "auto"}, True),
    ("2 ranks, nCorrectors 2", 2, {"nCorrectors": "2"}, False),
    ("2 ranks, U: PBiCGStab/DILU", 2, {"Usolver": True}, False),
]


def profiled_share(case, end_time):
    """The function object's execute() per call in % of interFoam's own
    time-step loop (OpenFOAM profiling of the same run, rank 0), or None."""
    entries = runcase.profiling(case, end_time)
    return runcase.function_object_share(entries, "segregation") if entries else None


set_entry = foamdict.set_entry
run = runcase.run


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
            f.write("transportInterval %s;\n" % edits["transportInterval"])
    control = os.path.join(case, "system", "controlDict")
    set_entry(control, "adjustTimeStep", "no")
    set_entry(control, "deltaT", repr(dt))
    set_entry(control, "startFrom", "latestTime")
    runcase.enable_profiling(control)
    solution = os.path.join(case, "system", "fvSolution")
    if "nCorrectors" in edits:
        set_entry(solution, "PIMPLE/nCorrectors", edits["nCorrectors"])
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
    c = runcase.solver_cost(runcase.read_log(case))
    n = c["steps"]
    if n < steps or len(c["clock"]) < 2:
        raise ValueError("%s/log.interFoam: %d of %d steps" % (case, n, steps))
    # the first step (start-up, first-touch) is left out; ClockTime is
    # printed in whole seconds: use a few hundred steps
    return ((c["clock"][-1] - c["clock"][0]) / (n - 1),
            (c["cpu"][-1] - c["cpu"][0]) / (n - 1))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--from", dest="src", default=os.path.join(TOP, "cases", "chute"),
                    help="a cases/chute run (default: %(default)s)")
    ap.add_argument("--time", default="3", help="its written time to restart from (default 3)")
    ap.add_argument("--work", default=os.path.join(TOP, "build", "benchmarks", "chute"))
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--dt", type=float, default=1e-3)
    ap.add_argument("--out", default=HERE, help="result.csv, result.md (default: %(default)s)")
    args = ap.parse_args()
    src = os.path.abspath(args.src)
    if not os.path.isdir(os.path.join(src, args.time)) \
            and os.path.isdir(os.path.join(src, "processor0", args.time)):
        run(["reconstructPar", "-time", args.time], src, "log.reconstructPar.benchmark")
    if not os.path.isdir(os.path.join(src, args.time)):
        print("benchmark: %s has no time folder %s: run ./Allrun (or cases/chute/Allrun) first"
              % (src, args.time), file=sys.stderr)
        return 77
    os.makedirs(args.work, exist_ok=True)
    lib = os.path.join(os.environ.get("FOAM_USER_LIBBIN", ""), "libgranularSegregation.so")
    has_fo = os.path.isfile(lib) and b"dqmomSegregation" in open(lib, "rb").read()
    cells = None
    owner = os.path.join(src, "constant", "polyMesh", "owner")
    m = re.search(r"nCells:\s*(\d+)", open(owner, errors="replace").read(4000))
    cells = int(m.group(1)) if m else None
    rows, csv_rows = [], []
    base = None
    timings = {}
    load0, t0 = os.getloadavg()[0], time.time()
    for name, ranks, edits, segregation in VARIANTS:
        if segregation and not has_fo:
            rows.append((name, "-", "-", "-", "-", "-",
                         "not run: the library has no dqmomSegregation"))
            csv_rows.append((name, "", "", "", "", ""))
            continue
        case = prepare(src, args.time, args.work, name, ranks, edits, segregation,
                       args.steps, args.dt)
        cmd = ["interFoam"] if ranks == 1 \
            else ["mpirun", "-np", str(ranks), "interFoam", "-parallel"]
        start = time.time()
        env = dict(os.environ, **MALLOC_ENV) if edits.get("malloc") else None
        run(cmd, case, "log.interFoam", env=env)
        per_step, cpu_step = cost(case, ranks, args.steps)
        share = profiled_share(case, float(args.time) + args.steps * args.dt) \
            if segregation else None
        if base is None and ranks == 1:
            base = per_step
        timings[name] = per_step
        core_us = 1e6 * per_step * ranks / cells if cells else float("nan")
        speedup = "%.2f" % (base / per_step) if base else "-"
        rows.append((name, "%.1f" % (1e3 * per_step), "%.1f" % (1e3 * cpu_step), "%.1f" % core_us,
                     speedup, "%.1f %%" % share if share is not None else "-",
                     "%.0f s in all" % (time.time() - start)))
        csv_rows.append((name, "%.6g" % (1e3 * per_step), "%.6g" % (1e3 * cpu_step),
                         "%.6g" % core_us, speedup, "%.4g" % share if share is not None else ""))
        print("| " + " | ".join(rows[-1]) + " |", flush=True)
    header = ["variant", "wall ms/step", "CPU ms/step (rank 0)", "core-us per cell-step (wall)",
              "speed-up vs 1 rank", "function object / interFoam step (profiling, same run)", ""]
    note = ("Restart of %s at t = %s s, %d fixed steps of %g s, %s cells."
            % (os.path.relpath(src, TOP) if src.startswith(TOP) else src, args.time,
               args.steps, args.dt, cells))
    # 2-rank parallel efficiency T1 / (2 T2) of each configuration run on both
    efficiencies = []
    for name in timings:
        if name.startswith("1 rank"):
            twin = "2 ranks" + name[len("1 rank"):]
            if twin in timings:
                label = name[len("1 rank, "):] or "interFoam alone"
                efficiency = 100 * timings[name] / (2 * timings[twin])
                efficiencies.append("%s: %.0f %%" % (label, efficiency))
    notes = [note]
    if efficiencies:
        notes.append("2-rank parallel efficiency, 1 rank / (2 x 2 ranks) of the same "
                     "configuration: " + "; ".join(efficiencies) + ".")
    text = bench.write_result(args.out, "The paper's chute: cost per time step", header, rows,
                              notes=notes, load_before=load0, wall=time.time() - t0)
    bench.write_atomic(os.path.join(args.out, "result.csv"),
                       "variant,wall_ms_per_step,cpu_ms_per_step,core_us_per_cell_step,"
                       "speedup_vs_1_rank,fo_share_of_step_pct\n"
                       + "".join(",".join(r) + "\n" for r in csv_rows))
    print(text)
    return 0


if __name__ == "__main__":
    bench.run_main(main)
