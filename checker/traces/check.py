"""Checking a recorded trace against the semantics (docs/TRACE_FORMAT.md).

The trace is replayed over a *set* of candidate configurations — a log rarely pins one
down — kept as a table keyed by configuration (its fingerprint, with exact comparison),
so that two ways to the same configuration are one candidate: nondeterminism costs the
width of the frontier, not a search over histories.  Each event keeps the candidates'
successors that it describes: the rule, and whatever fields and state it gives (what it
leaves out is unknown, not wrong).

In a partial trace (``complete: false``, or ``--partial``) up to ``max_inserted`` steps the
log does not show — ⟨fun⟩ ⟨rcv⟩ ⟨req⟩ ⟨new⟩ ⟨nil⟩ — may come before an event, only where
they lead to a configuration in which that event happens, and as few as that needs.

The verdict is ``accepted``, with a derivation (each event's rule instance, the
inserted steps marked), or ``rejected`` at the first event no candidate explains, with
what each candidate offered instead and why the event's rule could not fire.


    >>> from specs.language import load_spec
    >>> from semantics.bigactors.executions import BigActorSystem
    >>> from checker.engine.scheduling import SeededScheduler
    >>> from checker.engine.simulate import simulate
    >>> from checker.traces.reading import Event, Trace
    >>> from checker.traces.writing import events
    >>> system = load_spec("paper_examples/ex3_5_app2_social2.bas")
    >>> run = simulate(BigActorSystem(system), SeededScheduler(system, 6, "fcfs").choose, max_steps=100)
    >>> trace = Trace("<run>", {"semantics": "bigactor"}, [Event(k, e) for k, e in enumerate(events(run.path), 2)])
    >>> check_trace(system, trace).verdict
    'accepted'
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sized
from dataclasses import dataclass, field
from functools import cache
from typing import Any

from checker.engine.budget import STOPPING, limits, stop_of
from checker.engine.collector import kept_out_of_sight
from checker.loading import UserError
from checker.traces.reading import Event, Trace, read_trace
from semantics import budget
from semantics.bigactors.configuration import Configuration
from semantics.bigactors.executions import explain, successors
from semantics.bigactors.system import System
from semantics.bigactors.values import Value, canonical, from_json, show, to_json
from semantics.bigraphs.bigraph import Bigraph
from semantics.bigraphs.queries import parse_query
from semantics.bigraphs.terms import parse_term
from semantics.errors import SourceError
from semantics.transitions import COMMAND_OF, Label, Path, RuleName, Transition

INSERTABLE = (
    RuleName.FUN,
    RuleName.RCV,
    RuleName.REQ,
    RuleName.NEW,
    RuleName.NIL,
    RuleName.REQ_OBS,
    RuleName.RCV_OBS,
    RuleName.REQ_CTR,
)
"""The kinds of step a partial trace may leave out (TRACE_FORMAT.md, "Partial traces")."""


@dataclass
class DerivationStep:
    """One step of a derivation: the event that explains it (None if inserted)."""

    event: Event | None
    label: str
    instance: dict[str, Any]

    def to_json(self) -> dict[str, Any]:
        return {
            "line": self.event.line if self.event else None,
            "inserted": self.event is None,
            "label": self.label,
            "instance": self.instance,
        }


@dataclass
class TraceVerdict:
    verdict: str
    """``accepted``, ``rejected``, or ``unknown`` (a bound or an interruption came first)."""
    events: int
    explained: int
    """How many events (from the first) are explained."""
    derivation: list[DerivationStep] = field(default_factory=list)
    rejected_at: Event | None = None
    reasons: list[str] = field(default_factory=list)
    max_frontier: int = 1
    inserted: int = 0
    unknown_fields: list[tuple[int, dict]] = field(default_factory=list)
    end: list[str] = field(default_factory=list)
    """Remarks on the last configuration (requests never served, …)."""
    stop: str = ""
    """For ``unknown``: the bound (or interruption) that ended the replay."""
    read_whole: bool = True
    """Whether ``events`` counts the whole trace (a stream stopped early: those read)."""
    unknown_more: int = 0
    """The lines with undefined fields past the first UNKNOWN_SHOWN (counted, not listed)."""

    def to_json(self) -> dict:
        return {
            "verdict": self.verdict,
            "events": self.events,
            "explained": self.explained,
            "max_frontier": self.max_frontier,
            "inserted": self.inserted,
            "rejected_at": None
            if self.rejected_at is None
            else {"line": self.rejected_at.line, "event": self.rejected_at.data},
            "reasons": self.reasons,
            "derivation": [s.to_json() for s in self.derivation],
            "unknown_fields": [{"line": line, "fields": fields} for line, fields in self.unknown_fields],
            **({"unknown_fields_more": self.unknown_more} if self.unknown_more else {}),
            "end": self.end,
            **({"stopped": self.stop} if self.stop else {}),
        }


def _normal(text: str) -> str:
    return "".join(text.split())


class _EventMatcher:
    """Whether a transition is an instance of an event, and if not, why not."""

    def __init__(self, system: System) -> None:
        self.system = system
        self.values: dict[tuple[int, str], Value] = {}
        """Each event's value fields, by (line, field), as read."""
        self.bigraphs: dict[int, Bigraph] = {}
        """Each event's ``state.bigraph``, by line, as read."""

    def forget(self) -> None:
        """Drop what was read of the events before (the next event is another line)."""
        self.values.clear()
        self.bigraphs.clear()

    def value(self, event: Event, name: str) -> Value:
        return _once(self.values, (event.line, name), lambda: self._read_value(event, name))

    def _read_value(self, event: Event, name: str) -> Value:
        signature = self.system.model.signature if self.system.model else None
        try:
            return from_json(event.data[name], signature)
        except (ValueError, SourceError) as e:
            raise _BadEvent(f"line {event.line}: {name} is not a value: {e}") from None

    def same(self, event: Event, name: str, t: Transition) -> bool:
        """Whether the event's field denotes the value of t's message.  A field written
        as our writer writes the value — as t's own event has it — denotes it (printing
        round-trips); otherwise it is read."""
        value = t.message.value
        if event.data[name] == (t.event[name] if name in t.event else to_json(value)):
            return True
        read = self.value(event, name)
        return canonical(read) == canonical(value) and (not isinstance(read, Bigraph) or read == value)

    def mismatch(self, event: Event, t: Transition) -> str | None:
        d = event.data
        e = t.event
        if "actor" in d and d["actor"] != t.label.actor:
            return f"the event's bigActor is {d['actor']}, this step's {t.label.actor}"
        rule = event.rule
        if rule == RuleName.NEW and "child" in d and d["child"] != e["child"]:
            return f"the event's new bigActor is {d['child']}, this step creates {e['child']}"
        if rule == RuleName.REQ and "cmd" in d:
            evaluated = _evaluated(t)
            if _normal(d["cmd"]) not in {_normal(e["cmd"]), _normal(evaluated)}:
                values = f" ({evaluated})" if _normal(evaluated) != _normal(e["cmd"]) else ""
                return f"the event requests {d['cmd']}; {t.label.actor} requests {e['cmd']}{values}"
        if rule in (RuleName.REQ_OBS, RuleName.SENSE) and "query" in d and _query_text(d["query"], event) != e["query"]:
            return f"the event observes {d['query']}; this step observes {e['query']}"
        if rule in (RuleName.SENSE, RuleName.RCV_OBS) and ("observation" in d or "value" in d):
            field = "observation" if "observation" in d else "value"
            if not self.same(event, field, t):
                return f"the event's {field} is {show(self.value(event, field))}, the semantics gives {show(t.message.value)}"
        if rule == RuleName.ENV and "event" in d and d["event"] != e["event"]:
            return f"the event is {d['event']}; this step is {e['event']}"
        if rule == RuleName.OBS:
            if "query" in d and _query_text(d["query"], event) != str(t.served.command.query):
                return f"the event observes {d['query']}; the request is observe({t.served.command.query})"
            if "observation" in d and not self.same(event, "observation", t):
                return f"the event's observation is {show(self.value(event, 'observation'))}, the semantics gives {show(t.message.value)}"
        if rule in (RuleName.RCV, RuleName.SND) and "value" in d and not self.same(event, "value", t):
            return f"the event's value is {show(self.value(event, 'value'))}, this step's {show(t.message.value)}"
        if rule in (RuleName.SND, RuleName.MGRT) and "to" in d and d["to"] != e["to"]:
            return f"the event goes to {d['to']}, this step to {e['to']}"
        if rule in (RuleName.CTR, RuleName.REQ_CTR, RuleName.ACTUATE):
            if "reaction" in d and _normal(d["reaction"]) != _normal(e["reaction"]):
                return f"the event's reaction is {d['reaction']}, this step's {e['reaction']}"
            match = d.get("match") if rule != RuleName.REQ_CTR else None
            if isinstance(match, int) and match != e["match"]:
                return f"the event names occurrence {match}, this step is occurrence {e['match']}"
            if isinstance(match, list) and frozenset(match) != t.matched:
                return (
                    f"the event's redex is at {', '.join(sorted(match))}, this step's at {', '.join(sorted(t.matched))}"
                )
        if "state" in d:
            return self.state_mismatch(event, t.target)
        return None

    def state_mismatch(self, event: Event, c: Configuration) -> str | None:
        state = event.data["state"]
        if "bigraph" in state:
            expected = _once(self.bigraphs, event.line, lambda: self._read_bigraph(event))
            if expected != c.bigraph:
                return f"the state's bigraph is {state['bigraph']}, the semantics gives {c.bigraph}"
        for actor, node in (state.get("hosts") or {}).items():
            if c.host(actor) != node:
                return f"the state has {actor} at {node}, the semantics at {c.host(actor)}"
        if "pending" in state and state["pending"] != len(c.requests):
            return f"the state has {state['pending']} pending requests, the semantics {len(c.requests)}"
        if "messages" in state and state["messages"] != len(c.messages):
            return f"the state has {state['messages']} pending messages, the semantics {len(c.messages)}"
        return None

    def _read_bigraph(self, event: Event) -> Bigraph:
        model = self.system.model
        if model is None:
            raise _BadEvent(f"line {event.line}: state.bigraph: plain actors have no bigraph")
        try:
            return parse_term(
                event.data["state"]["bigraph"],
                model.signature,
                names=model.names,
                ids=model.ids,
                source=f"line {event.line} state.bigraph",
            )
        except SourceError as e:
            raise _BadEvent(str(e)) from None


