"""Post-processing of heap-formation runs (cases/siloFilling): a quasi-2D
bin filled from a narrow inlet in its top.

- ``Grid``: the cell centres (0/C, written by ``postProcess -func
  writeCellCentres``) of the bin below ``height`` mapped onto its tensor
  grid (columns in x, rows in y), so that a field becomes a 2D array; the
  feed spout above the lid is left out.
- ``surface_heights``: the deposit's free surface in each column, the
  height where alpha.solid rises through 0.5 going down from the lid
  (linear between the two cells): air trapped under the deposit (the VOF
  air cannot percolate through the bed) does not count as the surface.
- ``fit_angle``: the heap angle, atan of minus the slope of a least-squares
  line through the surface heights of the columns away from the inlet and
  the walls, once the deposit covers all of them.
- ``deposit_profile``: the fine fraction and the mean diameter of the
  deposit (the cells below the surface) of each column, volume-weighted
  with alpha.
- ``read_mixing``: mixing.dat of the dqmomSegregation function object.
- ``class_balance``: each class's volume in the bin (mixing.dat) against
  the inflow integrated from the per-step bookkeeping function objects
  (alphaPhi0 over the inlet times the class's fixed fraction there, plus
  what leaves through the atmosphere and what diffuses through the inlet).
"""

import math
import os
import re

import numpy as np

from granseg import chute, foamcase, foamdict, runcase

PARAMETERS = ("width", "height", "span", "inletStart", "inletEnd", "ventStart", "inletSpeed",
              "muS", "mu2", "I0", "rhoP", "rhoBulk", "c", "D", "endTime", "writeInterval")


class HeapError(RuntimeError):
    """Missing or inconsistent run output; str() is one line."""


def read_parameters(case):
    """constant/siloParameters as OpenFOAM reads it (with Allrun's
    runVariant overrides); the direction is a word."""
    path = os.path.join(case, "constant", "siloParameters")
    entries = foamdict.read(path)
    out = foamdict.require(entries, PARAMETERS, path)
    out = {k: float(entries[k]) for k in PARAMETERS}
    out["direction"] = str(entries.get("direction", "gravity"))
    for k in ("nuMax",):
        if k in entries:
            out[k] = float(entries[k])
    out["bedHeight"] = float(entries.get("bedHeight", 0.0))
    return out


def read_psd(case):
    """(diameters [m], volume fractions summing to 1) of constant/psd.csv."""
    data = np.loadtxt(os.path.join(case, "constant", "psd.csv"), delimiter=",", skiprows=1,
                      ndmin=2)
    return data[:, 0] * 1e-3, data[:, 1] / data[:, 1].sum()


def write_times(case):
    """[(t, folder)] of the case's written times after 0 holding alpha.solid."""
    return [(t, p) for t, p in foamcase.time_dirs(case)
            if t > 0 and os.path.isfile(os.path.join(p, "alpha.solid"))]


class Grid(object):
    """The bin's cells on their tensor grid: index (j, i) = (row, column)."""

    def __init__(self, case, height):
        path = os.path.join(case, "0", "C")
        if not os.path.isfile(path):
            raise HeapError("%s missing: run 'postProcess -func writeCellCentres -time 0'" % path)
        c = foamcase.read_internal_field(path)
        self.n_cells = len(c)
        self.in_bin = c[:, 1] < height
        x, y = np.round(c[self.in_bin, 0], 10), np.round(c[self.in_bin, 1], 10)
        self.x, self.y = np.unique(x), np.unique(y)
        self.i = np.searchsorted(self.x, x)
        self.j = np.searchsorted(self.y, y)
        if len(self.x) * len(self.y) != int(self.in_bin.sum()):
            raise HeapError("%s: the bin's %d cells are not a tensor grid of %d x %d"
                            % (path, int(self.in_bin.sum()), len(self.x), len(self.y)))
        # cell sizes from the centres (uniform blocks: the faces halfway)
        self.dy = float(np.median(np.diff(self.y))) if len(self.y) > 1 else height

    def to_2d(self, values):
        """A cell field (all cells of the mesh) as an array [row, column]."""
        values = np.asarray(values, dtype=float)
        if values.shape[0] == 1:
            values = np.repeat(values, self.n_cells, axis=0)
        if values.shape[0] != self.n_cells:
            raise HeapError("field of %d values on a mesh of %d cells"
                            % (values.shape[0], self.n_cells))
        out = np.full((len(self.y), len(self.x)), np.nan)
        out[self.j, self.i] = values[self.in_bin]
        return out


