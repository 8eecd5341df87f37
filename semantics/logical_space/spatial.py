"""Spatial structures S = (L, P, β) (thesis Defs 5.1–5.7, 5.11–5.13): a bigraph as the
logical model, a physical model of regions and connections, and the partial physical
interpretation β of logical names (nodes and link names) as physical ones.

Both models are read as the two relations of §5.3, over names:

* ``parent``: (child, parent) pairs — for L, a node and the node it sits in;
* ``linking``: (link, member) pairs — for L, an outer name and a node with a port on
  it; for P, a connection and a location it lists (the binary form of §5.3, L1053).

Consistency (Def 5.4) is then "β maps every fully interpreted pair of L to a pair of P",
and the containments ⊆L, ⊆P (Defs 5.5, 5.6) are inclusions of domains and relations.

    >>> from specs.language import load_spec
    >>> S = load_spec("paper_examples/ex5_6_inconsistent.bas").initial().structure
    >>> logical_relations(S.logical).parent, physical_relations(S.physical).parent
    (frozenset({('uav0', 'shore')}), frozenset({('uav0', 'searchArea0')}))
    >>> S.is_consistent()
    False
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from semantics.bigraphs.bigraph import Bigraph, is_anonymous
from semantics.logical_space.physical import PhysicalModel


@dataclass(frozen=True)
class Relations:
    """A model as §5.3 reads it: a domain of names and the two relations over it."""

    domain: frozenset[str]
    parent: frozenset[tuple[str, str]]
    linking: frozenset[tuple[str, str]]

    def __le__(self, other: Relations) -> bool:
        """Defs 5.5 and 5.6: containment of domains and of every relation."""
        return self.domain <= other.domain and self.parent <= other.parent and self.linking <= other.linking

    def missing_from(self, other: Relations) -> list[str]:
        """Why ``self ⊆ other`` fails, in words (empty when it holds)."""
        found = [f"{n} is not in the model" for n in sorted(self.domain - other.domain)]
        found += [f"{c} is not in {p}" for c, p in sorted(self.parent - other.parent)]
        found += [f"{m} is not on {l}" for l, m in sorted(self.linking - other.linking)]
        return found


def logical_relations(L: Bigraph) -> Relations:
    """dom(L): the named nodes and the outer names; parent_L, linking_L over them.
    Anonymous nodes and closed edges have no name, so no physical interpretation: they
    are not in the domain (D1's anonymous nodes belong to patterns, not to the world)."""
    nodes = {v for v in L.nodes if not is_anonymous(v)}
    parent = frozenset((v, p) for v in nodes if isinstance(p := L.parent(v), str) and not is_anonymous(p))
    linking = frozenset((l, v) for v in nodes for l in L.ports(v) if l in L.outer)
    return Relations(frozenset(nodes) | frozenset(L.outer), parent, linking)


def physical_relations(P: PhysicalModel) -> Relations:
    return Relations(P.domain, P.parent_pairs(), P.linking_pairs())


Interpretation = Mapping[str, str]
"""β: logical name ⇀ physical name."""


def image(relations: Relations, beta: Interpretation) -> Relations:
    """β applied to a model: the interpreted names, and the pairs whose members are all
    interpreted — Def 5.11's canonical physical interpretation P_R of R is image(R, β)."""
    return Relations(
        frozenset(beta[n] for n in relations.domain if n in beta),
        frozenset((beta[a], beta[b]) for a, b in relations.parent if a in beta and b in beta),
        frozenset((beta[a], beta[b]) for a, b in relations.linking if a in beta and b in beta),
    )


@dataclass(frozen=True)
class SpatialStructure:
    """S = (L, P, β) (Def 5.3)."""

    logical: Bigraph
    physical: PhysicalModel
    beta: tuple[tuple[str, str], ...] = ()

    @classmethod
    def make(cls, logical: Bigraph, physical: PhysicalModel, beta: Interpretation) -> SpatialStructure:
        return cls(logical, physical, tuple(sorted(beta.items())))

    @property
    def interpretation(self) -> dict[str, str]:
        return dict(self.beta)

    def inconsistencies(self, logical: Relations | None = None) -> list[str]:
        """Def 5.4 for (L′, P, β), L′ = L by default: every pair of L′ whose members are
        all interpreted is a pair of P.  Each failure names the relation and the
        locations (Example 5.6)."""
        beta = self.interpretation
        L = logical if logical is not None else logical_relations(self.logical)
        P = self.physical
        found = []
        parents, links, domain = P.parent_pairs(), P.linking_pairs(), P.domain
        for name in sorted(n for n in L.domain if n in beta and beta[n] not in domain):
            found.append(f"β({name}) = {beta[name]}, which is not a location of the physical model")
        for child, parent in sorted(L.parent):
            if child in beta and parent in beta and (beta[child], beta[parent]) not in parents:
                where = P.parent(beta[child])
                inside = f"lies in {where}" if where is not None else "lies in no region"
                found.append(
                    f"parent: {child} is in {parent} in the logical model, but β({child}) = {beta[child]} "
                    f"{inside}, not in β({parent}) = {beta[parent]}"
                )
        for link, member in sorted(L.linking):
            if link in beta and member in beta and (beta[link], beta[member]) not in links:
                found.append(
                    f"linking: {member} is on {link} in the logical model, but β({link}) = {beta[link]} "
                    f"does not join β({member}) = {beta[member]}"
                )
        return found

    def is_consistent(self) -> bool:
        """Def 5.4."""
        return not self.inconsistencies()

    def is_locally_consistent(self, part: Bigraph | Relations) -> bool:
        """Def 5.7: S is locally consistent with respect to L′ if L′ ⊆L L and (L′, P, β) is consistent."""
        relations = part if isinstance(part, Relations) else logical_relations(part)
        return relations <= logical_relations(self.logical) and not self.inconsistencies(relations)

    def canonical(self, part: Bigraph | Relations) -> Relations:
        """Def 5.11: P_R, the canonical physical interpretation of R under β."""
        relations = part if isinstance(part, Relations) else logical_relations(part)
        return image(relations, self.interpretation)

    def logically_executable(self, redex: Bigraph | Relations) -> bool:
        """Def 5.12: R ⊆L L."""
        relations = redex if isinstance(redex, Relations) else logical_relations(redex)
        return relations <= logical_relations(self.logical)

    def physically_executable(self, redex: Bigraph | Relations) -> bool:
        """Def 5.13: P_R ⊆P P."""
        return self.canonical(redex) <= physical_relations(self.physical)


def induced_bigraph(P: PhysicalModel, controls: Mapping[str, str], signature) -> tuple[Bigraph, dict[str, str]]:
    """The bigraph driver (§6.4): from a physical model alone, the logical model it
    induces and β.  Each location becomes a node of the same name (footnote 4), with the
    control ``controls`` gives it, placed in the node of its parent_P (a root if none);
    each connection becomes an outer name linking the nodes of the locations it lists,
    through their ports in name order (a node has as many connections as its control's
    arity, or the induced model is refused).  S = (L, P, β) is then consistent."""
    from semantics.bigraphs.bigraph import Region

    missing = sorted(set(P.names) - set(controls))
    if missing:
        raise ValueError(f"no control for {', '.join(missing)}")
    ports: dict[str, list[str]] = {n: [] for n in P.names}
    for c in P.connections:
        for p in sorted(c.locations):
            ports[p].append(c.name)
    for n, links in ports.items():
        arity = signature[controls[n]].arity
        if len(links) > arity:
            raise ValueError(f"{n} is on {len(links)} connections, but a {controls[n]} has {arity} ports")
        links += [f"/{n}_{k}" for k in range(len(links), arity)]
    L = Bigraph(
        signature,
        controls={n: controls[n] for n in P.names},
        parent={n: where if (where := P.parent(n)) is not None else Region(0) for n in P.names},
        ports={n: tuple(l) for n, l in ports.items()},
        outer=[c.name for c in P.connections],
        edges=[l for ls in ports.values() for l in ls if l.startswith("/")],
    )
    return L, {n: n for n in [*P.names, *(c.name for c in P.connections)]}
