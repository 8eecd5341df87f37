"""Reading traces (../shared/TRACE_FORMAT.md, version 1): JSON Lines with an optional
header, or a state log (one bigraph term per line, the original runtime's logs).

A malformed line is an input error naming its line; unknown fields are kept.


    >>> looks_like_state_log("a_A | b_B"), looks_like_state_log('{"rule": "nil", "actor": "a"}')
    (True, False)
"""

from __future__ import annotations

import json
import time
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from typing import Any

from checker.loading import UserError, input_limit, open_input
from checker.traces.json_lines import loads_line
from semantics import budget

RULE_FIELDS = {
    "bigactor": {
        "nil": {"actor"},
        "fun": {"actor"},
        "new": {"actor", "child"},
        "rcv": {"actor", "value"},
        "req": {"actor", "cmd"},
        "obs": {"actor", "query", "observation"},
        "ctr": {"actor", "reaction", "match"},
        "mgrt": {"actor", "to"},
        "snd": {"actor", "to", "value"},
    },
    "logical-space": {
        "fun": {"actor"},
        "req_obs": {"actor", "query"},
        "sense": {"actor", "query", "observation"},
        "rcv_obs": {"actor", "value"},
        "req_ctr": {"actor", "reaction"},
        "actuate": {"actor", "reaction", "match"},
        "env": {"event", "physical"},
    },
}
RULE_FIELDS["actor"] = {r: RULE_FIELDS["bigactor"][r] for r in ("nil", "fun", "new", "rcv", "snd")}
COMMON = {"rule", "state", "seq", "time"}
_STRING_FIELDS = frozenset({"actor", "child", "to", "cmd", "query", "reaction", "event"})
_KNOWN = {
    semantics: {rule: fields | COMMON for rule, fields in table.items()} for semantics, table in RULE_FIELDS.items()
}
"""Every field an event of each rule may have, for each semantics (made once, read for every event)."""


@dataclass
class Event:
    line: int
    data: dict[str, Any]
    unknown: dict[str, Any] = field(default_factory=dict)
    """Fields the format does not define: kept, reported back."""

    @property
    def rule(self) -> str:
        return self.data["rule"]

    def __str__(self) -> str:
        shown = {k: v for k, v in self.data.items() if k not in ("seq", "time", "state")}
        return json.dumps(shown, ensure_ascii=False)


@dataclass
class Trace:
    source: str
    header: dict[str, Any]
    events: Iterable[Event]
    """A list (:func:`read_trace`), or read as it is checked (:func:`open_trace`)."""
    followed: bool = False
    """Whether the events come as a file is written (they end when the reader stops)."""

    @property
    def semantics(self) -> str:
        return self.header.get("semantics", "bigactor")

    @property
    def complete(self) -> bool:
        return bool(self.header.get("complete", True))


def looks_like_state_log(text: str) -> bool:
    for line in text.splitlines():
        if line.strip():
            return not line.lstrip().startswith("{")
    return False


def first_line(path: str) -> str:
    """The first line that is not blank ("" if none): what tells a state log from JSON Lines."""
    return next((line for _, line in _raw_lines(path, follow=False) if line.strip()), "")


FOLLOW_POLL = 0.2
"""How often (seconds) a followed trace is looked at again for new lines."""


def read_trace(path: str, semantics: str | None = None) -> Trace:
    """A JSON Lines trace, checked line by line against the format, read whole."""
    trace = open_trace(path, semantics)
    return Trace(trace.source, trace.header, list(trace.events))


def open_trace(path: str, semantics: str | None = None, *, follow: bool = False) -> Trace:
    """A JSON Lines trace whose events are read as they are taken, one line at a time
    (a line longer than the ``--max-input`` bound is an error), so that a trace of any
    length is checked in constant memory.  ``follow``: at the end of the file, wait for
    more lines (a trace still being written) — for ever, until the reader stops."""
    lines = _lines(path, follow)
    header: dict[str, Any] = {}
    first: tuple[int, dict] | None = None
    for number, data in lines:
        if "format" in data:
            header = _header(path, number, data)
        else:
            first = (number, data)
        break

    def events() -> Iterator[Event]:
        chosen = semantics or header.get("semantics", "bigactor")
        if first is not None:
            yield _event(path, *first, chosen)
        for number, data in lines:
            yield _event(path, number, data, chosen)

    return Trace(path, header, events(), follow)


