"""The properties ``explore --check`` decides over every reachable configuration, and
their verdicts.

* ``progress`` — every reachable configuration is safe (Defs 3.9, 3.10): terminal, or
  some step (of the schedule) is allowed.  A stuck one comes with the premise each
  waiting request or bigActor lacks;
* ``terminates`` — a terminal configuration is reachable, and every maximal execution
  ends in one (no stuck configuration, no cycle);
* ``feedback`` — every bigActor is a feedback bigActor in every execution (Def 3.12);
* ``partitioning`` — Def 3.14 in every execution;
* ``no-backchannel`` — no bigActor's reaction changes a node another observes (the
  conclusion of Thm 3.1), with Thm 3.1's sufficient condition reported beside;
* ``fcfs``, ``fcfs-actor``, ``atomic-rw`` — every execution keeps the schedule (Defs 3.4,
  3.13): the monitors ``--schedule`` imposes, only checking;
* ``current-observations``, ``query-frame`` — the proof obligations of the repaired
  Thms 3.2r, 3.3r and 3.1r (docs/ERRATA.md);
* the spec's invariants, by name, in every reachable configuration.

For a plain BRS (a BGM file) the properties are its ``%property`` lines (BigMC).


    >>> from specs.language import load_spec
    >>> from semantics.bigactors.executions import BigActorSystem
    >>> from checker.engine.explore import explore
    >>> space = explore(BigActorSystem(load_spec("paper_examples/ex3_9_backchannel.bas")), check=[NoBackchannel()])
    >>> [(v.name, v.verdict) for v in verdicts(space, ["no-backchannel", "progress"])]
    [('no-backchannel', 'holds'), ('progress', 'holds')]
"""

from __future__ import annotations

from dataclasses import dataclass, field

import networkx as nx

from checker.engine.explore import StateSpace
from checker.engine.monitors import (
    FCFS,
    KEPT,
    AtomicReadWrite,
    CurrentObservations,
    FCFSPerActor,
    Feedback,
    Monitor,
    Partitioning,
    refused,
)
from semantics.bigactors.areas import (
    changed_parts,
    observed_parts,
    program_of,
    reachable_influence,
    reachable_observation,
)
from semantics.bigactors.configuration import Configuration
from semantics.bigactors.rules import observation_value
from semantics.bigactors.system import System
from semantics.bigraphs.queries import Part, Query, QueryUndefined, interpret, read_parts
from semantics.readings import Readings
from semantics.transitions import Path, RuleName
from semantics.words import plural

BIGACTOR_PROPERTIES = (
    "progress",
    "terminates",
    "feedback",
    "partitioning",
    "no-backchannel",
    "fcfs",
    "fcfs-actor",
    "atomic-rw",
    "current-observations",
    "query-frame",
)


@dataclass
class Verdict:
    """What exploration says of one property."""

    name: str
    verdict: str
    """``holds``, ``violated`` or ``unknown`` (the space was not explored to the end)."""
    reason: str = ""
    counterexample: Path | None = None
    """A shortest execution that breaks it (BFS)."""
    state: int | None = None
    cycle: list | None = None
    """For ``terminates``: the transitions of a cycle the counterexample reaches."""
    details: list[str] = field(default_factory=list)


class _Observers(Monitor):
    """A monitor that compares what the bigActors' queries observe before and after a
    step.  The views of a configuration, and what a step changes, are computed once
    however many of these monitors judge it (Thm 3.1r runs three): the explorer checks
    a state's steps one after another, and every monitor on each step before the next."""

    _views_of: tuple[System, Configuration, list[tuple[str, Query, object]]] | None = None
    _changes_of: tuple[Configuration, object, frozenset[Part]] | None = None

    def _views(self, system: System, c: Configuration) -> list[tuple[str, Query, object]]:
        """(b, q, what q observes for b at c) for every hosted bigActor b."""
        last = _Observers._views_of
        if last is None or last[0] is not system or last[1] is not c:
            views = [
                (b, q, _view(q, c, b))
                for b, _ in c.actors
                if c.host(b) is not None
                for q in program_of(system, c, b).queries
            ]
            last = _Observers._views_of = (system, c, views)
        return last[2]

    @staticmethod
    def _changes(c: Configuration, t) -> frozenset[Part]:
        """changed_parts(c, t.target), for the step t from c."""
        last = _Observers._changes_of
        if last is None or last[0] is not c or last[1] is not t:
            last = _Observers._changes_of = (c, t, changed_parts(c, t.target))
        return last[2]


