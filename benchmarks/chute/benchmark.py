#!/usr/bin/python3
"""Cost per time step of the chute case (a benchmark: it asserts nothing).

Restarts copies of a finished or running cases/chute run from one of its
written times and runs a fixed number of fixed time steps with
  ranks 1 and 2 (the parallel speed-up), each without the segregation
  function object (with glibc's default heap policy and with the function
  object's mallocTuning policy through MALLOC_* variables), with it
  (transportInterval 1, the paper's scheme, and auto, the shipped setting),
  the shipped set-up with the settings it replaced (corrected Laplacians,
  every grad(U) computed), and, on 2 ranks, with transportInterval 5, with
  the output through mpirun's forwarding instead of each rank writing its
  own (scripts/run-parallel.sh, as the cases run) and the solver variants
  below (nCorrectors, U solver).
Each variant runs --repeat times, interleaved with the others, so that a
slow spell of the machine does not bias one of them; the table gives the
median and the range. It prints a Markdown table: wall time per step (of
interFoam's time-step loop and the function objects, from OpenFOAM's
profiling: the log's ClockTime has whole seconds), core-microseconds per
cell and step, speed-up against 1 rank, the 2-rank parallel efficiency of
each configuration run on both, the function object's share of the
step from the profiling of the same run (its execute() against interFoam's
own time-step loop) and the machine's context switches per step; and how
much the shipped schemes change the fields (1 rank, after the same
steps). Numbers depend on what else the machine runs: the table says how
loaded it was (load average). Writes OUT/result.csv and OUT/result.md.
Exit status 77 (ctest: skipped) when the case has no run to restart from
(run ./Allrun or cases/chute/Allrun first).

Usage (OpenFOAM environment of scripts/foam-env.sh):
  benchmarks/chute/benchmark.py [--from CASE] [--time T] [--work DIR]
                                [--steps N] [--dt S] [--repeat N]
                                [--only REGEX] [--out DIR]
"""

import argparse
import os
import re
import shutil
import statistics
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(TOP, "python"))
from granseg import bench, foamcase, foamdict, runcase  # noqa: E402

# glibc's heap policy of the function object's mallocTuning, given to a run
# without it through the environment: timings then compare like with like
# (docs/performance.md, "Heap trimming")
MALLOC_ENV = {"MALLOC_TRIM_THRESHOLD_": "1073741824", "MALLOC_TOP_PAD_": "67108864",
              "MALLOC_MMAP_THRESHOLD_": "1073741824"}
SAME_HEAP = "same heap policy (MALLOC_*)"

SHIPPED = "with dqmomSegregation, transportInterval auto"
BEFORE = "corrected Laplacians, no grad(U) cache"

VARIANTS = [
    # name, ranks, edits, segregation; a configuration on 1 rank is run
    # just before the same on 2 ranks: the pair's parallel efficiency is
    # then measured over half a minute, not across the whole benchmark
    ("1 rank", 1, {}, False),
    ("2 ranks", 2, {}, False),
    ("1 rank, " + SAME_HEAP, 1, {"malloc": True}, False),
    ("2 ranks, " + SAME_HEAP, 2, {"malloc": True}, False),
    ("1 rank, with dqmomSegregation", 1, {"transportInterval": 1}, True),
    ("2 ranks, with dqmomSegregation", 2, {"transportInterval": 1}, True),
    ("1 rank, " + SHIPPED, 1, {"transportInterval": "auto"}, True),
    ("2 ranks, " + SHIPPED, 2, {"transportInterval": "auto"}, True),
    ("1 rank, " + SHIPPED + ", " + BEFORE, 1,
     {"transportInterval": "auto", "corrected": True}, True),
    ("2 ranks, " + SHIPPED + ", " + BEFORE, 2,
     {"transportInterval": "auto", "corrected": True}, True),
    ("2 ranks, " + SHIPPED + ", output through mpirun", 2,
     {"transportInterval": "auto", "mpirunOutput": True}, True),
    ("2 ranks, with dqmomSegregation, transportInterval 5", 2, {"transportInterval": 5}, True),
    ("2 ranks, nCorrectors 2", 2, {"nCorrectors": "2"}, False),
    ("2 ranks, U: PBiCGStab/DILU", 2, {"Usolver": True}, False),
]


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
    if edits.get("corrected"):
        # the settings before the shipped ones: Laplacians and snGrad with
        # the (here zero) non-orthogonal correction, every grad(U) computed
        schemes = os.path.join(case, "system", "fvSchemes")
        text = open(schemes).read().replace("uncorrected;", "corrected;")
        open(schemes, "w").write(text)
        text = re.sub(r"\ncache\s*\{[^}]*\}", "\n", open(solution).read())
        open(solution, "w").write(text)
    if edits.get("Usolver"):
        text = open(solution).read()
        text = re.sub(r'("U\.\*"\s*\{)[^}]*\}', r'\1\n        solver PBiCGStab;\n'
                      r'        preconditioner DILU;\n        tolerance 1e-7;\n'
                      r'        relTol 0;\n    }', text)
        open(solution, "w").write(text)
    if ranks > 1:
        run(["decomposePar", "-force"], case, "log.decomposePar")
    return case


