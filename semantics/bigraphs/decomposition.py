"""Decompositions ``B = C ∘ (R ⊗ id_Z) ∘ d`` and reaction ``B' = C ∘ (R' ⊗ id_Z) ∘ d``.

An :class:`~semantics.bigraphs.matching.Occurrence` says where R sits in B; this module builds the
three bigraphs of the decomposition from it — the context C, the redex R (with the
agent's node identities), the parameter d — so that composing them gives B back, and
performs a reaction by composing the reactum instead (thesis §2.1, Def 2.6).

    >>> from semantics.bigraphs.terms import parse_term
    >>> from semantics.bigraphs.signature import Signature
    >>> from semantics.bigraphs.matching import occurrences
    >>> K = Signature.of(a=0, b=0, c=0)
    >>> B, R = parse_term("c.(a.b)", K), parse_term("a.$0", K)
    >>> parts = decompose(B, R, next(occurrences(B, R)))
    >>> print(parts.context, "|", parts.parameter)
    c.$0 | b
    >>> parts.recompose() == B
    True
"""

from __future__ import annotations

import weakref
from collections.abc import Callable
from collections.abc import Set as AbstractSet
from dataclasses import dataclass
from functools import cached_property, partial

from semantics.bigraphs.algebra import compose, fresh_names, identity, rename, tensor, with_outer_names
from semantics.bigraphs.bigraph import Bigraph, Parent, Place, Region, is_anonymous
from semantics.bigraphs.canonical import Change, subtree
from semantics.bigraphs.locality import changed_places
from semantics.bigraphs.matching import Occurrence
from semantics.bigraphs.rules import Rule
from semantics.errors import RuleError
from semantics.frozen import fast_init


@fast_init
@dataclass(frozen=True)
class Reaction:
    """One instance of a reaction rule: the concrete rule ``R → R'`` and an occurrence of
    R in the agent (``B = C ∘ R ∘ d``), from which ``B' = C ∘ R' ∘ d`` (Def 2.5)."""

    rule: Rule
    occurrence: Occurrence

    @cached_property
    def changed(self) -> frozenset[Parent]:
        """The places of the agent the reaction changes (§2.3), computed once for both
        locality and the step's footprint."""
        return changed_places(self.rule, self.occurrence)


@dataclass(frozen=True)
class Decomposition:
    """``B = context ∘ (redex ⊗ id_Z) ∘ parameter``."""

    context: Bigraph
    redex: Bigraph
    parameter: Bigraph
    through: dict[str, str]
    """Each link of B that a parameter reaches → its name in Z."""

    @property
    def names(self) -> frozenset[str]:
        """Z: the names through which the parameter's links reach the context."""
        return frozenset(self.through.values())

    def recompose(self) -> Bigraph:
        return self.compose_with(self.redex, self.parameter)

    def compose_with(self, middle: Bigraph, parameter: Bigraph) -> Bigraph:
        """``context ∘ (middle ⊗ id_Z) ∘ parameter``."""
        carried = tensor(middle, identity(middle.signature, 0, self.names))
        return compose(self.context, compose(carried, with_outer_names(parameter, self.names)))


def decompose(agent: Bigraph, redex: Bigraph, occurrence: Occurrence) -> Decomposition:
    """The decomposition of ``agent`` that ``occurrence`` of ``redex`` describes."""
    B = agent
    image = occurrence.image
    inside = _parameter_nodes(B, occurrence.parameters)
    through = _z_names(B, inside, reserved=redex.outer)
    parameter = _parameter(B, list(occurrence.parameters), through)
    context_nodes = [v for v in B.nodes if v not in image and v not in inside]
    edge_images = set(occurrence.edges.values())
    inner = {y: occurrence.links[y] for y in redex.outer}
    inner.update({z: link for link, z in through.items()})
    context = Bigraph.trusted(
        B.signature,
        {v: B.control_name(v) for v in context_nodes},
        {v: B.parent(v) for v in context_nodes},
        {v: B.ports(v) for v in context_nodes},
        occurrence.places,
        B.regions,
        B.outer,
        frozenset(e for e in B.edges if e not in edge_images),
        inner,
    )
    renamed = rename(redex, dict(occurrence.nodes), dict(occurrence.edges))
    return Decomposition(context, renamed, parameter, through)


