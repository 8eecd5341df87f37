"""What the thesis claims of its examples about all executions (progress, feedback,
back-channelling, Theorems 3.1–3.4), decided by exploring every interleaving."""

from __future__ import annotations

from dataclasses import replace

import pytest

from checker.engine.explore import Bounds, explore
from checker.engine.properties import CHECK_MONITORS, verdicts
from checker.engine.theorems import check_theorem
from conftest import paper_system, read_as
from semantics.bigactors.executions import BigActorSystem


def check(system, *names, restrict=()):
    monitors = [CHECK_MONITORS[n].under(system.readings) for n in names if n in CHECK_MONITORS]
    space = explore(
        BigActorSystem(system),
        restrict=list(restrict),
        check=monitors,
        keep_edges="terminates" in names,
        goals=frozenset(n for n in names if n != "terminates"),
    )
    return space, {v.name: v for v in verdicts(space, list(names))}


def labels(verdict) -> list[str]:
    return [str(t.label) for t in verdict.counterexample]


def alone(system, actor: str):
    return replace(system, actors=tuple(a for a in system.actors if a.name == actor))


def test_example_3_10_progress_fails_at_the_grab_of_the_missing_token():
    """⟨nil, a⟩ leaves host unchanged (Fig 3.13: ⟨α, [E ⊢ nil]_a | host | …⟩ →
    ⟨α | host | …⟩), so the shortest unsafe execution is the thesis's: GRAB(t1) can
    never be served, for t1 does not exist."""
    system = paper_system("ex3_10_grabber.bas")
    _, found = check(system, "progress")
    v = found["progress"]
    assert v.verdict == "violated"
    assert labels(v) == [
        "⟨req : grabberBA, control(GRAB(t0))⟩",
        "⟨req : grabberBA, control(GRAB(t1))⟩",
        "⟨nil : grabberBA⟩",
        "⟨ctr : grabberBA, GRAB(t0)⟩",
    ]
    assert v.details == [
        "⟨ctr⟩ (grabberBA, control(GRAB(t1))) waits: “u = GRAB(t1) is a rule R → R'” does not hold — "
        "GRAB(t): t is t1, which is not a node of the bigraph (at "
        f"{system.model.source}:8:25)"
    ]


def test_example_3_10_under_d5_the_request_also_loses_its_host():
    """The former D5, now the reading nil = drop-host: the same execution, and the
    request has lost its host besides."""
    _, found = check(read_as(paper_system("ex3_10_grabber.bas"), nil="drop-host"), "progress")
    v = found["progress"]
    assert labels(v) == [
        "⟨req : grabberBA, control(GRAB(t0))⟩",
        "⟨req : grabberBA, control(GRAB(t1))⟩",
        "⟨nil : grabberBA⟩",
    ]
    assert any("t1 is not a node of the bigraph" in d for d in v.details)


def test_example_3_11_the_race_and_either_grabber_alone():
    system = paper_system("ex3_11_grabbers.bas")
    _, found = check(system, "progress")
    v = found["progress"]
    assert v.verdict == "violated"
    end = v.counterexample[-1].target
    assert {end.bigraph.parent("t1")} & {"bag0", "bag1"}  # one of them got t1 first
    stuck = v.details
    assert len(stuck) == 1 and "GRAB(t1)" in stuck[0] and "side by side" in stuck[0]
    for actor in ("grabberBA0", "grabberBA1"):
        _, found = check(alone(system, actor), "progress")
        assert found["progress"].verdict == "holds"


def test_example_3_11_alone_under_d5_is_not_safe():
    """The thesis says a single grabber ends in a safe configuration, and it does (the
    test above).  Under nil = drop-host (the former D5) it can end before its requests
    are served, which then wait for ever."""
    _, found = check(alone(read_as(paper_system("ex3_11_grabbers.bas"), nil="drop-host"), "grabberBA0"), "progress")
    v = found["progress"]
    assert v.verdict == "violated" and labels(v)[-1] == "⟨nil : grabberBA0⟩"
    assert all("it ended" in d for d in v.details)


def test_example_3_5_app2_is_not_feedback():
    _, found = check(paper_system("ex3_5_app2_social2.bas"), "feedback")
    v = found["feedback"]
    assert v.verdict == "violated" and labels(v) == ["⟨req : app2, control(MOVE_HOST_TO(street1))⟩"]
    assert v.reason == (
        "app2 is not feedback: ⟨req : app2, control(MOVE_HOST_TO(street1))⟩ with "
        "(1) no ⟨obs⟩ of it before its first request (Def 3.12)"
    )


def test_example_3_5_terminates_under_the_fcfs_scheduler():
    """Fig 3.16's execution: under the FCFS scheduler (the strict discipline), and with
    ⟨nil⟩ keeping the host as Fig 3.13 writes it, every execution ends terminal."""
    from checker.engine.monitors import OldestFirst

    system = paper_system("ex3_5_app2_social2.bas")
    _, found = check(system, "progress", "terminates", restrict=[OldestFirst()])
    assert found["progress"].verdict == "holds" and found["terminates"].verdict == "holds"
    # served out of order (Remark 3.3), MOVE_HOST_TO(street3) comes before street1 and
    # CONNECT_HOST_TO(wlan0) can no longer be served
    _, found = check(system, "progress")
    assert "MOVE_HOST_TO(street3)" in labels(found["progress"])[-2]


