"""Chapter 2 of the thesis, example by example: what the thesis says, asserted.

The city of Fig 2.3 is ``fig2_3_city.bgm`` (written as Fig 4.15 writes it, with wlan2
holding srv in street5 as Examples 2.8, 3.8 and 3.9 use it)."""

from __future__ import annotations

import pytest

from semantics.bigraphs.bgm import read_model
from semantics.bigraphs.decomposition import decompose, react
from semantics.bigraphs.locality import Locality, changed_places
from semantics.bigraphs.matching import occurrences
from semantics.bigraphs.queries import interpret, parse_query
from semantics.bigraphs.sorting import Atomic, MayContain, PlaceSorting
from semantics.bigraphs.terms import parse_term


def only(model, call, agent=None, host=None):
    """The rule ``call`` and its one occurrence in ``agent``."""
    rule = model.instantiate(call, agent, host=host)
    (occurrence,) = occurrences(agent if agent is not None else model.agent, rule.redex, rule.literal)
    return rule, occurrence


def test_fig_2_3_the_city(city):
    streets = [f"street{i}" for i in range(6)]
    assert all(city.control_name(s) == "Street" for s in streets)
    # all streets but street5 are linked by road (physical adjacency)
    assert {p.node for p in city.points("road")} == set(streets) - {"street5"}
    assert city.parent("sp") == "street2" and city.parent("wlan0") == "street3" and city.parent("wlan1") == "street4"
    assert city.parent("srv") == "wlan2" and city.parent("wlan2") == "street5"
    assert {p.node for p in city.points("network")} == {"wlan0", "wlan1", "wlan2", "srv"}
    assert {city.parent(b) for b in ("build0", "build1")} == {"street0"}
    assert {city.parent(b) for b in ("build2", "build3")} == {"street1"}


def test_example_2_3_the_city_is_well_sorted(city):
    """Σcity: Street s, WiFi (our Wlan) w, Smart p, Building b; the server is a p-node
    (a computing device, inside a w-node as 'all children of a w-node have sort p' asks)."""
    sorting = PlaceSorting(
        {"Street": "s", "Wlan": "w", "Smart": "p", "Server": "p", "Building": "b"},
        [Atomic({"p"}), MayContain({"s"}, {"w", "p", "b"}), MayContain({"b"}, {"p", "w"}), MayContain({"w"}, {"p"})],
        roots=["s"],
    )
    assert sorting.violations(city) == []
    bad = parse_term(
        "street0:Street[road].(sp:Smart[e].x:Building | street1:Street[road]) | w:Wlan[n].b:Building",
        city.signature,
    )
    assert sorting.violations(bad) == [
        "node sp (sort p) breaks 'a p-node is atomic': it has the child x",
        "node street0 (sort s) breaks 'all children of a s-node have sort b, p or w': its child street1 has sort s",
        "node w (sort w) breaks 'all children of a w-node have sort p': its child b has sort b",
        "node w (sort w) breaks 'all children of a s-root have sort s': it is in region 0",
    ]


MOVE_CONNECT = read_model(
    "%active Street : 1; %active Smart : 1; %active Wlan : 1;"
    "%rule MOVE(s, t) s:Smart.$0 || t:Street.$1 -> nil || t.(s.$0 | $1);"
    "street2:Street[road].sp0:Smart[e] | street3:Street[road].(sp1:Smart[f] | w:Wlan[net]);"
)


def test_fig_2_6_the_parameters_let_move_apply_with_sp1_inside_street3():
    B = MOVE_CONNECT.agent
    rule, occurrence = only(MOVE_CONNECT, "MOVE(sp0, street3)")
    parts = decompose(B, rule.redex, occurrence)
    assert str(parts.context) == "$1 | street2:Street[road].$0 | e/_sp0_0 | road/_street3_0 | f/f | net/net"
    assert str(parts.parameter) == "nil || sp1:Smart[f] | w:Wlan[net]"
    assert parts.recompose() == B
    after = react(B, rule, occurrence)
    assert after == parse_term(
        "street2:Street[road] | street3:Street[road].(sp0:Smart[e] | sp1:Smart[f] | w:Wlan[net])", B.signature
    )


B1 = (
    "street0:Street[road].(build0:Building | build1:Building) | street1:Street[road].(build2:Building | build3:Building"
    " | sp:Smart[e]) | street2:Street[road] | street3:Street[road].wlan0:Wlan[network] | street4:Street[road].wlan1:Wlan[network]"
    " | street5:Street[e0].wlan2:Wlan[network].srv:Server[network]"
)
B2 = B1.replace(" | sp:Smart[e])", ")").replace(
    "street3:Street[road].wlan0:Wlan[network]", "street3:Street[road].(sp:Smart[e] | wlan0:Wlan[network])"
)
B3 = B2.replace("sp:Smart[e]", "sp:Smart[network]") + " | e/"


