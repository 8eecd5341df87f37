"""A BigActor system as a spec describes it: the model (signature, rules, initial
bigraph), the bigActors with their hosts and behaviours, named behaviours, and the
locality policy (D4).  Its :meth:`~System.initial` configuration is where executions
start (``⟨α | host | ∅ | ∅ | B⟩``).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

from semantics.bigactors.behaviour import Definition, Stmt
from semantics.bigactors.configuration import Actor, Configuration
from semantics.errors import Position
from semantics.bigraphs.locality import Locality
from semantics.bigraphs.bgm import Model
from semantics.logical_space.physical import EnvironmentEvent, PhysicalModel
from semantics.logical_space.configuration import SpatialConfiguration
from semantics.bigactors.invariants import Invariant
from semantics.bigraphs.sorting import PlaceSorting
from semantics.bigactors.values import Value

SEMANTICS = ("bigactor", "actor", "logical-space")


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
    """``bigactor`` (Fig 3.13), ``actor`` (Fig 3.6) or ``logical-space`` (Ch. 5)."""
    model: Model | None
    actors: tuple[ActorSpec, ...]
    definitions: Mapping[str, Definition] = field(default_factory=dict)
    locality: Locality = field(default_factory=Locality)
    source: str = "<spec>"
    sorting: PlaceSorting | None = None
    """Def 2.2, when the spec gives one (checked on demand)."""
    invariants: tuple[Invariant, ...] = ()
    """Predicates over configurations the spec asks to hold in every reachable one."""
    keep_hosts: bool = False
    """A departure from D5, on request: after ⟨nil : a⟩, host(a) stays defined, so that
    a's pending requests can still be served."""
    physical: PhysicalModel | None = None
    """The logical-space semantics' physical model P at the start."""
    beta: tuple[tuple[str, str], ...] = ()
    """β at the start: logical name ↦ physical name."""
    environment: tuple[EnvironmentEvent, ...] = ()
    """The named environment events ⟨env⟩ can perform (D14)."""

    @property
    def _specs(self) -> dict[str, ActorSpec]:
        return {a.name: a for a in self.actors}

    def initial(self) -> Configuration:
        c = Configuration.make(
            {a.name: Actor.make(dict(a.env), a.body) for a in self.actors},
            {a.name: a.host for a in self.actors if a.host is not None},
            (),
            (),
            self.model.agent if self.model is not None else None,
        )
        if self.semantics != "logical-space":
            return c
        return SpatialConfiguration(c.actors, c.hosts, c.messages, c.requests, c.bigraph,
                                    physical=self.physical or PhysicalModel(), beta=self.beta)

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
