"""Configurations and bigraphs as people read them: bigActors with their next command,
hosts, μ, η in request order, the bigraph as an indented tree and as a term.

    >>> from specs.language import load_spec
    >>> for line in configuration_text(load_spec("paper_examples/ex3_5_app2_social2.bas").initial()).splitlines()[:3]:
    ...     print(line)
    bigActors (α, host):
      app2    at sp  next: control(MOVE_HOST_TO(street1))
      social2 at srv  next: ready(photo)  [log = []]
"""

from __future__ import annotations

from semantics.bigactors.configuration import ActorConfiguration, Configuration
from semantics.bigactors.values import show, to_json
from semantics.bigraphs.bigraph import Bigraph, Region, Site
from semantics.bigraphs.terms import format_term
from semantics.logical_space.configuration import SpatialConfiguration
from semantics.transitions import Label


def label_text(label: Label, ascii_only: bool = False) -> str:
    return label.ascii() if ascii_only else str(label)


def bigraph_tree(b: Bigraph, indent: str = "  ") -> list[str]:
    """One line per node, children indented under their parent, regions numbered."""
    lines: list[str] = []

    def place(p, depth: int) -> None:
        if isinstance(p, Site):
            lines.append(f"{indent * depth}${p.index}")
            return
        control = b.control_name(p)
        name = control if p.startswith("#") else f"{p}:{control}"
        links = f"[{','.join(_link(b, l) for l in b.ports(p))}]" if b.ports(p) else ""
        lines.append(f"{indent * depth}{name}{links}")
        for c in b.children(p):
            place(c, depth + 1)

    for i in range(b.regions):
        lines.append(f"region {i}")
        for c in b.children(Region(i)):
            place(c, 1)
    names = []
    if b.outer:
        names.append("outer names: " + ", ".join(sorted(b.outer)))
    if b.edges:
        names.append("closed edges: " + ", ".join(sorted(_link(b, e) for e in b.edges)))
    return lines + names


def _link(b: Bigraph, link: str) -> str:
    if link in b.edges:
        return "-" if len(b.points(link)) == 1 else f"/{link.lstrip('/').split('#')[0] or 'e'}"
    return link


def actors_lines(c: Configuration) -> list[str]:
    """α and host: each bigActor with its host, next command and environment."""
    out = ["bigActors (α, host):" if not isinstance(c, ActorConfiguration) else "actors (α):"]
    if not c.actors:
        out.append("  none")
    width = max((len(a) for a, _ in c.actors), default=0)
    for a, actor in c.actors:
        host = c.host(a)
        at = f" at {host}" if host is not None else ""
        step = actor.next
        nxt = str(step) if step is not None else "nil"
        env = ", ".join(f"{x} = {_short(show(v))}" for x, v in actor.env)
        line = f"  {a.ljust(width)}{at}  next: {nxt}"
        if env:
            line += f"  [{env}]"
        out.append(line)
    return out


def messages_lines(c: Configuration) -> list[str]:
    return ["messages (μ):" + ("" if c.messages else " none"), *(f"  {m}" for m in c.messages)]


def requests_lines(c: Configuration) -> list[str]:
    return [
        "requests (η, oldest first):" + ("" if c.requests else " none"),
        *(f"  {k}. {r}" for k, r in enumerate(c.requests, 1)),
    ]


def bigraph_lines(c: Configuration) -> list[str]:
    if isinstance(c, ActorConfiguration):
        return ["bigraph (B): none (actor semantics)"]
    return ["bigraph (B):", *(f"  {line}" for line in bigraph_tree(c.bigraph)), f"  term: {format_term(c.bigraph)}"]


def physical_lines(c: Configuration) -> list[str]:
    """P (each location with its parent_P), β, and whether S is consistent (Def 5.4)."""
    if not isinstance(c, SpatialConfiguration):
        return []
    P = c.physical
    out = ["physical model (P):" + ("" if P.locations or P.connections else " empty")]
    for location in P.locations:
        parent = P.parent(location.name)
        out.append(f"  {location}" + (f"   in {parent}" if parent else ""))
    for connection in P.connections:
        out.append(f"  connection {connection.name}: {', '.join(sorted(connection.locations)) or 'nothing'}")
    out.append("interpretation (β): " + (", ".join(f"{l} ↦ {p}" for l, p in c.beta) or "none"))
    problems = c.structure.inconsistencies()
    out.append("consistent (Def 5.4)" if not problems else "inconsistent (Def 5.4):")
    return out + [f"  {p}" for p in problems]


def configuration_text(c: Configuration, ascii_only: bool = False) -> str:
    """``⟨α | host | μ | η | B⟩`` (and P, β for ⟨α | S | η⟩), section by section."""
    out = actors_lines(c) + messages_lines(c)
    if not isinstance(c, ActorConfiguration):
        out += requests_lines(c) + bigraph_lines(c) + physical_lines(c)
    return as_text(out, ascii_only)


def configuration_json(c: Configuration) -> dict:
    """The configuration as JSON (``show --json``, ``run --json``): each bigActor with its
    host, next statement and environment (values as the trace format writes them), μ,
    η oldest first, and B as a term."""
    data: dict = {
        "bigactors": [
            {
                "name": a,
                "host": c.host(a),
                "next": str(actor.next) if actor.next is not None else "nil",
                "env": {x: to_json(v) for x, v in actor.env},
            }
            for a, actor in c.actors
        ],
        "messages": [{"to": m.to, "value": to_json(m.value)} for m in c.messages],
    }
    if not isinstance(c, ActorConfiguration):
        data["requests"] = [{"actor": r.actor, "command": r.evaluated} for r in c.requests]
        data["bigraph"] = format_term(c.bigraph)
    return data


def as_text(lines: list[str], ascii_only: bool = False) -> str:
    text = "\n".join(lines)
    if ascii_only:
        text = text.replace("⟨", "<").replace("⟩", ">").replace("⇐", "<=")
    return text


def _short(text: str, limit: int = 60) -> str:
    return text if len(text) <= limit else text[: limit - 1] + "…"
