#!/usr/bin/python3
"""Case tests of the periodic chute (cases/periodicChute) with the stock
interFoam and libgranularSegregation.so.

  steady --set paper|glassBeads [--parallel]
      Runs the case from the analytic Bagnold state and checks, at the end:
      the log proves that the muI viscosity model and the chuteSlopeForce
      fvOption were selected and used; the velocity profile matches the
      analytic Bagnold profile (RMS error <= 2 % of the surface speed);
      mu = tan(theta) in the bulk; p - pRef is the linear overburden.
  restart
      The shipped coupled case (mu(I) fed by dMean of the dqmomSegregation
      function object) from the Bagnold state, 0 -> 0.2 s, against
      0 -> 0.1 s then a restart 0.1 -> 0.2 s: every written field (U,
      p_rgh, alpha, phi, the weights, sigmas and dMean) at 0.2 s and the
      layer rows after 0.1 s identical (the issue's defect 8: the
      restart was 1e-6 off in U; exact needs writePrecision 17 and
      pcorr's tolerance 1 of the case).
  bad --variant NAME
      Runs interFoam on a case with one bad entry and checks that it stops
      with a FatalIOError naming the entry.

Needs the OpenFOAM environment (scripts/foam-env.sh, which the ctest command
sources; it puts python/granseg on PYTHONPATH) and
build/lib/libgranularSegregation.so (./Allwmake).
"""

import argparse
import math
import os
import re
import shutil
import subprocess
import sys

from granseg import bagnold, foamcase, foamdict, runcase


# Friction sets (model-notes.md): the paper's at 30 deg (I_theta ~ 1.71,
# surface speed 3.9 m/s) and Jop et al.'s glass beads at 25 deg, a
# moderate I (I_theta ~ 0.13, surface speed 0.31 m/s)
PARAMETER_SETS = {
    "paper": {"theta": "30", "muS": "0.176", "mu2": "0.643", "I0": "0.279"},
    "glassBeads": {"theta": "25", "muS": "0.382", "mu2": "0.643", "I0": "0.279"},
    # The partially regularised law differs from Jop's only below I_N ~ 8e-4:
    # same Bagnold state, run through the other branch of the selection
    "paperBarkerGray": {"theta": "30", "muS": "0.176", "mu2": "0.643", "I0": "0.279",
                        "law": "barkerGray2017Partial"},
}

# Simulated time of a steady test: long against the time the unbalanced
# bed needs to visibly change (without the slope force the bed loses more
# than 20 % of its surface speed in 0.5 s), short in wall time (~ seconds)
END_TIME = "1"

PROOF_LINES = [
    "Selecting viscosityModel muI for nu1 (phase solid)",
    "muI (nu1): granular pressure p - pRef from field p",
    "Selecting fvOption chuteSlopeForce 'chuteSlope'",
    "chuteSlopeForce 'chuteSlope': applying",
]


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def copy_case(top, work):
    """A clean copy of the case's inputs in work/."""
    foamcase.copy_case(os.path.join(top, "cases", "periodicChute"), work)
    # The Bagnold tests are of the monodisperse bed (d of chuteParameters):
    # the case's size segregation (dqmomSegregation) is switched off
    set_entry(os.path.join(work, "system", "functions"), "segregation/enabled", "false")


def set_entry(path, key, value):
    try:
        foamdict.set_entry(path, key, value)
    except foamdict.DictionaryError as e:
        fail(str(e))


def check_library():
    lib = os.path.join(os.environ.get("FOAM_USER_LIBBIN", ""), "libgranularSegregation.so")
    if not os.path.isfile(lib):
        fail("%s not found: build it with ./Allwmake (or source scripts/foam-env.sh)" % lib)


def check_log(log_path, extra=()):
    log = open(log_path, errors="replace").read()
    if "Could not load" in log:
        fail("%s: a library did not load" % log_path)
    if "dqmomSegregation segregation:" in log:
        fail("%s: the size segregation ran: the monodisperse bed was expected" % log_path)
    for line in PROOF_LINES + list(extra):
        if line not in log:
            fail("%s: no proof line '%s'" % (log_path, line))
        print("log: found '%s'" % line)


