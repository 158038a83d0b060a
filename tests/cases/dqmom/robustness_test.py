#!/usr/bin/python3
"""Robustness case tests of the dqmomSegregation function object (issues 12, 13).

Each test runs Debian's interFoam on a short copy of the periodic column
(tests/cases/dqmom/column, set up by dqmom_test.prepare) and checks that a
bad start or a bad input stops with a message naming the cause:

  restartMissing  a run to 0.02 s writing every 0.01 s; sigma* deleted from
                  0.01 and a restart from 0.01: non-zero exit, the FatalError
                  names sigma1, sigma2 and the folder 0.01; the same restart
                  with 'initialiseMissing true;' runs (a warning names the
                  fields); the first-time start (no fields in 0) runs and
                  initialises from the PSD.
  tinyC           c 1e-3 and c 1e-200: a FatalError naming the Courant
                  number, maxSegregationCo, maxSegregationSubCycles and c,
                  non-zero exit, within 60 s (1e-3 took 1.4 million
                  sub-cycles per step, 1e-200 a SIGFPE before the bound).
  wrongPRef       cases/inclinedPlane with muI pRef 100 Pa above an
                  atmosphere at 0 Pa: FatalError naming pRef and the
                  measured ambient pressure.
  tiltedNormal    cases/inclinedPlane with the real-world (tilted) normal:
                  FatalIOError naming 'normal' and explaining the convention.
  shippedInclined the shipped cases/inclinedPlane: both checks run quietly;
                  depth.dat and layers.dat headers read by Python's csv
                  module without leading spaces.
  unknownEntry    'nodse 3' in the function object (two edits from 'nodes'):
                  FatalIOError listing it, the suggestion and the valid ones
                  (other unknown entries, e.g. #included macro parameters,
                  are a warning: case.chute.coarse.run runs with them).
  missingSchemes  the bulk and segregation divSchemes and the solver entry
                  removed: one FatalIOError naming all four.
  badTheta, badReferenceDensity
                  chuteSlopeForce theta 95, referenceDensity -1: the error
                  names the value and the valid range.
  powerPRefMissing
                  dragCoefficient power without pRef in the frozen column
                  (no muI phase to take it from): FatalIOError naming 'pRef'.
  powerPRefFromMuI
                  cases/inclinedPlane with dragCoefficient power, no pRef
                  entry and the muI pRef set to 0.5 Pa: the drag uses
                  p - 0.5 Pa (its start-up line), the run ends normally.

Usage:
  robustness_test.py --top REPO --work DIR [--lib LIB] TEST
"""

import csv
import glob
import os
import re
import shutil
import sys
import time

import dqmom_test as dq
from dqmom_test import check, set_entry, add_function_entry, interfoam, log_text


def restart_from(case, start):
    control = os.path.join(case, "system", "controlDict")
    set_entry(control, "startFrom", "startTime")
    set_entry(control, "startTime", start)
    log = os.path.join(case, "log.interFoam")
    if os.path.exists(log):
        shutil.move(log, log + ".%d" % len(glob.glob(log + "*")))


def test_restart_missing(args):
    case = dq.prepare(args, "restartMissing", 0.02)
    set_entry(os.path.join(case, "system", "controlDict"), "writeInterval", "0.01")
    interfoam(case)
    log = log_text(case)
    # The first-time start initialises from the PSD and runs through
    check("sigma1 initialised uniform" in log,
          "first start: the log does not show sigma1 initialised from the PSD")
    check(os.path.isfile(os.path.join(case, "0.01", "sigma1")),
          "first start: no 0.01/sigma1 written")

    # A half-written time folder: the function object's sigma* missing
    for path in glob.glob(os.path.join(case, "0.01", "sigma*")):
        os.remove(path)
    shutil.rmtree(os.path.join(case, "0.02"))
    restart_from(case, "0.01")
    rc = interfoam(case, allow_failure=True)
    log = log_text(case)
    check(rc != 0, "restart: interFoam exited 0 with sigma* missing from 0.01")
    check("FOAM FATAL IO ERROR" in log, "restart: no FOAM FATAL IO ERROR in the log")
    for text in ("sigma1", "sigma2", "'0.01'", "initialiseMissing"):
        check(text in log.split("FOAM FATAL IO ERROR", 1)[1],
              "restart: the error does not name %s" % text)
    named = re.search(r"the field\(s\) (.*?) are missing", log, re.S)
    check(named and "weight" not in named.group(1),
          "restart: the error does not list the missing fields (only)")
    check(not os.path.isdir(os.path.join(case, "0.02")),
          "restart: a later time was written after the error")
    print("  restart from 0.01 without sigma*: FatalError naming the fields and folder")

    # The documented switch: initialise the missing fields from the PSD
    add_function_entry(case, "initialiseMissing", "true")
    restart_from(case, "0.01")
    interfoam(case)
    log = log_text(case)
    check("initialiseMissing true" in log and "sigma1" in log,
          "initialiseMissing: no warning naming the initialised fields")
    check(os.path.isfile(os.path.join(case, "0.02", "sigma1")),
          "initialiseMissing: no 0.02/sigma1 written")
    print("  initialiseMissing true: warning, run continues")


