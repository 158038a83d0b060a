#!/usr/bin/python3
"""Coverage of reduced1d's 95 % intervals (--fit-file) over repeated noisy
draws, through the command-line tools themselves.

The truth: reduced1d at c = 6e4 s^-2, D = 1.2e-5 m^2/s (the paper's
chute, 30 deg, 30 cells, bdf2 with dt 0.05 s) to 2 s; its layer M1 every
0.1 s plus Gaussian noise of 0.005 mm (the DEM's scatter, numpy's
generator with a fixed seed) is one draw. Each draw is fitted by
reduced1d-calibrate --fit c,D --out (from c 4e4, D 2e-5), and reduced1d
--fit-file DIR/fitParameters predicts the layer means at 26 deg after 1 s
(another angle and time than the data's) with their 95 % intervals
(intervals.csv). A draw covers a quantity when the truth (reduced1d at the
true c and D, same settings) lies in its interval. The table: the covered
fraction per quantity with its binomial 95 % range for a true 95 %
coverage, and the mean of z^2 = ((prediction - truth) / standard error)^2
(1.04 expected: Student's t with the fit's 58 degrees of freedom).
The surface velocity's interval is included; the Bagnold surface speed
depends on c and D only through the mean-diameter profile.

A benchmark: it asserts nothing (the short version, 40 draws, is the test
"reduced1d:fit file: the 95 % intervals cover the truth ...").

Usage: benchmarks/predictionCoverage/benchmark.py [--draws 200] [--seed 1]
           [--build build/cmake] [--out benchmarks/predictionCoverage]
"""

import argparse
import csv
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

from granseg import REPOSITORY, bench

HERE = os.path.dirname(os.path.abspath(__file__))
NUMERICS = ["--cells", "30", "--time-scheme", "bdf2", "--dt", "0.05"]
TARGET = ["--theta", "26", "--t-end", "1"]
QUANTITIES = ["bottom_M1_mm", "middle_M1_mm", "top_M1_mm", "surface_velocity_m_s"]


def run(cmd):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)
    if r.returncode != 0:
        sys.exit("predictionCoverage: %s failed (exit %d): %s"
                 % (" ".join(cmd), r.returncode, r.stdout.strip()))
    return r.stdout


def final_layers(folder):
    with open(os.path.join(folder, "layers.csv")) as f:
        rows = list(csv.DictReader(f))
    last = max(float(r["t_s"]) for r in rows)
    m1 = {r["layer"]: float(r["M1_mm"]) for r in rows if float(r["t_s"]) == last}
    with open(os.path.join(folder, "case.csv")) as f:
        case = {r["key"]: r["value"] for r in csv.DictReader(f)}
    return [m1["bottom"], m1["middle"], m1["top"], float(case["surface_velocity_m_s"])]


def binomial_range(n, p, level=0.95):
    """The smallest and largest count k with P(X < k) and P(X > k) both
    below (1 - level) / 2 for X ~ Binomial(n, p)."""
    pmf = [math.comb(n, k) * p ** k * (1 - p) ** (n - k) for k in range(n + 1)]
    tail = (1 - level) / 2
    lo, acc = 0, 0.0
    while acc + pmf[lo] < tail:
        acc += pmf[lo]
        lo += 1
    hi, acc = n, 0.0
    while acc + pmf[hi] < tail:
        acc += pmf[hi]
        hi -= 1
    return lo, hi


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--draws", type=int, default=200)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--build", default=os.path.join(REPOSITORY, "build", "cmake"))
    ap.add_argument("--out", default=HERE)
    a = ap.parse_args()
    import numpy as np
    r1d = os.path.join(a.build, "reduced1d", "reduced1d")
    cal = os.path.join(a.build, "reduced1d", "reduced1d-calibrate")
    for exe in (r1d, cal):
        if not os.access(exe, os.X_OK):
            sys.exit("predictionCoverage: no %s: build it with ./Allwmake, or give --build" % exe)
    load = os.getloadavg()[0]
    start = time.time()
    work = tempfile.mkdtemp(prefix="predictionCoverage-")
    try:
        run([r1d] + NUMERICS + ["--t-end", "2", "--out", os.path.join(work, "data"), "--no-plots"])
        run([r1d] + NUMERICS + TARGET + ["--out", os.path.join(work, "truth"), "--no-plots"])
        truth = final_layers(os.path.join(work, "truth"))
        with open(os.path.join(work, "data", "layers.csv")) as f:
            rows = list(csv.DictReader(f))
        rng = np.random.default_rng(a.seed)
        covered = [0] * len(QUANTITIES)
        z2 = [0.0] * len(QUANTITIES)
        widths = [[] for _ in QUANTITIES]
        for k in range(a.draws):
            noisy = os.path.join(work, "noisy.csv")
            with open(noisy, "w") as f:
                f.write("t_s,layer,M1_mm\n")
                for r in rows:
                    m1 = float(r["M1_mm"])
                    if float(r["t_s"]) > 0:
                        m1 += rng.normal(0.0, 0.005)
                    f.write("%s,%s,%.12g\n" % (r["t_s"], r["layer"], m1))
            fit = os.path.join(work, "fit")
            run([cal] + NUMERICS + ["--c", "4e4", "--D", "2e-5", "--fit", "c,D", "--data", noisy,
                                    "--depth", "0.015", "--out", fit, "--no-plots"])
            run([r1d] + NUMERICS + TARGET + ["--fit-file", os.path.join(fit, "fitParameters"),
                                             "--out", os.path.join(work, "pred"), "--no-plots"])
            with open(os.path.join(work, "pred", "intervals.csv")) as f:
                iv = {r["quantity"]: r for r in csv.DictReader(f)}
            for q, name in enumerate(QUANTITIES):
                v, se, hw = (float(iv[name][c])
                             for c in ("value", "standard_error", "half_width"))
                covered[q] += abs(v - truth[q]) <= hw
                z2[q] += ((v - truth[q]) / se) ** 2 if se > 0 else float("nan")
                widths[q].append(hw)
            shutil.rmtree(os.path.join(work, "fit"))
            shutil.rmtree(os.path.join(work, "pred"))
    finally:
        shutil.rmtree(work, ignore_errors=True)
    lo, hi = binomial_range(a.draws, 0.95)
    header = ["quantity", "truth", "covered", "of draws", "coverage",
              "binomial 95 % range of a true 95 %", "mean z^2", "median 95 % half-width"]
    table = []
    for q, name in enumerate(QUANTITIES):
        w = sorted(widths[q])
        table.append([name, "%.6g" % truth[q], covered[q], a.draws,
                      "%.3f" % (covered[q] / a.draws),
                      "%d-%d (%.3f-%.3f)" % (lo, hi, lo / a.draws, hi / a.draws),
                      "%.3f" % (z2[q] / a.draws), "%.3g" % w[len(w) // 2]])
    notes = ["Truth c = 6e4 s^-2, D = 1.2e-5 m^2/s; data at 30 deg, layer M1 every 0.1 s to 2 s "
             "(60 values) + N(0, 0.005 mm); fit c, D from 4e4, 2e-5 (reduced1d-calibrate --out); "
             "prediction at 26 deg, 1 s (reduced1d --fit-file, intervals.csv); numerics %s; "
             "seed %d."
             % (" ".join(NUMERICS), a.seed),
             "Intervals: linearised propagation of the fit's data-scaled covariance, central "
             "differences over +-1 standard error, Student's t (r1d/fitFile.hpp)."]
    text = bench.write_result(a.out, "Coverage of reduced1d's 95 % intervals (--fit-file)",
                              header, table, notes=notes, load_before=load,
                              wall=time.time() - start)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