def rms(values):
    return math.sqrt(sum(v * v for v in values) / len(values))


def steady(args):
    check_library()
    copy_case(args.top, args.work)
    params_path = os.path.join(args.work, "constant", "chuteParameters")
    for key, value in PARAMETER_SETS[args.set].items():
        set_entry(params_path, key, value)
    control = os.path.join(args.work, "system", "controlDict")
    set_entry(control, "endTime", END_TIME)
    set_entry(control, "writeInterval", "0.5")

    P = foamdict.read(params_path)
    flow = bagnold.Bagnold.from_parameters(P)
    lawLine = ["Selecting viscosityModel muI for nu1 (phase solid): law %s" % P["law"]]
    if args.mean_diameter_field:
        diameter = run_with_mean_diameter(args.work, flow)
        check_log(os.path.join(args.work, "log.interFoam"),
                  lawLine + ["muI (nu1): mean diameter from field dMean"])
    else:
        command = [os.path.join(args.work, "Allrun")] + (["-parallel"] if args.parallel else [])
        result = subprocess.run(command, cwd=args.work)
        if result.returncode != 0:
            fail("Allrun exited with %d (logs in %s)" % (result.returncode, args.work))
        check_log(os.path.join(args.work, "log.interFoam"), lawLine)
        diameter = None

    def analytic_velocity(z):
        if diameter is None:
            return flow.velocity(z)
        return flow.velocity_with_diameter(z, diameter)

    def local_diameter(z):
        return P["d"] if diameter is None else diameter(z)
    time = foamcase.latest_time(args.work)
    if abs(float(time) - float(END_TIME)) > 1e-9:
        fail("latest time %s, expected %s" % (time, END_TIME))
    z = foamcase.read_field(args.work, "0", "C")[:, 2]
    u = foamcase.read_field(args.work, time, "U")[:, 0]
    p = foamcase.read_field(args.work, time, "p")
    nu = foamcase.read_field(args.work, time, "nu1")
    rows = sorted(zip(z, u, p, nu))
    bed = [r for r in rows if r[0] < flow.H]
    height = foamdict.get(os.path.join(args.work, "system", "blockMeshDict"), "height")
    tanTheta = math.tan(flow.theta)
    us = analytic_velocity(flow.H)

    # 1. Velocity against the analytic Bagnold profile. 2 %: the task's
    # accuracy target; the discrete steady state of 1 mm cells is within
    # 0.6 % (20 s runs), the surface cell lagging most (first-order
    # representation of the free surface)
    errors = [ui - analytic_velocity(zi) for zi, ui, _, _ in bed]
    rmsError = rms(errors) / us
    print("velocity: surface speed %.5g m/s (analytic %.5g), RMS error %.4f %% of it, "
          "max %.4f %%" % (bed[-1][1], us, 100 * rmsError,
                           100 * max(abs(e) for e in errors) / us))
    if not rmsError <= 0.02:
        fail("RMS velocity error %.4g %% of the surface speed > 2 %%" % (100 * rmsError))

    # 2. mu = tan(theta) in the bulk, two ways: the model's own viscosity
    # (tau / p_g = rho_b nu gammaDot / p_g) and the Jop law at the sampled
    # I. gammaDot by central differences, which is what 'Gauss linear' does
    # on this uniform mesh. Bulk: 1 mm above the base to 3 mm below the
    # surface, where the central difference of the sqrt(H - z) shear rate
    # is accurate to ~0.3 %; 1 % leaves room for the transient.
    worstModel = worstLaw = worstAgreement = 0.0
    for i in range(1, len(bed) - 1):
        zi, ui, pi, nui = bed[i]
        if flow.H - zi < 3e-3:
            continue
        gammaDot = (bed[i + 1][1] - bed[i - 1][1]) / (bed[i + 1][0] - bed[i - 1][0])
        pg = pi - P["pRef"]
        muModel = P["rhoBulk"] * nui * gammaDot / pg
        inertial = local_diameter(zi) * gammaDot / math.sqrt(pg / P["rhoP"])
        muLaw = bagnold.jop_mu(P["muS"], P["mu2"], P["I0"], inertial)
        worstModel = max(worstModel, abs(muModel / tanTheta - 1))
        worstLaw = max(worstLaw, abs(muLaw / tanTheta - 1))
        worstAgreement = max(worstAgreement, abs(muModel - muLaw) / tanTheta)
    print("mu in the bulk: max |mu_model/tan(theta) - 1| = %.3g, max |mu(I)/tan(theta) - 1| "
          "= %.3g, max |mu_model - mu(I)|/tan(theta) = %.3g"
          % (worstModel, worstLaw, worstAgreement))
    if not worstModel <= 0.01 or not worstLaw <= 0.01:
        fail("mu differs from tan(theta) by more than 1 % in the bulk")
    # The model's nu must be the Jop law itself (same gammaDot, p_g, d, rho_p):
    # only the regularisation (gammaDotMin = 1e-3 1/s against ~10-400 1/s)
    # separates them
    if not worstAgreement <= 1e-3:
        fail("the model's viscosity differs from the Jop law by %.3g" % worstAgreement)

    # 3. p_g = p - pRef: the overburden of the bed and of the air above
    # (hydrostatic to solver tolerance; 0.1 % of the base pressure)
    gc = flow.gc
    pBase = P["rhoBulk"] * gc * flow.H
    worstP = 0.0
    for zi, _, pi, _ in bed:
        expected = P["rhoBulk"] * gc * (flow.H - zi) + P["rhoAir"] * gc * (height - flow.H)
        worstP = max(worstP, abs(pi - P["pRef"] - expected))
    print("p_g: max deviation from the linear overburden %.3g Pa (%.3g %% of %.4g Pa)"
          % (worstP, 100 * worstP / pBase, pBase))
    if not worstP <= 1e-3 * pBase:
        fail("p - pRef is not the linear overburden")
    # 4. The air is not driven by the slope: chuteSlopeForce leaves out the
    # ambient density (referenceDensity = rho_air), so the air under the
    # slip lid only follows the bed: it starts at the analytic surface speed
    # (initBagnold.py) and may not exceed it by more than 2 %. With the air's
    # weight included it would gain g sin(theta) t, about 5 m/s per second.
    air = [r for r in rows if r[0] > flow.H + 1e-3]
    uAir = max(abs(r[1]) for r in air)
    print("air: max speed %.4g m/s, analytic bed surface %.4g m/s" % (uAir, us))
    if not uAir <= 1.02 * us:
        fail("the air moves faster (%.4g m/s) than the bed's surface (%.4g m/s): "
             "is the slope force applied to the air's own weight?" % (uAir, us))
    print("PASS: %s set%s, theta %s deg, RMS error %.4f %% of %.4g m/s"
          % (args.set, " with a mean diameter field" if diameter else "",
             P["theta"], 100 * rmsError, us))


