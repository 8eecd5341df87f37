"""BGM terms (Fig 4.14, BigMC, BARS, D1): reading, printing, and refusing bad text."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from strategies import SIGNATURE, bigraphs

from semantics.bigraphs.bgm import read_model
from semantics.bigraphs.queries import parse_query
from semantics.bigraphs.signature import Signature
from semantics.bigraphs.syntax import parse
from semantics.bigraphs.terms import format_term, parse_term
from semantics.errors import SourceError

CITY = Signature.of(Street=1, Smart=1, Building=0)


@settings(max_examples=400, deadline=None)
@given(bigraphs(max_nodes=8))
def test_printing_then_reading_gives_an_equal_bigraph(b):
    text = format_term(b)
    again = parse_term(text, SIGNATURE)
    assert again == b
    assert format_term(again) == text  # printing is canonical for equal bigraphs with the same ids


@settings(max_examples=200, deadline=None)
@given(bigraphs(max_nodes=6, anonymous=False))
def test_bars_form_reads_back_too(b):
    assert parse_term(format_term(b, bars=True), SIGNATURE) == b


def test_the_four_node_forms_of_d1():
    with_colon = parse_term("street2:Street[road].sp:Smart[e]", CITY)
    bars = parse_term("street2_Street[road].sp_Smart[e]", CITY)
    assert with_colon == bars
    # a bare declared control is an anonymous node
    anonymous = parse_term("Street[road].Smart[e]", CITY)
    assert anonymous.anonymous and anonymous != with_colon
    # a bare name is a node id when the reader knows that id
    known = parse_term("street2[road].sp[e]", CITY, ids={"street2": "Street", "sp": "Smart"})
    assert known == with_colon


def test_bigmc_reading_makes_a_whole_token_a_control():
    term = "searchArea_Location.(tanker0_Tanker | tanker0_Tanker)"
    with pytest.raises(SourceError, match="node tanker0 occurs twice"):
        parse_term(term)  # the concrete reading: tanker0 is an identity, given twice
    b = parse_term(term, bigmc=True)
    assert sorted(b.signature) == ["searchArea_Location", "tanker0_Tanker"]
    assert len(b.nodes_of_control("tanker0_Tanker")) == 2


def test_controls_are_inferred_consistently():
    b = parse_term("l0_Location[x].(u0_UAV[y] | u1_UAV[y])")
    assert b.signature["UAV"].arity == 1 and b.signature["Location"].arity == 1
    with pytest.raises(SourceError) as refused:
        parse_term("u0_UAV[y] | u1_UAV[y,z]")
    assert refused.value.position.column == 13
    assert "control UAV has arity 1 (as at <string>:1:1), but 2 links are given here" in str(refused.value)


def test_nil_suffixes_of_the_early_logs_are_read():
    assert parse_term("l0_Location[x].u1_UAV[y].nil") == parse_term("l0_Location[x].u1_UAV[y]")


def test_idle_links_closures_and_wirings():
    K = Signature.of(Gate=1, L=1)
    gates = parse_term("Gate[-] | Gate[-]", K)
    assert len(gates.edges) == 2 and not gates.outer  # `-` never connects two nodes
    closed = parse_term("/e (L[e] | L[e])", K)
    assert len(closed.edges) == 1 and closed.outer == frozenset()
    wired = parse_term("L[x] | x/u | y/", K)
    assert dict(wired.inner) == {"u": "x"} and wired.outer == {"x", "y"}
    assert parse_term("ε", K).regions == 0 and parse_term("nil", K).regions == 1


@pytest.mark.parametrize(
    "text, where, message",
    [
        ("a:A.(b:A", (1, 9), "unexpected end of input; expected ')'"),
        ("a:A..b:A", (1, 5), "unexpected '.'"),
        ("a:A | % b", (1, 7), "unexpected character '%'"),
        ("a:A[x,]", (1, 7), "unexpected ']'"),
        ("a:A.(b:A || c:A)", (1, 6), "`||` separates regions, so it cannot appear inside node a"),
        ("$0 | $2", (1, 6), "the sites of a bigraph are numbered from $0: $1 is missing"),
        ("a:Nope", (1, 1), "control Nope is not declared"),
        ("Nope", (1, 1), "Nope is not a declared control"),
        ("b:B", (1, 1), "node b has control B of arity 1: give its 1 link"),
    ],
)
def test_errors_say_where_and_what(text, where, message):
    with pytest.raises(SourceError) as refused:
        parse_term(text, SIGNATURE, source="t.bgm")
    assert (refused.value.position.line, refused.value.position.column) == where
    assert message in refused.value.message
    assert str(refused.value).startswith(f"t.bgm:{where[0]}:{where[1]}: ")


TEXT = st.text(alphabet=st.sampled_from(list("aAbB_:.|()[]$0123-,/ #%;\n->εxnil")), max_size=40) | st.text(max_size=30)


@settings(max_examples=600, deadline=None)
@given(TEXT)
def test_random_text_never_crashes_a_reader(text):
    for read in (
        lambda t: parse_term(t, SIGNATURE),
        lambda t: parse_term(t),
        lambda t: parse_term(t, bigmc=True),
        lambda t: read_model(t),
        lambda t: read_model(t, bigmc=True),
        lambda t: parse_query(t),
        lambda t: parse(t, "rule_call"),
    ):
        try:
            read(text)
        except SourceError as e:
            assert e.position is None or e.position.line >= 1
