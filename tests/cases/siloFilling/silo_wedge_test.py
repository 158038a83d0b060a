#!/usr/bin/python3
"""Case test of cases/siloFilling's slump test: a packed, well-mixed wedge
against the left wall (50 mm high there, its surface at 30 deg, between
atan(mu_s) = 20.9 deg and atan(mu_2) = 32.8 deg), no feed, on the 2 mm mesh
without the momentum predictor:

  ./Allrun -coarse -wedge 30 -end 1 -predictor no -no-report

and checks the heap angle that granseg.heap fits to the alpha = 0.5 line:

  stops    at 0.75 s and 1 s the angle lies within [atan(mu_s) - 1,
           atan(mu_s) + 2] deg: a slope steeper than atan(mu_s) exceeds the
           yield stress and flows, a slope at it is held; the 2 deg above
           allow for the flowing layer's deceleration (mu(I) just above
           mu_s at the last creeping I) and the staircase surface of 2 mm
           cells over the 50 mm window (one cell: 2.3 deg); 1 deg below for
           the fit over a surface resolved by cells. Measured 21.44 deg.
  stays    between 0.75 and 1 s the angle changes by less than 0.5 deg. The
           regularised viscosity lets a held wedge creep at a shear rate of
           at most tau / (rho nuMax) ~ 1e-3 1/s (cases/siloFilling/README.md),
           i.e. 0.014 deg in 0.25 s; 0.5 deg leaves room for the fit's
           noise (RMS about the line 0.22 mm). Measured 0.00 deg; with the
           momentum predictor the wedge crept by 2.3 deg in that time
           (16.7 -> 14.4 deg).

Broken on purpose (2026-12-23): with -predictor yes the test fails (the
wedge creeps on below atan(mu_s)).

Usage (OpenFOAM environment of scripts/foam-env.sh):
  silo_wedge_test.py --top REPO --work DIR [--predictor yes|no]
Exit status 0 when every check passes, 1 otherwise (one line per failure).
"""

import argparse
import os
import subprocess
import sys

from granseg import foamcase, heap, runcase

WEDGE_DEG = 30
END = 1.0
BELOW_DEG = 1.0
ABOVE_DEG = 2.0
DRIFT_DEG = 0.5


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--top", required=True, help="repository root")
    ap.add_argument("--work", required=True, help="work folder (the case is copied there)")
    ap.add_argument("--predictor", choices=("yes", "no"), default="no",
                    help="Allrun -predictor (yes only to see the test fail)")
    args = ap.parse_args()
    top, work = os.path.abspath(args.top), os.path.abspath(args.work)
    failures = []
    try:
        case = foamcase.copy_case(os.path.join(top, "cases", "siloFilling"),
                                  os.path.join(work, "wedge"))
        cmd = ["./Allrun", "-coarse", "-wedge", str(WEDGE_DEG), "-end", "%g" % END,
               "-predictor", args.predictor, "-no-report"]
        print("running %s in %s" % (" ".join(cmd), case))
        with open(os.path.join(case, "log.Allrun"), "w") as f:
            rc = subprocess.call(cmd, cwd=case, env=dict(os.environ, SEG_TOP=top),
                                 stdout=f, stderr=subprocess.STDOUT)
        if rc != 0:
            raise runcase.RunError("Allrun failed (exit %d): see %s/log.*" % (rc, case))
        result = heap.analyse(case)
        static, _ = heap.expected_angles(result["params"])
        angles = {}
        for k in result["times"]:
            fit = k["fit"]
            angles[round(k["t"], 6)] = fit[0] if fit else float("nan")
        print("heap angle [deg]: %s; atan(mu_s) = %.2f deg"
              % (", ".join("%g s: %.2f" % (t, a) for t, a in sorted(angles.items())), static))
        for t in (0.75, END):
            a = angles.get(t)
            if a is None or not (static - BELOW_DEG <= a <= static + ABOVE_DEG):
                failures.append("the wedge at %g s stands at %s deg, not within [%.2f, %.2f]"
                                % (t, a, static - BELOW_DEG, static + ABOVE_DEG))
        if 0.75 in angles and END in angles:
            drift = abs(angles[END] - angles[0.75])
            print("change 0.75 -> %g s: %.2f deg (bound %g)" % (END, drift, DRIFT_DEG))
            if not drift < DRIFT_DEG:
                failures.append("the wedge creeps by %.2f deg between 0.75 and %g s (>= %g)"
                                % (drift, END, DRIFT_DEG))
    except (runcase.RunError, heap.HeapError, foamcase.CopyError, OSError) as e:
        failures.append(str(e))
    for f in failures:
        print("FAIL: %s" % f)
    if failures:
        return 1
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
