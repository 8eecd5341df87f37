"""Equality of bigraphs and a fingerprint that is stable across processes.

Two bigraphs are equal when one is the other up to a renaming of its *support*: the
internal ids of anonymous nodes (D1) and the names of closed edges.  Node identities
the user gave, outer and inner names, site and region indices are kept; sibling order
never mattered, since the parent map is a map.

The fingerprint is an isomorphism invariant computed by hashing (blake2b, never
Python's salted ``hash``): subtree hashes bottom-up (Aho–Hopcroft–Ullman) with the
links of each port, where closed edges are coloured by iterated refinement over the
positions of their ports.  Equal fingerprints are confirmed by an exact check: an
isomorphism is proposed by pairing nodes with equal hashes and verified; where that
fails (hash ties between nodes that edges tell apart, or a collision) networkx's exact
VF2 matcher decides.  So a visited set keyed by fingerprints never merges distinct
states silently.

    >>> from semantics.bigraphs.terms import parse_term
    >>> from semantics.bigraphs.signature import Signature
    >>> K = Signature.of(a=0, b=0, c=0)
    >>> parse_term("a | b.c", K) == parse_term("b.c | a", K)
    True
"""

from __future__ import annotations

import bisect
import hashlib
from collections.abc import Set as AbstractSet
from dataclasses import dataclass
from typing import TYPE_CHECKING

from semantics.bigraphs.bigraph import ANONYMOUS, Bigraph, InnerName, Parent, Place, Region, Site, _set, is_anonymous

if TYPE_CHECKING:
    import networkx as nx


def _h(*parts: object) -> bytes:
    return hashlib.blake2b(repr(parts).encode(), digest_size=16).digest()


_SITE_TOKENS: dict[int, bytes] = {}


def _site_token(j: int) -> bytes:
    token = _SITE_TOKENS.get(j)
    if token is None:
        token = _SITE_TOKENS[j] = _h("site", j)
    return token


@dataclass(frozen=True)
class Canonical:
    """The invariant hashes of one bigraph, kept with it (it is immutable)."""

    fingerprint: str
    hash: int
    subtree: dict[str, bytes]
    edge_color: dict[str, bytes]


def canonical(b: Bigraph) -> Canonical:
    """The invariant hashes of ``b``, computed once."""
    found = b._canonical
    if found is None:
        key = exact_key(b)
        if key is not None:
            digest = _h("exact", key)
            found = Canonical(digest.hex(), int.from_bytes(digest[:8], "big"), {}, {})
        else:
            found = _compute(b)
        b._cache("_canonical", found)
    return found


_IDLE = "-"  # not a name, so it cannot be confused with one


def exact_key(b: Bigraph) -> tuple | None:
    """A complete description of ``b`` up to support, as nested tuples (AHU with the
    labels themselves rather than their hashes): equal keys exactly when the bigraphs are
    equal.  It exists when every closed edge is an idle port (one port, no inner name),
    as in BigMC's and the original runtime's models; with other edges, None."""
    found = b._key
    if found is None:
        return key_and_change(b)[0]
    return found or None


Change = tuple[tuple[int, list[tuple], list[tuple]], ...]
"""What a reaction did to its bigraph's exact key: for each region it changed, the
entries taken out and those put in."""


def key_and_change(b: Bigraph) -> tuple[tuple | None, Change | None]:
    """``exact_key(b)``, and, if it is made now from the key of the bigraph b was made
    from (a reaction's result), the change the reaction made to it."""
    if b._key is not None:
        return b._key or None, None
    made = b._made_from
    derived = None
    if made is not None:
        _set(b, "_made_from", None)  # needed once
        before, changed, removed = made
        parent = before()
        derived = _derived(b, parent, changed, removed) if parent is not None else None
    key = b._cache("_key", derived[0] if derived is not None else _exact_key(b) or ())
    return key or None, derived[1] if derived is not None else None


def _exact_key(b: Bigraph) -> tuple | None:
    keyed = _keyed(b)
    return keyed[0] if keyed is not None else None