def react(agent: Bigraph, rule: Rule, occurrence: Occurrence) -> Bigraph:
    """``B' = C ∘ (R' ⊗ id_Z) ∘ d'`` where ``B = C ∘ (R ⊗ id_Z) ∘ d`` is the occurrence
    and ``d'`` gives site k of R' the parameter of site ``η(k)`` of R.

    Nodes of R' that correspond to nodes of R keep the identity of the agent's node;
    created nodes get the identity written in the rule, or a fresh anonymous one.
    Raises :class:`RuleError` if a created identity already exists.

    The result is built in one pass — the context's nodes as they are, the reactum's
    in the redex's places, each kept parameter under the reactum's site — which is the
    composition (:func:`react_by_composition` computes it so, and the tests check that
    both agree)."""
    B, R1 = agent, rule.reactum
    image = occurrence.image
    if occurrence.parameters:
        inside = _parameter_nodes(B, occurrence.parameters)
        kept = _parameter_nodes(B, tuple(occurrence.parameters[j] for j in rule.eta))
        dropped = image | (inside - kept)  # the redex's nodes and the dropped parameters'
    else:  # R has no site: nothing but the redex is taken
        dropped = image
    identities = _identities(agent, rule, occurrence, dropped)
    made = set(identities.values())
    gone = dropped - made
    # the context's nodes and the kept parameters' are B's: B's tables copied whole, and
    # only what is gone taken out (a node of R' that is R's is written over in place, so
    # that the tables stay without holes, and the next copy is one block copied)
    controls, parent, ports = dict(B._control), dict(B._parent), dict(B._ports)
    for v in gone:
        del controls[v], parent[v], ports[v]

    def place(p: Parent) -> Parent:
        return occurrence.places[p.index] if isinstance(p, Region) else identities[p]

    for k, j in enumerate(rule.eta):
        for root in occurrence.parameters[j]:
            parent[root] = place(R1.site_parent(k))
    edges = (
        {e: name for e, name in zip(sorted(R1.edges), fresh_names("r", B.edges | B.outer), strict=False)}
        if R1.edges
        else {}
    )
    links = occurrence.links
    for v1 in R1.nodes:
        w = identities[v1]
        controls[w] = R1.control_name(v1)
        parent[w] = place(R1.parent(v1))
        ports[w] = tuple([edges[l] if l in edges else links[l] for l in R1.ports(v1)])
    if edges or occurrence.edges:
        closed = (B.edges - set(occurrence.edges.values())) | frozenset(edges.values())
    else:
        closed = B.edges
    result = Bigraph.trusted(
        B.signature,
        controls,
        parent,
        ports,
        (),
        B.regions,
        B.outer,
        closed,
        {},
    )
    # the rest is B's: what changed, for the result's key to be made from B's
    made.update(root for j in rule.eta for root in occurrence.parameters[j])
    result._cache("_made_from", (weakref.ref(B), made, gone))
    return result


