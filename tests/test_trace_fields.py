"""Every field of docs/TRACE_FORMAT.md is checked: a valid trace with that one field
falsified is rejected, at that event.  The fields come from the document itself (its
rule table and its ``state`` item), so a field the format promises and the checker
ignores fails here, and so does a field the document drops while the writer still
writes it."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from checker.engine.scheduling import SeededScheduler
from checker.engine.simulate import simulate
from checker.traces.check import check_trace
from checker.traces.reading import Event, Trace
from checker.traces.writing import events
from conftest import paper_system
from semantics.bigactors.executions import BigActorSystem
from semantics.bigactors.system import System
from semantics.bigraphs.terms import format_term
from specs.language import load_spec

ROOT = Path(__file__).resolve().parent.parent
FORMAT = (ROOT / "docs" / "TRACE_FORMAT.md").read_text(encoding="utf-8")
UNCHECKED = {"rule", "seq", "time"}
"""``rule`` selects the rule; ``seq`` and ``time`` are reported, not used (the format says so)."""


def documented() -> dict[tuple[str, str], set[str]]:
    """(semantics, rule) ↦ the fields the rule table gives it."""
    table: dict[tuple[str, str], set[str]] = {}
    for semantics, rules, fields in re.findall(r"^\| (bigactor|logical-space) \| (.+?) \| (.+?) \|$", FORMAT, re.M):
        for rule in re.findall(r"`(\w+)`", rules):
            table[semantics, rule] = set(re.findall(r"`(\w+)`", fields))
    return table


def state_fields() -> set[str]:
    item = FORMAT[FORMAT.index("- `state`:") : FORMAT.index("- `seq`")]
    return set(re.findall(r"`(\w+)`", item.split(", e.g.")[0])) - {"state"}


def test_the_document_lists_every_rule_of_both_semantics():
    from semantics.bigactors.rules import RULES as BIGACTOR
    from semantics.logical_space.rules import RULES as LOGICAL_SPACE

    table = documented()
    assert {r for s, r in table if s == "bigactor"} == {f.__name__ for f in BIGACTOR}
    assert {r for s, r in table if s == "logical-space"} == {f.__name__ for f in LOGICAL_SPACE}
    assert state_fields() == {"bigraph", "hosts", "pending", "messages"}


def run_events(system: System, seed: int) -> list[Event]:
    run = simulate(BigActorSystem(system), SeededScheduler(system, seed, "fcfs").choose, max_steps=80)
    found = events(run.path, states=True)
    for e, t in zip(found, run.path.steps, strict=True):
        e["state"]["messages"] = len(t.target.messages)
    return [Event(k, e) for k, e in enumerate(found, start=2)]


EVERY_RULE = load_spec(str(ROOT / "tests" / "specs" / "every_rule.bas"))
TRACES = {
    "bigactor": (EVERY_RULE, run_events(EVERY_RULE, 1)),
    "logical-space": (paper_system("ex5_4_oil_spill.bas"), run_events(paper_system("ex5_4_oil_spill.bas"), 0)),
}
SPATIAL_ENV = paper_system("ex5_5_handover.bas")
TRACES["logical-space env"] = (SPATIAL_ENV, run_events(SPATIAL_ENV, 0))


def falsified(field: str, value, system: System):
    """A value of the field's kind that no step of the system could give it."""
    if field in ("actor", "child"):
        return "nobody"
    if field == "to":
        return "street0"  # a node no bigActor migrates to, and no bigActor's name
    if field in ("value", "observation"):
        return {"atom": "falsified"}
    if field == "cmd":
        return "observe(HOST)" if not value.startswith("observe") else "observe(PARENT(HOST))"
    if field == "query":
        return "PARENT(PARENT(HOST))" if value != "PARENT(PARENT(HOST))" else "HOST"
    if field == "reaction":
        return value.split("(")[0] + "(nowhere)"
    if field == "match":
        return value + 7
    if field == "event":
        return "no_such_event"
    raise AssertionError(f"no falsifier for {field}")


