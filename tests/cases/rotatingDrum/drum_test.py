#!/usr/bin/python3
"""Case test of cases/rotatingDrum: runs the case's own ./Allrun on a clean
copy (foamcase.copy_case) in WORK/<test>, serial, and checks what it wrote
with granseg.drum.

  rolling   1 rev/s for 1.5 s: after 0.85 s (the spin-up) the dynamic angle of repose lies
            between atan(mu_s) = 20.2 deg and atan(mu_2) = 40.0 deg at every
            write time and varies by less than 1 deg; a flowing layer
            exists (the tangential velocity crosses zero at delta below the
            surface) and its surface speed at the centre lies within the
            bounds of the bed's return flux omega (R^2 - delta^2) / 2 (at
            least that flux over delta, at most twice a linear profile's;
            measured 0.88 of the linear profile's); the granular volume (volIntegrate of
            alpha.solid, every step) stays within 3 % of its start (the
            staircase wall's flux gains solid: 0.2-1.9 % in the first
            1.5 s, depending on the time steps, README.md "Granular
            volume"; the wall-flux balance below is the exact check); the bed's pressure is
            granular: at every write time at most 5 % of the bed's cells
            below pRef (granseg.drumstress.check_bed_pressure; measured
            0.1 %) and no muI warning of it in the log
  predictorUnstable  the same drum with interFoam's momentum predictor on
            (Allrun -predictor yes), 0.5 s: the bed held at nuMax loses its
            granular pressure (20-70 % of the bed below pRef from 0.25 s
            on, 40-70 % in 3 s runs): muI must warn of it, once per write
            time, at one write time from 0.25 s on or more, and
            check_bed_pressure must refuse the run from 0.25 s on (a
            detector that stays silent here fails the test)
  tiltHeld  the drum at rest, gravity tilted by 5 deg (Allrun -tilt 5,
            which runs without the momentum predictor,
            0.5 s), below atan(mu_s) = 20.2 deg: the largest bed speed
            (alpha > 0.5) at every write time stays below
            granseg.drum.creep_bound, the film speed g sin(tilt) R^2 /
            (2 nuMax) + R gammaDotMin = 3.0e-4 m/s of a bed held only by
            the regularised viscosity (measured: 4.7e-5 m/s at 0.5 s,
            the creep spinning up; README.md "The drum at rest"). Broken
            on purpose (2026-12-23): with Allrun -predictor yes the speed
            grows from round-off to 0.04 m/s and the test fails
  tiltFlows the same at 45 deg, above atan(mu_2) = 40.0 deg, where no
            inertial number balances the slope: the bed must flow, i.e.
            exceed its creep bound (1.8e-3 m/s) ten times at some write
            time (a held bed cannot exceed it at all; measured 0.148 m/s
            at 0.2 s, the avalanche then slowing as the surface flattens).
            Broken on purpose (2026-12-23): at 5 deg it fails (4.7e-5 m/s)
  closedBox the drum's square (40 x 40 cells of 1.25 mm, no circle cut
            out) turned at 1 rev/s by rotatingWallVelocity, which moves
            every face along itself (no flux through the wall: the
            domain is closed), with the segregation on (system/segregation:
            gravity direction, 2 nodes), 0.4 s: the granular volume and
            both node volumes of mixing.dat stay constant to 2e-8 relative
            (conservation: MULES' alpha flux and the function object's
            node fluxes sum to zero over a closed domain), while the bed
            moves (mean |U| of the granular phase above 0.01 m/s) and
            segregates (segregation index grows). Measured: classes 3e-10
            to 1.02e-8 with the rough-base chute set of system/segregation
            (2e-10 to 6e-9 with the flat-base set), growing linearly in
            time; the cause is MULESCorr's undershoots (alpha down to
            -8e-6), which the transport clips at zero to keep its matrix
            an M-matrix (closedBoxBounded: without them 3e-12). 2e-8: the
            larger measurement with a factor 2 for the segregation's
            strength, which sets how unlike the clipped surface cells are
  closedBoxBounded  the same with MULESCorr no (explicit MULES, undershoots
            below 1e-7): every class to 1e-10 (measured 3e-12), which
            shows that the class transport itself is conservative;
            closedBox also runs the stock samplers of the case's
            system/sampling (a cellZone mean, probes, a line: see
            docs/sampling.md) and checks them against numpy
  wallNoSource  a wall is no source of grains: the shipped drum (its
            staircase wall carries the rigid rotation in on one face of a
            step and out on the next), classes, 0.05 s, then every cell set
            to the smallest class alone and restarted to 0.3 s from the
            written fields (their wall patches as the function object made
            them): the other nine classes must stay empty (volume below
            1e-12 of the granular volume). Broken on purpose (2026-12-24):
            with the walls' inletOutlet of the PSD, as before, the inflow
            faces inject all ten classes
  classBalance  the shipped drum (staircase wall), classes, the
            segregation on, 0.2 s, alpha and p_rgh solved to 1e-14 (as
            closedBox): the granular volume changes through the wall, and
            each class's volume must change by exactly its own flux there,
            the wall's sum of alphaPhi0.solid w_a, to 2e-8 of it (measured
            2.7e-9 with the wall moving 6e-3 of a class; at the case's own
            tolerances alpha's own balance misses by 3e-7). Broken on
            purpose (2026-12-24): with the walls' inletOutlet of the PSD
            the classes miss by 1.7e-3.
The log proves muI was selected and read the pressure field p; the
wall's rigid velocity was written (log.setWallVelocity); checkMesh passed.

Usage (OpenFOAM environment of scripts/foam-env.sh):
  drum_test.py --top REPO --work DIR rolling
Exit status 0 when every check passes, 1 otherwise (one line per failure).
"""

