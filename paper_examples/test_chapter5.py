"""Chapter 5 of the thesis: the logical-space semantics over a real physical model.
Example 5.4's execution (Fig 5.5) with Table 5.1's physical side, the rules' premises
and their refusals, ⟨sense⟩ bringing L back in line with P (D12, Lemma 5.2)."""

from __future__ import annotations

from dataclasses import replace

import pytest

from checker.cli.explore import explore_system
from conftest import paper_system, read_as, replay
from semantics.bigactors.executions import explain, successors
from semantics.errors import SourceError
from semantics.logical_space.physical import EnvironmentEvent
from semantics.logical_space.spatial import logical_relations
from semantics.transitions import StateProperty
from specs.language import read_spec

FIG_5_5 = [
    "⟨req_ctr : uav, control(MOVE_HOST_TO(searchArea0))⟩",
    "⟨actuate : CTR(uav, MOVE_HOST_TO(searchArea0))⟩",
    "⟨env : spill⟩",
    "⟨req_obs : uav, observe(CHILDREN(PARENT(HOST)))⟩",
    "⟨sense : OBS(uav, CHILDREN(PARENT(HOST)))⟩",
    "⟨rcv_obs : uav, react(obs)⟩",
    "⟨fun : uav⟩",
    "⟨req_ctr : uav, control(MOVE_HOST_TO(oilSpill0))⟩",
    "⟨actuate : CTR(uav, MOVE_HOST_TO(oilSpill0))⟩",
]


@pytest.mark.parametrize("actuate", ["exists", "centroid"])
def test_example_5_4_the_execution_of_fig_5_5(actuate):
    """Under both readings of ⟨actuate⟩'s P′ (Eq 5.8): the same labels, the same four
    moments of Table 5.1 — P′ is left to the premises, which both meet."""
    system = read_as(paper_system("ex5_4_oil_spill.bas"), actuate=actuate)
    execution = replay(system, FIG_5_5)
    assert [str(label) for label in execution.labels] == FIG_5_5
    configurations = execution.configurations
    # every configuration of the execution is consistent (Def 5.4)
    assert all(c.structure.is_consistent() for c in configurations)
    # the four moments of Table 5.1: uav0 physically in shore, then the search area, then the spill
    t = [configurations[0], configurations[2], configurations[3], configurations[9]]
    assert [c.physical.parent("uav0") for c in t] == ["shore", "searchArea0", "searchArea0", "oilSpill0"]
    assert [c.bigraph.parent("uav0") for c in t] == ["shore", "searchArea0", "searchArea0", "oilSpill0"]
    # oilSpill0: no polygon at t0 and t1, one from t2 (the environment); β gives it at the sense step
    assert [c.physical.location("oilSpill0") is not None for c in t] == [False, False, True, True]
    assert "oilSpill0" not in dict(configurations[4].beta) and dict(configurations[5].beta)["oilSpill0"] == "oilSpill0"
    # the UAV is put at the centroid of where it is sent (D13), or at the nearest place
    # inside it (exists): nearer than the centroid, from where it was
    area = configurations[0].physical.location("searchArea0").centroid
    (start,), (placed,) = (configurations[k].physical.location("uav0").coordinates for k in (0, 2))
    if actuate == "centroid":
        assert placed == area
    else:
        assert _l1(start, placed) < _l1(start, area)
    assert configurations[-1].is_terminal()


def _l1(p, q) -> float:
    return abs(p[0] - q[0]) + abs(p[1] - q[1])


def test_example_5_4_every_interleaving_is_safe_and_ends():
    system = paper_system("ex5_4_oil_spill.bas")
    space, found = explore_system(system, ["progress", "terminates"], keep_edges=True)
    assert {v.name: v.verdict for v in found} == {"progress": "holds", "terminates": "holds"}
    ends = [space.configurations[k] for k in space.terminal]
    # the UAV ends on the spill, logically, unless it looked before it had left the shore
    # (then it saw only itself); physically too, unless the spill had no polygon yet
    assert {c.bigraph.parent("uav0") for c in ends} == {"oilSpill0", "searchArea0"}
    assert {(c.bigraph.parent("uav0"), c.physical.parent("uav0")) for c in ends} == {
        ("oilSpill0", "oilSpill0"),
        ("oilSpill0", "searchArea0"),
        ("searchArea0", "searchArea0"),
    }
    assert all(c.structure.is_consistent() for c in space.configurations)


