"""Symmetry reduction (semantics/bigraphs/symmetry.py, ``explore --symmetry``): the
renamings of names found are symmetries of the model — each maps the agent onto itself
and commutes with every reaction, so they form a group of automorphisms of the
transition system — and one state per orbit keeps every verdict, every terminal
configuration up to the renamings, and the number of states (counted back from the
orbits)."""

from __future__ import annotations

import io
import sys
from pathlib import Path
from unittest.mock import patch

import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st
from paths import corpus_root
from strategies import NAMES, SIGNATURE, bigraphs

from checker.cli.main import main
from checker.engine.bigmc_properties import _Evaluation, _symmetries, check_model
from checker.engine.explore import Bounds
from semantics.bigraphs.bgm import read_model
from semantics.bigraphs.reactive_system import ReactiveSystem
from semantics.bigraphs.symmetry import NameRenamings, _Images, name_symmetries, orbit, rename_names
from semantics.bigraphs.terms import parse_term

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
from bench_explore import dining_model  # noqa: E402

MODELS = sorted(p.name for p in (corpus_root() / "bigmc").glob("*.bgm"))


def model_of(name: str):
    path = corpus_root() / "bigmc" / name
    return read_model(path.read_text(), str(path))


def group_of(model) -> list[dict[str, str]]:
    ts = ReactiveSystem(model)
    return _symmetries(model, ts, _Evaluation(model))


@pytest.mark.parametrize("n", [3, 4, 5, 6])
def test_the_dining_ring_has_its_rotations_and_no_more(n):
    group = group_of(read_model(dining_model(n)))
    assert len(group) == n  # reflections swap left and right forks: the rules tell them apart
    for g in group:
        assert rename_names(read_model(dining_model(n)).agent, g) == read_model(dining_model(n)).agent


