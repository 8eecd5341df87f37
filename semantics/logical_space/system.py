"""A logical-space system (Ch. 5): a BigActor system whose bigraph is the logical
model L, with the physical model P, the interpretation β and the environment's events
beside it.  Its initial configuration is ⟨α | (L, P, β) | ∅⟩ (Def 5.9).

    >>> from specs.language import load_spec
    >>> system = load_spec("paper_examples/ex5_4_oil_spill.bas")
    >>> c0 = system.initial()
    >>> type(c0).__name__, c0.structure.is_consistent()
    ('SpatialConfiguration', True)
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field

from semantics.bigactors.system import System
from semantics.logical_space.configuration import SpatialConfiguration
from semantics.logical_space.physical import EnvironmentEvent, PhysicalModel


@dataclass(frozen=True)
class SpatialSystem(System):
    physical: PhysicalModel = field(default_factory=PhysicalModel)
    """The physical model P at the start."""
    beta: tuple[tuple[str, str], ...] = ()
    """β at the start: logical name ↦ physical name."""
    environment: tuple[EnvironmentEvent, ...] = ()
    """The named environment events ⟨env⟩ can perform (D14)."""

    def initial(self) -> SpatialConfiguration:
        return next(self.initial_configurations())

    def initial_configurations(self) -> Iterator[SpatialConfiguration]:
        """The configuration with P and β beside (a logical-space spec has no family)."""
        for c in System.initial_configurations(self):
            yield SpatialConfiguration(
                c.actors, c.hosts, c.messages, c.requests, c.bigraph, physical=self.physical, beta=self.beta
            )
