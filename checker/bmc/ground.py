"""A configuration ``⟨α | host | μ | η | B⟩`` as finitely many components, and every
ground instance of Fig 3.13's rules over the values those components take within K
steps: what ``bigactor bmc`` hands to z3.

The components (their keys):

    ("B",)           the bigraph B
    ("host", a)      host(a), or None
    ("alive", a)     a ∈ Dom(α)
    ("pc", a)        a's continuation: its program counter
    ("env", a, x)    E_a(x), or UNBOUND
    ("eta", r)       the copies of request r in η   (a multiset: no rule of Fig 3.13
    ("mu", m)        the copies of message m in μ    reads the order of either)

A *ground instance* of a rule is one of its steps with every value fixed: the
components it reads and their values (``pre``), the requests or messages it takes
(``takes``), what it writes (``writes``) and the requests or messages it adds.  Each is
found by running the rule itself (``semantics.bigactors.rules``) on a configuration
built from those values alone, so the instances are the rules' steps, and what a rule
reads is the one thing said here: the components listed by :func:`_reads_of_request`
and :func:`_instances_at`.  That claim is what the cross-check against ``explore``
(tests/test_bmc.py) tests.

Which values: those of the initial configurations, closed under the instances, K times
(:func:`ground`): a value a component holds after j steps is written by an instance
whose inputs it held after j−1.  The closure is exact, not an abstraction: the
encoding only ever combines values into configurations the steps reach.

Outside the fragment, said plainly (:class:`OutsideFragment`): ``new(b)`` (the universe
of bigActors is the spec's), and the semantics of Fig 3.6 and Ch. 5.
"""

from __future__ import annotations

import bisect
import itertools
from collections import Counter
from collections.abc import Hashable, Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from typing import Any, cast

from semantics.bigactors.areas import statements
from semantics.bigactors.behaviour import Assign, CallDef, New, Ready, Stmt, Var, next_step, subterms
from semantics.bigactors.configuration import (
    Actor,
    Configuration,
    ObserveRequest,
    Request,
    SendRequest,
)
from semantics.bigactors.system import System
from semantics.bigactors.values import Value
from semantics.bigraphs.bigraph import Bigraph
from semantics.bigraphs.queries import HostedAt
from semantics.errors import Position
from semantics.transitions import Transition

Key = tuple[Any, ...]
"""A component's key (see the module's docstring)."""


class _Unbound:
    def __repr__(self) -> str:
        return "UNBOUND"


UNBOUND = _Unbound()
"""The value of a variable not (yet) in E."""


class OutsideFragment(ValueError):
    """A construct of the spec that bmc does not encode, and where it is."""

    def __init__(self, message: str, position: Position | None = None) -> None:
        where = f"{position.source}:{position.line}:{position.column}: " if position is not None else ""
        super().__init__(f"{where}{message}")


@dataclass(frozen=True)
class Instance:
    """One ground instance of a rule: ``pre`` and ``takes`` hold in c, and c's step
    by it writes ``writes`` and adds ``adds``."""

    label: str
    pre: tuple[tuple[Key, Hashable], ...]
    takes: tuple[Key, ...] = ()
    writes: tuple[tuple[Key, Hashable], ...] = ()
    adds: tuple[Key, ...] = ()