def _once(table: dict, key, read: Callable[[], Any]) -> Any:
    """``read()``, once per key: an event is matched against every candidate's steps,
    its fields read for the first only."""
    if key not in table:
        table[key] = read()
    return table[key]


class _BadEvent(Exception):
    """An event whose content cannot be read (an input error, not a rejection)."""


@cache
def _read_query(text: str) -> str:
    return str(parse_query(text))


def _query_text(text: str, event: Event) -> str:
    try:
        return _read_query(text)
    except SourceError as e:
        raise _BadEvent(f"line {event.line}: query: {e.message}") from None


def _evaluated(t: Transition) -> str:
    """A request as a runtime would log it: its arguments' values."""
    r = t.target.requests[-1]  # ⟨req⟩ puts its request last in η (Fig 3.13)
    c = r.command
    kind = r.kind
    if kind == "send":
        return f"send({c.to}, {show(c.value)})"
    if kind == "observe":
        return f"observe({c.query})"
    if kind == "control":
        return f"control({c.call})"
    return f"migrate({c.to})"


class _Candidates:
    """The candidate configurations after an event, each once, with its derivation's
    id.  A lone candidate — the common case for a complete trace — is never hashed."""

    def __init__(self) -> None:
        self._lone: tuple[Configuration, int] | None = None
        self._table: dict[Configuration, int] = {}

    def add(self, c: Configuration, tid: int) -> None:
        if self._lone is None and not self._table:
            self._lone = (c, tid)
            return
        if self._lone is not None:
            self._table[self._lone[0]] = self._lone[1]
            self._lone = None
        self._table[c] = tid

    def __contains__(self, c: Configuration) -> bool:
        if self._lone is not None:
            return self._lone[0] == c
        return bool(self._table) and c in self._table

    def items(self):
        return (self._lone,) if self._lone is not None else self._table.items()

    def __iter__(self):
        return (c for c, _ in self.items())

    def __len__(self) -> int:
        return 1 if self._lone is not None else len(self._table)


