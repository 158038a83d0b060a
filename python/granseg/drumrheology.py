"""Can a mu(I) law hold the drum's flowing layer at its angle? The local
inertial number and stress ratio of the layer through the drum's axis, from
a DEM's or a CFD's depth profile, against mu(I) laws.

Where the flowing layer of a rolling drum is uniform along the surface (at
the middle of the chord of a half-full drum the layer is thickest, so its
thickness and speed do not change along the surface), the momentum balance
of the layer above the depth h, along and across the surface, gives

    tau(h) = g sin(theta) m(h),  p(h) = g cos(theta) m(h),
    m(h) = int_0^h rho_p phi(h') dh'          (the overburden per area),

so the stress ratio tau / p is tan(theta) at every depth, whatever the
rheology. A local law must then give mu(I(h)) = tan(theta) across the layer,
with I = gammaDot d / sqrt(p / rho_p) and gammaDot = -du_t/dh (GDR MiDi
2004, Eur. Phys. J. E 14, 341-365; Jop, Forterre & Pouliquen 2006, Nature
441, 727-730). Measuring u_t(h) and phi(h) in the DEM and evaluating a law
at the I(h) found there says whether that law can hold the DEM's layer at
the DEM's angle, without running a CFD: mu_law(I) < tan(theta_DEM) means the
law lets the layer flow at a lower angle, whatever the solver does.

That assumption is the first check only. The drum's layer is not uniform
at the axis: it accelerates in the upper half of the chord and is
compressed in the lower, and measured stresses show its along-surface
stress gradient and momentum flux carrying about a third of its weight
(axis_budget, on the DEM's contact stress or a CFD run's own stress:
granseg.drumstress), so tau / sigma_n there is about 0.5 where tan(theta)
is 0.7. measured_stress, axis_budget and chord_rheology (the tensor law
along the whole surface) test the law without the assumption.

chute_layer reads a chute DEM's steady layer the same way (its stress ratio
is tan(theta) at every depth too); surface_acceleration estimates the
neglected acceleration at the drum's axis from the DEM's surface speed.

Used by cases/rotatingDrum/rheologyCheck.py; tested in
tests/python/test_granseg.py (DrumRheology) on synthetic Bagnold layers.
"""

import json
import math
import os

import numpy as np

from granseg import bagnold, drumcompare


class RheologyError(ValueError):
    """A profile from which no flowing layer can be read."""


def local_rheology(h, ut, phi, theta_deg, rho_p, d, g=9.81, phi_min=0.3):
    """The flowing layer's local state along one depth profile.

    h [m] depth below the free surface (increasing), ut [m/s] the velocity
    along the surface (downhill positive), phi the solid fraction, theta_deg
    the surface angle, rho_p the grain density, d the grain diameter of the
    inertial number (a number, or one per depth: a local mean diameter).
    Returns a dict of arrays over the depths where the layer flows (ut > 0,
    phi >= phi_min, gammaDot > 0): h, gamma_dot [1/s] (central differences),
    p [Pa] (the overburden, trapezoidal from h[0] with phi extrapolated as
    phi[0] above), I, and the scalar stress ratio tan(theta)."""
    h, ut, phi = (np.asarray(v, dtype=float) for v in (h, ut, phi))
    if not (len(h) == len(ut) == len(phi) and len(h) >= 3):
        raise RheologyError("a depth profile needs h, u_t and phi of one length >= 3")
    if np.any(np.diff(h) <= 0):
        raise RheologyError("depths h must increase")
    cos_t = math.cos(math.radians(theta_deg))
    # overburden per area from the surface (h = 0) down: the first bin's phi
    # from 0 to h[0] (h[0] may be negative: the top bin straddles the surface)
    top = max(h[0], 0.0) * phi[0]
    layers = 0.5 * (phi[1:] + phi[:-1]) * np.diff(h)
    m = rho_p * (top + np.concatenate(([0.0], np.cumsum(layers))))
    p = g * cos_t * m
    gamma = -np.gradient(ut, h)
    flowing = (ut > 0) & (phi >= phi_min) & (gamma > 0) & (p > 0)
    if np.count_nonzero(flowing) < 2:
        raise RheologyError("fewer than 2 depths of the profile flow (u_t > 0, phi >= %g)"
                            % phi_min)
    pf = p[flowing]
    d = np.broadcast_to(np.asarray(d, dtype=float), h.shape)[flowing]
    inertial = gamma[flowing] * d / np.sqrt(pf / rho_p)
    return {"h": h[flowing], "gamma_dot": gamma[flowing], "p": pf, "I": inertial,
            "stress_ratio": math.tan(math.radians(theta_deg))}


