"""The layer statistics files: their one column schema and their readers.

Two writers share the schema:

- ``dqmomSegregation`` (lib/functionObjects): the window's bottom, middle
  and top layers in ``postProcessing/<name>/<startTime>/layers.dat``, one
  file per (re)start;
- ``reduced1d --out DIR``: ``DIR/layers.csv``.

Columns (comma-separated, one header line, one row per output time and
layer)::

    t_s,layer,M0,M1_mm,M2_mm2,M3_mm3,xi1_mm,w1,xi2_mm,w2

M0..M3 are the layer's volume-weighted moments of the diameter in mm
(M0 = 1 for a full layer), (xi1_mm, w1), (xi2_mm, w2) its two-node Gauss
quadrature with w1 + w2 = M0. A single-size layer reports (M1/M0, M0),
(M1/M0, 0). reduced1d's steady runs have one row per layer at t = inf.

The case tests of both writers check their header against HEADER.
"""

import math
import os

from granseg import foamcase

LAYERS = ("bottom", "middle", "top")
COLUMNS = ("t_s", "layer", "M0", "M1_mm", "M2_mm2", "M3_mm3",
           "xi1_mm", "w1", "xi2_mm", "w2")
HEADER = ",".join(COLUMNS)
VALUE_COLUMNS = COLUMNS[2:]
# Output times are multiples of 1e-6 s: rows are keyed by t rounded to it
TIME_DIGITS = 6


class LayersError(ValueError):
    """A layers file that does not follow the schema."""


def read_rows(path, finite=False):
    """Rows of one layers.dat / layers.csv: {(t, layer): (M0, ..., w2)},
    t rounded to TIME_DIGITS decimals. A header other than HEADER, a row
    of the wrong length, an unknown layer or (finite=True) a non-finite
    value raise LayersError naming the file and the row."""
    rows = {}
    with open(path) as f:
        header = None
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            fields = [s.strip() for s in line.split(",")]
            if header is None:
                header = fields
                if tuple(header) != COLUMNS:
                    raise LayersError("%s: header '%s', expected '%s'"
                                      % (path, line, HEADER))
                continue
            if len(fields) != len(COLUMNS) or fields[1] not in LAYERS:
                raise LayersError("%s:%d: row '%s' does not have the columns %s"
                                  % (path, number, line, HEADER))
            try:
                t = float(fields[0])
                values = tuple(float(v) for v in fields[2:])
            except ValueError:
                raise LayersError("%s:%d: row '%s': not a number" % (path, number, line))
            if finite and not all(math.isfinite(v) for v in values):
                raise LayersError("%s:%d: non-finite value in row '%s'" % (path, number, line))
            rows[(round(t, TIME_DIGITS) if math.isfinite(t) else t, fields[1])] = values
    if header is None:
        raise LayersError("%s: empty (expected the header '%s')" % (path, HEADER))
    return rows


def by_layer(rows):
    """{layer: {column: numpy array}} of rows (from read_rows), in time
    order; the time column is 't_s'. Layers without rows get empty arrays."""
    import numpy as np
    out = {}
    for layer in LAYERS:
        keys = sorted(k for k in rows if k[1] == layer)
        data = np.array([(k[0],) + rows[k] for k in keys]) if keys \
            else np.zeros((0, len(COLUMNS) - 1))
        out[layer] = {c: data[:, i]
                      for i, c in enumerate(("t_s",) + VALUE_COLUMNS)}
    return out


def as_dict(values):
    """One row's values (M0, ..., w2) as {column: value}."""
    return dict(zip(VALUE_COLUMNS, values))


def function_object_files(case, name="segregation"):
    """The layers.dat files of function object 'name' in a case, in the
    order of their start times."""
    out = []
    for _, folder in foamcase.time_dirs(os.path.join(case, "postProcessing", name)):
        path = os.path.join(folder, "layers.dat")
        if os.path.isfile(path):
            out.append(path)
    return out


def read_function_object(case, name="segregation", finite=False):
    """The rows of all of a case's layers.dat files (restarts write one
    per start time; later files replace earlier rows at equal times), or
    None when there is none."""
    files = function_object_files(case, name)
    if not files:
        return None
    rows = {}
    for path in files:
        rows.update(read_rows(path, finite))
    return rows


def read_reduced1d(folder, finite=False):
    """The rows of reduced1d's FOLDER/layers.csv, or None when it is missing."""
    path = os.path.join(folder, "layers.csv")
    return read_rows(path, finite) if os.path.isfile(path) else None
