"""Plan of a LIGGGHTS run (cases/demChute, cases/demDrum): material, time step, cost.

One place for what both DEM Allruns check before starting LIGGGHTS:

- the material options and their accepted ranges (``MATERIAL``): grain
  density, Young's modulus, Poisson ratio, sliding and rolling friction,
  restitution.  A value outside its range is refused with one line naming
  the option and the range.
- the time step against the Rayleigh time of the smallest grain,

      T_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766),  G = E / (2 (1 + nu))

  (``dem_psd.rayleigh_time``).  Without ``-dt`` the step is 17 % of T_R
  rounded down to two significant digits (2e-6 s for the shipped material
  and PSD: T_R = 1.187e-5 s); a step above 20 % of T_R is refused.
- the cost estimate printed before LIGGGHTS starts: grains, steps (settling
  plus the flow or rotation time) and expected core-hours.  The cost per
  grain-step is calibrated from the committed runs: every
  ``cases/demChute/results/*/run.json`` and ``cases/demDrum/results/*/run.json``
  that records a wall time, as

      c = wall_time_s * ranks / (particles * (t_settle + t_run) / dt_s)

  with t_run the flow time reached (``csv_upto_s`` for a run stopped by
  hand, else ``flow_time_s`` or ``rotation_time_s``) and t_settle the
  settling time in ``settle_time_s``, or 0.3 s for the runs that predate it
  (cases/demChute/README.md: settled at 0.26 s; cases/demDrum/README.md:
  0.3 s).  The estimate uses the median over those runs (3.5e-7 s per
  flowing grain-step on one core of this machine, 7 runs of 3000-3200 grains
  at dt = 2e-6 s: the spread between runs, 2.0e-7 to 3.7e-7, is the other
  agents' load on the shared cores and the flow's contact count).  The base
  or wall spheres are not counted: they are not integrated and their pairs
  are excluded from the neighbour lists.

``python3 -m granseg.demrun plan ...`` prints the plan for an Allrun (one
line of numbers on stdout, the cost line on stderr) or one error line.
"""

import glob
import json
import math
import os
import sys

from granseg import dem_psd


class PlanError(ValueError):
    """An option outside its accepted range (the message names the option)."""


# option: (description, unit, low, high, low included, high included, default)
# Defaults: the paper's Table 2 (Volpato et al.), the project's DEM material.
MATERIAL = {
    "rho": ("grain density", "kg/m^3", 100.0, 20000.0, True, True, 2000.0),
    "youngs": ("Young's modulus", "Pa", 1e5, 1e12, True, True, 26e6),
    "poisson": ("Poisson ratio", "", 0.0, 0.5, False, True, 0.25),
    "friction": ("sliding friction coefficient", "", 0.0, 2.0, True, True, 0.56),
    "rolling": ("rolling friction coefficient", "", 0.0, 1.0, True, True, 0.001),
    "restitution": ("coefficient of restitution", "", 0.0, 1.0, False, True, 0.6),
}

DT_DEFAULT_FRACTION = 0.17    # of T_R, rounded down to 2 digits
DT_MAX_FRACTION = 0.2         # more is refused
SETTLE_ASSUMED_S = 0.3        # settling time of the runs that do not record it
INSERT_MAX_FRACTION = 0.3     # grain volume / insertion region volume
SECONDS_PER_HOUR = 3600.0


def _number(option, text):
    try:
        v = float(text)
    except (TypeError, ValueError):
        raise PlanError("-%s needs a number, got '%s'" % (option, text))
    if not math.isfinite(v):
        raise PlanError("-%s needs a finite number, got '%s'" % (option, text))
    return v


def material_value(option, text):
    """The value of a material option, checked against its range."""
    what, unit, lo, hi, lo_in, hi_in, _ = MATERIAL[option]
    v = _number(option, text)
    ok = (v >= lo if lo_in else v > lo) and (v <= hi if hi_in else v < hi)
    if not ok:
        raise PlanError("-%s %s: the %s must be in %s%g, %g%s%s" % (
            option, text, what, "[" if lo_in else "(", lo, hi, "]" if hi_in else ")",
            " " + unit if unit else ""))
    return v


def rayleigh_of_psd(d_mm, rho, youngs, poisson):
    """Rayleigh time [s] of the smallest class of a PSD (diameters in mm)."""
    return dem_psd.rayleigh_time(0.5e-3 * float(min(d_mm)), rho, youngs, poisson)


def time_step(trayleigh, dt_text=None):
    """(dt, dt / T_R): the given step checked, or the default 17 % of T_R."""
    if dt_text is None or dt_text == "":
        raw = DT_DEFAULT_FRACTION * trayleigh
        e = math.floor(math.log10(raw)) - 1
        dt = math.floor(raw / 10.0 ** e * (1 + 1e-12)) * 10.0 ** e
        dt = float("%.2g" % dt)
    else:
        dt = _number("dt", dt_text)
        if dt <= 0:
            raise PlanError("-dt %s: the time step must be positive [s]" % dt_text)
    frac = dt / trayleigh
    if frac > DT_MAX_FRACTION + 1e-12:
        raise PlanError("-dt %s is %.0f %% of the Rayleigh time %.4g s of the smallest grain "
                        "(at most 20 %% allowed: -dt <= %.3g s)"
                        % (dt_text or "%g" % dt, 100 * frac, trayleigh,
                           DT_MAX_FRACTION * trayleigh))
    return dt, frac


