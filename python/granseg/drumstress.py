"""The stress of a cases/rotatingDrum run in the frame of its free surface,
binned as the drum DEM's stress_map.csv (cases/demDrum/postProcess.py), so
that the same momentum budget (drumrheology.axis_budget) and tensor-law
check (drumrheology.chord_rheology) read a CFD run and a DEM run alike; and
the check that the run's pressure is a granular pressure at all.

interFoam's stress is that of the mixture, with the velocity gradient of
the cell centres (central differences on the drum's Cartesian mesh) and
mu = alpha rho_1 nu_1 + (1 - alpha) rho_2 nu_2 (nu_1 the muI field written
as nu1):

    sigma = -p I + mu (grad U + grad U^T - 2/3 div U I)

(Cauchy, tension positive; plane strain in x-z). In the surface's frame
(s along the downhill tangent t from the line's point above the axis,
x = 0, as the DEM's; h the depth below the line along n, into the bed)
the map holds, per bin and averaged over the write times,
sigma_t = -t.sigma.t, sigma_n = -n.sigma.n, tau = -t.sigma.n (compression
positive, tau positive where it holds the layer above back against its
downhill flow), u_t, u_n (alpha-weighted) and the solid fraction alpha
rho_1 / rho_p. Each write time is binned in its own fitted surface frame
(granseg.drum.fit_surface), as the DEM bins each dump in its own.

bed_pressure: the share of the bed's cells (alpha > 0.5) whose p lies
below muI's pRef. A bed's pressure is its overburden, positive below the
surface; where p - pRef < 0, mu(I) clips it to pMin and the bed has no
friction. In this case that was the sign of a pressure-velocity coupling
that had not converged (the momentum predictor with a bed held at nuMax:
cases/rotatingDrum/README.md, "Pressure-velocity coupling").

Used by cases/rotatingDrum/rheologyCheck.py (--case), compareDEM.py and
makeReport.py; tested in tests/python/test_granseg.py (DrumStress).
"""

import math

import numpy as np

from . import drum, foamcase

S_BIN = 2e-3           # as cases/demDrum (demdrum.BIN) [m]
H_BIN = 1e-3           # as cases/demDrum (demdrum.DEPTH_BIN) [m]
BED_ALPHA = 0.5        # a bed cell
MAX_BELOW_SHARE = 0.05  # bed cells below pRef beyond which a run is refused
MAP_COLUMNS = ["s_mm", "h_mm", "solid_fraction", "u_t_m_s", "u_n_m_s", "sigma_t_Pa",
               "sigma_n_Pa", "tau_Pa", "cells_per_time"]


class StressError(ValueError):
    """A run whose stress cannot be formed, or whose pressure is no granular
    pressure."""


def cell_gradient(mesh):
    """d/dx and d/dz of cell values on a Cartesian mesh of equal square cells
    (the drum's): central differences, NaN where a neighbour is missing (the
    wall's staircase). Returns grad(values) -> (d/dx, d/dz)."""
    xs, zs = np.unique(np.round(mesh.x, 12)), np.unique(np.round(mesh.z, 12))
    if len(xs) < 3 or len(zs) < 3:
        raise StressError("fewer than 3 cell columns or rows: not a 2D mesh")
    dx = float(np.min(np.diff(xs)))
    i = np.rint((mesh.x - xs[0]) / dx).astype(int)
    k = np.rint((mesh.z - zs[0]) / dx).astype(int)
    if (np.max(np.abs(xs[0] + i * dx - mesh.x)) > 1e-6 * dx
            or np.max(np.abs(zs[0] + k * dx - mesh.z)) > 1e-6 * dx):
        raise StressError("the cell centres are not on one square grid: expected the "
                          "drum's Cartesian mesh of equal cells")
    shape = (i.max() + 2, k.max() + 2)      # one spare row: the roll wraps into NaN

    def grad(values):
        a = np.full(shape, np.nan)
        a[i, k] = values
        gx = (np.roll(a, -1, 0) - np.roll(a, 1, 0)) / (2.0 * dx)
        gz = (np.roll(a, -1, 1) - np.roll(a, 1, 1)) / (2.0 * dx)
        return gx[i, k], gz[i, k]
    return grad


