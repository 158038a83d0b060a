#!/usr/bin/python3
"""Benchmark: the whole calibration table of cases/demChute/calibration and
the time step its fits use.

Part "table": runs cases/demChute/calibration/calibrate.py (7 closures x 2
flows, each fitted at 30 deg, on all three angles and leave-one-angle-out:
70 fits and their scoring runs) once per configuration of --configs
(JOBS:THREADS[:DT], fits at once : model runs at once within a fit : the
time step, default 0.02 s), writing
its table.csv into a temporary folder, and prints per configuration the
wall time, the CPU time (user + sys of every fit and run: independent of
the machine's load, unlike the wall time) and whether the fitted values
and RMS, in the digits the table prints, are those of the committed
cases/demChute/calibration/table.csv.

Part "dt": the time step of the fits (calibrate.py's --dt 0.02, bdf2,
100 cells, classes). For the 30 deg run with the power drag and a
shear-scaled D fitted there (c0, betaP, a; the row of fit_theta30/), under
the startup flow and under the DEM's kinematics: (i) the forward error,
the largest |layer M1(dt) - layer M1(dt_ref)| over the 60 DEM times and
three layers at the fitted parameters, dt_ref = 0.0025 s, against the data
noise of the fits (sigma_M1 0.005 mm); (ii) the fit itself repeated at
each dt: its fitted values, layer RMS against the DEM and CPU time.

Writes benchmarks/calibration/table_result.md and dt_result.md (or --out).

Usage: /usr/bin/python3 benchmarks/calibration/bench_table.py [--build DIR]
       [--only table|dt] [--configs 2:2,2:2:0.04] [--out DIR]
"""
import argparse
import csv
import os
import re
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(TOP, "python"))
from granseg import bench  # noqa: E402

CAL_DIR = os.path.join(TOP, "cases", "demChute", "calibration")
SCRIPT = os.path.join(CAL_DIR, "calibrate.py")
DATA = os.path.join(CAL_DIR, "data", "theta30")
# the fit of fit_theta30/ (calibrate.py's closure "marks2012, power c0
# betaP, shearScaled a"), and the run's depth, solid fraction and PSD
CLOSURE = ["--drag", "power", "--c0", "6e4", "--p0", "80", "--diffusivity", "shearScaled",
           "--D-a", "0.1"]
FIT = "c0,betaP,a"
DTS = [0.005, 0.01, 0.02, 0.04, 0.1]
DT_REF = 0.0025
SIGMA_M1 = 0.005


class Failure(Exception):
    pass


def run(cmd):
    """stdout of cmd and its CPU time (user + sys of it and its children)."""
    t0 = os.times()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True)
    t1 = os.times()
    if p.returncode != 0:
        raise Failure("%s failed: %s" % (" ".join(cmd[:2]), (p.stderr or p.stdout).strip()))
    return p.stdout, (t1.children_user - t0.children_user + t1.children_system
                      - t0.children_system)


def table_digits(path):
    """{(model, flow): (RMS, fitted flags)}: what the table prints."""
    with open(path) as f:
        return {(r["model"], r["flow"]): ("%.4f" % float(r["rms_M1_mm"]), r["fitted_flags"])
                for r in csv.DictReader(f)}


def part_table(a, out_rows):
    committed = table_digits(os.path.join(CAL_DIR, "table.csv"))
    for config in a.configs.split(","):
        fields = config.split(":")
        jobs, threads = int(fields[0]), int(fields[1])
        dt = fields[2] if len(fields) > 2 else "0.02"
        with tempfile.TemporaryDirectory() as tmp:
            csv_path = os.path.join(tmp, "table.csv")
            w0 = time.time()
            try:
                _, cpu = run([sys.executable, SCRIPT, "--build", a.build, "--jobs", str(jobs),
                              "--threads", str(threads), "--dt", dt, "--csv", csv_path])
            except Failure as e:
                # a fit that does not converge at this step: the row says so
                out_rows.append([jobs, threads, dt, "-", "-", "-", "%.1f" % os.getloadavg()[0],
                                 "no table: %s" % e])
                print("%-5d %-8d %-6s no table: %s" % (jobs, threads, dt, e))
                continue
            wall = time.time() - w0
            load = os.getloadavg()[0]
            new = table_digits(csv_path)
        rms_same = sum(1 for k in committed if k in new and new[k][0] == committed[k][0])
        flags_same = sum(1 for k in committed if k in new and new[k][1] == committed[k][1])
        same = ("RMS identical in %d, fitted values in %d of %d rows%s"
                % (rms_same, flags_same, len(committed),
                   "" if len(new) == len(committed) else " (%d rows made)" % len(new)))
        out_rows.append([jobs, threads, dt, "%.1f" % wall, "%.1f" % cpu, "%.1f" % (cpu / 2.0),
                         "%.1f" % load, same])
        print("%-5d %-8d %-6s %-9.1f %-9.1f %-12.1f %-5.1f %s"
              % (jobs, threads, dt, wall, cpu, cpu / 2.0, load, same))