@dataclass
class Ground:
    """The components, the values each takes within the bound, and the ground
    instances over them."""

    actors: tuple[str, ...]
    variables: dict[str, tuple[str, ...]]
    values: dict[Key, list[Hashable]]
    """Each valued component's values, in the order they were found."""
    counted: list[Key]
    """The ("eta", r) and ("mu", m) components."""
    instances: list[Instance]
    """In the order of the rounds they were found in."""
    found_in: list[int]
    """The round each instance was found in: none applies at a configuration fewer steps
    from the start (it needs a value found in that round)."""
    sizes: list[dict[Key, int]]
    """How many values each component had at the start of each round: the values a
    configuration j steps from the start can hold are the first ``sizes[j][k]``."""
    initial: list[tuple[dict[Key, Hashable], Counter]]
    rounds: int
    """How many rounds of the closure changed something (≤ K)."""
    depth: int
    """K: no request or message has more copies than K (each step adds one at most)."""
    ready: dict[str, frozenset[tuple[Stmt, ...]]] = field(default_factory=dict)
    """Each bigActor's continuations at ready(x) (Def 3.9's terminal configurations)."""

    def bound(self, key: Key, j: int) -> int:
        """How many of the component's values a configuration j steps from the start
        may hold (the first ones)."""
        return self.sizes[min(j, len(self.sizes) - 1)].get(key, 0)

    def available(self, j: int) -> int:
        """How many instances (the first ones) may apply j steps from the start."""
        return bisect.bisect_right(self.found_in, j)


def components(ground_actors: Iterable[str], variables: Mapping[str, tuple[str, ...]], c: Configuration):
    """c as (valued components, counted components): what the encoding's state is."""
    values: dict[Key, Hashable] = {("B",): c.bigraph}
    for a in ground_actors:
        values[("host", a)] = c.host(a)
        state = c.actor(a)
        values[("alive", a)] = state is not None
        if state is not None:
            values[("pc", a)] = state.continuation
            env = state.environment
            for x in variables[a]:
                values[("env", a, x)] = env.get(x, UNBOUND)
    counts: Counter = Counter()
    for r in c.requests:
        counts[("eta", r)] += 1
    for m in c.messages:
        counts[("mu", m)] += 1
    return values, counts


def check_fragment(system: System) -> None:
    """Raise :class:`OutsideFragment` for what bmc does not encode."""
    if system.semantics != "bigactor" or system.model is None:
        raise OutsideFragment(
            f"bmc encodes Fig 3.13's rules (bigactor semantics); {system.source} has {system.semantics} semantics"
        )
    for spec in system.actors:
        for stmt in statements(system, spec.body, children=True):
            if isinstance(stmt, New):
                raise OutsideFragment(
                    f"new(…) creates bigActors, and bmc's bigActors are the spec's: {spec.name}'s {stmt} "
                    "is outside the fragment bmc encodes (explore it instead)",
                    stmt.pos,
                )


def _variables(system: System) -> dict[str, tuple[str, ...]]:
    """Every variable a bigActor's E can hold: its initial ones, and those its
    statements (and the behaviours it calls) assign, receive into or take as parameters."""
    found: dict[str, tuple[str, ...]] = {}
    for spec in system.actors:
        names = {x for x, _ in spec.env}
        for stmt in statements(system, spec.body):
            if isinstance(stmt, Assign):
                names.add(stmt.var)
            elif isinstance(stmt, Ready):
                names.add(stmt.var)
            elif isinstance(stmt, CallDef):
                names.update(system.definitions[stmt.name].params)
        found[spec.name] = tuple(sorted(names))
    return found


def _free(step: Stmt) -> Iterator[str]:
    """The variables a statement's own expressions mention (not its body's): a superset
    of those its step depends on (a lambda's parameters too)."""
    return (n.name for n in subterms(step) if isinstance(n, Var))


def tag(value: Hashable) -> tuple:
    """A value as a key that tells apart what Python's == does not (True and 1)."""
    return (type(value).__name__, value)


def _synthetic(ground: _Closure, assignment: Mapping[Key, Hashable], counts: Iterable[Key]) -> Configuration:
    """A configuration holding the values ``assignment`` gives (an alive bigActor with
    no pc given has the empty behaviour) and one copy of each of ``counts``."""
    actors = {}
    for a in ground.actors:
        if assignment.get(("alive", a)):
            env = {
                x: cast(Value, v)
                for x in ground.variables[a]
                if (v := assignment.get(("env", a, x), UNBOUND)) is not UNBOUND
            }
            pc = assignment.get(("pc", a), ())
            assert isinstance(pc, tuple)
            actors[a] = Actor.make(env, pc)
    hosts = {a: h for a in ground.actors if isinstance(h := assignment.get(("host", a)), str)}
    requests = [k[1] for k in counts if k[0] == "eta"]
    messages = [k[1] for k in counts if k[0] == "mu"]
    bigraph = assignment.get(("B",), ground.placeholder)
    assert isinstance(bigraph, Bigraph)
    return Configuration.make(actors, hosts, messages, requests, bigraph)


