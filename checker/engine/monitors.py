"""Monitors on executions: scheduling disciplines and the hypotheses of the theorems.

A monitor reads an execution one transition at a time and keeps a small state; a step
either keeps the execution within the monitored discipline or breaks it, with a reason.
The explorer uses a monitor two ways: to *restrict* the transition relation (a schedule,
a theorem's hypothesis: the breaking steps are not taken) or to *check* it (a property:
a breaking step is a violation, reported with the shortest execution to it).

Monitors accept prefixes: a step breaks the discipline as soon as no continuation of
the execution could satisfy the definition any more, or, for FCFS (Def 3.4) and atomic
read-write (Def 3.13), as soon as a request is served out of order or another
bigActor acts inside an open read-write window.  Those two are stricter than the
definitions (which constrain only requests that are eventually served, and windows
that are eventually closed): every execution they accept satisfies the definition.


    >>> from specs.language import load_spec
    >>> from semantics.bigactors.executions import successors
    >>> system = load_spec("paper_examples/ex3_5_app2_social2.bas")
    >>> c0 = system.initial()
    >>> step = successors(system, c0)[0]
    >>> fcfs = FCFS()
    >>> fcfs.step(system, fcfs.start(system, c0), c0, step).ok  # a ⟨req⟩ serves nothing
    True
"""

from __future__ import annotations

from collections.abc import Hashable
from dataclasses import dataclass

from semantics.bigactors.areas import area_of_influence, links_of
from semantics.bigactors.behaviour import ControlCommand, Migrate, Send
from semantics.bigactors.configuration import Configuration, Request
from semantics.bigactors.executions import explain, successors
from semantics.bigactors.host_language import EvalError
from semantics.bigactors.rules import request_command
from semantics.bigactors.system import System
from semantics.bigraphs.bigraph import Bigraph
from semantics.transitions import ACTING, RuleName, Transition


@dataclass(frozen=True)
class MonitorStep:
    """What a monitor says of one transition: within the discipline or not, its new state."""

    ok: bool
    state: Hashable
    reason: str | None = None


class Monitor:
    name = "monitor"

    def start(self, system: System, c0: Configuration) -> Hashable:
        return None

    def step(self, system: System, state: Hashable, c: Configuration, t: Transition) -> MonitorStep:
        raise NotImplementedError

    def describe(self, state: Hashable) -> str:
        """The monitor's state in words, for reports along a counterexample ("" when it
        keeps none: its verdict depends on the configuration only)."""
        return ""


class FCFS(Monitor):
    """Def 3.4: requests are served in request order (global)."""

    name = "fcfs"

    def step(self, system, state, c, t):
        if t.served is None or t.served is c.requests[0]:
            return MonitorStep(True, state)
        return MonitorStep(False, state, f"{t.label} serves {t.served} before the older {c.requests[0]} (Def 3.4)")


class FCFSPerActor(Monitor):
    """The weaker discipline: each bigActor's requests are served in its request order."""

    name = "fcfs-actor"

    def step(self, system, state, c, t):
        if t.served is None:
            return MonitorStep(True, state)
        oldest = next(r for r in c.requests if r.actor == t.served.actor)
        if t.served is oldest:
            return MonitorStep(True, state)
        return MonitorStep(False, state, f"{t.label} serves {t.served} before {t.served.actor}'s older {oldest}")


class AtomicReadWrite(Monitor):
    """Def 3.13: between an ⟨obs⟩ of a and a's next ⟨ctr⟩/⟨mgrt⟩/⟨snd⟩, no other
    bigActor's ⟨ctr⟩/⟨mgrt⟩/⟨snd⟩ (D10).  State: the bigActors whose window is open."""

    name = "atomic-rw"

    def start(self, system, c0):
        return frozenset()

    def step(self, system, state, c, t):
        rule, a = t.label.rule, t.label.actor
        if rule is RuleName.OBS:
            return MonitorStep(True, state | {a})
        if rule in ACTING:
            others = sorted(state - {a})
            if others:
                return MonitorStep(
                    False, state, f"{t.label} acts while {', '.join(others)} read and has not yet written (Def 3.13)"
                )
            return MonitorStep(True, state - {a})
        return MonitorStep(True, state)

    def describe(self, state) -> str:
        return f"read, not yet written: {', '.join(sorted(state))}" if state else "no read-write window open"