def _keyed(b: Bigraph) -> tuple[tuple, dict[str, tuple]] | None:
    """b's exact key and each node's subtree in it (None: b has none)."""
    for e in b.edges:
        points = b.points(e)
        if len(points) != 1 or isinstance(points[0], InnerName):
            return None
    idle = b.edges
    # on every new state's path: the bigraph's own tables, read directly
    ports = b._ports if not idle else {v: tuple(_IDLE if l in idle else l for l in ls) for v, ls in b._ports.items()}
    control, node_children = b._control, b.node_children_table()
    sites: dict[Parent, list[tuple[str, int]]] = {}
    for j, p in enumerate(b._site_parent):
        sites.setdefault(p, []).append(("$", j))
    roots = [Region(i) for i in range(b.regions)]
    order: list[str] = []  # parents before children
    stack = [v for r in roots for v in node_children.get(r, ())]
    while stack:
        v = stack.pop()
        order.append(v)
        stack.extend(node_children.get(v, ()))
    subtree: dict[str, tuple] = {}

    def children(p: Parent) -> tuple:
        found = [subtree[c] for c in node_children.get(p, ())]
        found.extend(sites.get(p, ()))
        found.sort()
        return tuple(found)

    for v in reversed(order):
        # a leaf (most nodes of a model's flat places) has no children to sort
        inside = children(v) if v in node_children or v in sites else ()
        subtree[v] = ("" if v.startswith(ANONYMOUS) else v, control[v], ports[v], inside)
    regions = tuple(children(r) for r in roots)
    key = ("bigraph", b.regions, b.sites, regions, tuple(sorted(b.outer)), tuple(sorted(b.inner.items())))
    return key, subtree


def subtree(b: Bigraph, v: str) -> tuple:
    """v's entry in b's exact key (b ground, without closed edges): from b's subtrees
    where they are made, else read from b's tables — a result known by its key and
    built (semantics.bigraphs.reactions) has the key, not the subtrees, and its
    reactions' changes need only the entries of their redexes' images
    (decomposition.key_change)."""
    made = b._subtrees
    if made is not None:
        return made[v]
    return _entry(b._control, b._ports, b._node_children, v)


def _entry(control: dict[str, str], ports: dict[str, tuple[str, ...]], children: dict, v: str) -> tuple:
    # (a function of its own, not a closure calling itself: that would be a cycle, kept
    # until the collector runs, holding the tables)
    inside = children.get(v)
    return (
        "" if v.startswith(ANONYMOUS) else v,
        control[v],
        ports[v],
        tuple(sorted([_entry(control, ports, children, c) for c in inside])) if inside else (),
    )


def _derived(
    after: Bigraph, before: Bigraph, changed: AbstractSet[str], removed: AbstractSet[str]
) -> tuple[tuple, Change] | None:
    """The exact key of ``after``, made from ``before`` by changing the entries (control,
    place, links) of the nodes ``changed`` at most, and taking the nodes ``removed`` out
    (a reaction: semantics.bigraphs.decomposition.react says so): a node with nothing
    changed at or below it has before's subtree, so only the changed nodes, the places
    above them and the regions holding those are walked again.  The key after's own
    tables give (tests/test_exact_key.py), with the change made to each region's entries;
    None where this does not apply (sites, closed edges, another interface)."""
    if after.edges or after._site_parent or before._site_parent:
        return None
    if (
        after.regions != before.regions
        or (after.outer is not before.outer and after.outer != before.outer)  # (a reaction's is B's)
        or after._inner != before._inner
    ):
        return None
    subtrees = before._subtrees
    if subtrees is None:
        keyed = _keyed(before)
        if keyed is None:
            return None
        subtrees = keyed[1]
        _set(before, "_subtrees", subtrees)
        if before._key is None:  # the same tuples as the subtrees: an entry is found by identity
            _set(before, "_key", keyed[0])
    key: tuple | None = before._key or exact_key(before)
    assert key is not None
    control, parent, ports = after._control, after._parent, after._ports
    old_control, old_parent, old_ports = before._control, before._parent, before._ports
    touched: set[Parent] = set()  # the nodes whose entry changed, and the places they left or joined
    for v in changed:
        p, old = parent[v], old_parent.get(v)
        if old is None:
            touched.update((v, p))
        elif old != p or old_ports[v] != ports[v] or old_control[v] != control[v]:
            touched.update((v, p, old))
    if removed:
        touched.update([old_parent[v] for v in removed])
    walked: set[str] = set()  # the nodes whose subtree is not before's: those, and every node above
    regions: set[int] = set()
    for place in touched:
        while isinstance(place, str) and place not in walked and place in parent:
            walked.add(place)
            place = parent[place]
        if isinstance(place, Region):
            regions.add(place.index)
    # a walked node's children: before's that are still below it, and those that came
    old_children = before._node_children
    below = {w: [c for c in old_children.get(w, ()) if parent.get(c) == w] for w in walked}
    for v in changed:
        p = parent[v]
        if p in below and old_parent.get(v) != p:
            below[p].append(v)
    order: list[str] = []  # each walked node after those above it
    stack = [v for v in walked if isinstance(parent[v], Region)]
    while stack:
        v = stack.pop()
        order.append(v)
        if below[v]:
            stack.extend([c for c in below[v] if c in walked])
    subtree = dict(subtrees)
    for v in removed:
        del subtree[v]
    for v in reversed(order):
        inside = tuple(sorted([subtree[c] for c in below[v]])) if below[v] else ()
        subtree[v] = ("" if v.startswith(ANONYMOUS) else v, control[v], ports[v], inside)
    # what each region's entries lose and gain: the reaction's change, as the key sees it
    change = []
    for i in regions:
        region = Region(i)
        out = [subtrees[v] for gone in (walked, removed) for v in gone if old_parent.get(v) == region]
        change.append((i, out, [subtree[v] for v in walked if parent[v] == region]))
    _set(after, "_subtrees", subtree)
    made = tuple(change)
    return with_change(key, made), made