def _header(path: str, number: int, data: dict) -> dict:
    if data.get("format") != "bigactor-trace":
        raise UserError(f"{path}:{number}: the header's format is {data.get('format')!r}, not 'bigactor-trace'")
    if data.get("version") != 1:
        raise UserError(f"{path}:{number}: trace format version {data.get('version')!r}; this checker reads version 1")
    if data.get("semantics", "bigactor") not in RULE_FIELDS:
        raise UserError(
            f"{path}:{number}: unknown semantics {data.get('semantics')!r} (known: bigactor, actor, logical-space)"
        )
    return data


def _lines(path: str, follow: bool) -> Iterator[tuple[int, dict]]:
    """Each non-empty line's number and JSON object."""
    for number, line in _raw_lines(path, follow):
        if not line.strip():
            continue
        try:
            data = loads_line(line)
        except json.JSONDecodeError as e:
            raise UserError(f"{path}:{number}: not JSON ({e.msg}, column {e.colno})") from None
        if not isinstance(data, dict):
            raise UserError(f"{path}:{number}: an event is a JSON object, not {type(data).__name__}")
        yield number, data


def _raw_lines(path: str, follow: bool) -> Iterator[tuple[int, str]]:
    limit = input_limit()
    with open_input(path) as f:
        if not follow:  # a line is whole when read: nothing is ever pending
            for number, line in enumerate(iter(lambda: f.readline(limit + 1), b""), start=1):
                yield number, _text(path, number, line, limit)
            return
        number, pending = 0, b""
        while True:
            chunk = f.readline(limit + 1 - len(pending))
            pending += chunk
            if not pending.endswith(b"\n") and len(pending) <= limit:
                if not chunk:  # the end for now (or a line being written): the rest comes later
                    time.sleep(FOLLOW_POLL)
                    budget.check()  # the bounds (and Ctrl-C) hold while the trace is awaited
                continue
            line, pending = pending, b""
            number += 1
            yield number, _text(path, number, line, limit)


def _text(path: str, number: int, line: bytes, limit: int) -> str:
    if len(line) > limit:
        raise UserError(f"{path}:{number}: a line longer than {limit} bytes (--max-input MB raises the bound)")
    try:
        return line.decode("utf-8")
    except UnicodeDecodeError as e:
        raise UserError(f"{path}:{number}: not UTF-8 text (byte {e.start})") from None


def _check_state(path: str, number: int, state: Any) -> None:
    """A ``state`` snapshot: ``bigraph`` a term, ``hosts`` names to nodes, counts as counts."""
    if not isinstance(state, dict):
        raise UserError(f"{path}:{number}: state must be an object")
    if "bigraph" in state and not isinstance(state["bigraph"], str):
        raise UserError(f"{path}:{number}: state.bigraph must be a term (a string)")
    hosts = state.get("hosts")
    if hosts is not None and not (isinstance(hosts, dict) and all(isinstance(v, str) for v in hosts.values())):
        raise UserError(f"{path}:{number}: state.hosts must map bigActor names to node names")
    for count in ("pending", "messages"):
        if count in state and (not isinstance(state[count], int) or isinstance(state[count], bool) or state[count] < 0):
            raise UserError(f"{path}:{number}: state.{count} must be a count (a whole number, 0 or more)")


def _event(path: str, number: int, data: dict, semantics: str) -> Event:
    rule = data.get("rule")
    table = RULE_FIELDS[semantics]
    if rule is None:
        raise UserError(f"{path}:{number}: an event needs a rule")
    if not isinstance(rule, str):
        raise UserError(f"{path}:{number}: rule must be a string (the rule's name), not {json.dumps(rule)}")
    if rule not in table:
        raise UserError(
            f"{path}:{number}: unknown rule {rule!r} for the {semantics} semantics (rules: {', '.join(table)})"
        )
    if "state" in data:
        _check_state(path, number, data["state"])
    for name, value in data.items():  # an event has a few fields: these are fewer than the names
        if name in _STRING_FIELDS and not isinstance(value, str):
            raise UserError(f"{path}:{number}: {name} must be a string")
    if "match" in data and not (
        isinstance(data["match"], int)
        or (isinstance(data["match"], list) and all(isinstance(n, str) for n in data["match"]))
    ):
        raise UserError(f"{path}:{number}: match must be an index or a list of node names")
    known = _KNOWN[semantics][rule]
    return Event(number, data, {k: v for k, v in data.items() if k not in known})