class SingleActor(Monitor):
    """Theorem 3.2's hypothesis: α holds a single bigActor in every configuration."""

    name = "single bigActor"

    def start(self, system, c0):
        return None

    def step(self, system, state, c, t):
        if len(t.target.actors) > 1:
            return MonitorStep(False, state, f"{t.label} makes {len(t.target.actors)} bigActors")
        return MonitorStep(True, state)


@dataclass(frozen=True)
class _Feedback:
    requested: bool
    observed: bool
    seen: frozenset[str] = frozenset()
    """The nodes of the last observation."""
    then: Bigraph | None = None
    """The bigraph when the last observation was served."""


class Feedback(Monitor):
    """Def 3.12, for every bigActor: (1) before its first request of a control, migrate
    or send there is an ⟨obs⟩ of it; (2) between two such requests there is one; (3)
    each such request is executable on its last observation B_obs.

    (3) is read as the proof of Thm 3.2 uses it: the request can be served in
    ⟨α | host | ∅ | {r} | B⟩, B the bigraph B_obs was observed in (B = C ∘ B_obs ∘ d), and
    a control request needs no node there but the host and the nodes of B_obs."""

    name = "feedback"

    def start(self, system, c0):
        return frozenset()

    def step(self, system, state, c, t):
        table = dict(state)
        rule, a = t.label.rule, t.label.actor
        mine = table.get(a, _Feedback(False, False))
        if rule is RuleName.OBS:
            value = t.message.value
            seen = frozenset(value.nodes) if isinstance(value, Bigraph) else frozenset()
            table[a] = _Feedback(mine.requested, True, seen, c.bigraph)
            return MonitorStep(True, frozenset(table.items()))
        if rule is not RuleName.REQ or not isinstance(c.actor(a).next, (ControlCommand, Migrate, Send)):
            return MonitorStep(True, state)
        command = c.actor(a).next
        if not mine.observed:
            which = (
                "(2) no ⟨obs⟩ of it since its previous request"
                if mine.requested
                else "(1) no ⟨obs⟩ of it before its first request"
            )
            return MonitorStep(False, state, f"{a} is not feedback: {t.label} with {which} (Def 3.12)")
        reason = _not_executable(system, c, a, command, mine)
        if reason:
            return MonitorStep(
                False,
                state,
                f"{a} is not feedback: (3) {command} is not executable on its last observation — {reason} (Def 3.12)",
            )
        table[a] = _Feedback(True, False, mine.seen, mine.then)
        return MonitorStep(True, frozenset(table.items()))

    def describe(self, state) -> str:
        if not state:
            return "nobody has observed yet"
        return "; ".join(
            f"{a} {'observed since its last request' if f.observed else 'must observe before it requests'}"
            for a, f in sorted(state)
        )


def _not_executable(system: System, c: Configuration, a: str, command, last: _Feedback) -> str | None:
    """None if the request can be served on the last observation (see Feedback); else why."""
    try:
        request = Request(a, request_command(command, c.actor(a).environment, a), str(command))
    except EvalError as e:
        return str(e)
    probe = Configuration.make(c.alpha, dict(c.hosts), (), (request,), last.then)
    served = [s for s in successors(system, probe) if s.served is not None]
    if not served:
        reasons = [r.reason for r in explain(system, probe) if r.request is not None]
        return reasons[0] if reasons else "nothing serves it there"
    if not isinstance(command, ControlCommand):
        return None
    host = c.host(a)
    used = [t.matched - {host} for t in served]
    if any(nodes <= last.seen for nodes in used):
        return None
    unseen = sorted(min(used, key=len) - last.seen)
    return f"it needs {', '.join(unseen)}, which the observation does not show"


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
            return MonitorStep(False, state, f"after {t.label}: {problems[0]} (Def 3.14)")
        return MonitorStep(True, new_state)

    def describe(self, state) -> str:
        return "; ".join(
            f"{a}'s areas so far: {{{', '.join(sorted(nodes))}}}" for a, nodes, _ in sorted(state, key=lambda x: x[0])
        )

    def violations_at_start(self, system, c0) -> list[str]:
        return self._update(system, c0, frozenset())[0]


SCHEDULE_MONITORS = {"fcfs": FCFS, "fcfs-actor": FCFSPerActor, "atomic-rw": AtomicReadWrite}