def with_change(key: tuple, change: Change) -> tuple:
    """An exact key with a reaction's change to its regions' entries made (each
    region's entries stay sorted): the key of the reaction's result."""
    places = list(key[3])
    for i, out, into in change:
        entries = list(places[i])
        for entry in out:
            entries.remove(entry)
        for entry in into:
            bisect.insort(entries, entry)
        places[i] = tuple(entries)
    return (*key[:3], tuple(places), *key[4:])


def _compute(b: Bigraph) -> Canonical:
    edge_color = {
        e: _h("edge", tuple(sorted(p.name for p in b.points(e) if isinstance(p, InnerName)))) for e in b.edges
    }
    classes = len(set(edge_color.values()))
    order = [v for i in range(b.regions) for v in b.descendants(Region(i)) if isinstance(v, str)]
    while True:
        subtree = _subtrees(b, order, edge_color)
        if not b.edges:
            break
        context = _contexts(b, order, subtree)
        refined = {
            e: _h(
                edge_color[e],
                tuple(sorted((context[p.node], p.index) for p in b.points(e) if not isinstance(p, InnerName))),
            )
            for e in b.edges
        }
        if len(set(refined.values())) == classes:
            break
        edge_color, classes = refined, len(set(refined.values()))
    regions = tuple(
        _h("region", tuple(sorted(_token(c, subtree) for c in b.children(Region(i))))) for i in range(b.regions)
    )
    inner = tuple(sorted((x, _link_token(b, link, edge_color)) for x, link in b.inner.items()))
    digest = _h(
        "bigraph",
        b.regions,
        b.sites,
        regions,
        tuple(sorted(b.outer)),
        inner,
        tuple(sorted(edge_color.values())),
    )
    return Canonical(digest.hex(), int.from_bytes(digest[:8], "big"), subtree, edge_color)


def _link_token(b: Bigraph, link: str, edge_color: dict[str, bytes]) -> tuple[str, object]:
    return ("e", edge_color[link]) if link in b.edges else ("o", link)


def _token(place: Place, subtree: dict[str, bytes]) -> bytes:
    return _site_token(place.index) if isinstance(place, Site) else subtree[place]


def _subtrees(b: Bigraph, order: list[str], edge_color: dict[str, bytes]) -> dict[str, bytes]:
    subtree: dict[str, bytes] = {}
    for v in reversed(order):  # children before parents
        subtree[v] = _h(
            "" if is_anonymous(v) else v,
            b.control_name(v),
            tuple(_link_token(b, link, edge_color) for link in b.ports(v)),
            tuple(sorted(_token(c, subtree) for c in b.children(v))),
        )
    return subtree


def _contexts(b: Bigraph, order: list[str], subtree: dict[str, bytes]) -> dict[str, bytes]:
    context: dict[str, bytes] = {}
    for v in order:  # parents before children
        p = b.parent(v)
        above = context[p] if isinstance(p, str) else _h("root", p.index)
        context[v] = _h(above, subtree[v])
    return context


def equal(a: Bigraph, b: Bigraph) -> bool:
    """Exact equality up to support (anonymous node ids and closed-edge names)."""
    if a is b:
        return True
    if a._key and b._key:  # both keyed already (every state of an exploration): the keys say it all
        return a._key == b._key
    if (
        a.regions != b.regions
        or a.sites != b.sites
        or a.outer != b.outer
        or a.inner.keys() != b.inner.keys()
        or len(a) != len(b)
        or len(a.edges) != len(b.edges)
    ):
        return False
    ka, kb = exact_key(a), exact_key(b)
    if ka is not None or kb is not None:
        return ka == kb
    ca, cb = canonical(a), canonical(b)
    if ca.fingerprint != cb.fingerprint:
        return False
    proposal = _propose(a, b, ca, cb)
    if proposal is not None and _verify(a, b, *proposal):
        return True
    return _vf2(a, b, ca, cb)