def test_tiny_c(args):
    for c in ("1e-3", "1e-200"):
        case = dq.prepare(args, "tinyC_" + c, 0.01, {"c": c})
        start = time.time()
        rc = interfoam(case, allow_failure=True)
        wall = time.time() - start
        log = log_text(case)
        check(rc != 0, "c %s: interFoam exited 0" % c)
        check("FOAM FATAL ERROR" in log, "c %s: no FOAM FATAL ERROR in the log" % c)
        error = log.split("FOAM FATAL ERROR", 1)[1]
        for text in ("Segregation Courant number", "maxSegregationCo",
                     "maxSegregationSubCycles 1000", "drag coefficient c"):
            check(text in error, "c %s: the error does not name '%s'" % (c, text))
        # (the start-up banner 'trapFpe: Floating point exception trapping
        # enabled' is not one)
        check("sigFpe" not in log and
              not re.search(r"^(?!trapFpe).*Floating point exception", log, re.M),
              "c %s: a floating point exception" % c)
        # The column's start-up takes about 2 s; 1.4 million sub-cycles a step
        # took 30 s, so 60 s separates the bound from no bound
        check(wall < 60, "c %s: %.0f s before the error" % (c, wall))
        print("  c %s: FatalError after %.1f s" % (c, wall))


def start_up_error(name, edit, expected, header="FOAM FATAL IO ERROR"):
    """Run the column with edit(case) applied; the run must stop at start-up
    with an error containing every text of expected."""
    def test(args):
        case = dq.prepare(args, name, 0.002)
        edit(case)
        rc = interfoam(case, allow_failure=True)
        log = log_text(case)
        check(rc != 0, "%s: interFoam exited 0, expected a fatal error" % name)
        check(header in log, "%s: no %s in the log" % (name, header))
        error = log.split(header, 1)[1]
        for text in expected:
            check(text in error, "%s: the error does not name %s" % (name, text))
        check("segregation Co" not in log, "%s: the run went on past start-up" % name)
        print("  %s: error naming %s" % (name, ", ".join(expected)))
    return test


def prepare_inclined(args, name):
    """cases/inclinedPlane to WORK/name, to the first write time 0.05 s."""
    case = os.path.join(args.work, name)
    if os.path.exists(case):
        shutil.rmtree(case)
    shutil.copytree(os.path.join(args.top, "cases", "inclinedPlane"), case)
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
    libs = '("%s")' % args.lib
    control = os.path.join(case, "system", "controlDict")
    set_entry(control, "libs", libs)
    set_entry(control, "functions/segregation/libs", libs)
    set_entry(os.path.join(case, "constant", "chuteParameters"), "endTime", "0.05")
    set_entry(os.path.join(case, "constant", "chuteParameters"), "writeInterval", "0.05")
    dq.run(["blockMesh"], case, "log.blockMesh")
    dq.run(["setFields"], case, "log.setFields")
    return case


def inclined_error(name, edit, expected, header):
    """cases/inclinedPlane with edit(case): a fatal error containing every
    text of expected, non-zero exit; and the shipped case: no error, the
    check's start-up line in the log."""
    def test(args):
        case = prepare_inclined(args, name)
        edit(case)
        rc = interfoam(case, allow_failure=True)
        log = log_text(case)
        check(rc != 0, "%s: interFoam exited 0, expected a fatal error" % name)
        check(header in log, "%s: no %s in the log" % (name, header))
        error = log.split(header, 1)[1]
        for text in expected:
            check(text in error, "%s: the error does not name '%s'" % (name, text))
        print("  %s: error naming %s" % (name, ", ".join(expected)))
        return case
    return test


POWER_DRAG = "{ type power; c0 6e4; p0 100; betaP 0.5; Ir 0.1; betaI 0; }"


def power_drag_without_c(case):
    dq.foamdict.remove_entry(os.path.join(case, "system", "functions"), "segregation/c")
    add_function_entry(case, "dragCoefficient", POWER_DRAG)


def test_power_pref_from_mui(args):
    """Without a pRef entry the power drag takes the muI viscosity's pRef."""
    case = prepare_inclined(args, "powerPRefFromMuI")
    control = os.path.join(case, "system", "controlDict")
    dq.foamdict.remove_entry(control, "functions/segregation/c")
    set_entry(control, "functions/segregation/dragCoefficient", POWER_DRAG, add=True)
    # 0.5 Pa: a muI pRef other than the case's 0 and within the 1 Pa
    # tolerance of the ambient-pressure check, so the run goes on
    set_entry(os.path.join(case, "constant", "transportProperties"),
              "solid/muICoeffs/pRef", "0.5")
    interfoam(case)
    log = log_text(case)
    check("drag coefficient power" in log, "powerPRefFromMuI: power drag not selected")
    check("p = p - 0.5 Pa" in log,
          "powerPRefFromMuI: the power drag does not use the muI pRef 0.5 Pa")
    print("  power drag without pRef: p - 0.5 Pa, the muI pRef")