@dataclass
class _Closure:
    system: System
    actors: tuple[str, ...]
    variables: dict[str, tuple[str, ...]]
    placeholder: Bigraph
    values: dict[Key, dict[tuple, Hashable]]
    """Each component's values, by their tags, in the order they were found."""
    counted: dict[Key, None]
    cache: dict[tuple, list[Instance]] = field(default_factory=dict)

    def domain(self, key: Key) -> list[Hashable]:
        return list(self.values.setdefault(key, {}).values())

    def add(self, key: Key, value: Hashable) -> bool:
        found = self.values.setdefault(key, {})
        if tag(value) in found:
            return False
        found[tag(value)] = value
        return True


def _instances_of(
    closure: _Closure, assignment: dict[Key, Hashable], counts: tuple[Key, ...], actor: str, served: bool
):
    """The ground instances of every rule of the system at the configuration built from
    ``assignment`` and ``counts``: its steps of ``actor`` that serve a request (or
    that do not)."""
    key = (actor, served, tuple((k, tag(v)) for k, v in sorted(assignment.items(), key=_by_key)), counts)
    found = closure.cache.get(key)
    if found is not None:
        return found
    c = _synthetic(closure, assignment, counts)
    before, before_counts = components(closure.actors, closure.variables, c)
    found = []
    seen = set()
    for rule in closure.system.rules:
        for t in rule(closure.system, c, actor):
            if not isinstance(t, Transition) or (t.served is not None) != served:
                continue
            instance = _instance(closure, t, assignment, counts, before, before_counts)
            if instance not in seen:
                seen.add(instance)
                found.append(instance)
    closure.cache[key] = found
    return found


def _instance(closure: _Closure, t: Transition, assignment, counts, before, before_counts) -> Instance:
    after, after_counts = components(closure.actors, closure.variables, t.target)
    writes = []
    for k, v in after.items():
        if k in before and tag(before[k]) == tag(v):
            continue
        if k[0] == "env" and v is UNBOUND:
            continue  # a variable the synthetic E left out stays as it is
        if k[0] in ("pc", "env") and not after.get(("alive", k[1])):
            continue
        writes.append((k, v))
    takes = tuple(sorted((k for k in before_counts if after_counts[k] < before_counts[k]), key=repr))
    adds = tuple(sorted((k for k in after_counts if after_counts[k] > before_counts[k]), key=repr))
    assert all(after_counts[k] == before_counts[k] - 1 for k in takes)
    assert all(after_counts[k] == before_counts[k] + 1 for k in adds)
    return Instance(
        str(t.label),
        tuple(sorted(assignment.items(), key=_by_key)),
        takes,
        tuple(sorted(writes, key=_by_key)),
        adds,
    )


def _combinations(closure: _Closure, keys: list[Key], fixed: dict[Key, Hashable]) -> Iterator[dict[Key, Hashable]]:
    domains = [closure.domain(k) for k in keys]
    for values in itertools.product(*domains):
        yield {**fixed, **dict(zip(keys, values, strict=True))}


def _reads_of_request(closure: _Closure, r: Request) -> list[Key]:
    """What serving r reads (⟨obs⟩ ⟨ctr⟩ ⟨mgrt⟩ ⟨snd⟩): B and the requester's host;
    HOSTED_AT every host and who is alive; ⟨snd⟩ the receiver's host (and, under the
    reading snd = to-alive, whether it is alive)."""
    keys: list[Key] = [("B",), ("host", r.actor)]
    command = r.command
    if isinstance(command, ObserveRequest) and _hosted_at(command.query):
        keys += [k for a in closure.actors for k in (("host", a), ("alive", a)) if k not in keys]
    if isinstance(command, SendRequest) and command.to in closure.actors:
        keys += [("host", command.to)] if ("host", command.to) not in keys else []
        if closure.system.readings["snd"] == "to-alive":
            keys.append(("alive", command.to))
    return keys


