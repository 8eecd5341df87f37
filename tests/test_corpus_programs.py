"""The example programs the original runtime ran (corpus README), as specs over the
corpus models (specs/corpus/*.bas): each reaches the outcome the README describes."""

from __future__ import annotations

from pathlib import Path

import pytest

from conftest import eager
from specs.language import load_spec

SPECS = Path(__file__).resolve().parents[1] / "specs" / "corpus"


def spec(name: str):
    return load_spec(str(SPECS / f"{name}.bas"))


def test_simple_ends_with_l0_u1_and_l1_u0():
    system = spec("simple")
    end = eager(system, until=lambda c: c.actor("mover") is None).last
    assert str(end.bigraph) == "l0:Location.u1:UAV[network] | l1:Location.u0:UAV[network]"
    greeted = [t for t in eager(system, until=lambda c: c.actor("mover") is None).steps if t.label.rule == "snd"]
    assert [str(t.label) for t in greeted] == ['⟨snd : mover, ⟨watcher ⇐ "hello"⟩⟩']


@pytest.mark.parametrize("name", ["rendezvous0", "rendezvous1", "rendezvous2"])
def test_rendezvous_brings_every_robot_to_l0(name):
    end = eager(spec(name)).last
    assert end.is_terminal() and not end.requests
    assert {end.bigraph.parent(f"r{i}") for i in range(5)} == {"l0"}


def test_rendezvous2_spawns_one_bigactor_per_linked_robot():
    steps = eager(spec("rendezvous2")).steps
    assert sorted(str(t.label) for t in steps if t.label.rule in ("new", "mgrt")) == [
        "⟨mgrt : leader.1, r1⟩",
        "⟨mgrt : leader.2, r2⟩",
        "⟨mgrt : leader.3, r3⟩",
        "⟨mgrt : leader.4, r4⟩",
        "⟨new : leader, leader.1⟩",
        "⟨new : leader, leader.2⟩",
        "⟨new : leader, leader.3⟩",
        "⟨new : leader, leader.4⟩",
    ]


def test_smartphone_uploads_the_photo_to_the_server():
    system = spec("smartphone")
    end = eager(system).last
    assert end.is_terminal() and not end.actors
    assert end.bigraph.parent("sp") == "street3" and end.bigraph.ports("sp") == ("network",)


def test_rep13_the_vessel_deploys_its_drifters_in_the_search_area():
    system = spec("rep13")

    def done(c):
        return c.actor("ship") is None and c.actor("uav") is None

    end = eager(system, until=done).last
    B = end.bigraph
    assert done(end)
    assert B.parent("vessel0") == "searchArea" and B.ports("vessel0") == ("wifi", "ais")
    assert {B.parent("drifter0"), B.parent("drifter1")} == {"searchArea"}
    assert B.parent("u0") == "airfield" and B.parent("tanker0") == "searchArea"
