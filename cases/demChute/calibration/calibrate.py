#!/usr/bin/python3
"""reduced1d against the DEM: RMS layer-M1 errors of calibrated closures.

Reads the DEM results copied read-only from branch `dem`
(cases/demChute/calibration/data/<run>/{layers,velocity,bed}.csv,
psd_realised.csv, run.json; one run per angle) and prints the table of issue
11 section 5 (RMS of layer M1, model - DEM, over the DEM times in (0, T],
all three layers, mm) at the main angle:

  (i)   the paper's values (c 6e4, D 1.2e-5, mu(I) of the paper) under
        --flow bagnold, --flow startup and --kinematics (the DEM's velocity);
  (ii)  fitted constant c, D;
  (iii) each closure fitted: harmonic and logRatio (c, D), power drag
        (c0, betaP, D), shear-scaled D (c, a, D0), power drag with
        shear-scaled D (c0, betaP, a), and with the drag's I-dependence as
        well (c0, betaP, betaI, a; I_r = 0.1),
  each with --flow startup (mu(I) fitted first to the shear of the DEM's
  late velocity profiles of all runs, the base slip removed: mu_s, mu_2, I0
  from three or more angles, mu_s and I0 from two, I0 from one) and with
  --kinematics; each fitted at the main angle, fitted on all angles jointly
  (RMS at the main angle), and leave-one-angle-out: fitted on the other
  angles and predicting the one left out.
Every run uses the DEM run's own depth (layers.csv depth_m), bulk solid
fraction (bed.csv) and realised PSD, the class-resolved method and 100
cells. Writes table.csv beside this script (or into --out DIR). Needs build/cmake/reduced1d.

Usage: /usr/bin/python3 cases/demChute/calibration/calibrate.py [--data DIR] [--main RUN]
       [--build DIR] [--t-end T] [--quick]
"""
import argparse
import csv
import math
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(os.path.dirname(HERE)))
sys.path.insert(0, os.path.join(TOP, "python"))
from granseg import textfile  # noqa: E402
PAPER = ["--c", "6e4", "--D", "1.2e-5", "--mu-s", "0.176", "--mu-2", "0.643", "--I0", "0.279"]
NUMERICS = ["--method", "classes", "--cells", "100", "--dt", "0.02"]
# closure name, model flags (start values), fitted parameters
CONSTANT = ["--c", "6e4", "--D", "1.2e-5"]
CLOSURES = [
    ("marks2012, constant c, D", CONSTANT, "c,D"),
    ("harmonic, constant c, D", ["--segregation-velocity", "harmonic"] + CONSTANT, "c,D"),
    ("logRatio, constant c, D", ["--segregation-velocity", "logRatio"] + CONSTANT, "c,D"),
    ("marks2012, power c0 betaP, D",
     ["--drag", "power", "--c0", "6e4", "--p0", "80", "--D", "1.2e-5"], "c0,betaP,D"),
    ("marks2012, c, shearScaled a D0",
     ["--c", "6e4", "--diffusivity", "shearScaled", "--D-a", "0.05", "--D0", "2e-6"], "c,a,D0"),
    ("marks2012, power c0 betaP, shearScaled a",
     ["--drag", "power", "--c0", "6e4", "--p0", "80", "--diffusivity", "shearScaled",
      "--D-a", "0.1"], "c0,betaP,a"),
    # the drag's inertial-number dependence as well (segregation per strain
    # changing with I): the 30 deg DEM accelerates, its I rises
    ("marks2012, power c0 betaP betaI, shearScaled a",
     ["--drag", "power", "--c0", "6e4", "--p0", "80", "--I-r", "0.1", "--beta-I", "0.1",
      "--diffusivity", "shearScaled", "--D-a", "0.1"], "c0,betaP,betaI,a"),
]


class Failure(Exception):
    pass


def read_csv(path):
    """Rows of a CSV file as dicts; Failure naming the file for a binary,
    empty, unreadable or ragged one (granseg.textfile)."""
    text = textfile.read_text(path, "CSV file", Failure)
    rows = list(csv.DictReader(text.splitlines()))
    if not rows:
        raise Failure("%s: no data rows" % path)
    if any(None in r or None in r.values() for r in rows):
        raise Failure("%s: rows with more or fewer fields than the header" % path)
    return rows


def load_run(folder, t_end):
    need = ("layers.csv", "velocity.csv", "bed.csv", "run.json")
    missing = [n for n in need if not os.path.isfile(os.path.join(folder, n))]
    if missing:
        raise Failure("%s: missing %s" % (folder, ", ".join(missing)))
    try:
        return _load_run(folder, t_end)
    except (KeyError, ValueError) as e:
        raise Failure("%s: %s %s in run.json, bed.csv or layers.csv, expected a DEM result "
                      "folder of cases/demChute/postProcess.py"
                      % (folder, "no column or key" if isinstance(e, KeyError) else "bad value", e))


