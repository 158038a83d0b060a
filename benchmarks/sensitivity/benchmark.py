#!/usr/bin/python3
"""Sensitivity of the bottom layer to the diffusivity D and the drag
coefficient c (the paper's Figs. 13 and 14), from reduced1d in milliseconds.

For D in {0.5, 1.2, 2.4} x 1e-5 m^2/s at c = 6e4 s^-2 (Fig. 13) and for
c in {3, 6, 12} x 1e4 s^-2 at D = 1.2e-5 m^2/s (Fig. 14) it runs
reduced1d (2 DQMOM nodes, the paper's PSD and mu(I), transient to 6 s) and
writes OUT/sensitivity.csv (t_s, the varied parameter, the bottom layer's
M1, weights and weighted nodes), OUT/sensitivity.png (weights on the left,
weighted nodes on the right, as in the paper's figures) and prints a table
of the bottom layer at t = 1 s and 6 s. A benchmark-style study: it asserts
nothing.

Usage: benchmarks/sensitivity/benchmark.py [--reduced1d EXE] [--depth M] [--out DIR]
  --depth   flow depth [m] (default 0.015, the inlet bed; the chute's window
            is thinner at 6 s: cases/chute's report gives its depth)
  --out     default benchmarks/sensitivity (the committed result)
"""

import argparse
import os
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(TOP, "python"))
from granseg import bench, layers, reduced1d  # noqa: E402


def run(exe, depth, c, D, out):
    cmd = [exe, "--depth", repr(depth), "--c", repr(c), "--D", repr(D),
           "--method", "dqmom", "--nodes", "2", "--t-end", "6",
           "--no-plots", "--out", out]
    rc, text = reduced1d.run(cmd, out)
    if rc != 0:
        sys.exit("sensitivity: %s failed (exit %d): %s" % (" ".join(cmd), rc, text.strip()))
    rows = layers.read_reduced1d(out, finite=True)
    return [dict(layers.as_dict(v), t_s=t) for (t, layer), v in sorted(rows.items())
            if layer == "bottom"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--reduced1d", help="reduced1d executable (default: the build tree's)")
    ap.add_argument("--depth", type=float, default=0.015)
    ap.add_argument("--out", default=HERE)
    a = ap.parse_args()
    a.reduced1d = reduced1d.find(TOP, a.reduced1d)
    if not a.reduced1d:
        sys.exit("sensitivity: reduced1d not found (run ./Allwmake, or give --reduced1d)")
    if not a.depth > 0:
        sys.exit("sensitivity: --depth must be > 0 m")
    load0 = os.getloadavg()[0]
    studies = [("D_m2_s", D, 6e4, D) for D in (0.5e-5, 1.2e-5, 2.4e-5)] + \
              [("c_1_s2", c, c, 1.2e-5) for c in (3e4, 6e4, 12e4)]
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        for i, (name, value, c, D) in enumerate(studies):
            rows = run(a.reduced1d, a.depth, c, D, os.path.join(tmp, "run%d" % i))
            results.append((name, value, rows))
    os.makedirs(a.out, exist_ok=True)
    bench.write_atomic(os.path.join(a.out, "sensitivity.csv"),
                       "parameter,value,t_s,M1_mm,w1,w2,sigma1_mm,sigma2_mm\n" + "".join(
                           "%s,%g,%g,%.8g,%.8g,%.8g,%.8g,%.8g\n" % (
                               name, value, r["t_s"], r["M1_mm"], r["w1"], r["w2"],
                               r["w1"] * r["xi1_mm"], r["w2"] * r["xi2_mm"])
                           for name, value, rows in results for r in rows))

    title = "bottom layer (4 mm from the base), depth %.4g m, 2 DQMOM nodes" % a.depth
    header = ["param", "value", "M1(1s)", "w1(1s)", "w2(1s)", "M1(6s)", "w1(6s)", "w2(6s)"]
    print(title)
    print("%-8s %9s | %8s %8s %8s | %8s %8s %8s" % tuple(header))
    table = []
    for name, value, rows in results:
        r1 = min(rows, key=lambda r: abs(r["t_s"] - 1.0))
        r6 = rows[-1]
        print("%-8s %9.3g | %8.4f %8.4f %8.4f | %8.4f %8.4f %8.4f" % (
            name, value, r1["M1_mm"], r1["w1"], r1["w2"], r6["M1_mm"], r6["w1"], r6["w2"]))
        table.append([name, "%.3g" % value] + ["%.4f" % x for x in (
            r1["M1_mm"], r1["w1"], r1["w2"], r6["M1_mm"], r6["w1"], r6["w2"])])
    bench.write_result(a.out, "Sensitivity of the bottom layer to D and c (paper Figs. 13-14)",
                       header, table, notes=[title + "; full series in sensitivity.csv, "
                                             "figure sensitivity.png."], load_before=load0)

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("sensitivity: matplotlib missing (apt-get install python3-matplotlib): no figure")
        return
    fig, axes = plt.subplots(2, 2, figsize=(10, 7), sharex=True)
    for row, pname, label in ((0, "D_m2_s", "D = %.1e m$^2$/s"),
                              (1, "c_1_s2", "c = %.2g s$^{-2}$")):
        for name, value, rows in results:
            if name != pname:
                continue
            t = [r["t_s"] for r in rows]
            l1, = axes[row, 0].plot(t, [r["w1"] for r in rows], label=label % value)
            axes[row, 0].plot(t, [r["w2"] for r in rows], "--", color=l1.get_color())
            axes[row, 1].plot(t, [r["w1"] * r["xi1_mm"] for r in rows], color=l1.get_color(),
                              label=label % value)
            axes[row, 1].plot(t, [r["w2"] * r["xi2_mm"] for r in rows], "--", color=l1.get_color())
        axes[row, 0].set_ylabel("bottom layer weights w1 (-), w2 (--)")
        axes[row, 1].set_ylabel("weighted nodes w1 xi1 (-), w2 xi2 (--) [mm]")
        for ax in axes[row]:
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
    for ax in axes[1]:
        ax.set_xlabel("t [s]")
    axes[0, 0].set_title("Fig. 13: D varied, c = 6e4 s$^{-2}$")
    axes[1, 0].set_title("Fig. 14: c varied, D = 1.2e-5 m$^2$/s")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "sensitivity.png"), dpi=110)
    print("wrote %s/sensitivity.csv and sensitivity.png" % a.out)


if __name__ == "__main__":
    main()
