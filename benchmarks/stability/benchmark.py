#!/usr/bin/python3
"""Stability map of reduced1d on stiff and extreme cases (issue 24).

Runs reduced1d-stability (stability.cpp: every method, DQMOM 2 and 3 nodes
and classes, with every time scheme, euler, bdf2 and adaptive, on the
paper's chute and on strong segregation (c down to 1 s^-2, sizes up to
10:1), vanishing D, a nearly monodisperse PSD, bimodal PSDs with a gap,
thin beds of 3-5 cells, angles up to atan(mu_2), the power drag at the
edges of the DEM-calibrated betaP and betaI, and the flow from rest; 100
cells, dt 0.01 s, 6 s) and prints one row per case and method: whether the
weights stayed in [0, 1], the worst member volume and M0 errors, and per
scheme the error of layer M1 against the same method refined (200 cells,
dt 0.0025 s, bdf2), the step halvings (and BDF2 steps redone with euler),
the CPU time; a failed run's message and whether it names a remedy.

Writes OUT/stability.csv (every run), OUT/result.md (the table, the
command, the machine) and OUT/stability.png (the map and error against
CPU time). OUT defaults to benchmarks/stability.

Usage: /usr/bin/python3 benchmarks/stability/benchmark.py [--stability EXE] [--quick] [--out DIR]
       [--table CSV]
  --quick   to 1 s instead of 6 s
  --table   the table, result.md and figure of an earlier run's stability.csv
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

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(TOP, "python"))
from granseg import bench  # noqa: E402

SCHEMES = ("euler", "bdf2", "adaptive")
METHODS = ("dqmom 2", "dqmom 3", "classes")
# a failure's message names a remedy when it names one of these
REMEDIES = ("--D", "--dt", "--nodes", "classes", "--c", "--cells", "--theta", "tolerance")


def num(v):
    return float(v) if v not in ("", None) else float("nan")


def fmt(v, spec="%.1e"):
    return "-" if not math.isfinite(v) else spec % v


def summarise(rows):
    """One row per (case, method): the schemes side by side."""
    out = []
    keys = []
    for r in rows:
        k = (r["group"], r["case"], r["method"])
        if k not in keys:
            keys.append(k)
    for k in keys:
        runs = {r["scheme"]: r for r in rows if (r["group"], r["case"], r["method"]) == k}
        ok = [r for r in runs.values() if r["status"] == "ok"]
        failed = [r for r in runs.values() if r["status"] == "failed"]
        na = [r for r in runs.values() if r["status"] == "n/a"]
        if na and not ok and not failed:
            out.append(list(k[1:2]) + [k[2], "n/a: " + na[0]["message"], "", "", "", "", "", ""])
            continue
        bounded = ("yes" if all(r["weights_in_0_1"] == "yes" for r in ok) else "NO") if ok else "-"
        vol = max((num(r["volume_error"]) for r in ok), default=float("nan"))
        m0 = max((num(r["m0_error"]) for r in ok), default=float("nan"))

        def per(field, spec):
            cells = []
            for s in SCHEMES:
                r = runs.get(s)
                if r is None or r["status"] == "n/a":
                    cells.append("n/a")
                elif r["status"] == "failed":
                    cells.append("FAIL")
                else:
                    cells.append(spec(r) if field is None else fmt(num(r[field]), spec))
            return " / ".join(cells)

        err = per("m1_error_vs_refined", "%.1e")
        halv = per(None, lambda r: "%s (%s)" % (r["halvings"], r["euler_fallbacks"]))
        cpu = per("cpu_s", "%.3f")
        msg = ""
        ref_failed = [r for r in ok if r["message"].startswith("refined run: ")]
        if ref_failed and not failed:
            m = ref_failed[0]["message"]
            msg = m[:120] + ("..." if len(m) > 120 else "")
        if failed:
            m = failed[0]["message"]
            named = any(t in m for t in REMEDIES)
            msg = "%s; remedy named: %s" % (m[:160] + ("..." if len(m) > 160 else ""),
                                            "yes" if named else "NO")
        out.append([k[1], k[2], bounded, fmt(vol), fmt(m0), err, halv, cpu, msg])
    return out


def figure(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    cases = []
    for r in rows:
        if r["case"] not in cases:
            cases.append(r["case"])
    cols = [(m, s) for m in METHODS for s in SCHEMES]
    grid = np.full((len(cases), len(cols)), np.nan)
    marks = {}
    for r in rows:
        i, j = cases.index(r["case"]), cols.index((r["method"], r["scheme"]))
        if r["status"] == "ok":
            e = num(r["m1_error_vs_refined"])
            grid[i, j] = math.log10(max(e, 1e-16)) if math.isfinite(e) else np.nan
            if not math.isfinite(e):
                marks[(i, j)] = "r"
            if r["weights_in_0_1"] != "yes":
                marks[(i, j)] = "!"
        else:
            marks[(i, j)] = "X" if r["status"] == "failed" else "-"
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(15, 0.32 * len(cases) + 2.5),
                                 gridspec_kw={"width_ratios": [1.4, 1]})
    im = ax.imshow(grid, aspect="auto", cmap="viridis", vmin=-12, vmax=-1)
    for (i, j), m in marks.items():
        ax.text(j, i, m, ha="center", va="center", color="red" if m == "X" else "gray",
                fontsize=9, fontweight="bold")
    ax.set_yticks(range(len(cases)))
    ax.set_yticklabels(cases, fontsize=7)
    ax.set_xticks(range(len(cols)))
    ax.set_xticklabels(["%s\n%s" % c for c in cols], fontsize=7)
    ax.set_title("log10 max rel. error of layer M1 vs refined run\n"
                 "X failed (message), r ran but its refined run failed, - not applicable, "
                 "! weight outside [0, 1]", fontsize=9)
    fig.colorbar(im, ax=ax, fraction=0.04)
    colours = {"euler": "tab:blue", "bdf2": "tab:orange", "adaptive": "tab:green"}
    shapes = {"dqmom 2": "o", "dqmom 3": "s", "classes": "^"}
    for m in METHODS:
        for s in SCHEMES:
            pts = [(num(r["cpu_s"]), num(r["m1_error_vs_refined"])) for r in rows
                   if r["method"] == m and r["scheme"] == s and r["status"] == "ok"]
            pts = [(c, max(e, 1e-16)) for c, e in pts if math.isfinite(e) and c > 0]
            if pts:
                bx.scatter(*zip(*pts), s=14, marker=shapes[m], color=colours[s], alpha=0.7,
                           label="%s, %s" % (m, s))
    bx.set_xscale("log")
    bx.set_yscale("log")
    bx.set_xlabel("CPU time of the run [s]")
    bx.set_ylabel("max rel. error of layer M1 vs refined")
    bx.set_title("error against cost, every case", fontsize=9)
    bx.legend(fontsize=6, ncol=3)
    fig.tight_layout()
    fig.savefig(path + ".tmp.png", dpi=110)
    plt.close(fig)
    os.replace(path + ".tmp.png", path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--stability", default=os.path.join(TOP, "build", "cmake", "benchmarks",
                                                        "stability", "reduced1d-stability"))
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--table", help="present this earlier stability.csv instead of running")
    ap.add_argument("--out", default=HERE)
    a = ap.parse_args()
    if not os.access(a.stability, os.X_OK):
        sys.exit("stability: %s not found: build first (./Allwmake), or give --stability"
                 % a.stability)
    os.makedirs(a.out, exist_ok=True)
    load0 = os.getloadavg()[0]
    w0 = time.time()
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "stability.csv")
        if a.table:
            shutil.copyfile(a.table, path)
        else:
            cmd = [a.stability, "--csv", path] + (["--quick"] if a.quick else [])
            p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               universal_newlines=True)
            if p.returncode != 0:
                sys.exit("stability: %s failed: %s" % (" ".join(cmd), p.stderr.strip()))
        with open(path) as f:
            rows = list(csv.DictReader(f))
        if not rows or "m1_error_vs_refined" not in rows[0]:
            sys.exit("stability: %s: no rows of reduced1d-stability" % (a.table or path))
        shutil.copyfile(path, os.path.join(a.out, "stability.csv.tmp"))
    os.replace(os.path.join(a.out, "stability.csv.tmp"), os.path.join(a.out, "stability.csv"))
    header = ["case", "method", "weights in [0, 1]", "volume error", "max |M0 - 1|",
              "M1 error vs refined: euler / bdf2 / adaptive",
              "halvings (euler redos): euler / bdf2 / adaptive", "CPU [s]: euler / bdf2 / adaptive",
              "failure"]
    table = summarise(rows)
    for r in table:
        print(" | ".join(str(v) for v in r))
    ok = [r for r in rows if r["status"] == "ok"]
    failed = [r for r in rows if r["status"] == "failed"]
    unnamed = [r for r in failed if not any(t in r["message"] for t in REMEDIES)]
    summary = ("%d runs: %d ran, %d failed with a message (%d of them without a remedy named), "
               "%d not applicable; %d ran with a weight outside [0, 1]; the largest volume "
               "error of a member %.1e, of |M0 - 1| %.1e."
               % (len(rows), len(ok), len(failed), len(unnamed),
                  len(rows) - len(ok) - len(failed),
                  sum(1 for r in ok if r["weights_in_0_1"] != "yes"),
                  max(num(r["volume_error"]) for r in ok), max(num(r["m0_error"]) for r in ok)))
    print(summary)
    figure(rows, os.path.join(a.out, "stability.png"))
    notes = [
        "Every run: the paper's chute (10-class PSD, theta 30 deg, H 15 mm, c 6e4, D 1.2e-5, "
        "Bagnold flow) changed as the case says, 100 cells, dt 0.01 s (adaptive: its steps "
        "capped at 0.01 s, tolerance 1e-5), %g s. Error: the largest relative error of "
        "layer M1 (bottom, middle, top, every 0.1 s) against the same method refined "
        "(200 cells, dt 0.0025 s, bdf2). Halvings: the steps split in two because a weight "
        "would turn negative or the M0 defect was too large; in brackets the BDF2 steps "
        "redone with euler. Weights: every layer's member fractions at every output and "
        "every cell at the end. 't_seg/dt' in stability.csv: the time the largest grain "
        "needs to cross the bed at the base's segregation velocity, over the step."
        % (1.0 if a.quick else 6.0),
        "", summary, "", "![stability map](stability.png)"]
    bench.write_result(a.out, "reduced1d stability map (issue 24)", header, table,
                       csv_rows=[[r[h] for h in rows[0].keys()] for r in rows],
                       csv_header=list(rows[0].keys()), notes=notes, load_before=load0,
                       wall=time.time() - w0)
    # result.csv duplicates stability.csv: keep only the one named for the content
    os.remove(os.path.join(a.out, "result.csv"))
    print("wrote %s" % ", ".join(os.path.join(os.path.relpath(a.out, TOP), n)
                                 for n in ("stability.csv", "result.md", "stability.png")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
