"""Queries (§2.2, §4.6): interfaces as defined, D3, and Def 2.7's composability."""

from __future__ import annotations

import traceback

import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from oracle import identical
from strategies import SIGNATURE, bigraphs

from semantics.bigraphs.bigraph import Bigraph, Region
from semantics.bigraphs.decomposition import decompose
from semantics.bigraphs.queries import (
    ChildrenOf,
    Host,
    HostedAt,
    LinkedTo,
    ParentOf,
    QueryUndefined,
    bigraph_changes,
    interpret,
    locate,
    observation,
    observed_regions,
    parse_query,
    read_parts,
    size,
)
from semantics.bigraphs.terms import parse_term
from semantics.errors import SourceError


def node_queries(depth: int = 3):
    return st.recursive(st.just(Host()), lambda q: q.map(ParentOf), max_leaves=depth)


def queries():
    node = node_queries()
    return st.one_of(node, node.map(ChildrenOf), node.map(LinkedTo))


@pytest.mark.parametrize(
    "text",
    [
        "HOST",
        "PARENT(HOST)",
        "CHILDREN(PARENT(HOST))",
        "LINKED_TO(HOST)",
        "HOSTED_AT(LINKED_TO(PARENT(HOST)))",
        " PARENT ( PARENT(HOST) ) ",
    ],
)
def test_queries_read_and_print(text):
    assert str(parse_query(text)) == text.replace(" ", "")


@pytest.mark.parametrize(
    "text, column, message",
    [
        ("CHILDREN(CHILDREN(HOST))", 10, "unexpected 'CHILDREN'; expected 'HOST', 'PARENT'"),
        ("LINKED_TO(HOST", 15, "unexpected end of input; expected ')'"),
        ("host", 1, "unexpected character 'h'"),
        ("PARENT(HOST))", 13, "unexpected ')'; expected end of input"),
    ],
)
def test_query_syntax_errors_say_where(text, column, message):
    with pytest.raises(SourceError) as refused:
        parse_query(text)
    assert refused.value.position.column == column and refused.value.message == message


def test_size_counts_terminal_symbols():
    assert size(parse_query("HOSTED_AT(CHILDREN(PARENT(HOST)))")) == 4


@settings(max_examples=300, deadline=None)
@given(bigraphs(ground=True, max_nodes=7), queries(), st.data())
def test_every_defined_observation_composes_back_into_the_bigraph(B, query, data):
    """Def 2.7: ``B = C ∘ [[q]]^B_h ∘ d`` (with the identity on the parameters' names)."""
    assume(len(B))
    host = data.draw(st.sampled_from(sorted(B.nodes)))
    try:
        observed = interpret(query, B, host)
    except QueryUndefined as e:
        assert "is undefined" in str(e) and "(D3)" in str(e)
    else:
        _composes_back(B, query, host, observed)


def _composes_back(B, query, host, observed) -> None:
    # the interfaces of the definitions
    assert not observed.inner
    if isinstance(query, (Host, ParentOf)):
        assert (observed.sites, observed.regions, len(observed)) == (1, 1, 1)
    elif isinstance(query, ChildrenOf):
        assert observed.regions == 1 and observed.sites == len(observed)
    else:
        assert observed.regions == observed.sites == len(observed)
    assert observed.outer == {
        y for v in observed.nodes for y in observed.ports(v)
    }  # an outer name per link, no idle name
    occurrence = locate(query, B, host)
    if occurrence is None:  # LINKED_TO saw a node and one of its descendants
        assert isinstance(query, LinkedTo)
    else:
        assert identical(decompose(B, observed, occurrence).recompose(), B)


def test_d3_parent_of_a_root_node_is_undefined(city):
    with pytest.raises(QueryUndefined) as undefined:
        interpret(parse_query("CHILDREN(PARENT(PARENT(HOST)))"), city, "sp")
    assert (
        str(undefined.value)
        == "PARENT(PARENT(HOST)) is undefined: the parent of street2 (PARENT(HOST)) is region 0 (D3)"
    )
    with pytest.raises(QueryUndefined, match="the host ghost is not a node"):
        interpret(parse_query("HOST"), city, "ghost")


def test_hosted_at_gives_the_bigactors_at_the_observed_nodes(city):
    hosted = {"street3": ["a"], "street5": ["b"], "sp": ["app"], "street1": ["c", "d"]}
    assert interpret(parse_query("HOSTED_AT(LINKED_TO(PARENT(HOST)))"), city, "sp", hosted) == ("a", "c", "d")
    assert interpret(parse_query("HOSTED_AT(HOST)"), city, "sp", hosted) == ("app",)
    assert interpret(parse_query("HOSTED_AT(HOST)"), city, "sp") == ()


def test_edges_become_outer_names_of_the_observation():
    B = parse_term("/e (a:B[e] | b:B[e]) | c:B[x]", SIGNATURE)
    observed = interpret(parse_query("HOST"), B, "a")
    assert observed.outer == {"y_e"}  # Def: an outer name y_e for each edge e of the host
    linked = interpret(parse_query("LINKED_TO(HOST)"), B, "a")
    assert set(linked.nodes) == {"b"} and linked.outer == {"y_e"}


