"""An occurrence of a rule in words: the nodes of the agent its redex's nodes are, where
they sit, the parameter d and the links (``bigactor react``, the REPL's ``matches``).

    >>> from semantics.bigraphs.bgm import read_model
    >>> from semantics.bigraphs.matching import occurrences
    >>> m = read_model(open("paper_examples/fig2_3_city.bgm").read())
    >>> rule = m.instantiate("MOVE")
    >>> print(occurrence_text(m.agent, rule, next(occurrences(m.agent, rule.redex, rule.literal))))
    MOVE: Street#0=street2, Smart=sp, Street#2=street0  in region 0, region 0  d = nil || nil || build0:Building | build1:Building  links r=road, x=e
"""

from __future__ import annotations

import re

from semantics.bigraphs.bigraph import Bigraph, Region, is_anonymous
from semantics.bigraphs.decomposition import decompose
from semantics.bigraphs.matching import Occurrence
from semantics.bigraphs.rules import Rule
from semantics.bigraphs.terms import format_term


def occurrence_text(agent: Bigraph, rule: Rule, occurrence: Occurrence, bars: bool = False) -> str:
    """One line: the rule, the nodes of the agent its redex's nodes are, where they sit,
    the parameter d and the links."""
    d = describe(agent, rule, occurrence, bars)
    nodes = ", ".join(f"{_redex_node(rule, r)}={b}" for r, b in d["nodes"].items()) or "no node"
    links = ", ".join(f"{_link(rule, r)}={b}" for r, b in d["links"].items())
    parts = [f"{rule.label}: {nodes}", f"in {', '.join(d['places'])}"]
    if rule.redex.sites:
        parts.append(f"d = {d['parameter']}")
    if links:
        parts.append(f"links {links}")
    return "  ".join(parts)


def _link(rule: Rule, name: str) -> str:
    """A link of the redex as its rule has it: a name it was written with, or, for a port
    it left unnamed (the reader calls it ``_sp_0``), the node and the port: ``sp[0]``."""
    m = re.fullmatch(r"_(.+)_(\d+)", name)
    if m is not None:
        for node in (m.group(1), f"#{m.group(1)}"):
            if node in rule.redex:
                return f"{_redex_node(rule, node)}[{m.group(2)}]"
    return name


def describe(agent: Bigraph, rule: Rule, occurrence: Occurrence, bars: bool) -> dict:
    parts = decompose(agent, rule.redex, occurrence)
    return {
        "nodes": dict(sorted(occurrence.nodes.items())),
        "places": [_show_parent(p) for p in occurrence.places],
        "links": dict(sorted(occurrence.links.items())),
        "context": format_term(parts.context, bars=bars),
        "parameter": format_term(parts.parameter, bars=bars),
    }


def _redex_node(rule: Rule, node: str) -> str:
    """A redex node as a reader knows it: its id, or its control (numbered if the redex
    has several nodes of that control)."""
    if not is_anonymous(node):
        return node
    control = rule.redex.control_name(node)
    alike = sorted(v for v in rule.redex.nodes_of_control(control) if is_anonymous(v))
    return control if len(alike) == 1 else f"{control}{node}"


def _show_parent(place) -> str:
    return f"region {place.index}" if isinstance(place, Region) else str(place)