NESTED = """
semantics logical-space;
model {
  %active Loc : 0; %active Uav : 2;
  %rule MOVE_HOST_TO(loc) HOST.$0 || loc.$1 -> nil || loc.(HOST.$0 | $1);
  %rule LAND(from, to) from.(HOST.$0 | $1) || to.$2 -> from.$1 || to.(HOST.$0 | $2);
  nil;
}
bigraph { searchArea0:Loc.(uav0:Uav[3G,ais0] | island:Loc) | shore:Loc }
physical {
  searchArea0: polygon (37.04, -8.59), (37.04, -8.79), (36.94, -8.79), (36.94, -8.59);
  island: circle (36.99, -8.69) radius 0.01;
  shore: polygon (37.17, -8.61), (37.17, -8.56), (37.11, -8.56), (37.11, -8.61);
  uav0: point (37.15, -8.58);
}
environment { drift: move uav0 to (37.0, -8.62); }
bigactor uav hosted_at uav0 { BODY }
"""


def spatial(body: str):
    return read_spec(NESTED.replace("BODY", body), "t.bas")


def test_actuate_waits_when_a_physical_premise_fails():
    """uav0 is physically on the shore while L has it in the search area (inconsistent):
    landing it from the search area is logically executable (R ⊆L L) but not
    physically (P_R ⊆P P fails, Def 5.13), and the refusal says so."""
    system = spatial("control(LAND(searchArea0, shore));")
    c = system.initial()
    assert c.structure.inconsistencies() == [
        "parent: uav0 is in searchArea0 in the logical model, but β(uav0) = uav0 lies in shore, not in β(searchArea0) = searchArea0"
    ]
    waiting = next(t.target for t in successors(system, c) if t.label.rule == "req_ctr")
    assert [t.label.rule for t in successors(system, waiting)] == ["env"]  # the drift; no actuate
    (why,) = [r for r in explain(system, waiting) if r.rule == "actuate"]
    assert why.premise == "P_R ⊆P P" and why.reason == "uav0 is not in searchArea0"


ASHORE = NESTED.replace(
    "searchArea0:Loc.(uav0:Uav[3G,ais0] | island:Loc) | shore:Loc",
    "searchArea0:Loc.island:Loc | shore:Loc.uav0:Uav[3G,ais0]",
)


def test_the_centroid_can_land_in_a_nested_region_and_the_reactum_premise_fails():
    """D13's actuator (``actuate = centroid``) sends uav0 to searchArea0's centroid,
    which is inside the island: P_R′ ⊆P P′ fails (parent_P′(uav0) = island, not
    searchArea0).  As written (``exists``), some P′ meets the premise: z3 places uav0 in
    searchArea0 outside the island, and the request is actuated."""
    system = read_spec(ASHORE.replace("BODY", "control(MOVE_HOST_TO(searchArea0));"), "t.bas")
    c = system.initial()
    assert c.structure.is_consistent()
    waiting = successors(system, c)[0].target
    (why,) = [r for r in explain(read_as(system, actuate="centroid"), waiting) if r.rule == "actuate"]
    assert why.premise == "P_R′ ⊆P P′" and why.reason == "uav0 is not in searchArea0"
    (done,) = [t.target for t in successors(system, waiting) if t.label.rule == "actuate"]
    assert done.physical.parent("uav0") == "searchArea0" and done.structure.is_consistent()


def test_with_no_place_left_in_the_region_the_refusal_names_what_conflicts():
    """searchArea0 cut into two halves, each a smaller region: no point of it has
    searchArea0 as its smallest container, and z3's unsat core says so."""
    halves = ASHORE.replace("searchArea0:Loc.island:Loc", "searchArea0:Loc.(west:Loc | east:Loc)").replace(
        "island: circle (36.99, -8.69) radius 0.01;",
        "west: polygon (37.04, -8.69), (37.04, -8.79), (36.94, -8.79), (36.94, -8.69);\n"
        "  east: polygon (37.04, -8.59), (37.04, -8.69), (36.94, -8.69), (36.94, -8.59);",
    )
    system = read_spec(halves.replace("BODY", "control(MOVE_HOST_TO(searchArea0));"), "t.bas")
    assert system.initial().structure.is_consistent()
    waiting = successors(system, system.initial())[0].target
    (why,) = [r for r in explain(system, waiting) if r.rule == "actuate"]
    assert why.premise == "P_R′ ⊆P P′ for some P′"
    assert why.reason.startswith("no place for uav0 inside searchArea0 outside east, west")