def cost(case, steps):
    """Wall and rank-0 CPU seconds per time step of a finished run: wall
    from OpenFOAM's profiling of interFoam's time-step loop (microsecond
    clock; the log's ClockTime has whole seconds), CPU from the log's
    ExecutionTime, the first step (start-up, first touch) left out."""
    c = runcase.solver_cost(runcase.read_log(case))
    n = c["steps"]
    if n < steps or len(c["cpu"]) < 2:
        raise ValueError("%s/log.interFoam: %d of %d steps" % (case, n, steps))
    entries = runcase.profiling(case)
    loop = runcase.time_step_loop(entries) if entries else None
    if loop is None:
        raise ValueError("%s: no profiling of the time-step loop" % case)
    # profiling's loop is interFoam's own step; the function objects run
    # outside it
    functions = entries.get("functionObjects.execute()", 0.0)
    return loop + functions, runcase.per_step(c["cpu"]), entries


def context_switches():
    """The machine's context switches since boot (/proc/stat ctxt), or None."""
    try:
        with open("/proc/stat") as f:
            for line in f:
                if line.startswith("ctxt "):
                    return int(line.split()[1])
    except OSError:
        pass
    return None


def rounding_difference(shipped, before, time_name):
    """Largest differences of U, p_rgh, alpha and dMean at time_name between
    two serial runs of the same steps (the shipped schemes and the ones
    they replaced), from their fields converted to ascii at 17 digits (an
    exact copy of the binary ones)."""
    fields = {}
    for case in (shipped, before):
        control = os.path.join(case, "system", "controlDict")
        set_entry(control, "writeFormat", "ascii")
        set_entry(control, "writePrecision", "17")
        run(["foamFormatConvert", "-time", time_name], case, "log.foamFormatConvert")
        fields[case] = {n: foamcase.read_field(case, time_name, n)
                        for n in ("U", "p_rgh", "alpha.solid", "dMean")}
    return {n: float(abs(fields[shipped][n] - fields[before][n]).max())
            for n in fields[shipped]}