UNKNOWN_SHOWN = 20
"""The lines with fields the format does not define that a verdict lists (the others it
counts): a trace of a million events, each with such a field, is not reported whole."""

Sink = Callable[[DerivationStep], None]
"""Where a derivation goes, step by step, as the trace determines it."""

# A derivation being built, as a chain back to where it was last given to the sink:
# (the node before, or None; the steps since, each (event or None if inserted, label, instance)).
_Node = tuple[Any, list[tuple[Event | None, Label, dict]]]


def check_trace(
    system: System,
    trace: Trace,
    *,
    partial: bool | None = None,
    max_inserted: int = 2,
    timeout: float | None = None,
    max_memory_mb: float | None = None,
    derivation: Sink | None = None,
) -> TraceVerdict:
    """Replay ``trace`` from the system's initial configuration.  Raises ValueError for
    an event whose content cannot be read (an input error).  A time or memory bound, or
    Ctrl-C, ends the replay with verdict ``unknown`` and the events explained so far.

    The trace is read once, as its events come (:func:`~checker.traces.reading.open_trace`
    reads them from the file as they are taken).  Each step of the derivation is given
    to ``derivation`` as soon as it is certain — when one candidate configuration is
    left, every step before it is — and then forgotten, so that memory does not grow
    with the trace; without ``derivation`` the steps are kept in the verdict."""
    # The trace and the system live as long as the replay: moved out of the collector's
    # sight, they are not walked at every collection (a third of the time otherwise).
    verdict = TraceVerdict("accepted", 0, 0)
    sink = derivation if derivation is not None else verdict.derivation.append
    with kept_out_of_sight(), limits(timeout, max_memory_mb):
        _replay(system, trace, (not trace.complete) if partial is None else partial, max_inserted, verdict, sink)
    return verdict


