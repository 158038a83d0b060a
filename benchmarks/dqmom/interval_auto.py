#!/usr/bin/python3
"""transportInterval auto against the paper's scheme (N = 1) on the shipped
cases (a benchmark: it prints a table and asserts nothing).

For each case (cases/periodicChute, cases/inclinedPlane, cases/chute
-coarse shortened to --chute-end s) a copy in WORK runs with each setting
of --settings (default: 1, auto, 5, 10), serial, OpenFOAM profiling on.
Each row: the flow time steps, the population-balance steps (advances),
the largest difference of a layer M1 (every row of layers.dat with grains
in the layer, every time) from the N = 1 run in % of it, the function
object's execute() per step in % of interFoam's own time-step loop
(profiling of the same run) and the run's wall time. Writes
OUT/interval_auto.csv and OUT/interval_auto.md.

Usage (OpenFOAM environment of scripts/foam-env.sh):
  benchmarks/dqmom/interval_auto.py [--work DIR] [--out DIR]
      [--cases periodicChute,inclinedPlane,chute] [--settings 1,auto,5,10]
      [--periodic-end 6] [--chute-end 1.5] [--set KEY=VALUE ...]
"""

import argparse
import math
import os
import shutil
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(TOP, "python"))
from granseg import bench, foamcase, foamdict, layers, runcase  # noqa: E402


def prepare_periodic(work, name, setting, args):
    case = foamcase.copy_case(os.path.join(TOP, "cases", "periodicChute"),
                              os.path.join(work, name))
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
    control = os.path.join(case, "system", "controlDict")
    foamdict.set_entry(control, "startFrom", "startTime")
    foamdict.set_entry(control, "endTime", repr(args.periodic_end))
    functions = os.path.join(case, "system", "functions")
    set_interval(functions, "segregation", setting, args)
    runcase.enable_profiling(control)
    for cmd, log in ((["blockMesh"], None),
                     (["postProcess", "-func", "writeCellCentres", "-time", "0"], None),
                     (["setFields"], None),
                     (["/usr/bin/python3", "initBagnold.py", "."], "log.initBagnold")):
        runcase.run(cmd, case, log)
    return case, args.periodic_end, lambda: runcase.run(["interFoam"], case)


def prepare_inclined(work, name, setting, args):
    case = foamcase.copy_case(os.path.join(TOP, "cases", "inclinedPlane"),
                              os.path.join(work, name))
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
    control = os.path.join(case, "system", "controlDict")
    set_interval(control, "functions/segregation", setting, args)
    runcase.enable_profiling(control)
    runcase.run(["blockMesh"], case)
    runcase.run(["setFields"], case)
    end = float(foamdict.get(os.path.join(case, "constant", "chuteParameters"), "endTime"))
    return case, end, lambda: runcase.run(["interFoam"], case)


def prepare_chute(work, name, setting, args):
    case = foamcase.copy_case(os.path.join(TOP, "cases", "chute"), os.path.join(work, name))
    params = os.path.join(case, "constant", "chuteParameters")
    foamdict.set_entry(params, "transportInterval", str(setting))
    functions = os.path.join(case, "system", "functions")
    for entry in args.set:
        key, value = entry.split("=", 1)
        foamdict.set_entry(functions, "segregation/" + key, value, add=True)
    runcase.enable_profiling(os.path.join(case, "system", "controlDict"))
    env = dict(os.environ, SEG_TOP=TOP)
    return case, args.chute_end, lambda: runcase.run(
        [os.path.join(case, "Allrun"), "-coarse", "-np", "1", "-end", repr(args.chute_end),
         "-no-report"], case, "log.Allrun", env=env)


CASES = {"periodicChute": prepare_periodic, "inclinedPlane": prepare_inclined,
         "chute": prepare_chute}


def set_interval(path, scope, setting, args):
    foamdict.set_entry(path, scope + "/transportInterval", str(setting), add=True)
    for entry in args.set:
        key, value = entry.split("=", 1)
        foamdict.set_entry(path, scope + "/" + key, value, add=True)