def test_sense_brings_the_observed_part_of_l_in_line_with_p():
    """D12 and Lemma 5.2: after an environment event moves uav0 physically, an
    observation makes L agree with P for what was observed, and the structure is then
    locally consistent with respect to the observation."""
    system = spatial("observe(HOST); ready(here);")
    c = system.initial()
    drifted = next(t.target for t in successors(system, c) if str(t.label) == "⟨env : drift⟩")
    assert drifted.physical.parent("uav0") == "searchArea0"  # now where L has it
    # from the initial configuration (uav0 physically ashore), sensing moves it ashore in L
    asked = next(t.target for t in successors(system, c) if t.label.rule == "req_obs")
    sensed = next(t.target for t in successors(system, asked) if t.label.rule == "sense")
    assert sensed.bigraph.parent("uav0") == "shore" and sensed.structure.is_consistent()
    observation = sensed.requests[-1].command.value
    assert sensed.structure.is_locally_consistent(logical_relations(observation))


def test_environment_events_change_only_p():
    event = EnvironmentEvent("gone", "remove", target="uav0")
    system = paper_system("ex5_4_oil_spill.bas")
    P = system.initial().physical
    assert event.apply(P).location("uav0") is None and P.location("uav0") is not None
    with pytest.raises(ValueError, match="nowhere is not in the physical model"):
        EnvironmentEvent("x", "move", target="nowhere", to=(0, 0)).apply(P)


@pytest.mark.parametrize(
    "physical, message",
    [
        ("p: polygon (0, 0), (1, 1);", "location p: a polygon needs at least 3 vertices, not 2"),
        ("c: circle (0, 0) radius 0;", "location c: a circle needs a positive radius"),
    ],
)
def test_a_bad_physical_model_is_refused_where_it_is_written(physical, message):
    text = f'semantics logical-space;\nmodel "fig4_17_oil_spill.bgm";\nphysical {{\n  {physical}\n}}\n'
    from pathlib import Path

    with pytest.raises(SourceError) as refused:
        read_spec(text, "t.bas", base=Path("paper_examples"))
    assert str(refused.value) == f"t.bas:4:3: {message}"


def test_beta_names_what_it_interprets():
    from pathlib import Path

    text = (
        'semantics logical-space;\nmodel "fig4_17_oil_spill.bgm";\nphysical { x: point (0, 0); }\n'
        "beta { nowhere -> x; }\n"
    )
    with pytest.raises(SourceError, match="beta: nowhere is neither a node nor a link name of the initial bigraph"):
        read_spec(text, "t.bas", base=Path("paper_examples"))


def test_logical_space_traces_are_checked_complete_and_partial(tmp_path):
    """The trace format's logical-space events (TRACE_FORMAT.md): a run is accepted; with
    its req_obs, req_ctr, rcv_obs and fun steps left out it is accepted as a partial
    trace, the missing steps inserted; a wrong reaction is rejected, saying why."""
    import io
    import json

    from checker.cli.main import main

    spec = "paper_examples/ex5_4_oil_spill.bas"
    trace = tmp_path / "run.jsonl"
    main(["run", spec, "--seed", "3", "--trace-out", str(trace)], stdout=io.StringIO())
    out = io.StringIO()
    assert main(["check-trace", spec, str(trace)], stdout=out) == 0
    assert "fields the format does not define" not in out.getvalue()
    lines = [json.loads(line) for line in trace.read_text().splitlines()]
    partial = tmp_path / "partial.jsonl"
    kept = [{**lines[0], "complete": False}] + [e for e in lines[1:] if e["rule"] in ("actuate", "sense", "env")]
    partial.write_text("".join(json.dumps(e) + "\n" for e in kept))
    out = io.StringIO()
    assert main(["check-trace", spec, str(partial), "--max-inserted", "4"], stdout=out) == 0
    assert out.getvalue().count("(inserted)") == len(lines) - len(kept)
    wrong = tmp_path / "wrong.jsonl"
    bad = [e if e.get("rule") != "actuate" else {**e, "reaction": "MOVE_HOST_TO(shore)"} for e in lines]
    wrong.write_text("".join(json.dumps(e) + "\n" for e in bad))
    out = io.StringIO()
    assert main(["check-trace", spec, str(wrong)], stdout=out) == 1
    assert "the event's reaction is MOVE_HOST_TO(shore), this step's MOVE_HOST_TO(searchArea0)" in out.getvalue()