import argparse
import csv
import math
import os
import re
import shutil
import subprocess
import sys

import numpy as np

from granseg import drum, drumstress, foamcase, foamdict, heap, runcase

FAILURES = []


def expect(condition, message):
    if not condition:
        FAILURES.append(message)
    return bool(condition)


def run_case(top, work, name, args, copy=True):
    case = os.path.join(work, name)
    if copy:
        case = foamcase.copy_case(os.path.join(top, "cases", "rotatingDrum"), case)
    env = dict(os.environ, SEG_TOP=top)
    log = os.path.join(case, "log.Allrun")
    with open(log, "w") as f:
        rc = subprocess.call([os.path.join(case, "Allrun"), "-np", "1", "-no-report"] + args,
                             cwd=case, stdout=f, stderr=subprocess.STDOUT, env=env)
    if rc != 0:
        raise runcase.RunError("Allrun %s failed (exit %d), see %s" % (" ".join(args), rc, log))
    text = runcase.read_log(case)
    expect("Selecting viscosityModel muI" in text, "%s: muI not selected (log.interFoam)" % name)
    expect("granular pressure p - pRef from field p" in text,
           "%s: muI did not use the pressure field p" % name)
    expect("Could not load" not in text, "%s: a library failed to load" % name)
    expect("wall faces" in foamcase.read_text(os.path.join(case, "log.setWallVelocity")),
           "%s: log.setWallVelocity has no wall faces" % name)
    return case


