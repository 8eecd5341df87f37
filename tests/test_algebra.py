"""Composition (Def 2.3), tensor (Def 2.4), identities: their laws and their refusals."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from strategies import NAMES, SIGNATURE, bigraphs

from semantics.bigraphs.algebra import compose, identity, tensor
from semantics.bigraphs.signature import Signature
from semantics.bigraphs.terms import parse_term
from semantics.errors import BigraphError, InterfaceError

LAWS = settings(max_examples=150, deadline=None)
names = st.frozensets(st.sampled_from(NAMES), max_size=2)
widths = st.integers(0, 2)


@st.composite
def composable(draw, count: int):
    """``count`` bigraphs b1, …, bn with b_i ∘ b_{i+1} defined."""
    faces = [(draw(widths), draw(names)) for _ in range(count + 1)]
    for k in reversed(range(count)):
        if faces[k][0] == 0 and faces[k + 1][0] > 0:
            faces[k] = (1, faces[k][1])  # a bigraph with sites has a region to put them in
    return [
        draw(
            bigraphs(
                sites=faces[k + 1][0],
                inner=faces[k + 1][1],
                regions=faces[k][0],
                outer=faces[k][1],
                prefix=f"p{k}_",
                max_nodes=4,
            )
        )
        for k in range(count)
    ]


@LAWS
@given(composable(3))
def test_composition_is_associative(parts):
    a, b, c = parts
    assert compose(compose(a, b), c) == compose(a, compose(b, c))


@LAWS
@given(composable(1))
def test_identities_are_units_of_composition(parts):
    (b,) = parts
    left = identity(SIGNATURE, b.regions, b.outer)
    right = identity(SIGNATURE, b.sites, b.inner)
    assert compose(left, b) == b == compose(b, right)


@LAWS
@given(
    bigraphs(prefix="a", outer=frozenset({"x"}), inner=frozenset({"u"})),
    bigraphs(prefix="b", outer=frozenset({"y"}), inner=frozenset({"v"})),
    bigraphs(prefix="c", outer=frozenset({"z"}), inner=frozenset()),
)
def test_tensor_is_associative(a, b, c):
    assert tensor(tensor(a, b), c) == tensor(a, tensor(b, c))


@LAWS
@given(
    bigraphs(prefix="a", outer=frozenset({"x"}), inner=frozenset({"u"})),
    bigraphs(prefix="b", outer=frozenset({"y"}), inner=frozenset({"v"})),
)
def test_tensor_shifts_indices(a, b):
    t = tensor(a, b)
    assert t.regions == a.regions + b.regions and t.sites == a.sites + b.sites
    assert t.outer == a.outer | b.outer


def test_composition_needs_matching_faces():
    K = Signature.of(A=0, B=1)
    a = parse_term("A.$0 | A.$1", K)
    with pytest.raises(InterfaceError) as refused:
        compose(a, parse_term("B[x]", K))
    assert "⟨1, {x}⟩" in str(refused.value) and "⟨2, ∅⟩" in str(refused.value)


def test_tensor_needs_disjoint_names():
    K = Signature.of(B=1)
    with pytest.raises(InterfaceError, match="both operands have the names x"):
        tensor(parse_term("B[x]", K), parse_term("B[x]", K))


def test_given_identities_never_clash_but_support_is_renamed():
    K = Signature.of(A=0)
    with pytest.raises(BigraphError, match="both bigraphs have the node n"):
        tensor(parse_term("n:A", K), parse_term("n:A", K))
    # anonymous nodes and closed edges are renamed apart
    assert len(tensor(parse_term("A", K), parse_term("A", K))) == 2


def test_example_2_4_street_map_composed_with_network_infrastructure():
    """Fig 2.4: streetMap : ⟨6, ∅⟩ → ⟨1, …⟩ composed with networkInf (six places, some
    with a hotspot on the internet) gives one city whose streets keep their holes."""
    K = Signature.of(Street=1, Wlan=1)
    street_map = parse_term(
        "/road (s0:Street[road].$0 | s1:Street[road].$1 | s2:Street[road].$2 | s3:Street[road].$3"
        " | s4:Street[road].$4 | s5:Street[e0].$5) | internet/internet",
        K,
    )
    network = parse_term("$0 || $1 || $2 || w0:Wlan[internet].$3 || w1:Wlan[internet].$4 || w2:Wlan[internet].$5", K)
    city = compose(street_map, network)
    assert city.inner_face.width == 6 and city.outer_face.width == 1
    assert city.parent("w0") == "s3" and city.site_parent(3) == "w0"
    assert city == parse_term(
        "/road (s0:Street[road].$0 | s1:Street[road].$1 | s2:Street[road].$2"
        " | s3:Street[road].w0:Wlan[internet].$3 | s4:Street[road].w1:Wlan[internet].$4"
        " | s5:Street[e0].w2:Wlan[internet].$5)",
        K,
    )
