"""Matching in a reaction's result from the occurrences in the bigraph it was made
from (semantics.bigraphs.matching.occurrences_after): the occurrences that touch
nothing the reaction changed are carried over, the others are found anchored at what
it changed.  Whatever the rules, the result must be the matcher's own, in its order —
on generated bigraphs and rules, and on every reaction of the paper's and BigMC's
models."""

from __future__ import annotations

import copy
import itertools
from pathlib import Path

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from paths import corpus_root
from strategies import NAMES, bigraphs

from checker.engine.explore import Bounds, explore
from semantics.bigraphs import reactions as reacting
from semantics.bigraphs.bgm import read_model
from semantics.bigraphs.bigraph import Bigraph
from semantics.bigraphs.canonical import _exact_key
from semantics.bigraphs.decomposition import react
from semantics.bigraphs.matching import Changes, occurrences, occurrences_after
from semantics.bigraphs.reactions import forget_parent, reactions
from semantics.bigraphs.reactive_system import ReactiveSystem
from semantics.bigraphs.rules import Rule
from semantics.errors import RuleError

MODELS = sorted(Path("paper_examples").glob("*.bgm")) + sorted((corpus_root() / "bigmc").glob("*.bgm"))


@st.composite
def rules(draw, outer: frozenset[str], name: str) -> Rule:
    """A rule without closed edges over ``outer``: its reactum's nodes that share a
    redex node's id and control are that node (the others are created), each of its
    sites takes the parameter of one of the redex's."""
    regions = draw(st.integers(1, 2))
    redex = draw(
        bigraphs(max_nodes=3, inner=frozenset(), regions=regions, outer=outer, prefix="r", anonymous=True, edges=False)
    )
    sites = draw(st.integers(0, 2)) if redex.sites else 0
    reactum = draw(
        bigraphs(
            max_nodes=3,
            sites=sites,
            inner=frozenset(),
            regions=regions,
            outer=outer,
            prefix="r",
            anonymous=True,
            edges=False,
        )
    )
    eta = tuple(draw(st.integers(0, redex.sites - 1)) for _ in range(reactum.sites))
    same = [v for v in reactum.nodes if v in redex and reactum.control_name(v) == redex.control_name(v)]
    kept = draw(st.lists(st.sampled_from(same), unique=True)) if same else []
    literal = draw(st.frozensets(st.sampled_from(sorted(outer)))) if outer else frozenset()
    return Rule(name, (), redex, reactum, eta, {v: v for v in kept}, literal)


@st.composite
def reactions_and_rules(draw) -> tuple[Bigraph, Bigraph, Changes | None, Rule]:
    """A bigraph, a reaction's result in it and what the reaction changed, and another
    rule to match in both."""
    outer = frozenset(draw(st.lists(st.sampled_from(NAMES), min_size=1, max_size=3, unique=True)))
    before = draw(bigraphs(ground=True, edges=False, outer=outer, max_nodes=7, regions=draw(st.integers(1, 2))))
    rule = draw(rules(outer, "r"))
    found = list(occurrences(before, rule.redex, rule.literal))
    assume(found)
    occurrence = draw(st.sampled_from(found))
    try:
        after = react(before, rule, occurrence)
    except RuleError:
        assume(False)
    _, made, gone = after._made_from
    return before, after, Changes.of(after, occurrence, made, gone), draw(rules(outer, "s"))


@settings(max_examples=600, deadline=None, suppress_health_check=[HealthCheck.filter_too_much, HealthCheck.too_slow])
@given(reactions_and_rules())
def test_the_occurrences_found_from_the_bigraph_before_are_the_matchers_own(case):
    before, after, changes, rule = case
    assert changes is not None  # no closed edge anywhere
    carried = list(occurrences(before, rule.redex, rule.literal))
    assert occurrences_after(after, rule.redex, rule.literal, carried, changes) == list(
        occurrences(after, rule.redex, rule.literal)
    )


@pytest.mark.parametrize("path", MODELS, ids=lambda p: p.name)
def test_every_reactions_result_has_the_occurrences_the_matcher_finds(path: Path):
    model = read_model(path.read_text(encoding="utf-8"), str(path), bigmc="bigmc" in path.parts)
    brs = ReactiveSystem(model)
    compared = reacted = closed = 0
    for b in explore(brs, bounds=Bounds(max_states=25)).configurations:
        rules_in_b = brs.rules(b)
        for rule in rules_in_b:
            # (a few of each rule's occurrences: BigMC's par4 has 10 368 in one state)
            for occurrence in itertools.islice(occurrences(b, rule.redex, rule.literal), 6):
                try:
                    after = react(b, rule, occurrence)
                except RuleError:
                    continue
                _, made, gone = after._made_from
                changes = Changes.of(after, occurrence, made, gone)
                reacted += 1
                if changes is None:  # closed edges: matched whole
                    closed += 1
                    continue
                for other in brs.rules(after):
                    carried = list(occurrences(b, other.redex, other.literal))
                    assert occurrences_after(after, other.redex, other.literal, carried, changes) == list(
                        occurrences(after, other.redex, other.literal)
                    ), f"{other.label} after {rule.label} at {occurrence}"
                    compared += 1
    assert compared > 0 or reacted == closed