def read_state(case, folder, grid, n_classes):
    """alpha.solid and the class fractions weight1..n of a written time
    (arrays [row, column])."""
    alpha = grid.to_2d(foamcase.read_internal_field(os.path.join(folder, "alpha.solid")))
    weights = []
    for a in range(n_classes):
        path = os.path.join(folder, "weight%d" % (a + 1))
        if not os.path.isfile(path):
            raise HeapError("%s missing (dqmomSegregation with method classes?)" % path)
        weights.append(grid.to_2d(foamcase.read_internal_field(path)))
    return alpha, weights


def surface_heights(alpha, y, level=0.5):
    """Per column: the height where alpha rises through level going down
    from the lid (linear between the cell centres), the top of the deposit
    whatever air is trapped under it; 0 where no cell reaches level, nan
    where the top cell does (the jet under the inlet, a full column)."""
    out = np.zeros(alpha.shape[1])
    for i in range(alpha.shape[1]):
        a = alpha[:, i]
        above = np.nonzero(a >= level)[0]
        if not len(above):
            continue
        j = above[-1]
        if j == len(a) - 1:
            out[i] = np.nan
            continue
        out[i] = y[j] + (a[j] - level) / (a[j] - a[j + 1]) * (y[j + 1] - y[j])
    return out


def fit_window(params, inlet_margin, wall_margin):
    """The x range of the angle fit: from the inlet's far edge plus
    inlet_margin to the far wall minus wall_margin."""
    return params["inletEnd"] + inlet_margin, params["width"] - wall_margin


def fit_angle(x, h, window, min_height):
    """(angle [deg], intercept, slope, RMS residual [m], columns) of the
    line h = intercept + slope x through the columns in window whose
    surface lies at least min_height above the base (the new deposit,
    clear of the toe); None with fewer than 4 such columns or when they
    do not reach from the window's start (no heap slope yet)."""
    sel = (x >= window[0]) & (x <= window[1]) & np.isfinite(h) & (h >= min_height)
    first = np.nonzero((x >= window[0]) & (x <= window[1]))[0]
    if sel.sum() < 4 or not len(first) or not sel[first[0]]:
        return None
    slope, intercept = np.polyfit(x[sel], h[sel], 1)
    resid = h[sel] - (intercept + slope * x[sel])
    return (math.degrees(math.atan(-slope)), float(intercept), float(slope),
            float(np.sqrt(np.mean(resid ** 2))), int(sel.sum()))


def deposit_profile(alpha, weights, diameters, y, h, bed=0.0):
    """Per column: (fine fraction, mean diameter [m], deposit volume per
    unit width and thickness [m]) of the cells between the initial bed's
    height bed and the surface h with alpha >= 0.5, weighted by alpha
    (uniform cells in a column); nan where a column has no new deposit.
    The fine fraction is the smallest class's."""
    order = np.argsort(diameters)
    fine = weights[order[0]]
    dmean = sum(w * d for w, d in zip(weights, diameters))
    n = alpha.shape[1]
    ff, dm, vol = np.full(n, np.nan), np.full(n, np.nan), np.zeros(n)
    dy = float(np.median(np.diff(y))) if len(y) > 1 else 1.0
    for i in range(n):
        sel = (y < (h[i] if np.isfinite(h[i]) else np.inf)) & (y > bed) & (alpha[:, i] >= 0.5)
        wsum = float(np.sum(alpha[sel, i]))
        if wsum <= 0:
            continue
        ff[i] = float(np.sum(alpha[sel, i] * fine[sel, i])) / wsum
        dm[i] = float(np.sum(alpha[sel, i] * dmean[sel, i])) / wsum
        vol[i] = wsum * dy
    return ff, dm, vol


