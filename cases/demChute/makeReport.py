#!/usr/bin/python3
"""Report of the DEM chute (cases/demChute) against the models: report/dem/.

Reads the committed DEM results (cases/demChute/results/<run>/: layers.csv,
velocity.csv, bed.csv, psd_realised.csv, run.json; or a run folder given
with --run), runs reduced1d at the DEM's realised depth, solid fraction and
PSD with the paper's constants (c = 6e4 s^-2, D = 1.2e-5 m^2/s, mu_s 0.176,
mu_2 0.643, I0 0.279), with --method classes and with --method dqmom
--nodes 2, and writes OUT/README.md with PNG figures:

  layers_weights_nodes.png  weights and weighted nodes against time per layer
                            (the paper's Fig. 9): DEM black, models coloured
  layers_M1.png             layer mean diameter M1 against time
  layers_psd_6s.png         layer PSDs at the last time with their two-node
                            representations (the paper's Figs. 10-12; the
                            CFD's two nodes when results/cfd/ has it)
  velocity.png              DEM velocity profiles (mean over the last 0.5 s)
                            against the Bagnold profile of the paper's mu(I)
                            at each run's depth and solid fraction
  psd_realised.png          realised PSD of the inserted grains vs the target
  bed.png                   bed depth, solid fraction, mean velocity vs time
  cfd_layers_M1.png         the CFD's layer M1 (compareCFD.py results in
                            results/cfd/) against the DEM and reduced1d
                            (copied to results/cfd/layers_M1.png for the
                            README and docs/validation.md)
  cfd_velocity.png          the CFD's velocity profiles at the end
  sensitivity_bottom.png    bottom layer for several D and c (the paper's
                            Figs. 13-14) with the DEM line

and prints the table of the RMS error of layer M1 over t in (0, T] (each
model against the DEM, per layer and overall) with the DEM's own scatter
(standard deviation of layer M1 over the last 2 s).

Usage: makeReport.py [--top REPO] [--results DIR] [--main NAME] [--run DIR]
                     [--out DIR] [--reduced1d EXE]
Nothing of the DEM is rerun: the committed CSVs reproduce the report.
"""

import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(TOP, "python"))

import granseg  # noqa: E402
from granseg import outdir, dem, dem_psd, textfile  # noqa: E402

LAYERS = ("bottom", "middle", "top")
COLOURS = {"bottom": "tab:green", "middle": "tab:orange", "top": "tab:blue"}
PAPER = {"c": 6e4, "D": 1.2e-5, "mu_s": 0.176, "mu_2": 0.643, "I0": 0.279, "rho_p": 2000.0}
TABLE1 = {"M0": 1.0, "M1_mm": 1.2535, "M2_mm2": 1.6440, "M3_mm3": 2.2346,
          "xi1_mm": 0.92, "w1": 0.394, "xi2_mm": 1.47, "w2": 0.606}
G = 9.81
LAST = 2.0          # the DEM's scatter of layer M1: the last 2 s
VEL_WINDOW = 0.5    # velocity profiles and surface speeds: mean over the last 0.5 s
SENSITIVITY_D = (0.3e-5, 0.6e-5, 1.2e-5, 2.4e-5, 4.8e-5)   # Fig. 13 (c = 6e4)
SENSITIVITY_C = (1.5e4, 3e4, 6e4, 1.2e5, 2.4e5)            # Fig. 14 (D = 1.2e-5)


CFD_MODEL = "CFD periodicChute classes"


class ReportError(Exception):
    pass


# ---------------------------------------------------------------- inputs

def load_run(folder):
    """The DEM results of one run folder (CSV files and run.json)."""
    need = ("layers.csv", "velocity.csv", "bed.csv", "psd_realised.csv", "run.json")
    missing = [n for n in need if not os.path.isfile(os.path.join(folder, n))]
    if missing:
        raise ReportError("%s: missing %s" % (folder, ", ".join(missing)))
    try:
        return _load_run(folder)
    except (KeyError, ValueError, TypeError, AttributeError) as e:
        if isinstance(e, (dem.DemError, dem_psd.PsdError)):
            raise
        raise ReportError("%s: %s %s in run.json, layers.csv, velocity.csv or bed.csv, expected "
                          "a DEM result folder of cases/demChute/postProcess.py"
                          % (folder, "no column or key" if isinstance(e, KeyError)
                             else "bad value", e))


def _load_run(folder):
    info = textfile.read_json(os.path.join(folder, "run.json"), "run file", ReportError)
    run = {"name": os.path.basename(os.path.normpath(folder)), "folder": folder, "info": info,
           "theta": float(info["theta_deg"]),
           "layers": dem.read_csv(os.path.join(folder, "layers.csv")),
           "velocity": dem.read_csv(os.path.join(folder, "velocity.csv")),
           "bed": dem.read_csv(os.path.join(folder, "bed.csv")),
           "psd": os.path.join(folder, "psd_realised.csv")}
    b = run["bed"]
    flow = b["t_s"] > 0
    run["t_end"] = float(b["t_s"].max())
    run["depth"] = float(np.mean(b["depth_m"][flow])) if flow.any() else float(b["depth_m"][0])
    run["phi"] = (float(np.mean(b["solid_fraction"][flow])) if flow.any()
                  else float(b["solid_fraction"][0]))
    return run


def layer_series(L, layer, column):
    sel = np.array([n == layer for n in L["layer"]])
    return L["t_s"][sel], L[column][sel]


