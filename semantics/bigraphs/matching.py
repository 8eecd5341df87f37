"""Matching: every occurrence of a redex R in an agent B (thesis §2.1, *Dynamics*).

An occurrence is a decomposition ``B = C ∘ (R ⊗ id_Z) ∘ d`` (Milner's form: the identity
on Z carries the links of the parameters d through R).  It is found by a backtracking
embedding that follows the definition:

1. every node of R goes to a distinct node of B with the same control (and the same
   identity, if the redex node has one — D1);
2. a node's R-parent goes to its B-parent; the nodes of one region of R sit in one place
   of B (that region's place in the context C);
3. a node of R with no site below it has exactly the children R gives it; the other
   children of a node go, all of them, into its sites; at a region, the children of the
   place that R does not name stay in C or go into the region's sites — each way of
   dealing them out is a distinct occurrence (every decomposition is a distinct reaction);
4. each port of R is linked as in B: a name of the model (D2: declared, or a link of the
   current bigraph) to that very outer name of B, any other name — a variable — to one
   link of B, the same for all its ports; a closed edge of R to a closed edge of B with
   no point outside the redex;
5. the places of R's regions are in C, and every node around them is active (BigMC's
   ``%passive``: no reaction inside a passive node).

    >>> from semantics.bigraphs.terms import parse_term
    >>> from semantics.bigraphs.signature import Signature
    >>> K = Signature.of(a=0, b=0)
    >>> B = parse_term("a.b | a", K)
    >>> len(list(occurrences(B, parse_term("a.$0", K))))
    2
"""

from __future__ import annotations

import itertools
import operator
from collections.abc import Callable, Iterable, Iterator, Mapping
from collections.abc import Set as AbstractSet
from dataclasses import dataclass
from typing import NamedTuple

from semantics import budget
from semantics.bigraphs.bigraph import Bigraph, Parent, Region, Site, is_anonymous
from semantics.frozen import fast_init


@fast_init
@dataclass(frozen=True)
class Occurrence:
    """Where R sits in B: ``B = C ∘ (R ⊗ id_Z) ∘ d``."""

    nodes: Mapping[str, str]
    """Each node of R → the node of B it is."""
    places: tuple[Parent, ...]
    """Region i of R → the place of B (node or region) it sits in, i.e. C's site i."""
    parameters: tuple[frozenset[str], ...]
    """Site j of R → the children of B that its parameter d_j holds (nodes: B is ground)."""
    links: Mapping[str, str]
    """Each outer name of R → the link of B it is joined to."""
    edges: Mapping[str, str]
    """Each closed edge of R → the closed edge of B it is."""

    def key(self) -> tuple:
        """A hashable summary: equal keys, equal occurrences."""
        return (
            tuple(sorted(self.nodes.items())),
            self.places,
            tuple(tuple(sorted(map(repr, p))) for p in self.parameters),
            tuple(sorted(self.links.items())),
            tuple(sorted(self.edges.items())),
        )

    @property
    def image(self) -> frozenset[str]:
        """The nodes of B that the redex's nodes are."""
        return frozenset(self.nodes.values())


def occurrences(agent: Bigraph, redex: Bigraph, literal: Iterable[str] = ()) -> Iterator[Occurrence]:
    """Every occurrence of ``redex`` in ``agent``, in a deterministic order.

    ``literal``: the outer names of the redex that match only the outer name of the
    agent with the same name (D2); the others are variables.  The agent must be ground
    and the redex must have no inner names (a rule's redex never has)."""
    _check(agent, redex)
    return _Matcher(agent, redex, frozenset(literal)).run()


def _check(agent: Bigraph, redex: Bigraph) -> None:
    if not agent.is_ground():
        raise ValueError("matching needs a ground agent (no sites, no inner names)")
    if redex.inner:
        raise ValueError("a redex has no inner names")


class _Step(NamedTuple):
    """One node of R, as the embedding meets it: what 1–4 ask of its image."""

    node: str
    control: str
    parent: Parent
    root: int
    """The region it is a root of, or -1 (its parent is a node)."""
    ports: tuple[str, ...]
    named: bool
    """It has an identity (D1): only B's node of that identity can be it."""
    exact: int | None
    """3: with no site below it, the number of children it has, and B's node must have."""


