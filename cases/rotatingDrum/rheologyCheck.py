#!/usr/bin/python3
"""Can a mu(I) law hold the drum's flowing layer at its angle? The DEM's
(and the CFD runs') layer through the axis: inertial number I(h) and the
stress ratio tan(theta) it must carry, against mu(I) laws.

  rheologyCheck.py --dem DEMPOST [--case RUN ...] [--from T0 --to T1]
                   [--chute CHUTERUN ...] [--chute-last T] [--budget-half-width MM]
                   [--law NAME:MUS,MU2,I0 ...] --out DIR

DEMPOST: cases/demDrum/postProcess.py's output (flowing_layer.csv and
summary.json: the layer |s| < 2.5 mm through the axis in 1 mm bins, and the
mean angle). RUN: cases/rotatingDrum runs; their profile through the axis
(granseg.drum, the station nearest s = 0) is averaged over the write times
of [T0, T1], phi = alpha.solid rhoBulk / rhoP. CHUTERUN: a
cases/demChute run or results folder (velocity.csv, bed.csv, run.json): its
profile averaged over the last T s (default 2) of its rows, at tan of its
inclination; a chute layer that still accelerates (its mean speed grows
by more than 2 % per second over those rows) carries less than tan(theta),
so its row is an upper bound and is marked so. The laws default to the
drum case's own (constant/drumParameters of the repository) and the chute
DEM's mu(I) fit (cases/demChute/calibration/table.txt, first line).
Each RUN's own stress (granseg.drumstress: interFoam's mixture stress,
binned as the DEM's stress_map.csv) gives the same momentum budget at the
axis as the DEM's; a RUN whose bed pressure is not granular (more than 5 %
of the bed below pRef at a write time) is refused.
Writes DIR/README.md (the verdict per law and profile), layers.csv (every
flowing depth: source, h, gammaDot, p, I, each law's mu), rheology.png and
cfd<K>_stress_map.csv per RUN.
The method and what it neglects: python/granseg/drumrheology.py.
"""

import argparse
import json
import math
import os
import re
import sys
import tempfile
import warnings

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(TOP, "python"))
import granseg  # noqa: E402
from granseg import drum, drumcompare, drumrheology, drumstress, foamcase, outdir  # noqa: E402,E501

G = 9.81


def default_laws():
    params = drum.read_parameters(HERE)
    own = {"muS": float(params["muS"]), "mu2": float(params["mu2"]), "I0": float(params["I0"])}
    laws = [("drum case's", own)]
    path = os.path.join(TOP, "cases", "demChute", "calibration", "table.txt")
    with open(path) as f:
        first = f.readline()
    m = re.search(r"--mu-s (\S+) --mu-2 (\S+) --I0 (\S+)", first)
    if not m:
        raise SystemExit("rheologyCheck.py: no '--mu-s A --mu-2 B --I0 C' on the first line of "
                         + path)
    laws.append(("chute DEM fit", {"muS": float(m.group(1)), "mu2": float(m.group(2)),
                                   "I0": float(m.group(3))}))
    return laws, params


