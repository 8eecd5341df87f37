"""Concrete bigraphs (thesis Def 2.1).

``b = (V, E, ctrl, prnt, link) : ⟨m, X⟩ → ⟨n, Y⟩``: nodes V with controls from a
signature, closed edges E, sites ``0..m-1``, regions ``0..n-1``, an acyclic parent map
``prnt : m ⊎ V → V ⊎ n`` and a link map ``link : X ⊎ P → E ⊎ Y`` from inner names and
ports to closed edges and outer names.

A node has an identity and a control (D1).  Nodes written without an identity (BigMC's
abstract nodes) get an internal id starting with ``#``; such ids, like the names of
closed edges, are *support*: two bigraphs are equal when they differ only in them, and
sibling order never matters (see :mod:`semantics.bigraphs.canonical`).

    >>> K = Signature.of(Street=1, Smart=1)
    >>> b = Bigraph(K, controls={"street2": "Street", "sp": "Smart"},
    ...             parent={"street2": Region(0), "sp": "street2"},
    ...             ports={"street2": ["road"], "sp": ["e"]}, outer={"road", "e"})
    >>> b.parent("sp"), b.outer_face
    ('street2', ⟨1, {e, road}⟩)

Bigraphs are immutable.  Children and link points are indexed when first needed, so
that the queries of §2.2 cost O(1) per step (Thm 2.1).
"""

from __future__ import annotations

import itertools
import weakref
from collections import defaultdict
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from collections.abc import Set as AbstractSet
from typing import TYPE_CHECKING, NamedTuple, TypeVar

from semantics.bigraphs.signature import Control, Signature, is_name
from semantics.errors import BigraphError

if TYPE_CHECKING:  # for annotations only: canonical imports this module
    from semantics.bigraphs.canonical import Canonical
    from semantics.bigraphs.queries import Query, QueryUndefined
    from semantics.bigraphs.reactions import Carried, RuleReactions

_T = TypeVar("_T")


class Region(NamedTuple):
    """A root of the place graph (Milner's region), by index."""

    # The field shadows tuple.index (the thesis's name for it, used everywhere); a
    # region is never searched as a tuple.
    index: int  # type: ignore[assignment]

    def __repr__(self) -> str:
        return f"Region({self.index})"


class Site(NamedTuple):
    """A hole of the place graph (Milner's site), by index."""

    index: int  # type: ignore[assignment]  # shadows tuple.index, as Region's does

    def __repr__(self) -> str:
        return f"Site({self.index})"


class Port(NamedTuple):
    """Port ``index`` of ``node``: ``(v, i)`` with ``i < ar(ctrl(v))``."""

    node: str
    index: int  # type: ignore[assignment]  # shadows tuple.index, as Region's does


class InnerName(NamedTuple):
    """An inner name, as a point of the link graph."""

    name: str


Parent = str | Region
"""What a node or site sits in: a node id or a region."""

Place = str | Site
"""What sits in a parent: a node id or a site."""

Point = Port | InnerName


class Interface(NamedTuple):
    """A face ``⟨width, names⟩``: number of sites (or regions) and set of names."""

    width: int
    names: frozenset[str]

    def __str__(self) -> str:
        names = f"{{{', '.join(sorted(self.names))}}}" if self.names else "∅"
        return f"⟨{self.width}, {names}⟩"

    def __repr__(self) -> str:
        return self.__str__()


ANONYMOUS = "#"
"""Prefix of the internal ids of anonymous nodes; never valid in a term."""


_INDEXES = ("_children", "_node_children", "_points", "_by_control", "_linked")
_BUILT = ("_control", "_parent", "_ports")
"""The components a bigraph known by its key alone builds when first read (Bigraph.keyed)."""
_CACHES = (
    "_canonical",
    "_key",
    "_hash",
    "_text",
    "_reactions",
    "_observed",
    "_fresh",
    "_made_from",
    "_subtrees",
    "_matched_from",
    "_pending",
)
_TRANSIENT = (
    "_hash",
    "_text",
    "_reactions",
    "_observed",
    "_made_from",
    "_matched_from",
    "_pending",
    "__weakref__",
)
"""What a pickled bigraph leaves behind: what holds this process's objects or hash seed.
(Its key's subtrees go with it — mostly the key's own tuples, pickled once — so that
a worker process makes the keys of its reactions' results from them.)"""
HASH_SEED = hash("hash seed")
"""Stands for this process's hash seed: a hash from a process whose seed is another (a
Ray worker; a forked one shares it) is not this process's hash, and is not kept."""