def reduced1d_m1(r1d, flags, dt, tmp, tag):
    """{(t, layer): M1} of a reduced1d run at the DEM's times."""
    out = os.path.join(tmp, tag)
    run([r1d, "--method", "classes", "--cells", "100", "--time-scheme", "bdf2", "--dt", repr(dt),
         "--t-end", "6", "--no-plots", "--out", out] + flags)
    with open(os.path.join(out, "layers.csv")) as f:
        return {(round(float(r["t_s"]), 6), r["layer"]): float(r["M1_mm"])
                for r in csv.DictReader(f) if float(r["t_s"]) > 0}


def set_flags():
    """The 30 deg run's depth, solid fraction and PSD as calibrate.py sets them."""
    sys.path.insert(0, CAL_DIR)
    import calibrate
    run_ = calibrate.load_run(DATA, 6.0)
    return calibrate.set_flags(run_), run_


def part_dt(a, forward_rows, fit_rows):
    r1d = os.path.join(a.build, "reduced1d", "reduced1d")
    cal = os.path.join(a.build, "reduced1d", "reduced1d-calibrate")
    flags, run_ = set_flags()
    sys.path.insert(0, CAL_DIR)
    import calibrate
    mu = calibrate.fit_rheology(cal, [calibrate.load_run(os.path.join(CAL_DIR, "data", d), 6.0)
                                      for d in ("theta24", "theta26", "theta30")])[0]
    with tempfile.TemporaryDirectory() as tmp:
        for mode in ("startup", "kinematics"):
            flow = calibrate.flow_flags(mode, run_)
            fitted = {}
            for dt in DTS:
                cmd = [cal, "--method", "classes", "--cells", "100", "--dt", repr(dt),
                       "--threads", "1"] + CLOSURE + (mu if mode == "startup" else []) + \
                      ["--fit", FIT, "--data", run_["layers"], "--t-max", "6"] + flags + \
                      (["--flow", "startup"] if mode == "startup"
                       else ["--kinematics", run_["velocity"]])
                text, cpu = run(cmd)
                fl = calibrate.fitted_flags(text)
                fitted[dt] = fl
                rms = calibrate.rms_against_dem(r1d, run_, fl + calibrate.flow_flags(mode, run_),
                                                tmp, "rms-%s-%g" % (mode, dt))
                vals = {k: fl[fl.index(k) + 1] for k in ("--c0", "--beta-p", "--D-a")}
                fit_rows.append([mode, dt, vals["--c0"], vals["--beta-p"], vals["--D-a"],
                                 "%.4f" % rms, "%.2f" % cpu])
                print("fit %-10s dt %-6g c0 %-9s betaP %-9s a %-9s RMS %.4f mm  CPU %.2f s"
                      % (mode, dt, vals["--c0"], vals["--beta-p"], vals["--D-a"], rms, cpu))
            # the forward error at the dt = 0.02 fit's parameters
            model = fitted[0.02] + flags
            ref = reduced1d_m1(r1d, model + flow, DT_REF, tmp, "ref-" + mode)
            for dt in DTS:
                t0 = os.times()
                m1 = reduced1d_m1(r1d, model + flow, dt, tmp, "fwd-%s-%g" % (mode, dt))
                t1 = os.times()
                err = max(abs(m1[k] - v) for k, v in ref.items())
                forward_rows.append([mode, dt, "%.2e" % err, "%.3f" % (err / SIGMA_M1),
                                     "%.3f" % (t1.children_user - t0.children_user
                                               + t1.children_system - t0.children_system)])
                print("forward %-10s dt %-6g max |M1 - M1_ref| %.2e mm (%.3f sigma_M1)"
                      % (mode, dt, err, err / SIGMA_M1))