class _Plan:
    """What matching asks of R alone, found once per redex: its nodes in the order they
    are embedded (each after its parent), and the sites below each node and region.

    ``first``: one of R's top nodes (a node whose parent is a region) embedded first,
    then what is below it, then the rest — matching anchored at that node
    (:func:`occurrences_after`).  ``order`` stays R's own order, in which occurrences
    come (by their images, lexicographically: every pool of candidates is sorted)."""

    __slots__ = (
        "redex",
        "order",
        "tops",
        "top_steps",
        "anchored",
        "steps",
        "node_sites",
        "region_sites",
        "top_images",
        "in_order",
        "_anchored",
        "idle",
    )

    def __init__(self, redex: Bigraph, first: str | None = None) -> None:
        self.redex = redex  # held: the id keying the plan is not reused while it lives
        self.order = order = [
            v for i in range(redex.regions) for v in redex.descendants(Region(i)) if isinstance(v, str)
        ]
        self.node_sites = {u: [c.index for c in redex.children(u) if isinstance(c, Site)] for u in order}
        self.region_sites = [
            [c.index for c in redex.children(Region(i)) if isinstance(c, Site)] for i in range(redex.regions)
        ]
        if first is not None:  # (parents still come before their children)
            below = [first, *(v for v in redex.descendants(first) if isinstance(v, str))]
            order = below + [v for v in order if v not in below]
        self.steps = [
            _Step(
                v,
                redex.control_name(v),
                parent := redex.parent(v),
                parent.index if isinstance(parent, Region) else -1,
                redex.ports(v),
                not is_anonymous(v),
                None if self.node_sites[v] else len(redex.node_children(v)),
            )
            for v in order
        ]
        self.top_steps = [s for s in self.steps if s.root >= 0]
        self.tops = [s.node for s in self.top_steps]
        # an occurrence's nodes → its top nodes' images, and its place in occurrence order
        # (itemgetter: the loops over occurrences in occurrences_after are not interpreted)
        self.top_images: Callable[[Mapping[str, str]], tuple[str, ...]] = (
            operator.itemgetter(*self.tops)
            if len(self.tops) > 1
            else lambda nodes: tuple(map(nodes.__getitem__, self.tops))
        )
        self.in_order = operator.itemgetter(*self.order) if self.order else lambda nodes: ()
        self._anchored: dict[int, list[_Step]] = {}
        self.idle = frozenset(y for y in redex.outer if not redex.points(y))  # R's names with no point
        # occurrences_after applies: every region has a node, and no site (a node's place
        # would not decide its region's, nor what the region's sites hold)
        self.anchored = not any(self.region_sites) and len({s.root for s in self.top_steps}) == redex.regions

    def anchored_at(self, j: int) -> list[_Step]:
        """The steps of the plan that embeds top node j first (held: found once)."""
        steps = self._anchored.get(j)
        if steps is None:
            steps = self._anchored[j] = _plan(self.redex, self.tops[j]).steps
        return steps


_PLANS: dict[tuple[int, str | None], _Plan] = {}


def _plan(redex: Bigraph, first: str | None = None) -> _Plan:
    found = _PLANS.get((id(redex), first))
    if found is None or found.redex is not redex:
        if len(_PLANS) > 10_000:
            _PLANS.clear()
        found = _PLANS[(id(redex), first)] = _Plan(redex, first)
    return found


