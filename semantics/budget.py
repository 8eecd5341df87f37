"""A cooperative stop for long computations.

Matching, queries, the areas of Defs 3.5–3.8 and successor generation call
:func:`check` at safe points — where nothing is half-built — and stop with
:class:`OverBudget` once something outside has called :func:`stop`: a watcher of time
and memory, a signal (``checker.engine.budget``).  The semantics only reads a flag: it
keeps no clock and handles no signal, and a computation nobody bounds pays one global
read per check.

    >>> stop("enough")
    >>> try:
    ...     check()
    ... except OverBudget as e:
    ...     print(e.reason)
    enough
    >>> clear(); check()
"""

from __future__ import annotations


class OverBudget(BaseException):
    """A bound was reached, or the user asked to stop.  A BaseException, as
    KeyboardInterrupt is: no ``except Exception`` on the way up can swallow it."""

    def __init__(self, reason: object) -> None:
        super().__init__(reason)
        self.reason = reason


_reason: object | None = None


def stop(reason: object) -> None:
    """Ask every computation to stop at its next check (the first reason given stands)."""
    global _reason
    if _reason is None:
        _reason = reason


def clear() -> None:
    global _reason
    _reason = None


def stopped() -> object | None:
    """Why computations are asked to stop, or None."""
    return _reason


def check() -> None:
    if _reason is not None:
        raise OverBudget(_reason)
