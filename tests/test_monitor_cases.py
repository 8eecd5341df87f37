"""The monitors of Defs 3.4, 3.13, 3.14 and Thm 3.2's single bigActor on the cases
mutation testing found no test for: FCFS started where a request is already pending,
the words of a refusal that names several bigActors or links, a start with no bigActor
or with two, and every pair of three bigActors whose areas meet."""

from __future__ import annotations

from pathlib import Path

import pytest

from checker.engine.checking import explore_system
from checker.engine.monitors import AtomicReadWrite, Monitor, MonitorStep, Partitioning, SingleActor
from conftest import paper_system, replay
from specs.language import load_spec

SPECS = Path(__file__).resolve().parent / "specs"


def spec(name: str):
    return load_spec(str(SPECS / name))


def last_step(monitor: Monitor, system, script: list[str]) -> MonitorStep:
    """What ``monitor`` says of the last step of the execution ``script`` (see replay),
    every step before it within the monitor's discipline."""
    path = replay(system, script)
    state = monitor.start(system, path.start)
    for c, t in zip(path.configurations, path.steps[:-1], strict=False):
        step = monitor.step(system, state, c, t)
        assert step.ok, step.reason
        state = step.state
    return monitor.step(system, state, path.configurations[-2], path.steps[-1])


def test_fcfs_from_a_configuration_with_a_request_pending():
    """Def 3.4 (``fcfs = literal``) from where grabberBA0 has asked for t0 (Example 3.11):
    that request starts as nobody's overtaken, so serving it at once keeps FCFS; the
    first violation is to serve it after the younger request for t1."""
    system = paper_system("ex3_11_grabbers.bas")
    asked = replay(system, ["⟨req : grabberBA0"]).configurations[-1]
    _, (fcfs,) = explore_system(system, ["fcfs"], start=asked)
    assert fcfs.verdict == "violated"
    assert fcfs.reason == (
        "⟨ctr : grabberBA0, GRAB(t0)⟩ serves (grabberBA0, control(GRAB(t0))), but a younger request was "
        "served before it (Def 3.4)"
    )
    assert [str(label) for label in fcfs.counterexample.labels] == [
        "⟨req : grabberBA0, control(GRAB(t1))⟩",
        "⟨ctr : grabberBA0, GRAB(t1)⟩",
        "⟨ctr : grabberBA0, GRAB(t0)⟩",
    ]


REFUSALS = [
    pytest.param(
        AtomicReadWrite(strict=True),
        "two_readers.bas",
        ["⟨req : a", "⟨obs : a", "⟨req : b", "⟨obs : b", "⟨req : c", "⟨ctr : c"],
        "⟨ctr : c, GRAB(t0)⟩ acts while a, b read and has not yet written (Def 3.13)",
        id="atomic-rw-strict-two-windows-open",
    ),
    pytest.param(
        SingleActor(for_all=True),
        "two_end.bas",
        ["⟨nil : a"],
        "⟨nil : a⟩ leaves α = {b}, not {a, b} (Thm 3.2)",
        id="single-actor-for-all-an-ending",
    ),
]


@pytest.mark.parametrize(("monitor", "name", "script", "reason"), REFUSALS)
def test_a_refusal_names_every_bigactor_it_is_about(monitor, name, script, reason):
    """Def 3.13 read strictly: c may not act while a's and b's read-write windows are
    open, and both are named.  Thm 3.2's α_i = {a} for all i: when a of α = {a, b} ends,
    what is left is named against all of α."""
    step = last_step(monitor, spec(name), script)
    assert not step.ok and step.reason == reason


@pytest.mark.parametrize(
    ("name", "for_all", "holds"),
    [
        ("nobody.bas", True, False),
        ("nobody.bas", False, True),
        ("two_end.bas", True, False),
        ("two_end.bas", False, False),
    ],
)
def test_a_single_bigactor_at_c0(name, for_all, holds):
    """Thm 3.2's hypothesis at c0: ``single-actor = for-all`` asks for α = {a}, exactly
    one bigActor, which a c0 with none lacks; ``at-most-one`` allows none, not two."""
    system = spec(name)
    assert SingleActor(for_all=for_all).holds_at(system.initial()) is holds


@pytest.mark.parametrize(
    ("name", "problems"),
    [
        (
            "three_bots.bas",
            [
                "the areas of influence of a and b share #0",
                "the areas of influence of a and c share #0",
                "the areas of influence of b and c share #0",
            ],
        ),
        ("two_links.bas", ["the areas of influence of a and b share the links v, w"]),
    ],
)
def test_partitioning_at_c0_names_every_pair_and_every_shared_link(name, problems):
    """Def 3.14 for every i and j: each pair of bigActors whose areas of influence meet
    is reported, whichever pairs before it did (the box #0 is in the area of all three);
    two areas with no node in common that share links are reported with every link."""
    system = spec(name)
    assert Partitioning().violations_at_start(system, system.initial()) == problems
