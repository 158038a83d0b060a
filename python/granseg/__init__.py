"""granseg: the project's one Python post-processing package.

Every script, case report, study, benchmark and case test of the
granularSegregation project imports what it needs from here (system
``/usr/bin/python3`` with numpy and matplotlib only). Modules are imported
explicitly (``from granseg import layers``); this file imports nothing so
that a module needing matplotlib does not burden one that does not.
"""