def mixture_stress(grad, alpha, U, p, nu1, rho1, rho2, nu2):
    """(sigma_xx, sigma_zz, sigma_xz) of interFoam's mixture at the cells
    (Cauchy, tension positive), from the module's formula."""
    mu = alpha * rho1 * nu1 + (1.0 - alpha) * rho2 * nu2
    uxx, uxz = grad(U[:, 0])
    uzx, uzz = grad(U[:, 2])
    div = uxx + uzz
    sxx = -p + mu * (2.0 * uxx - 2.0 / 3.0 * div)
    szz = -p + mu * (2.0 * uzz - 2.0 / 3.0 * div)
    sxz = mu * (uxz + uzx)
    return sxx, szz, sxz


def surface_components(surface, x, z, sxx, szz, sxz, U):
    """s (from the line's point at x = 0), h, sigma_t, sigma_n, tau, u_t, u_n
    in the frame of a granseg.drum.Surface, with the DEM's signs."""
    tx, tz = surface.t
    nx, nz = -surface.n               # into the bed
    s, h = surface.coordinates(x, z)
    if abs(tx) > 1e-12:               # the line's point above the axis
        s = s + surface.origin[0] / tx
    stt = tx * tx * sxx + 2.0 * tx * tz * sxz + tz * tz * szz
    snn = nx * nx * sxx + 2.0 * nx * nz * sxz + nz * nz * szz
    stn = tx * nx * sxx + (tx * nz + tz * nx) * sxz + tz * nz * szz
    ut = tx * U[:, 0] + tz * U[:, 2]
    un = nx * U[:, 0] + nz * U[:, 2]
    return s, h, -stt, -snn, -stn, ut, un


def _phase_constants(params):
    try:
        return tuple(float(params[k]) for k in ("rhoBulk", "rhoP", "rhoAir", "nuAir"))
    except KeyError as e:
        raise StressError("constant/drumParameters has no entry %s" % e)


def stress_map(case, t_from, t_to, s_bin=S_BIN, h_bin=H_BIN):
    """The run's stress map over the write times in [t_from, t_to]: (rows
    with MAP_COLUMNS, mean angle [deg], number of write times)."""
    params = drum.read_parameters(case)
    rho1, rho_p, rho2, nu2 = _phase_constants(params)
    R = params["R_m"]
    mesh = drum.Mesh.read(case)
    grad = cell_gradient(mesh)
    n_s = int(math.ceil(R / s_bin))
    s_edges = s_bin * np.arange(-n_s, n_s + 1)
    h_edges = h_bin * np.arange(-1, int(math.ceil(2.0 * R / h_bin)) + 1)
    keys = ("V", "phi", "w", "ut", "un", "st", "sn", "tau", "n")
    acc = dict((key, 0.0) for key in keys)
    angles = []
    n = len(mesh.x)
    for t, name in drum.write_times(case, t_from):
        if t > t_to + 1e-9:
            continue
        try:
            alpha, U = drum.read_snapshot(case, name)
            p = foamcase.read_field(case, name, "p")
            nu1 = foamcase.read_field(case, name, "nu1")
        except (OSError, ValueError) as e:
            raise StressError("%s/%s: %s (p and nu1 are needed for the stress)"
                              % (case, name, e))
        alpha, U, p, nu1 = (drum.expand(v, n) for v in (alpha, U, p, nu1))
        sxx, szz, sxz = mixture_stress(grad, alpha, U, p, nu1, rho1, rho2, nu2)
        surface = drum.fit_surface(drum.iso_points(mesh, alpha), R)[0]
        angles.append(surface.angle)
        s, h, st, sn, tau, ut, un = surface_components(surface, mesh.x, mesh.z,
                                                       sxx, szz, sxz, U)
        ok = np.isfinite(st) & np.isfinite(sn) & np.isfinite(tau)
        w = alpha * mesh.V
        for key, q, weight in (("V", 1.0, mesh.V), ("phi", alpha * rho1 / rho_p, mesh.V),
                               ("w", 1.0, w), ("ut", ut, w), ("un", un, w),
                               ("st", st, mesh.V), ("sn", sn, mesh.V), ("tau", tau, mesh.V),
                               ("n", 1.0, np.ones(n))):
            acc[key] = acc[key] + np.histogram2d(s[ok], h[ok], (s_edges, h_edges),
                                                 weights=(q * weight)[ok])[0]
    if not angles:
        raise StressError("%s has no write time in [%g, %g] s" % (case, t_from, t_to))
    s_c = 0.5 * (s_edges[:-1] + s_edges[1:])
    h_c = 0.5 * (h_edges[:-1] + h_edges[1:])
    rows = []
    for a in range(len(s_c)):
        for b in range(len(h_c)):
            V, w = acc["V"][a, b], acc["w"][a, b]
            if V <= 0 or w <= 0:
                continue
            rows.append([1e3 * s_c[a], 1e3 * h_c[b], acc["phi"][a, b] / V, acc["ut"][a, b] / w,
                         acc["un"][a, b] / w, acc["st"][a, b] / V, acc["sn"][a, b] / V,
                         acc["tau"][a, b] / V, acc["n"][a, b] / len(angles)])
    return rows, float(np.mean(angles)), len(angles)