def test_rolling(top, work):
    case = run_case(top, work, "rolling", ["-end", "1.5"])
    params = drum.read_parameters(case)
    _, results = drum.analyse_run(case, 0.85)
    expect(len(results) >= 5, "rolling: %d write times after 0.85 s, expected >= 5"
           % len(results))
    lo, hi = (math.degrees(math.atan(float(params[k]))) for k in ("muS", "mu2"))
    angles = np.array([r["angle_deg"] for _, r in results])
    print("angles after 0.85 s: %s deg" % np.round(angles, 2).tolist())
    expect(np.all((angles > lo) & (angles < hi)),
           "rolling: angles %s outside (%.2f, %.2f) deg" % (angles.tolist(), lo, hi))
    expect(np.ptp(angles) < 1.0, "rolling: the angle varies by %.2f deg >= 1 deg" % np.ptp(angles))
    omega, R = abs(float(params["omega"])), params["R_m"]
    for t, r in results:
        k = drum.centre_index(r["stations"])
        us, delta = r["u_s"][k], r["delta"][k]
        if not expect(np.isfinite(delta) and 0 < delta < R,
                      "rolling t = %g: no flowing layer (delta %s)" % (t, delta)):
            continue
        # Mass: through the axis the layer carries what the bed below it
        # brings up turning rigidly, omega (R^2 - delta^2) / 2 per unit
        # width. A speed falling from u_s at the surface to 0 at delta
        # carries at most u_s delta, so u_s >= that flux / delta; a linear
        # profile carries u_s delta / 2. The lower bound is strict (0.9 for
        # the interpolation and a surface 1-2 mm off the axis); the upper is
        # twice the linear profile's (measured 0.88 of it)
        linear = omega * (R * R - delta * delta) / delta
        expect(0.45 * linear < us < 2.0 * linear,
               "rolling t = %g: centre surface speed %.4g m/s outside (%.4g, %.4g) m/s, the "
               "bounds the bed's return flux sets for a layer of %.2f mm"
               % (t, us, 0.45 * linear, 2.0 * linear, 1e3 * delta))
    try:
        pressure = drumstress.check_bed_pressure(case, 0.1)
        print("bed pressure (t, share below pRef, lowest p - pRef): %s" % pressure)
    except drumstress.StressError as e:
        expect(False, "rolling: %s" % e)
    expect(PRESSURE_WARNING not in runcase.read_log(case),
           "rolling: muI warned that the bed's pressure is not granular (log.interFoam)")
    series = drum.read_series(case, "solidVolume")
    expect(series is not None, "rolling: no postProcessing/solidVolume")
    if series is not None:
        drift = np.max(np.abs(series[1] / series[1][0] - 1))
        print("granular volume: largest relative change %.2e" % drift)
        expect(drift < 0.03, "rolling: granular volume changes by %.2e >= 0.03" % drift)
        # Conservation: interFoam's MULES keeps the bed's volume to round-off
        # (solver tolerances), so its whole change is what the staircase
        # wall let through. The integral's own error comes from the 6
        # digits of the series' time column (the steps' lengths); measured
        # 4e-5 of the change. 1e-3 leaves a margin of 25 and fails if a
        # tenth of the change came from elsewhere.
        inflow = drum.wall_inflow(case)
        expect(inflow is not None, "rolling: no postProcessing/wallSolidFlux")
        if inflow is not None:
            t, v_in = inflow
            changed = series[1][-1] - series[1][0]
            entered = v_in[-1] - np.interp(series[0][0], t, v_in)
            mismatch = abs(changed - entered) / max(abs(changed), 1e-12 * series[1][0])
            print("granular volume change %.5e m^3, through the wall %.5e m^3 (%.1e of the "
                  "change apart)" % (changed, entered, mismatch))
            expect(mismatch < 1e-3, "rolling: the granular volume changed by %.5e m^3 but the "
                   "wall let in %.5e m^3 (%.1e of the change apart, expected < 1e-3)"
                   % (changed, entered, mismatch))


PRESSURE_WARNING = "have p - pRef < 0"


def test_predictor_unstable(top, work):
    case = run_case(top, work, "predictorUnstable", ["-end", "0.5", "-predictor", "yes"])
    text = runcase.read_log(case)
    warned = re.findall(r"at t = (\S+) s: (\S+) % of the cells of alpha.solid > 0.5 "
                        + re.escape(PRESSURE_WARNING), text)
    times = [float(t) for t, _ in warned]
    print("muI warnings (t, share %%): %s" % warned)
    expect(len(times) == len(set(times)), "predictorUnstable: muI warned more than once in a "
           "time step: %s" % times)
    expect(any(t >= 0.25 for t in times), "predictorUnstable: muI did not warn of the bed's "
           "pressure at a write time from 0.25 s on (warned at %s s)" % times)
    print("bed pressure (t, share below pRef, lowest p - pRef): %s"
          % drumstress.bed_pressure(case, 0.25))
    try:
        drumstress.check_bed_pressure(case, 0.25)
        expect(False, "predictorUnstable: check_bed_pressure accepts the run from 0.25 s on")
    except drumstress.StressError as e:
        print("refused: %s" % e)


