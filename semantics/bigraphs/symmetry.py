"""Symmetries of a reactive system that rename its names: permutations π of the outer
names of the initial agent B0 with π(B0) = B0 (an automorphism of B0 that moves names;
its nodes up to support, as bigraphs are equal), moving no name a rule or a property
reads.  Such a π commutes with every reaction — a rule that mentions none of the names
moved matches π(B) exactly where it matches B, and reacts to π of the result — so the
states π maps onto each other have the same futures up to π: one representative per
orbit is explored (checker's ``--symmetry``).  BigMC's dining philosophers are the
example: rotating the ring's names is a symmetry of order N.

    >>> from semantics.bigraphs.terms import parse_term
    >>> from semantics.bigraphs.signature import Signature
    >>> K = Signature.of(P=2)
    >>> ring = parse_term("P[a,b] | P[b,c] | P[c,a]", K)
    >>> sorted(tuple(sorted(g.items())) for g in name_symmetries(ring, frozenset()))  # the rotations
    [(('a', 'a'), ('b', 'b'), ('c', 'c')), (('a', 'b'), ('b', 'c'), ('c', 'a')), (('a', 'c'), ('b', 'a'), ('c', 'b'))]
    >>> rename_names(ring, {"a": "b", "b": "c", "c": "a"}) == ring
    True
    >>> name_symmetries(ring, frozenset({"a"}))  # a name a rule reads stays
    [{'a': 'a', 'b': 'b', 'c': 'c'}]
"""

from __future__ import annotations

import bisect
import functools
import itertools
import operator
from collections.abc import Callable, Iterator, Mapping, Sequence
from typing import TYPE_CHECKING

from semantics import budget
from semantics.bigraphs.bigraph import Bigraph, Port, Region, is_anonymous
from semantics.bigraphs.canonical import exact_key

if TYPE_CHECKING:
    import networkx as nx

MAX_AUTOMORPHISMS = 5000
"""Automorphisms of B0 looked at, at most: an agent with many interchangeable nodes has
factorially many, most of them moving no name.  The renamings found within the bound
are symmetries all the same (each is checked), so the reduction stays sound; it may
merge fewer states."""


SHARED_UP_TO = 4
"""A link with at most this many points is written, for the automorphism search, as
what its ports share (an edge between each two of its nodes, labelled by their ports);
one with more is a vertex of its own, joined to each point (k points would make k²
edges)."""


def name_symmetries(agent: Bigraph, fixed: frozenset[str]) -> list[dict[str, str]]:
    """The renamings of ``agent``'s outer names, none of ``fixed``, that map it onto
    itself: a group (closed under composition), the identity first."""
    from networkx.algorithms.isomorphism import DiGraphMatcher, categorical_edge_match, categorical_node_match

    graph = _link_sharing(agent, fixed)
    matcher = DiGraphMatcher(
        graph, graph, node_match=categorical_node_match("label", None), edge_match=categorical_edge_match("rel", None)
    )
    found: dict[tuple, dict[str, str]] = {}
    for k, mapping in enumerate(matcher.isomorphisms_iter()):
        budget.check()
        if k == MAX_AUTOMORPHISMS:
            break
        renaming = {y: _image(agent, mapping, y) for y in sorted(agent.outer)}
        found.setdefault(_key(renaming), renaming)
    group = _closure([g for g in found.values() if rename_names(agent, g) == agent])
    identity = {y: y for y in sorted(agent.outer)}
    return [identity, *(g for g in group if g != identity)]


def _link_sharing(agent: Bigraph, fixed: frozenset[str]) -> nx.DiGraph:
    """The graph whose automorphisms are B0's (each moves the names as it moves the
    ports they link): a vertex per node — its control, identity (D1: a named node is
    only itself), region if it is a root, and each port's kind of link (a closed
    edge, a name, or the fixed name itself) and which of its own ports share it — and
    an edge from u to w where w is u's child or they share a link, labelled with that
    and with the pairs of ports (u's, w's) linked together.  A link with no point or
    with many (``SHARED_UP_TO``) is a vertex, with an edge from each of its points
    labelled by the port.  As small as B0: VF2 pays for every vertex at every step."""
    import networkx as nx

    def kind(link: str) -> object:
        return "edge" if link in agent.edges else ("name", link) if link in fixed else "name"

    graph: nx.DiGraph = nx.DiGraph()
    Pair = tuple[tuple[str, str], tuple[str, str]]  # an edge's ends
    inside: set[Pair] = set()
    for v in agent.nodes:
        parent, links = agent.parent(v), agent.ports(v)
        graph.add_node(
            ("node", v),
            label=(
                agent.control_name(v),
                "" if is_anonymous(v) else v,
                parent.index if isinstance(parent, Region) else -1,
                tuple(map(kind, links)),
                tuple(links.index(link) for link in links),
            ),
        )
        if isinstance(parent, str):
            inside.add((("node", parent), ("node", v)))
    shared: dict[Pair, list[tuple[int, int]]] = {}
    for link in sorted(agent.outer | agent.edges):
        points = [p for p in agent.points(link) if isinstance(p, Port)]  # (B0 is ground)
        if points and len(points) <= SHARED_UP_TO:
            for p, q in itertools.permutations(points, 2):
                if p.node != q.node:
                    shared.setdefault((("node", p.node), ("node", q.node)), []).append((p.index, q.index))
            continue
        graph.add_node(("link", link), label=("link", kind(link)))
        for point in points:
            graph.add_edge(("node", point.node), ("link", link), rel=point.index)
    for u, w in sorted(inside | shared.keys()):  # (the search's order, the same in every process)
        graph.add_edge(u, w, rel=((u, w) in inside, tuple(sorted(shared.get((u, w), ())))))
    return graph


