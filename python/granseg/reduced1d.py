"""Running the reduced1d executable and reading what it writes.

reduced1d --out DIR writes DIR/layers.csv (granseg.layers) and
DIR/profile.csv (one row per cell: z_m, u_m_s, ..., phi_<d> of each class).
"""

import glob
import os
import shutil
import subprocess


def find(top, given=None):
    """The reduced1d executable: given, $REDUCED1D, the build tree's, or
    the one on PATH; None when there is none."""
    candidates = [given or "", os.environ.get("REDUCED1D", "")]
    candidates += sorted(glob.glob(os.path.join(top, "build", "*", "reduced1d", "reduced1d")))
    candidates += [shutil.which("reduced1d") or ""]
    for exe in candidates:
        if exe and os.path.isfile(exe) and os.access(exe, os.X_OK):
            return exe
    return None


def run(cmd, out, log=None):
    """Run a reduced1d command line writing to out (its --out, which
    reduced1d itself replaces when it holds an earlier result of its own);
    returns (exit status, output text). The output goes to log too when
    given."""
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)
    if log:
        with open(log, "w") as f:
            f.write(r.stdout)
    return r.returncode, r.stdout


def read_profile(folder):
    """profile.csv as {column: numpy array}, or None when it is missing."""
    import numpy as np
    path = os.path.join(folder, "profile.csv")
    if not os.path.isfile(path):
        return None
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {h: data[:, i] for i, h in enumerate(header)}
