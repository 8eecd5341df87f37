"""Fixtures shared by tests/ and paper_examples/: the thesis's city (Fig 2.3)."""

from __future__ import annotations

from pathlib import Path

import pytest

from semantics.bigraphs.bgm import Model, read_model

PAPER = Path(__file__).resolve().parent / "paper_examples"


def paper_model(name: str) -> Model:
    path = PAPER / name
    return read_model(path.read_text(encoding="utf-8"), str(path))


@pytest.fixture
def city_model() -> Model:
    return paper_model("fig2_3_city.bgm")


@pytest.fixture
def city(city_model):
    return city_model.agent


def paper_system(name: str):
    from specs.language import load_spec

    return load_spec(str(PAPER / name))


def read_as(system, **choices: str):
    """The system under other readings: ``read_as(s, nil="drop-host", atomic_rw="strict")``."""
    from dataclasses import replace

    return replace(system, readings=system.readings.choose_all((k.replace("_", "-"), v) for k, v in choices.items()))


def replay(system, script: list[str]):
    """The execution whose labels are ``script`` (each a prefix of the printed label,
    e.g. ``"⟨ctr : app2"``): at each step the one enabled transition whose label starts
    so.  Fails, saying what was enabled, if there is not exactly one."""
    from semantics.bigactors.executions import successors
    from semantics.transitions import Path as Execution

    c = system.initial()
    steps = []
    for k, wanted in enumerate(script, 1):
        enabled = successors(system, c)
        chosen = {str(t.label): t for t in enabled if str(t.label).startswith(wanted)}
        assert len(chosen) == 1, (
            f"step {k}: {wanted!r} matches {sorted(chosen)} among {[str(t.label) for t in enabled]}"
        )
        (t,) = chosen.values()
        steps.append(t)
        c = t.target
    return Execution(system.initial(), tuple(steps))


SERVING = ("obs", "ctr", "mgrt", "snd")


def eager(system, until=None, max_steps: int = 2000):
    """A fair execution that serves requests as soon as they are made: a serving step
    (⟨obs⟩ ⟨ctr⟩ ⟨mgrt⟩ ⟨snd⟩) whenever one is enabled, else a step of the bigActor that
    moved least recently, ⟨nil⟩ last; until ``until(c)`` holds or nothing is enabled."""
    from semantics.bigactors.executions import successors
    from semantics.transitions import Path as Execution

    c = system.initial()
    steps = []
    moved: dict[str, int] = {}
    while len(steps) < max_steps and not (until and until(c)):
        enabled = successors(system, c)
        if not enabled:
            break
        t = min(
            enabled, key=lambda t: (t.label.rule not in SERVING, t.label.rule == "nil", moved.get(t.label.actor, -1))
        )
        moved[t.label.actor] = len(steps)
        steps.append(t)
        c = t.target
    return Execution(system.initial(), tuple(steps))