def law_mu(law, inertial):
    """mu of a law dict {muS, mu2, I0} (the Jop et al. 2006 law, which the
    partially regularised law equals above its I_N; the layers here lie
    above it) at the inertial numbers given."""
    return bagnold.jop_mu(law["muS"], law["mu2"], law["I0"], np.asarray(inertial, dtype=float))


def law_angle_deficit(law, state):
    """The angle [deg] by which the law, at the layer's own I(h), falls short
    of the layer's angle: theta - atan(mean mu_law(I(h))) (positive: the law
    would let this layer flow at a lower angle), and the mean mu."""
    mu = float(np.mean(law_mu(law, state["I"])))
    theta = math.degrees(math.atan(state["stress_ratio"]))
    return theta - math.degrees(math.atan(mu)), mu


def depth_weighted_I(state):
    """The layer's mean inertial number, each depth weighted by its bin."""
    return float(np.mean(state["I"]))


def _rows(path):
    """The rows of a CSV as dicts (drumcompare.read_csv), its errors as ours."""
    try:
        return drumcompare.read_csv(path)
    except drumcompare.CompareError as e:
        raise RheologyError(str(e))


def chute_layer(run_dir, last, rho_p, d, g=9.81, steady_growth=0.02):
    """A chute DEM's layer (cases/demChute: velocity.csv, bed.csv, run.json)
    averaged over its last `last` seconds of rows: (theta, state, note).

    A steady uniform chute layer has the stress ratio tan(theta) at every
    depth, as the drum's at its axis. velocity.csv gives u and phi in bins
    at heights z above the base; h = depth - z with the mean depth of
    bed.csv over the same rows. The note says whether the layer is steady:
    its mean speed (bed.csv) grows by at most `steady_growth` of itself per
    second (a straight-line fit); one that still accelerates carries less
    than tan(theta), so tan(theta) is an upper bound of its friction."""
    with open(os.path.join(run_dir, "run.json")) as f:
        theta = float(json.load(f)["theta_deg"])
    bed = _rows(os.path.join(run_dir, "bed.csv"))
    vel = _rows(os.path.join(run_dir, "velocity.csv"))
    t_end = max(float(r["t_s"]) for r in bed)
    t0 = t_end - last
    rows = [r for r in bed if float(r["t_s"]) >= t0 - 1e-9]
    if len(rows) < 2:
        raise RheologyError("%s: fewer than 2 bed.csv rows in its last %g s" % (run_dir, last))
    depth = float(np.mean([float(r["depth_m"]) for r in rows]))
    times = np.array([float(r["t_s"]) for r in rows])
    u_mean = np.array([float(r["u_mean_m_s"]) for r in rows])
    growth = float(np.polyfit(times, u_mean, 1)[0] / np.mean(u_mean))
    sel = [r for r in vel if float(r["t_s"]) >= t0 - 1e-9]
    z = np.array(sorted(set(float(r["z_m"]) for r in sel)))
    ut = np.array([np.mean([float(r["u_m_s"]) for r in sel if float(r["z_m"]) == zi])
                   for zi in z])
    phi = np.array([np.mean([float(r["solid_fraction"]) for r in sel if float(r["z_m"]) == zi])
                    for zi in z])
    h = depth - z
    order = np.argsort(h)
    keep = h[order] >= -1e-3
    state = local_rheology(h[order][keep], ut[order][keep], phi[order][keep], theta, rho_p, d, g)
    if abs(growth) <= steady_growth:
        verdict = "steady"
    elif growth > 0:
        verdict = "accelerating: tan(theta) is an upper bound"
    else:
        verdict = "decelerating"
    note = ("%.1f mm deep, mean speed %+.1f %%/s over t = %g-%g s: %s"
            % (1e3 * depth, 100 * growth, t0, t_end, verdict))
    # the measured contact stress (Allrun -stress: stress.csv), as a check
    # of the drum's measurement: tan(theta) in a steady uniform layer. Its
    # interior only: 1 mm below the surface to 1 mm above the base
    path = os.path.join(run_dir, "stress.csv")
    if os.path.isfile(path):
        rows = [r for r in _rows(path) if float(r["t_s"]) >= t0 - 1e-9
                and 1e-3 <= depth - float(r["z_m"]) <= depth - 1e-3]
        if rows:
            sn = np.array([float(r["sigma_n_Pa"]) for r in rows])
            ta = np.array([float(r["tau_Pa"]) for r in rows])
            zs = np.array([float(r["z_m"]) for r in rows])
            ratios = [float(np.sum(ta[zs == zi]) / np.sum(sn[zs == zi])) for zi in np.unique(zs)]
            note += ("; measured tau / sigma_n %.3f (%.2f-%.2f over %d depths) against "
                     "tan(theta) %.3f" % (float(np.mean(ratios)), min(ratios), max(ratios),
                                          len(ratios), math.tan(math.radians(theta))))
    return theta, state, note


