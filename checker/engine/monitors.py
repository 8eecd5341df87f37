"""Monitors on executions: scheduling disciplines and the hypotheses of the theorems.

A monitor reads an execution one transition at a time and keeps a small state; a step
either keeps the execution within the monitored discipline or breaks it, with a reason.
The explorer uses a monitor two ways: to *restrict* the transition relation (a schedule,
a theorem's hypothesis: the breaking steps are not taken) or to *check* it (a property:
a breaking step is a violation, reported with the shortest execution to it).

A monitor accepts a prefix as long as some continuation could still satisfy the
definition.  Where the thesis constrains only what an execution eventually does (Def
3.4 constrains pairs of requests that are both served; Def 3.13 windows that are
closed), the definition as written is the default reading, and a step breaks it only
when it completes a forbidden pattern (serving a request a younger one overtook;
closing a window another bigActor acted in).  The strict readings break at the first
step that could lead there; a *schedule* (``--schedule fcfs``) is always strict: it is
the discipline a scheduler follows, not a property of executions.

    >>> from specs.language import load_spec
    >>> from semantics.bigactors.executions import successors
    >>> system = load_spec("paper_examples/ex3_5_app2_social2.bas")
    >>> c0 = system.initial()
    >>> step = successors(system, c0)[0]
    >>> fcfs = FCFS.under(system.readings)
    >>> type(fcfs).__name__, fcfs.step(system, fcfs.start(system, c0), c0, step).ok  # a ⟨req⟩ serves nothing
    ('FCFS', True)
"""

from __future__ import annotations

from collections.abc import Callable, Hashable
from dataclasses import dataclass

from semantics.bigactors.areas import area_of_influence, links_of
from semantics.bigactors.behaviour import ControlCommand, Migrate, Send
from semantics.bigactors.configuration import (
    Configuration,
    ControlRequest,
    MigrateRequest,
    Request,
    SendRequest,
)
from semantics.bigactors.executions import explain, successors
from semantics.bigactors.host_language import EvalError
from semantics.bigactors.rules import empty_observation, fun, request_command
from semantics.bigactors.system import System
from semantics.bigraphs.algebra import compose
from semantics.bigraphs.bigraph import Bigraph
from semantics.readings import Readings
from semantics.transitions import ACTING, Refusal, RuleName, Transition


@dataclass(frozen=True)
class MonitorStep:
    """What a monitor says of one transition: within the discipline or not, its new state."""

    ok: bool
    state: Hashable
    reason: str | None = None


KEPT = MonitorStep(True, None)
"""A step within the discipline of a monitor that keeps no state."""


def refused(reason: str) -> MonitorStep:
    """A step outside the discipline.  It keeps no state: an execution is never continued
    through a refused step (a hypothesis cuts it; a checked property is reported, and the
    explorer goes on with the state before it)."""
    return MonitorStep(False, None, reason)


class Monitor:
    name = "monitor"
    reads_request_order = False
    """Whether the monitor reads the order of η (then η is not explored as a multiset)."""

    @classmethod
    def under(cls, readings: Readings) -> Monitor:
        """The monitor as the readings read its definition (most have one reading)."""
        return cls()

    def start(self, system: System, c0: Configuration) -> Hashable:
        return None

    def step(self, system: System, state: Hashable, c: Configuration, t: Transition) -> MonitorStep:
        raise NotImplementedError

    def describe(self, state: Hashable) -> str:
        """The monitor's state in words, for reports along a counterexample ("" when it
        keeps none: its verdict depends on the configuration only)."""
        return ""

    def sees(self, c: Configuration, t: Transition) -> bool:
        """Whether the step t from c is visible to the monitor: it may change the
        monitor's state, or what the monitor reads of the configuration to judge other
        steps.  A step the monitor does not see it must accept, keeping its state (the
        partial-order reduction takes such a step alone).  By default every step."""
        return True


