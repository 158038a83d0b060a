"""Post-processing of cases/rotatingDrum runs: the flow observables.

What the case writes, read back (and, set_wall_velocity, the wall's
velocity it runs with):
  0/C, 0/V                    cell centres and volumes (postProcess
                              -funcs '(writeCellCentres writeCellVolumes)')
  <t>/alpha.solid, <t>/U      ascii fields at the write times
  postProcessing/solidVolume/<t0>/volFieldValue.dat  granular volume
  postProcessing/bedSpeed/<t0>/volFieldValue.dat     alpha-weighted mean |U|
  postProcessing/cost.dat, log.interFoam             the run's cost
  constant/drumParameters (+ runVariant)

Frame (drumParameters): axis along y through the origin, fields in the x-z
plane. The surface frame of a fitted free surface: t, the unit vector along
the surface pointing downhill; n, the unit normal pointing into the air;
s, the distance along t from the foot of the perpendicular from the axis;
h, the depth below the fitted surface along -n.

Observables of one snapshot (analyse):
  angle      dynamic angle of repose [deg]: the alpha = 0.5 iso-line (points
             where alpha, linearly interpolated on the Delaunay triangulation
             of the cell centres, crosses 0.5 along a triangle edge) within
             |x| < 0.6 R, fitted by a straight line (orthogonal least
             squares, points farther than 3 median distances dropped, once);
             positive when the surface rises towards -x (the side where the
             wall moves up for omega > 0 about +y)
  profiles   along normals to the fitted surface at stations s_k: alpha and
             the tangential velocity u_t = U.t, interpolated linearly on the
             same triangulation, at depths h every 0.1 mm
  surface    at each station the local surface depth h_s (alpha = 0.5 on
             the normal), the surface speed u_t(h_s) and the flowing-layer
             thickness delta = h_0 - h_s, h_0 the first depth below h_s
             where u_t crosses zero (downhill flow above, the bed carried
             uphill by the wall below)

Used by cases/rotatingDrum/makeReport.py and tests/cases/rotatingDrum.
"""

import glob
import math
import os

import numpy as np

from granseg import foamcase, foamdict, runcase

PARAMETERS = ("R", "omega", "gMag", "tilt", "gx", "gz", "law", "muS", "mu2", "I0", "gammaDotMin",
              "rhoP", "rhoBulk", "d", "nuMax", "pAmbient", "endTime", "maxCo",
              "maxAlphaCo")
SOLID = 0.5            # alpha of the free surface and of a 'bed' cell
FIT_HALF_WIDTH = 0.6   # the surface is fitted within |x| < 0.6 R
DEPTH_STEP = 1e-4      # sampling step along the normals [m]


def read_parameters(case):
    """constant/drumParameters as OpenFOAM reads it (with Allrun's
    runVariant, which it includes); lengths of the geometry in mm there,
    here R_m [m] added."""
    path = os.path.join(case, "constant", "drumParameters")
    params = foamdict.require(foamdict.read(path), PARAMETERS, path)
    params["R_m"] = 1e-3 * float(params["R"])
    return params


# ------------------------------------------------------------------ fields

class Mesh(object):
    """Cell centres (x, z) [m], volumes [m^3] and their triangulation."""

    def __init__(self, x, z, V):
        import matplotlib.tri as mtri
        self.x = np.asarray(x, dtype=float)
        self.z = np.asarray(z, dtype=float)
        self.V = np.asarray(V, dtype=float)
        if not (len(self.x) == len(self.z) == len(self.V)):
            raise ValueError("cell centres and volumes differ in length")
        self.tri = mtri.Triangulation(self.x, self.z)

    @classmethod
    def read(cls, case):
        """From 0/C and 0/V (writeCellCentres, writeCellVolumes)."""
        c = foamcase.read_field(case, "0", "C")
        V = foamcase.read_field(case, "0", "V")
        if len(V) != len(c):
            raise ValueError("%s: 0/C and 0/V differ in length" % case)
        return cls(c[:, 0], c[:, 2], V)

    def interpolator(self, values):
        import matplotlib.tri as mtri
        return mtri.LinearTriInterpolator(self.tri, values)


def write_times(case, t_min=0.0):
    """The case's time folders with U and alpha.solid from t_min on:
    [(t, name)] (time 0 included when t_min <= 0)."""
    out = []
    for t, path in foamcase.time_dirs(case):
        if t < t_min - 1e-12:
            continue
        if all(os.path.isfile(os.path.join(path, f)) for f in ("U", "alpha.solid")):
            out.append((t, os.path.basename(path)))
    return out