# Depth-varying mean diameter for the meanDiameterField test: 1 mm at the
# base to 2 mm at the surface (a segregated bed, large grains on top),
# against the constant d = 1.25 mm of the dictionary
def mean_diameter(z, H):
    return 1.0e-3 + 1.0e-3 * min(max(z / H, 0.0), 1.0)


def run_app(work, app):
    try:
        runcase.run(app, work)
    except runcase.RunError as e:
        fail(str(e))


def run_with_mean_diameter(work, flow):
    """The case's Allrun steps, plus a registered field dMean (read by the
    stock readFields function object, as the DQMOM function object would
    publish it) and the analytic start for that d(z)."""
    with open(os.path.join(work, "system", "functions"), "a") as f:
        f.write("\nmeanDiameter\n{\n    type readFields;\n    libs (fieldFunctionObjects);\n"
                "    fields (dMean);\n}\n")
    shutil.copytree(os.path.join(work, "0.orig"), os.path.join(work, "0"))
    run_app(work, ["blockMesh"])
    run_app(work, ["postProcess", "-func", "writeCellCentres", "-time", "0"])
    run_app(work, ["setFields"])
    run_app(work, ["/usr/bin/python3", "initBagnold.py", "."])

    def diameter(z):
        return mean_diameter(z, flow.H)

    z = foamcase.read_field(work, "0", "C")[:, 2]
    dMean = os.path.join(work, "0", "dMean")
    text = open(os.path.join(work, "0.orig", "alpha.solid")).read()
    text = text.replace("object      alpha.solid;", "object      dMean;")
    text = re.sub(r"dimensions\s[^;]*;", "dimensions      [0 1 0 0 0 0 0];", text)
    text = re.sub(r"top\s*\{[^}]*\}", "top\n    {\n        type            zeroGradient;\n    }",
                  text)
    open(dMean, "w").write(text)
    foamcase.write_internal_field(dMean, "scalar", [diameter(zi) for zi in z])
    surface = flow.velocity_with_diameter(flow.H, diameter)
    foamcase.write_internal_field(os.path.join(work, "0", "U"), "vector",
                                  [(flow.velocity_with_diameter(zi, diameter) if zi < flow.H
                                    else surface, 0.0, 0.0) for zi in z])
    run_app(work, ["interFoam"])
    return diameter


