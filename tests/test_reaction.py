"""Reaction (Def 2.5): the rewriting ``react`` builds B' = C ∘ (R' ⊗ id_Z) ∘ d' directly
from the occurrence; ``react_by_composition`` builds it literally from the definition,
by composing the three bigraphs of the decomposition.  The second is the oracle of the
first: on every occurrence of every rule in the states the paper's and BigMC's models
reach, both give the same bigraph."""

from __future__ import annotations

from pathlib import Path

import pytest
from paths import corpus_root

from checker.engine.explore import Bounds, explore
from semantics.bigraphs.bgm import read_model
from semantics.bigraphs.decomposition import react, react_by_composition
from semantics.bigraphs.matching import occurrences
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
