#!/usr/bin/python3
"""Figures of a reduced1d-calibrate run: python3 calibration_plots.py OUTDIR

Reads OUTDIR/fit_layers.csv and OUTDIR/fit_velocity.csv (written by
reduced1d-calibrate) and writes
  fit_layers.png     layer mean diameter M1 against time: data (points) and
                     the fitted model (lines), one panel per data set (a
                     steady profile, t_s = inf: M1 against the layer)
  fit_velocity.png   velocity profiles u(z): data and the fitted steady
                     Bagnold profile, one curve pair per data set
                     (only when velocity data were fitted)
Exit status 3 if numpy/matplotlib are missing (reduced1d-calibrate reports it).
"""
import csv
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit(3)

LAYERS = ("bottom", "middle", "top")
COLOURS = {"bottom": "tab:blue", "middle": "tab:green", "top": "tab:red"}


def read_rows(path):
    """Rows of a CSV as dicts (empty list if the file has no data rows)."""
    with open(path) as f:
        return list(csv.DictReader(f))


def group(rows, key):
    """{value of key: rows} in first-seen order."""
    out = {}
    for r in rows:
        out.setdefault(r[key], []).append(r)
    return out


def plot_layers(rows, path):
    sets = group(rows, "data_set")
    fig, axes = plt.subplots(1, len(sets), figsize=(5.0 * len(sets), 4.0), squeeze=False)
    for ax, (name, rs) in zip(axes[0], sets.items()):
        # a steady profile (t_s = inf): M1 against the layer, not the time
        steady = all(r["t_s"].strip().lower() in ("inf", "+inf", "infinity") for r in rs)
        for k, layer in enumerate(LAYERS):
            lr = [r for r in rs if r["layer"] == layer]
            x = [k] * len(lr) if steady else [float(r["t_s"]) for r in lr]
            ax.plot(x, [float(r["M1_data_mm"]) for r in lr], "o", ms=3 if not steady else 6,
                    color=COLOURS[layer], label="%s data" % layer)
            ax.plot(x, [float(r["M1_fit_mm"]) for r in lr], "-" if not steady else "x",
                    ms=8, color=COLOURS[layer], label="%s fit" % layer)
        ax.set_title("%s (%.3g deg)" % (name, float(rs[0]["theta_deg"])), fontsize=8)
        if steady:
            ax.set_xticks(range(len(LAYERS)))
            ax.set_xticklabels(LAYERS)
            ax.set_xlabel("layer (steady state)")
        else:
            ax.set_xlabel("t [s]")
        ax.set_ylabel("layer mean diameter M1 [mm]")
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_velocity(rows, path):
    fig, ax = plt.subplots(figsize=(5.0, 4.0))
    for k, (name, rs) in enumerate(group(rows, "data_set").items()):
        z = [1e3 * float(r["z_m"]) for r in rs]
        colour = "C%d" % k
        ax.plot([float(r["u_data_m_s"]) for r in rs], z, "o", ms=3, color=colour,
                label="%.3g deg data" % float(rs[0]["theta_deg"]))
        ax.plot([float(r["u_fit_m_s"]) for r in rs], z, "-", color=colour, label="fit (Bagnold)")
    ax.set_xlabel("u [m/s]")
    ax.set_ylabel("z [mm]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(argv):
    if len(argv) != 2:
        sys.stderr.write("usage: calibration_plots.py OUTDIR\n")
        return 2
    out = argv[1]
    layers = read_rows(os.path.join(out, "fit_layers.csv"))
    if layers:
        plot_layers(layers, os.path.join(out, "fit_layers.png"))
    velocity = read_rows(os.path.join(out, "fit_velocity.csv"))
    if velocity:
        plot_velocity(velocity, os.path.join(out, "fit_velocity.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
