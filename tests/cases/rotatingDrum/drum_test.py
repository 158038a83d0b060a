#!/usr/bin/python3
"""Case test of cases/rotatingDrum: runs the case's own ./Allrun on a clean
copy (foamcase.copy_case) in WORK/<test>, serial, and checks what it wrote
with granseg.drum. (The drum at rest, Allrun -tilt, has no test: its bed
does not stay at rest with this coupling, README.md "The drum at rest".)

  rolling   1 rev/s for 1 s: after 0.5 s the dynamic angle of repose lies
            between atan(mu_s) = 10 deg and atan(mu_2) = 32.7 deg at every
            write time and varies by less than 1 deg; the surface speed at
            the centre is positive and below twice the wall's omega R
            and a flowing layer exists (the tangential velocity crosses zero
            below the surface); the granular volume (volIntegrate of
            alpha.solid, every step) stays within 2 % of its start (the
            staircase wall's flux gains solid: 0.2-0.8 % in the first
            second, README.md "Granular volume")
The log proves muI was selected and read the pressure field p; the
wall's rigid velocity was written (log.setWallVelocity); checkMesh passed.

Usage (OpenFOAM environment of scripts/foam-env.sh):
  drum_test.py --top REPO --work DIR rolling
Exit status 0 when every check passes, 1 otherwise (one line per failure).
"""

import argparse
import math
import os
import subprocess
import sys

import numpy as np

from granseg import drum, foamcase, runcase

FAILURES = []


def expect(condition, message):
    if not condition:
        FAILURES.append(message)
    return bool(condition)


def run_case(top, work, name, args):
    case = foamcase.copy_case(os.path.join(top, "cases", "rotatingDrum"),
                              os.path.join(work, name))
    env = dict(os.environ, SEG_TOP=top)
    log = os.path.join(case, "log.Allrun")
    with open(log, "w") as f:
        rc = subprocess.call([os.path.join(case, "Allrun"), "-np", "1", "-no-report"] + args,
                             cwd=case, stdout=f, stderr=subprocess.STDOUT, env=env)
    if rc != 0:
        raise runcase.RunError("Allrun %s failed (exit %d), see %s" % (" ".join(args), rc, log))
    text = runcase.read_log(case)
    expect("Selecting viscosityModel muI" in text, "%s: muI not selected (log.interFoam)" % name)
    expect("granular pressure p - pRef from field p" in text,
           "%s: muI did not use the pressure field p" % name)
    expect("Could not load" not in text, "%s: a library failed to load" % name)
    expect("wall faces" in foamcase.read_text(os.path.join(case, "log.setWallVelocity")),
           "%s: log.setWallVelocity has no wall faces" % name)
    return case


def test_rolling(top, work):
    case = run_case(top, work, "rolling", ["-end", "1"])
    params = drum.read_parameters(case)
    _, results = drum.analyse_run(case, 0.5)
    expect(len(results) >= 5, "rolling: %d write times after 0.5 s, expected >= 5" % len(results))
    lo, hi = (math.degrees(math.atan(float(params[k]))) for k in ("muS", "mu2"))
    angles = np.array([r["angle_deg"] for _, r in results])
    print("angles after 0.5 s: %s deg" % np.round(angles, 2).tolist())
    expect(np.all((angles > lo) & (angles < hi)),
           "rolling: angles %s outside (%.2f, %.2f) deg" % (angles.tolist(), lo, hi))
    expect(np.ptp(angles) < 1.0, "rolling: the angle varies by %.2f deg >= 1 deg" % np.ptp(angles))
    wall = abs(float(params["omega"])) * params["R_m"]
    for t, r in results:
        k = drum.centre_index(r["stations"])
        us, delta = r["u_s"][k], r["delta"][k]
        expect(0 < us < 2 * wall, "rolling t = %g: centre surface speed %.4g m/s not in "
               "(0, 2 omega R = %.4g)" % (t, us, 2 * wall))
        expect(np.isfinite(delta) and delta > 0,
               "rolling t = %g: no flowing layer (delta %s)" % (t, delta))
    series = drum.read_series(case, "solidVolume")
    expect(series is not None, "rolling: no postProcessing/solidVolume")
    if series is not None:
        drift = np.max(np.abs(series[1] / series[1][0] - 1))
        print("granular volume: largest relative change %.2e" % drift)
        expect(drift < 0.02, "rolling: granular volume changes by %.2e >= 0.02" % drift)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--top", required=True, help="the repository")
    parser.add_argument("--work", required=True, help="folder for the case copies")
    parser.add_argument("test", choices=("rolling",))
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    try:
        {"rolling": test_rolling}[args.test](args.top, args.work)
    except (runcase.RunError, OSError, ValueError) as err:
        FAILURES.append(str(err))
    for f in FAILURES:
        print("FAIL: %s" % f)
    if not FAILURES:
        print("drum %s: all checks passed" % args.test)
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