def _hosted_at(query: object) -> bool:
    return any(isinstance(n, HostedAt) for n in subterms(query))


def _instances_at(closure: _Closure) -> list[Instance]:
    """Every ground instance over the values found so far."""
    found: list[Instance] = []
    for a in closure.actors:
        for pc in closure.domain(("pc", a)):
            assert isinstance(pc, tuple)
            step = next_step(pc)
            fixed: dict[Key, Hashable] = {("alive", a): True, ("pc", a): pc}
            if step is None:  # ⟨nil⟩, which under nil = drop-host writes the host
                for assignment in _combinations(closure, [("host", a)], fixed):
                    found += _instances_of(closure, assignment, (), a, served=False)
            elif isinstance(step, Ready):  # ⟨rcv⟩: one instance per message for a
                for m in list(closure.counted):
                    if m[0] == "mu" and m[1].to == a:
                        found += _instances_of(closure, dict(fixed), (m,), a, served=False)
            else:  # ⟨fun⟩ ⟨req⟩: E at the variables the statement mentions
                reads = [("env", a, x) for x in sorted(set(_free(step))) if x in closure.variables[a]]
                for assignment in _combinations(closure, reads, fixed):
                    found += _instances_of(closure, assignment, (), a, served=False)
    for k in list(closure.counted):
        if k[0] != "eta":
            continue
        r = k[1]
        for assignment in _combinations(closure, _reads_of_request(closure, r), {}):
            found += _instances_of(closure, assignment, (k,), r.actor, served=True)
    return found


def ground(system: System, initial: list[Configuration], depth: int) -> Ground:
    """The components of ``system``'s configurations and the ground instances of its
    rules within ``depth`` steps of ``initial``."""
    check_fragment(system)
    actors = tuple(sorted(spec.name for spec in system.actors))
    variables = _variables(system)
    closure = _Closure(system, actors, variables, initial[0].bigraph, {}, {})
    starts = []
    for c in initial:
        values, counts = components(actors, variables, c)
        starts.append((values, counts))
        for k, v in values.items():
            closure.add(k, v)
        for k in counts:
            closure.counted.setdefault(k, None)
    rounds = 0
    instances: list[Instance] = []
    first: dict[Instance, int] = {}  # the round each instance was first found in
    sizes: list[dict[Key, int]] = []
    for r in range(depth + 1):
        sizes.append({k: len(v) for k, v in closure.values.items()})
        instances = _instances_at(closure)
        for instance in instances:
            first.setdefault(instance, r)
        grown = False
        for instance in instances:
            for k, v in instance.writes:
                grown |= closure.add(k, v)
            for k in instance.adds:
                if k not in closure.counted:
                    closure.counted[k] = None
                    grown = True
        if not grown:
            break
        rounds += 1
    if grown:
        sizes.append({k: len(v) for k, v in closure.values.items()})
    instances.sort(key=first.__getitem__)  # stable: within a round, as found
    for a in actors:
        for x in variables[a]:
            closure.add(("env", a, x), UNBOUND)
        closure.add(("host", a), None)
        closure.add(("alive", a), False)
        closure.add(("alive", a), True)
    ready = {
        a: frozenset(
            pc for pc in closure.domain(("pc", a)) if isinstance(pc, tuple) and isinstance(next_step(pc), Ready)
        )
        for a in actors
    }
    return Ground(
        actors,
        variables,
        {k: list(v.values()) for k, v in closure.values.items()},
        list(closure.counted),
        instances,
        [first[i] for i in instances],
        sizes,
        starts,
        rounds,
        depth,
        ready,
    )


def _by_key(item: tuple[Key, Hashable]) -> str:
    return repr(item[0])