def test_an_exploration_matches_each_state_from_its_parents_occurrences(monkeypatch):
    """The reactions of a reactive system's state are found from those of the state it
    was reached from, and they are the matcher's: the same space, numbered alike, as
    when every state is matched whole."""
    import semantics.bigraphs.reactions as module

    model = read_model((corpus_root() / "bigmc" / "dining.bgm").read_text(encoding="utf-8"), "dining.bgm", bigmc=True)
    real, calls = module.occurrences_after, []

    def whole(agent, redex, literal, before, changes):
        return list(occurrences(agent, redex, literal))

    def counted(*args):
        calls.append(args[1])
        return real(*args)

    monkeypatch.setattr(module, "occurrences_after", whole)
    matched_whole = explore(ReactiveSystem(model))
    monkeypatch.setattr(module, "occurrences_after", counted)
    carried = explore(ReactiveSystem(model))
    assert len(calls) > carried.states  # (every state but the first, for each rule)
    assert (carried.states, carried.transitions) == (matched_whole.states, matched_whole.transitions)
    assert [str(c) for c in carried.configurations] == [str(c) for c in matched_whole.configurations]


@pytest.mark.parametrize(
    "model",
    [
        # a place whose child is taken out and nothing made in it: A may be s's now
        "%active A : 0; %active C : 0; %rule r C -> nil; %rule s A -> A; A.C;",
        # a place that gets a child and nothing else (nothing made in it): A is no more s's
        "%active A : 0; %active C : 0; %rule r A.$0 || C -> A.($0 | C) || nil; %rule s A -> A; A | C;",
        # a context made passive above a parameter: C, three levels down, is no more s's
        "%active A : 0; %passive P : 0; %active B : 0; %active X : 0; %active C : 0;"
        " %rule r A.$0 -> P.$0; %rule s C -> C; A.B.X.C;",
        # a node made above what sits in the place it was made in
        "%active A : 0; %active B : 0; %active C : 0; %rule r A.$0 -> A.B.$0; %rule s A.C -> A.C; A.C;",
    ],
)
def test_what_a_reaction_changes_around_an_occurrence_is_touched(model: str):
    """Changes the generated rules meet rarely, each necessary (drop it from
    matching.Changes and this fails): the places the redex sat in, every level inside
    a touched node."""
    m = read_model(model)
    r, s = (m.use(name, (), m.agent, None) for name in ("r", "s"))
    (occurrence,) = occurrences(m.agent, r.redex, r.literal)
    after = react(m.agent, r, occurrence)
    changes = Changes.of(after, occurrence, *after._made_from[1:])
    assert changes is not None
    carried = list(occurrences(m.agent, s.redex, s.literal))
    expected = list(occurrences(after, s.redex, s.literal))
    assert occurrences_after(after, s.redex, s.literal, carried, changes) == expected
    assert carried != expected  # (carrying B's over unchanged would be wrong)


def test_a_result_with_a_closed_edge_is_matched_whole():
    """Whether a redex's closed edge may be an edge of B depends on that edge's points
    elsewhere, which a reaction may take away without touching the node matched: such
    a result is matched whole (Changes.of gives nothing), and the reactions found for
    it through its parent's are the matcher's."""
    m = read_model("%active A : 1; %active C : 1; %rule r C[x] -> nil; %rule s /e A[e] -> nil; /e (A[e] | C[e]);")
    r, s = (m.use(name, (), m.agent, None) for name in ("r", "s"))
    assert reactions(m.agent, s, keep=False) == []  # the edge has C's point too
    (taken,) = reactions(m.agent, r, keep=False)  # (in the same expansion of the agent: s's carried)
    after = taken.after
    assert isinstance(after, Bigraph) and after.edges
    assert Changes.of(after, taken.reaction.occurrence, after.nodes, set()) is None
    assert (
        [f.reaction.occurrence for f in reactions(after, s, keep=False)]
        == list(occurrences(after, s.redex, s.literal))
        != []
    )


