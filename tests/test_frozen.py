"""semantics.frozen.fast_init: the same records as the dataclass's own ``__init__``
makes — every field, defaults and default factories included — only faster; and no
record it cannot make the same way."""

from __future__ import annotations

import dataclasses
import pickle

import pytest
from hypothesis import given
from hypothesis import strategies as st

from semantics.frozen import fast_init
from semantics.transitions import Footprint, Label, Parts, RuleName, Transition


def _record(fast: bool) -> type:
    @dataclasses.dataclass(frozen=True)
    class Record:
        a: int
        b: str = "b"
        c: tuple = ()
        kept: list = dataclasses.field(default_factory=list, compare=False)

    return fast_init(Record) if fast else Record


FAST, SLOW = _record(True), _record(False)


@given(a=st.integers(), rest=st.fixed_dictionaries({}, optional={"b": st.text(), "c": st.tuples(st.integers())}))
def test_a_fast_record_is_the_record_the_dataclass_makes(a, rest):
    fast, slow = FAST(a, **rest), SLOW(a, **rest)
    assert dataclasses.asdict(fast) == dataclasses.asdict(slow)
    assert repr(fast).replace("FAST", "") == repr(slow).replace("SLOW", "")
    assert fast.kept == [] and fast.kept is not FAST(a).kept  # a factory's default is made anew
    assert FAST(a, **rest) == fast and hash(FAST(a, **rest)) == hash(fast)
    assert dataclasses.replace(fast, a=a + 1).a == a + 1
    with pytest.raises(dataclasses.FrozenInstanceError):
        fast.a = 0  # type: ignore[misc]


def test_the_records_of_a_step_are_made_whole():
    label = Label(RuleName.FUN, "a", ("x",))
    t = Transition(label, "c'", {"rule": "fun"})
    assert (t.label, t.target, t.event, t.served, t.footprint) == (label, "c'", {"rule": "fun"}, None, Footprint())
    assert Parts().places == frozenset() and pickle.loads(pickle.dumps(t)) == t


def test_a_record_it_cannot_make_the_same_way_is_refused():
    @dataclasses.dataclass(frozen=True)
    class Checked:
        a: int

        def __post_init__(self) -> None:
            assert self.a >= 0

    @dataclasses.dataclass(frozen=True, slots=True)
    class Slotted:
        a: int

    for cls in (Checked, Slotted):
        with pytest.raises(TypeError, match="not a plain frozen dataclass"):
            fast_init(cls)
