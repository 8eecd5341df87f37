"""The programs of chapters 5 and 6 — Fig 5.10's feedback controller and the field
test's Fig 6.15 as logical-space specs, Fig 6.16 as a BigActor spec (it receives the
operator's messages, which Def 5.8's spatial agents cannot) — what the thesis says of
them, asserted over every interleaving."""

from __future__ import annotations

from dataclasses import replace

from checker.cli.explore import explore_system
from checker.engine.explore import Bounds, explore
from conftest import paper_system
from semantics.bigactors.executions import BigActorSystem, explain
from semantics.bigraphs.terms import parse_term


def verdicts(system, names, schedule="any"):
    space, found = explore_system(system, names, schedule=schedule, keep_edges=True)
    return space, {v.name: v.verdict for v in found}


def test_fig_5_10_is_a_feedback_controller_that_moves_only_on_what_it_saw():
    """Example 5.8, a spatial agent: every interleaving is safe and consistent, the move
    is made in some, and with the spill elsewhere it never moves."""
    system = paper_system("fig5_10_feedback.bas")
    space, found = verdicts(system, ["progress", "consistency", "lemmas"])
    assert found == {"progress": "holds", "consistency": "holds", "lemmas": "holds"}
    assert any(
        c.bigraph.parent("uav0") == "oilSpill0" and c.physical.parent("uav0") == "oilSpill0"
        for c in space.configurations
    )
    # η is a set (Def 5.9): observing again before the move is served asks for nothing new
    assert max(sum(r.kind == "control" for r in c.requests) for c in space.configurations) == 1
    # "executes MOVE_HOST_TO(oilSpill0) only if it observes oilSpill0": with the spill on
    # the shore (logically, and no polygon saying otherwise), it never moves
    far = parse_term("searchArea0:Loc.uav0:Uav[3G,ais0] | shore:Loc.oilSpill0:Loc", system.model.signature)
    blind = replace(
        system,
        model=replace(system.model, agent=far),
        physical=system.physical.without("oilSpill0"),
        beta=tuple(p for p in system.beta if p[0] != "oilSpill0"),
    )
    space = explore(BigActorSystem(blind), keep_edges=True)
    assert space.complete and "actuate" not in space.rules and "sense" in space.rules


def test_a_feedback_bigactor_without_fcfs_piles_up_requests():
    """Feedback alone does not keep requests executable (§5.4): in the BigActor
    semantics, whose η keeps every request, without FCFS the grabber of thm3_2_feedback.bas
    observes again before its grab is served, sees the token again and asks again; η
    grows without bound.  (Theorem 3.2, with FCFS, is checked in test_checking.py.)"""
    system = paper_system("thm3_2_feedback.bas")
    space, _ = explore_system(system, ["progress"], bounds=Bounds(max_states=300))
    assert not space.complete
    assert max(len(c.requests) for c in space.configurations) >= 4


def test_fig_6_15_the_tracker_ends_on_the_oil_spill():
    system = paper_system("fig6_15_track.bas")
    space, found = verdicts(system, ["progress", "consistency", "lemmas"])
    assert found == {"progress": "holds", "consistency": "holds", "lemmas": "holds"} and space.complete
    # where nothing is left to do, uav0 is logically on the spill, the tracker waiting at
    # its react for an observation nobody asked for; physically on it too once the spill
    # had its polygon when the UAV was sent there
    ends = [space.configurations[k] for k in space.terminal]
    assert ends and all(
        c.bigraph.parent("uav0") == "oilSpill0" and str(c.actor("tracker").next) == "ready(obs)" for c in ends
    )
    assert {c.physical.parent("uav0") for c in ends} == {"oilSpill0", "searchArea0"}


def test_fig_6_16_hands_uav0_over_and_loses_sight_of_it():
    system = paper_system("fig6_16_handover.bas")
    space, found = verdicts(system, ["progress"])
    assert found == {"progress": "holds"} and space.complete

    def controller(c) -> str:
        link = c.bigraph.ports("uav0")[0]
        return next(g for g in ("gcs0", "gcs1", "gcs2") if c.bigraph.ports(g)[0] == link)

    assert {controller(c) for c in space.configurations} == {"gcs0", "gcs1", "gcs2"}
    # once uav0 is handed over, gcs2 is no longer linked to it: the other hand-over is
    # not local to the station any more (D4), and waits for ever
    after = [
        c
        for c in space.configurations
        if controller(c) == "gcs0"
        and any(r.command.call == "HANDOVER(uav0, gcs1)" for r in c.requests if r.kind == "control")
    ]
    assert after
    reasons = [r for r in explain(system, after[0]) if r.rule == "ctr"]
    assert reasons and all(r.premise.startswith("local(HANDOVER(uav0, gcs1)) at gcs2") for r in reasons)
    # what the station displays: uav0 while it is linked to gcs2, nothing afterwards
    printed = {t.output for t in _transitions(space) if t.output is not None}
    assert printed == {"uav0:Uav[c2].$0", "ε"}


def _transitions(space):
    from semantics.bigactors.executions import successors

    for c in space.configurations:
        yield from successors(space.ts.system, c)
