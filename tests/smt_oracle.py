"""A third matcher, used only as an oracle: the conditions of an occurrence (Def 2.7,
``B = C ∘ (R ⊗ id_Z) ∘ d``) stated declaratively, as constraints over finite domains,
and every solution z3 finds enumerated — no search of ours, no composition.

Unknowns: the image f(v) of each redex node, the place chosen(i) of B each redex region
sits in, the owner of each other node of B (the context, or a site of R whose parameter
holds it), and the link of B each outer name and each edge of R becomes.  Conditions:

* f is injective, keeps controls, and keeps a named redex node's name;
* places: a redex node's parent is the image of its parent, or the place its region
  sits in; a node below an image node belongs to a site of that node; a node in a
  chosen place belongs to the context or to a site of that region; a node below a
  parameter node belongs to the same site; below a context node, to the context; a
  chosen place is a context place whose chain of ancestors is active;
* links: a port of an image node is on the link its redex port's link becomes; an edge
  of R becomes an edge of B whose every point is an image of a point of that edge; a
  literal outer name stays itself, an outer name of R with no point matches nothing.
  (Two edges of R cannot become one edge of B: its points would be images of both.)
"""

from __future__ import annotations

from semantics.bigraphs.bigraph import Bigraph, Port, Region, is_anonymous


def smt_occurrences(B: Bigraph, R: Bigraph, literal: frozenset[str]) -> set[tuple]:
    """The keys (as :meth:`Occurrence.key` makes them) of every solution."""
    import z3

    nodes = sorted(B.nodes)
    number = {w: k for k, w in enumerate(nodes)}
    places = [Region(i) for i in range(B.regions)] + nodes
    place = {p: k for k, p in enumerate(places)}
    links = sorted(B.outer) + sorted(B.edges)
    link = {l: k for k, l in enumerate(links)}
    r_nodes = sorted(R.nodes)
    if any(y not in literal and not _points(R, y) for y in R.outer):
        return set()

    f = {v: z3.Int(f"f_{v}") for v in r_nodes}
    chosen = [z3.Int(f"chosen_{i}") for i in range(R.regions)]
    own = {u: z3.Int(f"own_{u}") for u in nodes}  # -1: the context; j: site j
    name = {y: z3.Int(f"name_{y}") for y in sorted(R.outer)}
    edge = {e: z3.Int(f"edge_{e}") for e in sorted(R.edges)}
    s = z3.Solver()

    def is_image(u: str):
        return z3.Or([f[v] == number[u] for v in r_nodes]) if r_nodes else z3.BoolVal(False)

    if r_nodes:
        s.add(z3.Distinct(*f.values()) if len(r_nodes) > 1 else z3.BoolVal(True))
    for v in r_nodes:
        allowed = [w for w in nodes if B.control_name(w) == R.control_name(v) and (is_anonymous(v) or v == w)]
        s.add(z3.Or([f[v] == number[w] for w in allowed]) if allowed else z3.BoolVal(False))
        for w in allowed:  # the parent of f(v), and the links of its ports
            up, at = R.parent(v), B.parent(w)
            if isinstance(up, Region):
                keeps = chosen[up.index] == place[at]
            else:
                keeps = f[up] == number[at] if isinstance(at, str) else z3.BoolVal(False)
            joins = [
                (edge[lr] if lr in R.edges else name[lr]) == link[lb]
                for lr, lb in zip(R.ports(v), B.ports(w), strict=True)
            ]
            s.add(z3.Implies(f[v] == number[w], z3.And(keeps, *joins)))
    sites_of = {
        p: [j for j in range(R.sites) if R.site_parent(j) == p] for p in [*r_nodes, *map(Region, range(R.regions))]
    }
    for u in nodes:
        s.add(own[u] >= -1, own[u] < R.sites)
        s.add(z3.Implies(is_image(u), own[u] == -1))
        q = B.parent(u)
        options = []
        if isinstance(q, str):  # below an image node: one of its sites
            for v in r_nodes:
                options.append(
                    z3.And(f[v] == number[q], z3.Or([own[u] == j for j in sites_of[v]] or [z3.BoolVal(False)]))
                )
            outside = z3.Not(is_image(q))
            options.append(z3.And(outside, own[q] >= 0, own[u] == own[q]))  # below a parameter node
            in_context = z3.And(outside, own[q] == -1)
        else:
            in_context = z3.BoolVal(True)
        # in a context place: the context, or a site of a region sitting there
        regional = [z3.And(chosen[i] == place[q], own[u] == j) for i in range(R.regions) for j in sites_of[Region(i)]]
        options.append(z3.And(in_context, z3.Or(own[u] == -1, *regional)))
        s.add(z3.Implies(z3.Not(is_image(u)), z3.Or(options)))
    for c in chosen:  # a context place, active all the way up
        active = [p for p in places if _active_chain(B, p)]
        s.add(z3.Or([c == place[p] for p in active]) if active else z3.BoolVal(False))
        for p in nodes:
            s.add(z3.Implies(c == place[p], z3.And(z3.Not(is_image(p)), own[p] == -1)))
    for y, var in name.items():
        if y in literal:
            s.add(var == link[y] if y in B.outer else z3.BoolVal(False))
        else:
            s.add(var >= 0, var < len(links))
    edges_b = [link[e] for e in sorted(B.edges)]
    for e, var in edge.items():
        s.add(z3.Or([var == k for k in edges_b]) if edges_b else z3.BoolVal(False))
        for eb in sorted(B.edges):  # every point of the edge of B is an image of one of e's
            points = [p for p in B.points(eb) if isinstance(p, Port)]
            images = [
                z3.Or(
                    [f[pr.node] == number[pb.node] for pr in _points(R, e) if pr.index == pb.index]
                    or [z3.BoolVal(False)]
                )
                for pb in points
            ]
            s.add(z3.Implies(var == link[eb], z3.And(images)))

    found: set[tuple] = set()
    unknowns = [*f.values(), *chosen, *own.values(), *name.values(), *edge.values()]
    while s.check() == z3.sat:
        m = s.model()
        value = {str(x): m.eval(x, model_completion=True).as_long() for x in unknowns}
        image = {v: nodes[value[f"f_{v}"]] for v in r_nodes}
        owner = {u: value[f"own_{u}"] for u in nodes}
        params = tuple(
            frozenset(u for u in nodes if owner[u] == j and owner.get(B.parent(u), -1) != j) for j in range(R.sites)
        )
        found.add(
            (
                tuple(sorted(image.items())),
                tuple(places[value[f"chosen_{i}"]] for i in range(R.regions)),
                tuple(tuple(sorted(map(repr, p))) for p in params),
                tuple(sorted((y, links[value[f"name_{y}"]]) for y in name)),
                tuple(sorted((e, links[value[f"edge_{e}"]]) for e in edge)),
            )
        )
        s.add(z3.Or([x != m.eval(x, model_completion=True) for x in unknowns]))
    return found


def _points(R: Bigraph, l: str) -> list[Port]:
    return [p for p in R.points(l) if isinstance(p, Port)]


def _active_chain(B: Bigraph, p) -> bool:
    chain = [p, *B.ancestors(p)] if isinstance(p, str) else [p]
    return all(B.control(q).active for q in chain if isinstance(q, str))