RESTART_FIELDS = ("U", "p_rgh", "alpha.solid", "phi", "weight1", "weight2", "sigma1", "sigma2",
                  "dMean")


def restart(args):
    # Bit for bit: the written values are read back exactly (17 digits),
    # so any difference is a difference of the runs; the first run's
    # figure (before the fix) was 5.7e-7 of U in the bed, 2e-2 of the
    # weights in nearly empty cells.
    check_library()
    runs = {}
    for name, end in (("full", "0.2"), ("part", "0.1")):
        work = os.path.join(args.work, name)
        foamcase.copy_case(os.path.join(args.top, "cases", "periodicChute"), work)
        control = os.path.join(work, "system", "controlDict")
        set_entry(control, "endTime", end)
        set_entry(control, "writeInterval", "0.1")
        shutil.copytree(os.path.join(work, "0.orig"), os.path.join(work, "0"))
        for app in (["blockMesh"], ["postProcess", "-func", "writeCellCentres", "-time", "0"],
                    ["setFields"], ["/usr/bin/python3", "initBagnold.py", "."], ["interFoam"]):
            run_app(work, app)
        runs[name] = work
    part = runs["part"]
    set_entry(os.path.join(part, "system", "controlDict"), "endTime", "0.2")
    os.rename(os.path.join(part, "log.interFoam"), os.path.join(part, "log.interFoam.0"))
    run_app(part, ["interFoam"])
    log = open(os.path.join(part, "log.interFoam"), errors="replace").read()
    if "reading weight1 from time 0.1" not in log or "Starting time loop" not in log:
        fail("restart: log.interFoam does not show the function object's fields read at 0.1")
    for name in RESTART_FIELDS:
        a = open(os.path.join(runs["full"], "0.2", name)).read().split("internalField", 1)[1]
        b = open(os.path.join(part, "0.2", name)).read().split("internalField", 1)[1]
        if a != b:
            fa = foamcase.read_field(runs["full"], "0.2", name)
            fb = foamcase.read_field(part, "0.2", name)
            worst = max(abs(x - y) for x, y in zip(fa.ravel(), fb.ravel()))
            fail("restart: %s at 0.2 s differs from the uninterrupted run's (largest"
                 " difference %.3g, largest value %.3g)" % (name, worst, abs(fa).max()))
    full_rows = open(os.path.join(runs["full"], "postProcessing", "segregation", "0",
                                  "layers.dat")).read().splitlines()
    part_rows = open(os.path.join(part, "postProcessing", "segregation", "0.1",
                                  "layers.dat")).read().splitlines()[1:]
    if len(part_rows) < 3 or not set(part_rows) <= set(full_rows):
        fail("restart: the %d layer rows after 0.1 s are not those of the uninterrupted run"
             % len(part_rows))
    print("PASS: restart at 0.1 s reproduces the uninterrupted run at 0.2 s bit for bit"
          " (%s; %d layer rows)" % (", ".join(RESTART_FIELDS), len(part_rows)))