def steady_profile(run):
    """DEM velocity and solid fraction against z, mean over the last 0.5 s."""
    V = run["velocity"]
    sel = V["t_s"] >= run["t_end"] - VEL_WINDOW - 1e-9
    z = np.unique(np.round(V["z_m"][sel], 9))
    u = np.array([np.mean(V["u_m_s"][sel][np.isclose(V["z_m"][sel], zz)]) for zz in z])
    phi = np.array([np.mean(V["solid_fraction"][sel][np.isclose(V["z_m"][sel], zz)]) for zz in z])
    return z, u, phi


def bagnold(theta_deg, depth, phi, d, z):
    """Steady mu(I) (Jop et al. 2006) profile with the paper's constants.

    I = I0 (tan theta - mu_s)/(mu_2 - tan theta), p = phi rho_p g cos(theta) (H - z),
    gammaDot = I sqrt(p / rho_p) / d:
    u(z) = (2/3) (I/d) sqrt(phi g cos theta) (H^1.5 - (H - z)^1.5).
    Returns None outside atan(mu_s) < theta < atan(mu_2) (no steady flow).
    """
    t = math.tan(math.radians(theta_deg))
    if not PAPER["mu_s"] < t < PAPER["mu_2"]:
        return None
    inertial = PAPER["I0"] * (t - PAPER["mu_s"]) / (PAPER["mu_2"] - t)
    zz = np.clip(z, 0.0, depth)
    return (2.0 / 3.0) * inertial / d * math.sqrt(phi * G * math.cos(math.radians(theta_deg))) * \
        (depth ** 1.5 - (depth - zz) ** 1.5)


def run_reduced1d(exe, run, method, work, c=PAPER["c"], D=PAPER["D"]):
    out = os.path.join(work, "%s-%s-c%g-D%g" % (run["name"], method, c, D))
    args = [exe, "--method", method, "--theta", "%g" % run["theta"],
            "--depth", "%.6g" % run["depth"], "--phi", "%.6g" % run["phi"],
            "--psd", run["psd"], "--c", "%g" % c, "--D", "%g" % D,
            "--mu-s", "%g" % PAPER["mu_s"], "--mu-2", "%g" % PAPER["mu_2"],
            "--I0", "%g" % PAPER["I0"], "--rho-p", "%g" % PAPER["rho_p"],
            "--t-end", "%g" % run["t_end"], "--out", out, "--no-plots"]
    if method == "dqmom":
        args += ["--nodes", "2"]
    shown = [a for a in args if a not in ("--out", out, "--no-plots")]
    p = subprocess.run(args, capture_output=True, text=True)
    if p.returncode != 0:
        raise ReportError("reduced1d failed: %s (%s)" % (p.stderr.strip(), " ".join(args)))
    return {"layers": dem.read_csv(os.path.join(out, "layers.csv")),
            "profile": dem.read_csv(os.path.join(out, "profile.csv")),
            "command": " ".join(os.path.relpath(a, TOP) if os.path.isabs(a) else a for a in shown)}


# ---------------------------------------------------------------- numbers

def rms_table(dem_run, models):
    """{model: {layer: rms, 'overall': rms}} of layer M1 over t in (0, T]."""
    L = dem_run["layers"]
    out = {}
    for name, m in models.items():
        row, allsq = {}, []
        for layer in LAYERS:
            t, m1 = layer_series(L, layer, "M1_mm")
            tm, mm = layer_series(m["layers"], layer, "M1_mm")
            sel = t > 1e-9
            diff = np.interp(t[sel], tm, mm) - m1[sel]
            row[layer] = float(np.sqrt(np.mean(diff ** 2)))
            allsq.extend(diff ** 2)
        row["overall"] = float(np.sqrt(np.mean(allsq)))
        out[name] = row
    return out


def dem_scatter(run):
    L = run["layers"]
    out = {}
    for layer in LAYERS:
        t, m1 = layer_series(L, layer, "M1_mm")
        out[layer] = float(np.std(m1[t >= run["t_end"] - LAST - 1e-9]))
    out["overall"] = float(np.sqrt(np.mean([out[k] ** 2 for k in LAYERS])))
    return out


def surface_speeds(run):
    """DEM surface speed (bed.csv, top 1 mm, mean over the last 0.5 s) and Bagnold's."""
    b = run["bed"]
    sel = b["t_s"] >= run["t_end"] - VEL_WINDOW - 1e-9
    u_dem = float(np.mean(b["u_surface_m_s"][sel]))
    psd = np.loadtxt(run["psd"], delimiter=",", skiprows=1, ndmin=2)
    d = 1e-3 * float(np.sum(psd.prod(axis=1)))
    H, phi = run["depth"], run["phi"]
    z = np.linspace(H - 1e-3, H, 101)
    u_b = bagnold(run["theta"], H, phi, d, z)
    if u_b is None:
        return u_dem, float("nan"), float("nan"), d
    return u_dem, float(u_b[-1]), float(np.mean(u_b)), d


def inertial_numbers(run):
    """(I of the DEM at mid-depth, I of the paper's mu(I) at tan theta).

    DEM: I = gammaDot d / sqrt(p / rho_p), gammaDot = du/dz of the last 0.5 s
    profile (a line fitted over H/2 +- 2 mm), p = phi rho_p g cos(theta) (H - z),
    d = M1 of the realised PSD.
    """
    z, u, _ = steady_profile(run)
    H, phi = run["depth"], run["phi"]
    sel = np.abs(z - 0.5 * H) <= 2e-3
    if sel.sum() < 3:
        return float("nan"), float("nan")
    gd = float(np.polyfit(z[sel], u[sel], 1)[0])
    _, _, _, d = surface_speeds(run)
    p = phi * PAPER["rho_p"] * G * math.cos(math.radians(run["theta"])) * 0.5 * H
    t = math.tan(math.radians(run["theta"]))
    I_paper = PAPER["I0"] * (t - PAPER["mu_s"]) / (PAPER["mu_2"] - t) \
        if PAPER["mu_s"] < t < PAPER["mu_2"] else float("nan")
    return gd * d / math.sqrt(p / PAPER["rho_p"]), I_paper