class Changes:
    """What a reaction changed in making ``after`` from B, as matching in ``after``
    needs it: an occurrence whose top nodes' images are none of them ``touched`` is an
    occurrence in both bigraphs, or in neither.

    Touched: the nodes the reaction made or moved (a reactum's node, a kept parameter's
    root) and the places the redex sat in — what a node made sits in is one or the
    other, and so is what a node taken out sat in — every node above those places (what
    holds a touched node changed below) and every node inside a touched one (its
    context changed); and the nodes taken out (B's: the redex's image, what is made of
    it is made).  Without closed edges only (the result has none): an edge's points
    elsewhere would decide whether a redex's edge may be it."""

    __slots__ = ("touched", "_control", "_of_control")

    def __init__(self, after: Bigraph, occurrence: Occurrence, made: AbstractSet[str], gone: AbstractSet[str]) -> None:
        parent, children = after._parent, after._node_children
        held = [p for p in occurrence.places if isinstance(p, str)]
        near = {*made, *held}
        touched = set(near)
        # (above the places nothing moved: their ancestors are the same in B and after)
        for place in held:
            above = parent[place]
            while isinstance(above, str) and above not in touched:
                touched.add(above)
                above = parent[above]
        stack = [c for v in near for c in children.get(v, ())]
        while stack:  # (a node below a touched one has, up to it, the same ancestors in both)
            v = stack.pop()
            if v not in touched:
                touched.add(v)
                stack.extend(children.get(v, ()))
        touched.update(gone)  # B's only: a node taken out is every occurrence's it was in
        self.touched = touched
        self._control = after._control
        self._of_control: dict[str, list[str]] | None = None

    def of_control(self, control: str) -> list[str]:
        """The touched nodes of the bigraph these changes made, of a control, sorted:
        asked of every rule's redex in turn, grouped once."""
        grouped = self._of_control
        if grouped is None:
            grouped = self._of_control = {}
            of = self._control
            for w in sorted(self.touched):
                if w in of:  # (not one taken out)
                    grouped.setdefault(of[w], []).append(w)
        return grouped.get(control, [])

    @staticmethod
    def of(after: Bigraph, occurrence: Occurrence, made: AbstractSet[str], gone: AbstractSet[str]) -> Changes | None:
        return None if after.edges else Changes(after, occurrence, made, gone)


def occurrences_after(
    agent: Bigraph, redex: Bigraph, literal: Iterable[str], before: list[Occurrence], changes: Changes
) -> list[Occurrence]:
    """``list(occurrences(agent, redex, literal))``, where ``agent`` is the result of a
    reaction in a bigraph B whose occurrences are ``before`` and ``changes`` says what
    it changed: B's occurrences that touch nothing changed, and those of ``agent`` found
    anchored at what changed — a top node's image touched, for each of R's top nodes
    in turn (the ones before it untouched: each occurrence is found once) — in
    occurrence order.  tests/test_matching_after.py checks the two agree."""
    plan = _plan(redex)
    if not plan.anchored:  # a region's place, not a node, decides what its sites hold (or where it sits)
        return list(occurrences(agent, redex, literal))
    _check(agent, redex)
    touched, tops, top_images = changes.touched, plan.tops, plan.top_images
    kept = [o for o in before if touched.isdisjoint(top_images(o.nodes))]
    fresh: list[Occurrence] = []
    children = agent._node_children
    for j, step in enumerate(plan.top_steps):
        exact = step.exact
        first = changes.of_control(step.control)
        if step.named:
            first = [w for w in first if w == step.node]
        if exact is not None:
            first = [w for w in first if len(children.get(w, ())) == exact]
        if first:
            fresh.extend(_Matcher(agent, redex, frozenset(literal), (first, tops[:j], touched), plan).run())
    if not fresh:
        return kept
    in_order = plan.in_order
    return sorted(kept + fresh, key=lambda o: in_order(o.nodes))


