"""granseg: the project's one Python post-processing package.

Every script, case report, study, benchmark and case test of the
granularSegregation project imports what it needs from here (system
``/usr/bin/python3`` with numpy and matplotlib only). Modules are imported
explicitly (``from granseg import layers``); this file imports nothing but
``os`` (for ``REPOSITORY``), so that a module needing matplotlib does not
burden one that does not.
"""

import os as _os

#: The repository this package sits in (python/granseg/ below it): its
#: scripts/, cases/ and build/
REPOSITORY = _os.path.dirname(_os.path.dirname(_os.path.dirname(_os.path.abspath(__file__))))
