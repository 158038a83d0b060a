#!/usr/bin/python3
"""Report of a cases/siloFilling run: OUT/README.md with the heap angle
against time and its expected band, maps of the deposit's fine fraction,
the fine fraction and mean diameter along the deposit, the segregation
and Lacey indices and the class-volume balance (python/granseg/heap.py
does the analysis and the figures).

Usage: makeReport.py --case DIR --out DIR
(granseg from PYTHONPATH, which scripts/foam-env.sh sets)
"""

import argparse
import sys

from granseg import heap, outdir


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--case", required=True, help="the finished case")
    ap.add_argument("--out", required=True, help="report folder (replaces only its own report)")
    args = ap.parse_args()
    try:
        path, notes = heap.write_report(args.case, args.out)
    except (heap.HeapError, outdir.OutputError, OSError, ValueError) as e:
        sys.stderr.write("makeReport.py: %s\n" % str(e).splitlines()[0])
        return 1
    for note in notes:
        print("note: " + note)
    print("report: %s" % path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