def key_change(agent: Bigraph, rule: Rule, occurrence: Occurrence) -> Change | None:
    """What :func:`react` at ``occurrence`` changes in the agent's exact key
    (canonical.Change), made from the agent's entries and the reactum without building
    B' = C ∘ (R' ⊗ id_Z) ∘ d' (Def 2.5): the entries of the redex's top nodes' images,
    and of what its top sites hold, taken out of the regions they sit in, and the
    reactum's regions' put in — each node of R' with the identity react gives it (a
    created one is anonymous), its ports' links the occurrence's, and under each site k
    the entries of parameter η(k)'s roots.  None where this does not apply: the redex
    sits in a node, a closed edge, an identity R' writes (the agent may have it
    already: react refuses), a parameter given to two sites.  tests/test_exact_key.py
    checks that B's key with this change is the key B''s own tables give."""
    at = [p.index for p in occurrence.places if isinstance(p, Region)]  # region i of R → the region of B
    plan = _key_plan(rule)
    if plan is None or agent.edges or len(at) != len(occurrence.places):
        return None
    subtrees = agent._subtrees
    entry = subtrees.__getitem__ if subtrees is not None else partial(subtree, agent)
    nodes, parameters = occurrence.nodes, occurrence.parameters
    change: dict[int, tuple[list[tuple], list[tuple]]] = {}
    for v, i in plan.tops:
        change.setdefault(at[i], ([], []))[0].append(entry(nodes[v]))
    for j, i in plan.top_sites:  # what such a site holds is in the region too, until R' places it
        change.setdefault(at[i], ([], []))[0].extend([entry(root) for root in parameters[j]])
    for i, items in enumerate(plan.regions):
        _entries(items, occurrence, entry, change.setdefault(at[i], ([], []))[1])
    return tuple((i, out, into) for i, (out, into) in sorted(change.items()))


def _entries(items: list[_Item], occurrence: Occurrence, entry: Callable[[str], tuple], found: list[tuple]) -> None:
    """The entries of a place of R' (its children, ``items``) put in ``found``, for
    key_change.  (A function of its own, not a closure calling itself: that would be a
    cycle, kept until the collector runs, holding the agent.)"""
    links = occurrence.links
    for node, control, ports, inside in items:
        if control is None:  # a site: its parameter, as it is
            found.extend([entry(root) for root in occurrence.parameters[inside]])  # type: ignore[index]
            continue
        w = occurrence.nodes[node] if node is not None else ""  # (created: anonymous)
        children: list[tuple] = []
        if inside:
            _entries(inside, occurrence, entry, children)  # type: ignore[arg-type]
            children.sort()
        found.append(("" if is_anonymous(w) else w, control, tuple([links[y] for y in ports]), tuple(children)))


_Item = tuple[str | None, str | None, tuple[str, ...], "list[_Item] | int"]
"""A reactum's child, as key_change writes it: (the redex node it is, control, ports'
links, its children) for a node, (None, None, (), the parameter η(k)) for site k."""


class _KeyPlan:
    """A rule as key_change reads it: the redex's top nodes and sites with their
    regions, and the reactum's regions' children (``_Item``), made once."""

    def __init__(self, rule: Rule) -> None:
        redex = rule.redex
        self.tops = [(v, p.index) for v in redex.nodes if isinstance(p := redex.parent(v), Region)]
        self.top_sites = [(j, p.index) for j in range(redex.sites) if isinstance(p := redex.site_parent(j), Region)]
        self.regions = [self._items(rule, Region(i)) for i in range(rule.reactum.regions)]

    def _items(self, rule: Rule, place: Parent) -> list[_Item]:
        reactum = rule.reactum
        found: list[_Item] = []
        for c in reactum.children(place):
            if isinstance(c, str):
                found.append(
                    (rule.correspondence.get(c), reactum.control_name(c), reactum.ports(c), self._items(rule, c))
                )
            else:
                found.append((None, None, (), rule.eta[c.index]))
        return found


_KEY_PLANS: dict[int, tuple[Rule, _KeyPlan | None]] = {}
"""Each rule's plan, by its id, with the rule (held, so that the id is not reused)."""


def _key_plan(rule: Rule) -> _KeyPlan | None:
    """The rule's plan, None where key_change does not apply to it (a closed edge of
    R', an identity it writes, a parameter given to two sites)."""
    found = _KEY_PLANS.get(id(rule))
    if found is None or found[0] is not rule:
        if len(_KEY_PLANS) > 10_000:
            _KEY_PLANS.clear()
        applies = not rule.reactum.edges and not rule.created and len(set(rule.eta)) == len(rule.eta)
        found = _KEY_PLANS[id(rule)] = (rule, _KeyPlan(rule) if applies else None)
    return found[1]


