#!/usr/bin/python3
"""Figures of a reduced1d run: python3 plot_reduced1d.py OUTDIR

Reads OUTDIR/layers.csv, profile.csv, case.csv (angle, depth, PSD, layer
thickness) and input_psd.csv and writes (each titled with time, angle,
depth and PSD)
  layers_mean_diameter.png   layer mean diameter M1/M0 against time (paper Fig. 4)
  layers_nodes_weights.png   layer two-node quadrature against time (Figs. 5, 9)
  profiles.png               final depth profiles: u, gammaDot, M1, fractions (Fig. 10)
  layer_psd.png              final layer PSDs (Figs. 11-12)
Exit status 3 if numpy/matplotlib are missing (reduced1d reports it).
"""
import csv
import math
import os
import sys

try:
    import numpy as np
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit(3)

LAYERS = ("bottom", "middle", "top")
COLOURS = {"bottom": "tab:blue", "middle": "tab:green", "top": "tab:red"}
MARKERS = {"bottom": "o", "middle": "s", "top": "^"}


def read_case(out):
    """case.csv as a dict (empty if absent: a result of an older reduced1d)."""
    path = os.path.join(out, "case.csv")
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        return {r[0]: r[1] for r in list(csv.reader(f))[1:] if len(r) >= 2}


def case_label(case, when):
    """'t = 6 s, theta 30 deg, H 15 mm, PSD seed_psd_10class.csv' for titles."""
    parts = [when]
    if "theta_deg" in case:
        parts.append(f"theta {float(case['theta_deg']):g} deg")
    if "depth_m" in case:
        parts.append(f"H {1e3 * float(case['depth_m']):g} mm")
    if "psd" in case:
        parts.append("PSD " + os.path.basename(case["psd"].split(" ")[0]))
    return ", ".join(parts)


