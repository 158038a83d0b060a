#!/usr/bin/python3
"""Error against run time of reduced1d-bench: python3 plot_benchmark.py DIR
Reads DIR/error_vs_runtime.csv, writes DIR/error_vs_runtime.png. Exit 3 if
matplotlib is missing."""
import csv
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit(3)


COLOURS = {"classes (10)": "black", "classes (10), 200 cells, dt sweep": "grey",
           "dqmom n=1": "tab:blue", "dqmom n=2": "tab:orange", "dqmom n=3": "tab:green",
           "dqmom n=4": "tab:red", "dqmom n=5": "tab:purple"}


def main(out):
    with open(os.path.join(out, "error_vs_runtime.csv")) as f:
        rows = list(csv.DictReader(f))
    fig, axes = plt.subplots(1, 2, figsize=(12, 5), sharey=False)
    for ax, mode in zip(axes, ("steady", "transient")):
        groups = {}
        for r in rows:
            if r["mode"] != mode:
                continue
            if mode == "transient" and abs(float(r["dt_s"]) - 0.01) > 1e-12:
                label = "classes (10), 200 cells, dt sweep"
            else:
                label = "classes (10)" if r["method"] == "classes" else f"dqmom n={r['nodes']}"
            groups.setdefault(label, []).append(r)
        for label, rs in sorted(groups.items()):
            t = [float(r["runtime_ms"]) for r in rs]
            e = [max(float(r["err_mean_diameter"]), 1e-16) for r in rs]
            ax.loglog(t, e, "o-", label=label, color=COLOURS.get(label, "black"))
            for r, x, y in zip(rs, t, e):
                tag = r["cells"] if "dt sweep" not in label else "dt " + r["dt_s"]
                ax.annotate(tag, (x, y), fontsize=6, textcoords="offset points", xytext=(3, 3))
        ax.set_xlabel("solver time [ms] (median, in process)")
        ax.set_ylabel("max relative error of the layer mean diameters")
        ax.set_title(f"{mode} (labels: cells" + ("; dt = 0.01 s)" if mode == "transient" else ")"))
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "error_vs_runtime.png"), dpi=120)


if __name__ == "__main__":
    main(sys.argv[1])