class _OnRequests(Monitor):
    """A discipline on the order in which η is served: it sees every step that serves a
    request or adds one, and nothing else (⟨fun⟩ touches neither)."""

    reads_request_order = True

    def sees(self, c, t):
        return t.served is not None or bool(t.footprint.writes.requests)


class FCFS(_OnRequests):
    """Def 3.4, ``λi ≺t λj ⇒ schd(λi) ≺t schd(λj)``: requests are served in the order
    they are requested.  As written (the default reading ``fcfs = literal``) only pairs
    of requests that are both served are constrained: serving a request that a younger
    one overtook breaks it, a request overtaken and never served constrains nothing.
    State: for each pending request of η, in order, whether a younger one was served.
    The strict reading is OldestFirst."""

    name = "fcfs"

    @classmethod
    def under(cls, readings: Readings) -> Monitor:
        return OldestFirst() if readings["fcfs"] == "strict" else cls()

    def start(self, system, c0):
        return (False,) * len(c0.requests)

    def step(self, system, state, c, t):
        served = t.served
        flags = state
        if served is not None:
            i = next(k for k, r in enumerate(c.requests) if r is served)
            if flags[i]:
                younger = "a younger request was served before it"
                return refused(f"{t.label} serves {served}, but {younger} (Def 3.4)")
            flags = (True,) * i + flags[i:]  # every older one pending is overtaken now
        # the flags follow η by identity: a request a step removes (served, or a READY
        # that ⟨rcv_obs⟩ takes, Eq 5.6) loses its flag; one it adds starts unflagged.  (Past
        # a violation it checks, the explorer goes on with the state before it, which need
        # not match c: the verdict is given, so only the first len(c.requests) are read.)
        was = {id(r): f for r, f in zip(c.requests, flags, strict=False)}
        return MonitorStep(True, tuple(was.get(id(r), False) for r in t.target.requests))

    def describe(self, state) -> str:
        if not any(state):
            return ""
        return f"pending requests overtaken, which may not be served: {sum(state)}"


class OldestFirst(_OnRequests):
    """Def 3.4 read strictly (``fcfs = strict``, and the ``fcfs`` schedule): only the
    oldest pending request may be served."""

    name = "fcfs"

    def step(self, system, state, c, t):
        if t.served is None or t.served is c.requests[0]:
            return KEPT
        return refused(f"{t.label} serves {t.served} before the older {c.requests[0]} (Def 3.4)")


class FCFSPerActor(_OnRequests):
    """The weaker discipline: each bigActor's requests are served in its request order."""

    name = "fcfs-actor"

    def step(self, system, state, c, t):
        if t.served is None:
            return KEPT
        oldest = next(r for r in c.requests if r.actor == t.served.actor)
        if t.served is oldest:
            return KEPT
        return refused(f"{t.label} serves {t.served} before {t.served.actor}'s older {oldest}")


class AtomicReadWrite(Monitor):
    """Def 3.13: between an ⟨obs⟩ of a and a's next ⟨ctr⟩/⟨mgrt⟩/⟨snd⟩ (``k = min{…}``),
    no other bigActor's ⟨ctr⟩/⟨mgrt⟩/⟨snd⟩ (D10).  As written (``atomic-rw = literal``) a
    window constrains only once it is closed: a's serve that closes a window in which
    another bigActor acted breaks it; a window never closed constrains nothing.  Strict:
    another bigActor may not act while the window is open.  State: the bigActors whose
    window is open, each with whether another acted in it."""

    name = "atomic-rw"

    def __init__(self, *, strict: bool) -> None:
        self.strict = strict

    @classmethod
    def under(cls, readings: Readings) -> AtomicReadWrite:
        return cls(strict=readings["atomic-rw"] == "strict")

    def start(self, system, c0):
        return frozenset(), frozenset()

    def step(self, system, state, c, t):
        rule, a = t.label.rule, t.label.actor
        reading, acted_in = state  # whose window is open; in which of them another acted
        if rule is RuleName.OBS:  # a window already open keeps what happened in it
            return MonitorStep(True, (reading | {a}, acted_in))
        if rule not in ACTING:
            return MonitorStep(True, state)
        others = sorted(reading - {a})
        if self.strict and others:
            return refused(f"{t.label} acts while {', '.join(others)} read and has not yet written (Def 3.13)")
        if a in acted_in:
            return refused(f"{t.label} closes {a}'s read-write window, in which another bigActor acted (Def 3.13)")
        still = reading - {a}  # a's window, if open, closes; a acted in everyone else's
        return MonitorStep(True, (still, still))

    def sees(self, c, t):
        return t.rule is RuleName.OBS or t.rule in ACTING

    def describe(self, state) -> str:
        reading, acted_in = state
        if not reading:
            return "no read-write window open"
        return "read, not yet written: " + ", ".join(
            f"{a}{' (another acted since)' if a in acted_in else ''}" for a in sorted(reading)
        )


