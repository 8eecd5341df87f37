"""Locality of control: ``local_q(R, R')`` (thesis §2.3, Examples 2.9 and 2.10, D4).

The thesis asks that a rule change only what the query q observes around the host:
``R = S ∘ R̂`` and ``R' = S ∘ R̂'`` with ``R̂ = [[q]]^B_h``.  Read literally this forbids
even Example 2.9's "move its own host" (the host's new parent is outside ``[[HOST]]``),
so, as the examples intend, a reaction is *local to q* when every node it changes is a
node of ``[[q]]^B_h``.  A reaction changes:

* a node of R that it deletes, moves (its parent in R' is not its parent in R), relinks
  (a port joins other points) or gives another control;
* the place where it creates a node;
* the place of a parameter it discards or moves.

A node gaining or losing children is not changed by that alone (moving the host into
``loc`` changes the host, not ``loc``).  D4: a bigActor's locality is a list of queries
(local if local to one of them); by default a rule is local when the host is one of
its nodes (Remark 3.4).

    >>> from semantics.bigraphs.bgm import read_model
    >>> from semantics.bigraphs.matching import occurrences
    >>> m = read_model(open("paper_examples/fig2_3_city.bgm").read())
    >>> rule = m.instantiate("MOVE_HOST_TO(street1)", host="sp")
    >>> occurrence = next(occurrences(m.agent, rule.redex, rule.literal))
    >>> sorted(changed_places(rule, occurrence))
    ['sp']
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from semantics.bigraphs.bigraph import Bigraph, Parent, Port, Region
from semantics.bigraphs.matching import Occurrence
from semantics.bigraphs.queries import Query, QueryUndefined, observed_regions
from semantics.bigraphs.rules import Rule


def changed_places(rule: Rule, occurrence: Occurrence) -> frozenset[Parent]:
    """The places of the agent (nodes, or regions) that the reaction changes."""
    R, R1 = rule.redex, rule.reactum
    f = occurrence.nodes
    same = {v: v1 for v1, v in rule.correspondence.items()}  # node of R → node of R'

    def before(p: Parent) -> Parent:
        return occurrence.places[p.index] if isinstance(p, Region) else f[p]

    def after(p: Parent) -> Parent | None:
        if isinstance(p, Region):
            return occurrence.places[p.index]
        return f[rule.correspondence[p]] if p in rule.correspondence else None

    def partners(b: Bigraph, link: str, where) -> frozenset:
        if link in b.outer:
            return frozenset({("name", link)})
        return frozenset((where(p.node), p.index) for p in b.points(link) if isinstance(p, Port))

    changed: set[Parent] = set()
    for v in R.nodes:
        v1 = same.get(v)
        if v1 is None or R1.control_name(v1) != R.control_name(v) or after(R1.parent(v1)) != before(R.parent(v)):
            changed.add(f[v])
            continue
        for i in range(len(R.ports(v))):
            was = partners(R, R.link(v, i), lambda u: f[u])
            now = partners(
                R1, R1.link(v1, i), lambda u: f[rule.correspondence[u]] if u in rule.correspondence else ("new", u)
            )
            if was != now:
                changed.add(f[v])
                break
    for v1 in R1.nodes:
        if v1 not in rule.correspondence:
            place = after(R1.parent(v1))
            if place is not None:
                changed.add(place)
    kept = {j: k for k, j in enumerate(rule.eta)}
    for j in range(R.sites):
        old = before(R.site_parent(j))
        new = after(R1.site_parent(kept[j])) if j in kept else None
        if j not in kept or new != old:
            changed.add(old)
            if new is not None:
                changed.add(new)
    return frozenset(changed)


@dataclass(frozen=True)
class LocalityVerdict:
    """Whether a reaction is local for a host, and why, in words."""

    holds: bool
    reason: str


@dataclass(frozen=True)
class Locality:
    """A locality policy (D4): local to one of ``queries``, or, with none, the default
    of Remark 3.4 (the host is a node of the redex).  ``everywhere`` lifts the
    constraint, for a bigActor that models the environment (§4.5: "the environment as a
    bigActor named env that can arbitrarily request control actions")."""

    queries: Sequence[Query] = ()
    everywhere: bool = False

    def check(
        self, rule: Rule, occurrence: Occurrence, agent: Bigraph, host: str, changed: frozenset[Parent] | None = None
    ) -> LocalityVerdict:
        """Whether the reaction is local to the host; ``changed``: its changed places,
        if the caller has them already."""
        if self.everywhere:
            return LocalityVerdict(True, f"{host}'s bigActor may control everywhere (locality everywhere)")
        if not self.queries:
            if host in occurrence.image:
                return LocalityVerdict(True, f"{host} is a node of the redex of {rule.label}")
            return LocalityVerdict(
                False, f"{rule.label} is not local to {host}: {host} is not a node of its redex (Remark 3.4)"
            )
        if changed is None:
            changed = changed_places(rule, occurrence)
        shown = ", ".join(sorted(_show(p) for p in changed)) or "nothing"
        reasons = []
        for query in self.queries:
            try:
                observed = {v for _, nodes in observed_regions(query, agent, host) for v in nodes}
            except QueryUndefined as e:
                reasons.append(str(e))
                continue
            outside = sorted(_show(p) for p in changed if p not in observed)
            if not outside:
                return LocalityVerdict(True, f"{rule.label} changes {shown}, all observed by {query} at {host}")
            reasons.append(f"{query} at {host} does not observe {', '.join(outside)}")
        return LocalityVerdict(False, f"{rule.label} changes {shown}, but " + "; ".join(reasons))


def _show(place: Parent) -> str:
    return f"region {place.index}" if isinstance(place, Region) else place
