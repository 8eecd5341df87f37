"""What the command line offers to choose among — the reductions, the schedules, the
theorems — named apart from the modules that implement them, so that ``bigactor
--help`` (and every command's start) imports none of those.  Each implementing module
takes its names from here; tests/test_cli.py checks they are the ones it implements.
"""

from __future__ import annotations

REDUCTIONS = ("eta", "por")
"""Every reduction (``--reduce``), each applied where it is sound; all by default."""

PARALLEL_FROM = 2000
"""With ``workers=None``, the states reached before the workers start: a smaller space is
explored sooner by one process than the workers can be started."""

SCHEDULES = ("any", "fcfs", "fcfs-actor", "atomic-rw")
"""``--schedule``: every interleaving, or one monitor's (checker/engine/monitors.py
SCHEDULE_MONITORS)."""

REPAIRED = ("3.1r", "3.2r", "3.3r", "3.4r")
"""The repaired statements of docs/ERRATA.md (checker/engine/theorems.py REPAIRED)."""

THEOREMS = ("3.1", "3.2", "3.3", "3.4", "5.3", "5.4", *REPAIRED)
"""``--theorem``."""

BMC_THEOREMS = ("3.2", "3.3", "3.4", "3.2r", "3.3r", "3.4r")
"""``bmc --theorem``: those whose conclusion is a configuration's safety
(checker/bmc/theorem.py)."""