def _load_run(folder, t_end):
    info = textfile.read_json(os.path.join(folder, "run.json"), "run file", Failure)
    bed = [r for r in read_csv(os.path.join(folder, "bed.csv")) if float(r["t_s"]) > 0]
    if not bed:
        raise Failure("%s: no bed.csv rows after t = 0" % folder)
    layers = read_csv(os.path.join(folder, "layers.csv"))
    read_csv(os.path.join(folder, "velocity.csv"))   # a text CSV, before the fits read it
    t_last = max(float(r["t_s"]) for r in layers)
    psd = os.path.join(folder, "psd_realised.csv")
    return {"name": os.path.basename(os.path.normpath(folder)), "folder": folder,
            "theta": float(info["theta_deg"]),
            "depth": sum(float(r["depth_m"]) for r in bed) / len(bed),
            "phi": sum(float(r["solid_fraction"]) for r in bed) / len(bed),
            "t_end": min(t_end, t_last),
            "psd": psd if os.path.isfile(psd) else os.path.join(TOP, "data",
                                                                "seed_psd_10class.csv"),
            "layers": os.path.join(folder, "layers.csv"),
            "velocity": os.path.join(folder, "velocity.csv"),
            # the grain density of the run (Allrun -rho; 2000, Table 2, before it recorded it)
            "rho_p": float(info.get("material", {}).get("rho_kg_m3", 2000.0))}


def set_flags(run):
    return ["--theta", "%g" % run["theta"], "--depth", "%.6g" % run["depth"],
            "--phi", "%.6g" % run["phi"], "--psd", run["psd"]]


def run_tool(cmd):
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True)
    except OSError as e:
        raise Failure("%s: cannot run it (%s): build it with ./Allwmake, or give --build"
                      % (cmd[0], e.strerror or e))
    if p.returncode != 0:
        raise Failure(p.stderr.strip() or p.stdout.strip())
    return p.stdout


def layer_m1(path, t_end):
    """{(t rounded, layer): M1} for 0 < t <= t_end."""
    out = {}
    for r in read_csv(path):
        t = float(r["t_s"])
        if 0.0 < t <= t_end + 1e-9:
            out[(round(t, 6), r["layer"])] = float(r["M1_mm"])
    return out


def rms_against_dem(r1d, run, flags, work, tag):
    """RMS of layer M1 of a reduced1d run against the DEM at the DEM's times."""
    out = os.path.join(work, tag)
    run_tool([r1d] + NUMERICS + flags + set_flags(run) +
             ["--t-end", "%g" % run["t_end"], "--out", out, "--no-plots"])
    model = layer_m1(os.path.join(out, "layers.csv"), run["t_end"])
    dem = layer_m1(run["layers"], run["t_end"])
    err = [model[k] - v for k, v in dem.items() if k in model]
    if len(err) < len(dem) // 2:
        raise Failure("%s: DEM times not on reduced1d's 0.1 s output grid" % run["name"])
    return math.sqrt(sum(e * e for e in err) / len(err))


def fitted_flags(stdout):
    lines = stdout.splitlines()
    for k, line in enumerate(lines):
        if line.strip() == "as reduced1d flags:":
            return lines[k + 1].split()
    raise Failure("no fitted flags in the calibration output")


def calibrate(cal, runs, base, fit, mode, with_velocity=False, velocity_from=None):
    """Fit on runs; returns (fitted reduced1d flags, stdout)."""
    cmd = [cal] + NUMERICS + base + ["--fit", fit]
    for run in runs:
        cmd += ["--data", run["layers"], "--t-max", "%g" % run["t_end"]] + set_flags(run)
        if mode == "kinematics":
            cmd += ["--kinematics", run["velocity"]]
        else:
            cmd += ["--flow", "startup"]
        if with_velocity:
            cmd += ["--velocity", run["velocity"],
                    "--velocity-from", "%g" % velocity_from[run["name"]]]
    out = run_tool(cmd)
    return fitted_flags(out), out


def fit_rheology(cal, runs):
    """mu(I) from the DEM's velocity over the last second of each run.

    The shear only (--base-slip: the DEM slips over its rough base, the
    model has no slip); from the paper's values, I0 from one angle, mu_s
    and I0 from two, all three from three or more.
    """
    names = {1: ["I0"], 2: ["muS", "I0"]}.get(len(runs), ["muS", "mu2", "I0"])
    cmd = [cal, "--flow", "startup", "--fit", ",".join(names)] + PAPER[4:]
    for run in runs:
        cmd += ["--velocity", run["velocity"], "--velocity-from", "%g" % (run["t_end"] - 1.0),
                "--base-slip"] + set_flags(run)
    out = run_tool(cmd)
    flags = fitted_flags(out)
    mu = []
    for key in ("--mu-s", "--mu-2", "--I0"):
        mu += [key, flags[flags.index(key) + 1]]
    return mu, out


def flow_flags(mode, run):
    return ["--kinematics", run["velocity"]] if mode == "kinematics" else ["--flow", "startup"]


