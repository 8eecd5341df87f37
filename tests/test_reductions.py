"""The reductions are sound (checker/engine/explore.py, "Reductions"): explored with and
without each, every paper example and generated BigActor systems (tests/strategies.py)
get the same verdict for every property, the same stuck configurations up to the
reduction's equivalence, and shortest counterexamples of the same length.

η as a multiset: configurations that differ only in the order of η are one state, where
no rule and no monitor reads that order (FCFS does; so does ⟨rcv_obs⟩ under the reading
``rcv-obs = oldest``).

Partial order (checker/engine/partial_order.py): a state is expanded by a bigActor's own
step alone where nothing checked sees it.  Each property is explored by itself (one
that sees every step would leave nothing to reduce): the same verdict, a counterexample
whenever the full space has one (for progress, as short: a dead end is reached by the
same steps in another order), the same stuck and terminal configurations."""

from __future__ import annotations

from pathlib import Path

from hypothesis import given, settings
from strategies import bigactor_specs

from checker.engine.explore import Bounds, explore
from checker.engine.monitors import OldestFirst
from checker.engine.partial_order import AmpleSets
from checker.engine.properties import CHECK_MONITORS, verdicts
from conftest import PAPER, read_as, replay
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
                state_checks=BigActorSystem(system).properties(),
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


# -- partial order -----------------------------------------------------------------------

SEEING_SOME = [[], ["feedback", "atomic-rw"], ["fcfs", "fcfs-actor"]]
"""The checked properties whose monitors see only some steps, in groups explored alone:
progress, terminates and the invariants; the two that see every step but ⟨fun⟩ (feedback)
or the serving ones (atomic-rw); the two that see ⟨req⟩ and the serving ones."""


def with_and_without_por(system, names, restrict=(), eta=True):
    """The full space, and the one reduced by partial order (with η as a multiset, or
    not: then ⟨req⟩ steps are not a bigActor's own, two orders of η being two states)."""
    spaces = []
    for reduced in (False, True):
        model = BigActorSystem(system, eta_as_multiset=reduced and eta)
        spaces.append(
            explore(
                model,
                restrict=list(restrict),
                check=[CHECK_MONITORS[n].under(system.readings) for n in names],
                state_checks=model.properties() if not names else (),
                goals=frozenset({"progress"}),
                bounds=BOUND,
                keep_edges=True,
                stop_early=False,
                partial_order=reduced,
            )
        )
    return spaces


def assert_por_keeps_every_answer(system, restrict=(), eta=True, groups=SEEING_SOME) -> tuple[int, int]:
    """The states explored without and with the reduction, summed over the groups of
    properties (0, 0 where a space was cut by the bound)."""
    sizes = [0, 0]
    same = BigActorSystem(system).without_request_order if eta else lambda c: c
    for names in groups:
        full, reduced = with_and_without_por(system, names, restrict, eta)
        if not (full.complete and reduced.complete):
            return 0, 0
        asked = ["progress", *names] + (["terminates", *(i.name for i in system.invariants)] if not names else [])
        for a, b in zip(verdicts(full, asked), verdicts(reduced, asked), strict=True):
            assert (a.name, a.verdict) == (b.name, b.verdict), (names, a.reason, b.reason)
            if a.counterexample is not None:
                assert b.counterexample is not None, a.name
            if a.name == "progress" and a.counterexample is not None:
                assert len(a.counterexample) == len(b.counterexample)
        for kind in ("stuck", "terminal"):
            found = {same(full.configurations[s]) for s in getattr(full, kind)}
            assert found == {same(reduced.configurations[s]) for s in getattr(reduced, kind)}, kind
        assert reduced.states <= full.states
        sizes[0] += full.states
        sizes[1] += reduced.states
    return sizes[0], sizes[1]


def test_partial_order_keeps_every_answer_on_the_paper_examples():
    """Every paper example explored whole within the bound, each property alone."""
    compared = [p for p in EXAMPLES if assert_por_keeps_every_answer(load_spec(str(p))) != (0, 0)]
    assert len(compared) >= 14, compared
    assert all(assert_por_keeps_every_answer(load_spec(str(p)), eta=False) != (0, 0) for p in compared)


