"""A trace's values and states written as another runtime writes them (TRACE_FORMAT.md,
"Values"): read with the model — its signature, its node identities (D1), its declared
link names — and compared as values, each event's fields on their own.  A field that
cannot be read is an input error with its line, not a rejection."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from checker.traces.check import check_trace
from checker.traces.reading import Event, Trace
from semantics.bigactors.system import System
from specs.language import load_spec

ROOT = Path(__file__).resolve().parent.parent
EVERY_RULE = load_spec(str(ROOT / "tests" / "specs" / "every_rule.bas"))
ORIGINAL = [
    Event(k, json.loads(line))
    for k, line in enumerate(
        (ROOT / "tests" / "specs" / "traces" / "every_rule.jsonl").read_text().splitlines()[1:], start=2
    )
]
"""tests/specs/traces/every_rule.jsonl, as our writer wrote it (its lines numbered from
the header's 1: the event of seq k is on line k + 1)."""
VIEW = "sp:Smart[e].$0"
"""The bigraph the trace's bigActor app observes, receives and sends on."""


def check(system: System, events: list[Event]):
    return check_trace(system, Trace("<written otherwise>", {"semantics": system.semantics, "complete": True}, events))


def rewritten(changes: dict[int, dict]) -> list[Event]:
    """The trace with the events of the given seq changed (their other fields kept)."""
    return [Event(e.line, {**e.data, **changes.get(e.data["seq"], {})}) for e in ORIGINAL]


def test_the_trace_as_our_writer_wrote_it_is_accepted():
    assert [e.data["value"] for e in ORIGINAL if e.data["seq"] in (4, 17)] == [{"bigraph": VIEW}] * 2
    assert check(EVERY_RULE, ORIGINAL).verdict == "accepted"


def test_each_value_is_read_from_its_own_event():
    """The ⟨rcv⟩ at seq 4 and the ⟨snd⟩ at seq 17 both carry a bigraph written with
    brackets our writer leaves out.  Read, each is its own event's: the second, falsified
    (another link), is rejected at its line even though the first was read right."""
    other = "(sp:Smart[e].($0))"
    assert check(
        EVERY_RULE, rewritten({4: {"value": {"bigraph": other}}, 17: {"value": {"bigraph": other}}})
    ).verdict == ("accepted")
    wrong = rewritten({4: {"value": {"bigraph": other}}, 17: {"value": {"bigraph": "(sp:Smart[f].($0))"}}})
    verdict = check(EVERY_RULE, wrong)
    assert verdict.verdict == "rejected" and verdict.rejected_at.data["seq"] == 17
    assert verdict.reasons[0].endswith(f"but the event's value is sp:Smart[f].$0, this step's {VIEW}")


def test_a_value_that_is_not_one_is_an_input_error_with_its_line():
    with pytest.raises(ValueError, match=r"^line 5: value is not a value: <trace value>:1:\d+: "):
        check(EVERY_RULE, rewritten({4: {"value": {"bigraph": "sp:Smart["}}}))


MAP_SPEC = """
system plain_map;
semantics actor;
actor app { send(social, {"b": 1, "a": 2}); }
actor social { ready(x); }
"""


def test_a_plain_actor_value_is_read_without_a_model(tmp_path):
    """Plain actors (Fig 3.13 without bigraphs) have no model: a map whose entries come in
    another order than our writer's is still read, and a wrong one rejected."""
    spec = tmp_path / "plain_map.bas"
    spec.write_text(MAP_SPEC, encoding="utf-8")
    system = load_spec(str(spec))

    def sent(entries):
        value = {"map": entries}
        return [
            Event(1, {"rule": "snd", "actor": "app", "to": "social", "value": value}),
            Event(2, {"rule": "rcv", "actor": "social", "value": value}),
        ]

    assert check(system, sent([["b", 1], ["a", 2]])).verdict == "accepted"
    verdict = check(system, sent([["b", 2], ["a", 1]]))
    assert verdict.verdict == "rejected" and verdict.rejected_at.line == 1


BARE = (
    "street0[road].(build0 | build1) | street1[road].(build2 | build3) | street2[road].sp[e] | "
    "street3[road].wlan0[network] | street4[road].wlan1[network] | street5[e0].wlan2[network].srv[network]"
)
"""c0 of every_rule.bas written with bare identities (D1: a bare name the model knows
as a node's id is that node, not a control)."""


def test_a_state_bigraph_is_read_with_the_models_identities():
    assert check(EVERY_RULE, rewritten({1: {"state": {"bigraph": BARE}}})).verdict == "accepted"
    moved = BARE.replace(
        "street2[road].sp[e] | street3[road].wlan0[network]", "street2[road] | street3[road].(sp[e] | wlan0[network])"
    )
    verdict = check(EVERY_RULE, rewritten({1: {"state": {"bigraph": moved}}}))
    assert verdict.verdict == "rejected" and verdict.rejected_at.data["seq"] == 1
    assert "the state's bigraph is street0[road]" in verdict.reasons[0]


def test_a_state_bigraph_that_does_not_read_is_an_input_error_with_its_line():
    with pytest.raises(ValueError, match=r"^line 2 state\.bigraph:1:1: "):
        check(EVERY_RULE, rewritten({1: {"state": {"bigraph": "street0.(build0)"}}}))


def test_a_state_bigraph_of_plain_actors_is_an_input_error(tmp_path):
    spec = tmp_path / "plain_map.bas"
    spec.write_text(MAP_SPEC, encoding="utf-8")
    event = {"rule": "snd", "actor": "app", "to": "social", "state": {"bigraph": "a:A"}}
    with pytest.raises(ValueError, match="^line 1: state.bigraph: plain actors have no bigraph"):
        check(load_spec(str(spec)), [Event(1, event)])


IDLE_MODEL = """
%active Box : 0;
%name spare;
%rule OPEN box -> box;
box:Box;
"""


def test_a_state_bigraph_is_read_with_the_models_declared_names(tmp_path):
    """A declared link name (%name) is in the outer face even where nothing links to
    it: the state's bigraph ``box:Box`` is the model's agent, ``spare`` idle."""
    (tmp_path / "idle.bgm").write_text(IDLE_MODEL, encoding="utf-8")
    spec = tmp_path / "idle.bas"
    spec.write_text('system idle;\nmodel "idle.bgm";\nbigactor a hosted_at box { observe(HOST); }\n', encoding="utf-8")
    system = load_spec(str(spec))
    assert "spare" in system.initial().bigraph.outer
    event = {"rule": "req", "actor": "a", "cmd": "observe(HOST)", "state": {"bigraph": "box:Box"}}
    assert check(system, [Event(1, event)]).verdict == "accepted"


RACE_ONCE = load_spec(str(ROOT / "tests" / "specs" / "race_once.bas"))


def test_a_request_is_read_as_the_program_writes_it_or_with_its_arguments_evaluated():
    """A runtime logs ``control(GRAB(t0))`` where the program says
    ``control(GRAB(first(tokens)))``: both are the ⟨req⟩ of that step, nothing else is."""
    steps = [
        {"rule": "fun", "actor": "grabber0"},
        {"rule": "req", "actor": "grabber0", "cmd": "observe(CHILDREN(PARENT(HOST)))"},
        {"rule": "obs", "actor": "grabber0"},
        {"rule": "rcv", "actor": "grabber0"},
        {"rule": "fun", "actor": "grabber0"},
        {"rule": "fun", "actor": "grabber0"},
    ]

    def requesting(cmd: str):
        return check(
            RACE_ONCE,
            [Event(k, e) for k, e in enumerate([*steps, {"rule": "req", "actor": "grabber0", "cmd": cmd}], 2)],
        )

    assert requesting("control(GRAB(first(tokens)))").verdict == "accepted"
    assert requesting("control(GRAB( t0 ))").verdict == "accepted"
    verdict = requesting("control(GRAB(t1))")
    assert verdict.verdict == "rejected" and verdict.reasons[0] == (
        "⟨req : grabber0, control(GRAB(first(tokens)))⟩ happens, but the event requests control(GRAB(t1)); "
        "grabber0 requests control(GRAB(first(tokens))) (control(GRAB(t0)))"
    )