def test_tilt(top, work, name, tilt, held):
    case = run_case(top, work, name, ["-tilt", repr(tilt)])
    params = drum.read_parameters(case)
    expect(float(params["omega"]) == 0.0 and float(params["tilt"]) == tilt,
           "%s: Allrun -tilt did not set omega 0 and tilt %g" % (name, tilt))
    slope = math.tan(math.radians(tilt))
    if held:
        expect(slope < float(params["muS"]), "%s: tan(tilt) %.3f not below mu_s %s"
               % (name, slope, params["muS"]))
    else:
        expect(slope > float(params["mu2"]), "%s: tan(tilt) %.3f not above mu_2 %s"
               % (name, slope, params["mu2"]))
    bound = drum.creep_bound(params)
    mesh = drum.Mesh.read(case)
    speeds = []
    for t, write in drum.write_times(case, 1e-12):
        alpha, U = drum.read_snapshot(case, write)
        n = len(mesh.x)
        speeds.append((t, drum.bed_speed_statistics(mesh, drum.expand(alpha, n),
                                                    drum.expand(U, n))[0]))
    expect(len(speeds) >= 5, "%s: %d write times, expected >= 5" % (name, len(speeds)))
    print("%s: creep bound %.3e m/s; largest bed speed %s" % (
        name, bound, ", ".join("%.3g: %.3e" % tu for tu in speeds)))
    umax = max(u for _, u in speeds) if speeds else float("nan")
    if held:
        expect(umax <= bound, "%s: the bed at rest moves at %.3e m/s > creep bound %.3e m/s"
               % (name, umax, bound))
    else:
        expect(umax > 10 * bound, "%s: the bed above atan(mu_2) does not flow: %.3e m/s "
               "<= 10 x creep bound %.3e m/s" % (name, umax, bound))


def tight_tolerances(case, name, mules_corr=True):
    """MULES' implicit predictor (MULESCorr) and the flux converged to
    round-off, so that alpha itself is conserved to better than the 2e-8
    asked of the classes (at the case's tolerances the granular volume
    drifts by 2-3e-7 in 0.4 s); mules_corr False: explicit MULES."""
    path = os.path.join(case, "system", "fvSolution")
    text = foamcase.read_text(path)
    for block in ('"alpha.solid.*"', "p_rgh"):
        head = text.index("    %s\n    {" % block)
        end = text.index("}", head)
        body = re.sub(r"tolerance\s+[^;]+;", "tolerance       1e-14;", text[head:end])
        if not mules_corr:
            body = body.replace("MULESCorr       yes;", "MULESCorr       no;")
        expect(body != text[head:end], "%s: no tolerance in solvers.%s" % (name, block))
        text = text[:head] + body + text[end:]
    with open(path, "w") as f:
        f.write(text)