class SingleActor(Monitor):
    """Theorem 3.2's hypothesis, ``α_i = {a} for all i``: as written
    (``single-actor = for-all``), every configuration holds the bigActor a of c0 and no
    other — an execution in which a ends leaves the hypothesis.  ``at-most-one``: no
    configuration holds more than one bigActor."""

    name = "single bigActor"

    def __init__(self, *, for_all: bool) -> None:
        self.for_all = for_all

    @classmethod
    def under(cls, readings: Readings) -> SingleActor:
        return cls(for_all=readings["single-actor"] == "for-all")

    def holds_at(self, c0: Configuration) -> bool:
        return len(c0.actors) == 1 if self.for_all else len(c0.actors) <= 1

    def start(self, system, c0):
        return frozenset(a for a, _ in c0.actors)

    def step(self, system, state, c, t):
        names = sorted(a for a, _ in t.target.actors)
        if len(names) > 1:
            return refused(f"after {t.label} there are {len(names)} bigActors")
        if self.for_all and set(names) != state:
            return refused(f"{t.label} leaves α = {{{', '.join(names)}}}, not {{{', '.join(sorted(state))}}} (Thm 3.2)")
        return MonitorStep(True, state)

    def sees(self, c, t):
        # it judges α after each step: a step that changes who is alive, or any step
        # once more than one is
        return len(t.target.actors) > 1 or {a for a, _ in c.actors} != {a for a, _ in t.target.actors}


class TotalHost(Monitor):
    """The assumption the proof of Thm 3.2 makes without stating it — "fun, and term are
    internal to the actor and can not generate a transition to an unsafe configuration"
    — as a hypothesis of the repaired theorems (docs/ERRATA.md): every host-language step
    a bigActor comes to is defined (``E →λ E'`` exists).  A step after which a bigActor's
    next ⟨fun⟩ has no E' leaves it (a ⟨rcv⟩ can hand an observer a plain message)."""

    name = "total host language"

    def step(self, system, state, c, t):
        before = dict(c.actors)
        for a, actor in t.target.actors:
            if before.get(a) is not actor:  # only a bigActor's own steps change its E and next
                undefined = undefined_host_step(system, t.target, a)
                if undefined is not None:
                    return refused(f"after {t.label}, {undefined} (the host language is assumed total)")
        return KEPT


def undefined_host_step(system: System, c: Configuration, a: str) -> str | None:
    """Why a's next host-language step has no E' in c, or None if it has one (or is
    not a host-language step)."""
    return next((str(o) for o in fun(system, c, only=a) if isinstance(o, Refusal)), None)


