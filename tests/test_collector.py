"""The collector during a search (checker.engine.collector): what exploration and trace
checking keep is frozen out of the collector's sight as they go, and given back at the
end — so that a space dropped afterwards is garbage like any other."""

from __future__ import annotations

import gc
import weakref

import pytest

from checker.engine import explore as exploring
from checker.engine.collector import YOUNG, kept_out_of_sight
from checker.engine.explore import explore
from semantics.bigraphs.bgm import read_model
from semantics.bigraphs.reactive_system import ReactiveSystem


class _Cycle:
    """An object in a reference cycle: only the collector frees it."""

    def __init__(self) -> None:
        self.me = self


def test_a_search_gives_back_what_it_froze_and_leaves_an_enclosing_freeze_alone():
    assert gc.get_freeze_count() == 0
    with kept_out_of_sight() as freeze:
        kept = _Cycle()
        freeze()
        assert gc.get_freeze_count() > 0
        with kept_out_of_sight():
            pass
        assert gc.get_freeze_count() > 0  # the inner search did not thaw the outer one's
    assert gc.get_freeze_count() == 0
    freed = weakref.ref(kept)
    del kept
    gc.collect()
    assert freed() is None  # given back: the collector frees it


def test_a_search_runs_the_collector_less_often_and_gives_its_thresholds_back():
    before = gc.get_threshold()
    with kept_out_of_sight():
        assert gc.get_threshold() == (max(YOUNG, before[0]), *before[1:])
    assert gc.get_threshold() == before


def test_an_explored_space_is_frozen_as_it_grows_and_thawed_at_the_end(monkeypatch: pytest.MonkeyPatch):
    freezes = []
    real = gc.freeze

    def counted() -> None:
        real()
        freezes.append(gc.get_freeze_count())

    monkeypatch.setattr(gc, "freeze", counted)
    monkeypatch.setattr(exploring, "FREEZE_EVERY", 4)
    model = read_model(f"%active A : 0; %active B : 0; %rule r A -> B; {' | '.join(['A'] * 11)};")
    space = explore(ReactiveSystem(model))  # k A's and 11 - k B's: 12 states
    assert space.states == 12
    assert len(freezes) == 3  # at the start, at the 4th and at the 8th new state
    assert gc.get_freeze_count() == 0