def test_fig_2_7_the_trace_of_move_move_connect(city_model):
    """MOVE(sp,street1), MOVE(sp,street3), CONNECT(sp,wlan0), with Fig 2.5's abstract
    rules concretised at sp (Example 2.6) and with Fig 3.11's rules for the host sp:
    both give the bigraphs B1, B2, B3 of Fig 2.7."""
    K = city_model.signature
    expected = [parse_term(t, K) for t in (B1, B2, B3)]
    B = city_model.agent
    abstract = []
    moves = [
        ("MOVE", {"street2", "sp", "street1"}),
        ("MOVE", {"street1", "sp", "street3"}),
        ("CONNECT", {"sp", "wlan0"}),
    ]
    for call, target in moves:
        rule = city_model.instantiate(call, B)
        chosen = [o for o in occurrences(B, rule.redex, rule.literal) if set(o.nodes.values()) == target]
        assert len(chosen) == 1
        B = react(B, rule, chosen[0])
        abstract.append(B)
    B = city_model.agent
    hosted = []
    for call in ["MOVE_HOST_TO(street1)", "MOVE_HOST_TO(street3)", "CONNECT_HOST_TO(wlan0)"]:
        B = react(B, *only(city_model, call, B, host="sp"))
        hosted.append(B)
    assert abstract == expected == hosted
    assert str(hosted[-1]) == str(expected[-1])


def test_fig_3_11_connect_needs_the_hotspot_beside_the_host(city_model):
    rule = city_model.instantiate("CONNECT_HOST_TO(wlan0)", host="sp")
    assert list(occurrences(city_model.agent, rule.redex, rule.literal)) == []  # sp is in street2


def test_example_2_7_querying_the_street_map_around_sp(city_model, city):
    def observe(q: str, B) -> str:
        return str(interpret(parse_query(q), B, "sp"))

    assert observe("HOST", city) == "sp:Smart[e].$0"
    assert observe("PARENT(HOST)", city) == "street2:Street[road].$0"
    assert observe("CHILDREN(PARENT(HOST))", city) == "sp:Smart[e].$0"
    # Fig 2.8: at street1 (the observation Example 3.5 takes) the photo holds the buildings
    at_street1 = react(city, *only(city_model, "MOVE_HOST_TO(street1)", city, host="sp"))
    assert observe("CHILDREN(PARENT(HOST))", at_street1) == "build2:Building.$0 | build3:Building.$1 | sp:Smart[e].$2"


def test_example_2_8_the_nodes_linked_to_srv(city):
    observed = interpret(parse_query("LINKED_TO(HOST)"), city, "srv")
    assert set(observed.nodes) == {"wlan0", "wlan1", "wlan2"}
    assert (observed.sites, observed.inner) == (3, {}) and (observed.regions, observed.outer) == (3, {"network"})
    assert all(observed.control_name(v) == "Wlan" and observed.ports(v) == ("network",) for v in observed.nodes)
    assert sorted(observed.parent(v).index for v in observed.nodes) == [0, 1, 2]
    assert sorted(observed.site_parent(j) for j in range(3)) == ["wlan0", "wlan1", "wlan2"]


def test_example_2_9_a_controller_may_move_its_own_host(city_model, city):
    rule, occurrence = only(city_model, "MOVE_HOST_TO(street1)", city, host="sp")
    host_only = Locality([parse_query("HOST")])
    verdict = host_only.check(rule, occurrence, city, "sp")
    assert verdict.holds and verdict.reason == "MOVE_HOST_TO(street1) changes sp, all observed by HOST at sp"
    # but a controller hosted elsewhere may not move sp
    verdict = host_only.check(rule, occurrence, city, "street1")
    assert not verdict.holds and "HOST at street1 does not observe sp" in verdict.reason
    # and street5 is not adjacent: "a can move to any street except street5" (Example 3.9)
    rule = city_model.instantiate("MOVE_HOST_TO(street5)", host="sp")
    assert list(occurrences(city, rule.redex, rule.literal)) == []


GRABBER = read_model(
    "%active Room : 0; %active Bag : 0; %active Token : 0;"
    "%rule GRAB(t) HOST.$0 | t -> HOST.($0 | t);"
    "room:Room.(bag0:Bag | t0:Token) | hall:Room.t1:Token;"
)


def test_example_2_10_a_vehicle_may_collect_the_tokens_beside_it():
    B = GRABBER.agent
    rule, occurrence = only(GRABBER, "GRAB(t0)", B, host="bag0")
    assert changed_places(rule, occurrence) == {"t0"}
    assert not Locality([parse_query("HOST")]).check(rule, occurrence, B, "bag0").holds
    both = Locality([parse_query("HOST"), parse_query("CHILDREN(PARENT(HOST))")])
    assert both.check(rule, occurrence, B, "bag0").holds
    # t1 is in another room: GRAB(t1) has no occurrence at all (the redex asks for a sibling)
    rule = GRABBER.instantiate("GRAB(t1)", host="bag0")
    assert list(occurrences(B, rule.redex, rule.literal)) == []


def test_remark_3_4_default_locality_asks_the_host_to_be_in_the_redex(city_model, city):
    rule = city_model.instantiate("MOVE", city)
    first = next(occurrences(city, rule.redex, rule.literal))
    assert Locality().check(rule, first, city, "sp").holds
    assert not Locality().check(rule, first, city, "srv").holds


@pytest.mark.parametrize("query, local", [("HOST", True), ("PARENT(HOST)", False), ("CHILDREN(PARENT(HOST))", True)])
def test_connect_changes_only_the_host(city_model, query, local):
    B = react(city_model.agent, *only(city_model, "MOVE_HOST_TO(street3)", host="sp"))
    rule, occurrence = only(city_model, "CONNECT_HOST_TO(wlan0)", B, host="sp")
    assert changed_places(rule, occurrence) == {"sp"}
    assert Locality([parse_query(query)]).check(rule, occurrence, B, "sp").holds is local
