"""The programs of chapters 5 and 6 — Fig 5.10's feedback controller and the field
test's bigActors of Figs 6.15 and 6.16 — as specs over the BigActor semantics (their
logical-space side, the physical model, is not here): what the thesis says of them,
asserted over every interleaving."""

from __future__ import annotations

from dataclasses import replace

from checker.exploration import Bounds, explore
from checker.explore_command import explore_system
from checker.monitors import FCFS
from checker.theorems import check_theorem
from checker.transition_systems import BigActorSystem
from conftest import paper_system
from semantics.executions import explain
from semantics.terms import parse_term


def verdicts(system, names, schedule="any"):
    space, found = explore_system(system, names, schedule=schedule, keep_edges=True)
    return space, {v.name: v.verdict for v in found}


def test_fig_5_10_is_a_feedback_controller_that_moves_only_on_what_it_saw():
    system = paper_system("fig5_10_feedback.bas")
    space, found = verdicts(system, ["progress", "feedback"], schedule="fcfs")
    assert found == {"progress": "holds", "feedback": "holds"}
    assert any(c.bigraph.parent("uav0") == "oilSpill0" for c in space.configurations)
    # Theorem 3.2's hypotheses hold (one feedback bigActor, FCFS, η = μ = ∅) and so does its conclusion
    assert check_theorem("3.2", system).verdict == "holds"
    # "executes MOVE_HOST_TO(oilSpill0) only if it observes oilSpill0": elsewhere, it never moves
    far = parse_term("searchArea0:Loc.uav0:Uav[3G,ais0] | airfield:Loc.oilSpill0:Loc", system.model.signature)
    blind = replace(system, model=replace(system.model, agent=far))
    space = explore(BigActorSystem(blind), restrict=[FCFS()], keep_edges=True)
    assert space.complete and "ctr" not in space.rules and "req" in space.rules


def test_fig_5_10_without_fcfs_piles_up_requests():
    """Feedback alone does not keep its requests executable (§5.4): without FCFS the
    controller observes again before its move is served, sees the spill again, and asks
    again; the requests of η grow without bound."""
    system = paper_system("fig5_10_feedback.bas")
    space, _ = explore_system(system, ["progress"], bounds=Bounds(max_states=300))
    assert not space.complete
    assert max(len(c.requests) for c in space.configurations) >= 4


def test_fig_6_15_the_tracker_ends_on_the_oil_spill():
    system = paper_system("fig6_15_track.bas")
    space, found = verdicts(system, ["progress"])
    assert found == {"progress": "holds"} and space.complete
    # the only configuration where nothing is left to do: uav0 on the spill, the tracker
    # waiting at its react for an observation nobody asked for (Def 3.9)
    (end,) = [space.configurations[k] for k in space.terminal]
    assert end.bigraph.parent("uav0") == "oilSpill0" and str(end.actor("tracker").next) == "ready(obs)"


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
    after = [c for c in space.configurations if controller(c) == "gcs0" and
             any(r.command.call == "HANDOVER(uav0, gcs1)" for r in c.requests if r.kind == "control")]
    assert after
    reasons = [r for r in explain(system, after[0]) if r.rule == "ctr"]
    assert reasons and all(r.premise.startswith("local(HANDOVER(uav0, gcs1)) at gcs2") for r in reasons)
    # what the station displays: uav0 while it is linked to gcs2, nothing afterwards
    printed = {t.output for t in _transitions(space) if t.output is not None}
    assert printed == {"uav0:Uav[c2].$0", "ε"}


def _transitions(space):
    from semantics.executions import successors

    for c in space.configurations:
        yield from successors(space.ts.system, c)