class NoBackchannel(_Observers):
    """Thm 3.1's conclusion, no back-channelling, as §3.5 defines it: "one can modify
    the bigraph and the other can observe such modification".  A step of a that modifies
    the bigraph — a reaction (⟨ctr⟩); under the reading ``backchannel = observed``, a
    migration, a creation or an ending too (which change what HOSTED_AT observes) —
    back-channels to another bigActor a′ when one of a′'s queries (Def 3.7's, from a′'s
    program) observes something else after it than before: a node entering or leaving
    its view, a node's place or links, the bigActors hosted."""

    name = "no-backchannel"

    def __init__(self, hosting: bool = False) -> None:
        self.hosting = hosting
        """Whether steps that change the hosting alone count (``backchannel = observed``)."""

    @classmethod
    def under(cls, readings: Readings) -> NoBackchannel:
        return cls(hosting=readings["backchannel"] == "observed")

    def step(self, system: System, state, c, t):
        writes = t.footprint.writes
        hosting = self.hosting and (writes.hosts or t.rule in (RuleName.NEW, RuleName.NIL))
        if not (writes.places or writes.links or hosting):
            return KEPT
        a = t.label.actor
        for other, query, before in self._views(system, c):
            if other != a and before != _view(query, t.target, other):
                return refused(f"{t.label} changes what {other} observes with {query} (§3.5, Thm 3.1)")
        return KEPT


class QueryFrame(_Observers):
    """The proof obligation of Thm 3.1r (docs/ERRATA.md E14): a query's value depends on
    the parts it reads alone — no step changes what a bigActor's query observes without
    changing one of the parts ``read_parts`` says it reads (or the observer's host)."""

    name = "query-frame"

    def step(self, system: System, state, c, t):
        changed = self._changes(c, t)
        if not changed:
            return KEPT
        for b, query, before in self._views(system, c):
            host = c.host(b)
            assert host is not None, "_views takes the hosted bigActors only"
            if (
                before != _view(query, t.target, b)
                and not (read_parts(query, c.bigraph, host) | {("host", b)}) & changed
            ):
                return refused(
                    f"{t.label} changes what {b} observes with {query}, and none of the parts {query} reads there"
                )
        return KEPT


class ReachedInfluence(_Observers):
    """Collects Â⁺ of Thm 3.1r (docs/ERRATA.md): for each bigActor, the parts its steps
    change, over every step the exploration takes.  It judges no step (it keeps them
    all): the areas are the whole state space's, not one execution's."""

    name = "reached-influence"

    def __init__(self) -> None:
        self.parts: dict[str, set[Part]] = {}

    def step(self, system: System, state, c, t):
        if changed := self._changes(c, t):
            self.parts.setdefault(t.label.actor, set()).update(changed)
        return KEPT


def _view(query: Query, c: Configuration, actor: str) -> object:
    """What ``query`` observes for ``actor`` at c (None where it is undefined, D3)."""
    host = c.host(actor)
    if host is None:
        return None
    try:  # a host no longer in the bigraph makes the query undefined too
        return observation_value(interpret(query, c.bigraph, host, c.hosted))
    except QueryUndefined:
        return None


CHECK_MONITORS: dict[str, type[Monitor]] = {
    "feedback": Feedback,
    "partitioning": Partitioning,
    "no-backchannel": NoBackchannel,
    # the definitions checked, not imposed (under the readings): does every execution keep them?
    "fcfs": FCFS,
    "fcfs-actor": FCFSPerActor,
    "atomic-rw": AtomicReadWrite,
    # the proof obligation of the repaired Thms 3.2r and 3.3r (docs/ERRATA.md)
    "current-observations": CurrentObservations,
    # the proof obligation of the repaired Thm 3.1r
    "query-frame": QueryFrame,
}
"""The properties of executions ``--check`` decides, each a monitor made with
``CHECK_MONITORS[name].under(readings)``."""


@dataclass(frozen=True)
class AreasOfPair:
    """Thm 3.1's hypothesis for one ordered pair: Â_a ∩ Ô_a' at c0, in words."""

    line: str
    disjoint: bool
    complete: bool
    """Both reachable areas were searched to the end (else a disjointness is not known)."""


def backchannel_pairs(system: System) -> list[AreasOfPair]:
    """Thm 3.1's hypothesis at c0, pair by pair: Â_a and Ô_a' disjoint."""
    c0 = system.initial()
    pairs = []
    names = [a for a, _ in c0.actors]
    influence = {a: reachable_influence(system, c0, a) for a in names}
    observation = {a: reachable_observation(system, c0, a) for a in names}
    for a in names:
        for b in names:
            if a == b:
                continue
            shared = influence[a].nodes & observation[b].nodes
            complete = influence[a].complete and observation[b].complete
            bound = "" if complete else " (search bounded)"
            if shared:
                line = f"Â({a}) ∩ Ô({b}) = {{{', '.join(sorted(shared))}}}: Thm 3.1 does not apply{bound}"
            else:
                line = f"Â({a}) ∩ Ô({b}) = ∅: {a} cannot back-channel to {b}{bound}"
            pairs.append(AreasOfPair(line, not shared, complete))
    return pairs