def surface_acceleration(dem_dir, theta, g=9.81, half_width_mm=3.0):
    """The drum DEM surface's acceleration along the surface at the axis,
    a = u_s du_s/ds from a straight line through surface_velocity.csv over
    |s| <= half_width_mm, and the stress ratio tan(theta) - a/(g cos(theta))
    of a layer accelerating uniformly at a (local_rheology neglects this
    term). None when the file is missing or has fewer than 3 stations
    there."""
    path = os.path.join(dem_dir, "surface_velocity.csv")
    if not os.path.isfile(path):
        return None
    rows = [r for r in _rows(path) if abs(float(r["s_mm"])) <= half_width_mm]
    if len(rows) < 3:
        return None
    s = 1e-3 * np.array([float(r["s_mm"]) for r in rows])
    u = np.array([float(r["u_t_m_s"]) for r in rows])
    slope, u0 = np.polyfit(s, u, 1)
    a = float(u0 * slope)
    ratio = math.tan(math.radians(theta)) - a / (g * math.cos(math.radians(theta)))
    return {"u0": float(u0), "dudx": float(slope), "a": a, "ratio": ratio,
            "half_width_mm": half_width_mm}


def measured_stress(dem_dir, state, rho_p, d):
    """The drum DEM's own stress through the axis (stress_profile.csv of
    cases/demDrum/postProcess.py, dumps with -stress) at the flowing depths
    of `state` (local_rheology of the same DEM's flowing_layer.csv): a dict
    of h, sigma_n [Pa] (on planes parallel to the surface), tau [Pa], the
    measured stress ratio tau / sigma_n, and the inertial number with the
    measured sigma_n instead of the overburden. None when the file is not
    there."""
    path = os.path.join(dem_dir, "stress_profile.csv")
    if not os.path.isfile(path):
        return None
    rows = _rows(path)
    h_s = 1e-3 * np.array([float(r["h_mm"]) for r in rows])
    keep = [int(np.argmin(np.abs(h_s - h))) for h in state["h"]]
    if any(abs(h_s[k] - h) > 1e-6 for k, h in zip(keep, state["h"])):
        raise RheologyError("%s: its depths do not match flowing_layer.csv's" % path)
    sigma_n = np.array([float(rows[k]["sigma_n_Pa"]) for k in keep])
    tau = np.array([float(rows[k]["tau_Pa"]) for k in keep])
    ok = sigma_n > 0
    inertial = np.full(len(keep), np.nan)
    inertial[ok] = state["gamma_dot"][ok] * d / np.sqrt(sigma_n[ok] / rho_p)
    return {"h": state["h"], "sigma_n": sigma_n, "tau": tau,
            "ratio": np.where(ok, tau / np.where(ok, sigma_n, 1.0), np.nan), "I": inertial}


