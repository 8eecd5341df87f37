"""Queries: local observations of a bigraph around a host (thesis §2.2, §4.6).

    query ::= node | CHILDREN(node) | LINKED_TO(node) | HOSTED_AT(query)
    node  ::= HOST | PARENT(node)

``[[q]]^B_h`` is a bigraph with exactly the interface of the definitions, built from the
host outward, so its cost depends on the query and on what it observes, not on the size
of B (Thm 2.1, Cor 2.1: the children and the points of each link are indexed):

* ``[[HOST]]``, ``[[PARENT(n)]]``: one node in one region, with one site inside it, and
  an outer name per link of the node (an edge e of B becomes the outer name ``y_e``);
* ``[[CHILDREN(n)]]``: every child of n's node, in one region, a site inside each;
* ``[[LINKED_TO(n)]]``: every other node sharing a link with n's node, each in its own
  region with a site inside;
* ``HOSTED_AT(q)``: the bigActors hosted at the nodes of ``[[q]]`` (§4.6).

D3: ``PARENT(n)`` is undefined when the parent of n's node is a region, and so is any
query built on it; :class:`QueryUndefined` says why.

    >>> from semantics.bigraphs.terms import parse_term
    >>> B = parse_term("street1:Street[road].(sp:Smart[e] | b:Building)")
    >>> print(interpret(parse_query("CHILDREN(PARENT(HOST))"), B, "sp"))
    b:Building.$0 | sp:Smart[e].$1
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cache
from importlib import resources

from lark import Lark, Transformer

from semantics.bigraphs.algebra import fresh_names
from semantics.bigraphs.bigraph import Bigraph, Parent, Port, Region
from semantics.bigraphs.matching import Occurrence
from semantics.bigraphs.signature import is_name
from semantics.bigraphs.syntax import run_parser
from semantics.errors import remembered


class _Written:
    """A query printed once: every ⟨obs⟩ step prints its query, in its label and its event."""

    def __str__(self) -> str:
        found = self.__dict__.get("_text")
        if found is None:  # (a frozen dataclass: set past its __setattr__)
            found = self.__dict__["_text"] = self._write()
        return found

    def _write(self) -> str:
        raise NotImplementedError


@dataclass(frozen=True)
class Host:
    def __str__(self) -> str:
        return "HOST"


@dataclass(frozen=True)
class ParentOf(_Written):
    node: NodeQuery

    def _write(self) -> str:
        return f"PARENT({self.node})"


@dataclass(frozen=True)
class ChildrenOf(_Written):
    node: NodeQuery

    def _write(self) -> str:
        return f"CHILDREN({self.node})"


@dataclass(frozen=True)
class LinkedTo(_Written):
    node: NodeQuery

    def _write(self) -> str:
        return f"LINKED_TO({self.node})"


@dataclass(frozen=True)
class HostedAt(_Written):
    query: Query

    def _write(self) -> str:
        return f"HOSTED_AT({self.query})"


NodeQuery = Host | ParentOf
Query = Host | ParentOf | ChildrenOf | LinkedTo | HostedAt

Observation = Bigraph | tuple[str, ...]
"""What a query gives: a bigraph, or (``HOSTED_AT``) the names of bigActors."""


class QueryUndefined(Exception):
    """``[[q]]^B_h`` is undefined (D3); the message says which part and why."""


def size(query: Query) -> int:
    """|q|, the number of terminal symbols of the query (Thm 2.1)."""
    if isinstance(query, Host):
        return 1
    inner = query.query if isinstance(query, HostedAt) else query.node
    return 1 + size(inner)


@cache
def _parser() -> Lark:
    grammar = resources.files("semantics.bigraphs.grammar").joinpath("query.lark").read_text(encoding="utf-8")
    return Lark(grammar, parser="lalr")


class _ToQuery(Transformer):
    def host(self, _):
        return Host()

    def parent(self, children):
        return ParentOf(children[0])

    def children(self, children):
        return ChildrenOf(children[0])

    def linked_to(self, children):
        return LinkedTo(children[0])

    def hosted_at(self, children):
        return HostedAt(children[0])


def parse_query(text: str, source: str = "<query>") -> Query:
    """Read a query; a syntax error is a :class:`SourceError` with its column."""
    return _ToQuery().transform(run_parser(_parser(), text, None, source))


# ---- interpretation ----------------------------------------------------------------


def observed_node(query: NodeQuery, B: Bigraph, host: str) -> str:
    """The node that a ``node`` query denotes."""
    if isinstance(query, Host):
        if host not in B:
            raise QueryUndefined(f"HOST is undefined: the host {host} is not a node of the bigraph")
        return host
    below = observed_node(query.node, B, host)
    parent = B.parent(below)
    if isinstance(parent, Region):
        raise QueryUndefined(
            f"{query} is undefined: the parent of {below} ({query.node}) is region {parent.index} (D3)"
        )
    return parent


def observed_regions(query: Query, B: Bigraph, host: str) -> list[tuple[Parent, list[str]]]:
    """The nodes of ``[[q]]`` region by region, each region with the place of B it sits
    in (HOSTED_AT: those of its query)."""
    if isinstance(query, HostedAt):
        return observed_regions(query.query, B, host)
    if isinstance(query, (Host, ParentOf)):
        v = observed_node(query, B, host)
        return [(B.parent(v), [v])]
    n = observed_node(query.node, B, host)
    if isinstance(query, ChildrenOf):
        return [(n, list(B.node_children(n)))]
    linked = sorted({p.node for link in B.ports(n) for p in B.points(link) if isinstance(p, Port) and p.node != n})
    return [(B.parent(v), [v]) for v in linked]


Part = tuple[str, object]
"""A part of a configuration that a query can read and a step change: ``("node", v)``,
v's control, place and ports; ``("content", p)``, which nodes sit in the place p;
``("link", l)``, which points the link l joins; ``("hosted", v)``, which bigActors v
hosts; ``("host", a)``, where a is hosted."""


def read_parts(query: Query, B: Bigraph, host: str) -> frozenset[Part]:
    """The parts of B (and of the hosting, for ``HOSTED_AT``) that ``[[query]]^B_host``
    depends on: every node it goes through or observes, the content of each place whose
    children it observes, the links whose points it observes — Def 3.7's nodes of
    ``[[q]]`` and what it takes to find them (docs/ERRATA.md E14).  An undefined query
    (D3) reads what it went through before it failed."""
    read: set[Part] = set()

    def through(q: NodeQuery) -> str | None:
        if isinstance(q, Host):
            read.add(("node", host))
            return host if host in B else None
        below = through(q.node)
        if below is None:
            return None
        parent = B.parent(below)
        if isinstance(parent, Region):
            return None
        read.add(("node", parent))
        return parent

    if isinstance(query, HostedAt):
        try:
            observed = {v for _, nodes in observed_regions(query.query, B, host) for v in nodes}
        except QueryUndefined:
            observed = set()
        return read_parts(query.query, B, host) | {("hosted", v) for v in observed}
    if isinstance(query, (Host, ParentOf)):
        through(query)
        return frozenset(read)
    n = through(query.node)
    if n is not None and isinstance(query, ChildrenOf):
        read.add(("content", n))
        read.update(("node", v) for v in B.node_children(n))
    elif n is not None:
        read.update(("link", link) for link in B.ports(n))
        read.update(("node", p.node) for link in B.ports(n) for p in B.points(link) if isinstance(p, Port))
    return frozenset(read)


def bigraph_changes(B: Bigraph, B1: Bigraph) -> frozenset[Part]:
    """The parts that differ between B and B1: each node whose control, place or ports
    differ (created and deleted ones too), with the places it leaves and enters and the
    links it leaves and joins.  The frame of a query: ``[[q]]^B_h = [[q]]^B1_h`` when
    none of ``read_parts(q, B, h)`` is among them (tests/test_queries.py)."""
    changed: set[Part] = set()
    if B is B1:
        return frozenset()
    for v in {*B.nodes, *B1.nodes}:
        was = (B.control_name(v), B.parent(v), B.ports(v)) if v in B else None
        now = (B1.control_name(v), B1.parent(v), B1.ports(v)) if v in B1 else None
        if was != now:
            changed.add(("node", v))
            for state in (was, now):
                if state is not None:
                    changed.add(("content", state[1]))
                    changed.update(("link", link) for link in state[2])
    return frozenset(changed)


def interpret(
    query: Query,
    B: Bigraph,
    host: str,
    hosted: Mapping[str, Sequence[str]] | None = None,
) -> Observation:
    """``[[query]]^B_host``.  ``hosted`` maps nodes to the bigActors they host (needed by
    ``HOSTED_AT`` only).  Raises :class:`QueryUndefined` (D3)."""
    if isinstance(query, HostedAt):
        hosted = hosted or {}
        regions = observed_regions(query, B, host)
        return tuple(sorted(a for _, nodes in regions for v in nodes for a in hosted.get(v, ())))
    return observed(query, B, host)


def observed(query: Query, B: Bigraph, host: str) -> Bigraph:
    """``[[query]]^B_host`` for a query that observes places (not ``HOSTED_AT``): it
    depends on B and the host alone, so it is found once per bigraph (B is immutable)
    and the same observed bigraph is given again, with what is kept with it (its text).
    Raises :class:`QueryUndefined` (D3)."""
    memo = B._observed
    if memo is None:
        memo = B._cache("_observed", {})
    found = memo.get((query, host))
    if found is None:
        try:
            found = observation(B, [nodes for _, nodes in observed_regions(query, B, host)])[0]
        except QueryUndefined as e:
            found = remembered(e)
        memo[query, host] = found
    if isinstance(found, QueryUndefined):
        raise remembered(found)
    return found


def observation(B: Bigraph, regions: list[list[str]]) -> tuple[Bigraph, dict[str, str]]:
    """The bigraph made of ``regions`` of nodes of B, with a site inside each node and
    an outer name for each of their links: ``⟨#nodes, ∅⟩ → ⟨#regions, Y⟩``; and the
    outer name given to each link of B."""
    nodes = [v for region in regions for v in region]
    links = sorted({l for v in nodes for l in B.ports(v)})
    names = _outer_names(B, links)
    observed = Bigraph.trusted(
        B.signature,
        {v: B.control_name(v) for v in nodes},
        {v: Region(i) for i, region in enumerate(regions) for v in region},
        {v: tuple(names[l] for l in B.ports(v)) for v in nodes},
        tuple(nodes),
        len(regions),
        frozenset(names.values()),
        frozenset(),
        {},
    )
    return observed, names


def _outer_names(B: Bigraph, links: list[str]) -> dict[str, str]:
    """Outer names keep theirs; an edge e becomes ``y_e`` (or a fresh ``y…``)."""
    names = {l: l for l in links if l in B.outer}
    fresh = fresh_names("y", set(B.outer))
    taken = set(B.outer)
    for l in links:
        if l in names:
            continue
        stem = l[1:].split("#", 1)[0] if l.startswith("/") else l
        wanted = f"y_{stem}"
        name = wanted if is_name(wanted) and wanted not in taken else next(fresh)
        taken.add(name)
        names[l] = name
    return names


def locate(query: Query, B: Bigraph, host: str) -> Occurrence | None:
    """Where ``[[q]]`` sits in a ground B, as the matcher would say it (Def 2.7:
    ``B = C ∘ [[q]] ∘ d``, with the identity on the parameters' names).  None when the
    observed nodes nest in one another (``LINKED_TO`` may observe a node and its
    child): then no such decomposition exists.  The tests' check that an observation
    is the middle of a decomposition of B (tests/test_queries.py)."""
    regions = observed_regions(query, B, host)
    nodes = [v for _, region in regions for v in region]
    chosen = set(nodes)
    if any(a in chosen for v in nodes for a in B.ancestors(v)):
        return None
    _, names = observation(B, [region for _, region in regions])
    return Occurrence(
        {v: v for v in nodes},
        tuple(place for place, _ in regions),
        tuple(frozenset(B.node_children(v)) for v in nodes),  # B is ground: no sites
        {y: link for link, y in names.items()},
        {},
    )