def table(r1d, cal, runs, main_run, closures, work):
    """The rows (model, flow, fitted flags, RMS, warnings)."""
    rows = []
    mu, mu_out = fit_rheology(cal, runs)
    print("mu(I) fitted to the DEM velocity (last 1 s of %s): %s"
          % (", ".join(r["name"] for r in runs), " ".join(mu)))
    for line in mu_out.splitlines():
        if "residual RMS of the velocity" in line or "warning" in line:
            print("  " + line.strip())
    for mode, flags in (("bagnold", ["--flow", "bagnold"]), ("startup", ["--flow", "startup"]),
                        ("kinematics", ["--kinematics", main_run["velocity"]])):
        rms = rms_against_dem(r1d, main_run, PAPER + flags, work, "paper-" + mode)
        rows.append(("paper's values", mode, "-", rms, ""))
    for name, start, fit in closures:
        for mode in ("startup", "kinematics"):
            base = start + (mu if mode == "startup" else [])
            flags, out = calibrate(cal, [main_run], base, fit, mode)
            rms = rms_against_dem(r1d, main_run, flags + flow_flags(mode, main_run), work,
                                  "fit-%s-%s" % (fit, mode))
            warn = "; ".join(x.strip()[9:] for x in out.splitlines()
                             if x.strip().startswith("warning"))
            rows.append((name, mode, " ".join(flags[:-6]), rms, warn))
            if len(runs) < 2:
                continue
            mu_all = mu if mode == "startup" else []
            fl, out = calibrate(cal, runs, start + mu_all, fit, mode)
            rms = rms_against_dem(r1d, main_run, fl + flow_flags(mode, main_run), work,
                                  "all-%s-%s" % (fit, mode))
            warn = "; ".join(x.strip()[9:] for x in out.splitlines()
                             if x.strip().startswith("warning"))
            rows.append((name + " [fit all angles]", mode, " ".join(fl[:-6]), rms, warn))
            for left in runs:
                others = [r for r in runs if r is not left]
                mu_o = fit_rheology(cal, others)[0] if mode == "startup" else []
                fl, _ = calibrate(cal, others, start + mu_o, fit, mode)
                pr = rms_against_dem(r1d, left, fl + flow_flags(mode, left), work,
                                     "loao-%s-%s-%s" % (fit, mode, left["name"]))
                rows.append((name + " [predict %s]" % left["name"], mode, " ".join(fl[:-6]),
                             pr, ""))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", default=os.path.join(HERE, "data"))
    ap.add_argument("--main", default="theta30")
    ap.add_argument("--build", default=os.path.join(TOP, "build", "cmake"))
    ap.add_argument("--t-end", type=float, default=6.0)
    ap.add_argument("--quick", action="store_true", help="marks2012 c, D only")
    ap.add_argument("--out", default=HERE,
                    help="folder for table.csv (default: beside this script, the project's "
                         "calibration; give your own for your runs)")
    a = ap.parse_args()
    if not (math.isfinite(a.t_end) and a.t_end > 1.0):
        # (was: "--velocity-from nan" from reduced1d-calibrate, a flag not given)
        sys.stderr.write("calibrate.py: --t-end %s: expected a finite end time > 1 s (the "
                         "velocity is fitted over the last 1 s)\n" % a.t_end)
        return 2
    r1d = os.path.join(a.build, "reduced1d", "reduced1d")
    cal = os.path.join(a.build, "reduced1d", "reduced1d-calibrate")
    try:
        folders = sorted(os.path.join(a.data, d) for d in os.listdir(a.data)
                         if os.path.isfile(os.path.join(a.data, d, "layers.csv")))
        runs = [load_run(f, a.t_end) for f in folders]
        if not runs:
            raise Failure("%s: no runs (folders with layers.csv)" % a.data)
        main_run = [r for r in runs if r["name"] == a.main]
        if not main_run:
            raise Failure("no run %s in %s" % (a.main, a.data))
        main_run = main_run[0]
        closures = CLOSURES[:1] if a.quick else CLOSURES
        with tempfile.TemporaryDirectory() as work:
            rows = table(r1d, cal, runs, main_run, closures, work)
        print("\nRMS of layer M1, reduced1d - DEM, over (0, %g] s, mm, at %s (%g deg); "
              "[predict RUN] rows at RUN, fitted on the others:" %
              (main_run["t_end"], main_run["name"], main_run["theta"]))
        print("%-58s %-11s %8s  %s" % ("model", "flow", "RMS", "fitted set"))
        for r in rows:
            note = ("  (" + r[4] + ")") if r[4] else ""
            print("%-58s %-11s %8.4f  %s%s" % (r[0], r[1], r[3], r[2], note))
        os.makedirs(a.out, exist_ok=True)
        path = os.path.join(a.out, "table.csv")
        with open(path + ".tmp", "w") as f:
            w = csv.writer(f, lineterminator="\n")
            w.writerow(["model", "flow", "rms_M1_mm", "fitted_flags", "warnings"])
            for r in rows:
                w.writerow([r[0], r[1], "%.5f" % r[3], r[2], r[4]])
        os.replace(path + ".tmp", path)
        print("wrote %s" % path)
    except Failure as e:
        sys.stderr.write("calibrate.py: %s\n" % e)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
