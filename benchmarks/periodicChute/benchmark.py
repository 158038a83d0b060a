#!/usr/bin/python3
"""Cost per time step of the muI viscosity model and the chuteSlopeForce
fvOption in the periodic chute (a benchmark, not a test: it asserts nothing).

Runs interFoam for a fixed number of fixed time steps on copies of
cases/periodicChute with
    muI + chuteSlopeForce | Newtonian + chuteSlopeForce |
    muI without the fvOption | Newtonian without the fvOption
for the case's mesh (1 x 30 cells) and a longer one (cellsX x 30, 1 mm
cells), and prints the execution time per step and per cell and step (the
fastest of --repeats runs: the machine is shared). Writes OUT/result.csv
and OUT/result.md.

Usage (OpenFOAM environment from scripts/foam-env.sh):
    benchmarks/periodicChute/benchmark.py [--work DIR] [--out DIR]
        [--cellsX 100] [--repeats 3]
"""

import argparse
import os
import shutil
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(TOP, "python"))
from granseg import bench, foamcase, foamdict, runcase  # noqa: E402

STEPS = 1000
DELTA_T = 1e-4


def prepare(top, work, cellsX, viscosity, force):
    case = os.path.join(work, "%s_%s_%d" % (viscosity, "force" if force else "noForce", cellsX))
    foamcase.copy_case(os.path.join(top, "cases", "periodicChute"), case)
    block = os.path.join(case, "system", "blockMeshDict")
    text = foamcase.read_text(block).replace("(1 1 $cellsZ)", "(%d 1 $cellsZ)" % cellsX)
    bench.write_atomic(block, text)
    if cellsX > 1:
        # 1 mm cells in x too: Courant number below 0.5 at 3.9 m/s
        foamdict.set_entry(block, "lengthX", repr(1e-3 * cellsX))
    control = os.path.join(case, "system", "controlDict")
    for key, value in (("adjustTimeStep", "no"), ("deltaT", repr(DELTA_T)),
                       ("endTime", repr(STEPS * DELTA_T)),
                       ("writeInterval", repr(STEPS * DELTA_T))):
        foamdict.set_entry(control, key, value)
    os.remove(os.path.join(case, "system", "functions"))
    if viscosity == "Newtonian":
        tp = os.path.join(case, "constant", "transportProperties")
        # nu of the Bagnold bed at mid-depth (the muI value there)
        bench.write_atomic(tp, foamcase.read_text(tp).replace(
            "transportModel  muI;", "transportModel  Newtonian;\n    nu 1.4e-4;"))
    if not force:
        os.remove(os.path.join(case, "constant", "fvOptions"))
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
    runcase.run(["blockMesh"], case)
    runcase.run(["postProcess", "-func", "writeCellCentres", "-time", "0"], case)
    runcase.run(["setFields"], case)
    runcase.run(["/usr/bin/python3", "initBagnold.py", "."], case, "log.initBagnold")
    return case


def execution_time(case):
    cost = runcase.solver_cost(runcase.read_log(case))
    if cost["steps"] != STEPS:
        raise runcase.RunError("%s: %d steps, expected %d" % (case, cost["steps"], STEPS))
    # From the end of the first step: excludes start-up
    return runcase.per_step(cost["cpu"])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--work", default=os.path.join(TOP, "build", "benchmarks", "periodicChute"))
    parser.add_argument("--out", default=HERE, help="result.csv, result.md (default: %(default)s)")
    parser.add_argument("--cellsX", type=int, default=100)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    load0, t0 = os.getloadavg()[0], time.time()
    print("%d steps of %g s, one core, fastest of %d runs" % (STEPS, DELTA_T, args.repeats))
    print("%-10s %-8s %7s %14s %18s"
          % ("viscosity", "fvOption", "cells", "s/step", "us/(cell step)"))
    rows = []
    for cellsX in (1, args.cellsX):
        for viscosity, force in (("muI", True), ("Newtonian", True),
                                 ("muI", False), ("Newtonian", False)):
            case = prepare(TOP, args.work, cellsX, viscosity, force)
            perStep = None
            for _ in range(args.repeats):
                runcase.run(["interFoam"], case)
                t = execution_time(case)
                perStep = t if perStep is None else min(perStep, t)
                shutil.rmtree(os.path.join(case, repr(STEPS * DELTA_T)))
            cells = 30 * cellsX
            rows.append((viscosity, "yes" if force else "no", cells, "%.3e" % perStep,
                         "%.2f" % (1e6 * perStep / cells)))
            print("%-10s %-8s %7d %14s %18s" % rows[-1], flush=True)
    bench.write_result(args.out, "muI and chuteSlopeForce: cost per interFoam step",
                       ["viscosity", "fvOption", "cells", "s_per_step", "us_per_cell_step"], rows,
                       notes=["%d fixed steps of %g s, one core, CPU time (ExecutionTime) per "
                              "step after the first, fastest of %d runs."
                              % (STEPS, DELTA_T, args.repeats)],
                       load_before=load0, wall=time.time() - t0)
    return 0


if __name__ == "__main__":
    bench.run_main(main)
