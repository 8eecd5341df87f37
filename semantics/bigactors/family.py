"""Families of initial bigraphs: a spec that leaves part of its initial bigraph open.

    family tokens: 0..2 Token in bag0, bag1;

adds to the spec's bigraph between 0 and 2 nodes of control Token, named ``tokens0``,
``tokens1``, …, each a child of bag0 or of bag1: every member is one initial
configuration, and a verdict is about all of them — ``explore`` enumerates them (its
initial states), ``bmc`` gives z3 the whole family at once and, with a counterexample,
the member it starts from.  Several families combine: a member of each.  The nodes are
named, so two members that differ only in which token is where are two members: a
behaviour may name ``tokens0``.

    >>> from semantics.bigraphs.bigraph import Bigraph, Region
    >>> from semantics.bigraphs.signature import Signature
    >>> K = Signature.of(Bag=0, Token=0)
    >>> B = Bigraph(K, controls={"bag0": "Bag", "bag1": "Bag"}, parent={"bag0": Region(0), "bag1": Region(0)})
    >>> family = Family("tokens", "Token", 0, 2, ("bag0", "bag1"))
    >>> family.size, len(list(members(B, (family,))))
    (7, 7)
    >>> sorted(str(m) for m in members(B, (family,)))[:2]
    ['bag0:Bag | bag1:Bag', 'bag0:Bag | bag1:Bag.(tokens0:Token | tokens1:Token)']
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator
from dataclasses import dataclass

from semantics.bigraphs.bigraph import Bigraph, Parent
from semantics.errors import Position


@dataclass(frozen=True)
class Family:
    """Between ``low`` and ``high`` nodes of ``control``, named ``name0``, ``name1``, …,
    each a child of one of ``places``."""

    name: str
    control: str
    low: int
    high: int
    places: tuple[str, ...]
    position: Position | None = None

    def node(self, k: int) -> str:
        return f"{self.name}{k}"

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(self.node(k) for k in range(self.high))

    @property
    def size(self) -> int:
        """How many ways it adds nodes: Σ_{n=low..high} |places|^n."""
        return sum(len(self.places) ** n for n in range(self.low, self.high + 1))

    def additions(self) -> Iterator[dict[str, tuple[str, Parent]]]:
        """Each way of adding its nodes: name → (control, parent)."""
        for n in range(self.low, self.high + 1):
            for where in itertools.product(self.places, repeat=n):
                yield {self.node(k): (self.control, place) for k, place in enumerate(where)}


def members(B: Bigraph, families: tuple[Family, ...]) -> Iterator[Bigraph]:
    """Every initial bigraph of the families over B (B itself when there is none), the
    smallest first."""
    for parts in itertools.product(*(list(f.additions()) for f in families)):
        added: dict[str, tuple[str, Parent]] = {}
        for part in parts:
            added.update(part)
        yield B.with_nodes(added) if added else B