def _image(agent: Bigraph, mapping: Mapping[tuple[str, str], tuple[str, str]], y: str) -> str:
    """The name an automorphism of the link-sharing graph moves y to: its vertex's
    image, or the link of the same port of its first point's node's image."""
    if ("link", y) in mapping:
        return mapping[("link", y)][1]
    point = agent.points(y)[0]
    assert isinstance(point, Port), "B0 is ground: its points are ports"
    return agent.ports(mapping[("node", point.node)][1])[point.index]


def _key(renaming: Mapping[str, str]) -> tuple:
    return tuple(sorted(renaming.items()))


def _closure(generators: list[dict[str, str]]) -> list[dict[str, str]]:
    """The group the renamings generate (they are permutations of one set of names)."""
    group = {_key(g): g for g in generators}
    frontier = list(group.values())
    while frontier:
        budget.check()
        g = frontier.pop()
        for h in generators:
            composed = {y: h[g[y]] for y in g}
            if _key(composed) not in group:
                group[_key(composed)] = composed
                frontier.append(composed)
    return list(group.values())


def rename_names(b: Bigraph, renaming: Mapping[str, str]) -> Bigraph:
    """``b`` with its outer names renamed (a permutation of them; the others kept)."""

    def link(y: str) -> str:
        return renaming.get(y, y) if y in b.outer else y

    return Bigraph.trusted(
        b.signature,
        dict(b._control),
        dict(b._parent),
        {v: tuple(link(y) for y in links) for v, links in b._ports.items()},
        b._site_parent,
        b.regions,
        frozenset(link(y) for y in b.outer),
        b.edges,
        {x: link(y) for x, y in b.inner.items()},
    )


class NameRenamings:
    """The renamings π of a group but the identity, as the visited set of an
    exploration needs them: the key of ``rename_names(b, π)`` for each
    (:meth:`image_keys`; :meth:`images`, each π's as a function).  Where b has an exact
    key (:func:`~semantics.bigraphs.canonical.exact_key`), π's image of it is made from
    b's — π renames the ports in it, and each place's children are sorted again —
    without building the image.  The renamings rename the same few subtrees state
    after state: each subtree is looked up once per state, for all of them, and its
    images are remembered (``_Images``)."""

    LIMIT = 1 << 16
    """Subtrees remembered, at most (then forgotten, all at once)."""

    def __init__(self, renamings: Sequence[Mapping[str, str]]) -> None:
        self.renamings = [dict(g) for g in renamings]
        self._outer: frozenset[str] | None = None
        # each π on the outer names remembered for, and their images, sorted
        self._on_outer: list[dict[str, str]] = []
        self._image_outer: list[tuple[str, ...]] = []
        self._images = _Images(self._subtree, len(self.renamings))
        self._last: tuple[Bigraph, list[Bigraph | ImageKey]] | None = None

    def images(self) -> list[Callable[[Bigraph], Bigraph | ImageKey]]:
        """For each π, the function from b to the key of π(b) (explore's ``symmetry``):
        asked for one state in turn, they share its lookups."""
        return [functools.partial(self._image_key, k) for k in range(len(self.renamings))]

    def _image_key(self, k: int, b: Bigraph) -> Bigraph | ImageKey:
        return self.image_keys(b)[k]

    def image_keys(self, b: Bigraph) -> list[Bigraph | ImageKey]:
        """What stands for π(b) in a visited set, for each π: equal to the bigraphs π(b)
        is equal to, with their hash; π(b) itself where b has no exact key."""
        if self._last is not None and self._last[0] is b:
            return self._last[1]
        key = exact_key(b)
        if key is None:
            found: list[Bigraph | ImageKey] = [rename_names(b, g) for g in self.renamings]
        else:
            # what is remembered holds for one set of outer names (every state of an
            # exploration has the agent's): a link in the key is renamed if it is one of them
            if (b.outer is not self._outer and b.outer != self._outer) or len(self._images) > self.LIMIT:
                self._outer = b.outer
                self._on_outer = [{y: g.get(y, y) for y in b.outer} for g in self.renamings]
                self._image_outer = [tuple(sorted(on.values())) for on in self._on_outer]
                self._images = _Images(self._subtree, len(self.renamings))
            kind, regions, sites, places, _, inner = key
            looked = [list(map(self._images.__getitem__, children)) for children in places]
            children = self._images.children
            found = [
                ImageKey(
                    (
                        kind,
                        regions,
                        sites,
                        tuple([children(place, k) for place in looked]),
                        self._image_outer[k],
                        tuple(sorted((x, on.get(y, y)) for x, y in inner)) if inner else inner,
                    )
                )
                for k, on in enumerate(self._on_outer)
            ]
        self._last = (b, found)
        return found

    def _subtree(self, subtree: tuple) -> tuple[tuple, ...]:
        """Each π's image of an entry of a place in the key: a node's subtree, or a
        site (itself)."""
        if len(subtree) != 4:
            return (subtree,) * len(self.renamings)
        name, control, links, inside = subtree
        looked = list(map(self._images.__getitem__, inside))
        children = self._images.children
        return tuple(
            (name, control, tuple([on.get(y, y) for y in links]), children(looked, k))
            for k, on in enumerate(self._on_outer)
        )