class CurrentObservations(Monitor):
    """The step of Thm 3.2's proof that fails under Def 3.4 as written, as an invariant:
    "the bigraph B_i at configuration c_i can be decomposed as B_i = C ∘ B_obs ∘ d where
    B_obs is the last observation prior to r" — every pending control, migrate or send
    request rests on a current observation: B, and its bigActor's host, are what they
    were when a's last ⟨obs⟩ before the ⟨req⟩ was served.  State: each bigActor's last
    observation (B, host), and each such pending request with the one it rests on."""

    name = "current-observations"

    def start(self, system, c0):
        return frozenset(), frozenset()

    def step(self, system, state, c, t):
        last, pending = state
        target, a = t.target, t.label.actor
        if t.rule is RuleName.OBS:
            last = frozenset({(b, seen) for b, seen in last if b != a} | {(a, (target.bigraph, target.host(a)))})
        if t.served is not None:
            pending = frozenset(p for p in pending if p[0] != t.served)
        if t.rule is RuleName.REQ:
            seen = dict(last).get(a)
            added = [r for r in target.requests if r not in c.requests and isinstance(r.command, _ACTS)]
            pending |= {(r, seen) for r in added if seen is not None}
        for r, (B, host) in pending:
            if target.bigraph != B or target.host(r.actor) != host:
                return refused(f"after {t.label}, {r} rests on an observation no longer current (Thm 3.2's proof)")
        return MonitorStep(True, (last, pending))


_ACTS = (ControlRequest, MigrateRequest, SendRequest)


@dataclass(frozen=True)
class _Observed:
    """A bigActor's last observation, while it has made no request since: all that (3)
    reads of it."""

    seen: frozenset[str]
    """The nodes of the observation."""
    then: Bigraph
    """The bigraph when the observation was served."""
    observation: Bigraph | None
    """B_obs itself (None for HOSTED_AT's list of bigActors)."""


class Feedback(Monitor):
    """Def 3.12, for every bigActor: (1) before its first request of a control, migrate
    or send there is an ⟨obs⟩ of it; (2) between two such requests there is one; (3)
    each such request is executable on ⟨α | ∅ | {r} | B_obs⟩, B_obs its last observation.

    (3) as written (``feedback = observed``): the request can be served on the observed
    bigraph B_obs itself, its sites empty (a site stands for what the observation does
    not show), with a's host.  ``feedback = whole``, as Thm 3.2's proof uses it: the
    request can be served in ⟨α | host | ∅ | {r} | B⟩, B the bigraph B_obs was observed in
    (B = C ∘ B_obs ∘ d), and a control request needs no node there but the host and the
    nodes of B_obs."""

    name = "feedback"

    def __init__(self, *, on_observation: bool) -> None:
        self.on_observation = on_observation

    @classmethod
    def under(cls, readings: Readings) -> Feedback:
        return cls(on_observation=readings["feedback"] == "observed")

    def start(self, system, c0):
        return frozenset()

    def step(self, system, state, c, t):
        # a ↦ its last observation (_Observed), or None once it has requested since:
        # nothing else is read, so nothing else is kept (a has requested iff a ↦ None)
        table = dict(state)
        rule, a = t.label.rule, t.label.actor
        if rule is RuleName.OBS:
            value = t.message.value
            bigraph = value if isinstance(value, Bigraph) else None
            seen = frozenset(bigraph.nodes) if bigraph is not None else frozenset()
            table[a] = _Observed(seen, c.bigraph, bigraph)
            return MonitorStep(True, frozenset(table.items()))
        if rule is not RuleName.REQ or not isinstance(c.actor(a).next, (ControlCommand, Migrate, Send)):
            return MonitorStep(True, state)
        command = c.actor(a).next
        last = table.get(a)
        if last is None:
            which = (
                "(2) no ⟨obs⟩ of it since its previous request"
                if a in table
                else "(1) no ⟨obs⟩ of it before its first request"
            )
            return refused(f"{a} is not feedback: {t.label} with {which} (Def 3.12)")
        reason = _not_executable(system, c, a, command, last, self.on_observation)
        if reason:
            return refused(
                f"{a} is not feedback: (3) {command} is not executable on its last observation — {reason} (Def 3.12)",
            )
        table[a] = None
        return MonitorStep(True, frozenset(table.items()))

    def sees(self, c, t):
        # ⟨fun⟩ changes none of what (1)–(3) read: the observations, the requests, the
        # hosts, the bigraph (the probe reads α only for who is alive)
        return t.rule is not RuleName.FUN

    def describe(self, state) -> str:
        if not state:
            return "nobody has observed yet"
        return "; ".join(
            f"{a} {'must observe before it requests' if last is None else 'observed since its last request'}"
            for a, last in sorted(state, key=lambda item: item[0])
        )


