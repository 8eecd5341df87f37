"""The exact key of a reaction's result (semantics.bigraphs.canonical) is made from the
key of the bigraph it was made from, walking again only what changed: it must be the
key the result's own tables give, whatever changed — nodes taken out with everything
below them, moved, relinked, created, deep or flat — and on every reaction of the
paper's and BigMC's models."""

from __future__ import annotations

import gc
import weakref
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from paths import corpus_root
from strategies import NAMES, SIGNATURE, bigraphs

from checker.engine.explore import Bounds, explore
from semantics.bigraphs.bgm import read_model
from semantics.bigraphs.bigraph import Bigraph, Region
from semantics.bigraphs.canonical import _derived, _exact_key, _keyed, exact_key, with_change
from semantics.bigraphs.decomposition import key_change, react
from semantics.bigraphs.matching import occurrences
from semantics.bigraphs.reactions import reactions
from semantics.bigraphs.reactive_system import ReactiveSystem
from semantics.errors import RuleError

MODELS = sorted(Path("paper_examples").glob("*.bgm")) + sorted((corpus_root() / "bigmc").glob("*.bgm"))


@st.composite
def changes(draw) -> tuple[Bigraph, Bigraph, set[str], set[str]]:
    """A ground bigraph without closed edges, another made from it, the nodes whose
    entry may have changed (a superset, as a reaction's may be) and those taken out."""
    before = draw(bigraphs(ground=True, edges=False, outer=frozenset(NAMES), max_nodes=8))
    nodes = list(before.nodes)
    removed: set[str] = set()
    for v in draw(st.lists(st.sampled_from(nodes), max_size=3)) if nodes else []:
        removed |= {v, *(p for p in before.descendants(v) if isinstance(p, str))}
    controls = {v: before.control_name(v) for v in nodes if v not in removed}
    parent = {v: before.parent(v) for v in controls}
    ports = {v: before.ports(v) for v in controls}
    changed: set[str] = set()
    for v in draw(st.lists(st.sampled_from(sorted(controls)), max_size=3)) if controls else []:
        below = {w for w in controls if v in _above(w, parent)}  # as things stand now
        places = [Region(i) for i in range(before.regions)] + sorted(set(controls) - below - {v})
        parent[v] = draw(st.sampled_from(places))  # moved, never below itself
        ports[v] = tuple(draw(st.sampled_from(NAMES)) for _ in ports[v])  # relinked
        changed.add(v)
    for k in range(draw(st.integers(0, 3))):  # created, anonymous or named
        v = f"#n{k}" if draw(st.booleans()) else f"n{k}"
        control = draw(st.sampled_from(list(SIGNATURE.values())))
        parent[v] = draw(st.sampled_from([Region(i) for i in range(before.regions)] + sorted(controls)))
        controls[v] = control.name
        ports[v] = tuple(draw(st.sampled_from(NAMES)) for _ in range(control.arity))
        changed.add(v)
    changed |= set(draw(st.lists(st.sampled_from(sorted(controls)), max_size=2))) if controls else set()
    after = Bigraph(
        SIGNATURE, controls=controls, parent=parent, ports=ports, regions=before.regions, outer=before.outer
    )
    return before, after, changed, removed


def _above(v: str, parent: dict) -> set[str]:
    found, p = set(), parent[v]
    while isinstance(p, str):
        found.add(p)
        p = parent[p]
    return found


@settings(max_examples=400, deadline=None)
@given(changes())
def test_a_key_made_from_the_bigraph_before_is_the_bigraphs_own(change):
    before, after, changed, removed = change
    derived = _derived(after, before, changed, removed)
    assert derived is not None and derived[0] == _exact_key(after)


@pytest.mark.parametrize("path", MODELS, ids=lambda p: p.name)
def test_every_reactions_result_has_the_key_its_own_tables_give(path: Path):
    model = read_model(path.read_text(encoding="utf-8"), str(path), bigmc="bigmc" in path.parts)
    brs = ReactiveSystem(model)
    results = 0
    for b in explore(brs, bounds=Bounds(max_states=40)).configurations:
        for rule in brs.rules(b):
            for found in reactions(b, rule, keep=False):
                if isinstance(found.after, RuleError):
                    continue
                assert exact_key(found.after) == _exact_key(found.after), f"{rule.label} at {found.reaction}"
                results += 1
    assert results > 0 or not any(
        next(iter(occurrences(model.agent, r.redex, r.literal)), None) for r in brs.rules(model.agent)
    )


