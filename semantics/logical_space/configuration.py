"""Logical-space configurations ⟨α | S | η⟩ (thesis Def 5.9), S = (L, P, β).

They are BigActor configurations (the agents keep their hosts, which their queries
start from) whose bigraph is the logical model L, with the physical model P and the
interpretation β beside it; η holds OBS(a, q) and CTR(a, R ⇒ R′) as observe and control
requests, and READY(a, obs) as :class:`ReadyRequest`.  μ stays empty: spatial agents do
not message each other (Def 5.8's grammar has no send).

    >>> from specs.language import load_spec
    >>> c = load_spec("paper_examples/ex5_4_oil_spill.bas").initial()
    >>> c.host("uav"), c.physical.parent("uav0"), dict(c.beta)["uav0"]
    ('uav0', 'shore', 'uav0')
    >>> c.replace(requests=()).physical == c.physical, c.is_terminal()
    (True, False)
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

from semantics.bigactors.behaviour import Ready
from semantics.bigactors.configuration import Configuration
from semantics.logical_space.physical import PhysicalModel
from semantics.logical_space.spatial import SpatialStructure


@dataclass(frozen=True, eq=False)
class SpatialConfiguration(Configuration):
    physical: PhysicalModel = field(default_factory=PhysicalModel)
    beta: tuple[tuple[str, str], ...] = ()

    def replace(
        self, *, physical: PhysicalModel | None = None, beta: Mapping[str, str] | None = None, **parts
    ) -> SpatialConfiguration:
        base = Configuration.replace(self, **parts)
        return SpatialConfiguration(
            base.actors,
            base.hosts,
            base.messages,
            base.requests,
            base.bigraph,
            physical=self.physical if physical is None else physical,
            beta=self.beta if beta is None else tuple(sorted(beta.items())),
        )

    @property
    def structure(self) -> SpatialStructure:
        return SpatialStructure(self.bigraph, self.physical, self.beta)

    def key(self) -> tuple:
        # P and β are values (names and coordinates): they join the key as they are
        return (Configuration.key(self), self.physical, self.beta)

    def is_terminal(self) -> bool:
        """η = ∅ and every agent has ended or waits at react(x) (Def 3.9 read for Def 5.9)."""
        return not self.requests and all(a.next is None or isinstance(a.next, Ready) for _, a in self.actors)