# name: (file, edit, entry the error must name)
def _replace(path, old, new):
    text = open(path).read()
    if old not in text:
        fail("%s: '%s' not found" % (path, old))
    open(path, "w").write(text.replace(old, new, 1))


BAD_VARIANTS = {
    "mu2BelowMuS": ("constant/transportProperties", "mu2         $mu2;", "mu2 0.1;", "'mu2'"),
    "missingD": ("constant/transportProperties", "d           $d;", "", "'d'"),
    "negativeRhoP": ("constant/transportProperties", "rhoP        $rhoP;", "rhoP -2000;",
                     "'rhoP'"),
    "unknownLaw": ("constant/transportProperties", "law         $law;", "law jop2007;",
                   "'law'"),
    "gNotNormal": ("constant/g", "(0 0 -8.495709211)", "(4.905 0 -8.495709211)",
                   "'flowDirection'"),
    # theta 25 on the constant/g of 30 deg (issue 19): |g| = 9.37 m/s^2 otherwise
    "thetaNotG": ("constant/fvOptions", "theta           $theta;", "theta 25;",
                  "Entry 'theta' 25 in dictionary"),
}


def bad(args):
    check_library()
    copy_case(args.top, args.work)
    path, old, new, named = BAD_VARIANTS[args.variant]
    _replace(os.path.join(args.work, path), old, new)
    shutil.copytree(os.path.join(args.work, "0.orig"), os.path.join(args.work, "0"))
    for app in (["blockMesh"], ["interFoam"]):
        with open(os.path.join(args.work, "log." + app[0]), "w") as log:
            result = subprocess.run(app, cwd=args.work, stdout=log, stderr=subprocess.STDOUT)
        if app[0] == "blockMesh" and result.returncode != 0:
            fail("blockMesh failed")
    log = open(os.path.join(args.work, "log.interFoam"), errors="replace").read()
    if result.returncode == 0:
        fail("interFoam accepted the bad entry (%s)" % args.variant)
    if "Could not load" in log:
        fail("the library did not load")
    m = re.search(r"FOAM FATAL IO ERROR:?\s*\n(.*?)\n\s*\n", log, flags=re.S)
    if not m:
        fail("no FatalIOError in log.interFoam")
    message = m.group(1).strip()
    print("FatalIOError: " + message.replace("\n", " | "))
    if named not in message:
        fail("the FatalIOError does not name %s" % named)
    print("PASS: %s gives a FatalIOError naming %s" % (args.variant, named))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--top", required=True, help="repository root (SEG_TOP)")
    parser.add_argument("--work", required=True, help="folder for the case copy")
    sub = parser.add_subparsers(dest="mode")
    s = sub.add_parser("steady")
    s.add_argument("--set", choices=sorted(PARAMETER_SETS), required=True)
    s.add_argument("--parallel", action="store_true")
    s.add_argument("--mean-diameter-field", action="store_true",
                   help="run with a registered depth-varying field dMean")
    sub.add_parser("restart")
    b = sub.add_parser("bad")
    b.add_argument("--variant", choices=sorted(BAD_VARIANTS), required=True)
    args = parser.parse_args()
    if args.mode == "steady":
        steady(args)
    elif args.mode == "bad":
        bad(args)
    elif args.mode == "restart":
        restart(args)
    else:
        parser.error("expected 'steady', 'restart' or 'bad'")


if __name__ == "__main__":
    main()
