"""Spatial structures (thesis §5.3–5.5): physical models with real geometry, consistency
(Def 5.4) and its failures in words, containment (Defs 5.5, 5.6), local consistency
(Def 5.7), the canonical interpretation (Def 5.11), Lemma 5.1 as a law.

The coordinates are Example 5.3's and Table 5.1's, (latitude, longitude).  Table 5.1
elides oilSpill0's polygon ("(36.99, −8.63), (36.98, −8.60), …, (36.99, −8.67)"); it is
completed here with two vertices to the south so that it holds uav0's position at t3,
(36.97, −8.64), as Fig 5.5 shows the UAV over the spill.
"""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from semantics.bigraphs.signature import Control, Signature
from semantics.bigraphs.terms import parse_term
from semantics.logical_space.physical import Connection, Location, PhysicalModel
from semantics.logical_space.spatial import Relations, SpatialStructure, logical_relations, physical_relations

SIGNATURE = Signature([Control("Loc", 0), Control("Uav", 0), Control("CS", 1), Control("Drone", 1)])

SEARCH_AREA = Location("searchArea0", "polygon", ((37.04, -8.59), (37.04, -8.79), (36.94, -8.79), (36.94, -8.59)))
SHORE = Location("shore", "polygon", ((37.17, -8.61), (37.17, -8.56), (37.11, -8.56), (37.11, -8.61)))
OIL_SPILL = Location(
    "oilSpill0", "polygon", ((36.99, -8.63), (36.98, -8.60), (36.96, -8.61), (36.96, -8.66), (36.99, -8.67))
)
UAV = {"t0": (37.15, -8.58), "t1": (37.01, -8.62), "t2": (37.01, -8.62), "t3": (36.97, -8.64)}


def table_5_1(t: str) -> PhysicalModel:
    """The physical model at t0…t3 (Table 5.1): oilSpill0 has a polygon from t2 on."""
    places = [SEARCH_AREA, SHORE, Location("uav0", "point", (UAV[t],))]
    return PhysicalModel.make(places + ([OIL_SPILL] if t in ("t2", "t3") else []))


# The logical side of Fig 5.5 (its drawing is lost; read from Example 5.4's prose): uav0
# starts in shore, moves to searchArea0, then onto oilSpill0, which is in searchArea0 all along.
FIG_5_5 = {
    "t0": "shore:Loc.uav0:Uav | searchArea0:Loc.oilSpill0:Loc",
    "t1": "shore:Loc | searchArea0:Loc.(oilSpill0:Loc | uav0:Uav)",
    "t2": "shore:Loc | searchArea0:Loc.(oilSpill0:Loc | uav0:Uav)",
    "t3": "shore:Loc | searchArea0:Loc.oilSpill0:Loc.uav0:Uav",
}


def structure(t: str, logical: str | None = None) -> SpatialStructure:
    P = table_5_1(t)
    L = parse_term(logical or FIG_5_5[t], SIGNATURE)
    beta = {n: n for n in logical_relations(L).domain if n in P.domain}  # footnote 4: same names
    return SpatialStructure.make(L, P, beta)


@pytest.mark.parametrize("t", ["t0", "t1", "t2", "t3"])
def test_example_5_4_every_step_of_fig_5_5_is_consistent(t):
    S = structure(t)
    assert S.inconsistencies() == [] and S.is_consistent()


def test_example_5_4_uav0_s_physical_parent_changes_and_oil_spill0_gets_its_polygon():
    parents = [table_5_1(t).parent("uav0") for t in ("t0", "t1", "t2", "t3")]
    assert parents == ["shore", "searchArea0", "searchArea0", "oilSpill0"]
    # β0(oilSpill0) is undefined, β0(searchArea0) is defined; from t2 oilSpill0 has one
    assert (
        "oilSpill0" not in structure("t0").interpretation
        and structure("t0").interpretation["searchArea0"] == "searchArea0"
    )
    assert structure("t2").interpretation["oilSpill0"] == "oilSpill0"
    assert table_5_1("t2").parent("oilSpill0") == "searchArea0"


def test_example_5_6_an_inconsistent_structure_says_which_relation_and_locations():
    S = structure("t1", "shore:Loc.uav0:Uav | searchArea0:Loc.oilSpill0:Loc")
    assert S.inconsistencies() == [
        "parent: uav0 is in shore in the logical model, but β(uav0) = uav0 lies in searchArea0, not in β(shore) = shore"
    ]
    assert not S.is_consistent()
    # still locally consistent with respect to the part that does not involve uav0 (Def 5.7)
    assert S.is_locally_consistent(parse_term("searchArea0:Loc.oilSpill0:Loc", SIGNATURE))
    assert not S.is_locally_consistent(parse_term("shore:Loc.uav0:Uav", SIGNATURE))