def _not_executable(
    system: System, c: Configuration, a: str, command, last: _Observed, on_observation: bool
) -> str | None:
    """None if the request can be served on the last observation (see Feedback); else why."""
    try:
        request = Request(a, request_command(command, c.actor(a).environment, a), str(command))
    except EvalError as e:
        return str(e)
    if on_observation:
        world = ground(last.observation) if last.observation is not None else empty_observation(c.bigraph)
    else:
        world = last.then
    probe = Configuration.make(c.alpha, dict(c.hosts), (), (request,), world)
    served = [s for s in successors(system, probe) if s.served is not None]
    if not served:
        # the rule of the probe's one request refuses it, for each way it fails: one is there
        return next(r.reason for r in explain(system, probe) if r.request is not None)
    if on_observation or not isinstance(command, ControlCommand):
        return None
    host = c.host(a)
    used = [t.matched - {host} for t in served]
    if any(nodes <= last.seen for nodes in used):
        return None
    unseen = sorted(min(used, key=len) - last.seen)
    return f"it needs {', '.join(unseen)}, which the observation does not show"


def ground(observation: Bigraph) -> Bigraph:
    """B_obs with its sites empty and its inner names idle: an agent a rule can match."""
    face = observation.inner_face
    empty = Bigraph(observation.signature, controls={}, parent={}, regions=face.width, outer=face.names)
    return compose(observation, empty)


class Partitioning(Monitor):
    """Def 3.14: the areas of influence of distinct bigActors, and their links, are
    disjoint at all times (for every i and j).  State: each bigActor's areas and links
    so far."""

    name = "partitioning"

    def start(self, system, c0):
        return self._update(system, c0, frozenset())[1]

    def _update(self, system, c, state):
        table = {a: (set(nodes), set(links)) for a, nodes, links in state}
        for a, _ in c.actors:
            nodes = area_of_influence(system, c, a)
            seen = table.setdefault(a, (set(), set()))
            seen[0].update(nodes)
            seen[1].update(links_of(c.bigraph, nodes))
        problems = []
        names = sorted(table)
        for i, a in enumerate(names):
            for b in names[i + 1 :]:
                shared = table[a][0] & table[b][0]
                if shared:
                    problems.append(f"the areas of influence of {a} and {b} share {', '.join(sorted(shared))}")
                    continue
                links = table[a][1] & table[b][1]
                if links:
                    problems.append(f"the areas of influence of {a} and {b} share the links {', '.join(sorted(links))}")
        frozen = frozenset((a, frozenset(n), frozenset(l)) for a, (n, l) in table.items())
        return problems, frozen

    def step(self, system, state, c, t):
        problems, new_state = self._update(system, t.target, state)
        if problems:
            return refused(f"after {t.label}: {problems[0]} (Def 3.14)")
        return MonitorStep(True, new_state)

    def describe(self, state) -> str:
        # sorted by name: the names are distinct, so the areas are never compared
        return "; ".join(f"{a}'s areas so far: {{{', '.join(sorted(nodes))}}}" for a, nodes, _ in sorted(state))

    def violations_at_start(self, system, c0) -> list[str]:
        return self._update(system, c0, frozenset())[0]


SCHEDULE_MONITORS: dict[str, Callable[[], Monitor]] = {
    "fcfs": OldestFirst,
    "fcfs-actor": FCFSPerActor,
    "atomic-rw": lambda: AtomicReadWrite(strict=True),
}
"""The disciplines a scheduler keeps (``--schedule``): strict, whatever the readings."""
