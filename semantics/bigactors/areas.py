"""Areas of influence and of observation (thesis Defs 3.5–3.8), the partitioning
condition (Def 3.14) and the hypothesis of Theorem 3.1.

* R_a, the concrete rules a bigActor uses: every rule it can still request at c (in its
  continuation, in the named behaviours it calls, in its requests in η), with every
  node of the bigraph as argument — Example 3.8's "MOVE_HOST_TO(Loc) and
  CONNECT_HOST_TO(Wlan) … the BRRs allowed", whatever the program computes;
* Q_a, the queries it uses: every ``observe(q)`` it can still make;
* A^B_a (Def 3.5): the nodes of every occurrence in B of a rule of R_a, bound to
  host(a), of which host(a) is a node;
* O^B_a (Def 3.7): the nodes of ``[[q]]^B_host(a)`` for q in Q_a;
* Â^B_a, Ô^B_a (Defs 3.6, 3.8): the same over every bigraph reachable from B by the rules
  of R_a (and, for observation, by a's migrations, if its program migrates);
* the parts of Thm 3.1r (docs/ERRATA.md E6, E7, E13, E14): what a step changes
  (:func:`changed_parts`) and what a bigActor's queries read (:func:`observed_parts`),
  of which Â⁺ and Ô⁺ are the unions over the configurations a system reaches.

    >>> from specs.language import load_spec
    >>> system = load_spec("paper_examples/ex3_5_app2_social2.bas")
    >>> sorted(area_of_influence(system, system.initial(), "app2"))
    ['sp', 'street0', 'street1', 'street2', 'street3', 'street4']
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable, Iterator
from dataclasses import dataclass

from semantics import budget
from semantics.bigactors.behaviour import CallDef, ControlCommand, If, Loop, Migrate, New, Observe, Stmt, While
from semantics.bigactors.configuration import Configuration, ControlRequest, MigrateRequest, ObserveRequest
from semantics.bigactors.system import System
from semantics.bigraphs.bigraph import Bigraph
from semantics.bigraphs.decomposition import react
from semantics.bigraphs.matching import occurrences
from semantics.bigraphs.queries import Part, Query, QueryUndefined, bigraph_changes, observed_regions, read_parts
from semantics.errors import RuleError


@dataclass(frozen=True)
class Program:
    """What a bigActor's program can ask for: rules, queries, and whether it migrates."""

    rules: frozenset[str]
    queries: tuple[Query, ...]
    migrates: bool


def program_of(system: System, c: Configuration, actor: str) -> Program:
    """What a bigActor can still ask for at c: the commands of its continuation (and of
    the named behaviours it calls), and the requests it has in η.  The ``new`` bodies
    are its children's programs, not its own."""
    state = c.actor(actor)
    rules: set[str] = {r.command.rule for r in c.requests if r.actor == actor and isinstance(r.command, ControlRequest)}
    queries: list[Query] = [
        r.command.query for r in c.requests if r.actor == actor and isinstance(r.command, ObserveRequest)
    ]
    migrates = any(r.actor == actor and isinstance(r.command, MigrateRequest) for r in c.requests)
    for stmt in statements(system, state.continuation if state is not None else ()):
        if isinstance(stmt, ControlCommand):
            rules.add(stmt.rule)
        elif isinstance(stmt, Observe) and stmt.query not in queries:
            queries.append(stmt.query)
        elif isinstance(stmt, Migrate):
            migrates = True
    return Program(frozenset(rules), tuple(queries), migrates)


def statements(system: System, body: Iterable[Stmt], *, children: bool = False) -> Iterator[Stmt]:
    """Every statement a body can still run, in the behaviours it calls too (and, with
    ``children``, in the bodies of the bigActors it creates)."""
    seen_defs: set[str] = set()
    stack = list(body)
    while stack:
        stmt = stack.pop()
        yield stmt
        if isinstance(stmt, If):
            stack += [*stmt.then, *stmt.otherwise]
        elif isinstance(stmt, (While, Loop)):
            stack += list(stmt.body)
        elif isinstance(stmt, New) and children:
            stack += list(stmt.body)
        elif isinstance(stmt, CallDef) and stmt.name not in seen_defs:
            seen_defs.add(stmt.name)
            stack += list(system.definitions[stmt.name].body)


def concrete_rules(system: System, program: Program, B: Bigraph, host: str):
    """R_a at B: each rule of the program, bound to ``host``, with every tuple of nodes
    of B (or outer names, for link parameters) as arguments."""
    model = system.model
    for name in sorted(program.rules):
        assert model is not None, "a spec whose bigActors request control(u) has a model (its reader checks it)"
        template = model.rule(name)
        choices = [
            sorted(B.outer) if p in template.link_parameters else sorted(v for v in B.nodes if not v.startswith("#"))
            for p in template.parameters
        ]
        for args in itertools.product(*choices):
            budget.check()  # every tuple of nodes: bounds hold inside R_a
            try:
                yield model.use(name, tuple(args), B, host)
            except RuleError:
                continue


