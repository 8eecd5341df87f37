"""What a step changed, in words: each part of ``⟨α | host | μ | η | B⟩`` that differs
between two configurations — bigActors (created, ended, next command, variables),
hosts, messages, requests and the bigraph's edits (nodes added, removed, moved or
relinked).

    >>> from specs.language import load_spec
    >>> from semantics.bigactors.executions import successors
    >>> system = load_spec("paper_examples/ex3_5_app2_social2.bas")
    >>> c0 = system.initial()
    >>> for line in configuration_diff(c0, successors(system, c0)[0].target): print(line)
    α: app2 next: observe(CHILDREN(PARENT(HOST))) (was control(MOVE_HOST_TO(street1)))
    η: + (app2, control(MOVE_HOST_TO(street1)))
"""

from __future__ import annotations

from collections import Counter

from semantics.bigactors.configuration import ActorConfiguration, Configuration
from semantics.bigactors.values import show
from semantics.bigraphs.bigraph import Bigraph, Port, Region, is_anonymous
from semantics.logical_space.configuration import SpatialConfiguration
from semantics.logical_space.physical import PhysicalModel


def configuration_diff(before: Configuration, after: Configuration) -> list[str]:
    lines = _actors(before, after) + _hosts(before, after)
    lines += _multiset("μ", [str(m) for m in before.messages], [str(m) for m in after.messages])
    lines += _multiset("η", [str(r) for r in before.requests], [str(r) for r in after.requests])
    if not isinstance(before, ActorConfiguration) and not isinstance(after, ActorConfiguration):
        lines += [f"B: {line}" for line in bigraph_diff(before.bigraph, after.bigraph)]
    if isinstance(before, SpatialConfiguration) and isinstance(after, SpatialConfiguration):
        lines += [f"P: {line}" for line in physical_diff(before.physical, after.physical)]
        was, now = dict(before.beta), dict(after.beta)
        lines += [
            f"β: {l} ↦ {now[l]}" + (f" (was {was[l]})" if l in was else " (new)")
            for l in sorted(now)
            if was.get(l) != now[l]
        ]
    return lines or ["nothing changed"]


def _points(location) -> str:
    return ", ".join(f"({x:g}, {y:g})" for x, y in location.coordinates)


def physical_diff(a: PhysicalModel, b: PhysicalModel) -> list[str]:
    """Locations that appeared, vanished, moved or changed shape, with parent_P's change;
    connections that came up, went down or changed whom they join."""
    lines = []
    for name in sorted(set(a.names) | set(b.names)):
        old, new = a.location(name), b.location(name)
        if old is None:
            lines.append(f"+ {new}")
        elif new is None:
            lines.append(f"− {name}")
        elif old != new:
            lines.append(f"{name} moved to {_points(new)} (was {_points(old)})")
        if old is not None and new is not None and a.parent(name) != b.parent(name):
            lines.append(f"{name} is in {b.parent(name) or 'no region'} (was in {a.parent(name) or 'no region'})")
    was = {c.name: c.locations for c in a.connections}
    now = {c.name: c.locations for c in b.connections}
    for name in sorted(set(was) | set(now)):
        if was.get(name) != now.get(name):
            joins = ", ".join(sorted(now[name])) if name in now else ""
            lines.append(f"connection {name}: " + (f"joins {joins or 'nothing'}" if name in now else "down"))
    return lines


def _actors(before: Configuration, after: Configuration) -> list[str]:
    was, now = before.alpha, after.alpha
    lines = [f"α: {a} created, next: {_next(now[a])}" for a in now if a not in was]
    lines += [f"α: {a} ended (nil)" for a in was if a not in now]
    for a in (a for a in now if a in was):
        old, new = was[a], now[a]
        if old.next != new.next or old.continuation != new.continuation:
            lines.append(f"α: {a} next: {_next(new)} (was {_next(old)})")
        old_env, new_env = old.environment, new.environment
        for x in sorted(set(old_env) | set(new_env)):
            if x not in new_env:
                lines.append(f"α: {a}: {x} unset")
            elif x not in old_env or show(old_env[x]) != show(new_env[x]):
                previous = f" (was {show(old_env[x])})" if x in old_env else " (new)"
                lines.append(f"α: {a}: {x} = {show(new_env[x])}{previous}")
    return lines