class _Matcher:
    def __init__(
        self,
        agent: Bigraph,
        redex: Bigraph,
        literal: frozenset[str],
        anchor: tuple[list[str], list[str], AbstractSet[str]] | None = None,
        plan: _Plan | None = None,
    ) -> None:
        """``anchor``: the candidates for the first step (a top node of R, embedded
        first), the top nodes whose images must not be ``touched``, and those nodes
        (occurrences_after).  ``plan``: R's, if the caller has it."""
        self.B = agent
        self.R = redex
        self.literal = literal
        plan = plan or _plan(redex)
        self.steps = plan.steps
        self.first: list[str] | None = None
        self.untouched: list[str] = []
        self.touched: AbstractSet[str] = frozenset()
        if anchor is not None:  # the plan that embeds the anchored top node first
            self.first, self.untouched, self.touched = anchor
            self.steps = plan.anchored_at(len(self.untouched))
        self.order = plan.order
        self.idle = plan.idle
        self.node_sites = plan.node_sites
        self.region_sites = plan.region_sites
        self.f: dict[str, str] = {}
        self.used: set[str] = set()
        self.places: list[Parent | None] = [None] * redex.regions
        self.links: dict[str, str] = {}
        self.edges: dict[str, str] = {}
        self.edge_images: set[str] = set()

    def run(self) -> Iterator[Occurrence]:
        for name in self.R.outer & self.literal:
            # D2: a name of the model is joined to that very outer name of B.
            if name not in self.B.outer:
                return
            self.links[name] = name
        if not self.idle <= self.literal:
            return  # an idle variable would be joined to any link at all
        yield from self._assign(0)

    # -- 1, 2, 4: nodes, their places, their links ------------------------------------

    def _candidates(self, step: _Step) -> Iterable[str]:
        B = self.B
        # B's tables read directly: this is the inner loop of every exploration
        b_control, b_parent, b_children = B._control, B._parent, B._node_children
        v, control, parent = step.node, step.control, step.parent
        if self.first is not None and step is self.steps[0]:
            pool: Iterable[str] = self.first  # anchored: the touched nodes it may be
        elif step.named:
            pool = (v,) if v in b_control else ()
        elif step.root < 0:
            pool = b_children.get(self.f[parent], ())  # type: ignore[index]
        elif (place := self.places[step.root]) is not None:
            pool = b_children.get(place, ())
        elif (linked := self._linked(step.ports, control)) is not None:  # a region's first node, linked to one placed
            pool = linked
        else:
            pool = B.nodes_of_control(control)
        exact = step.exact
        # 2: a node's place is its R-parent's image, or its region's place once fixed
        where = self.f[parent] if step.root < 0 else self.places[step.root]  # type: ignore[index]
        used = self.used
        untouched = self.touched if self.untouched and v in self.untouched else None
        for w in pool:
            if w in used or b_control[w] != control:
                continue
            if untouched is not None and w in untouched:
                continue
            if exact is not None and len(b_children.get(w, ())) != exact:
                continue
            if where is not None and b_parent[w] != where:
                continue
            yield w

    def _linked(self, ports: tuple[str, ...], control: str) -> tuple[str, ...] | None:
        """The nodes of B of R's node's ``control`` whose port i is the link that port i
        of R's node (its links ``ports``) is bound to already, for the first such port:
        only they can pass (4).  Sorted, as the other pools, so that occurrences come in
        the same order whichever pool is used."""
        r_edges, edges, links = self.R.edges, self.edges, self.links
        for i, lr in enumerate(ports):
            lb = edges.get(lr) if lr in r_edges else links.get(lr)
            if lb is not None:
                # the nodes of the control looked at, not B's points: a state often needs
                # no points index but for this, and building it costs more than the look
                b_ports = self.B._ports
                return tuple([w for w in self.B.nodes_of_control(control) if b_ports[w][i] == lb])
        return None

    def _assign(self, k: int) -> Iterator[Occurrence]:
        if k == len(self.steps):
            yield from self._complete()
            return
        step = self.steps[k]
        v, root = step.node, step.root
        for w in self._candidates(step):
            budget.check()  # a search can be exponential in the redex: bounds hold inside it
            trail: list[str] = []  # the names and edges of R bound here, to unbind
            fixed_place = root >= 0 and self.places[root] is None
            if fixed_place:
                self.places[root] = self.B._parent[w]
            if self._bind_ports(step.ports, self.B._ports[w], trail):
                self.f[v] = w
                self.used.add(w)
                yield from self._assign(k + 1)
                del self.f[v]
                self.used.discard(w)
            for name in trail:  # (R's names and closed edges are apart)
                if name in self.edges:
                    self.edge_images.discard(self.edges.pop(name))
                else:
                    del self.links[name]
            if fixed_place:
                self.places[root] = None

    def _bind_ports(self, r_links: tuple[str, ...], b_links: tuple[str, ...], trail: list[str]) -> bool:
        """Bind each port's link of R to the same port's of B (4), until one cannot be."""
        r_edges, links = self.R.edges, self.links
        for lr, lb in zip(r_links, b_links, strict=False):  # equal lengths: the nodes have one control
            if lr in r_edges:
                if not self._bind_edge(lr, lb, trail):
                    return False
            elif lr in links:  # a name: the one link of B all its ports have
                if links[lr] != lb:
                    return False
            else:
                links[lr] = lb
                trail.append(lr)
        return True

    def _bind_edge(self, lr: str, lb: str, trail: list[str]) -> bool:
        """A closed edge of R: one closed edge of B, no other edge of R's."""
        if lr in self.edges:
            return self.edges[lr] == lb
        if lb not in self.B.edges or lb in self.edge_images:
            return False
        self.edges[lr] = lb
        self.edge_images.add(lb)
        trail.append(lr)
        return True

    # -- 3, 5: parameters and the context ---------------------------------------------

    def _complete(self) -> Iterator[Occurrence]:
        R, B = self.R, self.B
        image = set(self.f.values())
        for e, b in self.edges.items():
            # A closed edge of R is all of its image: no point of it outside the redex.
            if len(B.points(b)) != len(R.points(e)):
                return
        for place in self.places:
            if isinstance(place, str) and not self._context_place(place, image, set()):
                return  # (a region of B is a place of C, always)
        if not R.sites and None not in self.places:  # no parameter to deal out, no place to choose
            yield self._occurrence(self.places, {})  # (3 holds: candidates have R's children)
            return
        # What holds the redex stays out of every parameter.
        pinned = {a for v in image for a in B.ancestors(v)}
        # Inside a redex node, the children R does not name all go into its sites.
        inner_choices = []
        for u in self.order:
            sites = self.node_sites[u]
            named = {self.f[c] for c in R.node_children(u)}
            extra = [c for c in B.node_children(self.f[u]) if c not in named]  # B is ground: no sites
            if not sites:
                if extra:
                    return
                continue
            if any(c in pinned for c in extra):
                return
            inner_choices.append(_deal(extra, sites, keep_some=False))
        for inner in itertools.product(*inner_choices):
            budget.check()
            parameters: dict[int, list[str]] = {j: [] for j in range(R.sites)}
            for dealt in inner:
                for j, places in dealt.items():
                    parameters[j].extend(places)
            yield from self._regions(0, list(self.places), parameters, image, pinned)

    def _regions(
        self,
        i: int,
        places: list[Parent | None],
        parameters: dict[int, list[str]],
        image: set[str],
        pinned: set[Parent],
    ) -> Iterator[Occurrence]:
        """Place region i and deal out the children of its place: those R names are the
        region's roots; the others stay in C or go into the region's sites — except
        what is taken already, or holds the redex or another region (``pinned``)."""
        R, B = self.R, self.B
        if i == R.regions:
            yield self._occurrence(places, parameters)
            return
        sites = self.region_sites[i]
        taken = {p for ps in parameters.values() for p in ps}
        fixed = places[i]
        if fixed is None:
            candidates: Iterable[Parent] = [Region(r) for r in range(B.regions)] + sorted(B.nodes)
            candidates = [p for p in candidates if self._context_place(p, image, taken)]
        else:
            candidates = [fixed]
        for place in candidates:
            holding = pinned | {place, *B.ancestors(place)}
            free = (
                [c for c in B.node_children(place) if c not in image and c not in taken and c not in holding]
                if sites
                else []
            )
            for dealt in _deal(free, sites, keep_some=True):
                for j, ps in dealt.items():
                    parameters[j].extend(ps)
                chosen = places[i]
                places[i] = place
                yield from self._regions(i + 1, places, parameters, image, holding)
                places[i] = chosen
                for j, ps in dealt.items():
                    del parameters[j][len(parameters[j]) - len(ps) :]

    def _occurrence(self, places: list[Parent | None], parameters: dict[int, list[str]]) -> Occurrence:
        return Occurrence(
            dict(self.f),
            tuple(places),  # type: ignore[arg-type]
            tuple([frozenset(parameters[j]) for j in range(self.R.sites)]) if parameters else (),
            dict(self.links),
            dict(self.edges),
        )

    def _context_place(self, place: Parent, image: set[str], inside: set[str]) -> bool:
        """A place of C (not in the redex, not in a parameter) where reaction may happen."""
        chain = [place, *self.B.ancestors(place)] if isinstance(place, str) else [place]
        for p in chain:
            if isinstance(p, str) and (p in image or p in inside or not self.B.control(p).active):
                return False
        return True


def _deal(items: list[str], sites: list[int], keep_some: bool) -> Iterator[dict[int, list[str]]]:
    """Every way to give each item to one of ``sites`` (or, if ``keep_some``, to none,
    i.e. leave it in the context)."""
    if not sites:
        if items and not keep_some:
            return
        yield {}
        return
    slots: list[int | None] = [*sites, None] if keep_some else list(sites)
    for choice in itertools.product(slots, repeat=len(items)):
        budget.check()
        dealt: dict[int, list[str]] = {j: [] for j in sites}
        for item, j in zip(items, choice, strict=False):
            if j is not None:
                dealt[j].append(item)
        yield dealt