def test_a_chain_of_results_never_keyed_keeps_none_of_its_predecessors_alive():
    """A result remembers what it was made from only weakly: a stream of reactions
    whose results are never compared (a REPL, a trace) does not pile up, and a result
    whose predecessor is gone is keyed from its own tables."""
    model = read_model("%active A : 0; %active B : 0; %rule r A -> B; A | A | A;")
    rule = model.use("r", (), model.agent, None)
    chain = [weakref.ref(model.agent)]
    b = model.agent
    for _ in range(3):
        b = react(b, rule, next(iter(occurrences(b, rule.redex, rule.literal))))
        chain.append(weakref.ref(b))
    gc.collect()
    assert [r() is not None for r in chain] == [True, False, False, True]  # the agent is the model's
    assert exact_key(b) == _exact_key(b) and str(b) == "B | B | B"


KEY_CHANGE_CASES = [
    # a top site: what it holds stays in the region, and is put back where R' says
    "%active A : 0; %active B : 0; %active C : 0; %rule r A.$0 | $1 -> B.($0 | $1); A.C | C | B.C;",
    # a parameter dropped, a node created deep, two regions
    "%active A : 0; %active B : 0; %active C : 0; %rule d A.$0 || B -> B.(C.C) || A; A.(C | C) | B | B.A;",
    # linked nodes relinked, nested, a named node kept
    "%active P : 2; %active F : 1; %rule p P[a,b].$0 | F[a] -> P[b,a].(F[a] | $0); P[x,y].F[y] | F[x] | k:F[y];",
]


@pytest.mark.parametrize(
    "source", [*MODELS, *KEY_CHANGE_CASES], ids=lambda s: s.name if isinstance(s, Path) else s[-24:]
)
def test_the_change_a_reaction_makes_to_the_key_is_read_from_the_rule_alone(source: Path | str):
    """decomposition.key_change makes the change a reaction makes to B's key from B's
    entries (read from its tables, or from its subtrees where they are made), the
    occurrence and R' alone, without building B': B's key with that change is the key
    B''s own tables give, at every occurrence of every rule in the first states of
    every model."""
    text, name = (source.read_text(encoding="utf-8"), str(source)) if isinstance(source, Path) else (source, "case")
    model = read_model(text, name, bigmc="bigmc" in Path(name).parts)
    brs = ReactiveSystem(model)
    made = 0
    for b in explore(brs, bounds=Bounds(max_states=40)).configurations:
        for subtrees in (None, _keyed(b)[1]):  # the entries read from b's tables, then from its subtrees
            object.__setattr__(b, "_subtrees", subtrees)
            for rule in brs.rules(b):
                for o in occurrences(b, rule.redex, rule.literal):
                    change = key_change(b, rule, o)
                    if change is not None:
                        assert with_change(exact_key(b), change) == _exact_key(react(b, rule, o)), f"{rule} at {o}"
                        made += 1
    assert made > 0 or isinstance(source, Path)


def test_the_change_read_from_the_rule_leaves_nothing_for_the_collector():
    """key_change runs at every reaction of an exploration.  A cycle made by each call (a
    helper that calls itself through its closure) is freed only when the collector runs,
    and holds the agent's tables until then: the dining ring at N=9 peaked a fifth
    higher so."""
    model = read_model((corpus_root() / "bigmc" / "dining.bgm").read_text(encoding="utf-8"), "dining.bgm", bigmc=True)
    brs = ReactiveSystem(model)
    b = model.agent
    found = [(rule, o) for rule in brs.rules(b) for o in occurrences(b, rule.redex, rule.literal)]
    gc.collect()
    gc.disable()
    try:
        for subtrees in (None, _keyed(b)[1]):  # read from the tables, then from the subtrees made
            object.__setattr__(b, "_subtrees", subtrees)
            changes = [key_change(b, rule, o) for rule, o in found]
            assert changes and None not in changes
        assert gc.collect() == 0
    finally:
        gc.enable()
