#!/usr/bin/python3
"""Is a rotatingDrum run's bed pressure a granular pressure? A diagnostic
table per write time: the share of the bed's cells (alpha.solid > 0.5)
whose p lies below muI's pRef, the lowest p - pRef, and the free surface's
angle and centre surface speed (granseg.drum). It prints numbers for any
run, also one that makeReport.py and compareDEM.py refuse (more than 5 %
of the bed below pRef at a write time of their window): such a run's
angle is not a result, and this says why.

  bedPressure.py --case RUN [--from T0] [--to T1]

Exit status 0 when every write time in [T0, T1] is within the 5 %, 1 when
one is not (or on an unreadable run), 2 on bad arguments. The method:
python/granseg/drumstress.py (bed_pressure).
"""

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from granseg import drum, drumstress, foamdict  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", required=True, help="a cases/rotatingDrum run")
    ap.add_argument("--from", dest="t_from", type=float, default=0.0, help="[s] (default 0)")
    ap.add_argument("--to", dest="t_to", type=float, default=float("inf"),
                    help="[s] (default: the last write time)")
    args = ap.parse_args(argv)
    if not args.t_to > args.t_from >= 0:
        ap.error("--from/--to: expected 0 <= FROM < TO")
    try:
        params = drum.read_parameters(args.case)
        mesh = drum.Mesh.read(args.case)
        series = drumstress.bed_pressure(args.case, args.t_from, args.t_to, mesh)
        _, results = drum.analyse_run(args.case, max(args.t_from, 1e-9), mesh)
    except (drumstress.StressError, foamdict.DictionaryError, OSError, ValueError, KeyError) as e:
        sys.stderr.write("bedPressure.py: error: %s\n" % e)
        return 1
    if not series:
        sys.stderr.write("bedPressure.py: error: %s has no write time with p in [%g, %g] s\n"
                         % (args.case, args.t_from, args.t_to))
        return 1
    flow = dict((t, r) for t, r in results)
    print("# %s: pRef %s Pa (pAmbient), refused above %g %% of the bed below it"
          % (args.case, params["pAmbient"], 100.0 * drumstress.MAX_BELOW_SHARE))
    print("%8s %16s %20s %11s %14s" % ("t [s]", "bed below pRef", "lowest p-pRef [Pa]",
                                       "angle [deg]", "u_s axis [m/s]"))
    bad = 0
    for t, share, lowest in series:
        r = flow.get(t)
        angle = r["angle_deg"] if r else float("nan")
        us = r["u_s"][drum.centre_index(r["stations"])] if r else float("nan")
        over = share > drumstress.MAX_BELOW_SHARE
        bad += over
        flag = "  not granular" if over else ""
        print("%8g %15.1f%% %20.1f %11.2f %14.3f%s" % (t, 100.0 * share, lowest, angle, us, flag))
    shares = np.array([s for _, s, _ in series])
    print("# %d write times, %d with more than %g %% of the bed below pRef (mean share %.1f %%)"
          % (len(series), bad, 100.0 * drumstress.MAX_BELOW_SHARE, 100.0 * shares.mean()))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
