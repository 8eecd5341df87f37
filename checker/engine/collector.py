"""The garbage collector during a long search: what the search keeps is set aside.

An exploration (or a trace's replay) keeps what it has found for the rest of the run,
and Python's collector walks every object it keeps each time it collects the oldest
generation: on a large space, a quarter of the time goes to walking states that will
never be garbage.  ``gc.freeze()`` moves every object alive now out of the collector's
sight; the search freezes again as it grows, so that the collector sees only what was
made since — the steps being computed, which are the garbage.  And it runs less often
(``YOUNG``).  At the end everything is given back to the collector, as it was."""

from __future__ import annotations

import gc
from collections.abc import Callable, Iterator
from contextlib import contextmanager

FREEZE_EVERY = 250
"""New states (configurations a worker holds) between two freezes of what is kept."""
YOUNG = 100_000
"""The youngest generation's threshold during a search (Python's is 700): a step's
garbage is freed by its reference counts as soon as it is dropped, so the collector,
run less often, finds fewer of the objects made since it last ran still alive (each
one it finds it walks, and moves to an older generation, to be walked again).  The
cyclic garbage that waits for it is at most this many objects: a few MiB.  Dining
N=8 ``--symmetry``: 3,844 M instructions with 700, 3,789 M with this."""


@contextmanager
def kept_out_of_sight() -> Iterator[Callable[[], None]]:
    """Freeze what is alive now; give the caller ``gc.freeze`` to freeze what it has
    kept since.  Unfrozen at the end, unless an enclosing search froze first (it
    unfreezes, at its own end)."""
    owner = gc.get_freeze_count() == 0
    thresholds = gc.get_threshold()
    gc.freeze()
    gc.set_threshold(max(YOUNG, thresholds[0]), *thresholds[1:])
    try:
        yield gc.freeze
    finally:
        if owner:
            gc.unfreeze()
            gc.set_threshold(*thresholds)