def cases():
    for (semantics, rule), fields in sorted(documented().items()):
        for field in sorted(fields - UNCHECKED):
            yield pytest.param(semantics, rule, field, id=f"{semantics}:{rule}.{field}")


def first_event(semantics: str, rule: str, field: str) -> tuple[System, list[Event], int]:
    for key, (system, trace) in TRACES.items():
        if key.split()[0] != semantics:
            continue
        for k, e in enumerate(trace):
            if e.rule == rule and field in e.data:
                return system, trace, k
    raise AssertionError(f"no trace of the tests has a {semantics} {rule} event with {field}: add one")


def rejected_at(system: System, trace: list[Event], k: int, data: dict) -> int | None:
    changed = [*trace[:k], Event(trace[k].line, data), *trace[k + 1 :]]
    verdict = check_trace(system, Trace("<falsified>", {"semantics": system.semantics, "complete": True}, changed))
    return None if verdict.verdict == "accepted" else verdict.rejected_at.line


@pytest.mark.parametrize("semantics, rule, field", list(cases()))
def test_a_falsified_field_is_rejected_at_its_event(semantics, rule, field):
    system, trace, k = first_event(semantics, rule, field)
    assert rejected_at(system, trace, k, trace[k].data) is None, "the trace as written is an execution"
    data = {**trace[k].data, field: falsified(field, trace[k].data[field], system)}
    assert rejected_at(system, trace, k, data) == trace[k].line


@pytest.mark.parametrize("field", sorted(state_fields()))
def test_a_falsified_state_is_rejected_at_its_event(field):
    """After the first ⟨ctr⟩ the bigraph is no longer c0's: c0's is a false state there."""
    system, trace = TRACES["bigactor"]
    k = next(k for k, e in enumerate(trace) if e.rule == "ctr")
    state = dict(trace[k].data["state"])
    state[field] = {
        "bigraph": format_term(system.initial().bigraph),
        "hosts": {a: "street0" for a in state["hosts"]},
        "pending": state["pending"] + 1,
        "messages": state["messages"] + 1,
    }[field]
    assert rejected_at(system, trace, k, {**trace[k].data, "state": state}) == trace[k].line


def test_a_bigraph_value_is_read_not_compared_as_text():
    """A runtime writes a bigraph its own way: siblings in another order, other spaces.
    The value is read with the model's signature and compared as a bigraph."""
    system = load_spec(str(ROOT / "tests" / "specs" / "race_once.bas"))
    trace = run_events(system, 0)
    k = next(k for k, e in enumerate(trace) if e.rule == "obs")
    written = trace[k].data["observation"]["bigraph"]
    parts = written.split(" | ")
    assert len(parts) > 1
    other = "|".join(reversed(parts))
    assert rejected_at(system, trace, k, {**trace[k].data, "observation": {"bigraph": other}}) is None
    wrong = other.replace("Token", "Bag", 1)
    assert rejected_at(system, trace, k, {**trace[k].data, "observation": {"bigraph": wrong}}) == trace[k].line


@pytest.mark.parametrize("key", sorted(TRACES))
def test_a_steps_value_fields_are_its_messages_value_as_the_writer_writes_it(key):
    """The checker compares a logged ``value`` or ``observation`` with the field of the
    step's own event (checker.traces.check ``same``): sound only if that field is the
    JSON of the value the step's message carries, for every rule that carries one."""
    from semantics.bigactors.values import to_json

    system, _ = TRACES[key]
    ts = BigActorSystem(system)
    run = simulate(ts, SeededScheduler(system, 3, "fcfs").choose, max_steps=80)
    compared = set()
    for c in [run.path.start, *(t.target for t in run.path.steps)]:
        for t in ts.transitions(c):
            for field in ("value", "observation"):
                if field in t.event:
                    assert t.message is not None, f"{t.label} has a {field} and no message"
                    assert t.event[field] == to_json(t.message.value), f"{t.label}: {field}"
                    compared.add(t.event["rule"])
    assert compared >= {"bigactor": {"rcv", "obs", "snd"}, "logical-space": {"sense", "rcv_obs"}}.get(key, set()), (
        compared
    )
    assert compared, "no step of the run carries a value"
