#!/usr/bin/python3
"""docs.version: the release in the top-level VERSION file is what every
part prints.

  reduced1d --version            'reduced1d X'
  reduced1d-calibrate --version  'reduced1d-calibrate X'
  granseg.version()              'X' (the reports' and benchmarks' reader)
  dqmomSegregation               'dqmomSegregation segregation: granularSegregation X'
                                 in log.interFoam of one time step of the
                                 dqmom test column (skipped with --no-case)

Usage (OpenFOAM environment of scripts/foam-env.sh, which puts python/ on
PYTHONPATH and build/lib in FOAM_USER_LIBBIN):
  version_test.py --top REPO --reduced1d EXE --calibrate EXE --work DIR [--no-case]
Exit status 0 when all agree, 1 otherwise (one line per difference).
"""

import argparse
import os
import shutil
import subprocess
import sys

import granseg
from granseg import foamdict, runcase


def output(cmd):
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          universal_newlines=True).stdout.strip()


def banner(top, work):
    """The function object's start-up banner line of a one-step column run."""
    case = os.path.join(work, "column")
    if os.path.exists(case):
        shutil.rmtree(case)
    shutil.copytree(os.path.join(top, "tests", "cases", "dqmom", "column"), case)
    shutil.copy(os.path.join(top, "data", "seed_psd_10class.csv"),
                os.path.join(case, "constant", "psd.csv"))
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
    foamdict.set_entry(os.path.join(case, "system", "controlDict"), "endTime", "1e-3")
    runcase.run(["blockMesh"], case, "log.blockMesh")
    runcase.run(["setFields"], case, "log.setFields")
    runcase.interfoam(case)
    for line in runcase.read_log(case).splitlines():
        if line.startswith("dqmomSegregation segregation: granularSegregation"):
            return line.strip()
    return "(no banner line 'dqmomSegregation segregation: granularSegregation ...' " \
           "in %s/log.interFoam)" % case


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--top", required=True)
    ap.add_argument("--reduced1d", required=True)
    ap.add_argument("--calibrate", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--no-case", action="store_true", help="skip the function object")
    args = ap.parse_args()
    with open(os.path.join(args.top, "VERSION")) as f:
        release = f.read().strip()
    expected = {
        "reduced1d --version": ("reduced1d " + release, output([args.reduced1d, "--version"])),
        "reduced1d-calibrate --version": ("reduced1d-calibrate " + release,
                                          output([args.calibrate, "--version"])),
        "granseg.version()": (release, granseg.version()),
    }
    if not args.no_case:
        os.makedirs(args.work, exist_ok=True)
        expected["dqmomSegregation banner"] = (
            "dqmomSegregation segregation: granularSegregation " + release,
            banner(args.top, args.work))
    failed = 0
    for what, (want, got) in expected.items():
        if want == got:
            print("ok    %-30s %s" % (what, got))
        else:
            print("FAIL  %-30s printed '%s', expected '%s' (VERSION %s)"
                  % (what, got, want, release))
            failed += 1
    if not granseg.version(commit=True).startswith(release):
        print("FAIL  granseg.version(commit=True) '%s' does not start with the release"
              % granseg.version(commit=True))
        failed += 1
    print("docs.version: %s" % ("PASS" if not failed else "FAIL (%d)" % failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
