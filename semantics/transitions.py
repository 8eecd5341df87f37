"""Transitions and their labels, shared by the BigActor (Fig 3.13), actor (Fig 3.6)
and, later, logical-space semantics: the one interface the explorer, the REPL and the
trace checker use.

Labels print as the thesis prints them (SEMANTICS.md §2)::

    ⟨req : app2, control(MOVE_HOST_TO(street1))⟩   ⟨ctr : app2, MOVE_HOST_TO(street1)⟩
    ⟨rcv : social2, ⟨social2 ⇐ photo⟩⟩               ⟨nil : app2⟩

and in ASCII for terminals and files that want it (``<rcv : social2, <social2 <= …>>``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from semantics.bigactors.configuration import Configuration, Message, Request


@dataclass(frozen=True)
class Label:
    """``⟨rule : actor, parts…⟩``; ``parts`` are already printed."""

    rule: str
    actor: str
    parts: tuple[str, ...] = ()
    shown: str | None = field(default=None, compare=False)
    """What follows the rule's name when it is not ``actor, parts…`` (the logical-space
    semantics labels ⟨sense : OBS(a, q)⟩, ⟨env : P′⟩)."""

    def __str__(self) -> str:
        return "⟨" + f"{self.rule} : " + (self.shown or ", ".join((self.actor, *self.parts))) + "⟩"

    def ascii(self) -> str:
        return str(self).replace("⟨", "<").replace("⟩", ">").replace("⇐", "<=").replace("→", "->")


@dataclass(frozen=True)
class Transition:
    """``c —λ→ c'``, with what a trace records of it."""

    label: Label
    target: Configuration
    event: dict[str, Any] = field(compare=False)
    """The trace event (TRACE_FORMAT.md) that names this instance."""
    served: Request | None = field(default=None, compare=False)
    """The request of η that this transition consumes (⟨obs⟩ ⟨ctr⟩ ⟨mgrt⟩ ⟨snd⟩)."""
    output: str | None = field(default=None, compare=False)
    """What a ``print`` step printed."""
    message: Message | None = field(default=None, compare=False)
    """The message this transition puts in μ (⟨obs⟩, ⟨snd⟩) or takes from it (⟨rcv⟩)."""
    matched: frozenset[str] | None = field(default=None, compare=False)
    """For ⟨ctr⟩: the nodes of B that the redex's nodes are."""


class Refusal:
    """Why something that waits cannot move: the rule, the premise, the values.

    The premise and the reason may be given as functions, so that finding what is
    enabled costs nothing for what is not (they are written out when read)."""

    __slots__ = ("rule", "actor", "subject", "_premise", "_reason", "request")

    def __init__(
        self,
        rule: str,
        actor: str,
        subject: str,
        premise: str | Callable[[], str],
        reason: str | Callable[[], str],
        request: Request | None = None,
    ) -> None:
        self.rule = rule
        self.actor = actor
        self.subject = subject
        """What waits: a request ``(a, cmd)`` or a bigActor at its next command."""
        self._premise = premise
        self._reason = reason
        self.request = request
        """The request of η that waits, if it is a request that waits."""

    @property
    def premise(self) -> str:
        if callable(self._premise):
            self._premise = self._premise()
        return self._premise

    @property
    def reason(self) -> str:
        if callable(self._reason):
            self._reason = self._reason()
        return self._reason

    def __str__(self) -> str:
        return f"⟨{self.rule}⟩ {self.subject} waits: “{self.premise}” does not hold — {self.reason}"

    def __repr__(self) -> str:
        return f"Refusal({str(self)!r})"