def write_named(out, name, *args, **kwargs):
    """bench.write_result under OUT/NAME_result.{md,csv} (OUT/result.csv is
    bench_calibration.py's)."""
    with tempfile.TemporaryDirectory(dir=out) as tmp:
        bench.write_result(tmp, *args, **kwargs)
        for ext in ("md", "csv"):
            os.replace(os.path.join(tmp, "result." + ext),
                       os.path.join(out, "%s_result.%s" % (name, ext)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", default=os.path.join(TOP, "build", "cmake"))
    ap.add_argument("--only", choices=("table", "dt"))
    ap.add_argument("--configs", default="%d:%d,%d:%d:0.04" % ((os.cpu_count() or 1,) * 4),
                    help="JOBS:THREADS[:DT],... of the table runs (default the cores, and the "
                         "cores at dt 0.04 s)")
    ap.add_argument("--out", default=HERE)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    one = r"[1-9]\d*:[1-9]\d*(:(0\.\d*[1-9]\d*|0?\.1))?"
    if not re.fullmatch("%s(,%s)*" % (one, one), a.configs):
        sys.exit("bench_table: --configs %s: expected JOBS:THREADS[:DT],... with JOBS, THREADS "
                 ">= 1 and DT in (0, 0.1], e.g. 1:1,2:2,2:2:0.04" % a.configs)
    for exe in ("reduced1d", "reduced1d-calibrate"):
        if not os.access(os.path.join(a.build, "reduced1d", exe), os.X_OK):
            sys.exit("bench_table: %s not found in %s/reduced1d: build first (./Allwmake)"
                     % (exe, a.build))
    try:
        if a.only in (None, "table"):
            load0 = os.getloadavg()[0]
            w0 = time.time()
            rows = []
            print("calibrate.py, the whole table (70 fits):")
            print("%-5s %-8s %-6s %-9s %-9s %-12s %-5s %s"
                  % ("jobs", "threads", "dt", "wall [s]", "CPU [s]", "CPU / 2 [s]", "load",
                     "against the committed table.csv"))
            part_table(a, rows)
            write_named(
                a.out, "table", "The calibration table in a minute (issue 24)",
                ["jobs (fits at once)", "threads (runs per fit)", "dt [s]", "wall [s]",
                 "CPU user+sys [s]", "CPU / 2 [s] (wall on the 2 idle cores)", "load at the end",
                 "printed digits against the committed table"],
                rows, load_before=load0, wall=time.time() - w0,
                notes=["calibrate.py of cases/demChute/calibration: 70 fits (7 closures x 2 flows "
                       "x fitted at 30 deg, on all angles, 3 leave-one-out) and 73 scoring runs. "
                       "CPU time is the sum over all processes: independent of the load the "
                       "other users put on the machine; the wall time is not."])
        if a.only in (None, "dt"):
            load0 = os.getloadavg()[0]
            w0 = time.time()
            forward, fits = [], []
            part_dt(a, forward, fits)
            notes = ["Forward error at the dt = 0.02 s fit's parameters: the largest |layer M1(dt) "
                     "- layer M1(%g s)| over the 60 DEM times x 3 layers, bdf2, 100 cells, "
                     "classes; sigma_M1 = %g mm is the noise the fits weight the data with."
                     % (DT_REF, SIGMA_M1), "",
                     bench.markdown_table(["flow", "dt [s]", "max error [mm]", "/ sigma_M1",
                                           "CPU of the run [s]"], forward), "",
                     "The fit (c0, betaP, a at 30 deg, --threads 1) repeated at each dt:"]
            write_named(
                a.out, "dt", "The time step of the calibration's fits (issue 24)",
                ["flow", "dt [s]", "c0", "betaP", "a", "RMS against the DEM [mm]",
                 "CPU of the fit [s]"], fits, notes=notes, load_before=load0,
                wall=time.time() - w0)
    except (Failure, calibrate_failure()) as e:
        sys.exit("bench_table: %s" % e)
    return 0


def calibrate_failure():
    sys.path.insert(0, CAL_DIR)
    import calibrate
    return calibrate.Failure


if __name__ == "__main__":
    sys.exit(main())