def deposit_alpha(x, y, alpha, h, window):
    """Mean alpha of the deposit (cells with alpha >= 0.05 below the
    surface) in the fit window's columns: 1 for a packed bed; lower where
    the VOF solution mixed air into it. interFoam's mixture viscosity is
    alpha rho_s nu_s, so such a deposit holds a slope of atan(alpha mu_s)
    only."""
    cols = np.nonzero((x >= window[0]) & (x <= window[1]))[0]
    values = [alpha[(y < h[i]) & (alpha[:, i] >= 0.05), i] for i in cols if np.isfinite(h[i])]
    values = np.concatenate(values) if values else np.zeros(0)
    return float(np.mean(values)) if len(values) else float("nan")


def zone_means(x, values, weights, zones):
    """Weighted means of values over x ranges: {name: mean or nan}."""
    out = {}
    for name, (a, b) in zones.items():
        sel = (x >= a) & (x <= b) & np.isfinite(values) & (weights > 0)
        out[name] = float(np.sum(values[sel] * weights[sel]) / np.sum(weights[sel])) \
            if sel.any() else float("nan")
    return out


def toe(x, h, bed, dy, width):
    """The x of the new deposit's far end: the last column whose surface
    is at least two cells above the initial bed (width when it reaches
    the far wall, nan with no new deposit)."""
    new = np.nonzero(np.isfinite(h) & (h >= bed + 2 * dy))[0]
    if not len(new):
        return float("nan")
    return width if new[-1] == len(x) - 1 else float(x[new[-1]])


def stratification_zones(params, x_toe, fraction=0.25):
    """'inlet': from the left wall to a quarter of the run-out (inlet to
    the deposit's toe) beyond the inlet: the impact point and the deposit
    under it; 'far end': the run-out's last quarter, at the toe (the far
    wall once the deposit reaches it)."""
    run_out = x_toe - params["inletEnd"]
    return {"inlet": (0.0, params["inletEnd"] + fraction * run_out),
            "far end": (x_toe - fraction * run_out, x_toe)}


# ---------------------------------------------------------------- mixing.dat

def read_mixing(case, name="segregation"):
    """mixing.dat (restarts concatenated): {column: array}, and the class
    diameters [m] of the volume_<d>mm_m3 columns, in class order."""
    rows, header = [], None
    for _, folder in foamcase.time_dirs(os.path.join(case, "postProcessing", name)):
        path = os.path.join(folder, "mixing.dat")
        if not os.path.isfile(path):
            continue
        lines = [line.strip() for line in open(path) if line.strip()]
        header = lines[0].split(",")
        rows += [[float(v) for v in line.split(",")] for line in lines[1:]]
    if header is None:
        raise HeapError("%s: no postProcessing/%s/*/mixing.dat" % (case, name))
    data = np.array(rows) if rows else np.zeros((0, len(header)))
    out = {h: data[:, k] for k, h in enumerate(header)}
    diameters = []
    for h in header:
        m = re.match(r"volume_([0-9.eE+-]+)mm_m3$", h)
        if m:
            diameters.append(float(m.group(1)) * 1e-3)
    return out, np.array(diameters)


# ---------------------------------------------------------------- balance

def _series(case, name):
    s = chute.read_patch_series_columns(case, name)
    if s is None:
        raise HeapError("%s: no postProcessing/%s (the bookkeeping function objects of "
                        "system/controlDict)" % (case, name))
    return s


def initial_solid_volume(case):
    """The grains in the bin at the start, sum of alpha V over 0/ (after
    setFields; 0/V from 'postProcess -func writeCellVolumes'); 0 for an
    empty bin."""
    alpha = foamcase.read_internal_field(os.path.join(case, "0", "alpha.solid"))
    if not np.any(alpha):
        return 0.0
    path = os.path.join(case, "0", "V")
    if not os.path.isfile(path):
        raise HeapError("%s missing: run 'postProcess -func writeCellVolumes -time 0'" % path)
    volume = foamcase.read_internal_field(path)
    if len(volume) == 1:
        volume = np.repeat(volume, len(alpha))
    return float(np.sum(alpha * volume))