class _Image:
    """An entry's image, and its rank among the images made: their order as tuples."""

    __slots__ = ("image", "rank")

    def __init__(self, image: tuple, rank: int) -> None:
        self.image, self.rank = image, rank


_RANK = operator.attrgetter("rank")
_IMAGE = operator.attrgetter("image")


class _Images(dict[tuple, tuple[_Image, ...]]):
    """Each renaming's image of each entry of a place in a key, made when first asked
    for (``image``), ranked: a place's images are put in order by their ranks, compared
    as numbers, rather than as the tuples they are."""

    GAP = 1 << 32
    """The ranks' spacing when they are made again: a new image takes the middle of
    its neighbours' ranks, until there is none left between them."""

    def __init__(self, image: Callable[[tuple], tuple[tuple, ...]], renamings: int) -> None:
        super().__init__()
        self.image = image
        self.orders: list[list[_Image]] = [[] for _ in range(renamings)]  # each one's images made, in order
        self.of = [operator.itemgetter(k) for k in range(renamings)]

    def children(self, looked: list[tuple[_Image, ...]], k: int) -> tuple:
        """A place's entries in the key, looked up, as renaming k renames them: in
        order again."""
        return tuple(map(_IMAGE, sorted(map(self.of[k], looked), key=_RANK)))

    def __missing__(self, entry: tuple) -> tuple[_Image, ...]:
        # (the images inside it are made, and ranked, first)
        found = self[entry] = tuple(
            self._ranked(order, image) for order, image in zip(self.orders, self.image(entry), strict=True)
        )
        return found

    def _ranked(self, order: list[_Image], image: tuple) -> _Image:
        k = bisect.bisect_left(order, image, key=_IMAGE)
        below = order[k - 1].rank if k else 0
        above = order[k].rank if k < len(order) else below + 2 * self.GAP
        made = _Image(image, (below + above) // 2)
        order.insert(k, made)
        if made.rank == below:  # no rank is left between them: all are ranked again
            for n, ranked in enumerate(order, start=1):
                ranked.rank = n * self.GAP
        return made


class ImageKey:
    """The exact key of a bigraph not built, standing for it in a visited set: equal to
    a bigraph exactly when their exact keys are (canonical.equal decides so for every
    bigraph with one), with the bigraph's hash (Bigraph.__hash__)."""

    __slots__ = ("key", "hash")

    def __init__(self, key: tuple) -> None:
        self.key = key
        self.hash = hash(key)

    def __hash__(self) -> int:
        return self.hash

    def __eq__(self, other: object) -> bool:
        if isinstance(other, ImageKey):
            return self.key == other.key
        if isinstance(other, Bigraph):
            return exact_key(other) == self.key
        return NotImplemented


def orbit(b: Bigraph, group: list[dict[str, str]]) -> Iterator[Bigraph]:
    """π(b) for every π of the group (the identity first: b itself)."""
    yield b
    for g in group[1:]:
        yield rename_names(b, g)