def is_anonymous(node: str) -> bool:
    """Whether a node id is internal support rather than an identity the user gave."""
    return node.startswith(ANONYMOUS)


def first_fresh(taken: Iterable[str]) -> int:
    """The least k with no anonymous id ``#j``, j ≥ k, in ``taken``: ``#k``, ``#k+1``, …
    are fresh."""
    # str methods, not a regular expression: a reaction that creates a node scans every id
    numbered = (int(v[1:]) for v in taken if v[:1] == ANONYMOUS and v[1:].isdecimal())  # ≡ #(\d+)\Z
    return 1 + max(numbered, default=-1)


_set = object.__setattr__

_PORTS: dict[str, tuple[Port, ...]] = {}
"""Each node id's ports, made once: every state of an exploration has the same nodes'
ports, and indexes them (a port is a value: the same one serves every bigraph)."""
_PORTS_KEPT = 1 << 16
_LINKED: dict[frozenset[str], frozenset[str]] = {}
"""The sets of links in use met, each kept once: most states of an exploration link
the same names (a set held by each would cost a kilobyte a state)."""
_LINKED_KEPT = 1 << 12


class Bigraph:
    """An immutable concrete bigraph with its interface ``⟨m, X⟩ → ⟨n, Y⟩``."""

    __slots__ = (
        "signature",
        "_control",
        "_parent",
        "_site_parent",
        "_ports",
        "_inner",
        "outer",
        "edges",
        "regions",
        *_INDEXES,
        *_CACHES,
        "__weakref__",
    )

    # The slots, as _setup fills them (past __setattr__).
    signature: Signature
    _control: dict[str, str]
    _parent: dict[str, Parent]
    _site_parent: tuple[Parent, ...]
    _ports: dict[str, tuple[str, ...]]
    _inner: dict[str, str]
    outer: frozenset[str]
    edges: frozenset[str]
    regions: int
    _children: dict[Parent, tuple[Place, ...]]
    _node_children: dict[Parent, tuple[str, ...]]
    _points: dict[str, tuple[Point, ...]]
    _by_control: dict[str, tuple[str, ...]]
    _linked: frozenset[str]
    # Caches, None until computed (see _cache).
    _canonical: Canonical | None
    _key: tuple[object, ...] | None
    _hash: int | None
    _text: str | None
    _reactions: dict[int, RuleReactions] | None
    """Each rule's reactions in this bigraph, found once (semantics.bigraphs.reactions)."""
    _observed: dict[tuple[Query, str], Bigraph | QueryUndefined] | None
    """Each query's observation at each host, found once (semantics.bigraphs.queries)."""
    _fresh: int | None
    """The first number of the anonymous ids that are no node's (fresh_ids)."""
    _made_from: tuple[weakref.ref[Bigraph], AbstractSet[str], AbstractSet[str]] | None
    """The bigraph this one was made from (weakly: a chain of results never keyed keeps
    none of its predecessors alive), with the nodes changed and taken out — a
    reaction's result, whose key semantics.bigraphs.canonical makes from that one's."""
    _subtrees: dict[str, tuple[object, ...]] | None
    """Each node's subtree in the exact key (the key's own tuples): the keys of the
    bigraphs made from this one are made from them."""
    _matched_from: Carried | None
    """The occurrences found in the bigraph this one was made from, and what the
    reaction changed: semantics.bigraphs.reactions matches only where it did."""
    _pending: Callable[[Bigraph], None] | None
    """A result whose key is known before it is built (semantics.bigraphs.reactions):
    what builds its tables (via _fill) when they are first read."""

    def __init__(
        self,
        signature: Signature,
        *,
        controls: Mapping[str, str],
        parent: Mapping[str, Parent],
        ports: Mapping[str, Sequence[str]] | None = None,
        site_parents: Sequence[Parent] = (),
        regions: int = 1,
        outer: Iterable[str] = (),
        edges: Iterable[str] = (),
        inner: Mapping[str, str] | None = None,
    ) -> None:
        ports = ports or {}
        port_table = {v: tuple(ports.get(v, ())) for v in controls}
        _validate(
            signature,
            controls,
            parent,
            port_table,
            site_parents,
            regions,
            frozenset(outer),
            frozenset(edges),
            dict(inner or {}),
            set(ports) - set(controls),
        )
        self._setup(
            signature,
            dict(controls),
            dict(parent),
            port_table,
            tuple(site_parents),
            regions,
            frozenset(outer),
            frozenset(edges),
            dict(inner or {}),
        )

    @classmethod
    def trusted(
        cls,
        signature: Signature,
        controls: dict[str, str],
        parent: dict[str, Parent],
        ports: dict[str, tuple[str, ...]],
        site_parents: tuple[Parent, ...],
        regions: int,
        outer: frozenset[str],
        edges: frozenset[str],
        inner: dict[str, str],
    ) -> Bigraph:
        """Build without validation, for operations whose result is well formed by
        construction (composition, tensor, rewriting); the tests check that claim."""
        b = cls.__new__(cls)
        b._setup(signature, controls, parent, ports, site_parents, regions, outer, edges, inner)
        return b

    def _setup(
        self,
        signature: Signature,
        controls: dict[str, str],
        parent: dict[str, Parent],
        ports: dict[str, tuple[str, ...]],
        site_parents: tuple[Parent, ...],
        regions: int,
        outer: frozenset[str],
        edges: frozenset[str],
        inner: dict[str, str],
    ) -> None:
        # Lean support: an edge with no point is invisible, so it is not kept.
        if edges:
            linked = {link for links in ports.values() for link in links} | set(inner.values())
            edges = frozenset(e for e in edges if e in linked)
        else:  # (most models' bigraphs have none: nothing to look for)
            edges = frozenset()
        # (set past __setattr__, which refuses every change once the bigraph exists)
        _set(self, "signature", signature)
        _set(self, "_control", controls)
        _set(self, "_parent", parent)
        _set(self, "_site_parent", site_parents)
        _set(self, "_ports", ports)
        _set(self, "_inner", inner)
        _set(self, "outer", outer)
        _set(self, "edges", edges)
        _set(self, "regions", regions)
        # the indexes are built when first read (__getattr__): a bigraph that is only
        # compared with others — most of an exploration's, found again — never needs them
        for cache in _CACHES:
            _set(self, cache, None)

    def _index_points(self) -> None:
        """Each link's points (ports and inner names), from the ports and inner names."""
        points: defaultdict[str, list[Point]] = defaultdict(list)
        of_link = points.__getitem__
        for v, links in self._ports.items():
            if not links:
                continue
            made = _PORTS.get(v)
            if made is None or len(made) < len(links):
                if len(_PORTS) > _PORTS_KEPT:
                    _PORTS.clear()
                made = _PORTS[v] = tuple(Port(v, i) for i in range(len(links)))
            # each port to its link's list, in one pass that Python does not interpret
            # (append gives None: any() goes through them all)
            any(map(list.append, map(of_link, links), made))
        for x, link in self._inner.items():
            points[link].append(InnerName(x))
        _set(self, "_points", {link: tuple(ps) for link, ps in points.items()})

    def _index_linked(self) -> None:
        """The links some point is linked to, from the ports and inner names: every state
        of an exploration is asked (D2's names in use), and a reactive system's need no
        points index otherwise."""
        found = frozenset(itertools.chain(itertools.chain.from_iterable(self._ports.values()), self._inner.values()))
        if len(_LINKED) > _LINKED_KEPT:
            _LINKED.clear()
        _set(self, "_linked", _LINKED.setdefault(found, found))

    def _index_children(self) -> None:
        """Each place's children, from the parent map."""
        node_children: dict[Parent, list[str]] = {}
        for v, p in self._parent.items():
            node_children.setdefault(p, []).append(v)
        site_children: dict[Parent, list[Site]] = {}
        for j, p in enumerate(self._site_parent):
            site_children.setdefault(p, []).append(Site(j))
        # Children in a fixed order (node ids sorted, then sites), so that everything that
        # walks a bigraph — matching, printing — does so the same way every time.
        node_table = {p: tuple(sorted(vs)) for p, vs in node_children.items()}
        _set(self, "_node_children", node_table)
        _set(
            self,
            "_children",
            {
                p: node_table.get(p, ()) + tuple(site_children.get(p, ()))
                for p in node_children.keys() | site_children.keys()
            }
            if site_children
            else node_table,  # without sites, a place's children are its nodes (a table never changes)
        )

    def _index_controls(self) -> None:
        """The nodes of each control, from the control map."""
        by_control: dict[str, list[str]] = {}
        for v, c in self._control.items():
            by_control.setdefault(c, []).append(v)
        _set(self, "_by_control", {c: tuple(sorted(vs)) for c, vs in by_control.items()})

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError(f"a bigraph is immutable: {name} cannot be set (build a new one)")

    def __delattr__(self, name: str) -> None:
        raise AttributeError(f"a bigraph is immutable: {name} cannot be deleted")

    def __getstate__(self) -> tuple[object, ...]:
        # the components and the key, not the indexes: a worker process's states
        # (checker's --workers) arrive ready to compare, and are indexed only where
        # something reads them.  What it carries from its parent for its own matching
        # (reactions) stays here: the process that made it may expand it
        # (reactions.forget_parent drops it where that process will not)
        return (*(getattr(self, name) for name in _PICKLED), self.__hash__(), HASH_SEED)

    def __setstate__(self, state: tuple[object, ...]) -> None:
        *kept, hashed, seed = state
        for name, value in zip(_PICKLED, kept, strict=True):
            _set(self, name, value)
        _set(self, "_hash", hashed if seed == HASH_SEED else None)
        for cache in _TRANSIENT[1:-1]:  # not the hash, set above, nor the weak reference
            _set(self, cache, None)

    @classmethod
    def keyed(
        cls,
        signature: Signature,
        regions: int,
        outer: frozenset[str],
        key: tuple,
        build: Callable[[Bigraph], None],
        hashed: int | None = None,
    ) -> Bigraph:
        """A ground bigraph without closed edges known by its exact key alone, whose
        components ``build`` gives it (through :meth:`_fill`) when first read: most of
        an exploration's results are found again, and are only compared.  ``hashed``:
        its hash, if known (this process's)."""
        b = cls.__new__(cls)
        for name, value in (("signature", signature), ("_site_parent", ()), ("_inner", {}), ("outer", outer)):
            _set(b, name, value)
        _set(b, "edges", frozenset())
        _set(b, "regions", regions)
        for cache in _CACHES:
            _set(b, cache, None)
        _set(b, "_key", key)
        _set(b, "_hash", hashed)
        _set(b, "_pending", build)
        return b

    @property
    def unbuilt(self) -> bool:
        """Whether the bigraph is known by its key alone (:meth:`keyed`), its components
        not built yet."""
        return self._pending is not None

    def _fill(self, built: Bigraph) -> None:
        """The components of a bigraph known by its key (:meth:`keyed`), from ``built``
        — the same bigraph, spelled the same — with what its key was made from (the
        subtrees, for its own results' keys), its first fresh id, and what it carries
        from its parent's expansion (a step taken again to build it: its own
        occurrences are then found from its parent's, as where it was made)."""
        for name in _BUILT:
            _set(self, name, getattr(built, name))
        _set(self, "_subtrees", built._subtrees)
        _set(self, "_fresh", built._fresh)
        _set(self, "_matched_from", built._matched_from)

    def __getattr__(self, name: str) -> object:
        # only for a slot never set: the components of a bigraph known by its key alone,
        # and the indexes, built when first read (and unpickled without them)
        if name in _BUILT:
            build = self._pending
            if build is None:
                raise AttributeError(name)
            _set(self, "_pending", None)
            build(self)
            return getattr(self, name)
        build = _INDEXED.get(name)
        if build is None:
            raise AttributeError(name)
        build(self)
        return getattr(self, name)

    def _cache(self, name: str, value: _T) -> _T:
        """Remember a value computed from the bigraph (its canonical form, key, hash,
        text, reactions, observations)."""
        _set(self, name, value)
        return value

    # -- the five components and the interface --------------------------------------

    @property
    def nodes(self) -> Iterable[str]:
        """V, the node ids."""
        return self._control.keys()

    def __contains__(self, node: object) -> bool:
        return node in self._control

    def fresh_ids(self) -> Iterator[str]:
        """Anonymous ids that are no node's, in increasing order (every reaction that
        creates a node asks; the first is looked for once)."""
        start = self._fresh
        if start is None:
            start = self._cache("_fresh", first_fresh(self._control))
        return (f"{ANONYMOUS}{k}" for k in itertools.count(start))

    def __len__(self) -> int:
        return len(self._control)

    def control(self, node: str) -> Control:
        """ctrl(v)."""
        return self.signature[self._control[node]]

    def control_name(self, node: str) -> str:
        return self._control[node]

    def parent(self, node: str) -> Parent:
        """prnt(v) for a node."""
        return self._parent[node]

    def site_parent(self, site: int) -> Parent:
        """prnt(j) for site j."""
        return self._site_parent[site]

    @property
    def sites(self) -> int:
        """m, the number of sites."""
        return len(self._site_parent)

    def ports(self, node: str) -> tuple[str, ...]:
        """The link of each port of ``node``, in port order."""
        return self._ports[node]

    def link(self, node: str, port: int) -> str:
        """link((v, i))."""
        return self._ports[node][port]

    @property
    def inner(self) -> Mapping[str, str]:
        """The link of each inner name."""
        return self._inner

    @property
    def inner_face(self) -> Interface:
        return Interface(self.sites, frozenset(self._inner))

    @property
    def outer_face(self) -> Interface:
        return Interface(self.regions, self.outer)

    # -- indexes ---------------------------------------------------------------------

    def children(self, parent: Parent) -> tuple[Place, ...]:
        """Nodes and sites whose parent is ``parent`` (a node id or a region)."""
        return self._children.get(parent, ())

    def node_children(self, parent: Parent) -> tuple[str, ...]:
        return self._node_children.get(parent, ())

    def node_children_table(self) -> Mapping[Parent, Sequence[str]]:
        """Each place's node children, in no particular order: the index's if it is
        built, else grouped from the parent map, without building the indexes."""
        try:
            return _NODE_CHILDREN.__get__(self, Bigraph)  # the slot itself: unset is not built
        except AttributeError:
            grouped: dict[Parent, list[str]] = {}
            for v, p in self._parent.items():
                grouped.setdefault(p, []).append(v)
            return grouped

    def linked(self) -> AbstractSet[str]:
        """The links some point is linked to."""
        return self._linked

    def points(self, link: str) -> tuple[Point, ...]:
        """The ports and inner names linked to ``link`` (an edge or an outer name)."""
        return self._points.get(link, ())

    def links_of(self, node: str) -> frozenset[str]:
        """Lks(v): the links of the ports of ``node`` (Def 3.14)."""
        return frozenset(self._ports[node])

    def with_nodes(self, added: Mapping[str, tuple[str, Parent]]) -> Bigraph:
        """This bigraph with more nodes, each ``name: (control, parent)``, of controls
        without ports (a family of initial bigraphs adds them: specs' ``family``).

            >>> K = Signature.of(Bag=0, Token=0)
            >>> b = Bigraph(K, controls={"bag0": "Bag"}, parent={"bag0": Region(0)})
            >>> b.with_nodes({"t0": ("Token", "bag0")}).node_children("bag0")
            ('t0',)
        """
        return Bigraph(
            self.signature,
            controls={**self._control, **{v: control for v, (control, _) in added.items()}},
            parent={**self._parent, **{v: place for v, (_, place) in added.items()}},
            ports=self._ports,
            site_parents=self._site_parent,
            regions=self.regions,
            outer=self.outer,
            edges=self.edges,
            inner=self._inner,
        )

    def nodes_of_control(self, control: str) -> tuple[str, ...]:
        return self._by_control.get(control, ())

    def ancestors(self, place: Parent) -> Iterable[Parent]:
        """The parents of ``place`` up to its region, nearest first."""
        while isinstance(place, str):
            place = self._parent[place]
            yield place

    def descendants(self, parent: Parent) -> list[Place]:
        """Everything below ``parent`` (nodes and sites), parents before children."""
        found: list[Place] = []
        stack = list(reversed(self.children(parent)))
        while stack:
            place = stack.pop()
            found.append(place)
            if isinstance(place, str):
                stack.extend(reversed(self.children(place)))
        return found

    def is_ground(self) -> bool:
        """No sites and no inner names: ``⟨0, ∅⟩ → ⟨n, Y⟩``."""
        return not self._site_parent and not self._inner

    @property
    def anonymous(self) -> bool:
        """Whether some node has no identity of its own (BigMC-style nodes)."""
        return any(is_anonymous(v) for v in self._control)

    # -- value semantics -------------------------------------------------------------

    def fingerprint(self) -> str:
        """A hex digest, the same in every process, equal for equal bigraphs."""
        found = self._canonical
        if found is None:
            found = _canonical.canonical(self)
        return found.fingerprint

    def __hash__(self) -> int:
        found = self._hash
        if found is None:
            key = _canonical.exact_key(self)
            found = self._cache("_hash", hash(key) if key is not None else _canonical.canonical(self).hash)
        return found

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Bigraph):
            return NotImplemented
        return _canonical.equal(self, other)

    def _repr_svg_(self) -> str | None:
        """Jupyter's picture of the bigraph (semantics.bigraphs.display: None until a renderer is registered)."""
        from semantics.bigraphs.display import svg_of

        return svg_of(self)

    def __str__(self) -> str:
        # Printed once: labels, traces and the trace checker all print the same values.
        text = self._text
        if text is None:
            from semantics.bigraphs.terms import format_term

            text = self._cache("_text", format_term(self))
        return text

    def __repr__(self) -> str:
        return f"Bigraph({str(self)!r})"


