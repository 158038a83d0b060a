#!/usr/bin/python3
"""Case tests of the run-time selectable closures of dqmomSegregation.

Each test runs Debian's /usr/bin/interFoam on the frozen periodic column of
tests/cases/dqmom/column (set up by dqmom_test.prepare, the same Bagnold
state) and checks:

  unknownTypes  segregationVelocity, dragCoefficient and diffusivityModel
                of an unknown type: FOAM FATAL IO ERROR on one line naming
                the entry, the bad type and every valid type; no time step.
  harmonic      method classes (10 sieve classes) with segregationVelocity
  logRatio      harmonic / logRatio over 1 s: the log names the closure;
                every class volume sum(alpha phi_a V) conserved to 1e-8
                (the pair exchange is antisymmetric for any kernel: only the
                linear solver's tolerance, 1e-13 per step, and round-off
                remain), fractions in [0, 1] summing to 1; the bed
                segregates (bottom-layer M1 below the top layer's by more
                than 1 %).
  powerZero     dragCoefficient power with betaP = betaI = 0 against c:
                layers.dat and the fields written at 0.2 s byte-identical
                (c0 (p/p0)^0 (I/Ir)^0 is c0 exactly on every face); power
                with betaP = 0.5 (p0 = 100 Pa, the pressure at about a
                third of the bed's depth) changes the layers (by more than
                1e-6 relative), so the pressure does enter.

Usage (with the OpenFOAM environment of scripts/foam-env.sh):
  closures_test.py --top REPO --work DIR [--lib LIB] TEST
Exit status 0 when every check passes, 1 otherwise.
"""

import filecmp
import os
import re
import sys

import dqmom_test as column

check = column.check

UNKNOWN = (
    ("segregationVelocity", "bogus", ("harmonic", "logRatio", "marks2012")),
    ("dragCoefficient", "{ type bogus; }", ("constant", "power")),
    ("diffusivityModel", "bogus", ("constant", "shearScaled")),
)


def test_unknown_types(args):
    for entry, value, valid in UNKNOWN:
        edits = {"c": None} if entry == "dragCoefficient" else {}
        case = column.prepare(args, "unknown_" + entry, 0.002, edits)
        column.add_function_entry(case, entry, value)
        rc = column.interfoam(case, allow_failure=True)
        log = column.log_text(case)
        check(rc != 0, "%s: interFoam exited 0, expected a fatal error" % entry)
        check("FOAM FATAL IO ERROR" in log, "%s: no FOAM FATAL IO ERROR" % entry)
        lines = [ln for ln in log.splitlines() if "Entry '%s'" % entry in ln]
        check(lines, "%s: no error line naming the entry" % entry)
        message = lines[0]
        check("'bogus'" in message, "%s: the error does not name the bad type: %s"
              % (entry, message))
        for name in valid:
            check(re.search(r"\b%s\b" % name, message),
                  "%s: the error does not list the valid type %s: %s" % (entry, name, message))
        check("segregation Co" not in log, "%s: the run went on past start-up" % entry)
        print("  %s: %s" % (entry, message.strip()))


def segregation_test(args, closure):
    case = column.prepare(args, closure, 1.0, {"method": "classes"})
    column.add_function_entry(case, "segregationVelocity", closure)
    column.interfoam(case)
    column.check_log(case, 1000)
    check("segregation velocity %s" % closure in column.log_text(case),
          "log.interFoam: the closure %s was not selected" % closure)
    column.check_conservation_and_bounds(case, 10, False)
    rows = column.read_layers(column.layers_file(case))
    last = max(t for t, _ in rows)
    bottom = rows[(last, "bottom")][1]
    top = rows[(last, "top")][1]
    check(bottom < 0.99 * top,
          "%s: no segregation at t = %g s: bottom M1 %.5f mm, top %.5f mm"
          % (closure, last, bottom, top))
    print("  %s: t = %g s, bottom M1 %.5f mm, top %.5f mm" % (closure, last, bottom, top))


def test_harmonic(args):
    segregation_test(args, "harmonic")


def test_log_ratio(args):
    segregation_test(args, "logRatio")


def test_power_zero(args):
    end = 0.2

    def write_at_end(case):
        column.set_entry(os.path.join(case, "system", "controlDict"), "writeInterval", repr(end))

    reference = column.prepare(args, "dragConstant", end)
    write_at_end(reference)
    column.interfoam(reference)

    def power_run(name, beta_p):
        case = column.prepare(args, name, end, {"c": None})
        column.add_function_entry(
            case, "dragCoefficient",
            "{ type power; c0 6e4; p0 100; betaP %s; Ir 0.1; betaI 0; pRef 100; }" % beta_p)
        write_at_end(case)
        column.interfoam(case)
        check("drag coefficient power" in column.log_text(case),
              "%s: the power drag coefficient was not selected" % name)
        return case

    zero = power_run("dragPowerZero", "0")
    t = column.time_dirs(reference)[-1]
    check(abs(float(t) - end) < 1e-9, "powerZero: no fields written at %g s" % end)
    check(t == column.time_dirs(zero)[-1], "powerZero: different last times")
    names = sorted(f for f in os.listdir(os.path.join(reference, t))
                   if re.match(r"(weight|sigma|node|M)\d|dMean", f))
    check(names, "powerZero: no fields written at %s" % t)
    for name in names:
        check(filecmp.cmp(os.path.join(reference, t, name), os.path.join(zero, t, name),
                          shallow=False),
              "powerZero: %s at t = %s differs from constant c" % (name, t))
    check(filecmp.cmp(column.layers_file(reference), column.layers_file(zero), shallow=False),
          "powerZero: layers.dat differs from constant c")
    print("  powerZero: layers.dat and %d fields at t = %s byte-identical" % (len(names), t))

    scaled = power_run("dragPowerP", "0.5")
    a = column.read_layers(column.layers_file(reference))
    b = column.read_layers(column.layers_file(scaled))
    change = max(abs(b[k][1] - a[k][1]) / a[k][1] for k in a)
    check(change > 1e-6, "powerZero: betaP 0.5 changes layer M1 by only %.3g" % change)
    print("  betaP 0.5: layer M1 changes by up to %.3g (relative)" % change)


TESTS = {
    "unknownTypes": test_unknown_types,
    "harmonic": test_harmonic,
    "logRatio": test_log_ratio,
    "powerZero": test_power_zero,
}


def main():
    args = column.parse_arguments(__doc__, TESTS)
    return 1 if args is None else column.run_test(TESTS, args)


if __name__ == "__main__":
    sys.exit(main())