def test_diff_shows_what_changed_in_p_and_beta():
    import io

    from checker.cli.main import main

    script = "step req_ctr\nstep actuate\ndiff\nstep env\nstep req_obs\nstep sense\ndiff\n"
    out = io.StringIO()
    argv = ["repl", "paper_examples/ex5_4_oil_spill.bas", "--reading", "actuate=centroid"]
    assert main(argv, stdout=out, stderr=out, stdin=io.StringIO(script)) == 0
    text = out.getvalue()
    assert (
        "    P: uav0 moved to (36.99, -8.69) (was (37.15, -8.58))\n    P: uav0 is in searchArea0 (was in shore)\n"
        in text
    )
    assert "    β: oilSpill0 ↦ oilSpill0 (new)\n" in text


def test_example_5_6_the_inconsistent_structure_and_the_observation_that_mends_it():
    system = paper_system("ex5_6_inconsistent.bas")
    c = system.initial()
    assert c.structure.inconsistencies() == [
        "parent: uav0 is in shore in the logical model, but β(uav0) = uav0 lies in searchArea0, not in β(shore) = shore"
    ]
    execution = replay(system, ["⟨req_obs : uav", "⟨sense : OBS(uav, CHILDREN(PARENT(HOST)))", "⟨rcv_obs : uav"])
    end = execution.last
    assert end.bigraph.parent("uav0") == "searchArea0" and end.structure.is_consistent()
    assert str(end.actor("uav").environment["where"]) == "uav0:Uav[3G,ais0].$0"


@pytest.mark.parametrize("spec", ["ex5_4_oil_spill.bas", "ex5_6_inconsistent.bas"])
def test_lemmas_5_2_and_5_3_hold_on_every_step(spec):
    _, found = explore_system(paper_system(spec), ["lemmas", "consistency"])
    verdicts = {v.name: v.verdict for v in found}
    assert verdicts["lemmas"] == "holds"
    assert verdicts["consistency"] == ("holds" if spec == "ex5_4_oil_spill.bas" else "violated")  # 5.6 at c0


def test_example_5_5_the_handover_and_the_failed_one():
    system = paper_system("ex5_5_handover.bas")
    c0 = system.initial()
    assert c0.structure.is_consistent() and "ch1" not in dict(c0.beta)  # ch1: no physical interpretation yet
    switched = replay(
        system, ["⟨fun : bob⟩", "⟨req_obs : bob", "⟨env : alice_switches⟩", "⟨env : uav_on_channel1⟩"]
    ).last
    # physically on channel 1, logically still under Alice (on ch0): L and P disagree until Bob looks
    assert switched.bigraph.ports("uav0") == ("ch0",)
    assert switched.structure.inconsistencies() == [
        "linking: uav0 is on ch0 in the logical model, but β(ch0) = ch0 does not join β(uav0) = uav0"
    ]
    execution = replay(
        system,
        [
            "⟨fun : bob⟩",
            "⟨req_obs : bob",
            "⟨env : alice_switches⟩",
            "⟨env : uav_on_channel1⟩",
            "⟨sense : OBS(bob, LINKED_TO(HOST))⟩",
            "⟨rcv_obs : bob",
            "⟨fun : bob⟩",
            "⟨fun : bob⟩",
            "⟨fun : bob⟩",
        ],
    )
    done = execution.last
    assert done.bigraph.ports("uav0") == ("ch1",) and dict(done.beta)["ch1"] == "ch1"
    assert done.structure.is_consistent() and execution.steps[-1].output == '"handover successful"'
    # the failed hand-over: the UAV returns to channel 0 and nothing changed, logically or physically
    failed = replay(system, ["⟨env : alice_switches⟩", "⟨env : timeout⟩"]).last
    assert failed.physical == c0.physical and failed.bigraph == c0.bigraph


@pytest.mark.parametrize("spec", ["ex5_4_oil_spill.bas", "ex5_5_handover.bas", "ex5_6_inconsistent.bas"])
def test_theorems_5_1_and_5_2_hold_in_every_reachable_configuration(spec):
    space, found = explore_system(paper_system(spec), ["thm5.1", "thm5.2"])
    assert space.complete and {v.name: v.verdict for v in found} == {"thm5.1": "holds", "thm5.2": "holds"}


def test_a_theorem_check_reports_a_counterexample_when_the_conclusion_fails(monkeypatch):
    """The check is not vacuous: with local consistency made to fail, Thm 5.2's check
    finds the pending request that breaks it, at the shortest depth."""
    from semantics.logical_space.spatial import SpatialStructure

    monkeypatch.setattr(SpatialStructure, "is_locally_consistent", lambda self, part: False)
    _, found = explore_system(paper_system("ex5_4_oil_spill.bas"), ["thm5.2"])
    (v,) = found
    assert v.verdict == "violated" and [str(t.label) for t in v.counterexample] == [
        "⟨req_ctr : uav, control(MOVE_HOST_TO(searchArea0))⟩"
    ]
    assert v.reason.startswith("Theorem 5.2 fails for (uav, control(MOVE_HOST_TO(searchArea0)))")