def _replay(system: System, trace: Trace, partial: bool, max_inserted: int, verdict: TraceVerdict, sink: Sink) -> None:
    matcher = _EventMatcher(system)
    rules = {r.__name__: r for r in system.rules}  # the semantics' rules by their labels (ctr, …)
    frontier = _Candidates()
    frontier.add(system.initial(), (None, []))
    events = iter(trace.events)
    length = len(trace.events) if isinstance(trace.events, Sized) else None  # a stream's is known at its end
    try:
        for k, event in enumerate(events):
            verdict.events = length if length is not None else k + 1
            if event.unknown:
                if len(verdict.unknown_fields) < UNKNOWN_SHOWN:
                    verdict.unknown_fields.append((event.line, event.unknown))
                else:
                    verdict.unknown_more += 1
            budget.check()  # the bounds hold along a trace, however long (a rule of one bigActor checks none)
            rule = rules.get(event.rule)
            if rule is None:
                raise ValueError(f"line {event.line}: the {system.semantics} semantics has no rule {event.rule}")
            matcher.forget()  # what it read of the event before
            following = _Candidates()
            for c, node in frontier.items():
                for path, t in _instances(system, c, event, rule, matcher, max_inserted if partial else 0):
                    if t.target in following:
                        continue
                    # labels are printed only for the steps given to the sink
                    steps = [(None, s.label, s.event) for s in path] if path else []
                    steps.append((event, t.label, t.event))
                    following.add(t.target, (node, steps))
            if not following:
                verdict.verdict = "rejected"
                verdict.explained = k
                verdict.rejected_at = event
                verdict.reasons = _reasons(system, frontier, event, rule, matcher)
                _give(next(iter(frontier.items()))[1], verdict, sink)
                if trace.followed:
                    verdict.read_whole = False
                elif length is None:
                    verdict.events += sum(1 for _ in events)  # the rest is read (and checked against the format)
                return
            if len(following) == 1:  # every step up to here is certain
                [(c, node)] = following.items()
                _give(node, verdict, sink)
                following = _Candidates()
                following.add(c, (None, []))
            frontier = following
            verdict.max_frontier = max(verdict.max_frontier, len(frontier))
            verdict.explained = k + 1
    except _BadEvent as e:
        raise ValueError(str(e)) from None
    except STOPPING as e:
        verdict.verdict = "unknown"
        verdict.stop = str(stop_of(e))
        verdict.read_whole = length is not None
        return
    last, node = next(iter(frontier.items()))
    _give(node, verdict, sink)
    if last.requests:
        verdict.end.append(
            f"{len(last.requests)} request(s) are still pending at the end: " + ", ".join(str(r) for r in last.requests)
        )


def _give(node: _Node, verdict: TraceVerdict, sink: Sink) -> None:
    """The steps of the chain ending at ``node``, first to last, to the sink."""
    chunks = []
    while node is not None:
        node, steps = node
        chunks.append(steps)
    for steps in reversed(chunks):
        for event, label, instance in steps:
            verdict.inserted += event is None
            sink(DerivationStep(event, str(label), dict(instance)))