def window_speeds(run, t_end):
    """(surface speed, base-bin speed / surface speed, {layer: M1}) at t_end (last 0.5 s)."""
    b, V, L = run["bed"], run["velocity"], run["layers"]
    sel = (b["t_s"] >= t_end - VEL_WINDOW - 1e-9) & (b["t_s"] <= t_end + 1e-9)
    us = float(np.mean(b["u_surface_m_s"][sel]))
    z0 = float(np.min(V["z_m"]))
    sv = ((V["t_s"] >= t_end - VEL_WINDOW - 1e-9) & (V["t_s"] <= t_end + 1e-9)
          & np.isclose(V["z_m"], z0))
    m1 = {}
    for layer in LAYERS:
        t, m = layer_series(L, layer, "M1_mm")
        m1[layer] = float(np.interp(t_end, t, m))
    return us, float(np.mean(V["u_m_s"][sv])) / us, m1


def acceleration(run):
    """Slope of the mean bed velocity over the last 2 s [m/s^2] (0: steady)."""
    b = run["bed"]
    sel = b["t_s"] >= run["t_end"] - LAST - 1e-9
    if sel.sum() < 3:
        return float("nan")
    return float(np.polyfit(b["t_s"][sel], b["u_mean_m_s"][sel], 1)[0])


# ---------------------------------------------------------------- figures

def _finish(ax, xlabel, ylabel, legend=True, fontsize=7):
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    if legend:
        ax.legend(fontsize=fontsize)


def _save(fig, out, name):
    import matplotlib.pyplot as plt
    fig.tight_layout()
    fig.savefig(os.path.join(out, name), dpi=110)
    plt.close(fig)


def model_layer_psd(model, depth, layer, d):
    """Class volume fractions of a layer at the end from reduced1d's profile.csv."""
    P = model["profile"]
    lo, hi = {"bottom": (0.0, 4e-3), "middle": (0.5 * depth - 2e-3, 0.5 * depth + 2e-3),
              "top": (depth - 4e-3, depth)}[layer]
    sel = (P["z_m"] >= lo) & (P["z_m"] <= hi)
    phi = np.array([np.mean(P["phi_%gmm" % x][sel]) for x in d])
    return phi / phi.sum()