@st.composite
def perturbed(draw, B):
    """B with one or two of its nodes changed: moved, relinked, given another control of
    the same arity, deleted (a leaf), or a node created — the changes a reaction makes."""
    controls = {v: B.control_name(v) for v in B.nodes}
    parent = {v: B.parent(v) for v in B.nodes}
    ports = {v: list(B.ports(v)) for v in B.nodes}
    links = sorted(B.outer | {"e0", "e1"})
    places = lambda: [Region(i) for i in range(B.regions)] + sorted(controls)  # noqa: E731
    for _ in range(draw(st.integers(1, 2))):
        change = draw(st.sampled_from(["move", "relink", "control", "delete", "create"]))
        nodes = sorted(controls)
        if change == "create" or not nodes:
            v = f"n{len(controls)}"
            control = draw(st.sampled_from(list(SIGNATURE.values())))
            controls[v], parent[v] = control.name, draw(st.sampled_from(places()))
            ports[v] = [draw(st.sampled_from(links)) for _ in range(control.arity)]
            continue
        v = draw(st.sampled_from(nodes))
        if change == "move":
            below = {u for u in nodes if v in _ancestors(parent, u)} | {v}
            parent[v] = draw(st.sampled_from([p for p in places() if p not in below]))
        elif change == "relink" and ports[v]:
            ports[v][draw(st.integers(0, len(ports[v]) - 1))] = draw(st.sampled_from(links))
        elif change == "control":
            arity = SIGNATURE[controls[v]].arity
            controls[v] = draw(st.sampled_from([c.name for c in SIGNATURE.values() if c.arity == arity]))
        elif change == "delete" and not any(p == v for p in parent.values()):
            del controls[v], parent[v], ports[v]
    return Bigraph(
        SIGNATURE, controls=controls, parent=parent, ports=ports, regions=B.regions, outer=B.outer, edges={"e0", "e1"}
    )


def _ancestors(parent, u):
    while isinstance(u, str):
        u = parent[u]
        yield u


def _value(query, B, host, hosted):
    try:
        return interpret(query, B, host, hosted)
    except QueryUndefined:
        return None


@settings(max_examples=500, deadline=None)
@given(bigraphs(ground=True, max_nodes=7), queries().flatmap(lambda q: st.sampled_from([q, HostedAt(q)])), st.data())
def test_a_query_depends_on_the_parts_it_reads_alone(B, query, data):
    """The frame of Thm 3.1r (docs/ERRATA.md E14): when none of the parts ``read_parts``
    names is among those that differ between B and B1 (and the hosting of the nodes it
    reads is the same), ``[[q]]`` is the same in both — or undefined in both (D3)."""
    assume(len(B))
    host = data.draw(st.sampled_from(sorted(B.nodes)))
    B1 = data.draw(perturbed(B))
    assume(host in B1)
    nodes = sorted(set(B.nodes) | set(B1.nodes))
    hosted = {v: ["a"] for v in nodes if data.draw(st.booleans())}
    hosted1 = {v: ["a"] for v in nodes if data.draw(st.booleans())}
    changed = bigraph_changes(B, B1) | {("hosted", v) for v in nodes if (v in hosted) != (v in hosted1)}
    if not read_parts(query, B, host) & changed:
        assert _value(query, B, host, hosted) == _value(query, B1, host, hosted1)


def test_the_frame_reads_the_place_whose_children_a_query_observes():
    """Def 3.7's O^B_a — the nodes of [[q]] — leaves out the node whose children
    CHILDREN(n) observes: a node created in it changes the observation (E14)."""
    B = parse_term("r:Room.(x:Bot[w]) | s:Room")
    B1 = parse_term("r:Room.(x:Bot[w]) | s:Room.(n:Box)")
    query = parse_query("CHILDREN(HOST)")
    assert {v for _, nodes in observed_regions(query, B, "s") for v in nodes} == set()
    assert ("content", "s") in read_parts(query, B, "s") & bigraph_changes(B, B1)
    assert interpret(query, B, "s") != interpret(query, B1, "s")


@settings(max_examples=200, deadline=None)
@given(bigraphs(ground=True, max_nodes=7), queries(), st.data())
def test_an_observation_kept_with_the_bigraph_is_the_one_the_query_gives(B, query, data):
    """``[[q]]^B_h`` is found once per bigraph and host (queries.observed): asked again,
    the same bigraph, identical to one built afresh from the regions the query observes;
    an undefined query is undefined again, and its error does not pile up tracebacks."""
    assume(len(B))
    host = data.draw(st.sampled_from(sorted(B.nodes)))
    try:
        first = interpret(query, B, host)
    except QueryUndefined as e:
        with pytest.raises(QueryUndefined) as again:
            interpret(query, B, host)
        assert str(again.value) == str(e)
        depth = len(list(traceback.walk_tb(again.value.__traceback__)))
        with pytest.raises(QueryUndefined) as third:
            interpret(query, B, host)
        assert len(list(traceback.walk_tb(third.value.__traceback__))) == depth
        return
    assert interpret(query, B, host) is first
    fresh = observation(B, [nodes for _, nodes in observed_regions(query, B, host)])[0]
    assert identical(first, fresh)