def read_snapshot(case, name):
    """(alpha, U) of a time folder: alpha (n,), U (n, 3); a uniform field
    (the start at rest) is expanded by the caller."""
    alpha = foamcase.read_field(case, name, "alpha.solid")
    U = foamcase.read_field(case, name, "U")
    return alpha, U


def expand(values, n):
    """A uniform field as read_internal_field returns it (one row) repeated
    to n cells; a nonuniform one unchanged."""
    if len(values) == 1 and n != 1:
        return np.repeat(values, n, axis=0)
    return values


# ------------------------------------------------------------------ wall

def rigid_velocity(omega, x, z):
    """omega x r for the rotation omega [rad/s] about +y: (omega z, 0,
    -omega x) at the points (x, z); (n, 3)."""
    return np.column_stack((omega * np.asarray(z), np.zeros(len(x)), -omega * np.asarray(x)))


def set_wall_velocity(case, time="0"):
    """Write the rigid rotation omega x r (drumParameters' omega) into the
    'value' of the wall patch of TIME/U, at the wall's face centres (TIME/C,
    postProcess -func writeCellCentres). Returns (faces, largest speed).

    The wall is a staircase of cell faces; OpenFOAM's rotatingWallVelocity
    keeps only the velocity component along each face, which makes the
    risers move at omega R while the treads near z = 0 stand still. Here
    every face moves with the drum, as a rigid wall would: the flux through
    a face, (omega x r).S_f, is what the staircase's deviation from the
    circle lets through; it sums to zero over the wall (omega x r is
    divergence-free), so the drum stays closed."""
    params = read_parameters(case)
    centres = foamcase.read_patch_value(os.path.join(case, time, "C"), "wall")
    if centres.ndim != 2 or len(centres) < 2:
        raise ValueError("%s/%s/C: no face centres of the wall patch" % (case, time))
    U = rigid_velocity(float(params["omega"]), centres[:, 0], centres[:, 2])
    foamcase.write_patch_value(os.path.join(case, time, "U"), "wall", "vector", U)
    return len(U), float(np.max(np.linalg.norm(U, axis=1)))


# ------------------------------------------------------------------ surface

def iso_points(mesh, alpha, level=SOLID):
    """Points (x, z) where alpha crosses level along the edges of the
    triangulation of the cell centres."""
    edges = mesh.tri.edges
    a0 = alpha[edges[:, 0]] - level
    a1 = alpha[edges[:, 1]] - level
    cross = a0 * a1 < 0
    e = edges[cross]
    f = (a0[cross] / (a0[cross] - a1[cross]))[:, None]
    p0 = np.column_stack((mesh.x[e[:, 0]], mesh.z[e[:, 0]]))
    p1 = np.column_stack((mesh.x[e[:, 1]], mesh.z[e[:, 1]]))
    return p0 + f * (p1 - p0)


class Surface(object):
    """A straight free surface: a point on it, its downhill tangent t and
    its normal n into the air (both unit vectors in (x, z))."""

    def __init__(self, point, t):
        t = np.asarray(t, dtype=float)
        t = t / np.linalg.norm(t)
        if t[1] > 0 or (t[1] == 0 and t[0] < 0):
            t = -t          # downhill (z decreasing; +x when level)
        self.t = t
        self.n = np.array([-t[1], t[0]])
        if self.n[1] < 0:
            self.n = -self.n
        # the foot of the perpendicular from the axis
        point = np.asarray(point, dtype=float)
        self.origin = point - np.dot(point, self.t) * self.t

    @property
    def angle(self):
        """Inclination [deg], positive when the surface rises towards -x."""
        return math.degrees(math.atan2(-self.t[1], self.t[0]))

    def coordinates(self, x, z):
        """(s, h) of points: along t from the origin, depth below the line."""
        r = np.column_stack((x, z)) - self.origin
        return r @ self.t, -(r @ self.n)

    def point(self, s, h):
        """(x, z) of surface coordinates s, h (arrays of equal shape)."""
        p = self.origin[None, :] + np.outer(s, self.t) - np.outer(h, self.n)
        return p[:, 0], p[:, 1]


