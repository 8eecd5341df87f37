"""Errors raised by the semantics.

Every refusal says what was refused and why, with the values involved, so that the
command line can print it as one readable line instead of a traceback.  Errors about
text carry a source position and print as ``FILE:LINE:COL: message``.

    >>> print(SourceError("site $0 occurs twice", Position("city.bgm", 3, 14)))
    city.bgm:3:14: site $0 occurs twice
    >>> print(SourceError("no model term to react on"))
    no model term to react on
"""

from __future__ import annotations

import copy
from dataclasses import dataclass
from typing import TypeVar

_E = TypeVar("_E", bound=BaseException)


def remembered(error: _E) -> _E:
    """The same error — its class, message and fields — without the frames it was
    raised through or the error it was raised in: what a cache keeps of a refusal, and
    raises again.  One error object raised again gathers every raise's frames in its
    traceback, and keeps them, with every value they hold, alive: a refusal met at
    every state of an exploration would keep every state.

        >>> try:
        ...     raise RuleError("no such node")
        ... except RuleError as e:
        ...     kept = remembered(e)
        >>> kept.__traceback__ is None, str(kept)
        (True, 'no such node')
    """
    return copy.copy(error)


class BigraphError(Exception):
    """A bigraph (or an operation on bigraphs) is ill-formed: Def 2.1, 2.3, 2.4."""


class InterfaceError(BigraphError):
    """Two bigraphs do not compose or tensor: their faces do not fit (Defs 2.3, 2.4)."""


class SortingError(BigraphError):
    """A bigraph breaks a formation rule of a place sorting (Def 2.2)."""

    def __init__(self, violations: list[str]) -> None:
        self.violations = violations
        super().__init__("; ".join(violations))


class RuleError(Exception):
    """A reaction rule is ill-formed, or cannot be instantiated with the given values."""


@dataclass(frozen=True)
class Position:
    """Where something was written: file (may be ``<string>``), 1-based line and column."""

    source: str
    line: int
    column: int

    def __str__(self) -> str:
        return f"{self.source}:{self.line}:{self.column}"


class SourceError(Exception):
    """Bad input text: a syntax error or a semantic error found when reading it."""

    def __init__(self, message: str, position: Position | None = None) -> None:
        self.message = message
        self.position = position
        super().__init__(f"{position}: {message}" if position else message)