def parse_law(text):
    name, sep, values = text.rpartition(":")
    try:
        muS, mu2, I0 = (float(v) for v in values.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError("--law expects NAME:MUS,MU2,I0, got '%s'" % text)
    if not sep or not name:
        raise argparse.ArgumentTypeError("--law expects NAME:MUS,MU2,I0, got '%s'" % text)
    return name, {"muS": muS, "mu2": mu2, "I0": I0}


def dem_state(dem_dir, params):
    """(theta, the layer's state through the axis, d [m], omega_y) of the DEM."""
    rows = drumcompare.read_csv(os.path.join(dem_dir, "flowing_layer.csv"))
    with open(os.path.join(dem_dir, "summary.json")) as f:
        summary = json.load(f)
    theta = summary["angle_of_repose_deg"]["mean"]
    h = np.array([float(r["h_mm"]) for r in rows]) * 1e-3
    ut = np.array([float(r["u_t_m_s"]) for r in rows])
    phi = np.array([float(r["solid_fraction"]) for r in rows])
    d = 1e-3 * float(summary["d_bar_mm"])
    state = drumrheology.local_rheology(h, ut, phi, theta, float(params["rhoP"]), d, G)
    return theta, state, d, float(summary["omega_rad_s"][1])


def cfd_state(case, t_from, t_to):
    params = drum.read_parameters(case)
    mesh, results = drum.analyse_run(case, t_from)
    results = [(t, r) for t, r in results if t <= t_to + 1e-9]
    if not results:
        raise SystemExit("rheologyCheck.py: %s has no write time in [%g, %g] s"
                         % (case, t_from, t_to))
    k = drum.centre_index(results[0][1]["stations"])
    h = results[0][1]["h"]
    with warnings.catch_warnings():     # depths in the air at every write time: NaN
        warnings.simplefilter("ignore", RuntimeWarning)
        alpha = np.nanmean([r["alpha_profiles"][k] for _, r in results], axis=0)
        ut = np.nanmean([r["ut_profiles"][k] for _, r in results], axis=0)
    theta = float(np.mean([r["angle_deg"] for _, r in results]))
    # mu(I) of the run used the local mean diameter where dMean exists
    # (meanDiameterField), the constant d elsewhere: the same here
    d = np.full(len(h), float(params["d"]))
    names = dict((t, n) for t, n in drum.write_times(case, t_from))
    dm = []
    for t, r in results:
        path = os.path.join(case, names[t], "dMean")
        if os.path.isfile(path):
            field = drum.expand(foamcase.read_field(case, names[t], "dMean"), len(mesh.x))
            x, z = r["surface"].point(np.full(len(h), r["stations"][k]), h)
            dm.append(np.ma.filled(mesh.interpolator(field)(x, z), np.nan))
    if dm:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            d = np.nanmean(dm, axis=0)
    keep = np.isfinite(alpha) & np.isfinite(ut) & np.isfinite(d) & (h >= -1e-3)
    phi = alpha[keep] * float(params["rhoBulk"]) / float(params["rhoP"])
    state = drumrheology.local_rheology(h[keep], ut[keep], phi, theta, float(params["rhoP"]),
                                        d[keep], G)
    law = {"muS": float(params["muS"]), "mu2": float(params["mu2"]), "I0": float(params["I0"])}
    return theta, state, law, len(results), bool(dm)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dem", required=True, help="cases/demDrum/postProcess.py output folder")
    ap.add_argument("--case", action="append", default=[], help="a rotatingDrum run (repeatable)")
    ap.add_argument("--from", dest="t_from", type=float, default=1.0, help="[s] (default 1)")
    ap.add_argument("--to", dest="t_to", type=float, default=3.0, help="[s] (default 3)")
    ap.add_argument("--chute", action="append", default=[],
                    help="a cases/demChute run or results folder (repeatable)")
    ap.add_argument("--chute-last", type=float, default=2.0,
                    help="[s] average the chute runs over their last T s (default 2)")
    ap.add_argument("--budget-half-width", type=float, default=5.0,
                    help="[mm] the DEM's momentum budget: d/ds through the columns within "
                         "this distance of the axis (default 5)")
    ap.add_argument("--law", action="append", type=parse_law, default=[],
                    help="an extra law NAME:MUS,MU2,I0 (repeatable)")
    ap.add_argument("--out", required=True, help="result folder (owned: .granseg-output)")
    args = ap.parse_args(argv)
    laws, params = default_laws()
    laws += args.law
    if args.chute_last <= 0:
        ap.error("--chute-last must be positive, got %g" % args.chute_last)
    if args.budget_half_width <= 0:
        ap.error("--budget-half-width must be positive, got %g" % args.budget_half_width)
    theta, state, d_dem, omega_y = dem_state(args.dem, params)
    rho_p = float(params["rhoP"])
    accel = drumrheology.surface_acceleration(args.dem, theta, G)
    try:
        measured = drumrheology.measured_stress(args.dem, state, rho_p, d_dem)
        budget = drumrheology.axis_budget(args.dem, theta, rho_p, G, args.budget_half_width)
        chord = drumrheology.chord_rheology(args.dem, laws, rho_p, d_dem)
        bed = drumrheology.bed_friction(args.dem, omega_y)
    except drumrheology.RheologyError as e:
        sys.stderr.write("rheologyCheck.py: error: %s\n" % e)
        return 1
    profiles = [("DEM " + args.dem, theta, state, None, None)]
    for run in args.chute:
        try:
            th, st, note = drumrheology.chute_layer(run, args.chute_last, rho_p, d_dem, G)
        except (drumrheology.RheologyError, OSError, KeyError, ValueError) as e:
            sys.stderr.write("rheologyCheck.py: error: --chute %s: %s\n" % (run, e))
            return 1
        profiles.append(("chute " + run, th, st, None, note))
    budgets = [("DEM " + args.dem, theta, budget)] if budget is not None else []
    cfd_maps = []
    for case in args.case:
        try:
            drumstress.check_bed_pressure(case, args.t_from, args.t_to)
            rows, th_map, _ = drumstress.stress_map(case, args.t_from, args.t_to)
            with tempfile.TemporaryDirectory() as scratch:
                drumstress.write_stress_map(os.path.join(scratch, "stress_map.csv"), rows)
                budgets.append(("CFD " + case, th_map, drumrheology.axis_budget(
                    scratch, th_map, rho_p, G, args.budget_half_width)))
        except (drumstress.StressError, drumrheology.RheologyError, OSError) as e:
            sys.stderr.write("rheologyCheck.py: error: --case %s: %s\n" % (case, e))
            return 1
        cfd_maps.append(rows)
        th, st, law, n, local_d = cfd_state(case, args.t_from, args.t_to)
        profiles.append(("CFD " + case, th, st, law,
                         "%d write times, %s" % (n, "local dMean" if local_d else "constant d")))

    try:
        folder = outdir.OwnedFolder(args.out, "cases/rotatingDrum/rheologyCheck.py")
        with folder as tmp:
            write(tmp, profiles, laws, args, accel, measured, state, budget, chord, bed,
                  budgets)
            for k, rows in enumerate(cfd_maps):
                drumstress.write_stress_map(os.path.join(tmp, "cfd%d_stress_map.csv" % (k + 1)),
                                            rows)
    except (outdir.OutputError, OSError) as e:
        sys.stderr.write("rheologyCheck.py: error: %s\n" % e)
        return 1
    for note in folder.notes:
        print("rheologyCheck.py: " + note)
    print("rheologyCheck.py: wrote %s" % args.out)
    return 0


def write(folder, profiles, laws, args, accel=None, measured=None, dem_layer=None,
          budget=None, chord=None, bed=None, budgets=()):
    lines = ["# The drum's flowing layer: can a mu(I) law hold it at its angle?", "",
             "granularSegregation %s. `cases/rotatingDrum/rheologyCheck.py --dem %s%s "
             "--from %g --to %g%s`. Method: `python/granseg/drumrheology.py`. This first "
             "table assumes the layer through the axis uniform along the surface, so that "
             "its stress ratio is tan(theta) at every depth (as a steady chute's is); the "
             "measured stress and the momentum budget below test that assumption. The "
             "chute rows use the drum DEM's mean diameter." % (
                 granseg.version(), args.dem, "".join(" --case " + c for c in args.case),
                 args.t_from, args.t_to,
                 "".join(" --chute " + c for c in args.chute)
                 + (" --chute-last %g" % args.chute_last if args.chute else "")
                 + "".join(" --law '%s:%g,%g,%g'" % (n, l["muS"], l["mu2"], l["I0"])
                           for n, l in args.law)), "",
             "| profile | angle [deg] | flowing depths | I range | mean I | law | mean mu_law(I) "
             "| atan of it [deg] | deficit [deg] |", "|---|---|---|---|---|---|---|---|---|"]
    csv = ["source,h_mm,gamma_dot_1_s,p_Pa,I,"
           + ",".join("mu_" + re.sub(r"\W+", "_", n) for n, _ in laws)]
    for name, theta, st, own, n in profiles:
        cases = list(laws) + ([("its own", own)] if own else [])
        for lname, law in cases:
            deficit, mu = drumrheology.law_angle_deficit(law, st)
            row = "| %s | %.2f | %d | %.3f-%.3f | %.3f | %s (%g, %g, %g) | %.3f | %.2f | %.2f |"
            lines.append(row % (name + ("" if n is None else " (%s)" % n), theta,
                                len(st["h"]), st["I"].min(), st["I"].max(),
                                drumrheology.depth_weighted_I(st), lname, law["muS"], law["mu2"],
                                law["I0"], mu, math.degrees(math.atan(mu)), deficit))
        for i in range(len(st["h"])):
            csv.append("%s,%.4g,%.5g,%.5g,%.5g,%s" % (
                name.split()[0], 1e3 * st["h"][i], st["gamma_dot"][i], st["p"][i], st["I"][i],
                ",".join("%.5g" % drumrheology.law_mu(l, st["I"][i]) for _, l in laws)))
    lines += ["", "deficit = angle - atan(mean mu_law(I(h))): positive where the law, at the "
              "layer's own inertial numbers, carries less than tan(angle), i.e. would let the "
              "layer flow at a lower angle.", ""]
    if accel:
        lines += ["The DEM layer's surface still accelerates through the axis: u_s du_s/ds = "
                  "%.3g m/s^2 (u_s %.3f m/s, du_s/ds %.3g 1/s, a straight line over |s| <= "
                  "%g mm of surface_velocity.csv). A layer accelerating uniformly at that "
                  "rate would carry a stress ratio tan(theta) - a/(g cos(theta)) = %.3f "
                  "instead of %.3f: the neglected term lowers the friction the DEM's layer "
                  "needs, by at most that much if the deeper, slower grains accelerate less, as in "
                  "a self-similar profile u = u_s(s) f(h)."
                  % (accel["a"], accel["u0"], accel["dudx"], accel["half_width_mm"],
                     accel["ratio"], math.tan(math.radians(profiles[0][1]))), ""]
    if measured is not None:
        lines += ["## The DEM's own stress through the axis", "",
                  "stress_profile.csv (the dumps' stress x volume of each grain, `cases/demDrum/"
                  "Allrun -stress`): sigma_n and tau on planes parallel to the surface, "
                  "compressive positive; I with the measured sigma_n. The overburden is the "
                  "check's p above.", "",
                  "| h [mm] | overburden [Pa] | sigma_n [Pa] | tau [Pa] | tau / sigma_n | "
                  "tan(theta) | I (sigma_n) | "
                  + " | ".join("mu %s" % n for n, _ in laws) + " |",
                  "|---" * (7 + len(laws)) + "|"]
        for j in range(len(measured["h"])):
            lines.append("| %.1f | %.1f | %.1f | %.1f | %.3f | %.3f | %.3f | %s |" % (
                1e3 * measured["h"][j], dem_layer["p"][j], measured["sigma_n"][j],
                measured["tau"][j], measured["ratio"][j], dem_layer["stress_ratio"],
                measured["I"][j],
                " | ".join("%.3f" % float(drumrheology.law_mu(law, measured["I"][j]))
                           for _, law in laws)))
        w = np.isfinite(measured["ratio"]) & np.isfinite(measured["I"])
        lines += ["", "Over the flowing depths (each bin alike): measured tau / sigma_n %.3f "
                  "(atan %.1f deg) against tan(theta) %.3f; sigma_n / overburden %.2f; mean I "
                  "(sigma_n) %.3f; %s." % (
                      float(np.mean(measured["ratio"][w])),
                      math.degrees(math.atan(float(np.mean(measured["ratio"][w])))),
                      dem_layer["stress_ratio"],
                      float(np.mean(measured["sigma_n"][w] / dem_layer["p"][w])),
                      float(np.mean(measured["I"][w])),
                      "; ".join("%s gives %.3f there" % (n, float(np.mean(
                          drumrheology.law_mu(l, measured["I"][w])))) for n, l in laws)), ""]
        below = w & (measured["h"] >= 1e-3)
        if np.any(below):
            mr = float(np.mean(measured["ratio"][below]))
            lines += ["Below the top 1 mm (its bin is dilute, solid fraction near 0.4): "
                      "measured tau / sigma_n %.3f (%.2f-%.2f, atan %.1f deg), mean I %.3f "
                      "(%.2f-%.2f); %s." % (
                          mr, float(np.min(measured["ratio"][below])),
                          float(np.max(measured["ratio"][below])),
                          math.degrees(math.atan(mr)), float(np.mean(measured["I"][below])),
                          float(np.min(measured["I"][below])),
                          float(np.max(measured["I"][below])),
                          "; ".join("%s gives %.3f (atan %.1f deg)" % (
                              n, float(np.mean(drumrheology.law_mu(l, measured["I"][below]))),
                              math.degrees(math.atan(float(np.mean(
                                  drumrheology.law_mu(l, measured["I"][below]))))))
                              for n, l in laws)), ""]
    if budget is not None:
        lines += ["## The DEM layer's momentum budget at the axis", "",
                  "stress_map.csv, `python/granseg/drumrheology.py` axis_budget: for the "
                  "layer above depth h, tau = G - S - M with G its weight along the surface, "
                  "S the along-surface gradient of its normal stress sigma_t, M its "
                  "momentum flux (along the surface and through the plane at h), per m^2 "
                  "[Pa]; d/ds from a straight line through the %d columns of 2 mm within "
                  "%g mm of the axis, the rest the two columns beside it."
                  % (budget["columns"], budget["half_width_mm"]), "",
                  "| h [mm] | G | S | M | G - S - M | tau measured | (G - S - M - tau) / G |",
                  "|---|---|---|---|---|---|---|"]
        keep = (budget["h"] > 0) & (budget["h"] < 1e-3 * 10.5)
        for j in np.nonzero(keep)[0]:
            lines.append("| %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.2f |" % (
                1e3 * budget["h"][j], budget["G"][j], budget["S"][j], budget["M"][j],
                budget["tau_budget"][j], budget["tau"][j],
                (budget["tau_budget"][j] - budget["tau"][j]) / budget["G"][j]))
        deep = keep & (budget["h"] > 3e-3)
        lines += ["", "Over h = 3-10 mm, S / G splits into %.2f from the in-plane mean stress "
                  "(sigma_t + sigma_n)/2 and %.2f from the normal-stress difference "
                  "(sigma_t - sigma_n)/2." % (
                      float(np.mean(budget["S_mean"][deep] / budget["G"][deep])),
                      float(np.mean(budget["S_difference"][deep] / budget["G"][deep])))]
        lines += ["", "Over h = 3-10 mm: M / G %.2f, S / G %.2f, the measured tau / G %.2f; "
                  "the residual (G - S - M - tau) / G %.2f: %s." % (
                      float(np.mean(budget["M"][deep] / budget["G"][deep])),
                      float(np.mean(budget["S"][deep] / budget["G"][deep])),
                      float(np.mean(budget["tau"][deep] / budget["G"][deep])),
                      float(np.mean((budget["tau_budget"][deep] - budget["tau"][deep])
                                    / budget["G"][deep])),
                      "the budget closes" if abs(float(np.mean(
                          (budget["tau_budget"][deep] - budget["tau"][deep])
                          / budget["G"][deep]))) < 0.1
                      else "the budget does not close: a term is missing or the "
                           "along-surface derivatives are too noisy"), ""]
    if budgets:
        lines += ["## The momentum budget at the axis: the DEM and the CFD runs", "",
                  "The same axis_budget for each: the DEM's stress_map.csv, and for a CFD run "
                  "its own stress (`python/granseg/drumstress.py`: interFoam's mixture stress "
                  "-p I + mu (grad U + grad U^T), binned as the DEM's, each write time in its "
                  "own surface frame; cfd<K>_stress_map.csv). Shares of G, means over h = 3-10 "
                  "mm; the CFD's residual checks the reconstruction (a continuum's budget "
                  "closes exactly).", "",
                  "| source | angle [deg] | basal tau | S (mean stress + difference) | M | "
                  "residual | tau / sigma_n |", "|---|---|---|---|---|---|---|"]
        for name, th, b in budgets:
            sh = drumrheology.budget_shares(b)
            lines.append("| %s | %.1f | %.2f | %.2f (%.2f + %.2f) | %.2f | %.2f | %.3f |" % (
                name, th, sh["tau"], sh["S"], sh["S_mean"], sh["S_difference"], sh["M"],
                sh["residual"], sh["tau_over_sigma_n"]))
        lines += [""]
    if chord:
        lines += ["## The DEM's layer along the whole surface, in tensor form", "",
                  "stress_map.csv, `python/granseg/drumrheology.py` chord_rheology: per 2 mm "
                  "column along the surface (s, downhill), the sigma_n-weighted means over its "
                  "flowing depths of tau / sigma_n (planes parallel to the mean surface), the "
                  "stress invariant mu = |dev sigma| / p of the in-plane stress, and each "
                  "law's mu(I) at I from the full in-plane strain rate.", "",
                  "| s [mm] | depths | tau / sigma_n | mu = abs(dev sigma) / p | I | "
                  + " | ".join("mu %s" % n for n, _ in laws) + " |",
                  "|---" * (5 + len(laws)) + "|"]
        for c in chord:
            lines.append("| %.0f | %d | %.3f | %.3f | %.3f | %s |" % (
                c["s_mm"], c["depths"], c["tau_over_sigma_n"], c["mu"], c["I"],
                " | ".join("%.3f" % m for m in c["law_mu"])))
        mus = np.array([c["mu"] for c in chord])
        tss = np.array([c["tau_over_sigma_n"] for c in chord])
        lines += ["", "Over the %d columns: tau / sigma_n %.2f-%.2f; mu %.2f-%.2f; %s." % (
            len(chord), tss.min(), tss.max(), mus.min(), mus.max(),
            "; ".join("%s: mu - mu_law mean %+.3f, RMS %.3f" % (
                n, float(np.mean(mus - np.array([c["law_mu"][k] for c in chord]))),
                float(np.sqrt(np.mean((mus - np.array([c["law_mu"][k] for c in chord])) ** 2))))
                for k, (n, _) in enumerate(laws))), ""]
    if bed is not None:
        lines += ["## The DEM's bed that turns with the drum", "",
                  "stress_map.csv, `python/granseg/drumrheology.py` bed_friction: the %d bins "
                  "deeper than 12 mm moving within 15 %% of omega r: mu = |dev sigma| / p "
                  "median %.3f, 90th percentile %.3f, largest %.3f; %s." % (
                      bed["bins"], bed["median"], bed["p90"], bed["max"],
                      "; ".join("%s: mu_s %.3f, %.0f %% of the bins above it" % (
                          n, law["muS"], 100.0 * float(np.mean(bed["mu"] > law["muS"])))
                          for n, law in laws)), ""]
    lines += ["![rheology](rheology.png)", ""]
    with open(os.path.join(folder, "README.md"), "w") as f:
        f.write("\n".join(lines))
    with open(os.path.join(folder, "layers.csv"), "w") as f:
        f.write("\n".join(csv) + "\n")
    figure(folder, profiles, laws, measured)


def figure(folder, profiles, laws, measured=None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    inertial = np.logspace(-3, 0.3, 200)
    for lname, law in laws:
        ax.plot(inertial, drumrheology.law_mu(law, inertial), label="%s (%g, %g, %g)"
                % (lname, law["muS"], law["mu2"], law["I0"]))
    for (name, theta, st, _, _), mk in zip(profiles, "os^vD<>"):
        ax.plot(st["I"], np.full(len(st["I"]), st["stress_ratio"]), mk, ls="none",
                label="%s layer: tan %.1f deg" % (name.split()[0], theta))
    if measured is not None:
        ax.plot(measured["I"], measured["ratio"], "k*", ls="none",
                label="DEM layer: measured tau / sigma_n")
    ax.set_xscale("log")
    ax.set_xlabel("inertial number I")
    ax.set_ylabel("stress ratio mu")
    ax.legend(fontsize=7)
    fig.savefig(os.path.join(folder, "rheology.png"), dpi=100, bbox_inches="tight")
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())