def test_theorem_5_4_holds_under_its_hypotheses_and_they_matter():
    from checker.engine.explore import explore
    from checker.engine.spatial_properties import actuatable
    from checker.engine.theorems import check_theorem
    from semantics.bigactors.executions import BigActorSystem

    system = paper_system("ex5_4_oil_spill.bas")
    report = check_theorem("5.4", system)
    assert report.verdict == "holds" and report.initial == [("S0 is consistent", True)]
    assert report.hypotheses == ["partitioning control", "unobtrusive environment", "S0 consistent"]
    # an environment that removes the search area while the UAV is asked to go there is
    # obtrusive (Def 5.14): those executions are cut …
    gone = EnvironmentEvent("erase", "remove", target="searchArea0")
    obtrusive = replace(system, environment=system.environment + (gone,))
    report = check_theorem("5.4", obtrusive)
    assert report.space.pruned["unobtrusive environment"] > 0
    # … but Def 5.14 speaks of a pending request: removing the area *before* the UAV asks
    # to go there is unobtrusive by the definition, and then the request can never be
    # actuated.  Read with Def 5.14 as written, the theorem is false for this system (its
    # proof assumes the environment unobtrusive with respect to R from c0 on).
    assert report.verdict == "violated"
    assert [str(t.label) for t in report.conclusion.counterexample] == [
        "⟨env : erase⟩",
        "⟨req_ctr : uav, control(MOVE_HOST_TO(searchArea0))⟩",
    ]
    assert report.conclusion.reason == (
        "(uav, control(MOVE_HOST_TO(searchArea0))) cannot be actuated: searchArea0 is not in the model"
    )
    # and the hypothesis matters: without it, the request pending when the area goes is stuck too
    space = explore(
        BigActorSystem(obtrusive),
        state_checks=[StateProperty("actuatable", actuatable(obtrusive))],
        goals=frozenset({"actuatable"}),
        stop_early=False,
    )
    assert space.violations["actuatable"].reason.startswith(
        "(uav, control(MOVE_HOST_TO(searchArea0))) cannot be actuated"
    )


def test_theorem_5_4_is_vacuous_without_control_and_refused_for_bigactor_specs():
    import io

    from checker.cli.main import main

    out = io.StringIO()
    assert main(["explore", "paper_examples/ex5_5_handover.bas", "--theorem", "5.4"], stdout=out) == 3
    assert "WARNING: vacuous — no agent makes a control request" in out.getvalue()
    err = io.StringIO()
    assert (
        main(["explore", "paper_examples/ex3_11_grabbers.bas", "--theorem", "5.4"], stdout=io.StringIO(), stderr=err)
        == 2
    )
    assert "Theorem 5.4 is about logical-space specs" in err.getvalue()


def test_theorem_5_3_finds_the_trajectory_and_says_when_there_is_none():
    from checker.engine.theorems import check_theorem

    report = check_theorem("5.3", paper_system("ex5_4_oil_spill.bas"))
    assert report.verdict == "holds"
    (to_spill, to_area) = report.details
    assert to_area == (
        "uav's MOVE_HOST_TO(searchArea0): requested and actuated in 2 steps: "
        "⟨req_ctr : uav, control(MOVE_HOST_TO(searchArea0))⟩; ⟨actuate : CTR(uav, MOVE_HOST_TO(searchArea0))⟩"
    )
    assert to_spill.startswith("uav's MOVE_HOST_TO(oilSpill0): requested and actuated in 8 steps: ")
    assert "⟨sense : OBS(uav, CHILDREN(PARENT(HOST)))⟩" in to_spill  # it observes, then controls
    # a request whose reactum premise can never hold under D13's actuator (the centroid
    # lands in the island), and does, as written: some P′ meets it
    system = read_spec(
        ASHORE.replace("BODY", "control(MOVE_HOST_TO(searchArea0));").replace(
            "environment { drift: move uav0 to (37.0, -8.62); }", ""
        ),
        "t.bas",
    )
    assert check_theorem("5.3", system).verdict == "holds"
    report = check_theorem("5.3", read_as(system, actuate="centroid"))
    assert report.verdict == "violated"
    assert report.conclusion.reason == "no execution actuates uav's MOVE_HOST_TO(searchArea0)"