def class_balance(case, D, psd_fractions, name="segregation"):
    """Each class's volume in the bin against its inflow at mixing.dat's
    times. Returns a dict of arrays over those times:
      t, volume [time, class] (mixing.dat), initial (the PSD fraction
      times the grains in the bin at the start: well mixed), inflow_psd
      (the PSD fraction times the integrated alphaPhi0 over the inlet),
      inflow (the inlet's
      weighted sum of the class fractions: the same while the inlet fixes
      them), out_atmosphere (carried out with the air), diffusion_in (D
      alpha_f grad(w).S into the bin through the inlet, alpha_f = 1),
      residual_psd = (volume - initial - inflow_psd) / volume and residual
      (volume - initial - inflow + out_atmosphere - diffusion_in) /
      volume, solid_residual (the same for the solid's volume, per
      step)."""
    mixing, diameters = read_mixing(case, name)
    n = len(diameters)
    if n != len(psd_fractions):
        raise HeapError("mixing.dat has %d classes, constant/psd.csv %d" % (n, len(psd_fractions)))
    t_in, solid_in = _series(case, "solidFlux_inlet")
    _, class_in = _series(case, "classFlux_inlet")
    _, class_out = _series(case, "classFlux_atmosphere")
    _, grad_in = _series(case, "classDiffusion_inlet")
    t_v, solid_v = _series(case, "solidVolume")
    _, solid_out = _series(case, "solidFlux_atmosphere")
    # a run still going may have written one file's row and not yet another's
    k = min(len(s) for s in (t_in, class_in, class_out, grad_in, solid_v, solid_out))
    if max(len(s) for s in (t_in, class_in, class_out, grad_in, solid_v, solid_out)) > k + 1:
        raise HeapError("postProcessing: the bookkeeping files differ in length by more than a "
                        "row (restarted with other function objects?)")
    t_in, solid_in, class_in, class_out, grad_in, solid_v, solid_out = (
        s[:k] for s in (t_in, solid_in, class_in, class_out, grad_in, solid_v, solid_out))
    dt = np.diff(np.concatenate([[0.0], t_in]))
    inflow_total = -np.cumsum(dt * solid_in[:, 0])
    inflow = -np.cumsum(dt[:, None] * class_in[:, :n], axis=0)
    out_atm = np.cumsum(dt[:, None] * class_out[:, :n], axis=0)
    diffusion = D * np.cumsum(dt[:, None] * grad_in[:, :n], axis=0)
    solid_out_c = np.cumsum(dt * solid_out[:, 0])
    v0 = initial_solid_volume(case)
    solid_res = (solid_v[:, 0] - v0 - inflow_total + solid_out_c) \
        / np.maximum(solid_v[:, 0], 1e-300)
    tm = mixing["t_s"]
    idx = np.array([int(np.argmin(np.abs(t_in - t))) for t in tm], dtype=int)
    if len(idx) and np.max(np.abs(t_in[idx] - tm)) > 1e-9 * max(1.0, float(tm.max())):
        raise HeapError("mixing.dat times are not time steps of the bookkeeping")
    volume = np.column_stack([mixing["volume_%smm_m3" % _mm(d)] for d in diameters]) \
        if len(tm) else np.zeros((0, n))
    psd = np.asarray(psd_fractions)[None, :]
    out = {"t": tm, "diameters": diameters, "volume": volume,
           "initial": psd * v0 * np.ones((len(tm), 1)),
           "inflow_psd": psd * inflow_total[idx, None], "inflow": inflow[idx],
           "out_atmosphere": out_atm[idx], "diffusion_in": diffusion[idx],
           "solid_out": solid_out_c[idx], "solid_inflow": inflow_total[idx],
           "solid_residual_max": float(np.max(np.abs(solid_res[(inflow_total + v0) > 0])))
           if ((inflow_total + v0) > 0).any() else float("nan")}
    safe = np.maximum(np.abs(volume), 1e-300)
    out["residual_psd"] = (volume - out["initial"] - out["inflow_psd"]) / safe
    out["residual"] = (volume - out["initial"] - out["inflow"] + out["out_atmosphere"]
                       - out["diffusion_in"]) / safe
    return out


