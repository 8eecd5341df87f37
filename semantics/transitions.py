"""What every semantics shares: the names of the rules, labels, transitions with their
footprints, refusals, paths, and the :class:`Model` interface every checker runs on.

A model (Stateright's ``Model``, for a semantics) has initial states, the transitions
of a state, the reasons why what waits in a state waits, and the properties its
source states.  The BigActor semantics (Fig 3.13), the actor semantics (Fig 3.6), the
logical-space semantics (§5.5) and a plain bigraphical reactive system (Def 2.5) are
all models; the explorer, the simulator, the REPL and the trace checker take any of
them.

Labels print as the thesis prints them (docs/SEMANTICS.md §2)::

    ⟨req : app2, control(MOVE_HOST_TO(street1))⟩   ⟨ctr : app2, MOVE_HOST_TO(street1)⟩
    ⟨rcv : social2, ⟨social2 ⇐ photo⟩⟩               ⟨nil : app2⟩

and in ASCII for terminals and files that want it:

    >>> label = Label(RuleName.RCV, "social2", ("⟨social2 ⇐ photo⟩",))
    >>> print(label, "|", label.ascii())
    ⟨rcv : social2, ⟨social2 ⇐ photo⟩⟩ | <rcv : social2, <social2 <= photo>>
    >>> label.rule is RuleName.RCV, label.rule in COMMAND_OF
    (True, False)
"""

from __future__ import annotations

from collections.abc import Callable, Hashable, Iterator, Sequence
from dataclasses import dataclass, field
from enum import StrEnum
from typing import TYPE_CHECKING, Any, Generic, Protocol, TypeVar, overload

from semantics.frozen import fast_init

if TYPE_CHECKING:  # for annotations only: the bigraph layer imports this module
    from semantics.bigraphs.decomposition import Reaction


class RuleName(StrEnum):
    """The rules of the thesis's semantics, by the names their labels carry."""

    # Fig 3.13 (the actor semantics of Fig 3.6 uses nil, fun, new, rcv and snd)
    NIL = "nil"
    FUN = "fun"
    NEW = "new"
    RCV = "rcv"
    REQ = "req"
    OBS = "obs"
    CTR = "ctr"
    MGRT = "mgrt"
    SND = "snd"
    # §5.5, Eqs 5.2–5.10
    REQ_OBS = "req_obs"
    SENSE = "sense"
    RCV_OBS = "rcv_obs"
    REQ_CTR = "req_ctr"
    ACTUATE = "actuate"
    ENV = "env"
    # Def 2.5: a reaction of a plain bigraphical reactive system
    REACT = "react"


ACTING = frozenset({RuleName.CTR, RuleName.MGRT, RuleName.SND})
"""Λθ of Def 3.13 for serving steps: the ones that act on the world or on others (D10:
``req`` is not among them, as the prose under the definition says)."""

COMMAND_OF = {RuleName.OBS: "observe", RuleName.CTR: "control", RuleName.MGRT: "migrate", RuleName.SND: "send"}
"""The rules of Fig 3.13 that serve a request of η, and the command each serves."""


@fast_init
@dataclass(frozen=True)
class Label:
    """``⟨rule : actor, parts…⟩``; ``parts`` are already printed.  A reaction of a plain
    reactive system is labelled by its reaction rule's name alone, as BigMC prints it."""

    rule: RuleName
    actor: str
    parts: tuple[str, ...] = ()
    shown: str | None = field(default=None, compare=False)
    """What follows the rule's name when it is not ``actor, parts…`` (the logical-space
    semantics labels ⟨sense : OBS(a, q)⟩, ⟨env : P′⟩)."""

    @property
    def name(self) -> str:
        """The rule as reports count it: the thesis's rule, or the reaction rule of a BRS."""
        return self.parts[0] if self.rule is RuleName.REACT else str(self.rule)

    def __str__(self) -> str:
        if self.rule is RuleName.REACT:
            return self.parts[0]
        # the rule's value, not f"{self.rule}": formatting an enum member costs more than the rest (every step is printed)
        return "⟨" + self.rule.value + " : " + (self.shown or ", ".join((self.actor, *self.parts))) + "⟩"

    def ascii(self) -> str:
        return str(self).replace("⟨", "<").replace("⟩", ">").replace("⇐", "<=").replace("→", "->")


@fast_init
@dataclass(frozen=True)
class Parts:
    """Parts of a configuration ``⟨α | host | μ | η | B⟩`` (and of S = (L, P, β))."""

    actors: frozenset[str] = frozenset()
    """bigActors a whose α(a) (behaviour and environment, or liveness) is meant."""
    hosts: frozenset[str] = frozenset()
    """bigActors a whose host(a) is meant."""
    places: frozenset[Hashable] = frozenset()
    """Places of the bigraph (node names, and regions as :class:`~semantics.bigraphs.bigraph.Region`)."""
    links: frozenset[str] = frozenset()
    """Links of the bigraph (outer names and edges)."""
    messages: frozenset[str] = frozenset()
    """bigActors whose messages in μ are meant (the messages addressed to them)."""
    requests: frozenset[str] = frozenset()
    """bigActors whose requests in η are meant."""
    physical: bool = False
    """The physical model P and the interpretation β (Ch. 5)."""


