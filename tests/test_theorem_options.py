"""What a user asks of a theorem check reaches the exploration: the order (``--dfs``),
the bounds, the hypotheses left out (``--without``), the progress callback (the
terminal's progress line, and Ctrl-C from it); and the words of its refusals.
Mutation testing found each of these ignored by some mutant with no test noticing."""

from __future__ import annotations

from pathlib import Path

import pytest

from checker.engine.budget import Stop
from checker.engine.explore import Bounds
from checker.engine.theorems import check_theorem
from conftest import PAPER, read_as
from specs.language import load_spec, read_spec

SPECS = Path(__file__).resolve().parent / "specs"
THIRD_OBSERVER = """
bigactor a3 hosted_at srv {
  loop {
    observe(HOST); ready(h3);
    observe(PARENT(HOST)); ready(p3);
  }
}
"""
"""Added to Example 3.9 (ex3_9_backchannel.bas): a third bigActor at the server that only
observes, for ever — more than 500 states under the hypotheses of Theorems 3.1–3.4."""


def system_named(spec: str):
    if spec == "three_observers":
        text = (PAPER / "ex3_9_backchannel.bas").read_text(encoding="utf-8") + THIRD_OBSERVER
        return read_spec(text, "three_observers.bas", base=PAPER)
    return load_spec(str(SPECS / spec if (SPECS / spec).exists() else PAPER / spec))


def test_theorem_3_1_is_explored_in_the_order_asked():
    """Depth-first reaches a longer first violation than breadth-first's shortest one."""
    system = read_as(load_spec(str(PAPER / "errata" / "thm3_1_hosted_at.bas")), backchannel="observed")
    bfs, dfs = (check_theorem("3.1", system, order=order) for order in ("bfs", "dfs"))
    assert bfs.verdict == dfs.verdict == "violated"
    assert len(bfs.conclusion.counterexample) < len(dfs.conclusion.counterexample)
    assert bfs.space.max_depth < dfs.space.max_depth


def test_theorems_3_2_to_3_4_are_explored_in_the_order_asked():
    system = load_spec(str(PAPER / "ex3_9_backchannel.bas"))
    bfs, dfs = (check_theorem("3.3", system, order=order) for order in ("bfs", "dfs"))
    assert bfs.verdict == dfs.verdict == "holds" and bfs.space.states == dfs.space.states
    assert bfs.space.max_depth < dfs.space.max_depth


def test_theorem_3_1_keeps_the_bounds():
    report = check_theorem("3.1", load_spec(str(PAPER / "ex3_9_backchannel.bas")), Bounds(max_states=5))
    assert report.verdict == "unknown" and report.space.states == 5
    assert report.space.stop == Stop("max-states", 5)


def test_theorem_3_1_without_disjoint_areas_asks_nothing_of_c0():
    report = check_theorem(
        "3.1", load_spec(str(PAPER / "ex3_9_backchannel.bas")), without=frozenset({"disjoint-areas"})
    )
    assert report.initial == [] and report.hypotheses == [] and report.dropped == ("disjoint-areas",)


def test_theorem_3_2_without_its_hypotheses_on_c0_lists_those_on_executions_only():
    report = check_theorem(
        "3.2", load_spec(str(PAPER / "thm3_2_ends.bas")), without=frozenset({"empty-start", "safe-start"})
    )
    assert report.hypotheses == ["single bigActor", "feedback", "fcfs"]


def test_theorem_5_3_has_no_hypothesis_to_leave_out():
    with pytest.raises(ValueError, match=r"^Theorem 5\.3 has no hypothesis fcfs \(its hypotheses: none\)$"):
        check_theorem("5.3", load_spec(str(PAPER / "ex5_4_oil_spill.bas")), without=frozenset({"fcfs"}))


def test_every_unknown_hypothesis_is_named():
    with pytest.raises(ValueError, match=r"^Theorem 3\.3 has no hypothesis partitioning, single-actor \(its"):
        check_theorem(
            "3.3", load_spec(str(SPECS / "race_once.bas")), without=frozenset({"partitioning", "single-actor"})
        )


def test_theorem_5_3_unknown_names_every_trajectory_not_found():
    report = check_theorem("5.3", load_spec(str(SPECS / "stay_twice.bas")), Bounds(max_depth=2))
    assert report.verdict == "unknown"
    assert report.conclusion.reason.startswith("none found for uav's MOVE_HOST_TO(shore), uav's MOVE_HOST_TO(uav0) in ")


def test_a_violation_of_theorem_3_2_is_its_conclusion_first():
    """TheoremReport.violations: every stuck configuration, the conclusion's first."""
    report = check_theorem("3.2", load_spec(str(PAPER / "errata" / "thm3_2_overtaken.bas")))
    assert report.verdict == "violated"
    first = report.violations[0]
    assert (first.name, first.verdict, first.reason, first.state) == (
        report.conclusion.name,
        report.conclusion.verdict,
        report.conclusion.reason,
        report.conclusion.state,
    )
    assert [len(v.counterexample) for v in report.violations] == sorted(
        len(v.counterexample) for v in report.violations
    )


@pytest.mark.parametrize(
    "theorem, spec, verdict",
    [
        ("3.1", "three_observers", "unknown"),
        ("3.3", "three_observers", "unknown"),
        ("5.3", "three_uavs.bas", "holds"),  # a search: every trajectory was found before the 500th state
        ("5.4", "three_uavs.bas", "unknown"),
    ],
)
def test_a_theorem_reports_its_progress_and_stops_when_interrupted_there(theorem, spec, verdict):
    """The progress callback is called when the states pass 500 (then 1000, …); a Ctrl-C
    it lets through (as a terminal's does) ends the exploration there, interrupted."""
    calls = []

    def progress(space):
        calls.append(space.states)
        raise KeyboardInterrupt

    report = check_theorem(theorem, system_named(spec), Bounds(max_states=600), progress=progress)
    assert len(calls) == 1 and 500 <= calls[0] < 600
    assert report.verdict == verdict and report.space.stop == Stop("interrupted") and report.space.states >= 500


@pytest.mark.parametrize(
    ("theorem", "spec", "reduce", "applied", "states"),
    [
        ("3.1", "ex3_9_backchannel.bas", (), (), 551),
        ("3.1", "ex3_9_backchannel.bas", ("eta", "por"), ("eta",), 437),
        ("3.3", "race_once.bas", ("eta",), (), 58),
        ("3.3", "race_once.bas", ("eta", "por"), ("por",), 45),
    ],
)
def test_the_reductions_asked_for_reach_a_theorem_check(theorem, spec, reduce, applied, states):
    """``reduce`` reaches a theorem's exploration, each reduction applied where it is
    sound: η as a multiset under Thm 3.1 (no-backchannel does not read η's order) and not
    under 3.3 (its FCFS hypothesis does); partial order under 3.3 (a ⟨fun⟩ no hypothesis
    sees) and not under 3.1 (no-backchannel sees every step).  The verdict is the same."""
    report = check_theorem(theorem, system_named(spec), reduce=reduce)
    assert (report.space.reductions, report.space.states, report.verdict) == (applied, states, "holds")