def react_by_composition(agent: Bigraph, rule: Rule, occurrence: Occurrence) -> Bigraph:
    """The same reaction, literally as a composition: ``C ∘ (R' ⊗ id_Z) ∘ d'``.  The
    tests' oracle for :func:`react`, which builds B' directly (tests/test_reaction.py)."""
    parts = decompose(agent, rule.redex, occurrence)
    identities = _identities(agent, rule, occurrence, set(occurrence.image))  # the context and d stay
    parameter = _parameter(agent, [occurrence.parameters[j] for j in rule.eta], parts.through)
    return parts.compose_with(rename(rule.reactum, identities, {}), parameter)


def _identities(agent: Bigraph, rule: Rule, occurrence: Occurrence, taken_out: AbstractSet[str]) -> dict[str, str]:
    """The node of B' each node of R' is: the agent's node it corresponds to, the id the
    rule writes (none of the agent's nodes but those ``taken_out``), or a fresh anonymous id."""
    clash = sorted(v for v in rule.created if v in agent and v not in taken_out)
    if clash:
        raise RuleError(
            f"{rule.label} creates the node{'s' if len(clash) > 1 else ''} {', '.join(clash)}, "
            "which the bigraph already has"
        )
    identities = {}
    fresh = None  # looked for only if R' creates an anonymous node
    for v in rule.reactum.nodes:
        if v in rule.correspondence:
            identities[v] = occurrence.nodes[rule.correspondence[v]]
        elif is_anonymous(v):
            fresh = fresh or agent.fresh_ids()
            identities[v] = next(fresh)
        else:
            identities[v] = v
    return identities


def _parameter_nodes(B: Bigraph, parameters: tuple[frozenset[Place], ...]) -> set[str]:
    """Every node inside some parameter."""
    found: set[str] = set()
    for roots in parameters:
        for root in roots:
            if isinstance(root, str):
                found.add(root)
                found.update(p for p in B.descendants(root) if isinstance(p, str))
    return found


def _z_names(B: Bigraph, inside: set[str], reserved: frozenset[str]) -> dict[str, str]:
    """A name in Z for each link of B that a parameter node's port reaches.

    An outer name keeps its name, primed (``wifi'``) if the redex uses it too; edges
    get fresh names ``z0, z1, …``."""
    links = sorted({l for v in inside for l in B.ports(v)})
    taken = set(reserved) | set(B.outer)
    fresh = fresh_names("z", taken)
    chosen: dict[str, str] = {}
    for link in links:
        if link in B.outer:
            name = link
            while name in reserved or (name != link and name in taken):
                name += "'"
            taken.add(name)
            chosen[link] = name
        else:
            chosen[link] = next(fresh)
    return chosen


def _parameter(B: Bigraph, parameters: list[frozenset[str]], z_names: dict[str, str]) -> Bigraph:
    """The ground bigraph whose region j holds ``parameters[j]``, linked through Z."""
    controls: dict[str, str] = {}
    parent: dict[str, Parent] = {}
    ports: dict[str, tuple[str, ...]] = {}
    for j, roots in enumerate(parameters):
        for root in roots:
            parent[root] = Region(j)
            for p in [root, *B.descendants(root)]:
                assert isinstance(p, str), "B is ground: below a node there are only nodes"
                controls[p] = B.control_name(p)
                ports[p] = tuple(z_names[l] for l in B.ports(p))
                if p != root:
                    parent[p] = B.parent(p)
    used = frozenset(l for ls in ports.values() for l in ls)
    return Bigraph.trusted(B.signature, controls, parent, ports, (), len(parameters), used, frozenset(), {})