def sensitivity_figure(out, main, sensitivity):
    """The paper's Figs. 13-14: bottom layer, dqmom 2 nodes, D and c varied."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 2, figsize=(10, 7), sharex=True)
    L = main["layers"]
    for row, (key, unit) in enumerate((("D", "m^2/s"), ("c", "s^-2"))):
        cmap = plt.get_cmap("plasma")
        runs = sensitivity[key]
        for k in (1, 2):
            t, w = layer_series(L, "bottom", "w%d" % k)
            _, xi = layer_series(L, "bottom", "xi%d_mm" % k)
            axes[row, 0].plot(t, w, "k", lw=2 if k == 1 else 1.2, label="DEM" if k == 1 else None)
            axes[row, 1].plot(t, w * xi, "k", lw=2 if k == 1 else 1.2)
            for j, (value, m) in enumerate(runs):
                tm, wm = layer_series(m["layers"], "bottom", "w%d" % k)
                _, xm = layer_series(m["layers"], "bottom", "xi%d_mm" % k)
                colour = cmap(j / max(1, len(runs) - 1) * 0.85)
                axes[row, 0].plot(tm, wm, color=colour, lw=2 if k == 1 else 1.2,
                                  label="%s = %g %s" % (key, value, unit) if k == 1 else None)
                axes[row, 1].plot(tm, wm * xm, color=colour, lw=2 if k == 1 else 1.2)
        axes[row, 0].set_ylabel("bottom: w1 (thick), w2 [-]")
        axes[row, 1].set_ylabel("bottom: w1 xi1 (thick), w2 xi2 [mm]")
        axes[row, 0].legend(fontsize=7)
        for ax in axes[row]:
            ax.grid(alpha=0.3)
    axes[0, 0].set_title("D varied, c = 6e4 s^-2 (Fig. 13)")
    axes[1, 0].set_title("c varied, D = 1.2e-5 m^2/s (Fig. 14)")
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")
    _save(fig, out, "sensitivity_bottom.png")


def figures(out, main, models, runs, target_psd):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    styles = {"reduced1d classes": dict(ls="--"), "reduced1d dqmom 2": dict(ls="-"),
              CFD_MODEL: dict(ls=":")}
    L = main["layers"]

    fig, axes = plt.subplots(3, 2, figsize=(10, 9), sharex=True)
    for row, layer in enumerate(("top", "middle", "bottom")):
        ax_w, ax_n = axes[row]
        for k, lw in ((1, 2.0), (2, 1.2)):
            t, w = layer_series(L, layer, "w%d" % k)
            _, xi = layer_series(L, layer, "xi%d_mm" % k)
            ax_w.plot(t, w, "k", lw=lw, label="DEM w%d" % k)
            ax_n.plot(t, w * xi, "k", lw=lw, label="DEM w%d xi%d" % (k, k))
            for name, m in models.items():
                tm, wm = layer_series(m["layers"], layer, "w%d" % k)
                _, xm = layer_series(m["layers"], layer, "xi%d_mm" % k)
                ax_w.plot(tm, wm, color=COLOURS[layer], lw=lw, **styles[name],
                          label="%s w%d" % (name, k))
                ax_n.plot(tm, wm * xm, color=COLOURS[layer], lw=lw, **styles[name],
                          label="%s w%d xi%d" % (name, k, k))
        ax_w.set_ylabel("%s: weight [-]" % layer)
        ax_n.set_ylabel("%s: weighted node [mm]" % layer)
        ax_w.grid(alpha=0.3)
        ax_n.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7, ncol=1)
    axes[0, 1].legend(fontsize=7, ncol=1)
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")
    fig.suptitle("Weights and weighted nodes, DEM (black) and reduced1d, theta %g deg"
                 % main["theta"])
    _save(fig, out, "layers_weights_nodes.png")

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for layer in LAYERS:
        t, m1 = layer_series(L, layer, "M1_mm")
        ax.plot(t, m1, "k", lw=1.5)
        ax.text(t[-1], m1[-1], " " + layer, fontsize=8, va="center")
        for name, m in models.items():
            tm, mm = layer_series(m["layers"], layer, "M1_mm")
            ax.plot(tm, mm, color=COLOURS[layer], **styles[name],
                    label="%s (%s)" % (name, layer))
    ax.plot([], [], "k", label="DEM")
    _finish(ax, "t [s]", "layer mean diameter M1/M0 [mm]")
    _save(fig, out, "layers_M1.png")

    d = target_psd[0]
    fig, axes = plt.subplots(1, 3, figsize=(13, 4), sharey=True)
    t_end = main["t_end"]
    for ax, layer in zip(axes, ("bottom", "middle", "top")):
        sel = [i for i, (n, t) in enumerate(zip(L["layer"], L["t_s"]))
               if n == layer and abs(t - t_end) < 1e-9]
        i = sel[0]
        phi = np.array([L["phi_%gmm" % x][i] for x in d])
        ax.plot(d, phi, "ko-", ms=3, label="DEM classes")
        ax.plot(d, target_psd[1], color="0.6", lw=1, label="inserted (t = 0)")
        for k in (1, 2):
            ax.vlines(L["xi%d_mm" % k][i], 0, L["w%d" % k][i], color="red", lw=3,
                      label="DEM two nodes" if k == 1 else None)
        mc = models.get("reduced1d classes")
        if mc is not None:
            ax.plot(d, model_layer_psd(mc, main["depth"], layer, d), "s--", ms=3,
                    color=COLOURS[layer], label="reduced1d classes")
        md = models.get("reduced1d dqmom 2")
        if md is not None:
            row = [j for j, (n, t) in enumerate(zip(md["layers"]["layer"], md["layers"]["t_s"]))
                   if n == layer and abs(t - t_end) < 1e-6]
            if row:
                j = row[0]
                for k in (1, 2):
                    ax.vlines(md["layers"]["xi%d_mm" % k][j] + 0.01, 0, md["layers"]["w%d" % k][j],
                              color=COLOURS[layer], lw=3,
                              label="reduced1d dqmom 2 nodes" if k == 1 else None)
        # the CFD's layer quadrature (two nodes of its class-resolved moments)
        mf = models.get(CFD_MODEL)
        if mf is not None:
            row = [j for j, (n, t) in enumerate(zip(mf["layers"]["layer"], mf["layers"]["t_s"]))
                   if n == layer and abs(t - t_end) < 1e-6]
            if row:
                j = row[0]
                for k in (1, 2):
                    ax.vlines(mf["layers"]["xi%d_mm" % k][j] - 0.01, 0, mf["layers"]["w%d" % k][j],
                              color="0.4", lw=2, linestyles=":",
                              label="CFD two nodes" if k == 1 else None)
        ax.set_title("%s layer, t = %g s" % (layer, t_end))
        _finish(ax, "d [mm]", "volume fraction / weight [-]" if layer == "bottom" else "")
    _save(fig, out, "layers_psd_6s.png")

    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(13, 5))
    cmap = plt.get_cmap("viridis")
    flowing = [r for r in runs if r["t_end"] > VEL_WINDOW]
    for k, r in enumerate(flowing):
        colour = cmap(k / max(1, len(flowing) - 1))
        z, u, _ = steady_profile(r)
        ax.plot(u, z * 1e3, "o", ms=3, color=colour,
                label="DEM %s, t = %g s" % (r["name"], r["t_end"]))
        _, _, _, dm = surface_speeds(r)
        zz = np.linspace(0, r["depth"], 100)
        ub = bagnold(r["theta"], r["depth"], r["phi"], dm, zz)
        if ub is not None:
            ax.plot(ub, zz * 1e3, "-", color=colour, lw=1,
                    label="mu(I) Bagnold %g deg, H %.1f mm" % (r["theta"], r["depth"] * 1e3))
    V = main["velocity"]
    times = [t for t in np.arange(0.5, main["t_end"] + 1e-9, 0.5 if main["t_end"] <= 3 else 1.0)]
    for k, t in enumerate(times):
        sel = np.isclose(V["t_s"], t)
        ax2.plot(V["u_m_s"][sel], V["z_m"][sel] * 1e3, "-", color=cmap(k / max(1, len(times) - 1)),
                 label="t = %g s" % t)
    ax2.set_title("DEM %g deg: profiles (+-0.25 s) as the flow develops" % main["theta"])
    _finish(ax2, "u [m/s]", "z above the base [mm]")
    _finish(ax, "u [m/s]", "z above the base [mm]")
    _save(fig, out, "velocity.png")

    fig, ax = plt.subplots(figsize=(6.5, 4))
    real = np.loadtxt(main["psd"], delimiter=",", skiprows=1, ndmin=2)
    ax.bar(d - 0.02, target_psd[1], width=0.04, color="0.6", label="data/seed_psd_10class.csv")
    ax.bar(d + 0.02, real[:, 1], width=0.04, color="k", label="inserted (%s)" % main["name"])
    _finish(ax, "d [mm]", "volume fraction [-]", fontsize=8)
    _save(fig, out, "psd_realised.png")

    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    for k, r in enumerate(runs):
        colour = cmap(k / max(1, len(runs) - 1))
        b = r["bed"]
        axes[0].plot(b["t_s"], b["depth_m"] * 1e3, color=colour, label="%g deg" % r["theta"])
        axes[1].plot(b["t_s"], b["solid_fraction"], color=colour)
        axes[2].plot(b["t_s"], b["u_mean_m_s"], color=colour)
    for ax, label in zip(axes, ("equivalent depth H [mm]", "bulk solid fraction [-]",
                                "mean velocity [m/s]")):
        _finish(ax, "t [s]", label, legend=ax is axes[0])
    _save(fig, out, "bed.png")


# ---------------------------------------------------------------- report

def load_cfd(results):
    """The CFD comparisons of compareCFD.py: results/cfd/<run>-<set>/."""
    out = []
    folder = os.path.join(results, "cfd")
    if not os.path.isdir(folder):
        return out
    for name in sorted(os.listdir(folder)):
        path = os.path.join(folder, name)
        if not os.path.isfile(os.path.join(path, "run.json")):
            continue
        info = textfile.read_json(os.path.join(path, "run.json"), "run file", dem.DemError)
        # text columns (layer, source) as arrays too: compared element-wise
        tables = [{k: np.asarray(v) for k, v in dem.read_csv(os.path.join(path, f)).items()}
                  for f in ("layers.csv", "velocity.csv")]
        out.append({"name": name, "info": info, "layers": tables[0], "velocity": tables[1]})
    order = {"paper": 0, "fitted": 1, "joint": 2, "predict": 3}
    out.sort(key=lambda c: (-c["info"]["theta_deg"], order.get(c["info"]["set"], 3)))
    return out


def cfd_figures(out, cfd):
    """cfd_layers_M1.png (one panel per comparison) and cfd_velocity.png."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    n = len(cfd)
    cols = min(n, 3)
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.4 * rows), squeeze=False)
    for ax, c in zip(axes.flat, cfd):
        L = c["layers"]
        for layer in LAYERS:
            sel = L["layer"] == layer
            t = L["t_s"][sel]
            ax.plot(t, L["M1_dem_mm"][sel], "k-", lw=1.2,
                    label="DEM" if layer == "bottom" else None)
            ax.plot(t, L["M1_cfd_mm"][sel], "-", color=COLOURS[layer], lw=1.5,
                    label="CFD %s" % layer)
            ax.plot(t, L["M1_reduced1d_mm"][sel], "--", color=COLOURS[layer], lw=1,
                    label="reduced1d" if layer == "bottom" else None)
        r = c["info"]["rms_M1_mm"]
        title = "%s, %s set: RMS CFD-DEM %.3f mm" % (c["info"]["dem_run"], c["info"]["set"],
                                                     r["cfd_vs_dem"])
        ax.set_title(title, fontsize=8)
        _finish(ax, "t [s]", "layer M1 [mm]", fontsize=6)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    _save(fig, out, "cfd_layers_M1.png")
    fig, axes = plt.subplots(1, cols, figsize=(4.2 * cols, 3.4), squeeze=False)
    shown = {}
    for c in cfd:
        shown.setdefault(c["info"]["dem_run"], []).append(c)
    for ax, (run, items) in zip(axes.flat, sorted(shown.items(), reverse=True)):
        dem_drawn = False
        for c, style in zip(items, ("-", "-.", ":")):
            V = c["velocity"]
            for source, colour in (("cfd", "tab:red"), ("reduced1d", "tab:blue")):
                sel = V["source"] == source
                ax.plot(V["u_m_s"][sel], 1e3 * V["z_m"][sel], style, color=colour,
                        label="%s %s" % (source, c["info"]["set"]))
            if not dem_drawn:
                sel = V["source"] == "dem"
                ax.plot(V["u_m_s"][sel], 1e3 * V["z_m"][sel], "ko", ms=2.5, label="DEM")
                dem_drawn = True
        ax.set_title("%s at %g s" % (run, items[0]["info"]["t_end_s"]), fontsize=8)
        _finish(ax, "u [m/s]", "z above the base [mm]", fontsize=6)
    for ax in list(axes.flat)[len(shown):]:
        ax.axis("off")
    _save(fig, out, "cfd_velocity.png")