def derivation_steps(system: System, verdict: TraceVerdict) -> Path:
    """A verdict's derivation as the execution it is, from the initial configuration
    (each step's instance names exactly one enabled transition)."""
    c = system.initial()
    steps = []
    for step in verdict.derivation:
        t = next(t for t in successors(system, c) if t.event == step.instance)
        steps.append(t)
        c = t.target
    return Path(system.initial(), tuple(steps))


def load_checked(system: System, path: str) -> TraceVerdict:
    """Read a JSON Lines trace and check it against ``system``: a UserError for a trace
    that cannot be read or is of another semantics."""
    trace = read_trace(path)
    if trace.semantics != system.semantics:
        raise UserError(f"{path} is a {trace.semantics} trace; this spec has {system.semantics} semantics")
    try:
        return check_trace(system, trace)
    except ValueError as e:
        raise UserError(f"{path}: {e}") from None


def _instances(system, c, event, rule, matcher, inserting) -> Iterator[tuple[list[Transition], Transition]]:
    """(inserted steps, the event's step) for every way the event happens from c after
    as few inserted steps as possible (TRACE_FORMAT.md: only the steps *needed* to
    enable it).  Steps the event does not need are left for a later event that does:
    unlogged steps are a bigActor's own, so inserting them later reaches the same
    configurations."""
    layer = [(c, [])]
    seen = {c} if inserting else set()
    for depth in range(inserting + 1):
        found = False
        for here, path in layer:
            for t in rule(system, here, event.data.get("actor")):
                if isinstance(t, Transition) and matcher.mismatch(event, t) is None:
                    found = True
                    yield path, t
        if found or depth == inserting:
            return
        nxt = []
        for here, path in layer:
            for t in _unlogged(system, here):
                if t.target not in seen:
                    seen.add(t.target)
                    nxt.append((t.target, [*path, t]))
        layer = nxt


def _unlogged(system: System, c: Configuration) -> Iterator[Transition]:
    """The steps of the kinds a partial trace may leave out, in the order of
    ``successors`` (only those rules are run: the others may be costly, ⟨ctr⟩ above all)."""
    for rule in system.rules:
        if rule.__name__ in INSERTABLE:
            for t in rule(system, c):
                if isinstance(t, Transition):
                    yield t


def _reasons(system, frontier, event, rule, matcher) -> list[str]:
    """Why the event happens from no candidate: what each offered, and what stops the
    event's rule (the first premise that fails, with its values)."""
    lines = []
    for n, c in enumerate(frontier):
        if n == 3:
            lines.append(f"(and {len(frontier) - 3} more candidate configurations)")
            break
        prefix = f"candidate {n + 1}: " if len(frontier) > 1 else ""
        actor = event.data.get("actor")
        if actor is not None and c.actor(actor) is None and not any(r.actor == actor for r in c.requests):
            lines.append(
                f"{prefix}{actor} is not a live bigActor here (bigActors: {', '.join(a for a, _ in c.actors) or 'none'})"
            )
            continue
        own = [t for t in rule(system, c, actor) if isinstance(t, Transition)]
        for t in own:
            lines.append(f"{prefix}{t.label} happens, but {matcher.mismatch(event, t)}")
        if not own:
            refusals = [r for r in explain(system, c) if r.rule == event.rule and (actor is None or r.actor == actor)]
            if refusals:
                lines += [f"{prefix}{r}" for r in refusals]
            elif event.rule in COMMAND_OF:
                pending = ", ".join(str(r) for r in c.requests) or "nothing"
                who = f"{actor} has" if actor else "there is"
                lines.append(
                    f"{prefix}{who} no pending {COMMAND_OF[RuleName(event.rule)]} request to serve (η: {pending})"
                )
            elif actor is not None and c.actor(actor) is not None:
                state = c.actor(actor)
                nxt = state.next
                lines.append(
                    f"{prefix}{actor}'s next command is {nxt if nxt is not None else 'nil'}, "
                    f"which is not a ⟨{event.rule}⟩ step"
                )
            else:
                lines.append(f"{prefix}no ⟨{event.rule}⟩ step is possible")
        enabled = [str(t.label) for t in successors(system, c)]
        lines.append(f"{prefix}enabled here: {'; '.join(enabled) if enabled else 'nothing'}")
    return lines