def write_stress_map(path, rows):
    """rows (MAP_COLUMNS) as a CSV, written whole or not at all."""
    drum._write_csv(path, MAP_COLUMNS, [["%.8g" % v for v in r] for r in rows])


def bed_pressure(case, t_from, t_to=float("inf"), mesh=None):
    """[(t, share of the bed's cells with p < pRef, lowest p - pRef [Pa])]
    at the write times in [t_from, t_to] that hold p; pRef is the case's
    pAmbient (muI's pRef, constant/transportProperties)."""
    params = drum.read_parameters(case)
    try:
        p_ref = float(params["pAmbient"])
    except KeyError:
        raise StressError("constant/drumParameters of %s has no entry pAmbient" % case)
    mesh = mesh or drum.Mesh.read(case)
    n = len(mesh.x)
    out = []
    for t, name in drum.write_times(case, t_from):
        if t > t_to + 1e-9:
            continue
        try:
            p = foamcase.read_field(case, name, "p")
        except (OSError, ValueError):
            continue            # the start (0) holds no p
        alpha = drum.expand(foamcase.read_field(case, name, "alpha.solid"), n)
        gp = drum.expand(p, n)[alpha > BED_ALPHA] - p_ref
        if len(gp):
            out.append((t, float(np.mean(gp < 0.0)), float(np.min(gp))))
    return out


def check_bed_pressure(case, t_from, t_to=float("inf"), max_share=MAX_BELOW_SHARE, mesh=None):
    """StressError naming the first write time in [t_from, t_to] at which
    more than max_share of the bed's cells have p below pRef; returns the
    bed_pressure list otherwise."""
    series = bed_pressure(case, t_from, t_to, mesh)
    for t, share, lowest in series:
        if share > max_share:
            raise StressError(
                "%s: at t = %g s %.0f %% of the bed's cells (alpha > %g) have p below muI's "
                "pRef (lowest p - pRef %.0f Pa), more than %.0f %%: a bed's pressure is its "
                "overburden, so this is no granular pressure and mu(I) gave those cells no "
                "friction; the run is not a result. Known cause here: interFoam's momentum "
                "predictor with a bed held at nuMax (momentumPredictor no: "
                "cases/rotatingDrum/README.md, 'Pressure-velocity coupling'); otherwise a "
                "diverged run, a transient or a wrong pRef"
                % (case, t, 100.0 * share, BED_ALPHA, lowest, 100.0 * max_share))
    return series