def clear_later_times(case, start):
    """Remove the time folders after start (a previous repeat's end), in
    the case and its processor folders."""
    for root in [case] + [os.path.join(case, d) for d in os.listdir(case)
                          if d.startswith("processor")]:
        for t, path in foamcase.time_dirs(root):
            if t > start + 1e-9:
                shutil.rmtree(path)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--from", dest="src", default=os.path.join(TOP, "cases", "chute"),
                    help="a cases/chute run (default: %(default)s)")
    ap.add_argument("--time", default="3", help="its written time to restart from (default 3)")
    ap.add_argument("--work", default=os.path.join(TOP, "build", "benchmarks", "chute"))
    ap.add_argument("--steps", type=int, default=500)
    ap.add_argument("--dt", type=float, default=1e-3)
    ap.add_argument("--repeat", type=int, default=3,
                    help="runs of each variant, interleaved; the table gives the median "
                         "and the range (default %(default)s)")
    ap.add_argument("--only", default="",
                    help="run only the variants whose name matches this regular expression "
                         "(re.search: a plain text matches the names containing it; "
                         "'transportInterval auto$' the shipped pair alone)")
    ap.add_argument("--out", default=HERE, help="result.csv, result.md (default: %(default)s)")
    args = ap.parse_args()
    if args.steps < 2 or args.repeat < 1:
        ap.error("--steps needs at least 2 and --repeat at least 1")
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
    owner = os.path.join(src, "constant", "polyMesh", "owner")
    m = re.search(r"nCells:\s*(\d+)", open(owner, errors="replace").read(4000))
    cells = int(m.group(1)) if m else None
    try:
        only = re.compile(args.only)
    except re.error as e:
        ap.error("--only %r is not a regular expression: %s" % (args.only, e))
    variants = [v for v in VARIANTS if only.search(v[0])]
    if not variants:
        ap.error("--only %r matches no variant" % args.only)
    load0, t0 = os.getloadavg()[0], time.time()
    cases = {}
    for name, ranks, edits, segregation in variants:
        if not segregation or has_fo:
            cases[name] = prepare(src, args.time, args.work, name, ranks, edits, segregation,
                                  args.steps, args.dt)
    # interleaved repeats: a slow spell of the machine spreads over all
    # variants instead of biasing one
    walls, cpus, shares, switches_per_step = {}, {}, {}, {}
    t_end = float(args.time) + args.steps * args.dt
    for rep in range(args.repeat):
        for name, ranks, edits, segregation in variants:
            if name not in cases:
                continue
            case = cases[name]
            clear_later_times(case, float(args.time))
            if ranks == 1:
                cmd = ["interFoam"]
            elif edits.get("mpirunOutput"):
                cmd = ["mpirun", "-np", str(ranks), "interFoam", "-parallel"]
            else:
                cmd = runcase.parallel_command("log.interFoam", ranks, "interFoam")
            env = dict(os.environ, **MALLOC_ENV) if edits.get("malloc") else None
            switches = context_switches()
            run(cmd, case, "log.interFoam", env=env)
            if switches is not None:
                switches_per_step.setdefault(name, []).append(
                    (context_switches() - switches) / args.steps)
            wall, cpu, entries = cost(case, args.steps)
            walls.setdefault(name, []).append(wall)
            cpus.setdefault(name, []).append(cpu)
            if segregation:
                shares.setdefault(name, []).append(
                    runcase.function_object_share(entries, "segregation"))
            print("repeat %d/%d: %s: %.1f ms/step" % (rep + 1, args.repeat, name, 1e3 * wall),
                  flush=True)
    rows, csv_rows = [], []
    base = statistics.median(walls["1 rank"]) if "1 rank" in walls else None
    timings = {}
    for name, ranks, edits, segregation in variants:
        if name not in cases:
            rows.append((name, "-", "-", "-", "-", "-",
                         "not run: the library has no dqmomSegregation", "-"))
            csv_rows.append((name, "", "", "", "", "", "", "", ""))
            continue
        wall, cpu = statistics.median(walls[name]), statistics.median(cpus[name])
        timings[name] = wall
        spread = "%.1f-%.1f" % (1e3 * min(walls[name]), 1e3 * max(walls[name]))
        core_us = 1e6 * wall * ranks / cells if cells else float("nan")
        speedup = "%.2f" % (base / wall) if base else "-"
        measured = shares.get(name)
        share = statistics.median(measured) if measured and None not in measured else None
        switches = statistics.median(switches_per_step[name]) \
            if switches_per_step.get(name) else None
        rows.append((name, "%.1f" % (1e3 * wall), spread, "%.1f" % (1e3 * cpu), "%.2f" % core_us,
                     speedup, "%.1f %%" % share if share is not None else "-",
                     "%.0f" % switches if switches is not None else "-"))
        csv_rows.append((name, "%.6g" % (1e3 * wall), "%.6g" % (1e3 * min(walls[name])),
                         "%.6g" % (1e3 * max(walls[name])), "%.6g" % (1e3 * cpu),
                         "%.6g" % core_us, speedup,
                         "%.4g" % share if share is not None else "",
                         "%.4g" % switches if switches is not None else ""))
        print("| " + " | ".join(rows[-1]) + " |", flush=True)
    header = ["variant", "wall ms/step (median)", "range of the %d runs" % args.repeat,
              "CPU ms/step (rank 0)", "core-us per cell-step (wall)", "speed-up vs 1 rank",
              "function object / interFoam step (profiling, same run)",
              "context switches per step (machine, /proc/stat)"]
    note = ("Restart of %s at t = %s s, %d fixed steps of %g s, %s cells; each variant run "
            "%d times, interleaved; wall time of interFoam's time-step loop and the function "
            "objects from OpenFOAM's profiling; the first step left out of the CPU time; "
            "2 ranks as the cases run them (scripts/run-parallel.sh) unless the row says "
            "otherwise."
            % (os.path.relpath(src, TOP) if src.startswith(TOP) else src, args.time,
               args.steps, args.dt, cells, args.repeat))
    # 2-rank parallel efficiency T1 / (2 T2) of each configuration run on
    # both, from each repeat's adjacent pair of runs
    efficiencies = []
    for name in timings:
        if name.startswith("1 rank"):
            twin = "2 ranks" + name[len("1 rank"):]
            if twin in timings:
                label = name[len("1 rank, "):] or "interFoam alone"
                pairs = [100 * t1 / (2 * t2) for t1, t2 in zip(walls[name], walls[twin])]
                efficiencies.append("%s: %.0f %% (%.0f-%.0f %%)"
                                    % (label, statistics.median(pairs), min(pairs), max(pairs)))
    notes = [note]
    if efficiencies:
        notes.append("2-rank parallel efficiency, 1 rank / (2 x 2 ranks) of the same "
                     "configuration, median (range) of the %d repeats' pairs of runs: "
                     % args.repeat + "; ".join(efficiencies) + ".")
    shipped, before = "1 rank, " + SHIPPED, "1 rank, " + SHIPPED + ", " + BEFORE
    if shipped in cases and before in cases:
        d = rounding_difference(cases[shipped], cases[before], "%.10g" % t_end)
        notes.append("The shipped schemes against the ones they replaced, the fields after the "
                     "same %d steps on 1 rank (largest difference): U %.2g m/s, p_rgh %.2g Pa, "
                     "alpha %.2g, dMean %.2g m." % (args.steps, d["U"], d["p_rgh"],
                                                    d["alpha.solid"], d["dMean"]))
    text = bench.write_result(
        args.out, "The paper's chute: cost per time step", header, rows, csv_rows=csv_rows,
        csv_header=["variant", "wall_ms_per_step", "wall_min", "wall_max", "cpu_ms_per_step",
                    "core_us_per_cell_step", "speedup_vs_1_rank", "fo_share_of_step_pct",
                    "context_switches_per_step"],
        notes=notes, load_before=load0, wall=time.time() - t0)
    print(text)
    return 0


if __name__ == "__main__":
    bench.run_main(main)