def area_of_influence(system: System, c: Configuration, actor: str) -> frozenset[str]:
    """A^B_a (Def 3.5)."""
    host = c.host(actor)
    if host is None or host not in c.bigraph:
        return frozenset()
    return _influence(system, program_of(system, c, actor), c.bigraph, host)


def _influence(system: System, program: Program, B: Bigraph, host: str) -> frozenset[str]:
    found: set[str] = set()
    for rule in concrete_rules(system, program, B, host):
        for occurrence in occurrences(B, rule.redex, rule.literal):
            if host in occurrence.image:
                found |= occurrence.image
    return frozenset(found)


def area_of_observation(system: System, c: Configuration, actor: str) -> frozenset[str]:
    """O^B_a (Def 3.7)."""
    host = c.host(actor)
    if host is None or host not in c.bigraph:
        return frozenset()
    return _observation(program_of(system, c, actor), c.bigraph, host)


def _observation(program: Program, B: Bigraph, host: str) -> frozenset[str]:
    found: set[str] = set()
    for query in program.queries:
        try:
            found |= {v for _, nodes in observed_regions(query, B, host) for v in nodes}
        except QueryUndefined:
            continue
    return frozenset(found)


def _reachable(system: System, program: Program, B: Bigraph, host: str, migrate: bool, limit: int):
    """(bigraph, host) pairs reachable by the program's rules (and its migrations)."""
    start = (B, host)
    seen = {start}
    frontier = [start]
    complete = True
    while frontier:
        budget.check()
        b, h = frontier.pop()
        nexts = []
        for rule in concrete_rules(system, program, b, h):
            for occurrence in occurrences(b, rule.redex, rule.literal):
                try:
                    nexts.append((react(b, rule, occurrence), h))
                except RuleError:
                    continue
        if migrate:
            nexts += [(b, v) for v in b.nodes if v != h and set(b.ports(v)) & set(b.ports(h))]
        for pair in nexts:
            if pair[1] in pair[0] and pair not in seen:
                if len(seen) >= limit:
                    complete = False
                    continue
                seen.add(pair)
                frontier.append(pair)
    return seen, complete


@dataclass(frozen=True)
class Reach:
    """A reachable area and whether its search was complete within its bound."""

    nodes: frozenset[str]
    complete: bool


def reachable_influence(system: System, c: Configuration, actor: str, limit: int = 10_000) -> Reach:
    """Â^B_a (Def 3.6)."""
    host = c.host(actor)
    if host is None:
        return Reach(frozenset(), True)
    program = program_of(system, c, actor)
    pairs, complete = _reachable(system, program, c.bigraph, host, False, limit)
    return Reach(frozenset().union(*(_influence(system, program, b, h) for b, h in pairs)), complete)


def reachable_observation(system: System, c: Configuration, actor: str, limit: int = 10_000) -> Reach:
    """Ô^B_a (Def 3.8): by the rules of R_a, or by a migration of a."""
    host = c.host(actor)
    if host is None:
        return Reach(frozenset(), True)
    program = program_of(system, c, actor)
    pairs, complete = _reachable(system, program, c.bigraph, host, program.migrates, limit)
    return Reach(frozenset().union(*(_observation(program, b, h) for b, h in pairs)), complete)


def links_of(B: Bigraph, nodes: Iterable[str]) -> frozenset[str]:
    """The links of the ports of the nodes (Lks, Def 3.14)."""
    return frozenset(l for v in nodes if v in B for l in B.ports(v))


def changed_parts(c: Configuration, after: Configuration) -> frozenset[Part]:
    """The parts (``semantics.bigraphs.queries.Part``) that differ between c and
    ``after``: those of the bigraph (``bigraph_changes``), each node whose hosted
    bigActors differ, each bigActor whose host differs."""
    changed = set(bigraph_changes(c.bigraph, after.bigraph))
    hosted, hosted1 = c.hosted, after.hosted
    changed.update(
        ("hosted", v) for v in {*hosted, *hosted1} if sorted(hosted.get(v, ())) != sorted(hosted1.get(v, ()))
    )
    hosts, hosts1 = dict(c.hosts), dict(after.hosts)
    changed.update(("host", a) for a in {*hosts, *hosts1} if hosts.get(a) != hosts1.get(a))
    return frozenset(changed)


def observed_parts(system: System, c: Configuration, actor: str) -> frozenset[Part]:
    """The parts every query of the bigActor's program (Q_a, as Def 3.7 takes it) reads
    at c, its own host among them: the amended O^B_a of Thm 3.1r."""
    host = c.host(actor)
    if host is None:
        return frozenset()
    read: set[Part] = {("host", actor)}
    for query in program_of(system, c, actor).queries:
        read |= read_parts(query, c.bigraph, host)
    return frozenset(read)
