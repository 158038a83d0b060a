"""DEM of the rotating drum (cases/demDrum): wall geometry and post-processing.

Frame: the drum axis is the y axis through x = z = 0, gravity along -z; all
maps are in the x-z plane (origin on the axis, x and z in mm, seen with x
to the right and z up, i.e. looking from -y towards +y).  The wall turns
with the angular velocity vector (0, omega_y, 0) (right-hand rule); the
deck's default omega_y = +2 pi rad/s (1 revolution per second), which in
this x-right z-up view is clockwise: the wall at the bottom moves towards
-x, the bed is lifted on the -x side and the free surface flows down towards
+x.

Input: a run folder of cases/demDrum/Allrun (``run.json``, ``dumps/
dump.<step>.txt`` with ``id type radius x y z vx vy vz``; type 1 flowing
grains, type 2 the glued wall spheres).

Bins: squares of ``BIN`` = 2 mm in x and z, edges on multiples of 2 mm from
the axis (bin (i, k) covers [i b, (i + 1) b) x [k b, (k + 1) b), centre
((i + 1/2) b, (k + 1/2) b)), over the whole depth Ly; a grain counts with its
whole volume in the bin of its centre.  Solid fraction of a bin = the grains'
volume / (b^2 Ly), averaged over the dumps.

Definitions (each also computed by the CFD on the same bins or its cells):

- Local mean diameter of bin j: the volume-weighted mean diameter
  d_j = sum_i V_i d_i / sum_i V_i over the grains i in j (M1/M0 of the
  volume-based moments; V_i the grain's volume, d_i its diameter).  Over
  several dumps the sums are accumulated first (a volume-weighted time
  average).
- Segregation index at one time: the volume-weighted relative standard
  deviation of the local mean diameters over the bins holding grains,
      S = sqrt( sum_j W_j (d_j - d_bar)^2 / sum_j W_j ) / d_bar,
      d_bar = sum_j W_j d_j / sum_j W_j = sum_i V_i d_i / sum_i V_i,
  W_j = sum_i V_i the grains' volume in bin j (on CFD cells: W_j = alpha_s
  times the cell volume, d_j the cell's M1/M0).  A perfectly mixed bed has
  S -> 0 (up to the sampling noise of a few grains per bin); complete
  segregation of two sizes d_a, d_b in volume fractions f, 1 - f gives
  S = sqrt(f (1 - f)) |d_a - d_b| / (f d_a + (1 - f) d_b).  Bins whose
  solid fraction is below MIN_SOLID_FRACTION (saltating grains above the
  bed) are left out.
- Free surface: per column of bins (|x_centre| < SURFACE_X_FRACTION R) the
  top edge of the highest bin whose solid fraction is at least half the bulk
  value (the bulk value: the volume-weighted mean solid fraction of the
  bins whose centres lie deeper than 2 bins below the surface... taken
  simply as the median solid fraction of the bins fully inside r < R/2 and
  below the axis); a least-squares line z = a + s x through these points;
  the dynamic angle of repose is beta = atan(-s) in degrees for omega_y > 0
  (the surface falls towards +x), atan(s) for omega_y < 0: positive either
  way.
- Surface velocity: the unit vector t along the fitted surface pointing
  downhill; grains within SURFACE_DEPTH_D mean diameters (volume-weighted
  mean, M1/M0) below the fitted line, binned by their position s along the
  surface (s measured from the point of the line above the axis, positive
  downhill) in bins of ``BIN``: the volume-weighted mean of v . t.
- Flowing layer: along the normal n (into the bed) through the axis, grains
  within |s| < BIN of the line's point above the axis, binned by the depth
  h below the surface in ``BIN_DEPTH`` steps: the volume-weighted mean of
  v . t; the flowing-layer thickness is the depth where it first crosses
  zero (linear interpolation between bins).
"""

import math
import os

import numpy as np


D_WALL = 1.25e-3          # glued wall sphere diameter [m]
FLOW_TYPE = 1
WALL_TYPE = 2


class DrumError(ValueError):
    """Bad drum input (geometry, run folder, dumps, options)."""


# ---- the wall of glued spheres -------------------------------------------------------