def fit_surface(points, R, half_width=FIT_HALF_WIDTH):
    """Orthogonal least-squares line through the iso-line points with
    |x| < half_width R; points farther from it than 3 times the median
    distance (and 0.5 mm) are dropped once and the line refitted.
    Returns (Surface, rms distance [m], points used); ValueError with too
    few points."""
    p = points[np.abs(points[:, 0]) < half_width * R]
    if len(p) < 5:
        raise ValueError("only %d alpha = %g points within |x| < %g R: no free surface"
                         % (len(p), SOLID, half_width))

    def line(q):
        centre = q.mean(axis=0)
        _, _, vt = np.linalg.svd(q - centre)
        return centre, vt[0]

    centre, t = line(p)
    normal = np.array([-t[1], t[0]])
    dist = np.abs((p - centre) @ normal)
    keep = dist <= max(3 * np.median(dist), 5e-4)
    if keep.sum() >= 5 and not keep.all():
        p = p[keep]
        centre, t = line(p)
        normal = np.array([-t[1], t[0]])
        dist = np.abs((p - centre) @ normal)
    return Surface(centre, t), float(np.sqrt(np.mean(dist ** 2))), len(p)


def chord_half_length(surface, R):
    """Half the length of the fitted line inside the drum."""
    a = np.linalg.norm(surface.origin)
    return math.sqrt(max(R * R - a * a, 0.0))


# ------------------------------------------------------------------ profiles

def normal_profiles(mesh, alpha, U, surface, stations, depth_range):
    """alpha and u_t = U.t along the normals at stations s (1D array) for
    depths h = depth_range[0] .. depth_range[1] every DEPTH_STEP: (h,
    alpha[s, h], u_t[s, h]); NaN outside the triangulation."""
    h = np.arange(depth_range[0], depth_range[1] + 0.5 * DEPTH_STEP, DEPTH_STEP)
    S, H = np.meshgrid(stations, h, indexing="ij")
    x, z = surface.point(S.ravel(), H.ravel())
    ut = U[:, 0] * surface.t[0] + U[:, 2] * surface.t[1]
    a = np.ma.filled(mesh.interpolator(alpha)(x, z), np.nan).reshape(S.shape)
    u = np.ma.filled(mesh.interpolator(ut)(x, z), np.nan).reshape(S.shape)
    return h, a, u


def first_crossing(h, values, level, start=0):
    """The first h (linear interpolation) from index start on where values
    cross level (from either side); None when they do not."""
    v = values - level
    for i in range(start, len(h) - 1):
        if not (np.isfinite(v[i]) and np.isfinite(v[i + 1])):
            continue
        if v[i] == 0:
            return h[i]
        if v[i] * v[i + 1] < 0:
            return h[i] + (h[i + 1] - h[i]) * v[i] / (v[i] - v[i + 1])
    return None


def surface_flow(h, alpha, ut):
    """Local surface depth h_s (alpha = 0.5 from the air down), the surface
    speed u_t(h_s) and the flowing layer delta (u_t = 0 below h_s minus
    h_s) on one normal; None for what is not found."""
    hs = None
    for i in range(len(h) - 1):
        if np.isfinite(alpha[i]) and np.isfinite(alpha[i + 1]) \
           and alpha[i] < SOLID <= alpha[i + 1]:
            hs = h[i] + (h[i + 1] - h[i]) * (SOLID - alpha[i]) / (alpha[i + 1] - alpha[i])
            break
    if hs is None:
        return None, None, None
    i = int(np.searchsorted(h, hs))
    us = float(np.interp(hs, h[np.isfinite(ut)], ut[np.isfinite(ut)]))
    h0 = first_crossing(h, ut, 0.0, start=i) if us > 0 else None
    return hs, us, (h0 - hs) if h0 is not None else None


def analyse(mesh, alpha, U, R, stations=None):
    """The observables of one snapshot (see the module's description):
    dict with angle_deg, fit_rms_m, fit_points, surface (Surface),
    stations s [m], h_s, u_s, delta [m, m/s, m] per station (NaN where not
    found), and the normal profiles (h, alpha, u_t)."""
    surface, rms, used = fit_surface(iso_points(mesh, alpha), R)
    half = chord_half_length(surface, R)
    if stations is None:
        stations = np.linspace(-0.8 * half, 0.8 * half, 17)
    h, a, u = normal_profiles(mesh, alpha, U, surface, stations, (-0.3 * R, 1.2 * R))
    hs, us, delta = (np.full(len(stations), np.nan) for _ in range(3))
    for k in range(len(stations)):
        r = surface_flow(h, a[k], u[k])
        hs[k], us[k], delta[k] = (np.nan if v is None else v for v in r)
    return {"angle_deg": surface.angle, "fit_rms_m": rms, "fit_points": used,
            "surface": surface, "stations": np.asarray(stations), "h_s": hs,
            "u_s": us, "delta": delta, "h": h, "alpha_profiles": a, "ut_profiles": u}