def test_partial_order_reduces_and_says_so():
    """Grabbers (Ex 3.11): each ⟨req⟩ is taken alone, so far fewer interleavings."""
    system = load_spec(str(PAPER / "ex3_11_grabbers.bas"))
    full, reduced = assert_por_keeps_every_answer(system)
    assert reduced < full
    space = with_and_without_por(system, [])[1]
    assert space.reductions == ("eta", "por") and space.reduced > 0


def test_what_a_property_sees_is_never_taken_alone():
    """Visibility (C2): under fcfs every ⟨req⟩ is seen (it adds to η); partitioning,
    no-backchannel and an invariant on terminal() see every step — then no state is
    expanded by one step alone, and the space is the full one."""
    grabbers = load_spec(str(PAPER / "ex3_11_grabbers.bas"))
    full, reduced = with_and_without_por(grabbers, ["fcfs"])
    assert reduced.reduced == 0 and reduced.states == full.states
    for names in (["partitioning"], ["no-backchannel"]):
        assert with_and_without_por(grabbers, names)[1].reduced == 0
    assert with_and_without_por(watched("terminal() || pending() >= 0"), [])[1].reduced == 0


def test_a_receipt_is_taken_alone_only_where_no_message_can_arrive_first():
    """⟨rcv⟩ is a bigActor's own step where no message for it can join μ first: not while
    its observation is pending, nor while another bigActor may still send (b's program
    has a send, to anyone); once b has sent, and a has its observation, a's receipts
    (the choice between the two messages there) are taken alone."""
    system = read_spec(
        'model "../paper_examples/fig3_20_tokens.bgm"; bigraph { room:Room.(bag0:Bag | bag1:Bag) }\n'
        "bigactor a hosted_at bag0 { observe(CHILDREN(PARENT(HOST))); ready(x); ready(y); }\n"
        "bigactor b hosted_at bag0 { send(a, 1); }\n",
        "receipts.bas",
        base=TESTS,
    )
    model = BigActorSystem(system)
    path = replay(system, ["⟨req : a", "⟨req : b", "⟨snd : b", "⟨obs : a"])
    c0, asked, _, sent, observed = path.configurations
    assert not model.receives_alone(c0, "a") and model.receives_alone(c0, "b")
    assert not model.receives_alone(sent, "a")  # a's observation is pending
    assert not model.receives_alone(asked, "a")  # and b's send too
    assert model.receives_alone(observed, "a")
    alone = AmpleSets(model, [], []).steps(observed, model.transitions(observed))
    assert sorted(str(t.label).split(",")[0] for t in alone) == ["⟨rcv : a", "⟨rcv : a"]
    full, reduced = with_and_without_por(system, [])
    assert reduced.reduced > 0 and reduced.states < full.states


def watched(invariant: str):
    """a counts, then sends to b, in the same bag; b counts: all but the send and its request are
    ⟨fun⟩ steps of one bigActor."""
    return read_spec(
        'model "../paper_examples/fig3_20_tokens.bgm"; bigraph { room:Room.(bag0:Bag | bag1:Bag) }\n'
        f"invariant watched = {invariant};\n"
        "bigactor a hosted_at bag0 { n = 1; n = 2; send(b, n); }\n"
        "bigactor b hosted_at bag0 { m = 1; m = 2; m = 3; }\n",
        "watched.bas",
        base=TESTS,
    )


def test_a_counterexample_is_the_shortest_among_the_executions_explored():
    """An invariant on μ does not see ⟨fun⟩: the reduction may take b's counting first,
    so its counterexample is longer than the shortest of all (a's two counts, its
    request, the send) — still a counterexample, as the report says."""
    full, reduced = with_and_without_por(watched("messages() < 1"), [])
    (shortest,), (found,) = verdicts(full, ["watched"]), verdicts(reduced, ["watched"])
    assert shortest.verdict == found.verdict == "violated"
    assert len(shortest.counterexample) == 4 < len(found.counterexample)
    assert reduced.reduced > 0 and reduced.states < full.states


@settings(max_examples=1000, deadline=None)
@given(bigactor_specs())
def test_partial_order_keeps_every_answer_on_generated_systems(text):
    system = read_spec(text, "generated.bas", base=TESTS)
    assert_por_keeps_every_answer(system)
    assert_por_keeps_every_answer(system, eta=False, groups=[[]])
    assert_por_keeps_every_answer(system, restrict=[CHECK_MONITORS["atomic-rw"](strict=True)], groups=[[]])