def calibration_runs(top):
    """(name, seconds per grain-step per core) of each committed run with a wall time."""
    out = []
    for pattern in ("cases/demChute/results/*/run.json", "cases/demDrum/results/*/run.json"):
        for path in sorted(glob.glob(os.path.join(top, pattern))):
            with open(path) as f:
                info = json.load(f)
            wall = info.get("wall_time_s")
            if not wall or "particles" not in info or "dt_s" not in info:
                continue
            t_run = info.get("csv_upto_s") or info.get("flow_time_s") or info.get("rotation_time_s")
            if not t_run:
                continue
            t_settle = info.get("settle_time_s", SETTLE_ASSUMED_S)
            steps = (t_settle + t_run) / info["dt_s"]
            ranks = info.get("ranks", 1)
            out.append((os.path.relpath(path, top),
                        wall * ranks / (info["particles"] * steps)))
    return out


def cost_per_grain_step(top):
    """Median seconds per grain-step (one core) over the committed runs."""
    runs = calibration_runs(top)
    if not runs:
        raise PlanError("no committed run.json with a wall time under %s/cases/dem*/results "
                        "(expected the shipped runs to calibrate the cost)" % top)
    c = sorted(r[1] for r in runs)
    n = len(c)
    return (c[n // 2] if n % 2 else 0.5 * (c[n // 2 - 1] + c[n // 2])), n


def insertion_fraction(d_mm, phi, particles, region_m3):
    """Solid volume of the grains over the insertion region's volume."""
    n = dem_psd.number_fractions(d_mm, phi)
    d = 1e-3 * dem_psd.np.asarray(d_mm, dtype=float)
    return particles * math.pi / 6.0 * float(dem_psd.np.sum(n * d ** 3)) / region_m3


def plan(top, psd, material, dt_text, particles, run_time, ranks, region_m3=None,
         what="flow"):
    """Check everything and return a dict: trayleigh, dt, fraction, steps, cost..."""
    d, phi = dem_psd.read_psd(psd)
    mat = {k: material_value(k, material.get(k, repr(MATERIAL[k][6]))) for k in MATERIAL}
    tr = rayleigh_of_psd(d, mat["rho"], mat["youngs"], mat["poisson"])
    dt, frac = time_step(tr, dt_text)
    if region_m3 is not None:
        f = insertion_fraction(d, phi, particles, region_m3)
        if f > INSERT_MAX_FRACTION:
            raise PlanError("-particles %d: the grains fill %.0f %% of the insertion region "
                            "(%.4g mm^3; at most %.0f %%, expected fewer grains or a larger -box)"
                            % (particles, 100 * f, region_m3 * 1e9, 100 * INSERT_MAX_FRACTION))
    c, n_cal = cost_per_grain_step(top)
    steps = int(round((SETTLE_ASSUMED_S + run_time) / dt))
    core_h = c * particles * steps / SECONDS_PER_HOUR
    line = ("cost: %d grains, %d steps (settling ~%g s + %g s of %s at dt %.3g s), "
            "~%.2g core-hours on this machine (%.2g h wall on %d rank(s); %.2g s per "
            "grain-step, the median of %d committed runs)"
            % (particles, steps, SETTLE_ASSUMED_S, run_time, what, dt, core_h,
               core_h / ranks, ranks, c, n_cal))
    return {"trayleigh": tr, "dt": dt, "fraction": frac, "steps": steps,
            "core_hours": core_h, "cost_line": line, "material": mat, "d_min_mm": float(d[0])}


def main(argv=None):
    """``python3 -m granseg.demrun plan --top REPO --psd F [material] ...``.

    stdout: ``T_R dt dt/T_R steps core_hours`` then the material values in
    MATERIAL's order; stderr: the cost line.  Exit 2 with one line on error.
    """
    import argparse
    p = argparse.ArgumentParser(prog="python3 -m granseg.demrun",
                                description="Check a DEM run's options, time step and cost.")
    p.add_argument("command", choices=["plan"])
    p.add_argument("--top", required=True, help="repository root (for the calibration runs)")
    p.add_argument("--psd", required=True, help="PSD CSV (diameter_mm,volume_fraction)")
    for k, v in MATERIAL.items():
        p.add_argument("--" + k, default=repr(v[6]), help="%s (default %g)" % (v[0], v[6]))
    p.add_argument("--dt", default="", help="time step [s] (default 17 %% of T_R)")
    p.add_argument("--particles", type=int, required=True)
    p.add_argument("--run-time", type=float, required=True, help="flow/rotation time [s]")
    p.add_argument("--ranks", type=int, default=1)
    p.add_argument("--region", type=float, help="insertion region volume [m^3]")
    p.add_argument("--what", default="flow", help="word for the run phase in the cost line")
    a = p.parse_args(argv)
    try:
        r = plan(a.top, a.psd, {k: getattr(a, k) for k in MATERIAL}, a.dt, a.particles,
                 a.run_time, a.ranks, a.region, a.what)
    except (PlanError, dem_psd.PsdError) as e:
        sys.stderr.write("%s\n" % e)
        return 2
    print("%.6g %.6g %.4f %d %.6g %s" % (r["trayleigh"], r["dt"], r["fraction"], r["steps"],
                                         r["core_hours"],
                                         " ".join("%.10g" % r["material"][k] for k in MATERIAL)))
    sys.stderr.write(r["cost_line"] + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
