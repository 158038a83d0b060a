#!/usr/bin/python3
"""A battery of bad and extreme reduced1d command lines, table-driven.

Every refused input (a value outside the core's ranges, core/src/ranges.cpp,
or reduced1d's own bounds; a value that is no number; a file that is no
PSD or kinematics file; a flag that would be ignored) must give
- exit status 1,
- exactly one line on stderr, naming the flag (a file's: the file),
- nothing written (the --out folder does not exist afterwards).
Every accepted extreme (the ranges' bounds, with --print-entries: the
command line only, no solve) must give exit status 0.

Usage: test_reduced1d_battery.py --reduced1d EXE [unittest options]
"""

import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
DATA = os.path.join(TOP, "tests", "reduced1d", "data")
EXE = {}

NOT_NUMBERS = ["nan", "inf", "-inf", "abc", "1e400", "-1e400", "", "1,5", "0x", "1e", "--"]
POWER = ["--drag", "power"]
SHEAR = ["--diffusivity", "shearScaled"]
ADAPTIVE = ["--time-scheme", "adaptive"]

# flag, context flags, values out of range (or meaningless)
NUMERIC = [
    ("--theta", [], ["0", "90", "-5", "1e300", "33", "9", "1e-300", "180"]),
    ("--depth", [], ["0", "-1", "1e300", "11", "1e-300", "0.001", "0.0018"]),
    ("--c", [], ["0", "-1", "0.5", "1e13", "1e300", "1e-300", "-1e300"]),
    ("--c0", POWER, ["0", "-1", "0.5", "1e13", "1e300", "1e-300"]),
    ("--p0", POWER, ["0", "-1", "1e-4", "2e9", "1e300", "1e-300"]),
    ("--beta-p", POWER, ["11", "-11", "1e300", "-1e300", "10.5"]),
    ("--I-r", POWER, ["0", "-1", "1e-7", "11", "1e300", "1e-300"]),
    ("--beta-I", POWER, ["11", "-11", "1e300", "-1e300", "-10.5"]),
    ("--D", [], ["-1", "1.5", "1e20", "1e300", "-1e-300", "-1e300"]),
    ("--D-a", SHEAR, ["-1", "101", "1e300", "-1e-300"]),
    ("--D0", SHEAR, ["-1", "2", "1e300", "-1e-300"]),
    ("--mu-s", [], ["0", "-1", "1e-4", "11", "1e300", "1e-300"]),
    ("--mu-2", [], ["0", "-1", "1e-4", "11", "1e300", "0.1", "0.176"]),
    ("--I0", [], ["0", "-1", "1e-5", "101", "1e300", "1e-300"]),
    ("--rho-p", [], ["0", "-1", "0.5", "30001", "1e300", "1e-300"]),
    ("--phi", [], ["0", "-1", "0.1", "1.01", "1e-300", "1e300"]),
    ("--g", [], ["0", "-9.81", "1e-3", "1001", "1e300", "1e-300"]),
    ("--fixed-d", [], ["0", "-1", "1e-4", "2000", "1e300", "1e-300"]),
    ("--nodes", [], ["0", "6", "-1", "1.5", "1e9", "99999999999"]),
    ("--cells", [], ["1", "0", "-5", "1000001", "2.5", "1e3"]),
    ("--t-end", [], ["0", "-1", "1e7", "1e300", "-1e-300"]),
    ("--dt", [], ["0", "-1", "1e-7", "1e-12", "1e-300"]),
    ("--time-tolerance", ADAPTIVE, ["0", "1", "2", "-1", "1e300"]),
    ("--layer-thickness", [], ["0", "-1", "1e-300", "0.02", "1e300", "0.001"]),
]
# flag, context, values: names and files
WORDS = [
    ("--method", [], ["qmom", "", "DQMOM", "classes2"]),
    ("--drag", [], ["linear", "", "Power"]),
    ("--diffusivity", [], ["x", "", "shear"]),
    ("--flow", [], ["x", "", "Bagnold"]),
    ("--time-scheme", [], ["x", "", "rk4", "BDF2"]),
    ("--segregation-velocity", [], ["x", "", "marks"]),
    ("--psd", [], ["", "/dev/zero", "/no/such/file.csv", DATA, os.path.join(DATA, "psd_binary.png"),
                   os.path.join(DATA, "psd_latin1.csv"), os.path.join(DATA, "bad_line.csv"),
                   os.path.join(DATA, "psd_boulders.csv"),
                   os.path.join(DATA, "kinematics_short.csv"),
                   "/dev/null"]),
    ("--kinematics", [], ["", "/dev/zero", "/no/such/file.csv", DATA, "/dev/null",
                          os.path.join(DATA, "kinematics_nonmonotone.csv"),
                          os.path.join(DATA, "kinematics_negative_time.csv"),
                          os.path.join(TOP, "data", "seed_psd_10class.csv")]),
]
# command lines refused as a whole (the flag named first)
COMBINATIONS = [
    ("--nodes", ["--method", "classes", "--nodes", "2"]),
    ("--nodes", ["--method", "classes", "--nodes", "1"]),
    ("--depth", ["--kinematics", os.path.join(DATA, "kinematics_short.csv"), "--depth", "0.02"]),
    ("--depth", ["--kinematics", os.path.join(DATA, "kinematics_short.csv"), "--depth", "0.0009",
                 "--psd", os.path.join(DATA, "psd_fine.csv"), "--layer-thickness", "0.0005"]),
    ("--depth", ["--fixed-d", "20", "--layer-thickness", "0.015"]),
    ("--layer-thickness", ["--depth", "0.003"]),
    ("--dt", ["--dt", "1e-6", "--cells", "2000"]),
    ("--dt", ["--time-scheme", "euler", "--cells", "1000000", "--t-end", "60"]),
    ("--steady", ["--steady", "--t-end", "1"]),
    ("--time-tolerance", ["--time-scheme", "euler", "--time-tolerance", "1e-3"]),
    ("--beta-p", ["--beta-p", "0.3"]),
    ("--D-a", ["--D-a", "0.1"]),
    ("--c", ["--drag", "power", "--c", "6e4"]),
    ("--D", ["--diffusivity", "shearScaled", "--D", "1e-5"]),
    ("--kinematics", ["--flow", "startup",
                      "--kinematics", os.path.join(DATA, "kinematics_short.csv")]),
    ("--mu-2", ["--mu-s", "0.7", "--mu-2", "0.6"]),
    ("--theta", ["--mu-s", "0.7", "--mu-2", "0.9"]),
    ("--mu-2", ["--mu-s", "0.9"]),
    ("--nodes", ["--psd", os.path.join(DATA, "two_class.csv"), "--nodes", "3"]),
]
# accepted extremes: the ranges' bounds (inclusive), the command line only
ACCEPTED = [
    ["--D", "0"], ["--D", "1"], ["--c", "1"], ["--c", "1e12"],
    POWER + ["--c0", "1", "--p0", "1e-3", "--beta-p", "-10", "--I-r", "1e-6", "--beta-I", "10"],
    POWER + ["--c0", "1e12", "--p0", "1e9", "--beta-p", "10", "--I-r", "10", "--beta-I", "-10"],
    SHEAR + ["--D-a", "0", "--D0", "0"], SHEAR + ["--D-a", "100", "--D0", "1"],
    ["--I0", "1e-4"], ["--I0", "100"], ["--rho-p", "1"], ["--rho-p", "30000"],
    ["--phi", "0.2"], ["--phi", "1"], ["--g", "0.01"], ["--g", "1000"],
    ["--fixed-d", "1.85"], ["--depth", "10", "--fixed-d", "1000", "--layer-thickness", "1"],
    ["--mu-s", "0.001", "--theta", "1"], ["--mu-2", "10", "--theta", "80"],
    ["--layer-thickness", "0.015"], ["--layer-thickness", "0.00185"],
    ["--t-end", "1e6"], ["--depth", "0.002", "--layer-thickness", "0.002"],
]


