"""The reductions are sound (checker/engine/explore.py, "Reductions"): explored with and
without each, every paper example and generated BigActor systems (tests/strategies.py)
get the same verdict for every property, the same stuck configurations up to the
reduction's equivalence, and shortest counterexamples of the same length.

η as a multiset: configurations that differ only in the order of η are one state, where
no rule and no monitor reads that order (FCFS does; so does ⟨rcv_obs⟩ under the reading
``rcv-obs = oldest``)."""

from __future__ import annotations

from pathlib import Path

from hypothesis import given, settings
from strategies import bigactor_specs

from checker.engine.explore import Bounds, explore
from checker.engine.monitors import OldestFirst
from checker.engine.properties import CHECK_MONITORS, verdicts
from conftest import PAPER, read_as
from semantics.bigactors.executions import BigActorSystem
from specs.language import load_spec, read_spec

TESTS = Path(__file__).resolve().parent
ORDER_FREE = ["feedback", "partitioning", "no-backchannel", "atomic-rw"]
"""The --check properties whose monitors do not read η's order (fcfs, fcfs-actor do)."""
BOUND = Bounds(max_states=800)


def both_ways(system, restrict=()):
    """The space explored without the reduction and with it: every stuck configuration
    found (no stop at the first violation), the edges kept for ``terminates``."""
    spaces = []
    for reduced in (False, True):
        check = [CHECK_MONITORS[n].under(system.readings) for n in ORDER_FREE]
        spaces.append(
            explore(
                BigActorSystem(system, eta_as_multiset=reduced),
                restrict=list(restrict),
                check=check,
                state_checks=[(i.name, i.check) for i in system.invariants],
                goals=frozenset({"progress"}),
                bounds=BOUND,
                keep_edges=True,
                stop_early=False,
            )
        )
    return spaces


def assert_same_answers(system, restrict=()) -> tuple[int, int]:
    full, reduced = both_ways(system, restrict)
    if not (full.complete and reduced.complete):
        return 0, 0  # a bounded space says nothing about soundness; the caller counts these
    names = ["progress", "terminates", *ORDER_FREE, *(i.name for i in system.invariants)]
    for a, b in zip(verdicts(full, names), verdicts(reduced, names), strict=True):
        assert (a.name, a.verdict) == (b.name, b.verdict)
        if a.counterexample is not None:
            assert b.counterexample is not None and len(a.counterexample) == len(b.counterexample), a.name
    model = BigActorSystem(system)
    up_to_order = model.without_request_order
    assert {up_to_order(full.configurations[s]) for s in full.stuck} == {
        up_to_order(reduced.configurations[s]) for s in reduced.stuck
    }
    # a state is a configuration with the monitors' states: one state per class of them
    classes = {(up_to_order(c), states) for c, states in full.keys}
    assert set(reduced.keys) == classes and reduced.states == len(classes)
    return full.states, reduced.states


EXAMPLES = sorted(PAPER.glob("*.bas")) + sorted(PAPER.glob("errata/*.bas"))


def test_eta_as_a_multiset_keeps_every_answer_on_the_paper_examples():
    """Every paper example whose space is explored whole within the bound (both ways)."""
    compared = [p.name for p in EXAMPLES if assert_same_answers(load_spec(str(p))) != (0, 0)]
    assert len(compared) >= 14, compared


def test_the_reduction_reduces_and_says_so():
    system = load_spec(str(TESTS / "specs" / "race_once.bas"))
    full, reduced = assert_same_answers(system)
    assert reduced < full
    (space,) = both_ways(system)[1:]
    assert space.reductions == ("eta",)


def test_where_the_order_of_eta_is_read_it_is_kept():
    """FCFS reads η's order (Def 3.4): under the fcfs schedule, or with ⟨rcv_obs⟩ taking
    the oldest READY, no state is merged."""
    race = load_spec(str(TESTS / "specs" / "race_once.bas"))
    assert explore(BigActorSystem(race), restrict=[OldestFirst()]).reductions == ()
    spill = load_spec(str(PAPER / "ex5_4_oil_spill.bas"))
    assert BigActorSystem(spill).eta_as_multiset
    oldest = read_as(spill, rcv_obs="oldest")
    assert not BigActorSystem(oldest).eta_as_multiset
    assert explore(BigActorSystem(oldest)).reductions == ()


@settings(max_examples=100, deadline=None)
@given(bigactor_specs())
def test_eta_as_a_multiset_keeps_every_answer_on_generated_systems(text):
    system = read_spec(text, "generated.bas", base=TESTS)
    assert_same_answers(system)
    assert_same_answers(system, restrict=[CHECK_MONITORS["atomic-rw"](strict=True)])
