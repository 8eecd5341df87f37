"""Concrete bigraphs (Def 2.1): validation, value equality, stable fingerprints."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from strategies import SIGNATURE, bigraphs

from semantics.bigraphs.algebra import rename
from semantics.bigraphs.bigraph import Bigraph, InnerName, Port, Region, Site
from semantics.bigraphs.signature import Control, Signature
from semantics.bigraphs.terms import parse_term
from semantics.errors import BigraphError

K = Signature.of(M=1, Q=2)


def example_2_1() -> Bigraph:
    """The bigraph of Fig 2.1, exactly as Example 2.1 defines its five components."""
    return Bigraph(
        K,
        controls={"m0": "M", "m1": "M", "m2": "M", "q0": "Q", "q1": "Q"},
        parent={"m2": Region(0), "q0": "m0", "q1": "m1", "m0": "m2", "m1": "m2"},
        site_parents=["m1"],
        ports={"m0": ["e"], "m1": ["e"], "m2": ["y"], "q0": ["e", "y"], "q1": ["e", "y"]},
        regions=1,
        outer={"y"},
        edges={"e"},
        inner={"x": "e"},
    )


def test_example_2_1_components_and_interface():
    b = example_2_1()
    assert set(b.nodes) == {"m0", "m1", "m2", "q0", "q1"}  # Eq 2.1
    assert b.edges == {"e"}  # Eq 2.2
    assert b.control("q0") == Control("Q", 2)  # Eq 2.3
    assert b.parent("m0") == "m2" and b.site_parent(0) == "m1"  # Eq 2.4
    assert set(b.points("e")) == {InnerName("x"), Port("m0", 0), Port("m1", 0), Port("q0", 0), Port("q1", 0)}
    assert set(b.points("y")) == {Port("q0", 1), Port("q1", 1), Port("m2", 0)}  # Eq 2.5
    ports = {Port(v, i) for v in b.nodes for i in range(b.control(v).arity)}
    assert ports == {
        Port("m0", 0),
        Port("m1", 0),
        Port("m2", 0),
        Port("q0", 0),
        Port("q0", 1),
        Port("q1", 0),
        Port("q1", 1),
    }  # Eq 2.6
    assert str(b.inner_face) == "⟨1, {x}⟩" and str(b.outer_face) == "⟨1, {y}⟩"


def test_example_2_1_as_a_term():
    term = "/e (m2:M[y].(m0:M[e].q0:Q[e,y] | m1:M[e].(q1:Q[e,y] | $0)) | e/x)"
    assert parse_term(term, K) == example_2_1()
    assert parse_term(str(example_2_1()), K) == example_2_1()


def _parts(**change):
    parts = dict(
        controls={"m0": "M", "m1": "M", "m2": "M"},
        parent={"m2": Region(0), "m0": "m2", "m1": "m2"},
        ports={"m0": ["e"], "m1": ["e"], "m2": ["y"]},
        outer={"y"},
        edges={"e"},
    )
    for key, value in change.items():
        parts[key] = {**parts[key], **value} if key in ("controls", "parent", "ports") else value
    return parts


@pytest.mark.parametrize(
    "parts, message",
    [
        (_parts(ports={"m0": ["e", "e"]}), "node m0 has control M of arity 1 but 2 links"),
        (_parts(parent={"m2": "m0", "m0": "m2"}), "the parent map has a cycle: m0 → m2 → m0"),
        (_parts(parent={"m2": Region(3)}), "node m2 is in region 3, but there are 1 regions"),
        (_parts(parent={"m2": "nobody"}), "node m2 has parent nobody, which is not a node"),
        (_parts(controls={"m0": "Z"}), "node m0 has control Z, which the signature does not declare"),
        (_parts(ports={"m2": ["nowhere"]}), "port 0 of node m2 is linked to nowhere"),
        (_parts(outer={"y", "e"}), "names used both as outer names and as closed edges: e"),
        (_parts(site_parents=["ghost"]), "site 0 has parent ghost, which is not a node"),
        (
            dict(controls={"bad id": "M"}, parent={"bad id": Region(0)}, ports={"bad id": ["y"]}, outer={"y"}),
            "node id 'bad id' is not a valid name",
        ),
    ],
)
def test_construction_is_validated(parts, message):
    with pytest.raises(BigraphError) as refused:
        Bigraph(K, **parts)
    assert message in str(refused.value)


def test_duplicate_identities_are_refused_by_the_reader():
    with pytest.raises(Exception, match="node sp occurs twice"):
        parse_term("a:Street.sp:Smart | sp:Smart")


def test_equality_ignores_sibling_order_and_support():
    S = Signature.of(a=0, b=0, c=0)
    assert parse_term("a | b.c", S) == parse_term("b.c | a", S)
    assert parse_term("a | b.c", S) != parse_term("a.c | b", S)
    # closed edges are support: their names do not matter, their shape does
    L = Signature.of(L=1)
    assert parse_term("/e (L[e] | L[e]) | L[x]", L) == parse_term("L[x] | /f (L[f] | L[f])", L)
    assert parse_term("/e (L[e] | L[e]) | L[x]", L) != parse_term("/e L[e] | L[x] | L[x]", L)
    # identities are not support
    assert parse_term("n1:a | b", S) != parse_term("n2:a | b", S)


def test_fingerprint_is_the_same_in_every_process():
    term = "/e (x0:A.B[e] | C[e,y] | $0) || P[-]"
    here = parse_term(term, SIGNATURE).fingerprint()
    code = (
        "import sys; sys.path.insert(0, 'tests');"
        "from strategies import SIGNATURE; from semantics.bigraphs.terms import parse_term;"
        f"print(parse_term({term!r}, SIGNATURE).fingerprint())"
    )
    for seed in ("1", "2"):
        env = {**os.environ, "PYTHONHASHSEED": seed}
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True)
        assert out.stdout.strip() == here


@settings(max_examples=200, deadline=None)
@given(bigraphs(), st.randoms(use_true_random=False))
def test_renaming_support_keeps_equality_and_fingerprint(b, random):
    anonymous = [v for v in b.nodes if v.startswith("#")]
    fresh = [f"#fresh{i}" for i in range(len(anonymous))]
    random.shuffle(fresh)
    edges = sorted(b.edges)
    renamed = rename(b, dict(zip(anonymous, fresh, strict=False)), {e: f"e_{i}" for i, e in enumerate(reversed(edges))})
    assert renamed == b and renamed.fingerprint() == b.fingerprint() and hash(renamed) == hash(b)


@settings(max_examples=200, deadline=None)
@given(bigraphs(), bigraphs())
def test_equal_fingerprints_mean_equal_bigraphs_here(a, b):
    # The fingerprint is an invariant; equality decides exactly.  On small random
    # bigraphs, equal fingerprints never hide distinct bigraphs.
    if a.fingerprint() == b.fingerprint():
        assert a == b
    if a == b:
        assert a.fingerprint() == b.fingerprint()


def test_equality_decides_symmetric_edge_cases_exactly():
    L = Signature.of(L=1, T=2)
    # Same subtree hashes everywhere, told apart only by how edges pair the nodes.
    a = parse_term("/e /f (T[e,f] | T[e,f] | L[x])", L)
    b = parse_term("/e /f (T[e,e] | T[f,f] | L[x])", L)
    assert a != b
    assert parse_term("/e /f (T[e,f] | T[f,e] | L[x])", L) == parse_term("/g /h (T[g,h] | T[h,g] | L[x])", L)


def test_children_and_points_are_indexed():
    b = example_2_1()
    assert b.children("m1") == ("q1", Site(0))
    assert b.node_children("m2") == ("m0", "m1")
    assert b.links_of("q0") == {"e", "y"}
    assert list(b.ancestors("q0")) == ["m0", "m2", Region(0)]


def test_a_bigraph_cannot_be_changed_once_built():
    b = parse_term("a:A | b:B[x].c:A", SIGNATURE)
    before = (b.fingerprint(), hash(b), str(b))
    for name, value in [("regions", 7), ("outer", frozenset()), ("_parent", {}), ("fresh", 1)]:
        with pytest.raises(AttributeError, match="a bigraph is immutable"):
            setattr(b, name, value)
    with pytest.raises(AttributeError, match="immutable"):
        del b.edges
    assert (b.fingerprint(), hash(b), str(b)) == before and b.regions == 1


def test_a_bigraph_pickled_under_another_hash_seed_hashes_as_this_process_hashes_it():
    """Bigraphs cross between processes (checker's --workers, --ray): their hash comes
    along only from a process of the same hash seed (a forked worker), else it is
    computed again — a Ray worker's would not find this process's states."""
    import pickle

    code = (
        "import pickle, sys; from semantics.bigraphs.terms import parse_term; "
        "from semantics.bigraphs.signature import Signature; "
        "b = parse_term('/e (T[e,f] | L[x])', Signature.of(L=1, T=2)); hash(b); "
        "sys.stdout.buffer.write(pickle.dumps(b))"
    )
    here = parse_term("/e (T[e,f] | L[x])", Signature.of(L=1, T=2))
    for seed in ("1", "2"):
        env = {**os.environ, "PYTHONHASHSEED": seed}
        sent = subprocess.run(
            [sys.executable, "-c", code],
            capture_output=True,
            check=True,
            env=env,
            cwd=Path(__file__).resolve().parents[1],
        ).stdout
        arrived = pickle.loads(sent)
        assert arrived == here and hash(arrived) == hash(here) and {here: 1}[arrived] == 1
    same = pickle.loads(pickle.dumps(here))
    assert same._hash == hash(here)  # from this process: kept, not computed again