def test_linking_is_interpreted_by_connections():
    """Example 5.5's channels as connections: ch0 joins csA and uav0; ch1 is not yet interpreted."""
    P = PhysicalModel.make(
        [SEARCH_AREA, SHORE, Location("csA", "point", ((37.14, -8.57),)), Location("uav0", "point", (UAV["t1"],))],
        [Connection("channel0", frozenset({"csA", "uav0"}))],
    )
    L = parse_term("shore:Loc.csA:CS[ch0] | searchArea0:Loc.uav0:Drone[ch0] | csB:CS[ch1]", SIGNATURE)
    beta = {"csA": "csA", "uav0": "uav0", "shore": "shore", "searchArea0": "searchArea0", "ch0": "channel0"}
    assert SpatialStructure.make(L, P, beta).is_consistent()
    moved = parse_term("shore:Loc.csA:CS[ch0] | searchArea0:Loc.uav0:Drone[ch1] | csB:CS[ch1]", SIGNATURE)
    assert SpatialStructure.make(moved, P, beta).is_consistent()  # ch1 has no β yet: vacuous
    # channel1 comes up joining only csA: uav0 on ch1 is then inconsistent
    up = P.with_connection(Connection("channel1", frozenset({"csA"})))
    assert SpatialStructure.make(moved, up, {**beta, "ch1": "channel1"}).inconsistencies() == [
        "linking: uav0 is on ch1 in the logical model, but β(ch1) = channel1 does not join β(uav0) = uav0",
    ]


def test_parent_p_is_the_smallest_region_that_totally_contains():
    inner = Location("inner", "circle", ((37.0, -8.7),), radius=0.01)
    corner = Location("corner", "point", ((37.04, -8.59),))  # a vertex of searchArea0: not inside it
    here = Location("here", "point", ((37.0, -8.7),))
    P = PhysicalModel.make([SEARCH_AREA, inner, corner, here])
    assert P.parent("here") == "inner" and P.parent("inner") == "searchArea0"
    assert P.parent("corner") is None and P.parent("searchArea0") is None
    assert P.overlaps == []
    crossing = Location("crossing", "polygon", ((37.03, -8.6), (37.13, -8.6), (37.13, -8.5), (37.03, -8.5)))
    assert PhysicalModel.make([SEARCH_AREA, SHORE, crossing]).overlaps == [
        ("crossing", "searchArea0"),
        ("crossing", "shore"),
    ]


def test_bad_locations_are_refused():
    with pytest.raises(ValueError, match="a polygon needs at least 3 vertices"):
        Location("p", "polygon", ((0, 0), (1, 1)))
    with pytest.raises(ValueError, match="the polygon crosses itself"):
        Location("bow", "polygon", ((0, 0), (1, 1), (1, 0), (0, 1)))
    with pytest.raises(ValueError, match="named twice"):
        PhysicalModel.make([SHORE, SHORE])
    with pytest.raises(ValueError, match="connections list nowhere"):
        PhysicalModel.make([SHORE], [Connection("c", frozenset({"nowhere"}))])


def test_canonical_interpretation_and_executability():
    S = structure("t1")
    redex = parse_term("searchArea0:Loc.uav0:Uav", SIGNATURE)
    assert S.logically_executable(redex) and S.physically_executable(redex)
    assert S.canonical(redex).parent == frozenset({("uav0", "searchArea0")})
    # a redex that asks for uav0 in shore is neither (Defs 5.12, 5.13)
    wrong = parse_term("shore:Loc.uav0:Uav", SIGNATURE)
    assert not S.logically_executable(wrong) and not S.physically_executable(wrong)


def sub_relations(R: Relations):
    """Every sub-model of R: a subset of its pairs, with their names (and maybe more names)."""
    pairs = sorted(R.parent) + sorted(R.linking)
    return st.tuples(
        st.sets(st.sampled_from(pairs)) if pairs else st.just(set()), st.sets(st.sampled_from(sorted(R.domain)))
    ).map(
        lambda chosen: Relations(
            frozenset(chosen[1]) | frozenset(n for p in chosen[0] for n in p),
            frozenset(p for p in chosen[0] if p in R.parent),
            frozenset(p for p in chosen[0] if p in R.linking),
        )
    )


@given(
    st.sampled_from(["t0", "t1", "t2", "t3"]).flatmap(
        lambda t: st.tuples(st.just(t), sub_relations(logical_relations(structure(t).logical)))
    )
)
def test_lemma_5_1_a_logically_executable_redex_of_a_consistent_structure_is_physically_executable(case):
    """Lemma 5.1 (and Thm 5.1): S consistent and R ⊆L L ⇒ P_R ⊆P P."""
    t, R = case
    S = structure(t)
    assert S.is_consistent() and R <= logical_relations(S.logical)
    assert S.canonical(R) <= physical_relations(S.physical)
    assert S.is_locally_consistent(R)  # Cor 5.1's hypothesis follows too


def test_the_bigraph_driver_induces_a_consistent_logical_model():
    """§6.4: from P alone, the bigraph (parents from parent_P, a link per connection) and β."""
    from semantics.logical_space.spatial import induced_bigraph

    P = table_5_1("t3").with_connection(Connection("ais", frozenset({"uav0"})))
    L, beta = induced_bigraph(P, {"searchArea0": "Loc", "shore": "Loc", "oilSpill0": "Loc", "uav0": "Drone"}, SIGNATURE)
    assert L == parse_term("shore:Loc | searchArea0:Loc.oilSpill0:Loc.uav0:Drone[ais]", SIGNATURE)
    assert SpatialStructure.make(L, P, beta).is_consistent()
    with pytest.raises(ValueError, match="no control for uav0"):
        induced_bigraph(P, {"searchArea0": "Loc", "shore": "Loc", "oilSpill0": "Loc"}, SIGNATURE)