@dataclass(frozen=True)
class ReachedAreas:
    """Thm 3.1r's hypothesis for one ordered pair (a → a′): Â⁺_a ∩ Ô⁺_a′, in words."""

    name: str
    line: str
    disjoint: bool


def reached_area_pairs(system: System, space: StateSpace, influence: ReachedInfluence) -> list[ReachedAreas]:
    """Thm 3.1r's hypothesis, pair by pair: the parts each bigActor's steps changed
    (``influence``, collected over ``space``) against those the others' queries read in
    the configurations of ``space``."""
    observation: dict[str, set[Part]] = {}
    for c in space.configurations:
        for b, _ in c.actors:
            observation.setdefault(b, set()).update(observed_parts(system, c, b))
    names = sorted({*influence.parts, *observation})
    pairs = []
    for a in names:
        for b in names:
            if a == b:
                continue
            shared = influence.parts.get(a, set()) & observation.get(b, set())
            if shared:
                shown = ", ".join(f"{kind} {value}" for kind, value in sorted(shared, key=str)[:4])
                more = f", … ({len(shared)} in all)" if len(shared) > 4 else ""
                line = f"Â⁺({a}) ∩ Ô⁺({b}) = {{{shown}{more}}}: Thm 3.1r does not apply"
            else:
                line = f"Â⁺({a}) ∩ Ô⁺({b}) = ∅: {a} cannot back-channel to {b}"
            pairs.append(ReachedAreas(f"{a}→{b}", line, not shared))
    return pairs


def backchannel_condition(system: System) -> list[str]:
    """Thm 3.1's hypothesis at c0, pair by pair, in words."""
    return [pair.line for pair in backchannel_pairs(system)]


def verdicts(space: StateSpace, names: list[str]) -> list[Verdict]:
    found = []
    for name in names:
        if name == "terminates":
            found.append(_terminates(space))
            continue
        violation = space.violations.get(name)
        if violation is not None:
            steps = space.path(violation.state)
            if violation.step is not None:
                steps = steps.then(violation.step)
            details = []
            if name == "progress":
                details = [str(r) for r in space.ts.explain(space.configurations[violation.state])]
            found.append(Verdict(name, "violated", violation.reason, steps, violation.state, details=details))
        else:
            found.append(verdicts_without_violation(space, name))
    return found


def verdicts_without_violation(space: StateSpace, name: str) -> Verdict:
    """The verdict on a property nothing explored violates: it holds if the space is complete."""
    if space.complete:
        return Verdict(name, "holds")
    return Verdict(name, "unknown", f"not violated in the {plural(space.states, 'state')} explored ({space.stop})")


def _terminates(space: StateSpace) -> Verdict:
    if space.stuck:
        s = space.stuck[0]
        details = [str(r) for r in space.ts.explain(space.configurations[s])]
        return Verdict(
            "terminates", "violated", "an execution ends stuck, not terminal", space.path(s), s, details=details
        )
    graph = nx.DiGraph()
    graph.add_nodes_from(range(space.states))
    labels = {}
    for src, label, dst in space.edges:
        graph.add_edge(src, dst)
        labels[(src, dst)] = label
    try:  # the search starts at node 0, c0, from which every state was reached
        cycle = nx.find_cycle(graph)
    except nx.NetworkXNoCycle:
        cycle = None
    if cycle is not None:
        entry = cycle[0][0]
        return Verdict(
            "terminates",
            "violated",
            "an execution never ends: it reaches a cycle",
            space.path(entry),
            entry,
            cycle=[labels[(u, v)] for u, v in cycle],
        )
    if not space.terminal:  # a whole space has one: its sinks are terminal or stuck, and none is stuck
        return Verdict(
            "terminates",
            "unknown",
            f"no terminal configuration among the {plural(space.states, 'state')} explored ({space.stop})",
        )
    if not space.complete:
        return Verdict(
            "terminates",
            "unknown",
            f"no cycle or stuck state in the {plural(space.states, 'state')} explored ({space.stop})",
        )
    return Verdict(
        "terminates", "holds", f"every maximal execution ends terminal ({len(space.terminal)} terminal configurations)"
    )
