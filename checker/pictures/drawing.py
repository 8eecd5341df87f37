"""Bigraphs and configurations as the thesis draws them, in Graphviz's DOT language:
regions as dashed rectangles, nodes as nested rounded shapes labelled ``id : Control``,
sites as grey boxes, ports as dots on their node, links as lines joining their ports,
outer names as loose ends at the top (inner names at the bottom), a closed edge with
several points as a junction; for a configuration, each bigActor as a badge on its host
(Fig. 3.15), μ and η listed beside.

Only text is made here; :mod:`checker.pictures.render` runs the layout program.


    >>> from semantics.bigraphs.signature import Signature
    >>> from semantics.bigraphs.terms import parse_term
    >>> bigraph_dot(parse_term("A[x].B", Signature.of(A=1, B=0))).splitlines()[0]
    'digraph "bigraph" {'
"""

from __future__ import annotations

from html import escape

from semantics.bigactors.configuration import ActorConfiguration, Configuration
from semantics.bigraphs.bigraph import Bigraph, Port, Region, Site, is_anonymous

FONT = 'fontname="Helvetica", fontsize=11'


class _Ids:
    """DOT identifiers for the parts of a bigraph (node ids may be anything a term allows)."""

    def __init__(self) -> None:
        self.table: dict[tuple, str] = {}

    def __call__(self, *key) -> str:
        return self.table.setdefault(key, f"x{len(self.table)}")


def bigraph_dot(
    b: Bigraph,
    title: str = "bigraph",
    hosted: dict[str, list[str]] | None = None,
    side: list[str] | None = None,
    changed: frozenset[str] = frozenset(),
) -> str:
    """The DOT text of ``b``.  ``hosted``: the bigActors each node hosts (drawn as badges);
    ``side``: lines listed beside the picture (μ, η); ``changed``: nodes to highlight."""
    ids = _Ids()
    hosted = hosted or {}
    out = [
        f"digraph {_quote(title)} {{",
        f"  graph [compound=true, {FONT}, tooltip={_quote(title)}];",
        f"  node [{FONT}]; edge [{FONT}, dir=none];",
    ]

    def place(v, indent: str) -> None:
        if isinstance(v, Site):
            out.append(
                f'{indent}{ids("site", v.index)} [label="{v.index}", shape=box, style=filled, '
                'fillcolor="#d9d9d9", color="#999999", width=0.3, height=0.25];'
            )
            return
        label = b.control_name(v) if is_anonymous(v) else f"{v} : {b.control_name(v)}"
        color = '; color="#d62728"; penwidth=2' if v in changed else ""
        out.append(f"{indent}subgraph cluster_{ids('node', v)} {{")
        out.append(
            f"{indent}  label={_quote(label)}; style=rounded{color}; tooltip={_quote(label)}; id={_quote('node-' + v)};"
        )
        # a cluster is drawn only if something is in it: an invisible anchor keeps empty nodes
        out.append(f'{indent}  {ids("anchor", v)} [label="", shape=point, style=invis, width=0.01];')
        for k, _ in enumerate(b.ports(v)):
            out.append(
                f'{indent}  {ids("port", v, k)} [label="", shape=point, width=0.07, tooltip="port {k} of {escape(v)}"];'
            )
        for a in hosted.get(v, ()):
            out.append(
                f'{indent}  {ids("actor", a)} [label={_quote(a)}, shape=box, style="rounded,filled", '
                f'fillcolor="#fff2a8", color="#b59b00", tooltip={_quote("bigActor " + a)}, id={_quote("actor-" + a)}];'
            )
        for child in b.children(v):
            place(child, indent + "  ")
        out.append(f"{indent}}}")

    for r in range(b.regions):
        out.append(f"  subgraph cluster_{ids('region', r)} {{")
        out.append(f'    label="{r}"; style=dashed; color="#777777"; id="region-{r}";')
        out.append(f'    {ids("anchor-region", r)} [label="", shape=point, style=invis, width=0.01];')
        for child in b.children(Region(r)):
            place(child, "    ")
        out.append("  }")
    out += _links(b, ids)
    if side:
        rows = "".join(f'<TR><TD ALIGN="LEFT">{escape(line)}</TD></TR>' for line in side)
        out.append(f'  {ids("side")} [shape=plaintext, label=<<TABLE BORDER="0" CELLBORDER="0">{rows}</TABLE>>];')
    out.append("}")
    return "\n".join(out) + "\n"


def _links(b: Bigraph, ids: _Ids) -> list[str]:
    """Outer names on top, inner names below, a junction for an edge of several points."""
    out = []
    top = [ids("outer", y) for y in sorted(b.outer)]
    for y in sorted(b.outer):
        out.append(
            f'  {ids("outer", y)} [label={_quote(y)}, shape=plaintext, fontcolor="#1f5fbf", id={_quote("link-" + y)}];'
        )
    if top:
        out.append(f"  {{rank=min; {'; '.join(top)};}}")
    inner = sorted(b.inner)
    for x in inner:
        out.append(f'  {ids("inner", x)} [label={_quote(x)}, shape=plaintext, fontcolor="#1f5fbf"];')
    if inner:
        out.append(f"  {{rank=max; {'; '.join(ids('inner', x) for x in inner)};}}")
    for link in sorted({l for v in b.nodes for l in b.ports(v)} | set(b.outer) | set(b.edges)):
        points = b.points(link)
        ends = [ids("port", p.node, p.index) if isinstance(p, Port) else ids("inner", p.name) for p in points]
        if link in b.outer:
            hub = ids("outer", link)
        elif len(ends) > 1:
            hub = ids("edge", link)
            name = link.lstrip("/").split("#")[0]
            out.append(
                f'  {hub} [label="", shape=point, width=0.1, color="#1f5fbf", '
                f"tooltip={_quote('edge ' + name)}, id={_quote('link-' + name)}];"
            )
        else:
            continue  # an idle port: a dot with no line
        for end in ends:
            out.append(f'  {hub} -> {end} [color="#1f5fbf"];')
    return out


def configuration_dot(c: Configuration, title: str = "configuration", changed: frozenset[str] = frozenset()) -> str:
    """⟨α | host | μ | η | B⟩: B with each bigActor on its host, μ and η beside."""
    side = ["μ:", *(f"  {m}" for m in c.messages)] if c.messages else ["μ: ∅"]
    side += ["η, oldest first:", *(f"  {k}. {r}" for k, r in enumerate(c.requests, 1))] if c.requests else ["η: ∅"]
    unhosted = [a for a, _ in c.actors if c.host(a) is None]
    if unhosted:
        side.append("not hosted: " + ", ".join(unhosted))
    if isinstance(c, ActorConfiguration):
        lines = "".join(f"<TR><TD>{escape(line)}</TD></TR>" for line in [*(a for a, _ in c.actors), *side])
        return f"digraph {_quote(title)} {{ x0 [shape=plaintext, label=<<TABLE>{lines}</TABLE>>]; }}\n"
    return bigraph_dot(c.bigraph, title, c.hosted, side, changed)


def _quote(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'