def test_example_3_9_no_back_channelling():
    report = check_theorem("3.1", paper_system("ex3_9_backchannel.bas"))
    assert report.details == [
        "Â(a) ∩ Ô(a2) = ∅: a cannot back-channel to a2",
        "Â(a2) ∩ Ô(a) = ∅: a2 cannot back-channel to a",
    ]
    assert report.verdict == "holds" and report.space.complete and report.space.transitions > 0


def test_a_feedback_program_satisfies_theorem_3_2_as_its_proof_reads_the_hypotheses():
    """Under the readings Thm 3.2's proof uses — (3) on the whole bigraph ("Bi = C ∘
    B_obs ∘ d … r also produces a correct configuration under Bi"), FCFS as the strict
    discipline — the looping grabber is feedback and the theorem holds."""
    system = read_as(paper_system("thm3_2_feedback.bas"), feedback="whole", fcfs="strict")
    report = check_theorem("3.2", system)
    assert all(ok for _, ok in report.initial) and not report.vacuous
    assert report.verdict == "holds" and report.space.complete
    assert report.space.rules["ctr"] > 0  # it does grab, in executions within the hypotheses


def test_theorem_3_2_on_the_looping_grabber_under_the_literal_readings():
    """As written, Def 3.12(3) asks GRAB to be executable on B_obs itself; GRAB's redex
    needs the room, which CHILDREN(PARENT(HOST)) does not show, so no execution that
    grabs is feedback (the hypotheses cut it), and Def 3.4 as written lets an observation
    overtake a pending control that is then never served: the space is infinite."""
    report = check_theorem("3.2", paper_system("thm3_2_feedback.bas"))
    assert report.verdict == "holds" and report.space.pruned["feedback"] > 0 and report.space.rules["ctr"] == 0
    whole = check_theorem("3.2", read_as(paper_system("thm3_2_feedback.bas"), feedback="whole"), Bounds(max_states=500))
    assert whole.verdict == "unknown" and whole.space.pruned["fcfs"] > 0


def test_theorem_3_2_is_false_under_d5():
    """D11: under the former D5 (nil = drop-host) and "at most one bigActor", an execution
    satisfying every hypothesis reaches an unsafe configuration: the bigActor ends before
    its request is served, and the request loses its host.  As written — ⟨nil⟩ keeps the
    host, and α_i = {a} for all i, so an execution where a ends is outside the
    hypothesis — the theorem holds on this system."""
    old = dict(nil="drop-host", single_actor="at-most-one", feedback="whole", fcfs="strict")
    report = check_theorem("3.2", read_as(paper_system("thm3_2_ends.bas"), **old))
    assert report.verdict == "violated"
    assert labels(report.conclusion)[-2:] == ["⟨req : grabber, control(GRAB(first(tokens)))⟩", "⟨nil : grabber⟩"]
    assert check_theorem("3.2", paper_system("thm3_2_ends.bas")).verdict == "holds"
    assert check_theorem("3.2", read_as(paper_system("thm3_2_ends.bas"), nil="drop-host")).verdict == "holds"


def test_theorems_3_3_and_3_4():
    racing = read_as(paper_system("thm3_3_grabbers.bas"), fcfs="strict", atomic_rw="strict", feedback="whole")
    assert check_theorem("3.3", racing).verdict == "holds"
    assert check_theorem("3.3", paper_system("thm3_3_grabbers.bas")).verdict == "holds"
    vacuous = check_theorem("3.4", racing)
    assert (
        vacuous.verdict == "vacuous"
        and ("partitioned at c0 (the areas of influence of grabber0 and grabber1 share bag0, bag1, t0, t1)", False)
        in vacuous.initial
    )
    assert (
        check_theorem("3.4", read_as(paper_system("thm3_4_grabbers.bas"), fcfs="strict", feedback="whole")).verdict
        == "holds"
    )


def test_without_atomic_read_write_the_feedback_grabbers_race():
    from checker.engine.monitors import OldestFirst

    _, found = check(paper_system("thm3_3_grabbers.bas"), "progress", "partitioning", restrict=[OldestFirst()])
    assert found["progress"].verdict == "violated" and found["partitioning"].verdict == "violated"


@pytest.mark.parametrize("name", ["thm3_2_feedback.bas", "thm3_4_grabbers.bas"])
def test_loops_never_terminate(name):
    from checker.engine.monitors import OldestFirst

    # (under any schedule a looping grabber may pile up requests without bound)
    _, found = check(paper_system(name), "terminates", restrict=[OldestFirst()])
    v = found["terminates"]
    assert v.verdict == "violated" and v.cycle and v.reason == "an execution never ends: it reaches a cycle"


@pytest.mark.parametrize(
    ("spec", "schedule"),
    [("ex3_1_robots.bas", "any"), ("fig4_26_broadcast.bas", "fcfs"), ("ex3_5_app2_social2.bas", "fcfs")],
)
def test_the_thesis_s_safe_examples_are_safe_under_its_words(spec, schedule):
    """With ⟨nil⟩ keeping the host (Fig 3.13), Examples 3.1, 4.26 and 3.5 (under the FCFS
    scheduler, as Fig 3.16 runs it) never get stuck — as the thesis says.  Under the
    former D5 they did (the first version's verdicts: violated)."""
    from checker.engine.checking import explore_system

    _, (progress,) = explore_system(paper_system(spec), ["progress"], schedule=schedule)
    assert progress.verdict == "holds"
    _, (former,) = explore_system(read_as(paper_system(spec), nil="drop-host"), ["progress"], schedule=schedule)
    assert former.verdict == "violated"