NOTHING = Parts()


@fast_init
@dataclass(frozen=True)
class Footprint:
    """What a step reads and what it writes: the basis of independence (two steps whose
    writes meet neither the other's reads nor its writes commute).  tests/test_footprints.py
    checks that every change a step makes is among its writes."""

    reads: Parts = NOTHING
    writes: Parts = NOTHING


S = TypeVar("S")


@fast_init
@dataclass(frozen=True)
class Transition(Generic[S]):
    """``c —λ→ c'``, with what a trace records of it and what the step touched."""

    label: Label
    target: S
    event: dict[str, Any] = field(compare=False)
    """The trace event (TRACE_FORMAT.md) that names this instance."""
    served: Any = field(default=None, compare=False)
    """The request of η that this transition consumes (⟨obs⟩ ⟨ctr⟩ ⟨mgrt⟩ ⟨snd⟩ …)."""
    output: str | None = field(default=None, compare=False)
    """What a ``print`` step printed."""
    message: Any = field(default=None, compare=False)
    """The message this transition puts in μ (⟨obs⟩, ⟨snd⟩) or takes from it (⟨rcv⟩)."""
    reaction: Reaction | None = field(default=None, compare=False)
    """For the steps that react (⟨ctr⟩, ⟨actuate⟩, a BRS's reactions): the concrete rule
    and its occurrence ``B = C ∘ R ∘ d``."""
    footprint: Footprint = field(default=Footprint(), compare=False)
    """The parts of the configuration the step reads and writes."""

    @property
    def rule(self) -> RuleName:
        return self.label.rule

    @property
    def matched(self) -> frozenset[str]:
        """The nodes of B that the redex's nodes are (empty for a step that does not react)."""
        return self.reaction.occurrence.image if self.reaction is not None else frozenset()


class Refusal:
    """Why something that waits cannot move: the rule, the premise, the values.

    The premise and the reason may be given as functions, so that finding what is
    enabled costs nothing for what is not (they are written out when read)."""

    __slots__ = ("rule", "actor", "subject", "_premise", "_reason", "request")

    def __init__(
        self,
        rule: RuleName,
        actor: str,
        subject: str,
        premise: str | Callable[[], str],
        reason: str | Callable[[], str],
        request: Any = None,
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


@dataclass(frozen=True)
class Path(Sequence[Transition[S]]):
    """An execution ``c0 —λ0→ c1 —λ1→ …`` (Def 3.3): where it starts and its steps.  It
    is the sequence of its steps; what ``explore``, ``run``, the REPL, ``check-trace`` and
    the theorem reports return and print."""

    start: S
    steps: tuple[Transition[S], ...] = ()

    @property
    def configurations(self) -> list[S]:
        return [self.start, *(t.target for t in self.steps)]

    @property
    def labels(self) -> list[Label]:
        return [t.label for t in self.steps]

    @property
    def last(self) -> S:
        return self.steps[-1].target if self.steps else self.start

    def then(self, t: Transition[S]) -> Path[S]:
        """This path with one more step."""
        return Path(self.start, (*self.steps, t))

    def __len__(self) -> int:
        return len(self.steps)

    @overload
    def __getitem__(self, k: int) -> Transition[S]: ...

    @overload
    def __getitem__(self, k: slice) -> Sequence[Transition[S]]: ...

    def __getitem__(self, k: int | slice) -> Transition[S] | Sequence[Transition[S]]:
        return self.steps[k]

    def __iter__(self) -> Iterator[Transition[S]]:
        return iter(self.steps)


@dataclass(frozen=True)
class StateProperty(Generic[S]):
    """A property of a model's states (a spec's invariants): ``check(state)`` is None
    where it holds, else the reason it does not."""

    name: str
    check: Callable[[S], str | None]
    sees: Callable[[Transition[S]], bool] = field(default=lambda t: True, compare=False)
    """Whether a step may change the property's value (its footprint writes what the
    property reads): a step it does not see is invisible to it, which is what the
    partial-order reduction asks (by default it sees every step)."""


class Model(Protocol[S]):
    """A transition system to step, explore and check traces against."""

    @property
    def system(self) -> Any:
        """What the model was built from (a spec's system, a BGM model), for monitors."""
        ...

    def initial_states(self) -> list[S]:
        """Where executions start."""
        ...

    def transitions(self, state: S) -> list[Transition[S]]:
        """Every enabled instance of every rule, in a deterministic order."""
        ...

    def explain(self, state: S) -> list[Refusal]:
        """Why each thing that waits in ``state`` waits."""
        ...

    def is_terminal(self, state: S) -> bool:
        """Whether a state with no transition has ended (Def 3.9) rather than got stuck."""
        ...

    def properties(self) -> tuple[StateProperty[S], ...]:
        """The properties the model's source states (a spec's invariants)."""
        ...