def test_closed_box(top, work, name="closedBox", mules_corr=True, bound=2e-8):
    case = foamcase.copy_case(os.path.join(top, "cases", "rotatingDrum"),
                              os.path.join(work, name))
    with open(os.path.join(case, "constant", "runVariant"), "w") as f:
        f.write("nCells 40;\nendTime 0.4;\nwriteInterval 0.1;\nsegregation true;\n"
                "nProcs 1;\n")

    def run(*cmd):
        runcase.run(list(cmd), case)

    run("blockMesh")
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))
    run("setFields")
    run("foamDictionary", "-entry", "boundaryField.wall", "-set",
        "{ type rotatingWallVelocity; origin (0 0 0); axis (0 1 0); omega 6.283185307; "
        "value uniform (0 0 0); }", "0/U")
    # the classes method: each class volume is a conserved quantity (DQMOM's
    # node volumes are not: its diffusion sources move volume between nodes)
    run("foamDictionary", "-entry", "segregation.method", "-set", "classes", "system/segregation")
    run("foamDictionary", "-entry", "segregation.nodes", "-remove", "system/segregation")
    # mixing.dat's default 8 digits would round the volumes at ~1e-9 relative
    run("foamDictionary", "-entry", "segregation.writePrecision", "-set", "15",
        "system/segregation")
    tight_tolerances(case, name, mules_corr)
    run("interFoam")
    text = runcase.read_log(case)
    expect("segregationDirection gravity: a_s = -g" in text,
           "%s: no gravity direction in the log" % name)
    path = os.path.join(case, "postProcessing", "segregation", "0", "mixing.dat")
    rows = list(csv.DictReader(open(path)))
    expect(len(rows) >= 4, "%s: %d rows in mixing.dat, expected >= 4" % (name, len(rows)))
    keys = [k for k in rows[0] if k.startswith("volume_")]
    expect(len(keys) == 10, "%s: %d class volume columns, expected 10" % (name, len(keys)))
    for key in keys:
        v = np.array([float(r[key]) for r in rows])
        drift = np.max(np.abs(v / v[0] - 1))
        print("%s: %s relative drift %.2e" % (name, key, drift))
        expect(drift < bound, "%s: %s drifts by %.2e >= %g" % (name, key, drift, bound))
    series = drum.read_series(case, "solidVolume")
    drift = np.max(np.abs(series[1] / series[1][0] - 1))
    print("%s: granular volume relative drift %.2e" % (name, drift))
    expect(drift < bound, "%s: granular volume drifts by %.2e >= %g" % (name, drift, bound))
    speed = drum.read_series(case, "bedSpeed")
    print("%s: granular mean |U| at the end %.3g m/s" % (name, speed[1][-1]))
    expect(speed[1][-1] > 0.01, "%s: the bed does not move (%.3g m/s)" % (name, speed[1][-1]))
    si = [float(r["segregationIndex"]) for r in rows]
    print("%s: segregation index %s" % (name, ["%.3g" % v for v in si]))
    expect(si[-1] > si[0], "%s: the segregation index does not grow (%s)" % (name, si))
    if mules_corr:
        check_sampling(case, run)


def test_wall_no_source(top, work):
    name = "wallNoSource"
    case = foamcase.copy_case(os.path.join(top, "cases", "rotatingDrum"),
                              os.path.join(work, name))
    foamdict.set_entry(os.path.join(case, "constant", "drumParameters"), "writeInterval", "0.05")
    segregation = os.path.join(case, "system", "segregation")
    foamdict.set_entry(segregation, "segregation/method", "classes")
    foamdict.remove_entry(segregation, "segregation/nodes")
    foamdict.set_entry(segregation, "segregation/writePrecision", "15", add=True)
    case = run_case(top, work, name, ["-end", "0.05", "-segregation"], copy=False)
    text = foamcase.read_text(os.path.join(case, "0.05", "weight1"))
    wall = re.search(r"\n\s*wall\s*\{\s*type\s+(\w+)", text)
    expect(wall and wall.group(1) == "zeroGradient",
           "%s: weight1's wall patch is %s, expected zeroGradient"
           % (name, wall.group(1) if wall else "missing"))
    for a in range(1, 11):
        runcase.run(["foamDictionary", "-entry", "internalField", "-set",
                     "uniform %d" % (a == 1), "0.05/weight%d" % a], case, "log.foamDictionary")
    foamdict.set_entry(os.path.join(case, "constant", "runVariant"), "endTime", "0.3")
    foamdict.set_entry(os.path.join(case, "system", "controlDict"), "startFrom", "latestTime")
    runcase.run(["interFoam"], case, "log.interFoam.restart")
    mixing = heap.read_mixing(case)[0]   # both runs' mixing.dat, in time order
    expect(mixing["t_s"][-1] > 0.29, "%s: the restart did not reach 0.3 s" % name)
    total = mixing["granularVolume_m3"][-1]
    others = [k for k in mixing if k.startswith("volume_")][1:]   # all but the smallest
    expect(len(others) == 9, "%s: %d other class columns, expected 9" % (name, len(others)))
    worst = max(mixing[k][-1] for k in others) / total
    print("%s: largest other class at %g s: %.2e of the granular volume"
          % (name, mixing["t_s"][-1], worst))
    expect(worst < 1e-12, "%s: a class the bed does not hold appeared through the wall "
           "(%.2e of the granular volume)" % (name, worst))