def _next(actor) -> str:
    return "nil" if actor.next is None else str(actor.next)


def _hosts(before: Configuration, after: Configuration) -> list[str]:
    was, now = dict(before.hosts), dict(after.hosts)
    lines = []
    for a in sorted(set(was) | set(now)):
        if was.get(a) != now.get(a):
            old = was.get(a, "undefined")
            new = now.get(a, "undefined")
            lines.append(f"host({a}): {new} (was {old})")
    return lines


def _multiset(name: str, was: list[str], now: list[str]) -> list[str]:
    old, new = Counter(was), Counter(now)
    lines = [f"{name}: − {item}" for item in (old - new).elements()]
    return lines + [f"{name}: + {item}" for item in (new - old).elements()]


def bigraph_diff(a: Bigraph, b: Bigraph) -> list[str]:
    """Nodes with an identity compare by it; anonymous ones by control and place."""
    lines = []
    named_a = {v for v in a.nodes if not is_anonymous(v)}
    named_b = {v for v in b.nodes if not is_anonymous(v)}
    for v in sorted(named_a - named_b):
        lines.append(f"removed {v}:{a.control_name(v)} from {_where(a, v)}")
    for v in sorted(named_b - named_a):
        lines.append(f"added {v}:{b.control_name(v)} in {_where(b, v)}")
    for v in sorted(named_a & named_b):
        if _where(a, v) != _where(b, v):
            lines.append(f"moved {v} into {_where(b, v)} (was in {_where(a, v)})")
        if _links(a, v) != _links(b, v):
            lines.append(f"relinked {v}: [{_links(b, v)}] (was [{_links(a, v)}])")
    anonymous_a = Counter((a.control_name(v), _where(a, v)) for v in a.nodes if is_anonymous(v))
    anonymous_b = Counter((b.control_name(v), _where(b, v)) for v in b.nodes if is_anonymous(v))
    lines += [f"removed a {c} from {p}" for c, p in (anonymous_a - anonymous_b).elements()]
    lines += [f"added a {c} in {p}" for c, p in (anonymous_b - anonymous_a).elements()]
    return lines


def _where(b: Bigraph, v: str) -> str:
    p = b.parent(v)
    if isinstance(p, Region):
        return f"region {p.index}"
    return b.control_name(p) if is_anonymous(p) else p


def _links(b: Bigraph, v: str) -> str:
    """Each port by what it reaches (an outer name, or the nodes sharing the edge):
    edge names are not kept by reactions, what they connect is."""
    return ", ".join(_reach(b, v, l) for l in b.ports(v))


def _reach(b: Bigraph, v: str, link: str) -> str:
    if link in b.outer:
        return link
    peers = sorted(
        {
            b.control_name(p.node) if is_anonymous(p.node) else p.node
            for p in b.points(link)
            if isinstance(p, Port) and p.node != v
        }
    )
    return "with " + " ".join(peers) if peers else "-"


def changed_nodes(before: Configuration, after: Configuration) -> frozenset[str]:
    """The named nodes a step touched: added, moved or relinked in B, or hosting a
    bigActor that arrived or left — what a picture of ``after`` highlights."""
    a, b = before.bigraph, after.bigraph
    found: set[str] = set()
    if a is not None and b is not None:
        named = {v for v in b.nodes if not is_anonymous(v)}
        for v in named:
            if v not in a or _where(a, v) != _where(b, v) or _links(a, v) != _links(b, v):
                found.add(v)
    was, now = dict(before.hosts), dict(after.hosts)
    for actor in set(was) | set(now):
        if was.get(actor) != now.get(actor) and now.get(actor) is not None:
            found.add(now[actor])
    return frozenset(found)
