"""Place sortings ``Σ = (Θ, K, Φ)`` (thesis Def 2.2, Example 2.3, Table 4.1).

Each control has a sort; the formation rules Φ say which placings (and, for Table 4.1,
which linkings) are allowed.  A sorting is checked on demand; every violation names the
node and the formation rule it breaks.

    >>> city = PlaceSorting({"Street": "s", "Smart": "p"}, [Atomic({"p"})], roots=["s"])
    >>> from semantics.bigraphs.terms import parse_term
    >>> city.violations(parse_term("st:Street.sp:Smart.x:Street"))
    ["node sp (sort p) breaks 'a p-node is atomic': it has the child x"]
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

from semantics.bigraphs.bigraph import Bigraph, Port, Region
from semantics.errors import SortingError


def _sorts(sorts: Iterable[str]) -> str:
    sorts = sorted(sorts)
    return sorts[0] if len(sorts) == 1 else ", ".join(sorts[:-1]) + " or " + sorts[-1]


@dataclass(frozen=True)
class Atomic:
    """ "an s-node is atomic": nodes of these sorts have no children."""

    sorts: frozenset[str]

    def __init__(self, sorts: Iterable[str]) -> None:
        object.__setattr__(self, "sorts", frozenset(sorts))

    def __str__(self) -> str:
        return f"a {_sorts(self.sorts)}-node is atomic"


@dataclass(frozen=True)
class MayContain:
    """ "all children of an s-node have sort w, p or b"."""

    parents: frozenset[str]
    allowed: frozenset[str]

    def __init__(self, parents: Iterable[str], allowed: Iterable[str]) -> None:
        object.__setattr__(self, "parents", frozenset(parents))
        object.__setattr__(self, "allowed", frozenset(allowed))

    def __str__(self) -> str:
        return f"all children of a {_sorts(self.parents)}-node have sort {_sorts(self.allowed)}"


@dataclass(frozen=True)
class MayBeIn:
    """ "Uav nodes can only be nested inside Loc nodes" (``root``: or in a region)."""

    children: frozenset[str]
    allowed: frozenset[str]
    root: bool = False

    def __init__(self, children: Iterable[str], allowed: Iterable[str], root: bool = False) -> None:
        object.__setattr__(self, "children", frozenset(children))
        object.__setattr__(self, "allowed", frozenset(allowed))
        object.__setattr__(self, "root", root)

    def __str__(self) -> str:
        where = f"{_sorts(self.allowed)}-nodes" + (" or a region" if self.root else "")
        return f"{_sorts(self.children)}-nodes are nested only inside {where}"


@dataclass(frozen=True)
class MustLink:
    """ "Auv nodes are connected to only one Vessel node": each node of ``sorts`` shares a
    link with exactly ``count`` nodes of sort ``target``."""

    sorts: frozenset[str]
    target: str
    count: int = 1

    def __init__(self, sorts: Iterable[str], target: str, count: int = 1) -> None:
        object.__setattr__(self, "sorts", frozenset(sorts))
        object.__setattr__(self, "target", target)
        object.__setattr__(self, "count", count)

    def __str__(self) -> str:
        return f"a {_sorts(self.sorts)}-node is linked to exactly {self.count} {self.target}-node{'s' if self.count != 1 else ''}"


FormationRule = Atomic | MayContain | MayBeIn | MustLink


class PlaceSorting:
    """A sorting: a sort per control, formation rules, and the sorts of the regions
    (``roots``: the sorts a region's children may have, one entry per region, or one
    entry for all; Example 2.3's "all children of a θ-root have sort θ")."""

    def __init__(
        self,
        sort_of: Mapping[str, str],
        rules: Sequence[FormationRule],
        roots: Sequence[str | Iterable[str]] | None = None,
    ) -> None:
        self.sort_of = dict(sort_of)
        self.rules = tuple(rules)
        self.roots = None if roots is None else [frozenset([r]) if isinstance(r, str) else frozenset(r) for r in roots]

    def sort(self, b: Bigraph, node: str) -> str:
        control = b.control_name(node)
        if control not in self.sort_of:
            raise SortingError([f"node {node} has control {control}, which the sorting gives no sort"])
        return self.sort_of[control]

    def violations(self, b: Bigraph) -> list[str]:
        """Every breach of a formation rule, in words; empty if ``b`` is well sorted."""
        found: list[str] = []
        for v in sorted(b.nodes):
            sort = self.sort(b, v)
            children = b.node_children(v)
            for rule in self.rules:
                if isinstance(rule, Atomic) and sort in rule.sorts and b.children(v):
                    found.append(f"node {v} (sort {sort}) breaks '{rule}': it has the child {_first(b.children(v))}")
                elif isinstance(rule, MayContain) and sort in rule.parents:
                    for c in children:
                        if self.sort(b, c) not in rule.allowed:
                            found.append(
                                f"node {v} (sort {sort}) breaks '{rule}': its child {c} has sort {self.sort(b, c)}"
                            )
                elif isinstance(rule, MayBeIn) and sort in rule.children:
                    p = b.parent(v)
                    if isinstance(p, Region):
                        if not rule.root:
                            found.append(f"node {v} (sort {sort}) breaks '{rule}': it is in region {p.index}")
                    elif self.sort(b, p) not in rule.allowed:
                        found.append(
                            f"node {v} (sort {sort}) breaks '{rule}': it is inside {p}, of sort {self.sort(b, p)}"
                        )
                elif isinstance(rule, MustLink) and sort in rule.sorts:
                    partners = sorted(
                        {
                            p.node
                            for link in b.ports(v)
                            for p in b.points(link)
                            if isinstance(p, Port) and p.node != v and self.sort(b, p.node) == rule.target
                        }
                    )
                    if len(partners) != rule.count:
                        linked = ", ".join(partners) if partners else "none"
                        found.append(f"node {v} (sort {sort}) breaks '{rule}': it is linked to {linked}")
        if self.roots is not None:
            for i in range(b.regions):
                allowed = self.roots[i] if len(self.roots) > 1 else self.roots[0]
                for c in b.node_children(Region(i)):
                    if self.sort(b, c) not in allowed:
                        found.append(
                            f"node {c} (sort {self.sort(b, c)}) breaks 'all children of a {''.join(sorted(allowed))}-root "
                            f"have sort {_sorts(allowed)}': it is in region {i}"
                        )
        return found

    def check(self, b: Bigraph) -> None:
        """Raise :class:`SortingError` listing every violation, if there is one."""
        found = self.violations(b)
        if found:
            raise SortingError(found)


def _first(children) -> str:
    c = children[0]
    return c if isinstance(c, str) else f"site ${c.index}"