CLASS_BOOKKEEPING = """
// Written by drum_test.py classBalance: after the function object, every
// step, each class's granular volume and its net flux through the wall
classVolume
{
    type            volFieldValue;
    libs            (fieldFunctionObjects);
    writeControl    timeStep;
    writeInterval   1;
    writePrecision  15;
    log             false;
    writeFields     false;
    regionType      all;
    operation       weightedVolIntegrate;
    weightField     alpha.solid;
    fields          (%(fields)s);
}
wallClassFlux
{
    $classVolume;
    type            surfaceFieldValue;
    regionType      patch;
    name            wall;
    operation       weightedSum;
    weightField     alphaPhi0.solid;
}
"""


def read_dat(case, name):
    """postProcessing/<name>/0/*.dat: (t, values per row)."""
    folder = os.path.join(case, "postProcessing", name, "0")
    files = sorted(f for f in os.listdir(folder) if f.endswith(".dat"))
    rows = [line.split() for f in files for line in open(os.path.join(folder, f))
            if line.strip() and not line.startswith("#")]
    return (np.array([float(r[0]) for r in rows]),
            np.array([[float(v) for v in r[1:]] for r in rows]))


def test_class_balance(top, work):
    """The shipped drum (staircase wall, classes, the segregation on) for
    0.2 s: its granular volume is not conserved (the wall lets the rigid
    rotation through, README "Granular volume"), but what crosses the wall
    is its cells' own material, so each class's volume must change by
    exactly its flux through the wall: V_a(t_n) - V_a(t_1) + sum_{k=2..n}
    dt_k F_a,k = 0, F_a the wall's sum of alphaPhi0.solid w_a (the weights'
    wall patches are zero gradient), to 2e-8 of V_a (the closed box's bound:
    MULESCorr's clipped undershoots), with alpha and p_rgh solved to
    1e-14 (at the case's tolerances alpha's own balance misses by 3e-7).
    The wall flux must matter: its integral at least 1e-6 of the
    volume."""
    name = "classBalance"
    case = foamcase.copy_case(os.path.join(top, "cases", "rotatingDrum"),
                              os.path.join(work, name))
    segregation = os.path.join(case, "system", "segregation")
    foamdict.set_entry(segregation, "segregation/method", "classes")
    foamdict.remove_entry(segregation, "segregation/nodes")
    fields = " ".join("weight%d" % a for a in range(1, 11))
    with open(segregation, "a") as f:
        f.write(CLASS_BOOKKEEPING % {"fields": fields})
    tight_tolerances(case, name)
    case = run_case(top, work, name, ["-end", "0.2", "-segregation"], copy=False)
    log = runcase.read_log(case)
    dts = np.array([float(v) for v in re.findall(r"^deltaT = (\S+)", log, flags=re.M)])
    t, V = read_dat(case, "classVolume")
    tf, F = read_dat(case, "wallClassFlux")
    expect(V.shape == (len(dts), 10) and F.shape == V.shape,
           "%s: %d steps, classVolume %s, wallClassFlux %s" % (name, len(dts), V.shape, F.shape))
    if not (V.shape == (len(dts), 10) and F.shape == V.shape):
        return
    through = np.cumsum(dts[1:, None] * F[1:], axis=0)
    residual = np.abs(V[1:] - V[0] + through) / V[0]
    moved = np.abs(through).max(axis=0) / V[0]
    worst = residual.max(axis=0)
    print("%s: %d steps; each class's volume against its wall flux: largest residual %.2e"
          " of its volume (the wall moved up to %.2e of it)"
          % (name, len(dts), worst.max(), moved.max()))
    expect(moved.max() > 1e-6, "%s: the wall moved %.2e of a class: nothing tested"
           % (name, moved.max()))
    for a in range(10):
        expect(worst[a] < 2e-8, "%s: weight%d's volume misses its wall flux by %.2e of it"
               % (name, a + 1, worst[a]))