def wall_layout(radius, d_wall, depth):
    """(n_rows, n_y, pitch_y): rows of glued spheres around the drum.

    n_y spheres per row along y at the pitch depth / n_y (n_y = depth / d_wall,
    which must be whole to 1e-6: the periodic depth holds whole spheres), and
    the largest even number n_rows of rows (neighbours shifted by half a pitch,
    so the pattern closes around the drum) whose spheres do not overlap: the
    centre distance of neighbouring rows' spheres sqrt(c^2 + (pitch/2)^2),
    c = 2 r_c sin(pi / n_rows) the chord at the centre radius
    r_c = radius + d_wall / 2, is at least d_wall.
    """
    if not (radius > 0 and d_wall > 0 and depth > 0):
        raise DrumError("drum radius, wall sphere diameter and depth must be positive")
    n_y = depth / d_wall
    if abs(n_y - round(n_y)) > 1e-6 * n_y or round(n_y) < 1:
        raise DrumError("the depth %g m is not a whole number of wall spheres of %g m"
                        % (depth, d_wall))
    n_y = int(round(n_y))
    pitch = depth / n_y
    rc = radius + 0.5 * d_wall
    half = 0.5 * pitch
    if d_wall <= half:
        raise DrumError("wall spheres too small for their pitch")
    # largest chord angle with c^2 + half^2 >= d_wall^2
    c_min = math.sqrt(d_wall ** 2 - half ** 2)
    n = int(math.floor(math.pi / math.asin(min(1.0, c_min / (2.0 * rc)))))
    n -= n % 2
    if n < 6:
        raise DrumError("the drum radius %g m holds fewer than 6 rows of wall spheres" % radius)
    return n, n_y, pitch


def wall_positions(radius, d_wall, depth):
    """Centres (x, y, z) [m] of the glued wall spheres, an array of shape (n, 3).

    Row k at the angle theta_k = 2 pi k / n_rows in the x-z plane
    (x = r_c cos theta, z = r_c sin theta), its spheres at
    y = (j + 1/4 + (k mod 2) / 2) pitch, j = 0 .. n_y - 1.
    """
    n_rows, n_y, pitch = wall_layout(radius, d_wall, depth)
    rc = radius + 0.5 * d_wall
    out = []
    for k in range(n_rows):
        th = 2.0 * math.pi * k / n_rows
        for j in range(n_y):
            out.append((rc * math.cos(th), (j + 0.25 + 0.5 * (k % 2)) * pitch, rc * math.sin(th)))
    return np.array(out)


def wall_include(radius, d_wall, depth):
    """Text of the deck's wall include file: one create_atoms per glued sphere (type 2)."""
    pos = wall_positions(radius, d_wall, depth)
    n_rows, n_y, pitch = wall_layout(radius, d_wall, depth)
    lines = ["# Written by granseg.drum.wall_include: %d rows x %d glued spheres of d = %g m,"
             % (n_rows, n_y, d_wall),
             "# centres on r = %.10g m (inner surface at R = %g m), depth %g m"
             % (radius + 0.5 * d_wall, radius, depth)]
    for x, y, z in pos:
        lines.append("create_atoms 2 single %.10g %.10g %.10g units box" % (x, y, z))
    return "\n".join(lines) + "\n"


# ---- command line -----------------------------------------------------------------------

def main(argv=None):
    """``python3 -m granseg.drum wall R LY OUT``: write the deck's wall include file."""
    import argparse
    import sys

    class Parser(argparse.ArgumentParser):
        def error(self, message):
            sys.stderr.write("granseg.drum: error: %s\n" % message)
            sys.exit(2)

    parser = Parser(prog="python3 -m granseg.drum",
                    description="Write the include file of the glued wall spheres of the drum.")
    sub = parser.add_subparsers(dest="command", required=True)
    w = sub.add_parser("wall", help="the wall include file")
    w.add_argument("radius", type=float, help="drum radius to the spheres' inner surface [m]")
    w.add_argument("depth", type=float, help="periodic depth along the axis [m]")
    w.add_argument("out", help="include file to write")
    w.add_argument("--d-wall", type=float, default=D_WALL, help="sphere diameter [m]")
    args = parser.parse_args(argv)
    try:
        text = wall_include(args.radius, args.d_wall, args.depth)
    except DrumError as e:
        sys.stderr.write("granseg.drum: error: %s\n" % e)
        return 1
    tmp = args.out + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, args.out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