def axis_budget(dem_dir, theta, rho_p, g=9.81, half_width_mm=5.0):
    """The along-surface momentum budget of the drum DEM's layer at the axis,
    from stress_map.csv (cases/demDrum/postProcess.py, dumps with -stress):
    for the layer above each depth h, per unit area of the surface,

        tau(h) = G - S - M,
        G = rho_p g sin(theta) int_0^h phi dh'              (gravity)
        S = d/ds int_0^h sigma_t dh'                        (along-surface stress)
        M = d/ds int_0^h rho_p phi u_t^2 dh' + rho_p phi u_n u_t |_h
                                                            (momentum flux)

    (steady; sigma_t compressive positive; u_n across the surface, into the
    bed; the fluctuations' kinetic stress neglected). d/ds is the slope of a
    straight line through the 2 mm columns within |s| <= half_width_mm (the
    difference of the two columns beside the axis alone changes sign from
    bin to bin); the other values are the means of those two columns. The
    depth integrals run to each bin's centre (its own half included).
    Returns a dict of arrays over h: h, G, S (and its parts S_mean, from the
    in-plane mean stress (sigma_t + sigma_n)/2, and S_difference, from
    (sigma_t - sigma_n)/2), M, tau_budget, tau (measured), sigma_n. None
    when the file is not there."""
    path = os.path.join(dem_dir, "stress_map.csv")
    if not os.path.isfile(path):
        return None
    rows = _rows(path)
    cols = {}
    for r in rows:
        s_mm = float(r["s_mm"])
        if abs(s_mm) <= half_width_mm + 1e-9:
            cols.setdefault(s_mm, {})[float(r["h_mm"])] = r
    if len(cols) < 2:
        raise RheologyError("%s: fewer than 2 columns within %g mm of the axis"
                            % (path, half_width_mm))
    hs = sorted(set.intersection(*[set(c) for c in cols.values()]))
    if len(hs) < 3:
        raise RheologyError("%s: fewer than 3 depths in every column near the axis" % path)
    s_cols = np.array(sorted(cols))
    beside = [sc for sc in s_cols if abs(abs(sc) - np.min(np.abs(s_cols))) < 1e-9]
    h = 1e-3 * np.array(hs)
    dh = np.diff(h).min()

    def col(sc, key):
        return np.nan_to_num(np.array([float(cols[sc][k][key]) for k in hs]))

    def down_to_centre(f):   # int_0^h f over the bins above, half of its own
        return (np.cumsum(f) - 0.5 * f) * dh

    def slope(values):       # d/ds at each depth: a straight line across the columns
        return np.polyfit(1e-3 * s_cols, np.array(values), 1)[0]

    P = [down_to_centre(col(sc, "sigma_t_Pa")) for sc in s_cols]
    # S split into the in-plane mean stress's part and the normal-stress
    # difference's: sigma_t = (sigma_t + sigma_n)/2 + (sigma_t - sigma_n)/2
    P_mean = [down_to_centre(0.5 * (col(sc, "sigma_t_Pa") + col(sc, "sigma_n_Pa")))
              for sc in s_cols]
    F = [down_to_centre(rho_p * col(sc, "solid_fraction") * col(sc, "u_t_m_s") ** 2)
         for sc in s_cols]

    def beside_mean(f):
        return np.mean([f(sc) for sc in beside], axis=0)
    phi_c = beside_mean(lambda sc: col(sc, "solid_fraction"))
    G = rho_p * g * math.sin(math.radians(theta)) * down_to_centre(phi_c)
    S = slope(P)
    M = slope(F) + rho_p * beside_mean(lambda sc: col(sc, "solid_fraction")
                                       * col(sc, "u_n_m_s") * col(sc, "u_t_m_s"))
    tau = beside_mean(lambda sc: col(sc, "tau_Pa"))
    sigma_n = beside_mean(lambda sc: col(sc, "sigma_n_Pa"))
    S_mean = slope(P_mean)
    return {"h": h, "G": G, "S": S, "S_mean": S_mean, "S_difference": S - S_mean, "M": M,
            "tau_budget": G - S - M, "tau": tau, "sigma_n": sigma_n,
            "half_width_mm": half_width_mm, "columns": len(s_cols)}