def analyse_run(case, t_min, mesh=None, stations=None):
    """analyse() for every write time from t_min on, with the stations of
    the first one's chord kept for all (so that they can be averaged):
    (mesh, [(t, result)])."""
    params = read_parameters(case)
    mesh = mesh or Mesh.read(case)
    out = []
    for t, name in write_times(case, t_min):
        alpha, U = read_snapshot(case, name)
        n = len(mesh.x)
        alpha, U = expand(alpha, n), expand(U, n)
        r = analyse(mesh, alpha, U, params["R_m"], stations)
        stations = r["stations"]
        out.append((t, r))
    return mesh, out


def average(results, key):
    """Mean, sample standard deviation and count over snapshots of a
    per-station array of analyse() (NaN left out; NaN where fewer than one,
    respectively two, values exist)."""
    a = np.array([r[key] for _, r in results], dtype=float)
    finite = np.isfinite(a)
    count = finite.sum(axis=0)
    total = np.where(finite, a, 0.0).sum(axis=0)
    mean = np.full(a.shape[1:], np.nan)
    np.divide(total, count, out=mean, where=count > 0)
    dev2 = np.where(finite, (a - mean) ** 2, 0.0).sum(axis=0)
    std = np.full(a.shape[1:], np.nan)
    np.divide(dev2, count - 1, out=std, where=count > 1)
    return mean, np.sqrt(std), count


# ------------------------------------------------------------------ at rest

def creep_bound(params):
    """The largest speed [m/s] a bed held by the regularised mu(I) may
    creep at in the tilted drum at rest.

    Below the yield stress the muI viscosity is min(mu p / (rho_b
    gammaDot_r), nuMax) with gammaDot_r >= gammaDotMin: the static bed is a
    very viscous fluid. Capped at nuMax (everywhere deeper than about 1 mm
    for the default 1 m^2/s), it is a Newtonian fluid of viscosity nuMax
    driven by the downslope gravity g sin(tilt); a layer of depth R flows
    at most at its film speed g sin(tilt) R^2 / (2 nuMax). (Where the cap
    does not act the shear rate is below (tan(tilt)/mu) gammaDotMin, a
    further R gammaDotMin = 2.5e-5 m/s, added.)"""
    g = float(params["gMag"])
    tilt = math.radians(float(params["tilt"]))
    R = params["R_m"]
    gamma_min = float(params.get("gammaDotMin", 1e-3))
    return g * math.sin(tilt) * R * R / (2.0 * float(params["nuMax"])) + R * gamma_min


def bed_speed_statistics(mesh, alpha, U):
    """Max and alpha-weighted mean |U| of the bed cells (alpha > 0.5)."""
    speed = np.linalg.norm(U, axis=1)
    bed = alpha > SOLID
    if not bed.any():
        return float("nan"), float("nan")
    w = alpha[bed] * mesh.V[bed]
    return float(speed[bed].max()), float(np.sum(w * speed[bed]) / np.sum(w))


# ------------------------------------------------------------------ series

def read_series(case, name):
    """postProcessing/<name>/<t0>/*.dat of a volFieldValue: (t, value) arrays
    (restarts: a later file replaces the rows from its first time on), or
    None."""
    t, v = [], []
    for _, folder in foamcase.time_dirs(os.path.join(case, "postProcessing", name)):
        for f in sorted(glob.glob(os.path.join(folder, "*.dat"))):
            rows = [line.split() for line in open(f)
                    if line.strip() and not line.startswith("#")]
            if not rows:
                continue
            first = float(rows[0][0])
            keep = [i for i in range(len(t)) if t[i] < first]
            t = [t[i] for i in keep] + [float(r[0]) for r in rows]
            v = [v[i] for i in keep] + [float(r[1]) for r in rows]
    if not t:
        return None
    return np.array(t), np.array(v)


def wall_inflow(case):
    """The granular volume that entered through the wall up to each time
    step [m^3]: minus the time integral of postProcessing/wallSolidFlux
    (the wall's sum of alphaPhi0.solid, positive outwards, the flux of the
    step that ends at each row's time). (t, volume) arrays, or None."""
    series = read_series(case, "wallSolidFlux")
    if series is None:
        return None
    t, flux = series
    start = foamcase.time_dirs(os.path.join(case, "postProcessing", "wallSolidFlux"))[0][0]
    dt = np.diff(np.concatenate(([float(start)], t)))
    return t, -np.cumsum(flux * dt)


def read_cost(case):
    """postProcessing/cost.dat (key -> text) and, from log.interFoam, the
    time steps' sizes and the solver's clock (runcase.case_cost), and
    whether muI ran on the pressure field."""
    cost, text = runcase.case_cost(case)
    if text is not None:
        cost["muISelected"] = "Selecting viscosityModel muI" in text
        cost["muIPressure"] = "granular pressure p - pRef from field p" in text
    return cost


