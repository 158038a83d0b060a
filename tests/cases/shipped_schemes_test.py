#!/usr/bin/python3
"""The shipped cases' 'uncorrected' Laplacian and snGrad schemes are exact
only on an orthogonal mesh (docs/performance.md, "Settings that make it fast"): for each
case whose system/fvSchemes uses them, build its mesh (blockMesh on a copy)
and require checkMesh's "Mesh non-orthogonality Max" to be below 1e-6
degrees, and system/fvSolution to cache grad(U). A case whose mesh is made
non-orthogonal without going back to 'corrected' fails here.

Usage (OpenFOAM environment of scripts/foam-env.sh):
  shipped_schemes_test.py --work DIR [CASE...]   (default: cases/chute,
                                                  cases/periodicChute,
                                                  cases/inclinedPlane,
                                                  cases/rotatingDrum: its
                                                  blockMesh square; the
                                                  subset keeps its faces)
"""

import argparse
import os
import re
import shutil
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
from granseg import foamcase, runcase  # noqa: E402

SHIPPED = [os.path.join(TOP, "cases", c)
           for c in ("chute", "periodicChute", "inclinedPlane", "rotatingDrum")]
MAX_NON_ORTHOGONALITY_DEG = 1e-6


def uses_uncorrected(case):
    text = foamcase.read_text(os.path.join(case, "system", "fvSchemes"))
    # comments out, then any 'uncorrected' scheme entry
    text = re.sub(r"//[^\n]*", "", text)
    return re.search(r"\buncorrected\s*;", text) is not None


def caches_grad_u(case):
    text = re.sub(r"//[^\n]*", "", foamcase.read_text(os.path.join(case, "system", "fvSolution")))
    m = re.search(r"\bcache\s*\{([^}]*)\}", text)
    return m is not None and re.search(r"\bgrad\(U\)\s*;", m.group(1)) is not None


def non_orthogonality(case, work):
    copy = os.path.join(work, os.path.basename(os.path.normpath(case)))
    if os.path.exists(copy):
        shutil.rmtree(copy)
    os.makedirs(copy)
    for d in ("system", "constant"):
        shutil.copytree(os.path.join(case, d), os.path.join(copy, d),
                        ignore=shutil.ignore_patterns("polyMesh"))
    runcase.run(["blockMesh"], copy, "log.blockMesh")
    runcase.run(["checkMesh", "-constant"], copy, "log.checkMesh", check=False)
    log = foamcase.read_text(os.path.join(copy, "log.checkMesh"))
    m = re.search(r"Mesh non-orthogonality Max:\s*([-+0-9.eE]+)", log)
    if not m:
        raise AssertionError("%s/log.checkMesh: no 'Mesh non-orthogonality Max' line" % copy)
    return float(m.group(1))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--work", required=True)
    ap.add_argument("cases", nargs="*", default=SHIPPED)
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)
    failures = []
    for case in args.cases:
        name = os.path.relpath(case, TOP)
        if not uses_uncorrected(case):
            print("%s: corrected schemes, any mesh" % name)
            continue
        angle = non_orthogonality(case, args.work)
        ok = angle < MAX_NON_ORTHOGONALITY_DEG
        print("%s: uncorrected schemes, mesh non-orthogonality %g deg (< %g: %s)"
              % (name, angle, MAX_NON_ORTHOGONALITY_DEG, "ok" if ok else "FAIL"))
        if not ok:
            failures.append("%s: 'uncorrected' schemes on a mesh with non-orthogonality %g deg:"
                            " use 'corrected'" % (name, angle))
        if not caches_grad_u(case):
            failures.append("%s: system/fvSolution does not cache grad(U)" % name)
    for f in failures:
        print("FAIL: " + f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
