#!/usr/bin/python3
"""Error against run time of reduced1d-bench: python3 plot.py DIR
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


COLOURS = {"classes (10)": "black",
           "dqmom n=1": "tab:blue", "dqmom n=2": "tab:orange", "dqmom n=3": "tab:green",
           "dqmom n=4": "tab:red", "dqmom n=5": "tab:purple",
           "euler": "grey", "bdf2": "tab:cyan", "adaptive": "tab:olive"}
# issue 12 section 3: classes, 200 cells, 6 s
TARGET_ERROR, TARGET_MS = 1e-4, 20.0


def label_of(r):
    if r["sweep"] == "scheme":
        return "%s, classes (10), %s cells (%s)" % (
            r["scheme"], r["cells"], "tolerance" if r["scheme"] == "adaptive" else "dt [s]")
    name = "classes (10)" if r["method"] == "classes" else "dqmom n=%s" % r["nodes"]
    return name if r["mode"] == "steady" else "%s, %s" % (name, r["scheme"])


def colour_of(r):
    if r["sweep"] == "scheme":
        return COLOURS.get(r["scheme"], "black")
    key = "classes (10)" if r["method"] == "classes" else "dqmom n=%s" % r["nodes"]
    return COLOURS.get(key, "black")


def tag_of(r):
    if r["sweep"] != "scheme":
        return r["cells"]
    return r["tolerance"] if r["scheme"] == "adaptive" else r["dt_s"]


def main(out):
    with open(os.path.join(out, "error_vs_runtime.csv")) as f:
        rows = list(csv.DictReader(f))
    fig, axes = plt.subplots(1, 2, figsize=(13, 5.5), sharey=False)
    for ax, mode in zip(axes, ("steady", "transient")):
        groups = {}
        for r in rows:
            if r["mode"] == mode:
                groups.setdefault(label_of(r), []).append(r)
        for label, rs in sorted(groups.items()):
            t = [float(r["cpu_ms"]) for r in rs]
            e = [max(float(r["err_mean_diameter"]), 1e-16) for r in rs]
            scheme_sweep = rs[0]["sweep"] == "scheme"
            ax.loglog(t, e, "s-" if scheme_sweep else "o-", label=label, color=colour_of(rs[0]),
                      linewidth=2.0 if scheme_sweep else 1.0, markersize=5 if scheme_sweep else 4)
            for r, x, y in zip(rs, t, e):
                ax.annotate(tag_of(r), (x, y), fontsize=6, textcoords="offset points",
                            xytext=(3, 3))
        if mode == "transient":
            x0 = ax.get_xlim()[0]
            lo = min(max(float(r["err_mean_diameter"]), 1e-16)
                     for r in rows if r["mode"] == mode)
            target = "target: <= %g in <= %g ms (classes, 200 cells)" % (TARGET_ERROR, TARGET_MS)
            ax.fill_between([x0, TARGET_MS], 0.5 * lo, TARGET_ERROR, color="tab:green",
                            alpha=0.12, label=target)
            ax.set_xlim(left=x0)
            ax.set_ylim(bottom=0.5 * lo)
        # CPU time: on a shared machine the wall time is an upper bound
        # (both are in the CSV and result.md)
        ax.set_xlabel("solver CPU time [ms] (median, in process)")
        ax.set_ylabel("max relative error of the layer mean diameters")
        ax.set_title("%s (labels: cells%s)" % (
            mode, "; scheme sweeps: dt or tolerance" if mode == "transient" else ""))
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=6.5, loc="upper right" if mode == "transient" else "best")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "error_vs_runtime.png"), dpi=120)


if __name__ == "__main__":
    main(sys.argv[1])