def cases():
    out = []
    for flag, context, bad in NUMERIC:
        for v in NOT_NUMBERS + bad:
            out.append((flag, context + [flag, v]))
    for flag, context, bad in WORDS:
        for v in bad:
            # a file's message names the file (the flag when there is none)
            out.append((v if v.startswith("/") else flag, context + [flag, v]))
    out += COMBINATIONS
    return out


class Battery(unittest.TestCase):
    def run_r1d(self, args, work):
        return subprocess.run([EXE["reduced1d"]] + args, cwd=work, stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, universal_newlines=True, timeout=60)

    def test_refused_inputs_name_the_flag(self):
        table = cases()
        self.assertGreaterEqual(len(table), 300)
        with tempfile.TemporaryDirectory() as work:
            for k, (flag, args) in enumerate(table):
                with self.subTest(args=args):
                    out = "run%d" % k
                    p = self.run_r1d(args + ["--out", out], work)
                    self.assertEqual(p.returncode, 1, p.stdout + p.stderr)
                    self.assertEqual(p.stderr.count("\n"), 1, p.stderr)
                    self.assertIn(flag, p.stderr)
                    self.assertFalse(os.path.exists(os.path.join(work, out)))
        print("%d refused command lines" % len(table))

    def test_accepted_extremes(self):
        with tempfile.TemporaryDirectory() as work:
            for args in ACCEPTED:
                with self.subTest(args=args):
                    p = self.run_r1d(args + ["--print-entries"], work)
                    self.assertEqual(p.returncode, 0, p.stderr)
        print("%d accepted extremes" % len(ACCEPTED))


if __name__ == "__main__":
    args = sys.argv[1:]
    if "--reduced1d" in args:
        k = args.index("--reduced1d")
        EXE["reduced1d"] = os.path.abspath(args[k + 1])
        del args[k:k + 2]
    if not EXE:
        sys.exit("usage: test_reduced1d_battery.py --reduced1d EXE")
    unittest.main(argv=[sys.argv[0]] + args, verbosity=2)
