#!/usr/bin/python3
"""docs.runnable: every shell block of README.md and docs/*.md marked
runnable runs, and exits with status 0, in a scratch copy of the
repository.

A runnable block is a fenced block whose info string is 'sh runnable':

    ```sh runnable
    build/cmake/reduced1d/reduced1d --theta 28 --out results/theta28
    ```

(rendered as an ordinary sh block). It runs with bash -euo pipefail from
the root of the scratch copy, so commands are written as from the
repository's root. The blocks of one document run in order in the same
scratch copy (a later block may use what an earlier one wrote); each
document gets its own copy. A block may declare a short variant, run by
the test instead of the block, in comment lines at its top:

    ```sh runnable
    # short: build/cmake/reduced1d/reduced1d --cells 30 --t-end 0.1 --out results/theta28
    build/cmake/reduced1d/reduced1d --theta 28 --out results/theta28
    ```

The scratch copy holds the repository's files (not build/, .cache/, .git/),
with build/cmake and build/lib linked to the build's.

Usage: runnable_test.py --top REPO --build DIR [--timeout S] [FILE.md ...]
  (FILE.md: the documents to run; default README.md and docs/*.md)
Exit status 0 when every block ran, 1 otherwise (the block's file, line and
output).
"""

import argparse
import glob
import os
import re
import shutil
import subprocess
import sys
import tempfile

_fence = re.compile(r"^(\s*)(`{3,}|~{3,})(.*)$")


def blocks(path):
    """[(line, [command lines])] of the runnable blocks of a Markdown file."""
    found, current, fence, start = [], None, None, 0
    for n, line in enumerate(open(path, encoding="utf-8"), 1):
        line = line.rstrip("\n")
        m = _fence.match(line)
        if fence is None:
            if m:
                fence = m.group(2)
                if m.group(3).split() == ["sh", "runnable"]:
                    current, start = [], n
        elif m and m.group(2).startswith(fence[0]) and len(m.group(2)) >= len(fence) \
                and not m.group(3).strip():
            if current is not None:
                found.append((start, current))
            current, fence = None, None
        elif current is not None:
            current.append(line)
    return found


def script_of(lines):
    """The block's short variant (its '# short:' lines) or the block."""
    short = [re.sub(r"^\s*# short: ?", "", s) for s in lines if re.match(r"^\s*# short:", s)]
    return "\n".join(short if short else lines) + "\n"


def scratch_copy(top, build):
    root = tempfile.mkdtemp(prefix="granseg-docs-")
    copy = os.path.join(root, "repo")
    shutil.copytree(top, copy, symlinks=True,
                    ignore=lambda d, names: [x for x in names if os.path.join(d, x) in (
                        os.path.join(top, "build"), os.path.join(top, ".cache"),
                        os.path.join(top, ".git"), os.path.join(top, "report"))])
    os.makedirs(os.path.join(copy, "build"))
    os.symlink(os.path.abspath(build), os.path.join(copy, "build", "cmake"))
    lib = os.path.join(top, "build", "lib")
    if os.path.isdir(lib):
        os.symlink(lib, os.path.join(copy, "build", "lib"))
    return root, copy


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--top", required=True)
    ap.add_argument("--build", required=True, help="the CMake build folder (build/cmake)")
    ap.add_argument("--timeout", type=float, default=60.0, help="seconds per block")
    ap.add_argument("files", nargs="*")
    args = ap.parse_args()
    top = os.path.abspath(args.top)
    files = args.files or [os.path.join(top, "README.md")] + sorted(
        glob.glob(os.path.join(top, "docs", "*.md")))
    failed = ran = 0
    for path in files:
        found = blocks(path)
        if not found:
            continue
        root, copy = scratch_copy(top, args.build)
        try:
            for line, lines in found:
                where = "%s:%d" % (os.path.relpath(path, top), line)
                ran += 1
                try:
                    p = subprocess.run(["bash", "-euo", "pipefail", "-c", script_of(lines)],
                                       cwd=copy, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                       universal_newlines=True, timeout=args.timeout)
                    status, out = p.returncode, p.stdout
                except subprocess.TimeoutExpired as e:
                    status, out = "timeout after %g s" % args.timeout, e.output or ""
                if status == 0:
                    print("ok    %s" % where)
                else:
                    failed += 1
                    print("FAIL  %s: exit status %s\n---- the block:\n%s---- its output:\n%s----"
                          % (where, status, script_of(lines), out[-3000:]))
        finally:
            shutil.rmtree(root, ignore_errors=True)
    print("docs.runnable: %d blocks: %s" % (ran, "PASS" if not failed else "FAIL (%d)" % failed))
    return 1 if failed or not ran else 0


if __name__ == "__main__":
    sys.exit(main())
