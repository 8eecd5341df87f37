"""Footprints (semantics.transitions.Footprint): every part of ⟨α | host | μ | η | B⟩
(and of P, β) that a step changes is among the parts its footprint says it writes, on
every step of every paper example's explored space.  Independence (the reduction that
will use it) is only as sound as this."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import pytest

from checker.engine.explore import Bounds, explore
from semantics.bigactors.configuration import Configuration
from semantics.bigactors.executions import BigActorSystem
from semantics.bigraphs.bgm import read_model
from semantics.bigraphs.bigraph import Bigraph, Region
from semantics.bigraphs.reactive_system import ReactiveSystem
from semantics.logical_space.configuration import SpatialConfiguration
from semantics.transitions import Footprint, Parts, Transition
from specs.language import load_spec

SPECS = sorted(Path("paper_examples").glob("*.bas"))


def changed_places(before: Bigraph, after: Bigraph) -> set[str]:
    """The nodes added, removed, or given another control, parent or ports."""
    found = set(before.nodes) ^ set(after.nodes)
    for v in set(before.nodes) & set(after.nodes):
        if (before.control_name(v), before.parent(v), before.ports(v)) != (
            after.control_name(v),
            after.parent(v),
            after.ports(v),
        ):
            found.add(v)
    return found


def changed_links(before: Bigraph, after: Bigraph) -> set[str]:
    links = set(before.outer) | set(before.edges) | set(after.outer) | set(after.edges)
    return {
        y
        for y in links
        if set(before.points(y) if y in before.outer | before.edges else ())
        != set(after.points(y) if y in after.outer | after.edges else ())
    }


def by_actor(pairs) -> dict[str, Counter]:
    table: dict[str, Counter] = {}
    for a, thing in pairs:
        table.setdefault(a, Counter())[thing] += 1
    return table


def differing(before: dict, after: dict) -> set[str]:
    return {k for k in before.keys() | after.keys() if before.get(k) != after.get(k)}


def unwritten(c: Configuration, t: Transition) -> list[str]:
    """What the step changed that its footprint does not say it writes."""
    d, w = c, t.target
    writes = t.footprint.writes
    problems = []
    if not differing(dict(d.actors), dict(w.actors)) <= writes.actors:
        problems.append(f"α of {differing(dict(d.actors), dict(w.actors)) - writes.actors}")
    if not differing(dict(d.hosts), dict(w.hosts)) <= writes.hosts:
        problems.append(f"host of {differing(dict(d.hosts), dict(w.hosts)) - writes.hosts}")
    mailbox = differing(by_actor((m.to, m.key()) for m in d.messages), by_actor((m.to, m.key()) for m in w.messages))
    if not mailbox <= writes.messages:
        problems.append(f"μ of {mailbox - writes.messages}")
    pending = differing(
        by_actor((r.actor, r.key()) for r in d.requests), by_actor((r.actor, r.key()) for r in w.requests)
    )
    if not pending <= writes.requests:
        problems.append(f"η of {pending - writes.requests}")
    problems += unwritten_bigraph(d.bigraph, w.bigraph, writes)
    if isinstance(d, SpatialConfiguration) and (d.physical != w.physical or d.beta != w.beta) and not writes.physical:
        problems.append("P or β")
    return problems


def unwritten_bigraph(before: Bigraph, after: Bigraph, writes: Parts) -> list[str]:
    problems = []
    places = changed_places(before, after) - {p for p in writes.places if isinstance(p, str)}
    if places:
        problems.append(f"the places {sorted(places)}")
    links = changed_links(before, after) - writes.links
    if links:
        problems.append(f"the links {sorted(links)}")
    return problems


@pytest.mark.parametrize("path", SPECS, ids=lambda p: p.name)
def test_every_change_a_step_makes_is_in_its_footprint(path: Path):
    system = load_spec(str(path))
    model = BigActorSystem(system)
    space = explore(model, bounds=Bounds(max_states=150))
    steps = 0
    for c in space.configurations:
        for t in model.transitions(c):
            assert t.footprint != Footprint(), f"{t.label} has no footprint"
            assert unwritten(c, t) == [], f"{t.label} writes what its footprint leaves out"
            steps += 1
    assert steps > 0


@pytest.mark.parametrize("name", ["fig2_3_city.bgm", "fig3_20_tokens.bgm", "fig4_17_oil_spill.bgm"])
def test_a_reactions_changes_are_in_its_footprint(name: str):
    brs = ReactiveSystem(read_model(Path("paper_examples", name).read_text(encoding="utf-8"), name))
    space = explore(brs, bounds=Bounds(max_states=60))
    for b in space.configurations:
        for t in brs.transitions(b):
            assert t.reaction is not None and unwritten_bigraph(b, t.target, t.footprint.writes) == []


def test_the_check_sees_a_change_left_out():
    """A ⟨ctr⟩ whose footprint forgot the places it writes is caught."""
    system = load_spec("paper_examples/ex3_5_app2_social2.bas")
    model = BigActorSystem(system)
    space = explore(model, bounds=Bounds(max_states=100))
    ctr = next((c, t) for c in space.configurations for t in model.transitions(c) if t.rule == "ctr")
    c, t = ctr
    forgetful = Transition(
        t.label,
        t.target,
        t.event,
        t.served,
        reaction=t.reaction,
        footprint=Footprint(t.footprint.reads, Parts(requests=t.footprint.writes.requests)),
    )
    assert any("places" in p for p in unwritten(c, forgetful))


def test_an_observation_s_footprint_names_the_nodes_of_its_own_bigraph():
    """Two bigraphs equal up to support (the same term, other anonymous ids) observed
    the same way: each ⟨obs⟩ footprint reads the places of its own bigraph, not those
    of the equal one observed before (equality would merge them)."""
    from types import SimpleNamespace

    from semantics.bigactors.rules import observing
    from semantics.bigraphs.queries import ChildrenOf, Host, interpret
    from semantics.bigraphs.signature import Signature

    K = Signature.of(Room=0, A=0)

    def room(ids: tuple[str, str]) -> Bigraph:
        return Bigraph(
            K,
            controls={"room": "Room", **dict.fromkeys(ids, "A")},
            parent={"room": Region(0), **dict.fromkeys(ids, "room")},
        )

    one, other = room(("#1", "#2")), room(("#7", "#8"))
    assert one == other
    for B in (one, other):
        observation = interpret(ChildrenOf(Host()), B, "room")
        footprint = observing(SimpleNamespace(bigraph=B, actors=()), "a", "room", observation)
        assert footprint.reads.places == {"room", *observation.nodes} and set(observation.nodes) <= set(B.nodes)
