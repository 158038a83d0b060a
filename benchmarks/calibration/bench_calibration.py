#!/usr/bin/python3
"""Benchmark: a 3-parameter segregation fit of reduced1d-calibrate.

Synthetic layer data: reduced1d (default discretisation: DQMOM 2 nodes, 200
cells, dt 0.01 s) with the power drag c0 = 5e4 s^-2, betaP = 0.5 (p0 = 80 Pa)
and D = 1.2e-5 m^2/s, 6 s of layer M1 every 0.1 s (60 times x 3 layers),
plus Gaussian noise of 0.005 mm (numpy, seed 1). Fit of c0, betaP, D from
c0 = 3e4, betaP = 0, D = 2.5e-5 with the same discretisation. Prints one
table row (wall time of the fit, model evaluations, iterations, the fitted
values against the truth in standard errors) and writes it to
benchmarks/calibration/result.csv with the machine and date.

Usage: /usr/bin/python3 benchmarks/calibration/bench_calibration.py [--build DIR] [--repeat N]
"""
import argparse
import csv
import datetime
import os
import platform
import re
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
TRUTH = {"c0": 5e4, "betaP": 0.5, "D": 1.2e-5}
MODEL = ["--drag", "power", "--p0", "80"]


def run(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)
    if p.returncode != 0:
        sys.exit("bench_calibration: %s failed:\n%s" % (" ".join(cmd), p.stdout))
    return p.stdout


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.path.join(TOP, "build", "cmake"),
                    help="CMake build folder with reduced1d/ (default build/cmake)")
    ap.add_argument("--repeat", type=int, default=3, help="fits timed (best is reported)")
    a = ap.parse_args()
    r1d = os.path.join(a.build, "reduced1d", "reduced1d")
    cal = os.path.join(a.build, "reduced1d", "reduced1d-calibrate")
    for exe in (r1d, cal):
        if not os.access(exe, os.X_OK):
            sys.exit("bench_calibration: %s not found: build first (./Allwmake)" % exe)
    with tempfile.TemporaryDirectory() as tmp:
        run([r1d] + MODEL + ["--c0", str(TRUTH["c0"]), "--beta-p", str(TRUTH["betaP"]),
                             "--D", str(TRUTH["D"]), "--out", os.path.join(tmp, "truth"),
                             "--no-plots"])
        src = os.path.join(tmp, "truth", "layers.csv")
        with open(src) as f:
            rows = list(csv.reader(f))
        head, body = rows[0], rows[1:]
        k = head.index("M1_mm")
        rng = np.random.default_rng(1)
        for r in body:
            r[k] = "%.12g" % (float(r[k]) + rng.normal(0.0, 0.005))
        data = os.path.join(tmp, "layers_noisy.csv")
        with open(data, "w") as f:
            csv.writer(f, lineterminator="\n").writerows([head] + body)
        best = None
        for _ in range(a.repeat):
            # reduced1d's layers.csv has no depth_m: the data's depth (the default 0.015 m)
            out = run([cal] + MODEL + ["--c0", "3e4", "--beta-p", "0", "--D", "2.5e-5",
                                       "--fit", "c0,betaP,D", "--data", data, "--depth", "0.015"])
            m = re.search(r"(\d+) iterations, (\d+) model evaluations.*?, ([0-9.]+) s", out)
            seconds = float(m.group(3))
            if best is None or seconds < best[0]:
                best = (seconds, int(m.group(1)), int(m.group(2)), out)
    seconds, iterations, evaluations, out = best
    fitted = {}
    for name in TRUTH:
        m = re.search(r"^\s+%s\s+(\S+)\s+(\S+)" % name, out, re.M)
        fitted[name] = (float(m.group(1)), float(m.group(2)))
    machine = "%s, %d cores" % (platform.processor() or platform.machine(), os.cpu_count())
    load = os.getloadavg()[0]
    date = datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M UTC")
    print("reduced1d-calibrate: 3-parameter segregation fit (c0, betaP, D) to 6 s of layer M1 "
          "(60 times x 3 layers, noise 0.005 mm)")
    print("%-10s %-12s %-11s %-6s  %s" % ("wall [s]", "evaluations", "iterations", "load",
                                          "fitted (truth, z = error/SE)"))
    desc = ", ".join("%s %.4g +- %.2g (%.4g, z %.2f)" % (n, v, s, TRUTH[n], (v - TRUTH[n]) / s)
                     for n, (v, s) in fitted.items())
    print("%-10.2f %-12d %-11d %-6.1f  %s" % (seconds, evaluations, iterations, load, desc))
    print("target: <= 5 s; %s" % ("met" if seconds <= 5.0 else "NOT met"))
    path = os.path.join(HERE, "result.csv")
    with open(path + ".tmp", "w") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["date", "machine", "load_1min", "wall_s", "model_evaluations",
                    "iterations"]
                   + ["%s_fit" % n for n in TRUTH] + ["%s_se" % n for n in TRUTH])
        w.writerow([date, machine, "%.1f" % load, "%.3f" % seconds, evaluations, iterations]
                   + ["%.6g" % fitted[n][0] for n in TRUTH]
                   + ["%.3g" % fitted[n][1] for n in TRUTH])
    os.replace(path + ".tmp", path)
    print("wrote %s" % os.path.relpath(path, TOP))


if __name__ == "__main__":
    main()
