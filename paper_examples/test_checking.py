"""What the thesis claims of its examples about all executions (progress, feedback,
back-channelling, Theorems 3.1–3.4), decided by exploring every interleaving."""

from __future__ import annotations

from dataclasses import replace

import pytest

from checker.engine.explore import explore
from checker.engine.properties import CHECK_MONITORS, verdicts
from checker.engine.theorems import check_theorem
from conftest import paper_system
from semantics.bigactors.executions import BigActorSystem


def check(system, *names, restrict=()):
    monitors = [CHECK_MONITORS[n]() for n in names if n in CHECK_MONITORS]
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
    """With the hosts of ended bigActors kept (`--keep-hosts`), the shortest unsafe
    execution is the thesis's: GRAB(t1) can never be served, for t1 does not exist."""
    system = replace(paper_system("ex3_10_grabber.bas"), keep_hosts=True)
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
    _, found = check(paper_system("ex3_10_grabber.bas"), "progress")
    v = found["progress"]
    assert labels(v) == [
        "⟨req : grabberBA, control(GRAB(t0))⟩",
        "⟨req : grabberBA, control(GRAB(t1))⟩",
        "⟨nil : grabberBA⟩",
    ]
    assert any("t1 is not a node of the bigraph" in d for d in v.details)


def test_example_3_11_the_race_and_either_grabber_alone():
    system = replace(paper_system("ex3_11_grabbers.bas"), keep_hosts=True)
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
    """The thesis says a single grabber ends in a safe configuration.  Under D5 it can
    end before its requests are served, which then wait for ever."""
    _, found = check(alone(paper_system("ex3_11_grabbers.bas"), "grabberBA0"), "progress")
    v = found["progress"]
    assert v.verdict == "violated" and labels(v)[-1] == "⟨nil : grabberBA0⟩"
    assert all("it ended, D5" in d for d in v.details)


def test_example_3_5_app2_is_not_feedback():
    _, found = check(paper_system("ex3_5_app2_social2.bas"), "feedback")
    v = found["feedback"]
    assert v.verdict == "violated" and labels(v) == ["⟨req : app2, control(MOVE_HOST_TO(street1))⟩"]
    assert v.reason == (
        "app2 is not feedback: ⟨req : app2, control(MOVE_HOST_TO(street1))⟩ with "
        "(1) no ⟨obs⟩ of it before its first request (Def 3.12)"
    )


def test_example_3_5_terminates_under_fcfs_when_ended_bigactors_keep_their_hosts():
    from checker.engine.monitors import FCFS

    system = replace(paper_system("ex3_5_app2_social2.bas"), keep_hosts=True)
    _, found = check(system, "progress", "terminates", restrict=[FCFS()])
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


def test_a_feedback_program_satisfies_theorem_3_2():
    report = check_theorem("3.2", paper_system("thm3_2_feedback.bas"))
    assert all(ok for _, ok in report.initial) and not report.vacuous
    assert report.verdict == "holds" and report.space.complete
    assert report.space.rules["ctr"] > 0  # it does grab, in executions within the hypotheses


def test_theorem_3_2_is_false_under_d5():
    """D11: an execution satisfying every hypothesis — one feedback bigActor, FCFS,
    η = μ = ∅, c0 safe — reaches an unsafe configuration, because D5 drops the host of
    a bigActor that ends before its request is served."""
    report = check_theorem("3.2", paper_system("thm3_2_ends.bas"))
    assert report.verdict == "violated"
    assert labels(report.conclusion)[-2:] == ["⟨req : grabber, control(GRAB(first(tokens)))⟩", "⟨nil : grabber⟩"]
    kept = check_theorem("3.2", replace(paper_system("thm3_2_ends.bas"), keep_hosts=True))
    assert kept.verdict == "holds"


def test_theorems_3_3_and_3_4():
    racing = paper_system("thm3_3_grabbers.bas")
    assert check_theorem("3.3", racing).verdict == "holds"
    vacuous = check_theorem("3.4", racing)
    assert (
        vacuous.verdict == "vacuous"
        and ("partitioned at c0 (the areas of influence of grabber0 and grabber1 share bag0, bag1, t0, t1)", False)
        in vacuous.initial
    )
    assert check_theorem("3.4", paper_system("thm3_4_grabbers.bas")).verdict == "holds"


def test_without_atomic_read_write_the_feedback_grabbers_race():
    from checker.engine.monitors import FCFS

    _, found = check(paper_system("thm3_3_grabbers.bas"), "progress", "partitioning", restrict=[FCFS()])
    assert found["progress"].verdict == "violated" and found["partitioning"].verdict == "violated"


@pytest.mark.parametrize("name", ["thm3_2_feedback.bas", "thm3_4_grabbers.bas"])
def test_loops_never_terminate(name):
    from checker.engine.monitors import FCFS

    # (under any schedule a looping grabber may pile up requests without bound)
    _, found = check(paper_system(name), "terminates", restrict=[FCFS()])
    v = found["terminates"]
    assert v.verdict == "violated" and v.cycle and v.reason == "an execution never ends: it reaches a cycle"
