"""Reaction (Def 2.5): the rewriting ``react`` builds B' = C ∘ (R' ⊗ id_Z) ∘ d' directly
from the occurrence; ``react_by_composition`` builds it literally from the definition,
by composing the three bigraphs of the decomposition.  The second is the oracle of the
first: on every occurrence of every rule in the states the paper's and BigMC's models
reach, both give the same bigraph."""

from __future__ import annotations

import gc
import weakref
from pathlib import Path

import pytest
from paths import corpus_root

from checker.engine.explore import Bounds, explore
from semantics.bigraphs.bgm import read_model
from semantics.bigraphs.decomposition import react, react_by_composition
from semantics.bigraphs.matching import occurrences
from semantics.bigraphs.reactions import reaction_footprint, reactions
from semantics.bigraphs.reactive_system import ReactiveSystem
from semantics.errors import RuleError

MODELS = sorted(Path("paper_examples").glob("*.bgm")) + sorted((corpus_root() / "bigmc").glob("*.bgm"))[:6]


@pytest.mark.parametrize("path", MODELS, ids=lambda p: p.name)
def test_a_reaction_is_the_composition_the_definition_writes(path: Path):
    model = read_model(path.read_text(encoding="utf-8"), str(path), bigmc="bigmc" in path.parts)
    assert model.agent is not None, f"{path} has no agent to react on"
    brs = ReactiveSystem(model)
    space = explore(brs, bounds=Bounds(max_states=25))
    compared = 0
    for b in space.configurations:
        for rule in brs.rules(b):
            for occurrence in occurrences(b, rule.redex, rule.literal):
                try:
                    rewritten = react(b, rule, occurrence)
                except RuleError:
                    with pytest.raises(RuleError):
                        react_by_composition(b, rule, occurrence)
                    continue
                assert rewritten == react_by_composition(b, rule, occurrence), f"{rule.label} at {occurrence.nodes}"
                compared += 1
    assert compared > 0 or not brs.rules(model.agent)


@pytest.mark.parametrize("path", MODELS, ids=lambda p: p.name)
def test_the_reactions_kept_with_a_bigraph_are_the_ones_matching_and_rewriting_give(path: Path):
    """semantics.bigraphs.reactions keeps each rule's reactions with the bigraph: the
    same occurrences in the same order, the same results and refusals as matching and
    rewriting again, and the same objects when asked twice."""
    model = read_model(path.read_text(encoding="utf-8"), str(path), bigmc="bigmc" in path.parts)
    brs = ReactiveSystem(model)
    for b in explore(brs, bounds=Bounds(max_states=25)).configurations:
        for rule in brs.rules(b):
            kept = reactions(b, rule)
            assert [i.reaction.occurrence for i in kept] == list(occurrences(b, rule.redex, rule.literal))
            for instance in kept:
                try:
                    assert instance.after == react(b, rule, instance.reaction.occurrence)
                except RuleError as e:
                    assert str(instance.after) == str(e)
            again = reactions(b, rule)
            assert all(x.after is y.after and x.reaction is y.reaction for x, y in zip(kept, again, strict=True))


def test_equal_results_without_support_are_one_object_and_are_not_kept_alive():
    """Two reactions giving equal bigraphs with every node named and no closed edge give
    one object (what is kept with it serves both); a result nobody holds is freed."""
    model = read_model("%active A : 0; %active B : 0; %rule ab a:A -> a:B; %rule ba a:B -> a:A; a:A;")
    start = model.agent
    ab, ba = model.use("ab", (), start, None), model.use("ba", (), start, None)
    [(_, there, _)] = reactions(start, ab)
    [(_, back, _)] = reactions(there, ba)
    assert back == start and back is not start  # the initial one was built, not reacted
    assert reactions(back, ab)[0].after is there
    freed = weakref.ref(there)
    del there, back
    gc.collect()
    assert freed() is None
    assert str(reactions(start, ab)[0].after) == "a:B"  # built again


def test_equal_terms_of_two_models_stay_apart_where_their_signatures_differ():
    """The same term in two models whose controls differ in activity: a reaction in one
    never gives the other's bigraph (a passive node there forbids reacting inside it)."""
    active = read_model("%active A : 0; %active B : 0; %rule ab a:A -> a:B; a:A;")
    passive = read_model("%passive A : 0; %passive B : 0; %rule ab a:A -> a:B; a:A;")
    [(_, one, _)] = reactions(active.agent, active.use("ab", (), active.agent, None))
    [(_, other, _)] = reactions(passive.agent, passive.use("ab", (), passive.agent, None))
    assert one is not other and not other.control("a").active and one.control("a").active


@pytest.mark.parametrize("path", MODELS[:4], ids=lambda p: p.name)
def test_a_reactive_systems_footprints_are_made_when_read_and_are_the_reactions_own(path: Path):
    """A reactive system keeps nothing with its states (``keep=False``) and makes a
    reaction's footprint only when something reads it: then it is the footprint the
    reaction has (reads, writes, equality and hash alike)."""
    model = read_model(path.read_text(encoding="utf-8"), str(path), bigmc="bigmc" in path.parts)
    brs = ReactiveSystem(model)
    checked = 0
    for b in explore(brs, bounds=Bounds(max_states=25)).configurations:
        for t in brs.transitions(b):
            assert t.reaction is not None
            assert t.footprint._made is None  # type: ignore[attr-defined]  # not made yet
            made = reaction_footprint(b, t.target, t.reaction)
            assert (t.footprint.reads, t.footprint.writes) == (made.reads, made.writes)
            assert t.footprint == made and made == t.footprint and hash(t.footprint) == hash(made)
            assert t.reaction.occurrence.image <= made.writes.places | made.reads.places
            checked += 1
    assert checked > 0 or not brs.rules(model.agent)