@pytest.mark.parametrize("name", MODELS)
def test_every_symmetry_commutes_with_every_reaction(name):
    """π(c) → π(c') exactly when c → c', at every state of the first few hundred."""
    model = model_of(name)
    group = group_of(model)
    ts = ReactiveSystem(model)
    space, _ = check_model(model, bounds=Bounds(300), stop_early=False)
    for c in space.configurations[:: max(1, space.states // 40)]:
        after = sorted(t.target.fingerprint() for t in ts.transitions(c))
        for g in group[1:]:
            moved = sorted(rename_names(t.target, g).fingerprint() for t in ts.transitions(c))
            assert sorted(t.target.fingerprint() for t in ts.transitions(rename_names(c, g))) == moved
            assert len(moved) == len(after)


@pytest.mark.parametrize("name", MODELS)
def test_one_state_per_orbit_keeps_the_verdicts_the_terminal_states_and_the_count(name):
    model = model_of(name)
    full, verdicts = check_model(model, bounds=Bounds(2000), stop_early=False)
    reduced, reduced_verdicts = check_model(model, bounds=Bounds(2000), stop_early=False, symmetry=True)
    if not (full.complete and reduced.complete):
        return  # a bounded space says nothing of soundness (diverge, notify: every model else is whole)
    assert [(v.name, v.verdict) for v in verdicts] == [(v.name, v.verdict) for v in reduced_verdicts]
    for a, b in zip(verdicts, reduced_verdicts, strict=True):
        if a.counterexample is not None:
            assert len(a.counterexample) == len(b.counterexample)  # breadth-first: as short
    if "symmetry" in reduced.reductions:
        assert reduced.symmetric == full.states  # the orbits hold every state, once
        group = group_of(model)
        images = {b.fingerprint() for s in reduced.terminal for b in orbit(reduced.configurations[s], group)}
        assert images == {full.configurations[s].fingerprint() for s in full.terminal}
    else:
        assert reduced.states == full.states


def test_the_dining_ring_is_explored_one_orbit_a_state():
    full, _ = check_model(read_model(dining_model(6)), stop_early=False)
    reduced, _ = check_model(read_model(dining_model(6)), stop_early=False, symmetry=True)
    assert (full.states, reduced.symmetric, reduced.symmetries) == (728, 728, 6)
    # an orbit holds at most 6 states, and most hold 6: a few configurations are fixed by
    # a rotation of order 2 or 3 (the same pattern around the ring)
    assert 728 / 6 < reduced.states == 129 < 728 / 5


def test_a_name_a_rule_or_a_property_reads_is_not_moved():
    ring = "%name a; %name b; %name c; %passive P : 2; %passive T : 0;\n"
    assert len(group_of(read_model(ring + "%rule r P[x,y] -> P[x,y].T; P[a,b] | P[b,c] | P[c,a];"))) == 3
    assert len(group_of(read_model(ring + "%rule r P[a,y] -> P[a,y].T; P[a,b] | P[b,c] | P[c,a];"))) == 1
    prop = "%property p !matches(P[a,b].T);"
    assert len(group_of(read_model(ring + "%rule r P[x,y] -> P[x,y].T; P[a,b] | P[b,c] | P[c,a];" + prop))) == 1


@settings(max_examples=80, deadline=None)
@given(bigraphs(ground=True))
def test_the_renamings_found_are_a_group_of_automorphisms(b):
    group = name_symmetries(b, frozenset())
    assert group[0] == {y: y for y in b.outer}
    keys = {tuple(sorted(g.items())) for g in group}
    assert len(keys) == len(group)
    for g in group:
        assert rename_names(b, g) == b
        for h in group:
            assert tuple(sorted({y: h[g[y]] for y in g}.items())) in keys


@settings(max_examples=300, deadline=None)
@given(bigraphs(ground=True, max_nodes=7), st.sets(st.sampled_from(NAMES), max_size=2))
# a name linked to two ports of one node, beside one linked to a port of each
@example(parse_term("C[x,x] | C[y,z]", SIGNATURE), set())
@example(parse_term("C[x,y] | C[y,x]", SIGNATURE), set())
# a link of more points than SHARED_UP_TO: a vertex of its own, beside links written as edges
@example(parse_term("C[x,x] | C[x,x] | B[x] | C[y,y] | C[y,y] | B[y] | C[z,w] | C[w,z]", SIGNATURE), set())
def test_the_renamings_found_are_every_renaming_that_maps_the_agent_onto_itself(b, fixed):
    """Against every permutation of the outer names that fixes ``fixed``: the renamings
    found are exactly those π with π(b) = b (none missed, none too many)."""
    import itertools

    names = sorted(b.outer - fixed)
    every = set()
    for images in itertools.permutations(names):
        g = {**{y: y for y in b.outer}, **dict(zip(names, images, strict=True))}
        if rename_names(b, g) == b:
            every.add(tuple(sorted(g.items())))
    found = {tuple(sorted(g.items())) for g in name_symmetries(b, frozenset(fixed))}
    assert found == every


@pytest.mark.parametrize("gap", [_Images.GAP, 1])
@settings(max_examples=150, deadline=None)
@given(st.lists(bigraphs(), min_size=1, max_size=4), st.permutations(sorted(NAMES)), st.permutations(sorted(NAMES)))
# siblings told apart only by their links: renamed, they change places in the key
@example([parse_term("B[x].(B[y] | B[z]) | B[w] | C[x,y]", SIGNATURE)], ["y", "x", "w", "z"], sorted(NAMES))
def test_the_key_of_an_image_stands_for_the_image(gap, bs, order, other):
    """NameRenamings' key of π(b) (what an exploration's visited set holds for it), for
    each π of two, asked for in turn for each bigraph, is equal to π(b) as
    rename_names builds it and to every bigraph equal to that, hashes as it does, and
    tells it from the others — the first time and from what it remembers, for
    bigraphs of several interfaces; with ranks spaced by 1, the images are ranked
    again at almost every new one, and put in order by the new ranks."""
    gs = [dict(zip(sorted(NAMES), o, strict=True)) for o in (order, other)]
    with patch.object(_Images, "GAP", gap):
        renamings = NameRenamings(gs)
        for b in [*bs, *bs]:
            for g, image_key in zip(gs, renamings.images(), strict=True):
                _the_key_stands_for_the_image(image_key, g, b, bs)


def _the_key_stands_for_the_image(image_key, g, b, bs):
    image = rename_names(b, {y: g[y] for y in b.outer})
    found = image_key(b)
    assert found == image and image == found and hash(found) == hash(image)
    assert {found: 1}.get(image) == 1 and {image: 1}.get(found) == 1
    for other in [*bs, *(rename_names(c, {y: g[y] for y in c.outer}) for c in bs)]:
        assert (found == other) == (image == other)
    assert (found == image_key(image)) == (image == rename_names(image, {y: g[y] for y in image.outer}))


def test_the_command_gives_the_states_both_ways():
    out = io.StringIO()
    assert main(["explore", str(corpus_root() / "bigmc" / "dining.bgm"), "--symmetry", "--json"], stdout=out) == 1
    assert '"states_in_orbits": 132' in out.getvalue() and '"symmetries": 5' in out.getvalue()
    err = io.StringIO()
    assert main(["explore", "paper_examples/ex3_10_grabber.bas", "--symmetry"], stderr=err) == 2
    assert "--symmetry reduces BGM models" in err.getvalue()


@pytest.mark.parametrize("gap", [_Images.GAP, 2, 1])
@settings(max_examples=100, deadline=None)
@given(
    st.lists(st.tuples(st.sampled_from("ab$"), st.integers(0, 30)), unique=True, min_size=1, max_size=40), st.randoms()
)
def test_a_place_s_images_are_put_in_the_order_of_the_tuples_they_are(gap, entries, random):
    """_Images ranks each renaming's image as it is made, wherever it falls among that
    renaming's earlier ones (here two renamings: an entry's images are the entry and
    the entry reversed); ranked again when no rank is left between two, a place's
    images sorted by rank are sorted as tuples, for each renaming apart."""
    with patch.object(_Images, "GAP", gap):
        images = _Images(lambda entry: (entry, entry[::-1]), 2)  # two renamings: each entry, and it reversed
        for entry in entries:  # made in the order drawn: each rank is given among the earlier ones
            images[entry]  # noqa: B018
        place = [images[entry] for entry in random.sample(entries, len(entries))]
        assert images.children(place, 0) == tuple(sorted(entries))
        assert images.children(place, 1) == tuple(sorted(entry[::-1] for entry in entries))
