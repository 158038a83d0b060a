#!/usr/bin/python3
"""docs.reference: docs/reference/ is what scripts/make-reference.py
generates now, and it holds every flag the command-line parsers accept.

1. make-reference.py regenerates the pages into a temporary folder; every
   page must equal the committed one (a header table or a --help text
   changed without rerunning the script fails, with the diff).
2. Every flag the parsers compare against (f == "--flag" in
   reduced1d/src/commandLine.cpp and reduced1d/src/calibrateCommand.cpp)
   must have a row in the flag tables: commandLine.cpp's in reduced1d.md,
   calibrateCommand.cpp's in reduced1d-calibrate.md or, for the reduced1d
   model flags the calibration passes on or refuses, in reduced1d.md.

Usage: reference_test.py --top REPO --reduced1d EXE --calibrate EXE
Exit status 0 when both hold, 1 otherwise.
"""

import argparse
import difflib
import os
import re
import shutil
import subprocess
import sys
import tempfile


def parser_flags(path):
    return sorted(set(re.findall(r'\bf == "(--[\w-]+)"', open(path, encoding="utf-8").read())))


def table_flags(path):
    """The flags of a page's table rows ('| `--flag` | ...')."""
    return set(re.findall(r"^\| `(--[\w-]+)`", open(path, encoding="utf-8").read(), re.M))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--top", required=True)
    ap.add_argument("--reduced1d", required=True)
    ap.add_argument("--calibrate", required=True)
    args = ap.parse_args()
    committed = os.path.join(args.top, "docs", "reference")
    failures = []
    work = tempfile.mkdtemp(prefix="granseg-reference-")
    try:
        subprocess.run(["/usr/bin/python3", os.path.join(args.top, "scripts", "make-reference.py"),
                        "--reduced1d", args.reduced1d, "--calibrate", args.calibrate,
                        "--out", work], check=True, stdout=subprocess.DEVNULL)
        fresh = sorted(os.listdir(work))
        old = sorted(os.listdir(committed)) if os.path.isdir(committed) else []
        for name in sorted(set(fresh) | set(old)):
            if name not in old:
                failures.append("docs/reference/%s: not committed (rerun the script)" % name)
                continue
            if name not in fresh:
                failures.append("docs/reference/%s: not generated any more (remove it)" % name)
                continue
            a = open(os.path.join(committed, name), encoding="utf-8").read().splitlines()
            b = open(os.path.join(work, name), encoding="utf-8").read().splitlines()
            if a != b:
                diff = list(difflib.unified_diff(a, b, "docs/reference/" + name, "generated",
                                                 lineterm="", n=1))
                failures.append("docs/reference/%s differs from the generated page "
                                "(scripts/make-reference.py --reduced1d EXE --calibrate EXE):\n%s"
                                % (name, "\n".join(diff[:40])))
    finally:
        shutil.rmtree(work, ignore_errors=True)

    src = os.path.join(args.top, "reduced1d", "src")
    pages = {p: table_flags(os.path.join(committed, p)) if os.path.isfile(
        os.path.join(committed, p)) else set() for p in ("reduced1d.md", "reduced1d-calibrate.md")}
    checks = (("commandLine.cpp", pages["reduced1d.md"], "reduced1d.md"),
              ("calibrateCommand.cpp", pages["reduced1d-calibrate.md"] | pages["reduced1d.md"],
               "reduced1d-calibrate.md or reduced1d.md"))
    n = 0
    for source, documented, where in checks:
        flags = parser_flags(os.path.join(src, source))
        n += len(flags)
        if not flags:
            failures.append("reduced1d/src/%s: no flag comparisons f == \"--...\" found" % source)
        for flag in flags:
            if flag not in documented:
                failures.append("%s (reduced1d/src/%s) has no row in docs/reference/%s"
                                % (flag, source, where))
    for f in failures:
        print("FAIL " + f)
    print("docs.reference: %d parser flags checked: %s"
          % (n, "PASS" if not failures else "FAIL (%d)" % len(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