def budget_shares(budget, h_low=3e-3, h_high=10.5e-3):
    """The depth means over h_low < h < h_high of an axis_budget's terms as
    shares of the weight G: tau, S (S_mean, S_difference), M, the residual
    (G - S - M - tau) / G, and tau / sigma_n."""
    keep = (budget["h"] > h_low) & (budget["h"] < h_high)
    if not np.any(keep):
        raise RheologyError("no budget depth within %g-%g mm" % (1e3 * h_low, 1e3 * h_high))
    G = budget["G"][keep]
    out = dict((key, float(np.mean(budget[key][keep] / G)))
               for key in ("tau", "S", "S_mean", "S_difference", "M"))
    out["residual"] = float(np.mean((budget["tau_budget"][keep] - budget["tau"][keep]) / G))
    out["tau_over_sigma_n"] = float(np.mean(budget["tau"][keep] / budget["sigma_n"][keep]))
    return out


def chord_rheology(dem_dir, laws, rho_p, d, min_speed=0.02, phi_min=0.3):
    """The drum DEM's flowing layer along the whole surface against mu(I)
    laws, in tensor form (Jop, Forterre & Pouliquen 2006): per 2 mm column of
    stress_map.csv, over its flowing depths (h >= 1 mm, u_t > min_speed,
    phi >= phi_min), the sigma_n-weighted means of

    - tau / sigma_n, the stress ratio on planes parallel to the mean surface
      (what a uniform layer's balance gives);
    - mu = |dev sigma| / p of the in-plane stress, sqrt(((sigma_t -
      sigma_n)/2)^2 + tau^2) / ((sigma_t + sigma_n)/2), which the tensor law
      compares with mu(I);
    - each law's mu(I) with I = gammaDot d / sqrt(p / rho_p) and gammaDot =
      sqrt(2 D:D) of the in-plane strain rate (central differences over the
      neighbouring bins along and across the surface).

    Returns a list of dicts (s_mm, depths, tau_over_sigma_n, mu, I, and
    law_mu: one value per law), or None when the file is not there."""
    path = os.path.join(dem_dir, "stress_map.csv")
    if not os.path.isfile(path):
        return None
    grid = {}
    for r in _rows(path):
        grid[(float(r["s_mm"]), float(r["h_mm"]))] = r

    def v(s, h, key):
        r = grid.get((s, h))
        if r is None or r[key] in ("nan", ""):
            return float("nan")
        return float(r[key])
    S = sorted(set(k[0] for k in grid))
    H = sorted(set(k[1] for k in grid))
    out = []
    for i in range(1, len(S) - 1):
        s0, sm, sp = S[i], S[i - 1], S[i + 1]
        acc = {"w": 0.0, "ts": 0.0, "mu": 0.0, "I": 0.0, "laws": np.zeros(len(laws)), "n": 0}
        for j in range(1, len(H) - 1):
            h = H[j]
            ut, phi = v(s0, h, "u_t_m_s"), v(s0, h, "solid_fraction")
            sn, st, ta = v(s0, h, "sigma_n_Pa"), v(s0, h, "sigma_t_Pa"), v(s0, h, "tau_Pa")
            if not (h >= 1.0 and ut > min_speed and phi >= phi_min and sn > 0 and st > 0):
                continue
            dh = 1e-3 * (H[j + 1] - H[j - 1])
            ds = 1e-3 * (sp - sm)
            dut_dh = (v(s0, H[j + 1], "u_t_m_s") - v(s0, H[j - 1], "u_t_m_s")) / dh
            dun_dh = (v(s0, H[j + 1], "u_n_m_s") - v(s0, H[j - 1], "u_n_m_s")) / dh
            dut_ds = (v(sp, h, "u_t_m_s") - v(sm, h, "u_t_m_s")) / ds
            dun_ds = (v(sp, h, "u_n_m_s") - v(sm, h, "u_n_m_s")) / ds
            if not np.all(np.isfinite([dut_dh, dun_dh, dut_ds, dun_ds])):
                continue
            dtn = 0.5 * (dut_dh + dun_ds)
            gamma = math.sqrt(2.0 * (dut_ds ** 2 + dun_dh ** 2 + 2.0 * dtn ** 2))
            p = 0.5 * (st + sn)
            mu = math.sqrt((0.5 * (st - sn)) ** 2 + ta ** 2) / p
            inertial = gamma * d / math.sqrt(p / rho_p)
            acc["w"] += sn
            acc["ts"] += ta
            acc["mu"] += mu * sn
            acc["I"] += inertial * sn
            acc["laws"] += sn * np.array([float(law_mu(law, inertial)) for _, law in laws])
            acc["n"] += 1
        if acc["n"] >= 2:
            w = acc["w"]
            out.append({"s_mm": s0, "depths": acc["n"], "tau_over_sigma_n": acc["ts"] / w,
                        "mu": acc["mu"] / w, "I": acc["I"] / w, "law_mu": acc["laws"] / w})
    return out


