"""A BigActor system as a spec describes it: the model (signature, rules, initial
bigraph), the bigActors with their hosts and behaviours, named behaviours, the
locality policy (D4), and the rules of its semantics (Fig 3.13, or Fig 3.6 for plain
actors).  Its :meth:`~System.initial` configuration is where executions start
(``⟨α | host | ∅ | ∅ | B⟩``).

    >>> from specs.language import load_spec
    >>> system = load_spec("paper_examples/ex3_5_app2_social2.bas")
    >>> system.semantics, [r.__name__ for r in system.rules][:4], system.initial().host("app2")
    ('bigactor', ['nil', 'fun', 'new', 'rcv'], 'sp')
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from semantics.bigactors.behaviour import Definition, Stmt
from semantics.bigactors.configuration import Actor, ActorConfiguration, Configuration
from semantics.bigactors.family import Family, members
from semantics.bigactors.invariants import Invariant
from semantics.bigactors.values import Value
from semantics.bigraphs.bgm import Model
from semantics.bigraphs.locality import Locality
from semantics.bigraphs.sorting import PlaceSorting
from semantics.errors import Position
from semantics.readings import Readings

if TYPE_CHECKING:  # for annotations only: the rules import this module
    from semantics.transitions import Refusal, Transition

Rule = Callable[..., Iterable["Transition[Any] | Refusal"]]
"""A rule of a semantics: ``rule(system, c, only=None)`` yields, for every instance
whose premises hold, a transition, and for every instance that waits, a refusal."""


@dataclass(frozen=True)
class ActorSpec:
    """One bigActor of the spec: ``bigactor NAME hosted_at HOST with E { b }``."""

    name: str
    host: str | None
    env: tuple[tuple[str, Value], ...]
    body: tuple[Stmt, ...]
    locality: Locality | None = None
    position: Position | None = None


@dataclass(frozen=True)
class System:
    name: str
    semantics: str
    """The name of the semantics the spec chose: ``bigactor`` (Fig 3.13), ``actor``
    (Fig 3.6) or ``logical-space`` (Ch. 5), as reports and traces say it."""
    model: Model | None
    actors: tuple[ActorSpec, ...]
    definitions: Mapping[str, Definition] = field(default_factory=dict)
    locality: Locality = field(default_factory=Locality)
    source: str = "<spec>"
    sorting: PlaceSorting | None = None
    """Def 2.2, when the spec gives one (checked on demand)."""
    invariants: tuple[Invariant, ...] = ()
    """Predicates over configurations the spec asks to hold in every reachable one."""
    readings: Readings = field(default_factory=Readings)
    """How the rules read the thesis where it can be read more than one way
    (:mod:`semantics.readings`)."""
    rules: tuple[Rule, ...] = ()
    """The rules of the semantics, in its figure's order."""
    families: tuple[Family, ...] = ()
    """Where the spec leaves its initial bigraph open (``family``): each member is an
    initial configuration (:mod:`semantics.bigactors.family`)."""

    @property
    def _specs(self) -> dict[str, ActorSpec]:
        return {a.name: a for a in self.actors}

    def initial(self) -> Configuration:
        """``⟨α | host | ∅ | ∅ | B⟩``; ``⟨α | ∅⟩`` for plain actors (no model, no bigraph).
        With families, the first of :meth:`initial_configurations` (the smallest)."""
        return next(self.initial_configurations())

    def initial_configurations(self) -> Iterator[Configuration]:
        """Every initial configuration: one per member of the spec's families (one
        when it has none)."""
        alpha = {a.name: Actor.make(dict(a.env), a.body) for a in self.actors}
        if self.model is None:
            yield ActorConfiguration.of(alpha)
            return
        assert self.model.agent is not None, "a spec's model has an agent (the spec reader checks it)"
        hosts = {a.name: a.host for a in self.actors if a.host is not None}
        for B in members(self.model.agent, self.families):
            yield Configuration.make(alpha, hosts, (), (), B)

    def locality_of(self, actor: str) -> Locality:
        """The locality policy of a bigActor: its own, its creator's (``a.1`` is a's
        child), or the spec's."""
        specs = self._specs
        name = actor
        while True:
            spec = specs.get(name)
            if spec is not None and spec.locality is not None:
                return spec.locality
            if "." not in name:
                return self.locality
            name = name.rsplit(".", 1)[0]