def test_shipped_inclined(args):
    """The shipped open chute: both checks run and stay quiet."""
    case = prepare_inclined(args, "shippedInclined")
    interfoam(case)
    log = log_text(case)
    check("muI pRef 0 Pa" in log, "shipped: no pRef check line in the log")
    check("normal matches the base patch 'base'" in log,
          "shipped: no base-normal check line in the log")
    check("FOAM FATAL" not in log and "FOAM Warning" not in log.split("Starting time loop")[-1],
          "shipped: an error or warning in the time loop")
    print("  shipped inclinedPlane: pRef and normal checks quiet")
    # depth.dat and layers.dat: CSV headers Python's csv module reads as is
    for name, first in (("depth.dat", ["t_s", "depth_mm"]), ("layers.dat", ["t_s", "layer"])):
        with open(os.path.join(case, "postProcessing", "segregation", "0", name)) as f:
            rows = list(csv.reader(f))
        check(rows[0][:2] == first, "%s: header %s, expected %s" % (name, rows[0][:2], first))
        check(len(rows) >= 2 and all(abs(float(r[0]) - 0.05) < 1e-9 for r in rows[1:]),
              "%s: expected rows of t = 0.05 s only" % name)
    print("  depth.dat, layers.dat headers read by csv: t_s,...")


def remove_schemes_and_solvers(case):
    """The function object's bulk and segregation divSchemes and its solver
    entry gone (the key renamed so that it matches no field). (The
    laplacian cannot go too: interFoam needs laplacianSchemes default for
    pcorr before the function objects are constructed.)"""
    schemes = os.path.join(case, "system", "fvSchemes")
    for key in ("divSchemes/div(alphaPhi0.solid,dqmom)", "divSchemes/div(segregation,dqmom)"):
        dq.foamdict.remove_entry(schemes, key)
    solution = os.path.join(case, "system", "fvSolution")
    text = open(solution).read()
    check('"(weight|sigma).*"' in text, "fvSolution: no (weight|sigma).* entry")
    open(solution, "w").write(text.replace('"(weight|sigma).*"', "notAField"))


def fv_option(key, value):
    return lambda case: set_entry(os.path.join(case, "constant", "fvOptions"),
                                  "chuteSlope/" + key, value)


TESTS = {
    # muI pRef 100 Pa above an atmosphere at 0 Pa (issue 13)
    "wrongPRef": inclined_error(
        "wrongPRef",
        lambda case: set_entry(os.path.join(case, "constant", "transportProperties"),
                               "solid/muICoeffs/pRef", "100"),
        ["pRef 100 Pa", "measured ambient pressure", "p < pRef"], "FOAM FATAL ERROR"),
    # the real-world normal of a 25 deg chute on the base-aligned mesh
    "tiltedNormal": inclined_error(
        "tiltedNormal",
        lambda case: set_entry(os.path.join(case, "system", "controlDict"),
                               "functions/segregation/normal", "(-0.42262 0 0.90631)"),
        ["Entry 'normal'", "25", "base wall patch 'base'", "the mesh is aligned with the base"],
        "FOAM FATAL IO ERROR"),
    "shippedInclined": test_shipped_inclined,
    "restartMissing": test_restart_missing,
    "tinyC": test_tiny_c,
    # a misspelt entry is not ignored: the unknown key and the valid ones
    "unknownEntry": start_up_error(
        "unknownEntry", lambda case: add_function_entry(case, "nodse", "3"),
        ["Unknown entry", "nodse", "nodes", "valid entries"]),
    # every missing scheme and solver entry in one message
    "missingSchemes": start_up_error(
        "missingSchemes", remove_schemes_and_solvers,
        ["4 missing entries", "div(alphaPhi0.solid,dqmom)", "div(segregation,dqmom)",
         "(weight1)", "(sigma1)"]),
    "badTheta": start_up_error(
        "badTheta", fv_option("theta", "95"), ["Entry 'theta' 95", "0 < theta < 90"]),
    "powerPRefMissing": start_up_error(
        "powerPRefMissing", power_drag_without_c,
        ["Entry 'pRef' missing", "dragCoefficient power", "no muI phase"]),
    "powerPRefFromMuI": test_power_pref_from_mui,
    "badReferenceDensity": start_up_error(
        "badReferenceDensity", fv_option("referenceDensity", "-1"),
        ["Entry 'referenceDensity' -1", ">= 0"]),
}


def main():
    args = dq.parse_arguments(__doc__, TESTS)
    return 1 if args is None else dq.run_test(TESTS, args)


if __name__ == "__main__":
    sys.exit(main())