def _mm(d):
    """The class name mixing.dat gives a diameter d [m] ('1', '2', '0.6')."""
    return "%g" % (d * 1e3)


# ---------------------------------------------------------------- one call

def analyse(case, inlet_margin=0.01, wall_margin=0.01):
    """Everything a report or a test needs from a finished run."""
    params = read_parameters(case)
    d_psd, f_psd = read_psd(case)
    mixing, diameters = read_mixing(case)
    if len(diameters) != len(d_psd) or not np.allclose(np.sort(diameters), np.sort(d_psd)):
        raise HeapError("mixing.dat classes %s mm, constant/psd.csv %s mm (method classes "
                        "needed)" % (diameters * 1e3, d_psd * 1e3))
    grid = Grid(case, params["height"])
    window = fit_window(params, inlet_margin, wall_margin)
    bed = params["bedHeight"]
    times = []
    for t, folder in write_times(case):
        alpha, weights = read_state(case, folder, grid, len(diameters))
        h = surface_heights(alpha, grid.y)
        fit = fit_angle(grid.x, h, window, bed + 3 * grid.dy)
        ff, dm, vol = deposit_profile(alpha, weights, diameters, grid.y, h, bed)
        x_toe = toe(grid.x, h, bed, grid.dy, params["width"])
        zones = stratification_zones(params, x_toe) if np.isfinite(x_toe) else \
            {"inlet": (0.0, 0.0), "far end": (0.0, 0.0)}
        times.append({"t": t, "alpha": alpha, "weights": weights, "surface": h, "fit": fit,
                      "deposit_alpha": deposit_alpha(grid.x, grid.y, alpha, h, window),
                      "fine": ff, "dmean": dm, "deposit": vol, "toe": x_toe, "zones": zones,
                      "fine_zones": zone_means(grid.x, ff, vol, zones),
                      "dmean_zones": zone_means(grid.x, dm, vol, zones)})
    order = np.argsort(d_psd)
    f_mixing = np.array([f_psd[int(np.argmin(np.abs(d_psd - d)))] for d in diameters])
    balance = class_balance(case, params["D"], f_mixing)
    return {"params": params, "grid": grid, "window": window,
            "times": times, "mixing": mixing, "diameters": diameters, "balance": balance,
            "fine_diameter": float(d_psd[order[0]]), "fine_fraction_in": float(f_psd[order[0]]),
            "feed_dmean": float(np.sum(d_psd * f_psd))}


def expected_angles(params):
    """The static angle atan(mu_s) and the flowing limit atan(mu_2) [deg]."""
    return math.degrees(math.atan(params["muS"])), math.degrees(math.atan(params["mu2"]))


# ---------------------------------------------------------------- report

def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def pick_times(times, n=4):
    """Up to n written times spread over the run (the last included)."""
    if len(times) <= n:
        return list(times)
    k = np.unique(np.round(np.linspace(0, len(times) - 1, n)).astype(int))
    return [times[i] for i in k]


def figure_maps(result, states):
    """The fine fraction of the deposit (cells with alpha >= 0.5) at the
    given states, the alpha = 0.5 line and the fitted surface."""
    plt = _plt()
    grid, p = result["grid"], result["params"]
    fig, axs = plt.subplots(1, len(states), figsize=(3.6 * len(states), 3.9), squeeze=False)
    f_in = result["fine_fraction_in"]
    deviation = [np.abs(np.where(s["alpha"] >= 0.5, s["weights"][_fine(result)], f_in) - f_in)
                 for s in states]
    span = max(0.05, max(float(np.nanmax(dev)) for dev in deviation))
    image = None
    for ax, s in zip(axs[0], states):
        fine = np.where(s["alpha"] >= 0.5, s["weights"][_fine(result)], np.nan)
        image = ax.pcolormesh(grid.x * 1e3, grid.y * 1e3, fine, cmap="RdBu", shading="nearest",
                              vmin=f_in - span, vmax=f_in + span)
        ax.contour(grid.x * 1e3, grid.y * 1e3, s["alpha"], [0.5], colors="k", linewidths=0.8)
        if s["fit"]:
            xw = np.array(result["window"])
            ax.plot(xw * 1e3, (s["fit"][1] + s["fit"][2] * xw) * 1e3, "y--", lw=1.5,
                    label="fit %.1f deg" % s["fit"][0])
            ax.legend(loc="upper right", fontsize=7)
        ax.set_title("t = %g s" % s["t"], fontsize=9)
        ax.set_xlim(0, p["width"] * 1e3)
        ax.set_ylim(0, p["height"] * 1e3)
        ax.set_aspect("equal")
        ax.set_xlabel("x [mm]")
    axs[0][0].set_ylabel("y [mm]")
    cb = fig.colorbar(image, ax=list(axs[0]), shrink=0.8)
    cb.set_label("fine (%.3g mm) fraction of the grains" % (result["fine_diameter"] * 1e3))
    return fig