_NODE_CHILDREN = Bigraph.__dict__["_node_children"]
_PICKLED = tuple(name for name in Bigraph.__slots__ if name not in (*_INDEXES, *_TRANSIENT))
"""What a pickled bigraph keeps: its components, its key and canonical form (their
digests are the same in every process), and its hash with the seed it was made under."""
_INDEXED = {
    "_points": Bigraph._index_points,
    "_children": Bigraph._index_children,
    "_node_children": Bigraph._index_children,
    "_by_control": Bigraph._index_controls,
    "_linked": Bigraph._index_linked,
}
"""What builds each of the indexes (_INDEXES), when it is first read: each on its own,
for a bigraph that reads some only (a reactive system's states never read
``_by_control``)."""


def _validate(
    signature: Signature,
    controls: Mapping[str, str],
    parent: Mapping[str, Parent],
    ports: Mapping[str, tuple[str, ...]],
    site_parents: Sequence[Parent],
    regions: int,
    outer: frozenset[str],
    edges: frozenset[str],
    inner: Mapping[str, str],
    stray_ports: set[str],
) -> None:
    if regions < 0:
        raise BigraphError(f"a bigraph cannot have {regions} regions")
    if stray_ports:
        raise BigraphError(f"ports given for unknown nodes: {', '.join(sorted(stray_ports))}")
    for v, c in controls.items():
        if not (is_name(v) or is_anonymous(v)):
            raise BigraphError(f"node id {v!r} is not a valid name")
        if c not in signature:
            raise BigraphError(f"node {v} has control {c}, which the signature does not declare")
    for name in outer | set(inner):
        if not is_name(name):
            raise BigraphError(f"link name {name!r} is not a valid name")
    if outer & edges:
        raise BigraphError(f"names used both as outer names and as closed edges: {', '.join(sorted(outer & edges))}")
    links = outer | edges
    for v, links_of_v in ports.items():
        arity = signature[controls[v]].arity
        if len(links_of_v) != arity:
            raise BigraphError(f"node {v} has control {controls[v]} of arity {arity} but {len(links_of_v)} links")
        for i, link in enumerate(links_of_v):
            if link not in links:
                raise BigraphError(
                    f"port {i} of node {v} is linked to {link}, which is neither an edge nor an outer name"
                )
    for x, link in inner.items():
        if link not in links:
            raise BigraphError(f"inner name {x} is linked to {link}, which is neither an edge nor an outer name")
    missing = set(controls) - set(parent)
    if missing:
        raise BigraphError(f"nodes without a parent: {', '.join(sorted(missing))}")
    extra = set(parent) - set(controls)
    if extra:
        raise BigraphError(f"parents given for unknown nodes: {', '.join(sorted(extra))}")

    def check_parent(what: str, p: Parent) -> None:
        if isinstance(p, Region):
            if not 0 <= p.index < regions:
                raise BigraphError(f"{what} is in region {p.index}, but there are {regions} regions")
        elif p not in controls:
            raise BigraphError(f"{what} has parent {p}, which is not a node")

    for v, p in parent.items():
        check_parent(f"node {v}", p)
    for j, p in enumerate(site_parents):
        check_parent(f"site {j}", p)
    # prnt must be acyclic: every chain of parents ends in a region.
    settled: set[str] = set()
    for v in controls:
        chain: list[str] = []
        on_chain: set[str] = set()
        p = v  # a Parent, as in the loops above
        while isinstance(p, str) and p not in settled:
            if p in on_chain:
                cycle = chain[chain.index(p) :] + [p]
                raise BigraphError("the parent map has a cycle: " + " → ".join(cycle))
            chain.append(p)
            on_chain.add(p)
            p = parent[p]
        settled.update(chain)


# Equality and hashing are canonical's, which needs this module first: imported last (it
# is light: networkx, for the rare tie its hashes leave, is imported where it is used).
from semantics.bigraphs import canonical as _canonical  # noqa: E402
