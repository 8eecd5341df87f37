"""The logical-space computing semantics (thesis §5.5, Eqs 5.2–5.10): the seven rules,
one function each, over configurations ⟨α | S | η⟩ (Def 5.9), S = (L, P, β).

* ⟨fun : a⟩ (5.2) — a host-language step, as in Fig 3.13;
* ⟨req_obs : a, observe(q)⟩ (5.3) — OBS(a, q) joins η;
* ⟨sense : OBS(a, q)⟩ (5.4, 5.5, D12) — q is evaluated on L as P says it is (every
  physically interpreted node takes its parent and links from P); L′ is L with the
  observed nodes' relations replaced by the observation's; READY(a, L_q) joins η;
* ⟨rcv_obs : a, react(x)⟩ (5.6) — a, at react(x) (``ready(x)`` in a spec), takes its
  READY;
* ⟨req_ctr : a, control(R ⇒ R′)⟩ (5.7) — CTR(a, R ⇒ R′) joins η;
* ⟨actuate : CTR(a, R ⇒ R′)⟩ (5.8, D13) — L′ = C ∘ R′ ∘ d and some P′, if R ⊆L L,
  R′ ⊆L L′, P_R ⊆P P and P_R′ ⊆P P′; otherwise the request waits, and the refusal says
  which premise fails.  P′: a node whose logical parent changes to p is placed inside
  β(p), where z3 finds a place (the reading ``actuate = exists``, as written), or at the
  centroid of β(p) (``centroid``, D13's actuator model);
* ⟨env : e⟩ (5.10, D14) — one of the spec's named environment events changes P.

Chapter 5 has no ⟨nil⟩: an agent whose behaviour is done stays, ended, in α.

    >>> from specs.language import load_spec
    >>> system = load_spec("paper_examples/ex5_4_oil_spill.bas")
    >>> (t,) = req_ctr(system, system.initial())
    >>> [(str(u.label), u.target.physical.parent("uav0")) for u in actuate(system, t.target)]
    [('⟨actuate : CTR(uav, MOVE_HOST_TO(searchArea0))⟩', 'searchArea0')]
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import replace

from semantics.bigactors.behaviour import ControlCommand, Observe, Ready
from semantics.bigactors.configuration import Actor, ControlRequest, Message, ObserveRequest, ReadyRequest, Request
from semantics.bigactors.rules import (
    actors_of,
    at_command,
    empty_observation,
    fun,
    observation_value,
    pending_requests,
    reacting,
    requesting,
    waits,
    why_no_occurrence,
    without_request,
)
from semantics.bigactors.values import to_json
from semantics.bigraphs.bigraph import Bigraph, Region, is_anonymous
from semantics.bigraphs.matching import Occurrence
from semantics.bigraphs.queries import QueryUndefined, interpret
from semantics.bigraphs.reactions import reactions
from semantics.errors import BigraphError, RuleError
from semantics.logical_space.configuration import SpatialConfiguration
from semantics.logical_space.physical import PhysicalModel
from semantics.logical_space.placement import NoPlacement, placement
from semantics.logical_space.spatial import Relations, image, logical_relations, physical_relations
from semantics.logical_space.system import SpatialSystem
from semantics.transitions import Footprint, Label, Parts, Refusal, RuleName, Transition

Outcome = Transition | Refusal


# ---- ⟨req_obs⟩ ⟨req_ctr⟩: requests --------------------------------------------------------


def _joined(system: SpatialSystem, requests: tuple[Request, ...], new: Request) -> tuple[Request, ...]:
    """η ∪ {new}: η is a set (Def 5.9), so a request already pending is not added twice
    (under the reading ``eta = multiset`` it is)."""
    if system.readings["eta"] == "multiset":
        return requests + (new,)
    key = new.key()
    return requests if any(r.key() == key for r in requests) else requests + (new,)


def _request(
    system: SpatialSystem, c: SpatialConfiguration, only: str | None, kind: type, rule: RuleName
) -> Iterator[Outcome]:
    """A request joins η; the event names it as the trace format does (``query`` for an
    observation, ``reaction`` for a control, as written)."""
    for found in at_command(c, only, (kind,), rule, "the command's arguments have values"):
        if isinstance(found, Refusal):
            yield found
            continue
        a, step, command, alpha = found
        target = c.replace(actors=alpha, requests=_joined(system, c.requests, Request(a, command, str(step))))
        named = {"query": str(step.query)} if isinstance(step, Observe) else {"reaction": command.call}
        yield Transition(
            Label(rule, a, (str(step),)), target, {"rule": rule, "actor": a, **named}, footprint=requesting(a)
        )


def req_obs(system: SpatialSystem, c: SpatialConfiguration, only: str | None = None) -> Iterator[Outcome]:
    """⟨req_obs : a, observe(q)⟩ (Eq 5.3): OBS(a, q) joins η."""
    yield from _request(system, c, only, Observe, RuleName.REQ_OBS)


def req_ctr(system: SpatialSystem, c: SpatialConfiguration, only: str | None = None) -> Iterator[Outcome]:
    """⟨req_ctr : a, control(R ⇒ R′)⟩ (Eq 5.7): CTR(a, R ⇒ R′) joins η."""
    yield from _request(system, c, only, ControlCommand, RuleName.REQ_CTR)


# ---- ⟨sense⟩ ⟨rcv_obs⟩: observing --------------------------------------------------------


def as_p_says(L: Bigraph, P: PhysicalModel, beta: dict[str, str]) -> dict[str, tuple]:
    """Where P puts each physically interpreted node of L (D12): ``node ↦ (parent,
    ports)`` for the nodes P places or links otherwise than L.  A node takes as parent the
    logical counterpart of its smallest containing region, and its ports leave the links
    whose connection no longer lists it for the one that does (an idle edge if none)."""
    logical_of: dict[str, list[str]] = {}
    for name, place in beta.items():
        logical_of.setdefault(place, []).append(name)
    changes = {}
    for v in L.nodes:
        if is_anonymous(v) or v not in beta or P.location(beta[v]) is None:
            continue
        parent, ports = L.parent(v), list(L.ports(v))
        where = P.parent(beta[v])
        counterparts = logical_of.get(where, []) if where is not None else []
        if where is None:
            parent = _region(L, v)
        elif len(counterparts) == 1 and counterparts[0] in L:
            parent = counterparts[0]
        for i, link in enumerate(ports):
            connection = P.connection(beta[link]) if link in beta else None
            if connection is None or beta[v] in connection.locations:
                continue
            joining = [
                l
                for l in sorted(L.outer)
                if l in beta and (k := P.connection(beta[l])) is not None and beta[v] in k.locations and l not in ports
            ]
            ports[i] = joining[0] if len(joining) == 1 else f"/{v}_{i}"
        if parent != L.parent(v) or tuple(ports) != L.ports(v):
            changes[v] = (parent, tuple(ports))
    return changes


def with_changes(L: Bigraph, changes: dict[str, tuple]) -> Bigraph:
    """L with the given nodes placed and linked anew.  Raises BigraphError if the
    result is not a place graph (a tree)."""
    parent = {v: changes[v][0] if v in changes else L.parent(v) for v in L.nodes}
    ports = {v: changes[v][1] if v in changes else L.ports(v) for v in L.nodes}
    edges = set(L.edges) | {l for _, links in changes.values() for l in links if l.startswith("/")}
    return Bigraph(
        L.signature,
        controls={v: L.control_name(v) for v in L.nodes},
        parent=parent,
        ports=ports,
        site_parents=tuple(L.site_parent(j) for j in range(L.sites)),
        regions=L.regions,
        outer=L.outer,
        edges=edges,
        inner=dict(L.inner),
    )


def _region(L: Bigraph, v: str) -> Region:
    """The root region v is under."""
    return next(p for p in (L.parent(v), *L.ancestors(L.parent(v))) if isinstance(p, Region))


def sense(system: SpatialSystem, c: SpatialConfiguration, only: str | None = None) -> Iterator[Outcome]:
    """⟨sense : OBS(a, q)⟩ (Eqs 5.4, 5.5; D12): (L_q, P_q, β_q) = [[q]](L, P, β) and
    L_q ⊆L L′; then ⟨α | (L′, P, β′) | η, READY(a, L_q)⟩, β′ giving each observed node
    without an interpretation the location of its name, if there is one, and each of
    their links the connection of its name (footnote 4)."""
    beta = dict(c.beta)
    # what the query interpretation may use (Eq 5.5's β_q): β, and every logical name
    # that names a location or connection of P (footnote 4)
    named = {n: n for n in logical_relations(c.bigraph).domain if n not in beta and n in c.physical.domain}
    changes = as_p_says(c.bigraph, c.physical, {**named, **beta})
    view: Bigraph | None = None
    broken: str | None = None
    for i, r, command in pending_requests(c, ObserveRequest, only):
        host = c.host(r.actor)
        label = Label(RuleName.SENSE, r.actor, shown=f"OBS({r.actor}, {command.query})")
        if host is None:
            yield waits(RuleName.SENSE, r, f"host({r.actor}) is defined", f"{r.actor} has no host to observe from")
            continue
        if view is None and broken is None:  # one view for every pending observation
            try:
                view = with_changes(c.bigraph, changes)
            except BigraphError as e:
                broken = str(e)
        if broken is not None:
            yield waits(RuleName.SENSE, r, "L as P says it is is a bigraph", broken)
            continue
        assert view is not None, "the view is built above, and only its failure (broken) leaves it unbuilt"
        try:
            observed = interpret(command.query, view, host, c.hosted)
        except QueryUndefined as e:
            if system.readings["undefined-query"] == "waits":
                yield waits(RuleName.SENSE, r, f"[[{command.query}]] is defined at {host} (D3)", str(e))
                continue
            observed = empty_observation(view)
        seen = frozenset(observed.nodes) if isinstance(observed, Bigraph) else frozenset()
        try:
            after = with_changes(c.bigraph, {v: changes[v] for v in seen if v in changes})
        except BigraphError as e:
            yield waits(RuleName.SENSE, r, "L′ is a bigraph", str(e))
            continue
        value = observation_value(observed)
        ready = Request(r.actor, ReadyRequest(value), f"READY({r.actor}, {value})")
        # β′ (Eq 5.5): the observed names, and their links, that β_q interpreted
        found = {v: named[v] for v in seen if v in named}
        found |= {l: named[l] for v in seen for l in after.ports(v) if l in named}
        target = c.replace(
            requests=_joined(system, without_request(c, i), ready),
            bigraph=after,
            beta={**beta, **found} if found else None,
        )
        # ⟨sense⟩ reads P and β, a's host and the observed places; it writes the observed
        # nodes of L (their relations, as P says they are), β, and a's requests
        relinked = frozenset(link for b in (c.bigraph, after) for v in seen if v in b for link in b.ports(v))
        reads = Parts(
            hosts=frozenset({r.actor}),
            places=seen | {host},
            links=relinked,
            requests=frozenset({r.actor}),
            physical=True,
        )
        writes = Parts(places=seen, links=relinked, requests=frozenset({r.actor}), physical=bool(found))
        yield Transition(
            label,
            target,
            {"rule": "sense", "actor": r.actor, "query": str(command.query), "observation": to_json(value)},
            served=r,
            message=Message(r.actor, value),
            footprint=Footprint(reads, writes),
        )


def rcv_obs(system: SpatialSystem, c: SpatialConfiguration, only: str | None = None) -> Iterator[Outcome]:
    """⟨rcv_obs : a, react(x)⟩ (Eq 5.6): E′ = E[x/obs], READY(a, obs) leaves η.  Any
    pending READY of a is an instance (the reading ``rcv-obs = oldest`` takes a's oldest)."""
    oldest = system.readings["rcv-obs"] == "oldest"
    for a, actor in actors_of(c, only):
        step = actor.next
        if not isinstance(step, Ready):
            continue
        seen: set[tuple] = set()
        for i, r in enumerate(c.requests):
            if r.actor != a or not isinstance(r.command, ReadyRequest) or r.key() in seen:
                continue
            seen.add(r.key())  # equal READYs are one instance
            env = actor.environment
            env[step.var] = r.command.value
            alpha = c.alpha
            alpha[a] = Actor.make(env, actor.continuation[1:], actor.created)
            label = Label(RuleName.RCV_OBS, a, (f"react({step.var})",))
            mine = Parts(actors=frozenset({a}), requests=frozenset({a}))
            yield Transition(
                label,
                c.replace(actors=alpha, requests=without_request(c, i)),
                {"rule": "rcv_obs", "actor": a, "value": to_json(r.command.value)},
                message=Message(a, r.command.value),
                footprint=Footprint(mine, mine),
            )
            if oldest:
                break


# ---- ⟨actuate⟩ ⟨env⟩: changing the world --------------------------------------------------


def redex_relations(rule, occurrence: Occurrence, L: Bigraph) -> Relations:
    """R as a part of L (through the occurrence): its named nodes, their placing and linking."""
    R = rule.redex
    nodes = {v: occurrence.nodes[v] for v in R.nodes}
    named = {v for v in R.nodes if not is_anonymous(nodes[v])}
    links = {y: occurrence.links[y] for y in R.outer if y in occurrence.links}
    return Relations(
        frozenset(nodes[v] for v in named) | frozenset(l for l in links.values() if l in L.outer),
        frozenset((nodes[v], nodes[p]) for v in named if isinstance(p := R.parent(v), str) and p in named),
        frozenset((links[l], nodes[v]) for v in named for l in R.ports(v) if links.get(l) in L.outer),
    )


def reactum_relations(rule, after: Bigraph) -> Relations:
    """R′ as a part of L′: the reactum's named nodes and how L′ places and links them."""
    named = {v for v in rule.reactum.nodes if not is_anonymous(v) and v in after}
    return Relations(
        frozenset(named),
        frozenset((v, p) for v in named if isinstance(p := after.parent(v), str) and p in named),
        frozenset((l, v) for v in named for l in after.ports(v) if l in after.outer),
    )


def actuated(
    P: PhysicalModel, beta: dict[str, str], before: Bigraph, after: Bigraph, reading: str
) -> PhysicalModel | NoPlacement:
    """P′: each interpreted node whose logical parent changed to an interpreted region is
    placed in that region — as z3 finds a place (``actuate = exists``: the nearest one,
    semantics.logical_space.placement), or, by D13's actuator model (``centroid``), so
    that its centroid is the region's.  NoPlacement when no place exists."""
    for v in sorted(after.nodes):
        if is_anonymous(v) or v not in before or before.parent(v) == after.parent(v):
            continue
        p = after.parent(v)
        here = P.location(beta.get(v, ""))
        there = P.location(beta.get(p, "")) if isinstance(p, str) else None
        if here is None or there is None or not there.is_region:
            continue
        moved = here.moved_to(there.centroid) if reading == "centroid" else placement(P, here, there)
        if isinstance(moved, NoPlacement):
            return moved
        P = P.with_location(moved)
    return P


def actuate(system: SpatialSystem, c: SpatialConfiguration, only: str | None = None) -> Iterator[Outcome]:
    """⟨actuate : CTR(a, R ⇒ R′)⟩ (Eq 5.8; D13)."""
    assert system.model is not None
    beta = dict(c.beta)
    L, P = c.bigraph, c.physical
    logical, physical = logical_relations(L), physical_relations(P)
    for i, r, command in pending_requests(c, ControlRequest, only):
        call = command.call
        try:
            rule = system.model.use(command.rule, command.args, L, c.host(r.actor))
        except RuleError as e:
            yield waits(RuleName.ACTUATE, r, f"{call} is a rule R ⇒ R′", str(e))
            continue
        found = reactions(L, rule)
        if not found:
            yield waits(
                RuleName.ACTUATE, r, f"R ⊆L L for R = {rule.redex}", lambda rule=rule: why_no_occurrence(L, rule)
            )
            continue
        for k, (reaction, after, on_b) in enumerate(found):
            occurrence = reaction.occurrence
            if isinstance(after, RuleError):
                yield waits(RuleName.ACTUATE, r, "L′ = C ∘ R′ ∘ d is a bigraph", str(after))
                continue
            moved = actuated(P, beta, L, after, system.readings["actuate"])
            if isinstance(moved, NoPlacement):
                yield waits(RuleName.ACTUATE, r, "P_R′ ⊆P P′ for some P′", str(moved))
                continue
            R, R2 = redex_relations(rule, occurrence, L), reactum_relations(rule, after)
            premises = [
                ("R ⊆L L", R, logical),
                ("R′ ⊆L L′", R2, logical_relations(after)),
                ("P_R ⊆P P", image(R, beta), physical),
                ("P_R′ ⊆P P′", image(R2, beta), physical_relations(moved)),
            ]
            failed = next(((name, part, whole) for name, part, whole in premises if not part <= whole), None)
            if failed is not None:
                name, part, whole = failed
                yield waits(RuleName.ACTUATE, r, name, "; ".join(part.missing_from(whole)))
                continue
            target = c.replace(requests=without_request(c, i), bigraph=after, physical=moved)
            label = Label(RuleName.ACTUATE, r.actor, shown=f"CTR({r.actor}, {call})")
            on_l = reacting(on_b, r.actor)
            footprint = Footprint(replace(on_l.reads, physical=True), replace(on_l.writes, physical=moved != P))
            yield Transition(
                label,
                target,
                {"rule": "actuate", "actor": r.actor, "reaction": call, "match": k},
                served=r,
                reaction=reaction,
                footprint=footprint,
            )


def env(system: SpatialSystem, c: SpatialConfiguration, only: str | None = None) -> Iterator[Outcome]:
    """⟨env : P′⟩ (Eq 5.10; D14): a named event of the spec changes the physical model.
    An event that would change nothing is not a step."""
    if only is not None:
        return
    for event in system.environment:
        try:
            after = event.apply(c.physical)
        except ValueError:
            continue
        if after != c.physical:
            world = Parts(physical=True)
            yield Transition(
                Label(RuleName.ENV, event.name),
                c.replace(physical=after),
                {"rule": "env", "event": event.name},
                footprint=Footprint(world, world),
            )


RULES = (fun, req_obs, sense, rcv_obs, req_ctr, actuate, env)