def _fine(result):
    return int(np.argmin(result["diameters"]))


def figure_angle(result):
    plt = _plt()
    static, limit = expected_angles(result["params"])
    fits = [(s["t"], s["fit"]) for s in result["times"] if s["fit"]]
    fig, ax = plt.subplots(figsize=(6, 3.6))
    ax.axhspan(static, limit, color="tab:green", alpha=0.15,
               label="flowing layer: atan(mu_s) to atan(mu_2)")
    ax.axhline(static, color="tab:green", lw=1.5, label="static: atan(mu_s) = %.1f deg" % static)
    if fits:
        ax.plot([t for t, _ in fits], [f[0] for _, f in fits], "ko-", label="measured (fit)")
    diluted = [(s["t"], math.degrees(math.atan(s["deposit_alpha"] * result["params"]["muS"])))
               for s in result["times"] if np.isfinite(s["deposit_alpha"])]
    if diluted:
        ax.plot([t for t, _ in diluted], [a for _, a in diluted], "--", color="tab:olive",
                label="atan(alpha mu_s), the deposit's mean alpha")
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("heap angle [deg]")
    lowest = min([0.0] + [f[0] for _, f in fits])
    ax.set_ylim(lowest - 5 if lowest < 0 else 0, max(40, limit + 5))
    ax.set_xlim(0, result["params"]["endTime"] * 1.02)
    ax.legend(fontsize=8, loc="lower right")
    ax.grid(alpha=0.3)
    return fig


