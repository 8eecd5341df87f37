"""Matching: the backtracking embedder against a brute-force oracle, decompositions
that recompose, and the rules of BigMC's matching (D1, D2, %passive)."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from oracle import brute_occurrences, identical
from smt_oracle import smt_occurrences
from strategies import SIGNATURE, bigraphs

from semantics.bigraphs.algebra import identity
from semantics.bigraphs.bgm import read_model
from semantics.bigraphs.bigraph import Region
from semantics.bigraphs.decomposition import decompose, react
from semantics.bigraphs.matching import occurrences
from semantics.bigraphs.signature import Control, Signature
from semantics.bigraphs.terms import parse_term
from semantics.errors import RuleError


@st.composite
def agent_and_redex(draw):
    agent = draw(bigraphs(ground=True, max_nodes=4, regions=draw(st.integers(1, 2)), prefix="b"))
    redex = draw(bigraphs(max_nodes=3, inner=frozenset(), regions=draw(st.integers(1, 2)), prefix="r", anonymous=True))
    literal = draw(st.frozensets(st.sampled_from(sorted(redex.outer)))) if redex.outer else frozenset()
    return agent, redex, literal


@settings(max_examples=600, deadline=None)
@given(agent_and_redex())
def test_the_matcher_finds_exactly_the_occurrences_brute_force_finds(case):
    agent, redex, literal = case
    found = list(occurrences(agent, redex, literal))
    keys = {o.key() for o in found}
    assert len(keys) == len(found)  # no occurrence twice
    assert keys == brute_occurrences(agent, redex, literal)


@settings(max_examples=300, deadline=None)
@given(agent_and_redex())
def test_the_matcher_finds_exactly_the_occurrences_z3_finds(case):
    """The conditions of Def 2.7 as constraints (tests/smt_oracle.py), every solution
    enumerated: sites, link variables (outer names not literal), passive controls."""
    agent, redex, literal = case
    assert {o.key() for o in occurrences(agent, redex, literal)} == smt_occurrences(agent, redex, literal)


@settings(max_examples=300, deadline=None)
@given(agent_and_redex())
def test_every_decomposition_recomposes_to_the_agent(case):
    agent, redex, literal = case
    for occurrence in occurrences(agent, redex, literal):
        parts = decompose(agent, redex, occurrence)
        assert identical(parts.recompose(), agent)
        assert parts.context.inner_face.names == redex.outer | parts.names
        assert parts.parameter.is_ground() and parts.parameter.regions == redex.sites


@settings(max_examples=100, deadline=None)
@given(bigraphs(ground=True, max_nodes=5, prefix="b", anonymous=False))
def test_a_bigraph_occurs_in_itself_as_its_own_redex(agent):
    # with all names literal, the agent occurs in itself as itself, leaving an empty context
    found = list(occurrences(agent, agent, agent.outer))
    itself = [o for o in found if o.places == tuple(Region(i) for i in range(agent.regions))]
    assert len(itself) == 1 and itself[0].nodes == {v: v for v in agent.nodes}
    assert decompose(agent, agent, itself[0]).context == identity(agent.signature, agent.regions, agent.outer)


def count(model_text: str, rule: str = "r_0") -> int:
    model = read_model(model_text)
    r = model.instantiate(rule)
    return len(list(occurrences(model.agent, r.redex, r.literal)))


def test_every_decomposition_is_a_distinct_occurrence():
    # BigMC's foo.bgm: `a | b | $0` takes one of six a's, and $0 any subset of the other five
    assert count("%active a : 0; %active b : 0; a | a | a | b | a | a | a; a | b | $0 -> b | $0;") == 6 * 2**5
    # without the site, the other nodes stay in the context: one occurrence per a
    assert count("%active a : 0; %active b : 0; a | a | a | b | a | a | a; a | b -> b;") == 6
    # inside a node, everything the redex does not name goes into its sites
    assert count("%active a : 0; %active b : 0; a.(b | b | b); a.$0 -> a.$0;") == 1
    assert count("%active a : 0; %active b : 0; a.(b | b | b); a.($0 | $1) -> a.($0 | $1);") == 2**3


def test_a_node_without_sites_matches_only_exactly():
    assert count("%active a : 0; %active b : 0; a.b | a; a -> b;") == 1


def test_no_reaction_inside_a_passive_node():
    model = "%passive p : 0; %active a : 0; %active b : 0; p.a | a; a -> b;"
    assert count(model) == 1
    assert count(model.replace("%passive p", "%active p")) == 2
    # a passive node may itself be (inside) the redex
    assert count("%passive p : 0; %active a : 0; p.a; p.a -> p;") == 1


def test_d2_declared_names_match_literally_other_names_are_variables():
    text = "%active S : 1; %active R : 1; %name a; %name b; S[a] | S[b] | R[b]; {rule};"
    assert count(text.format(rule="S[a] -> nil")) == 1  # a is declared: only S[a]
    assert count(text.format(rule="S[x] -> nil")) == 2  # x is a variable: either S
    assert count(text.format(rule="S[x] | R[x] -> nil")) == 1  # one variable, one link
    assert count(text.format(rule="S[x] | R[y] -> nil")) == 2  # two variables may meet


def test_d2_a_link_of_the_current_bigraph_matches_literally():
    # `x` is not declared but is an outer name of the agent, so it is not a variable
    assert count("%active U : 1; U[wifi] | U[x]; U[x] -> nil;") == 1


def test_idle_ports_and_closed_edges():
    gates = "%active G : 1; %active P : 1; G[-] | G[-] | /e (G[e] | P[e]); {rule};"
    assert count(gates.format(rule="G[-] -> nil")) == 2  # `-` matches an idle port only
    assert count(gates.format(rule="/l (G[l] | P[l]) -> nil")) == 1  # the whole edge
    assert count(gates.format(rule="/l G[l] -> nil")) == 2  # an edge with one point
    assert count(gates.format(rule="G[x] -> nil")) == 3  # a variable takes any link


def test_identified_redex_nodes_match_only_themselves():
    city = read_model(open("paper_examples/fig2_3_city.bgm").read())
    rule = city.instantiate("MOVE_HOST_TO(street1)", host="sp")
    (occurrence,) = occurrences(city.agent, rule.redex, rule.literal)
    assert occurrence.nodes == {"#0": "street2", "sp": "sp", "street1": "street1"}
    # and the host cannot move where it already is: the redex's regions do not nest
    moved = react(city.agent, rule, occurrence)
    again = city.instantiate("MOVE_HOST_TO(street1)", agent=moved, host="sp")
    assert list(occurrences(moved, again.redex, again.literal)) == []


def test_anonymous_rules_keep_the_identities_of_a_concrete_agent():
    """Fig 2.5's abstract MOVE(Smart, Street) applied to the concrete city (Example 2.5:
    "the rule must be concretized"): sp keeps its identity."""
    K = Signature([Control("Street", 1), Control("Smart", 1)])
    agent = parse_term("s1:Street[r].sp:Smart[e] | s2:Street[r]", K)
    model = read_model(
        "%active Street : 1; %active Smart : 1; %rule MOVE Smart[x].$0 || Street[y].$1 -> nil || Street[y].(Smart[x].$0 | $1); s1:Street[r].sp:Smart[e] | s2:Street[r];"
    )
    rule = model.instantiate("MOVE")
    results = {str(react(agent, rule, o)) for o in occurrences(agent, rule.redex, rule.literal)}
    assert results == {"s1:Street[r] | s2:Street[r].sp:Smart[e]"}


def test_creating_an_identity_that_exists_is_refused():
    model = read_model("%active L : 0; %active T : 0; %rule genTanker L.$0 -> L.(t0:T | $0); L.t0:T;")
    rule = model.instantiate("genTanker")
    (occurrence,) = occurrences(model.agent, rule.redex, rule.literal)
    with pytest.raises(RuleError, match="genTanker creates the node t0, which the bigraph already has"):
        react(model.agent, rule, occurrence)


def test_a_discarded_parameter_goes_with_its_links():
    model = read_model("%active a : 0; %active B : 1; %name x; a.(B[x] | B[x]) | B[x]; a.$0 -> nil;")
    rule = model.instantiate("r_0")
    (occurrence,) = occurrences(model.agent, rule.redex, rule.literal)
    after = react(model.agent, rule, occurrence)
    assert str(after) == "B[x]" and after.outer == {"x"}


def test_matching_needs_a_ground_agent():
    with pytest.raises(ValueError, match="ground agent"):
        list(occurrences(parse_term("A.$0", SIGNATURE), parse_term("A", SIGNATURE)))
