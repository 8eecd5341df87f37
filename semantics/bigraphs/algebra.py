"""The algebra of bigraphs: composition (Def 2.3), tensor (Def 2.4) and identities.

``A ∘ B`` fills the sites of A with the regions of B (by index) and joins the inner names
of A with the outer names of B (by name); it is defined iff ``outer(B) = inner(A)``.
``A ⊗ B`` puts the two side by side, shifting B's indices; their names must be disjoint.

    >>> from semantics.bigraphs.terms import parse_term
    >>> street = parse_term("street1:Street[road].$0 | e/e")
    >>> print(compose(street, parse_term("sp:Smart[e]")))
    street1:Street[road].sp:Smart[e]

Support (anonymous node ids, closed-edge names) is renamed where the two operands
clash, since it carries no meaning; node identities the user gave never are.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable, Iterator

from semantics.bigraphs.bigraph import ANONYMOUS, Bigraph, Parent, Region, first_fresh, is_anonymous
from semantics.bigraphs.signature import Signature
from semantics.errors import BigraphError, InterfaceError


def compose(a: Bigraph, b: Bigraph) -> Bigraph:
    """``a ∘ b`` (Def 2.3)."""
    if b.outer_face != a.inner_face:
        raise InterfaceError(
            f"cannot compose: the outer face of the right operand, {b.outer_face}, "
            f"is not the inner face of the left operand, {a.inner_face}"
        )
    b = _apart(b, a, avoid_links=a.edges | a.outer)

    def place(p: Parent) -> Parent:
        return a.site_parent(p.index) if isinstance(p, Region) else p

    def link(l: str) -> str:
        return a.inner[l] if l in b.outer else l

    controls = {**a._control, **b._control}
    parent = {**a._parent, **{v: place(p) for v, p in b._parent.items()}}
    ports = {**a._ports, **{v: tuple(link(l) for l in ls) for v, ls in b._ports.items()}}
    return Bigraph.trusted(
        a.signature.union(b.signature) if a.signature != b.signature else a.signature,
        controls,
        parent,
        ports,
        tuple(place(p) for p in b._site_parent),
        a.regions,
        a.outer,
        a.edges | b.edges,
        {x: link(l) for x, l in b.inner.items()},
    )


def tensor(a: Bigraph, b: Bigraph) -> Bigraph:
    """``a ⊗ b`` (Def 2.4)."""
    shared_inner = a.inner.keys() & b.inner.keys()
    shared_outer = a.outer & b.outer
    if shared_inner or shared_outer:
        shared = ", ".join(sorted(shared_inner | shared_outer))
        raise InterfaceError(f"cannot tensor: both operands have the names {shared}")
    a = _apart(a, b, avoid_links=b.outer)
    b = _apart(b, a, avoid_links=a.edges | a.outer)

    def shift(p: Parent) -> Parent:
        return Region(p.index + a.regions) if isinstance(p, Region) else p

    return Bigraph.trusted(
        a.signature.union(b.signature) if a.signature != b.signature else a.signature,
        {**a._control, **b._control},
        {**a._parent, **{v: shift(p) for v, p in b._parent.items()}},
        {**a._ports, **b._ports},
        a._site_parent + tuple(shift(p) for p in b._site_parent),
        a.regions + b.regions,
        a.outer | b.outer,
        a.edges | b.edges,
        {**a.inner, **b.inner},
    )


def identity(signature: Signature, width: int = 0, names: Iterable[str] = ()) -> Bigraph:
    """``id_⟨width, names⟩``: site j in region j, and each name linked to itself."""
    names = frozenset(names)
    return Bigraph.trusted(
        signature,
        {},
        {},
        {},
        tuple(Region(j) for j in range(width)),
        width,
        names,
        frozenset(),
        {x: x for x in names},
    )


def _apart(b: Bigraph, other: Bigraph, avoid_links: frozenset[str]) -> Bigraph:
    """``b`` with its support renamed away from ``other``'s nodes and ``avoid_links``.

    Raises if both have a node with the same given identity: that is not support."""
    clash = [v for v in b.nodes if v in other]
    named = sorted(v for v in clash if not is_anonymous(v))
    if named:
        raise BigraphError(f"both bigraphs have the node{'s' if len(named) > 1 else ''} {', '.join(named)}")
    edge_clash = [e for e in b.edges if e in avoid_links]
    if not clash and not edge_clash:
        return b
    taken = set(other.nodes) | set(b.nodes)
    node_names = {v: v for v in b.nodes}
    for v, fresh in zip(clash, fresh_ids(taken), strict=False):
        node_names[v] = fresh
    taken_links = set(avoid_links) | set(b.edges) | set(b.outer)
    edge_names = {e: e for e in b.edges}
    for e, fresh in zip(edge_clash, fresh_names("e", taken_links), strict=False):
        edge_names[e] = fresh
    return rename(b, node_names, edge_names)


def with_outer_names(b: Bigraph, names: Iterable[str]) -> Bigraph:
    """``b`` with the outer names ``names`` added (idle where ``b`` does not use them)."""
    names = b.outer | frozenset(names)
    if names == b.outer:
        return b
    return Bigraph.trusted(
        b.signature,
        dict(b._control),
        dict(b._parent),
        dict(b._ports),
        b._site_parent,
        b.regions,
        names,
        b.edges,
        dict(b.inner),
    )


def rename(b: Bigraph, nodes: dict[str, str], edges: dict[str, str]) -> Bigraph:
    """``b`` with node ids and closed-edge names replaced (maps must be injective)."""

    def link(l: str) -> str:
        return edges.get(l, l)

    def place(p: Parent) -> Parent:
        return nodes.get(p, p) if isinstance(p, str) else p

    return Bigraph.trusted(
        b.signature,
        {nodes.get(v, v): c for v, c in b._control.items()},
        {nodes.get(v, v): place(p) for v, p in b._parent.items()},
        {nodes.get(v, v): tuple(link(l) for l in ls) for v, ls in b._ports.items()},
        tuple(place(p) for p in b._site_parent),
        b.regions,
        b.outer,
        frozenset(link(e) for e in b.edges),
        {x: link(l) for x, l in b.inner.items()},
    )


def fresh_ids(taken: Iterable[str]) -> Iterator[str]:
    """Anonymous ids ``#k`` not in ``taken``, in increasing order."""
    return (f"{ANONYMOUS}{k}" for k in itertools.count(first_fresh(taken)))


def fresh_names(stem: str, taken: Iterable[object]) -> Iterator[str]:
    """Names ``stem0, stem1, …`` not in ``taken`` (what is not a name takes none)."""
    taken = set(taken)
    k = 0
    while True:
        name = f"{stem}{k}"
        if name not in taken:
            yield name
        k += 1