def compact_parameters(info):
    """'c0 4.1e+04, betaP 0.61, a 0.19; mu(I) 0.32/0.64/0.21' from a run.json."""
    flags = info["reduced1d_flags"]
    names = {"--c": "c", "--D": "D", "--c0": "c0", "--beta-p": "betaP", "--beta-I": "betaI",
             "--D-a": "a", "--D0": "D0"}
    out = []
    for k in range(0, len(flags) - 1, 2):
        name = names.get(flags[k])
        if name and not (name in ("betaI", "D0") and float(flags[k + 1]) == 0):
            out.append("%s %.3g" % (name, float(flags[k + 1])))
    mu = info["mu_I"]
    return "%s; mu(I) %.3g / %.3g / %.3g" % (", ".join(out), mu["muS"], mu["mu2"], mu["I0"])


def cfd_lines(cfd):
    lines = ["## The CFD (interFoam + dqmomSegregation) against the DEM", "",
             "`cases/demChute/compareCFD.py --run RUN --set SET`: `cases/periodicChute` at the "
             "DEM run's angle, depth, bulk solid fraction and realised PSD, from rest as the "
             "DEM, class-resolved population balance (10 classes); reduced1d with the same "
             "model (`--flow startup`) beside it. Sets: `paper` (c 6e4, D 1.2e-5, the paper's "
             "mu(I)); `fitted` (the closures fitted at that angle, calibration/table.csv, with "
             "mu(I) fitted to the DEM velocity of all angles); `joint` (one set fitted to all "
             "angles together); `predict` (closures and mu(I) fitted on the other angles "
             "only: the angle is not seen by any fit). RMS of layer M1 over the DEM's output times "
             "in (0, T] [mm]:", "",
             "| DEM run | set | model | parameters | CFD - DEM | reduced1d - DEM "
             "| CFD - reduced1d | CFD bottom / middle / top | interFoam steps "
             "| interFoam wall [s] |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for c in cfd:
        i = c["info"]
        r = i["rms_M1_mm"]
        per = i["rms_M1_mm_per_layer_cfd_vs_dem"]
        lines.append("| %s | %s | %s | %s | %.4f | %.4f | %.4f | %.4f / %.4f / %.4f | %d | %.0f |"
                     % (i["dem_run"], i["set"], i.get("model", "-"), compact_parameters(i),
                        r["cfd_vs_dem"], r["reduced1d_vs_dem"], r["cfd_vs_reduced1d"],
                        per["bottom"], per["middle"], per["top"], i["interFoam_steps"],
                        i["interFoam_wall_s"]))
    lines += ["", "![CFD layer M1 against the DEM](cfd_layers_M1.png)", "",
              "![CFD velocity against the DEM](cfd_velocity.png)", ""]
    return lines


def fmt(x, p=4):
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else "%.*g" % (p, x)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--top", default=TOP, help="repository root (default: %(default)s)")
    p.add_argument("--results",
                   help="folder of the committed runs (default TOP/cases/demChute/results)")
    p.add_argument("--main", default="theta30",
                   help="the run compared with the models (default theta30)")
    p.add_argument("--run", help="a run folder to use as the main run instead of results/MAIN")
    p.add_argument("--out", help="report folder (default TOP/report/dem)")
    p.add_argument("--reduced1d",
                   help="reduced1d executable (default TOP/build/cmake/reduced1d/reduced1d)")
    a = p.parse_args(argv)
    top = os.path.abspath(a.top)
    results = a.results or os.path.join(top, "cases", "demChute", "results")
    out = a.out or os.path.join(top, "report", "dem")
    exe = a.reduced1d or os.path.join(top, "build", "cmake", "reduced1d", "reduced1d")
    if not os.access(exe, os.X_OK):
        sys.stderr.write("makeReport.py: reduced1d not found at %s: build it (./Allwmake)\n" % exe)
        return 1
    try:
        runs = []
        if os.path.isdir(results):
            for name in sorted(os.listdir(results)):
                if os.path.isfile(os.path.join(results, name, "run.json")):
                    runs.append(load_run(os.path.join(results, name)))
        if a.run:
            main_run = load_run(a.run)
            runs = [r for r in runs if r["name"] != main_run["name"]] + [main_run]
        else:
            found = [r for r in runs if r["name"] == a.main]
            if not found:
                raise ReportError("no run '%s' in %s" % (a.main, results))
            main_run = found[0]
        runs.sort(key=lambda r: (r["theta"], r["t_end"]))
        target = dem_psd.read_psd(os.path.join(top, "data", "seed_psd_10class.csv"))
        work = tempfile.mkdtemp(prefix="demReport")
        try:
            models = {"reduced1d classes": run_reduced1d(exe, main_run, "classes", work),
                      "reduced1d dqmom 2": run_reduced1d(exe, main_run, "dqmom", work)}
            sensitivity = {"D": [(D, run_reduced1d(exe, main_run, "dqmom", work, D=D))
                                 for D in SENSITIVITY_D],
                           "c": [(c, run_reduced1d(exe, main_run, "dqmom", work, c=c))
                                 for c in SENSITIVITY_C]}
        finally:
            shutil.rmtree(work, ignore_errors=True)
        # the CFD with the paper's values at the main run (compareCFD.py)
        cfd_paper = os.path.join(results, "cfd", "%s-paper" % main_run["name"], "layers_fo.csv")
        if os.path.isfile(cfd_paper):
            models[CFD_MODEL] = {
                "layers": dem.read_csv(cfd_paper), "profile": None,
                "command": textfile.read_json(os.path.join(os.path.dirname(cfd_paper), "run.json"),
                                              "run file", dem.DemError).get("command", "")}
    except (ReportError, dem.DemError, dem_psd.PsdError) as e:
        sys.stderr.write("makeReport.py: %s\n" % e)
        return 1

    try:
        folder = outdir.OwnedFolder(out, "cases/demChute/makeReport.py")
    except outdir.OutputError as e:
        sys.stderr.write("makeReport.py: error: --out %s\n" % e)
        return 2
    with folder as tmp_out:
        write_report(tmp_out, results, main_run, models, runs, target, sensitivity)
    for note in folder.notes:
        print("makeReport.py: note: %s" % note)
    print("makeReport.py: granularSegregation %s: wrote %s"
          % (granseg.version(), os.path.join(out, "README.md")))
    return 0


def write_report(tmp_out, results, main_run, models, runs, target, sensitivity):
    figures(tmp_out, main_run, models, runs, target)
    sensitivity_figure(tmp_out, main_run, sensitivity)

    rms = rms_table(main_run, models)
    scatter = dem_scatter(main_run)
    lines = []
    w = lines.append
    T = main_run["t_end"]
    w("# DEM chute (LIGGGHTS) against the models")
    w("")
    w("Written by `cases/demChute/makeReport.py` of granularSegregation %s from the "
      "committed DEM results in " % granseg.version(commit=True) +
      "`cases/demChute/results/` (nothing of the DEM rerun). Main run: `%s` "
      "(theta %g deg, %d grains, %g s of flow)."
      % (main_run["name"], main_run["theta"], main_run["info"]["particles"], T))
    w("")
    w("## Runs")
    w("")
    w("| run | theta [deg] | flow [s] | depth H [mm] | solid fraction | surface speed DEM [m/s] "
      "| mu(I) Bagnold u(H) [m/s] | Bagnold, top 1 mm [m/s] | DEM slip: u(0-0.5 mm) / u_surface "
      "| mean-velocity trend, last 2 s [m/s^2] | I at mid-depth, DEM | I of the paper's mu(I) "
      "| wall time [min] | ranks |")
    w("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    speed_rows = []
    for r in runs:
        u_dem, u_b, u_b_band, dm = surface_speeds(r)
        speed_rows.append((r, u_dem, u_b, u_b_band))
        wall = r["info"].get("wall_time_s")
        if wall is None and r["info"].get("elapsed_wall_s_when_saved"):
            wall_text = "%.0f so far (running)" % (r["info"]["elapsed_wall_s_when_saved"] / 60.0)
        else:
            wall_text = fmt(wall / 60.0, 3) if wall else "-"
        zp, up, _ = steady_profile(r)
        slip = up[0] / u_dem if len(up) and u_dem > 0 else float("nan")
        I_dem, I_paper = inertial_numbers(r)
        w("| %s | %g | %g | %.2f | %.3f | %s | %s | %s | %s | %s | %s | %s | %s | %s |"
          % (r["name"], r["theta"], r["t_end"], 1e3 * r["depth"], r["phi"], fmt(u_dem, 3),
             fmt(u_b, 3), fmt(u_b_band, 3), fmt(slip, 2), fmt(acceleration(r), 2),
             fmt(I_dem, 3), fmt(I_paper, 3),
             wall_text, r["info"].get("ranks", "-")))
    w("")
    below = max(int(np.max(r["bed"]["below_base_centres"])) for r in runs)
    floor = max(int(np.max(r["bed"]["below_floor"])) for r in runs)
    counts = sorted(set(int(c) for r in runs for c in r["bed"]["particles"]))
    w("Over all %d dumps of these runs: at most %d grains with the centre below the base "
      "spheres' centres, %d below the floor; grains per dump: %s."
      % (sum(len(r["bed"]["t_s"]) for r in runs), below, floor, ", ".join(map(str, counts))))
    w("")
    w("Depth H and solid fraction: the equivalent depth and bulk solid fraction of "
      "`bed.csv` (definitions in `python/granseg/dem.py`), mean over the dumps after the tilt. "
      "DEM surface speed: volume-weighted streamwise velocity of the top 1 mm below the free "
      "surface, mean over the last 0.5 s (the profiles of the figure: the same window). "
      "Bagnold: the paper's mu(I) (mu_s 0.176, mu_2 0.643, "
      "I0 0.279) with d = M1 of the realised PSD at the run's H and solid fraction, at the "
      "surface and averaged over the same top 1 mm ('-': tan(theta) outside (mu_s, mu_2), no "
      "steady Bagnold flow). DEM slip: the velocity of the first 0.5 mm above the base over "
      "the surface speed (the Bagnold profile has none). Mean-velocity trend: the slope of "
      "the bed's mean velocity over the last 2 s (about 0: steady). I at mid-depth: "
      "gammaDot d / sqrt(p / rho_p) with the DEM's shear rate (line fitted to the profile "
      "over H/2 +- 2 mm), d = M1, p lithostatic; in a steady flow mu = tan(theta) at every "
      "depth, so (I, tan theta) are points of the DEM's mu(I). Runs still going when "
      "committed: flow time = the last dump used (run.json `csv_note`).")
    w("")
    bumpy = [r for r in runs if "bumpyBase" in r["name"] and r["theta"] == main_run["theta"]
             and r is not main_run]
    if bumpy:
        r = bumpy[0]
        tb = r["t_end"]
        w("## The base: flat hexagonal layer against a bumpier one")
        w("")
        w("`%s` (base spheres raised by a random 0..%g mm) against `%s` at the same time, "
          "t = %g s (speeds: mean over the last 0.5 s; slip: the first 0.5 mm above the base "
          "over the surface speed):" % (r["name"], 2e3 * r["info"]["base"].get("jitter_m", 0.0),
                                        main_run["name"], tb))
        w("")
        w("| run | surface speed [m/s] | slip | M1 bottom | M1 middle | M1 top [mm] |")
        w("|---|---|---|---|---|---|")
        for rr in (main_run, r):
            us, slip, m1 = window_speeds(rr, tb)
            w("| %s | %.3f | %.3f | %.4f | %.4f | %.4f |"
              % (rr["name"], us, slip, m1["bottom"], m1["middle"], m1["top"]))
        w("")
    w("## Layer M1: RMS error against the DEM over t in (0, %g] s [mm]" % T)
    w("")
    w("reduced1d at the DEM's depth (%.2f mm), solid fraction (%.3f) and realised PSD, the "
      "paper's c = 6e4 s^-2, D = 1.2e-5 m^2/s and mu(I):"
      % (1e3 * main_run["depth"], main_run["phi"]))
    w("")
    w("| model | bottom | middle | top | overall |")
    w("|---|---|---|---|---|")
    for name, row in rms.items():
        w("| %s | %.4f | %.4f | %.4f | %.4f |" % (name, row["bottom"], row["middle"], row["top"],
                                                  row["overall"]))
    w("| DEM scatter (std over the last 2 s) | %.4f | %.4f | %.4f | %.4f |"
      % (scatter["bottom"], scatter["middle"], scatter["top"], scatter["overall"]))
    w("")
    for name, m in models.items():
        w("- %s: `%s`" % (name, m["command"]))
    w("")
    w("Layer M1 at t = %g s [mm]:" % T)
    w("")
    w("| layer | DEM | " + " | ".join(models) + " |")
    w("|---|---|" + "---|" * len(models))
    for layer in LAYERS:
        t, m1 = layer_series(main_run["layers"], layer, "M1_mm")
        vals = []
        for m in models.values():
            tm, mm = layer_series(m["layers"], layer, "M1_mm")
            vals.append("%.4f" % np.interp(T, tm, mm))
        w("| %s | %.4f | %s |" % (layer, m1[-1], " | ".join(vals)))
    w("")
    w("![weights and weighted nodes](layers_weights_nodes.png)")
    w("")
    w("![layer M1](layers_M1.png)")
    w("")
    w("![layer PSDs](layers_psd_6s.png)")
    w("")
    w("Sensitivity of the bottom layer to D and c (reduced1d dqmom 2 nodes; the paper's "
      "Figs. 13-14 give no values: D from 0.25 to 4 times and c from 0.25 to 4 times the "
      "paper's), the DEM in black. Bottom-layer M1 RMS error against the DEM [mm]:")
    w("")
    w("| parameter | value | bottom-layer M1 RMS error [mm] |")
    w("|---|---|---|")
    for key, unit in (("D", "m^2/s"), ("c", "s^-2")):
        for v, m in sensitivity[key]:
            bottom_rms = rms_table(main_run, {"x": m})["x"]["bottom"]
            w("| %s | %g %s | %.4f |" % (key, v, unit, bottom_rms))
    w("")
    w("![sensitivity](sensitivity_bottom.png)")
    w("")
    cfd = load_cfd(results)
    if cfd:
        cfd_figures(tmp_out, cfd)
        lines.extend(cfd_lines(cfd))
        # the copy docs/validation.md shows (report/ is not committed)
        shutil.copyfile(os.path.join(tmp_out, "cfd_layers_M1.png"),
                        os.path.join(results, "cfd", "layers_M1.png"))
    w("## Velocity profiles against the paper's mu(I)")
    w("")
    w("![velocity](velocity.png)")
    w("")
    w("## Realised PSD against the paper's Table 1")
    w("")
    real = dem_psd.read_psd(main_run["psd"])
    Mr = dem_psd.moments(*real)
    Mt = dem_psd.moments(*target)
    qr = dem.two_node_quadrature(Mr)
    qt = dem.two_node_quadrature(Mt)
    n_grains = main_run["info"]["particles"]
    nf = dem_psd.number_fractions(*real)
    counts = np.round(nf * n_grains).astype(int)
    ok, z, chi2, dof = dem_psd.sampling_test(counts, target[0], target[1])
    w("| quantity | Table 1 | data/ PSD | realised (%s, %d grains) |"
      % (main_run["name"], n_grains))
    w("|---|---|---|---|")
    for k, key in enumerate(("M0", "M1_mm", "M2_mm2", "M3_mm3")):
        w("| %s | %g | %.4f | %.4f |" % (key, TABLE1[key], Mt[k], Mr[k]))
    for k, key in enumerate(("xi1_mm", "w1", "xi2_mm", "w2")):
        w("| %s | %g | %.4f | %.4f |" % (key, TABLE1[key], qt[k], qr[k]))
    w("")
    w("Class counts %s; against the multinomial sample of %d grains: z-scores %s, "
      "chi^2 %.3g with %d degrees of freedom (LIGGGHTS allots each class its share of the "
      "count up to rounding, so the realised PSD is closer to the target than a random "
      "sample would be)." % (counts.tolist(), n_grains, np.round(z, 2).tolist(), chi2, dof))
    w("")
    w("![realised PSD](psd_realised.png)")
    w("")
    w("## Bed against time")
    w("")
    w("![bed](bed.png)")
    w("")
    with open(os.path.join(tmp_out, "README.md"), "w") as f:
        f.write("\n".join(lines) + "\n")

    print("Layer M1 RMS error against the DEM (%s), t in (0, %g] s [mm]:" % (main_run["name"], T))
    print("%-38s %8s %8s %8s %8s" % ("model", "bottom", "middle", "top", "overall"))
    for name, row in rms.items():
        print("%-38s %8.4f %8.4f %8.4f %8.4f"
              % (name, row["bottom"], row["middle"], row["top"], row["overall"]))
    print("%-38s %8.4f %8.4f %8.4f %8.4f"
          % ("DEM scatter (std, last 2 s)", scatter["bottom"], scatter["middle"],
             scatter["top"], scatter["overall"]))
    print("Surface speed, DEM vs the paper's mu(I) Bagnold profile at the DEM depth [m/s]:")
    for r, u_dem, u_b, u_bb in speed_rows:
        print("  %-14s theta %4g  H %.2f mm  DEM %s  Bagnold u(H) %s (top 1 mm %s)"
              % (r["name"], r["theta"], 1e3 * r["depth"], fmt(u_dem, 3), fmt(u_b, 3), fmt(u_bb, 3)))


if __name__ == "__main__":
    sys.exit(main())
