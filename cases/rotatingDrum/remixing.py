#!/usr/bin/python3
"""How fast does a segregated drum remix? Continues a cases/rotatingDrum
run with the segregation switched off and reports the segregation index's
decay rate: the physical remixing by the diffusivity plus the transport's
numerical diffusion; with --no-diffusion (a = 0) the numerical part alone.

  remixing.py --case RUN --from T0 --to T1 --out DIR [--no-diffusion]

RUN: a finished run with the segregation (system/segregation, a written
time T0 and postProcessing/segregation/0/mixing.dat). Its copy in DIR/case
(the run itself is not touched) gets the drag coefficient c0 a million
times larger (the segregation velocity 1e-6 of the run's), a = 0 with
--no-diffusion, and endTime T1; interFoam continues it from T0 (OpenFOAM
environment of scripts/foam-env.sh). Prints and writes DIR/README.md: the
index at T0 (RUN's mixing.dat) and at T1, and the rate ln(S(T0) / S(T1)) /
(T1 - T0) [1/s]. Exit 1 on a failed run or unreadable input, 2 on bad
arguments. cases/rotatingDrum/results/remixing holds four such runs.
"""

import argparse
import math
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from granseg import foamcase, foamdict, outdir  # noqa: E402

C0_FACTOR = 1e6


def index_at(mixing, t):
    """The segregation index of mixing.dat's row at time t (1e-9 s)."""
    with open(mixing) as f:
        head = f.readline().strip().split(",")
        k = head.index("segregationIndex")
        for line in f:
            v = line.strip().split(",")
            if abs(float(v[0]) - t) < 1e-9:
                return float(v[k])
    raise ValueError("%s: no row at t = %g s" % (mixing, t))


def time_name(run, t):
    """The name of run's time folder at t."""
    for value, path in foamcase.time_dirs(run):
        if abs(value - t) < 1e-9:
            return os.path.basename(path)
    raise ValueError("%s: no time folder at %g s" % (run, t))


def prepare(run, t0, t1, case, no_diffusion):
    keep = set(["0", time_name(run, t0)])
    shutil.copytree(run, case, ignore=lambda d, names: [
        n for n in names if d == run and (n == "postProcessing" or n.startswith("processor")
                                          or (foamcase.is_time_name(n) and n not in keep))])
    seg = os.path.join(case, "system", "segregation")
    c0 = float(foamdict.lookup(foamdict.read(seg), "segregation/dragCoefficient/c0", seg))
    foamdict.set_entry(seg, "segregation/dragCoefficient/c0", repr(C0_FACTOR * c0))
    if no_diffusion:
        foamdict.set_entry(seg, "segregation/diffusivityModel/a", "0")
    variant = os.path.join(case, "constant", "runVariant")
    foamdict.set_entry(variant, "endTime", repr(t1), add=True)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", required=True, help="a finished rotatingDrum run with segregation")
    ap.add_argument("--from", dest="t0", type=float, required=True, help="[s] a written time")
    ap.add_argument("--to", dest="t1", type=float, required=True, help="[s] the end")
    ap.add_argument("--no-diffusion", action="store_true", help="a = 0: numerical diffusion only")
    ap.add_argument("--out", required=True, help="result folder (owned: .granseg-output)")
    a = ap.parse_args(argv)
    if not a.t1 > a.t0 > 0:
        ap.error("--from/--to: expected 0 < FROM < TO")
    mixing0 = os.path.join(a.case, "postProcessing", "segregation", "0", "mixing.dat")
    if not os.path.isfile(mixing0):
        sys.stderr.write("remixing.py: error: --case %s: no postProcessing/segregation/0/"
                         "mixing.dat, expected a run made with Allrun -segregation\n" % a.case)
        return 1
    try:
        s0 = index_at(mixing0, a.t0)
        folder = outdir.OwnedFolder(a.out, "cases/rotatingDrum/remixing.py", inputs=[a.case])
        with folder as tmp:
            case = os.path.join(tmp, "case")
            prepare(a.case, a.t0, a.t1, case, a.no_diffusion)
            with open(os.path.join(case, "log.remixing"), "w") as log:
                rc = subprocess.call(["interFoam"], cwd=case, stdout=log, stderr=subprocess.STDOUT)
            if rc != 0:
                raise RuntimeError("interFoam failed (exit %d), see %s/log.remixing" % (rc, case))
            t0name = time_name(a.case, a.t0)
            s1 = index_at(os.path.join(case, "postProcessing", "segregation", t0name,
                                       "mixing.dat"), a.t1)
            rate = math.log(s0 / s1) / (a.t1 - a.t0)
            text = ("# Remixing of %s from %g to %g s\n\nsegregation off (c0 x %g)%s: index %.4g "
                    "at %g s, %.4g at %g s, decay rate %.3g 1/s\n" % (
                        a.case, a.t0, a.t1, C0_FACTOR, ", D = 0" if a.no_diffusion else "",
                        s0, a.t0, s1, a.t1, rate))
            with open(os.path.join(tmp, "README.md"), "w") as f:
                f.write(text)
    except (outdir.OutputError, foamdict.DictionaryError, OSError, ValueError,
            RuntimeError) as e:
        sys.stderr.write("remixing.py: error: %s\n" % e)
        return 1
    print(text.split("\n\n")[1].strip())
    return 0


if __name__ == "__main__":
    sys.exit(main())
