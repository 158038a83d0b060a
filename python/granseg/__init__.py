"""granseg: the project's one Python post-processing package.

Every script, case report, study, benchmark and case test of the
granularSegregation project imports what it needs from here (system
``/usr/bin/python3`` with numpy and matplotlib only). Modules are imported
explicitly (``from granseg import layers``); this file imports nothing but
``os`` (for ``REPOSITORY`` and ``version``), so that a module needing matplotlib does not
burden one that does not.
"""

import os as _os

#: The repository this package sits in (python/granseg/ below it): its
#: scripts/, cases/ and build/
REPOSITORY = _os.path.dirname(_os.path.dirname(_os.path.dirname(_os.path.abspath(__file__))))


def version(commit=False):
    """The release: the repository's top-level VERSION file (the one place
    it is kept; reduced1d --version and the dqmomSegregation banner print
    the same). With commit=True the git commit is appended when the
    repository is a git checkout: '0.7.0 (git 1c6e7c1-dirty)', as the
    benchmarks and the DEM comparison record it."""
    with open(_os.path.join(REPOSITORY, "VERSION")) as f:
        text = f.read().strip()
    if commit:
        import subprocess
        try:
            out = subprocess.run(["git", "-C", REPOSITORY, "describe", "--always", "--dirty"],
                                 stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                                 universal_newlines=True, check=True).stdout.strip()
        except (OSError, subprocess.CalledProcessError):
            out = ""
        if out:
            text += " (git %s)" % out
    return text