def read(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return header, body


def layer_series(body):
    series = {name: {"t": [], "M": [], "xi1": [], "w1": [], "xi2": [], "w2": []} for name in LAYERS}
    for r in body:
        s = series[r[1]]
        s["t"].append(float(r[0]))
        s["M"].append([float(v) for v in r[2:6]])
        s["xi1"].append(float(r[6]))
        s["w1"].append(float(r[7]))
        s["xi2"].append(float(r[8]))
        s["w2"].append(float(r[9]))
    return series


def main(out):
    _, lbody = read(os.path.join(out, "layers.csv"))
    pheader, pbody = read(os.path.join(out, "profile.csv"))
    series = layer_series(lbody)
    steady = math.isinf(series["bottom"]["t"][0])
    case = read_case(out)
    thickness = float(case.get("layer_thickness_m", 4e-3))
    t_last = series["bottom"]["t"][-1]
    when = "steady state" if steady else f"t = {t_last:g} s"
    label = case_label(case, when)
    every = max(3, len(series["bottom"]["t"]) // 12)
    # markers of the layers at staggered times: coinciding lines stay visible
    shift = {name: k * every // 3 for k, name in enumerate(LAYERS)}

    # layer mean diameter against time
    fig, ax = plt.subplots(figsize=(6, 4))
    for name in LAYERS:
        s = series[name]
        d = [m[1] / m[0] for m in s["M"]]
        if steady:
            ax.axhline(d[0], color=COLOURS[name], label=f"{name} (steady) {d[0]:.4f} mm")
        else:
            ax.plot(s["t"], d, color=COLOURS[name], marker=MARKERS[name],
                    markevery=(shift[name], every), label=name)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("layer mean diameter M1/M0 [mm]")
    ax.set_title(f"Layer mean diameter ({1e3 * thickness:g} mm layers)\n{label}", fontsize=9)
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "layers_mean_diameter.png"), dpi=120)
    plt.close(fig)

    # nodes and weights against time
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for name in LAYERS:
        s = series[name]
        for key, style in (("xi1", "-"), ("xi2", "--")):
            if steady:
                axes[0].axhline(s[key][0], color=COLOURS[name], ls=style, label=f"{name} {key}")
            else:
                axes[0].plot(s["t"], s[key], color=COLOURS[name], ls=style, marker=MARKERS[name],
                             markevery=(shift[name], every), mfc="none", label=f"{name} {key}")
        for key, style in (("w1", "-"), ("w2", "--")):
            if steady:
                axes[1].axhline(s[key][0], color=COLOURS[name], ls=style, label=f"{name} {key}")
            else:
                axes[1].plot(s["t"], s[key], color=COLOURS[name], ls=style, marker=MARKERS[name],
                             markevery=(shift[name], every), mfc="none", label=f"{name} {key}")
    axes[0].set_ylabel("layer nodes xi1, xi2 [mm]")
    axes[1].set_ylabel("layer weights w1, w2 [-]")
    for ax in axes:
        ax.set_xlabel("t [s]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(f"Two-node quadrature of the layers ({1e3 * thickness:g} mm); {label}",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "layers_nodes_weights.png"), dpi=120)
    plt.close(fig)

    # depth profiles
    data = np.array([[float(v) for v in r] for r in pbody])
    col = {h: k for k, h in enumerate(pheader)}
    z = data[:, col["z_m"]] * 1e3
    fig, axes = plt.subplots(1, 4, figsize=(14, 4.5), sharey=True)
    axes[0].plot(data[:, col["u_m_s"]], z)
    axes[0].set_xlabel("u [m/s]")
    axes[1].plot(data[:, col["gammaDot_1_s"]], z)
    axes[1].set_xlabel("shear rate [1/s]")
    axes[2].plot(data[:, col["M1_mm"]] / data[:, col["M0"]], z)
    axes[2].set_xlabel("mean diameter M1/M0 [mm]")
    extra = pheader[9:]
    if extra and extra[0].startswith("phi_"):
        for k, h in enumerate(extra):
            axes[3].plot(data[:, col[h]], z, ls=("-", "--", ":", "-.")[k % 4], label=h[4:])
        axes[3].set_xlabel("class volume fraction [-]")
    else:
        styles = ("-", "--", ":", "-.", (0, (5, 1, 1, 1)))
        k = 0
        for h in extra:
            if h.startswith("w"):
                axes[3].plot(data[:, col[h]], z, ls=styles[k % len(styles)], marker="os^Dv"[k % 5],
                             markevery=max(1, len(z) // 10), mfc="none", label=f"weight {h[1:]}")
                k += 1
        axes[3].set_xlabel("DQMOM weights [-]")
    axes[3].legend(fontsize=7)
    axes[0].set_ylabel("z [mm]")
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle(f"Depth profiles at {label}", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "profiles.png"), dpi=120)
    plt.close(fig)

    # final layer PSDs: class fractions averaged over each layer (classes),
    # and the layers' two-node quadratures (both methods)
    H = z[-1] * 1e-3 + 0.5 * (z[1] - z[0]) * 1e-3
    dz = (z[1] - z[0]) * 1e-3
    fig, ax = plt.subplots(figsize=(7, 4.5))
    input_psd = os.path.join(out, "input_psd.csv")
    if os.path.exists(input_psd):
        _, ibody = read(input_psd)
        d_in = np.array([float(r[0]) for r in ibody])
        f_in = np.array([float(r[1]) for r in ibody])
        w_in = 0.8 * (np.min(np.diff(d_in)) if len(d_in) > 1 else 0.1)
        ax.bar(d_in, f_in, width=w_in, color="0.85", edgecolor="0.5", label="input PSD", zorder=0)
    if extra and extra[0].startswith("phi_"):
        sizes = np.array([float(h[4:-2]) for h in extra])
        lows = {"bottom": 0.0, "middle": 0.5 * (H - thickness), "top": H - thickness}
        width = 0.8 * (sizes[1] - sizes[0] if len(sizes) > 1 else 0.1) / 3
        for k, name in enumerate(LAYERS):
            lo = max(0.0, lows[name])
            hi = min(H, lo + thickness)
            faces_lo = z * 1e-3 - 0.5 * dz
            overlap = np.clip(np.minimum(hi, faces_lo + dz) - np.maximum(lo, faces_lo), 0.0, None)
            frac = [np.sum(overlap * data[:, col[h]]) / (hi - lo) for h in extra]
            ax.bar(sizes + (k - 1) * width, frac, width=width, color=COLOURS[name], label=name)
    ax.set_ylabel("volume fraction (bars) / node weight (circles) [-]")
    for name in LAYERS:
        s = series[name]
        ax.plot([s["xi1"][-1], s["xi2"][-1]], [s["w1"][-1], s["w2"][-1]], MARKERS[name], mfc="none",
                mec=COLOURS[name], ms=10, label=f"{name} 2-node quadrature")
    ax.set_xlabel("diameter [mm]")
    ax.set_title(f"Layer PSDs ({1e3 * thickness:g} mm layers)\n{label}", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "layer_psd.png"), dpi=120)
    plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print("usage: plot_reduced1d.py OUTDIR", file=sys.stderr)
        sys.exit(2)
    main(sys.argv[1])