def layer_rows(case):
    rows = layers.read_function_object(case)
    if rows is None:
        raise ValueError("%s: no layers.dat" % case)
    # rows with grains in the layer (M0 > 0.5: a full layer)
    return {k: v[1] for k, v in rows.items() if math.isfinite(v[1]) and v[0] > 0.5}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--work", default=os.path.join(TOP, "build", "benchmarks",
                                                       "intervalAuto"))
    parser.add_argument("--out", default=HERE, help="interval_auto.csv/.md (default: %(default)s)")
    parser.add_argument("--cases", default="periodicChute,inclinedPlane,chute")
    parser.add_argument("--settings", default="1,auto,5,10",
                        help="transportInterval values; the first is the reference")
    parser.add_argument("--periodic-end", type=float, default=6.0)
    parser.add_argument("--chute-end", type=float, default=1.5)
    parser.add_argument("--set", action="append", default=[],
                        help="KEY=VALUE: another entry of the function object (e.g. "
                        "maxIntervalCo=0.5)")
    args = parser.parse_args()
    cases = args.cases.split(",")
    for c in cases:
        if c not in CASES:
            parser.error("--cases: unknown case '%s' (expected %s)" % (c, ", ".join(CASES)))
    settings = args.settings.split(",")
    for s in settings:
        if s != "auto" and not (s.isdigit() and int(s) >= 1):
            parser.error("--settings: '%s' is not auto or a number >= 1" % s)
    for entry in args.set:
        if "=" not in entry:
            parser.error("--set: '%s' is not KEY=VALUE" % entry)
    args.work = os.path.abspath(args.work)
    os.makedirs(args.work, exist_ok=True)
    load0, t0 = os.getloadavg()[0], time.time()

    header = ["case", "transportInterval", "flow steps", "population-balance steps",
              "max layer M1 difference to N = %s [%%]" % settings[0],
              "function object / step [%] (profiling)", "wall [s]"]
    print(" | ".join(header), flush=True)
    rows = []
    for name in cases:
        reference = None
        for setting in settings:
            label = "%s_%s" % (name, setting)
            case, end, runner = CASES[name](args.work, label, setting, args)
            start = time.time()
            runner()
            wall = time.time() - start
            log = runcase.read_log(case)
            steps = runcase.solver_cost(log)["steps"]
            entries = runcase.profiling(case, end)
            share = runcase.function_object_share(entries, "segregation") if entries else None
            m1 = layer_rows(case)
            if reference is None:
                reference, diff = m1, "(reference)"
            else:
                common = [k for k in reference if k in m1]
                if len(common) < 3:
                    raise ValueError("%s: %d layer rows in common with the reference"
                                     % (case, len(common)))
                worst = max(abs(m1[k] - reference[k]) / reference[k] for k in common)
                diff = "%.4f" % (100 * worst)
            rows.append((name, setting, steps, len(runcase.population_balance_steps(log)), diff,
                         "%.1f" % share if share is not None else "-", "%.0f" % wall))
            print(" | ".join(str(v) for v in rows[-1]), flush=True)
    notes = ["Serial runs; cases/chute is the -coarse variant (250 x 8 + 8 cells) to "
             "%g s, cases/periodicChute to %g s, cases/inclinedPlane to its endTime. "
             "Layer M1 over every layers.dat row with M0 > 0.5 (a filled layer)%s."
             % (args.chute_end, args.periodic_end,
                "; entries set: " + ", ".join(args.set) if args.set else "")]
    # result.csv/.md of OUT are the cost benchmark's (benchmark.py): this
    # one writes its own names, through a scratch folder
    scratch = os.path.join(args.work, "result")
    text = bench.write_result(scratch, "transportInterval auto against N = 1 on the shipped "
                              "cases", header, rows, notes=notes, load_before=load0,
                              wall=time.time() - t0)
    os.makedirs(args.out, exist_ok=True)
    for ext in ("csv", "md"):
        shutil.copy(os.path.join(scratch, "result." + ext),
                    os.path.join(args.out, "interval_auto.%s.tmp" % ext))
        os.replace(os.path.join(args.out, "interval_auto.%s.tmp" % ext),
                   os.path.join(args.out, "interval_auto." + ext))
    print(text)
    return 0


if __name__ == "__main__":
    bench.run_main(main)
