"""Hypothesis strategies: random bigraphs over a small signature, with given faces."""

from __future__ import annotations

from hypothesis import strategies as st

from semantics.bigraphs.bigraph import Bigraph, Region
from semantics.bigraphs.signature import Control, Signature

SIGNATURE = Signature([Control("A", 0), Control("B", 1), Control("C", 2), Control("P", 1, active=False)])
NAMES = ["x", "y", "z", "w"]
INNER = ["u", "v"]


@st.composite
def bigraphs(
    draw,
    *,
    max_nodes: int = 6,
    sites: int | None = None,
    regions: int | None = None,
    inner: frozenset[str] | None = None,
    outer: frozenset[str] | None = None,
    prefix: str = "v",
    ground: bool = False,
    anonymous: bool | None = None,
    signature: Signature = SIGNATURE,
    edges: bool = True,
) -> Bigraph:
    """A random bigraph ``⟨sites, inner⟩ → ⟨regions, outer⟩`` (faces drawn if not given).

    Node ids are ``{prefix}k`` or anonymous; link names come from NAMES, INNER and
    closed edges ``e0, e1``."""
    if ground:
        sites, inner = 0, frozenset()
    n_regions = draw(st.integers(1, 3)) if regions is None else regions
    n_sites = draw(st.integers(0, 2)) if sites is None else sites
    if outer is None:
        outer = frozenset(draw(st.lists(st.sampled_from(NAMES), max_size=3, unique=True)))
    if inner is None:
        inner = frozenset(draw(st.lists(st.sampled_from(INNER), max_size=2, unique=True)))
    count = draw(st.integers(0, max_nodes))
    controls = list(signature.values())
    edge_pool = ["e0", "e1"] if edges else []
    links = sorted(outer) + edge_pool
    ids, kinds, parent, ports = [], {}, {}, {}
    for k in range(count):
        anon = draw(st.booleans()) if anonymous is None else anonymous
        v = f"#{prefix}{k}" if anon else f"{prefix}{k}"
        control = draw(st.sampled_from(controls))
        places = [Region(i) for i in range(n_regions)] + ids
        if not places:
            break
        parent[v] = draw(st.sampled_from(places))
        if control.arity and not links:
            control = signature["A"]
        kinds[v] = control.name
        ports[v] = [draw(st.sampled_from(links)) for _ in range(control.arity)]
        ids.append(v)
    places = [Region(i) for i in range(n_regions)] + ids
    site_parents = [draw(st.sampled_from(places)) for _ in range(n_sites)] if places else []
    if n_sites and not places:
        return draw(st.nothing())
    inner_links = {x: draw(st.sampled_from(links)) for x in sorted(inner)} if links else {}
    if inner and not links:
        return draw(st.nothing())
    return Bigraph(
        signature,
        controls=kinds,
        parent=parent,
        ports=ports,
        site_parents=site_parents,
        regions=n_regions,
        outer=outer,
        edges=edge_pool,
        inner=inner_links,
    )


def faces():
    """A face ⟨width, names⟩."""
    return st.tuples(st.integers(0, 2), st.frozensets(st.sampled_from(NAMES), max_size=2))
