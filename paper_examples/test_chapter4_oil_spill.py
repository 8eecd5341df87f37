"""§4.5, the oil-spill case study: the bigraph of Figs 4.17/4.18, the sorting of
Table 4.1, the control rules of Fig 4.19 and the environment rules of Fig 4.20."""

from __future__ import annotations

import pytest

from conftest import paper_model
from semantics.bigraphs.decomposition import react
from semantics.bigraphs.locality import Locality
from semantics.bigraphs.matching import occurrences
from semantics.bigraphs.queries import parse_query
from semantics.bigraphs.sorting import Atomic, MayBeIn, MustLink, PlaceSorting
from semantics.bigraphs.terms import parse_term
from semantics.errors import RuleError

MODEL = paper_model("fig4_17_oil_spill.bgm")
TABLE_4_1 = PlaceSorting(
    {c: c for c in ("Loc", "Tanker", "Vessel", "Auv", "Uav", "HQ", "Sample")},
    [
        MayBeIn({"Uav", "Vessel", "Tanker"}, {"Loc"}),
        MayBeIn({"Auv"}, {"Loc", "Vessel"}),
        Atomic({"Uav", "Auv", "Tanker", "HQ"}),
        MustLink({"Auv"}, "Vessel", 1),
    ],
)


def step(call, agent, host=None):
    rule = MODEL.instantiate(call, agent, host=host)
    found = list(occurrences(agent, rule.redex, rule.literal))
    assert len(found) == 1, (call, len(found))
    return react(agent, rule, found[0])


def test_fig_4_17_the_nodes_and_their_kinds():
    B = MODEL.agent
    kinds = {v: B.control_name(v) for v in B.nodes}
    assert {v for v, k in kinds.items() if k == "Loc"} == {"airfield", "shore", "searchArea", "spill0"}
    assert {v for v, k in kinds.items() if k == "Uav"} == {"uav0", "uav1"}
    assert {v for v, k in kinds.items() if k == "Auv"} == {"auv0", "auv1"}
    assert {v for v, k in kinds.items() if k == "Vessel"} == {"vessel0", "vessel1"}
    assert kinds["emsaHQ"] == "HQ" and kinds["tanker0"] == "Tanker"
    # Loc nodes share no links; uav0 receives tanker0's AIS; 3G joins the vessels, UAVs, HQ
    assert B.signature["Loc"].arity == 0
    assert {p.node for p in B.points("ais0")} == {"tanker0", "uav0"}
    assert {p.node for p in B.points("3G")} == {"uav0", "uav1", "vessel0", "vessel1", "emsaHQ"}


def test_table_4_1_the_case_study_is_well_sorted():
    assert TABLE_4_1.violations(MODEL.agent) == []


def test_table_4_1_names_what_breaks_it():
    K = MODEL.signature
    bad = parse_term(
        "shore:Loc.(v:Vessel[g,a].(u:Uav[g,x] | w:Auv[b]) | t:Tanker[-].s:Loc) | h:HQ[g,x]",
        K,
    )
    assert TABLE_4_1.violations(bad) == [
        "node t (sort Tanker) breaks 'a Auv, HQ, Tanker or Uav-node is atomic': it has the child s",
        "node u (sort Uav) breaks 'Tanker, Uav or Vessel-nodes are nested only inside Loc-nodes': it is inside v, of sort Vessel",
        "node w (sort Auv) breaks 'a Auv-node is linked to exactly 1 Vessel-node': it is linked to none",
    ]


def test_fig_4_19_move_host_to_moves_a_uav_or_a_vessel():
    B = step("MOVE_HOST_TO(searchArea)", MODEL.agent, host="uav1")
    assert B.parent("uav1") == "searchArea" and B.ports("uav1") == ("3G", "ais1")
    B = step("MOVE_HOST_TO(searchArea)", B, host="vessel1")
    assert B.parent("vessel1") == "searchArea" and B.parent("auv1") == "vessel1"  # the AUV rides along
    assert TABLE_4_1.violations(B) == []


def test_fig_4_19_deploy_sample_collect():
    B = step("DEPLOY(auv1)", MODEL.agent, host="vessel1")
    assert B.parent("auv1") == "shore"
    B = step("NEW_OIL(spill1, shore)", B)
    B = step("SAMPLE(auv1, spill1)", B, host="vessel1")
    (sample,) = B.nodes_of_control("Sample")
    assert B.parent(sample) == "auv1"
    B = step("COLLECT(auv1)", B, host="vessel1")
    assert B.parent("auv1") == "vessel1"


def test_fig_4_19_the_host_must_be_a_vessel_carrying_the_auv():
    rule = MODEL.instantiate("DEPLOY(auv1)", host="vessel0")
    assert list(occurrences(MODEL.agent, rule.redex, rule.literal)) == []


def test_fig_4_19_deploy_is_local_to_the_host_and_its_children_only_with_children():
    rule = MODEL.instantiate("DEPLOY(auv1)", host="vessel1")
    (occurrence,) = occurrences(MODEL.agent, rule.redex, rule.literal)
    assert not Locality([parse_query("HOST")]).check(rule, occurrence, MODEL.agent, "vessel1").holds
    assert Locality([parse_query("CHILDREN(HOST)")]).check(rule, occurrence, MODEL.agent, "vessel1").holds


def test_fig_4_20_environment_actions():
    B = step("CONNECT_TO(ais0, uav1)", MODEL.agent)
    assert B.ports("uav1") == ("3G", "ais0") and "ais1" in B.outer and not B.points("ais1")
    B = step("DISCONNECT_FROM(ais0, uav1)", B)
    assert B.link("uav1", 1) in B.edges and len(B.points(B.link("uav1", 1))) == 1
    B = step("NEW_TANKER(tanker1, airfield)", B)
    assert B.parent("tanker1") == "airfield" and B.control_name("tanker1") == "Tanker"
    with pytest.raises(RuleError, match="NEW_OIL\\(spill0, shore\\) creates the node spill0"):
        step("NEW_OIL(spill0, shore)", B)