def _propose(a: Bigraph, b: Bigraph, ca: Canonical, cb: Canonical) -> tuple[dict[str, str], dict[str, str]] | None:
    """Pair nodes top-down by equal subtree hash (ties in sorted order), and edges by
    the ports the node pairing puts on them.  None if no such pairing exists."""
    node_map: dict[str, str] = {}
    stack: list[tuple[Parent, Parent]] = [(Region(i), Region(i)) for i in range(a.regions)]
    while stack:
        pa, pb = stack.pop()
        groups: dict[bytes, list[str]] = {}
        for c in a.node_children(pa):
            groups.setdefault(ca.subtree[c], []).append(c)
        targets: dict[bytes, list[str]] = {}
        for c in b.node_children(pb):
            targets.setdefault(cb.subtree[c], []).append(c)
        if groups.keys() != targets.keys():
            return None
        for key, sources in groups.items():
            if len(sources) != len(targets[key]):
                return None
            for v, w in zip(sources, targets[key], strict=False):
                node_map[v] = w
                stack.append((v, w))
    edge_map: dict[str, str] = {}
    for v, w in node_map.items():
        for la, lb in zip(a.ports(v), b.ports(w), strict=False):
            if la in a.edges:
                if edge_map.setdefault(la, lb) != lb:
                    return None
    for x, la in a.inner.items():
        if la in a.edges and edge_map.setdefault(la, b.inner[x]) != b.inner[x]:
            return None
    return node_map, edge_map


def _verify(a: Bigraph, b: Bigraph, node_map: dict[str, str], edge_map: dict[str, str]) -> bool:
    if len(node_map) != len(a) or len(set(node_map.values())) != len(b):
        return False
    if set(edge_map) != set(a.edges) or set(edge_map.values()) != set(b.edges):
        return False

    def place(p: Parent) -> Parent:
        return p if isinstance(p, Region) else node_map[p]

    def link(la: str) -> str:
        return edge_map[la] if la in a.edges else la

    for v, w in node_map.items():
        if is_anonymous(v) != is_anonymous(w) or (not is_anonymous(v) and v != w):
            return False
        if a.control_name(v) != b.control_name(w) or place(a.parent(v)) != b.parent(w):
            return False
        if tuple(link(la) for la in a.ports(v)) != b.ports(w):
            return False
    if any(place(a.site_parent(j)) != b.site_parent(j) for j in range(a.sites)):
        return False
    return all(link(la) == b.inner[x] for x, la in a.inner.items())


def _vf2(a: Bigraph, b: Bigraph, ca: Canonical, cb: Canonical) -> bool:
    from networkx.algorithms.isomorphism import DiGraphMatcher  # only where hashes tie: rare

    matcher = DiGraphMatcher(_graph(a, ca), _graph(b, cb), node_match=lambda x, y: x["label"] == y["label"])
    return matcher.is_isomorphic()


def _graph(b: Bigraph, c: Canonical) -> nx.DiGraph[tuple[object, ...]]:
    """The bigraph as a labelled digraph whose isomorphisms are exactly the renamings
    of support that preserve everything else."""
    import networkx as nx

    g: nx.DiGraph[tuple[object, ...]] = nx.DiGraph()
    for i in range(b.regions):
        g.add_node(("region", i), label=("region", i))
    for name in b.outer:
        g.add_node(("outer", name), label=("outer", name))
    for e in b.edges:
        g.add_node(("edge", e), label=("edge", c.edge_color[e]))

    def link_vertex(link: str) -> tuple[str, str]:
        return ("edge", link) if link in b.edges else ("outer", link)

    def parent_vertex(p: Parent) -> tuple[str, object]:
        return ("region", p.index) if isinstance(p, Region) else ("node", p)

    for v in b.nodes:
        g.add_node(("node", v), label=("node", "" if is_anonymous(v) else v, b.control_name(v), c.subtree[v]))
    for v in b.nodes:
        g.add_edge(("node", v), parent_vertex(b.parent(v)))
        for i, link in enumerate(b.ports(v)):
            g.add_node(("port", v, i), label=("port", i))
            g.add_edge(("node", v), ("port", v, i))
            g.add_edge(("port", v, i), link_vertex(link))
    for j in range(b.sites):
        g.add_node(("site", j), label=("site", j))
        g.add_edge(("site", j), parent_vertex(b.site_parent(j)))
    for x, link in b.inner.items():
        g.add_node(("inner", x), label=("inner", x))
        g.add_edge(("inner", x), link_vertex(link))
    return g