def bed_friction(dem_dir, omega, h_min_mm=12.0, phi_min=0.45, rigid_tolerance=0.15):
    """The stress invariant mu = |dev sigma| / p in the drum DEM's bed that
    turns with the drum, from stress_map.csv: the bins deeper than h_min_mm
    whose speed is within rigid_tolerance of omega r (r the distance from
    the drum's axis, taken as sqrt(s^2 + h^2): the mean surface passes
    through the axis of a half-full drum), solid fraction >= phi_min and
    p > 20 Pa. Returns {bins, median, p90, max, mu: the array}, or None
    when the file is not there or no bin qualifies."""
    path = os.path.join(dem_dir, "stress_map.csv")
    if not os.path.isfile(path):
        return None
    rows = _rows(path)

    def col(key):
        return np.array([float(r[key]) if r[key] not in ("nan", "") else np.nan for r in rows])
    s, h = col("s_mm"), col("h_mm")
    st, sn, tau = col("sigma_t_Pa"), col("sigma_n_Pa"), col("tau_Pa")
    speed = np.hypot(col("u_t_m_s"), col("u_n_m_s"))
    rigid = abs(omega) * 1e-3 * np.hypot(s, h)
    p = 0.5 * (st + sn)
    with np.errstate(invalid="ignore"):
        bed = ((h > h_min_mm) & (col("solid_fraction") >= phi_min) & (p > 20.0)
               & (np.abs(speed - rigid) < rigid_tolerance * rigid + 0.005))
    if not np.any(bed):
        return None
    mu = np.sqrt((0.5 * (st[bed] - sn[bed])) ** 2 + tau[bed] ** 2) / p[bed]
    return {"bins": int(np.count_nonzero(bed)), "median": float(np.median(mu)),
            "p90": float(np.percentile(mu, 90)), "max": float(np.max(mu)), "mu": mu}