def test_a_result_sent_to_another_process_carries_nothing_from_its_parent():
    """What a result carries for its own matching (its parent's occurrences) is held
    until it is expanded here.  Pickled — sent to another process — the copy carries
    nothing, and the original keeps it: the process that made it may expand it
    (checker's workers expand what they made).  ``forget_parent`` drops it where it
    will not be — a result known by its key alone is built first, or building it later
    would give it back."""
    import pickle

    model = read_model((corpus_root() / "bigmc" / "dining.bgm").read_text(encoding="utf-8"), "dining.bgm", bigmc=True)
    brs = ReactiveSystem(model)
    child = brs.transitions(model.agent)[0].target
    assert child._pending is not None and child._matched_from is None  # known by its key alone
    child._control  # noqa: B018  # built: then it carries its parent's
    assert child._matched_from is not None
    copy = pickle.loads(pickle.dumps(child))
    assert child._matched_from is not None and copy._matched_from is None
    assert [t.target for t in brs.transitions(copy)] == [t.target for t in brs.transitions(child)]
    forgotten, child = (t.target for t in brs.transitions(model.agent)[:2])
    forget_parent(forgotten)
    child._control  # noqa: B018  # built, if it is known by its key alone: then it carries its parent's
    assert forgotten._matched_from is None and child._matched_from is not None
    keyed = next(t.target for t in brs.transitions(child) if t.target._pending is not None)
    forget_parent(keyed)
    assert keyed._pending is None and keyed._matched_from is None
    copy = pickle.loads(pickle.dumps(keyed))
    assert copy._matched_from is None and copy == keyed and str(copy) == str(keyed)


@pytest.mark.parametrize("path", MODELS, ids=lambda p: p.name)
def test_a_result_known_by_its_key_is_the_one_the_reaction_builds(path: Path):
    """A reaction at an occurrence carried over from the parent, sitting in regions,
    changes the key as it did there: its result is known by that key, and built only
    when read (reactions._Expansion).  Built, it is what the reaction builds, and its
    key is the one its own tables give — states, and results of results, deep."""
    model = read_model(path.read_text(encoding="utf-8"), str(path), bigmc="bigmc" in path.parts)
    brs = ReactiveSystem(model)
    frontier, seen, keyed, reacted = [model.agent], {model.agent}, 0, 0
    while frontier and len(seen) < 60:
        b = frontier.pop(0)
        for t in brs.transitions(b):
            after = t.target
            reacted += 1
            if after._pending is not None:  # known by its key alone
                keyed += 1
                key = after._key
                built = react(b, t.reaction.rule, t.reaction.occurrence)
                assert (after._control, after._parent, after._ports) == (built._control, built._parent, built._ports)
                assert key == _exact_key(after) == _exact_key(built)
            if after not in seen:
                seen.add(after)
                frontier.append(after)
    if path.name == "dining.bgm":  # (with dining_mutex's lock, every reaction touches the lock)
        assert keyed > reacted / 3  # most of a ring's reactions are carried over


@pytest.mark.parametrize(
    ("model", "expected"),
    [
        # the sibling reaction created t0 already: here the same reaction is refused
        ("%active A : 0; %active T : 0; %rule gen A -> t0:T; A | A;", []),
        # carried over, but sitting in a node that the other reaction changed inside:
        # the change to the key it made there is not the change it makes here
        (
            "%active R : 0; %active S : 0; %active A : 0; %active B : 0; %active C : 0; %active D : 0;"
            " %rule ra A -> C; %rule rb B -> D; R.(S.A | B);",
            ["R.(D | S.C)"],
        ),
    ],
)
def test_a_result_is_known_by_its_key_only_where_the_parents_change_holds(model: str, expected: list[str]):
    """Only where the reaction creates no identity (the parent's sibling may have
    created it) and sits in regions (a node holding it may have changed elsewhere
    inside) is the change it made to the parent's key the change it makes here."""
    m = read_model(model)
    brs = ReactiveSystem(m)
    first = brs.transitions(m.agent)[0].target
    assert sorted(str(t.target) for t in brs.transitions(first)) == expected


def test_a_result_takes_the_change_made_at_its_own_occurrence_not_at_one_of_the_same_id(monkeypatch):
    """A bigraph's results carry the changes its reactions made to its key, each by its
    occurrence's id.  Expanded twice in a row — the explorer beside a worker does so to
    build two of its results again (checker.engine.workers.remade) — its occurrences
    are found again as new objects, the first ones are let go, and an id of theirs may
    be a new occurrence's: found under CI's load, a result of a result then took a
    change that was not its own (its key was not the one its tables give, or the change
    could not be made).  So each change is kept with its occurrence and taken only for
    that very one.  Here every id names another occurrence, equal to its own: no change
    is taken, every result is built — and they are the same results.  (A change is
    carried here only: none is made from the occurrence alone, decomposition.key_change.)"""
    monkeypatch.setattr(reacting, "key_change", lambda *_: None)
    path = corpus_root() / "bigmc" / "dining.bgm"
    brs = ReactiveSystem(read_model(path.read_text(encoding="utf-8"), str(path), bigmc=True))
    for b in [t.target for t in brs.transitions(brs.initial())]:  # each carrying its parent's occurrences
        found = b._matched_from[0]
        # (its own twin: equal, but another object under the same id)
        found.deltas = {i: (copy.copy(o), change) for i, (o, change) in found.deltas.items()}
        steps = brs.transitions(b)
        assert steps and not any(t.target._pending is not None for t in steps)  # none known by its key
        again = brs.transitions(b)  # carrying nothing now: matched whole
        assert [(t.label, t.target) for t in steps] == [(t.label, t.target) for t in again]
        assert all(_exact_key(t.target) == t.target._key for t in steps)