def check_sampling(case, run):
    """The stock samplers of system/sampling (docs/sampling.md) on the last
    write time, against numpy on the written fields: the cellZone's
    alpha-weighted mean diameter, the probes' and the line's cell values
    (interpolationScheme cell: the value of the cell holding the point;
    the mesh is Cartesian, so that is the cell with the nearest centre).
    8 written digits: 1e-7 relative."""
    run("topoSet", "-dict", "system/topoSetDict.core")
    run("postProcess", "-dict", "system/sampling", "-fields", "(dMean alpha.solid U)",
        "-time", "0.4")
    run("postProcess", "-funcs", "(writeCellCentres writeCellVolumes)", "-time", "0.4")
    C = foamcase.read_field(case, "0.4", "C")
    V = foamcase.read_field(case, "0.4", "V")
    alpha = foamcase.read_field(case, "0.4", "alpha.solid")
    dmean = foamcase.read_field(case, "0.4", "dMean")
    core = np.hypot(C[:, 0], C[:, 2]) < 0.01
    expected = (alpha * V * dmean)[core].sum() / (alpha * V)[core].sum()
    path = os.path.join(case, "postProcessing", "coreMeanDiameter", "0.4", "volFieldValue.dat")
    last = [line.split() for line in open(path) if line.strip() and not line.startswith("#")][-1]
    got = float(last[1])
    print("sampling: core mean diameter %.8g m, numpy %.8g m" % (got, expected))
    expect(abs(got / expected - 1) < 1e-7, "sampling: coreMeanDiameter %.8g, numpy %.8g"
           % (got, expected))

    def cell_of(x, z):
        return int(np.argmin((C[:, 0] - x) ** 2 + (C[:, 2] - z) ** 2))

    path = os.path.join(case, "postProcessing", "bedProbes", "0.4", "dMean")
    if not os.path.isfile(path):
        path = os.path.join(case, "postProcessing", "bedProbes", "0.1", "dMean")
    rows = [line.split() for line in open(path) if line.strip() and not line.startswith("#")]
    probes = ((2e-4, -0.0051), (2e-4, -0.0151), (-0.0149, -0.0101))
    values = [float(v) for v in rows[-1][1:]]
    expect(abs(float(rows[-1][0]) - 0.4) < 1e-9, "sampling: last probe row at t = %s" % rows[-1][0])
    for (x, z), v in zip(probes, values):
        ref = dmean[cell_of(x, z)]
        expect(abs(v / ref - 1) < 1e-7, "sampling: probe (%g, %g) dMean %.8g, cell %.8g"
               % (x, z, v, ref))
    path = os.path.join(case, "postProcessing", "axisLine", "0.4",
                        "vertical_alpha.solid_dMean.csv")
    line = list(csv.DictReader(open(path)))
    expect(len(line) == 100, "sampling: %d points on the line, expected 100" % len(line))
    # relative to the largest dMean (air cells may hold dMean 0)
    worst = max(abs(float(r["dMean"]) - dmean[cell_of(2e-4, float(r["z"]))])
                for r in line) / np.abs(dmean).max()
    print("sampling: %d probes and %d line points match their cells to %.1e"
          % (len(values), len(line), worst))
    expect(worst < 1e-7, "sampling: line dMean differs from its cells by %.2e" % worst)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--top", required=True, help="the repository")
    parser.add_argument("--work", required=True, help="folder for the case copies")
    tests = {"rolling": test_rolling, "closedBox": test_closed_box,
             "tiltHeld": lambda top, work: test_tilt(top, work, "tiltHeld", 5.0, True),
             "tiltFlows": lambda top, work: test_tilt(top, work, "tiltFlows", 45.0, False),
             "predictorUnstable": test_predictor_unstable,
             "wallNoSource": test_wall_no_source,
             "classBalance": test_class_balance,
             "closedBoxBounded": lambda top, work: test_closed_box(
                 top, work, "closedBoxBounded", mules_corr=False, bound=1e-10)}
    parser.add_argument("test", choices=sorted(tests))
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    try:
        tests[args.test](args.top, args.work)
    except (runcase.RunError, OSError, ValueError) as err:
        FAILURES.append(str(err))
    for f in FAILURES:
        print("FAIL: %s" % f)
    if not FAILURES:
        print("drum %s: all checks passed" % args.test)
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