def figure_profiles(result, states):
    plt = _plt()
    grid, p = result["grid"], result["params"]
    fig, axs = plt.subplots(1, 2, figsize=(10, 3.6))
    x0 = 0.5 * (p["inletStart"] + p["inletEnd"])
    for s in states:
        ok = s["deposit"] > 2 * grid.dy
        axs[0].plot((grid.x[ok] - x0) * 1e3, s["fine"][ok], ".-", label="t = %g s" % s["t"])
        axs[1].plot((grid.x[ok] - x0) * 1e3, s["dmean"][ok] * 1e3, ".-", label="t = %g s" % s["t"])
    axs[0].axhline(result["fine_fraction_in"], color="k", ls=":", label="feed")
    axs[1].axhline(result["feed_dmean"] * 1e3, color="k", ls=":", label="feed")
    axs[0].set_ylabel("fine fraction of the deposit's column")
    axs[1].set_ylabel("mean diameter of the column [mm]")
    for ax in axs:
        ax.set_xlabel("distance from the inlet's centre [mm]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


def figure_mixing(result):
    plt = _plt()
    m = result["mixing"]
    fig, ax = plt.subplots(figsize=(6, 3.4))
    ax.plot(m["t_s"], m["segregationIndex"], "ko-", label="segregation index S")
    for d in result["diameters"]:
        key = "lacey_%smm" % _mm(d)
        if key in m:
            ax.plot(m["t_s"], 1 - m[key], ".--", label="1 - Lacey index, %s mm" % _mm(d))
    ax.set_xlabel("t [s]")
    ax.set_ylabel("[-]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return fig


def read_cost(case):
    """postProcessing/cost.dat (runcase.case_cost)."""
    return runcase.case_cost(case)[0]


def write_report(case, out, tool="makeReport.py"):
    """OUT/README.md with the figures (an OwnedFolder: replaces only an
    earlier report of the same tool)."""
    from granseg import outdir
    from granseg.report import Report, fmt

    result = analyse(case)
    p = result["params"]
    if not result["times"]:
        raise HeapError("%s: no written time with alpha.solid and the class fractions" % case)
    states = pick_times(result["times"])
    static, limit = expected_angles(p)
    b = result["balance"]
    folder = outdir.OwnedFolder(out, tool, inputs=[case])
    with folder as tmp:
        r = Report(tmp)
        r.add("# Heap formation in a bin: angle of repose and stratification")
        r.add()
        r.paragraph(
            "Case `%s`: a quasi-2D bin %g x %g mm (one cell thick), filled through a %g mm "
            "inlet in its lid %g mm from the left wall at %g m/s (packed, alpha 1: %.3g m^2/s "
            "per unit thickness), air through a vent (a filter) in the lid from x = %g mm. "
            "Glass beads, mu(I) of Jop et al. (2006): mu_s = %.4g, mu_2 = %.4g, I0 = %g, "
            "grain density %g kg/m^3, bulk density %g kg/m^3. Feed PSD: %s (by volume), "
            "`method classes`, segregation against `%s`, c = %g s^-2, D = %g m^2/s."
            % (os.path.abspath(case), p["width"] * 1e3, p["height"] * 1e3,
               (p["inletEnd"] - p["inletStart"]) * 1e3, p["inletStart"] * 1e3, p["inletSpeed"],
               p["inletSpeed"] * (p["inletEnd"] - p["inletStart"]), p["ventStart"] * 1e3,
               p["muS"], p["mu2"], p["I0"], p["rhoP"], p["rhoBulk"],
               ", ".join("%s mm %.3g" % (_mm(d), f) for d, f in zip(*read_psd(case))),
               p["direction"], p["c"], p["D"]))

        r.add("## Angle of repose")
        r.add()
        r.paragraph(
            "Expected: a static heap stands at atan(mu_s) = %.2f deg; the flowing surface "
            "layer at inertial number I at atan(mu(I)), between that and atan(mu_2) = %.2f deg. "
            "Measured: the alpha = 0.5 line (from the lid down: air trapped under the deposit "
            "does not count) fitted by a straight line over x = %.0f-%.0f mm (%.0f mm beyond "
            "the inlet, %.0f mm before the far wall), once the deposit covers that window."
            % (static, limit, result["window"][0] * 1e3, result["window"][1] * 1e3,
               (result["window"][0] - p["inletEnd"]) * 1e3,
               (p["width"] - result["window"][1]) * 1e3))
        rows = []
        for s in result["times"]:
            f = s["fit"]
            a = s["deposit_alpha"]
            rows.append(["%g" % s["t"], fmt(f[0], "%.2f") if f else "(toe in the window)",
                         fmt(f[3] * 1e3, "%.2f") if f else "-", "%d" % f[4] if f else "-",
                         fmt(a, "%.3f"),
                         fmt(math.degrees(math.atan(a * p["muS"])), "%.1f")
                         if np.isfinite(a) else "-"])
        r.table(["t [s]", "heap angle [deg]", "RMS about the line [mm]", "columns",
                 "mean alpha of the deposit", "atan(alpha mu_s) [deg]"], rows)
        r.paragraph(
            "The deposit's mean alpha (cells with alpha >= 0.05 below the surface in the fit "
            "window) is below 1 where the VOF solution mixed air into the bed (the surges of "
            "the impact, the wave at the far wall): interFoam's mixture viscosity is alpha "
            "rho_s nu_s, so a deposit at alpha holds atan(alpha mu_s) only, the last column.")
        r.figure(figure_angle(result), "heap_angle.png",
                 "Heap angle against time, with the expected band")

        r.add("## Stratification")
        r.add()
        r.paragraph(
            "Fines percolate down through the flowing layer and are deposited first, under the "
            "impact point; coarse grains ride on top to the deposit's far end (Fan et al. "
            "2014). Columns averaged over the new deposit (alpha >= 0.5 between the initial "
            "bed, %g mm, and the surface, weighted by alpha); zones: 'inlet' from the left "
            "wall to a quarter of the run-out (inlet to the deposit's toe) beyond the inlet, "
            "'far end' the run-out's last quarter (the toe: the last column two cells above "
            "the bed, the far wall once the deposit reaches it). Feed fine fraction %.3g."
            % (p["bedHeight"] * 1e3, result["fine_fraction_in"]))
        rows = []
        for s in result["times"]:
            fz, dz = s["fine_zones"], s["dmean_zones"]
            rows.append(["%g" % s["t"], fmt(s["toe"] * 1e3, "%.0f"),
                         fmt(fz["inlet"], "%.4f"), fmt(fz["far end"], "%.4f"),
                         fmt(fz["inlet"] - fz["far end"], "%.4f"),
                         fmt(dz["inlet"] * 1e3, "%.4f"), fmt(dz["far end"] * 1e3, "%.4f")])
        r.table(["t [s]", "toe x [mm]", "fine fraction, inlet", "fine fraction, far end",
                 "difference", "mean d, inlet [mm]", "mean d, far end [mm]"], rows)
        r.figure(figure_maps(result, states), "fine_fraction_maps.png",
                 "Fine fraction of the deposit (blue: fines, red: coarse) with the alpha = 0.5 "
                 "line and the fitted slope")
        r.figure(figure_profiles(result, states), "deposit_profiles.png",
                 "Fine fraction and mean diameter of each column of the deposit against the "
                 "distance from the inlet")
        m = result["mixing"]
        r.table(["t [s]", "granular volume [m^3]", "segregation index"] +
                ["Lacey %s mm" % _mm(d) for d in result["diameters"]],
                [["%g" % m["t_s"][k], "%.6g" % m["granularVolume_m3"][k],
                  "%.4f" % m["segregationIndex"][k]] +
                 ["%.4f" % m["lacey_%smm" % _mm(d)][k] for d in result["diameters"]]
                 for k in range(len(m["t_s"]))])
        r.figure(figure_mixing(result), "mixing.png",
                 "Segregation index (relative standard deviation of dMean) and 1 - Lacey index "
                 "from mixing.dat")

        r.add("## Class volumes against the inflow")
        r.add()
        r.paragraph(
            "mixing.dat's volume of each class in the bin against the PSD fraction times the "
            "grains in the bin at the start (%.6g m^3, well mixed) plus the integrated inlet "
            "flux (alphaPhi0.solid over the inlet, every time step); the terms "
            "that would make them differ, measured by the same bookkeeping: grains carried "
            "out through the vent, classes diffusing through the inlet. Largest relative "
            "residual of the solid's own volume balance over all steps: %.2g."
            % (initial_solid_volume(case), b["solid_residual_max"]))
        rows = []
        for k in range(len(b["t"])):
            for a, d in enumerate(b["diameters"]):
                rows.append(["%g" % b["t"][k], "%s mm" % _mm(d), "%.9g" % b["volume"][k, a],
                             "%.9g" % (b["initial"][k, a] + b["inflow_psd"][k, a]),
                             "%.2e" % b["residual_psd"][k, a],
                             "%.2e" % b["out_atmosphere"][k, a],
                             "%.2e" % b["diffusion_in"][k, a]])
        r.table(["t [s]", "class", "volume in the bin [m^3]",
                 "PSD fraction x (initial + inflow) [m^3]",
                 "relative difference", "out through the vent [m^3]",
                 "diffused in at the inlet [m^3]"], rows)

        cost = read_cost(case)
        if "timeSteps" in cost:
            r.add("## Cost")
            r.add()
            r.paragraph("%s cells, %s rank(s), %s time steps to %s s: interFoam %s s clock "
                        "(%s s CPU); the case (mesh to the last step) %s s of wall time."
                        % (cost.get("cells", "-"), cost.get("ranks", "-"),
                           cost.get("timeSteps", "-"), cost.get("endTime_s", "-"),
                           cost.get("solverClockTime_s", "-"),
                           cost.get("solverExecutionTime_s", "-"),
                           cost.get("caseWallTime_s", "-")))
        r.write()
    return os.path.join(out, "README.md"), folder.notes
