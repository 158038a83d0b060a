#!/usr/bin/python3
"""Turn a cases/demChute run folder into layers.csv, velocity.csv, bed.csv
and psd_realised.csv (the inserted grains' PSD, reduced1d's --psd format).

Reads RUN/run.json (time step, dump interval) and RUN/dumps/dump.<step>.txt
(LIGGGHTS custom dumps from the tilt on) and writes the CSVs into RUN
(or --out) atomically: all four or none. Definitions (base, free surface,
layers, moments) in python/granseg/dem.py.
"""
import argparse
import math
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
top = os.path.dirname(os.path.dirname(here))
sys.path.insert(0, os.path.join(top, "python"))

from granseg import dem, dem_psd, outdir  # noqa: E402


class Parser(argparse.ArgumentParser):
    def error(self, message):   # one line, exit 2
        sys.stderr.write("postProcess.py: error: %s (see --help)\n" % message)
        sys.exit(2)


def main(argv=None):
    p = Parser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run", help="run folder of cases/demChute/Allrun")
    p.add_argument("--out", help="folder for the CSVs (default: the run folder)")
    p.add_argument("--psd",
                   help="sieve PSD whose classes the grains belong to (default: the run "
                        "folder's psd.csv, Allrun's copy of its -psd, else "
                        "data/seed_psd_10class.csv)")
    p.add_argument("--dz", type=float, default=0.5e-3,
                   help="bin height of the depth profiles [m] (default 5e-4)")
    p.add_argument("--window", type=float, default=0.5,
                   help="velocity profile at t averaged over the dumps in t +- window/2 [s] "
                        "(default 0.5)")
    p.add_argument("--thickness", type=float, default=dem.LAYER_THICKNESS,
                   help="layer thickness [m] (default 4e-3, the paper's)")
    p.add_argument("--upto", type=float,
                   help="use the dumps up to this time [s] only (a run still going)")
    a = p.parse_args(argv)
    if a.psd is None:
        own = os.path.join(a.run, "psd.csv")
        a.psd = own if os.path.isfile(own) else os.path.join(top, "data", "seed_psd_10class.csv")
    for flag, v, ok in (("--dz", a.dz, a.dz > 0), ("--thickness", a.thickness, a.thickness > 0),
                        ("--window", a.window, a.window >= 0),
                        ("--upto", a.upto, a.upto is None or a.upto > 0)):
        if v is not None and not (math.isfinite(v) and ok):
            p.error("%s %s: expected a finite %s value" % (
                flag, v, "non-negative" if flag == "--window" else "positive"))
    try:
        if a.out:
            # a folder of the user's is replaced only when it is an earlier result
            folder = outdir.OwnedFolder(a.out, "cases/demChute/postProcess.py", inputs=[a.psd])
            with folder as staging:
                dem.process_run(a.run, a.psd, staging, dz=a.dz, window=a.window,
                                thickness=a.thickness, upto=a.upto)
            written = [a.out]
        else:
            written = dem.process_run(a.run, a.psd, a.out, dz=a.dz, window=a.window,
                                      thickness=a.thickness, upto=a.upto)
    except (dem.DemError, dem_psd.PsdError, outdir.OutputError) as e:
        sys.stderr.write("postProcess.py: error: %s\n" % e)
        return 1
    print("postProcess.py: wrote " + ", ".join(written))
    return 0


if __name__ == "__main__":
    sys.exit(main())