def centre_index(stations):
    """The station nearest s = 0 (the foot of the perpendicular from the
    axis: the middle of the flowing layer)."""
    return int(np.argmin(np.abs(stations)))


def _write_csv(path, header, rows):
    with open(path + ".tmp", "w") as f:
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join(r) + "\n")
    os.replace(path + ".tmp", path)


def _cost_section(rep, case):
    from granseg.report import fmt
    cost = read_cost(case)
    if not cost:
        return cost
    rows = []
    for key, label in (("cells", "cells"), ("ranks", "ranks"), ("maxCo", "maxCo = maxAlphaCo"),
                       ("endTime_s", "simulated time [s]"), ("timeSteps", "time steps"),
                       ("dtMedian_s", "median time step [s]"), ("dtMin_s", "smallest [s]"),
                       ("dtMax_s", "largest [s]"),
                       ("solverClockTime_s", "interFoam clock time [s]"),
                       ("caseWallTime_s", "case wall time, mesh to reconstruct [s]")):
        if key in cost:
            rows.append((label, fmt(cost[key]) if isinstance(cost[key], float) else cost[key]))
    rep.add("## Cost")
    rep.add()
    rep.table(("", "value"), rows)
    return cost


def _rest_report(rep, case, params, mesh, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from granseg.report import fmt
    bound = creep_bound(params)
    rows, ts, umax, umean = [], [], [], []
    for t, name in write_times(case):
        alpha, U = read_snapshot(case, name)
        alpha, U = expand(alpha, len(mesh.x)), expand(U, len(mesh.x))
        m, a = bed_speed_statistics(mesh, alpha, U)
        ts.append(t)
        umax.append(m)
        umean.append(a)
        rows.append((fmt(t), fmt(m, "%.3e"), fmt(a, "%.3e")))
    if not ts:
        raise ValueError("%s: no write times with U and alpha.solid" % case)
    tilt = float(params["tilt"])
    below = math.tan(math.radians(tilt)) < float(params["muS"])
    held = umax[-1] <= bound
    rep.paragraph("The drum at rest (omega = 0), gravity tilted by %s deg about y: "
                  "tan(tilt) = %s against mu_s = %s (%s). The regularised mu(I) viscosity "
                  "lets a bed below its yield stress creep at most at %s m/s "
                  "(granseg.drum.creep_bound: g sin(tilt) R^2 / (2 nuMax) + R gammaDotMin, "
                  "nuMax = %s m^2/s)."
                  % (fmt(tilt), fmt(math.tan(math.radians(tilt))), fmt(params["muS"]),
                     "below the yield angle: the bed must stay at rest" if below
                     else "above the yield angle: the bed must flow",
                     fmt(bound, "%.2e"), fmt(params["nuMax"])))
    rep.table(("t [s]", "max |U| in the bed [m/s]", "mean |U| in the bed [m/s]"), rows)
    rep.paragraph("At t = %s s: max |U| = %s m/s, %s the bound: %s."
                  % (fmt(ts[-1]), fmt(umax[-1], "%.3e"), "within" if held else "above",
                     "the bed is held at rest" if held else "the bed moves"))
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.semilogy(ts[1:], umax[1:], "o-", label="max |U| (alpha > 0.5)")
    ax.semilogy(ts[1:], umean[1:], "s-", label="mean |U| (alpha > 0.5)")
    ax.axhline(bound, color="k", ls="--", label="creep bound")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("speed [m/s]")
    ax.legend()
    rep.figure(fig, "rest_speed.png", "Bed speed of the tilted drum at rest")
    _write_csv(os.path.join(out, "observables.csv"), ("key", "value"),
               [("tilt_deg", repr(tilt)), ("creepBound_m_s", repr(bound)),
                ("maxBedSpeed_m_s", repr(umax[-1])), ("meanBedSpeed_m_s", repr(umean[-1])),
                ("time_s", repr(ts[-1])), ("heldAtRest", "yes" if held else "no")])


def _snapshot_figure(rep, mesh, case, name, result, R):
    import matplotlib.pyplot as plt
    alpha, U = read_snapshot(case, name)
    alpha, U = expand(alpha, len(mesh.x)), expand(U, len(mesh.x))
    fig, ax = plt.subplots(figsize=(5.5, 5))
    pc = ax.tripcolor(mesh.tri, alpha, shading="gouraud", cmap="YlOrBr", vmin=0, vmax=1)
    fig.colorbar(pc, ax=ax, label="alpha.solid")
    step = max(1, len(mesh.x) // 600)
    sel = np.arange(0, len(mesh.x), step)
    sel = sel[alpha[sel] > SOLID]
    ax.quiver(mesh.x[sel], mesh.z[sel], U[sel, 0], U[sel, 2], scale=4, width=0.003)
    surface = result["surface"]
    half = chord_half_length(surface, R)
    x, z = surface.point(np.array([-half, half]), np.zeros(2))
    ax.plot(x, z, "b-", lw=1.5, label="fitted surface, %.1f deg" % result["angle_deg"])
    ax.axvline(-FIT_HALF_WIDTH * R, color="b", ls=":", lw=0.8)
    ax.axvline(FIT_HALF_WIDTH * R, color="b", ls=":", lw=0.8)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]")
    ax.legend(loc="upper right", fontsize=8)
    rep.figure(fig, "snapshot.png",
               "alpha.solid and the bed's velocity at t = %s s (seen from -y: x to the right; "
               "the drum turns clockwise in this view, counter-clockwise seen from +y)" % name)


def _rotating_report(rep, case, params, mesh, out, t_from):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from granseg.report import fmt
    R = params["R_m"]
    times = write_times(case, 0.0)
    if len(times) < 2:
        raise ValueError("%s: fewer than two write times" % case)
    t_end = times[-1][0]
    # every write time after the start, for the histories
    _, history = analyse_run(case, 1e-9, mesh)
    if not history:
        raise ValueError("%s: no write time after 0" % case)
    window = [(t, r) for t, r in history if t >= t_from - 1e-9]
    if not window:
        raise ValueError("%s: no write time at or after --from %g s" % (case, t_from))
    # the averages on the stations of the window's first snapshot
    _, window = analyse_run(case, t_from, mesh)
    angles = np.array([r["angle_deg"] for _, r in window])
    stations = window[0][1]["stations"]
    k0 = centre_index(stations)
    us_m, us_s, _ = average(window, "u_s")
    de_m, de_s, de_n = average(window, "delta")
    hs_m, _, _ = average(window, "h_s")
    omega = float(params["omega"])
    period = 2 * math.pi / abs(omega) if omega else float("nan")

    rep.add("## Observables (t = %s .. %s s, %d snapshots)"
            % (fmt(t_from), fmt(t_end), len(window)))
    rep.add()
    rows = [("dynamic angle of repose [deg]", fmt(angles.mean(), "%.2f"),
             fmt(angles.std(ddof=1) if len(angles) > 1 else float("nan"), "%.2f")),
            ("surface speed at the centre station [m/s]", fmt(us_m[k0], "%.4f"),
             fmt(us_s[k0], "%.4f")),
            ("largest station surface speed [m/s]", fmt(np.nanmax(us_m), "%.4f"), ""),
            ("flowing-layer thickness at the centre [mm]", fmt(1e3 * de_m[k0], "%.2f"),
             fmt(1e3 * de_s[k0], "%.2f")),
            ("wall speed omega R [m/s]", fmt(abs(omega) * R, "%.4f"), "")]
    rep.table(("", "mean", "std over snapshots"), rows)
    rep.paragraph("Angle: the alpha = 0.5 iso-line within |x| < %.1f R fitted by a line "
                  "(granseg.drum); positive: the surface rises towards -x, where the wall "
                  "moves up. Surface speed: the velocity component along the fitted surface "
                  "(downhill positive) where alpha = 0.5 on the normal through each station. "
                  "Flowing layer: from that point down to where the tangential velocity "
                  "crosses zero." % FIT_HALF_WIDTH)

    srows = []
    for k, s in enumerate(stations):
        srows.append((fmt(1e3 * s, "%.2f"), fmt(us_m[k], "%.4f"), fmt(us_s[k], "%.4f"),
                      fmt(1e3 * de_m[k], "%.3f"), fmt(1e3 * de_s[k], "%.3f"),
                      fmt(1e3 * hs_m[k], "%.3f"), "%d" % de_n[k]))
    header = ("s_mm", "surfaceSpeed_m_s", "surfaceSpeedStd_m_s", "flowingLayer_mm",
              "flowingLayerStd_mm", "surfaceDepth_mm", "snapshots")
    _write_csv(os.path.join(out, "surface.csv"), header, srows)
    rep.add("Along the surface (s from the foot of the perpendicular from the axis, "
            "downhill positive; surface.csv):")
    rep.add()
    rep.table(("s [mm]", "u_s [m/s]", "std", "delta [mm]", "std", "h_s [mm]", "n"), srows)

    fig, axes = plt.subplots(1, 2, figsize=(10, 3.5))
    axes[0].errorbar(1e3 * stations, us_m, yerr=us_s, fmt="o-")
    axes[0].set_xlabel("s along the surface [mm]")
    axes[0].set_ylabel("surface speed [m/s]")
    axes[1].errorbar(1e3 * stations, 1e3 * de_m, yerr=1e3 * de_s, fmt="o-")
    axes[1].set_xlabel("s along the surface [mm]")
    axes[1].set_ylabel("flowing layer [mm]")
    rep.figure(fig, "surface.png", "Surface speed and flowing-layer thickness along the "
               "surface (mean and standard deviation over the snapshots)")

    # the velocity profile on the centre normal
    fig, ax = plt.subplots(figsize=(5, 4))
    h = window[0][1]["h"]
    for t, r in window[:: max(1, len(window) // 8)]:
        ax.plot(r["ut_profiles"][k0], 1e3 * (h - r["h_s"][k0]), lw=0.8, label="t = %g s" % t)
    ax.axvline(0, color="k", lw=0.5)
    ax.axhline(0, color="k", lw=0.5)
    ax.invert_yaxis()
    ax.set_xlabel("u_t [m/s]")
    ax.set_ylabel("depth below the local surface [mm]")
    ax.legend(fontsize=7)
    rep.figure(fig, "centre_profile.png", "Tangential velocity on the normal through the "
               "centre station")

    # histories
    th = np.array([t for t, _ in history])
    ah = np.array([r["angle_deg"] for _, r in history])
    uh = np.array([r["u_s"][centre_index(r["stations"])] for _, r in history])
    dh = np.array([r["delta"][centre_index(r["stations"])] for _, r in history])
    vol = read_series(case, "solidVolume")
    speed = read_series(case, "bedSpeed")
    fig, axes = plt.subplots(2, 2, figsize=(10, 6), sharex=True)
    axes[0, 0].plot(th, ah, ".-")
    axes[0, 0].set_ylabel("angle [deg]")
    axes[0, 1].plot(th, uh, ".-")
    axes[0, 1].set_ylabel("centre surface speed [m/s]")
    axes[1, 0].plot(th, 1e3 * dh, ".-")
    axes[1, 0].set_ylabel("centre flowing layer [mm]")
    if vol is not None:
        axes[1, 1].plot(vol[0], vol[1] / vol[1][0] - 1, "-")
        axes[1, 1].set_ylabel("V_solid / V_solid(0) - 1")
    for ax in axes[1]:
        ax.set_xlabel("t [s]")
    rep.figure(fig, "history.png", "Histories: the angle, the centre station's surface "
               "speed and flowing layer (write times), the granular volume (every step)")

    # per revolution
    prow = []
    if math.isfinite(period):
        nrev = int(math.floor(t_end / period + 1e-9))
        for i in range(nrev):
            sel = (th > i * period + 1e-9) & (th <= (i + 1) * period + 1e-9)
            if sel.any():
                prow.append(("%d" % (i + 1), fmt(ah[sel].mean(), "%.2f"),
                             fmt(np.nanmean(uh[sel]), "%.4f"),
                             fmt(1e3 * np.nanmean(dh[sel]), "%.2f")))
    if prow:
        rep.add("Per revolution (means over its write times):")
        rep.add()
        rep.table(("revolution", "angle [deg]", "centre u_s [m/s]", "centre delta [mm]"),
                  prow)
    vrow = []
    if vol is not None:
        drift = vol[1] / vol[1][0] - 1
        vrow = [("granularVolume0_m3", repr(float(vol[1][0]))),
                ("granularVolumeDriftMax", repr(float(np.max(np.abs(drift))))),
                ("granularVolumeDriftEnd", repr(float(drift[-1])))]
        rep.paragraph("Granular volume: %s m^3 at the start (half the drum: %s m^3 with the "
                      "mesh's polygonal wall); largest relative change %s, at the end %s."
                      % (fmt(vol[1][0], "%.6e"), fmt(0.5 * mesh.V.sum(), "%.6e"),
                         fmt(np.max(np.abs(drift)), "%.2e"), fmt(drift[-1], "%.2e")))
        inflow = wall_inflow(case)
        if inflow is not None:
            through_wall = float(inflow[1][-1])
            vrow.append(("granularVolumeWallInflow_m3", repr(through_wall)))
            rep.paragraph("Of the change, %s m^3, the staircase wall let in %s m^3 "
                          "(postProcessing/wallSolidFlux, integrated over time)."
                          % (fmt(vol[1][-1] - vol[1][0], "%.4e"), fmt(through_wall, "%.4e")))
    if speed is not None:
        sel = speed[0] >= t_from
        rep.paragraph("Bed mean speed (alpha-weighted mean |U|, every step) over the "
                      "averaging window: %s m/s, from %s to %s."
                      % (fmt(speed[1][sel].mean(), "%.4f"), fmt(speed[1][sel].min(), "%.4f"),
                         fmt(speed[1][sel].max(), "%.4f")))
    _snapshot_figure(rep, mesh, case, times[-1][1], window[-1][1], R)
    _write_csv(os.path.join(out, "observables.csv"), ("key", "value"),
               [("from_s", repr(t_from)), ("to_s", repr(t_end)),
                ("snapshots", "%d" % len(window)),
                ("angle_deg", repr(float(angles.mean()))),
                ("angleStd_deg", repr(float(angles.std(ddof=1)) if len(angles) > 1 else "nan")),
                ("centreStation_m", repr(float(stations[k0]))),
                ("centreSurfaceSpeed_m_s", repr(float(us_m[k0]))),
                ("centreSurfaceSpeedStd_m_s", repr(float(us_s[k0]))),
                ("maxStationSurfaceSpeed_m_s", repr(float(np.nanmax(us_m)))),
                ("centreFlowingLayer_m", repr(float(de_m[k0]))),
                ("centreFlowingLayerStd_m", repr(float(de_s[k0]))),
                ("wallSpeed_m_s", repr(abs(omega) * R))] + vrow)


def write_report(case, out, t_from=None):
    """OUT/README.md, figures, observables.csv (and surface.csv) of a run;
    returns the README's path."""
    from granseg.report import Report, fmt
    from granseg import drumstress
    params = read_parameters(case)
    mesh = Mesh.read(case)
    times = write_times(case, 0.0)
    if t_from is None and times:
        t_from = 0.5 * times[-1][0]        # the default window: the second half
    rest = float(params["omega"]) == 0.0
    start = 0.0 if rest or t_from is None else t_from
    # a bed whose pressure is no granular pressure is no result: refused
    # before anything is written (drumstress.StressError is a ValueError)
    pressure = drumstress.check_bed_pressure(case, start, mesh=mesh)
    os.makedirs(out, exist_ok=True)
    rep = Report(out)
    tilt = float(params["tilt"])
    if rest:
        title = "at rest, gravity tilted by %s deg" % fmt(tilt)
    else:
        title = "%s rev/s" % fmt(float(params["omega"]) / (2 * math.pi))
    rep.add("# Rotating drum: %s" % title)
    rep.add()
    rep.paragraph("Case %s. Drum of inner diameter %s mm, axis y, %d Cartesian cells "
                  "(staircase wall), half full; mu(I) law %s (mu_s %s, mu_2 %s, I0 %s, d %s m, "
                  "rho_p %s, rho_bulk %s kg/m^3, nuMax %s m^2/s, gammaDotMin %s 1/s); omega %s "
                  "rad/s about +y (counter-clockwise seen from +y); gravity (%s 0 %s) m/s^2; "
                  "maxCo = %s, maxAlphaCo = %s."
                  % (os.path.abspath(case), fmt(2 * float(params["R"])), len(mesh.x),
                     params["law"], fmt(params["muS"]), fmt(params["mu2"]), fmt(params["I0"]),
                     fmt(params["d"]), fmt(params["rhoP"]), fmt(params["rhoBulk"]),
                     fmt(params["nuMax"]), fmt(params["gammaDotMin"]), fmt(params["omega"]),
                     fmt(params["gx"]), fmt(params["gz"]), fmt(params["maxCo"]),
                     fmt(params["maxAlphaCo"])))
    if pressure:
        worst = max(pressure, key=lambda e: e[1])
        rep.paragraph("Bed pressure (granseg.drumstress.check_bed_pressure, the write times "
                      "from %s s): at most %s %% of the bed's cells (alpha > 0.5) below muI's "
                      "pRef (t = %s s), lowest p - pRef %s Pa; a run with more than %s %% is "
                      "refused (its mu(I) has no friction there)."
                      % (fmt(start), fmt(100.0 * worst[1]), fmt(worst[0]),
                         fmt(min(e[2] for e in pressure)),
                         fmt(100.0 * drumstress.MAX_BELOW_SHARE)))
    if rest:
        _rest_report(rep, case, params, mesh, out)
    else:
        _rotating_report(rep, case, params, mesh, out, t_from)
    _cost_section(rep, case)
    return rep.write()
