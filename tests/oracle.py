"""A second matcher, used only as an oracle: generate every candidate decomposition of
a small agent by brute force and keep those for which ``C ∘ (R ⊗ id_Z) ∘ d = B`` holds,
checked by composing (Def 2.3) and comparing — not by the matcher's reasoning."""

from __future__ import annotations

import itertools

from semantics.bigraphs.algebra import compose, identity, rename, tensor
from semantics.bigraphs.bigraph import Bigraph, Region, is_anonymous
from semantics.errors import BigraphError


def brute_occurrences(B: Bigraph, R: Bigraph, literal: frozenset[str]) -> set[tuple]:
    """The keys (as :meth:`Occurrence.key` makes them) of every occurrence of R in B."""
    found: set[tuple] = set()
    r_nodes = sorted(R.nodes)
    places = [Region(i) for i in range(B.regions)] + sorted(B.nodes)
    for image in itertools.permutations(sorted(B.nodes), len(r_nodes)):
        f = dict(zip(r_nodes, image, strict=False))
        if any(R.control_name(v) != B.control_name(w) for v, w in f.items()):
            continue
        if any(not is_anonymous(v) and v != w for v, w in f.items()):
            continue
        links = _links(B, R, f, literal)
        if links is None:
            continue
        name_links, edge_links = links
        rest = [v for v in sorted(B.nodes) if v not in image]
        owners = [None, *range(R.sites)]
        for chosen in itertools.product(places, repeat=R.regions):
            if any(not _active_context(B, p) for p in chosen):
                continue
            for owner in itertools.product(owners, repeat=len(rest)):
                own = dict(zip(rest, owner, strict=False))
                params = tuple(
                    frozenset(v for v in rest if own[v] == j and own.get(B.parent(v), "image") != j)
                    for j in range(R.sites)
                )
                if _composes(B, R, f, chosen, own, params, name_links, edge_links):
                    key = (
                        tuple(sorted(f.items())),
                        tuple(chosen),
                        tuple(tuple(sorted(map(repr, p))) for p in params),
                        tuple(sorted(name_links.items())),
                        tuple(sorted(edge_links.items())),
                    )
                    found.add(key)
    return found


def _active_context(B: Bigraph, place) -> bool:
    chain = [place, *B.ancestors(place)] if isinstance(place, str) else [place]
    return all(B.control(p).active for p in chain if isinstance(p, str))


def _links(B: Bigraph, R: Bigraph, f: dict[str, str], literal: frozenset[str]):
    names: dict[str, str] = {}
    edges: dict[str, str] = {}
    for v, w in f.items():
        for lr, lb in zip(R.ports(v), B.ports(w), strict=False):
            table = edges if lr in R.edges else names
            if table.setdefault(lr, lb) != lb:
                return None
    for y in R.outer:
        if y in literal:
            if names.setdefault(y, y) != y or y not in B.outer:
                return None
        elif y not in names:
            return None
    if any(e not in B.edges for e in edges.values()) or len(set(edges.values())) != len(edges):
        return None
    return names, edges


def _composes(B, R, f, chosen, own, params, name_links, edge_links) -> bool:
    """Whether C ∘ (R ⊗ id_Z) ∘ d = B for the context and parameter this choice gives."""
    param_nodes = [v for v, j in own.items() if j is not None]
    context_nodes = [v for v, j in own.items() if j is None]
    z = {l: f"z_{k}" for k, l in enumerate(sorted({l for v in param_nodes for l in B.ports(v)}))}
    try:
        d = Bigraph(
            B.signature,
            controls={v: B.control_name(v) for v in param_nodes},
            parent={v: (Region(own[v]) if v in params[own[v]] else B.parent(v)) for v in param_nodes},
            ports={v: [z[l] for l in B.ports(v)] for v in param_nodes},
            regions=R.sites,
            outer=set(z.values()),
        )
        inner = {**{y: l for y, l in name_links.items()}, **{n: l for l, n in z.items()}}
        C = Bigraph(
            B.signature,
            controls={v: B.control_name(v) for v in context_nodes},
            parent={v: B.parent(v) for v in context_nodes},
            ports={v: list(B.ports(v)) for v in context_nodes},
            site_parents=list(chosen),
            regions=B.regions,
            outer=B.outer,
            edges=[e for e in B.edges if e not in edge_links.values()],
            inner=inner,
        )
        middle = tensor(rename(R, f, dict(edge_links)), identity(B.signature, 0, z.values()))
        return identical(compose(C, compose(middle, d)), B)
    except BigraphError:
        return False


def identical(a: Bigraph, b: Bigraph) -> bool:
    """Equal *as concrete bigraphs*: the same node ids, edge names and maps (equality
    proper is up to support, which would accept a decomposition that swaps two
    anonymous nodes)."""
    return (
        a.outer_face == b.outer_face
        and a.inner_face == b.inner_face
        and a.edges == b.edges
        and {v: a.control_name(v) for v in a.nodes} == {v: b.control_name(v) for v in b.nodes}
        and {v: a.parent(v) for v in a.nodes} == {v: b.parent(v) for v in b.nodes}
        and {v: a.ports(v) for v in a.nodes} == {v: b.ports(v) for v in b.nodes}
        and [a.site_parent(j) for j in range(a.sites)] == [b.site_parent(j) for j in range(b.sites)]
        and dict(a.inner) == dict(b.inner)
    )
