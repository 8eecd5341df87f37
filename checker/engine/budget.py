"""Bounds that hold inside a step: ``--timeout`` and ``--max-memory`` watched by a
thread, Ctrl-C and SIGTERM turned into a request to stop, all of them ending the
computation at its next safe point (``semantics.budget.check``) — in the middle of a
matching, a query, an area — with what was found so far.

A command runs its computation inside :func:`limits`; when that ends, whatever it
found is being reported and written, and a signal no longer interrupts: the partial
report and its files are complete (a third signal, while nothing is computing, still
ends the process).

    >>> import time
    >>> from semantics import budget
    >>> with limits(timeout=0.1):
    ...     try:
    ...         while True:
    ...             budget.check()
    ...             time.sleep(0.01)
    ...     except budget.OverBudget as e:
    ...         print(e.reason)
    the time bound of 0.1 s
"""

from __future__ import annotations

import contextlib
import os
import resource
import signal
import threading
import time
from collections.abc import Iterator
from dataclasses import dataclass
from types import FrameType

from semantics import budget


@dataclass(frozen=True)
class Bounds:
    """Where exploration stops without a verdict (None: no bound)."""

    max_states: int | None = None
    max_depth: int | None = None
    timeout: float | None = None
    max_memory_mb: int | None = None


UNBOUNDED = Bounds()


@dataclass(frozen=True)
class Stop:
    """Why a computation ended before it was done."""

    reason: str
    """A bound (``max-states``, ``max-depth``, ``timeout``, ``max-memory``), ``interrupted``,
    or ``violated`` (every property it was asked about already had a violation)."""
    limit: float | None = None
    """The bound's value."""

    def __str__(self) -> str:
        limit = f"{self.limit:g}" if self.limit is not None else ""
        return {
            "max-states": f"the bound of {limit} states",
            "max-depth": f"the depth bound {limit}",
            "timeout": f"the time bound of {limit} s",
            "max-memory": f"the memory bound of {limit} MB",
            "interrupted": "an interruption",
            "violated": "every checked property was already violated",
        }[self.reason]


POLL = 0.02
"""Seconds between two looks at the clock and the memory: a bound is kept within this
(and one safe point) of its value."""

_computing = 0
_signals = 0


def resident_mb() -> float:
    """The memory the process holds now (its resident set), in MB."""
    try:
        with open("/proc/self/statm", "rb") as f:
            pages = int(f.read().split()[1])
        return pages * os.sysconf("SC_PAGE_SIZE") / (1024 * 1024)
    except (OSError, ValueError, IndexError):  # not Linux: the peak is what there is
        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


@contextlib.contextmanager
def limits(timeout: float | None = None, max_memory_mb: float | None = None) -> Iterator[None]:
    """Run the body under the bounds: past one, :func:`semantics.budget.stop` with the
    :class:`Stop` that says which.  The body catches ``OverBudget`` (its ``reason`` is
    the Stop); when the body ends, the stop is over: what follows is reporting."""
    global _computing, _finishing
    started = time.monotonic()
    done = threading.Event()

    def watch() -> None:
        while not done.wait(POLL):
            if timeout is not None and time.monotonic() - started > timeout:
                budget.stop(Stop("timeout", timeout))
                return
            if max_memory_mb is not None and resident_mb() > max_memory_mb:
                budget.stop(Stop("max-memory", max_memory_mb))
                return

    watcher = threading.Thread(target=watch, name="bounds", daemon=True)
    if timeout is not None or max_memory_mb is not None:
        watcher.start()
    _computing += 1
    try:
        yield
    finally:
        _computing -= 1
        _finishing = True
        done.set()
        if watcher.is_alive():
            watcher.join()
        if isinstance(budget.stopped(), Stop):
            budget.clear()


STOPPING = (budget.OverBudget, KeyboardInterrupt)
"""What ends a computation early: a bound or a signal (inside :func:`limits`), Ctrl-C
(outside, or where no handler is installed)."""


def stop_of(e: BaseException) -> Stop:
    """The Stop that one of STOPPING says."""
    reason = e.reason if isinstance(e, budget.OverBudget) else None
    return reason if isinstance(reason, Stop) else Stop("interrupted")


_finishing = False
"""A computation of this command has ended: its report and files are being written."""


def _on_signal(signum: int, frame: FrameType | None) -> None:
    global _signals
    _signals += 1
    if _computing:
        budget.stop(Stop("interrupted"))
    elif not _finishing or _signals >= 3:
        raise KeyboardInterrupt


@contextlib.contextmanager
def stoppable(for_good: bool = False) -> Iterator[None]:
    """A command's whole run: Ctrl-C and SIGTERM stop its computation cleanly, and once
    the computation has ended they wait for its report and files (a third one ends the
    process).  Only in the main thread, where signals are delivered.  ``for_good``: the
    process ends with the command, and a signal on its way out must not change its exit
    status, so signals are ignored from then on; otherwise the caller's handlers come back."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {s: signal.signal(s, _on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
    anew()
    try:
        yield
    finally:
        for s, handler in previous.items():
            # the process's status is decided: a signal on the way out (the interpreter
            # puts the default handlers back as it ends) must not turn it into a kill
            signal.signal(s, signal.SIG_IGN if for_good else handler)
        if not for_good:
            budget.clear()
            anew()


def anew() -> None:
    """A new command begins (the REPL's next line): nothing is being finished."""
    global _signals, _finishing
    _signals, _finishing = 0, False
    if isinstance(budget.stopped(), Stop):
        budget.clear()
