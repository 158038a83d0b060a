#!/usr/bin/python3
"""Write the drum's rigid rotation into the wall patch of 0/U.

U = omega x r (omega from constant/drumParameters, about +y) at the face
centres of the wall (0/C, written by postProcess -func writeCellCentres);
granseg.drum.set_wall_velocity says why the staircase wall needs this
instead of OpenFOAM's rotatingWallVelocity.

Usage: setWallVelocity.py [--case DIR] [--time NAME]
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))

from granseg import drum, foamdict  # noqa: E402


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--case", default=".", help="the case folder (default: .)")
    parser.add_argument("--time", default="0", help="the time folder (default: 0)")
    args = parser.parse_args(argv)
    try:
        n, top = drum.set_wall_velocity(args.case, args.time)
    except (OSError, ValueError, KeyError, foamdict.DictionaryError) as err:
        print("setWallVelocity.py: %s" % err, file=sys.stderr)
        return 1
    print("setWallVelocity.py: %d wall faces, largest speed %.6g m/s" % (n, top))
    return 0


if __name__ == "__main__":
    sys.exit(main())
