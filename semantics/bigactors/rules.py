"""The BigActor operational semantics: the nine rules of Fig 3.13.

Each rule is one function ``rule(system, c)`` that yields, for every instance whose
premises hold, a :class:`Transition`, and, for every instance that waits because a
premise is false, a :class:`Refusal` naming that premise and its values.  The
premises are checked in the order of the figure.

    ⟨nil : a⟩              [E ⊢ nil]_a                          a leaves α and host (D5)
    ⟨fun : a⟩              [E ⊢ e_λ; b]_a,  E →λ E'             [E' ⊢ b]_a
    ⟨new : a, a'⟩          [E ⊢ new(b'); b]_a, a' fresh (D9)    [E ⊢ b']_a' at host(a) (D6)
    ⟨rcv : a, ⟨a ⇐ v⟩⟩     [E ⊢ ready(x); b]_a, ⟨a ⇐ v⟩ ∈ μ     [E[x ↦ v] ⊢ b]_a
    ⟨req : a, r⟩           [E ⊢ r; b]_a, r a command             (a, r) appended to η
    ⟨obs : a, q, B_obs⟩    (a, observe(q)) ∈ η, [[q]] defined    ⟨a ⇐ B_obs⟩ added to μ
    ⟨ctr : a, u⟩           (a, control(u)) ∈ η, local, B = C∘R∘d B' = C∘R'∘d
    ⟨mgrt : a, h'⟩         (a, migrate(h')) ∈ η, h' ∈ V_B, link  host[a ↦ h']
    ⟨snd : a, ⟨a' ⇐ m⟩⟩    (a, send(a', m)) ∈ η, a' alive, link  ⟨a' ⇐ m⟩ added to μ

A request whose premise is false stays in η (D8).  The transition relation, and the
explanations of what waits, are in :mod:`semantics.bigactors.executions`.

    >>> from specs.language import load_spec
    >>> system = load_spec("paper_examples/ex3_5_app2_social2.bas")
    >>> (t,) = req(system, system.initial())
    >>> [str(r) for r in t.target.requests], [str(u.label) for u in ctr(system, t.target)]
    (['(app2, control(MOVE_HOST_TO(street1)))'], ['⟨ctr : app2, MOVE_HOST_TO(street1)⟩'])
"""

from __future__ import annotations

from collections.abc import Iterator
from functools import lru_cache
from typing import TypeVar

from semantics.bigactors.behaviour import (
    FUN_STATEMENTS,
    Assign,
    CallDef,
    ControlCommand,
    If,
    Migrate,
    New,
    Observe,
    Print,
    Ready,
    Send,
    Stmt,
    While,
)
from semantics.bigactors.configuration import (
    Actor,
    Configuration,
    ControlRequest,
    Message,
    MigrateRequest,
    ObserveRequest,
    Request,
    RequestCommand,
    SendRequest,
)
from semantics.bigactors.host_language import EvalError, evaluate
from semantics.bigactors.system import System
from semantics.bigactors.values import ActorName, Atom, ListV, NodeName, show, to_json, type_name
from semantics.bigraphs.bigraph import Bigraph, Parent
from semantics.bigraphs.queries import QueryUndefined, interpret
from semantics.bigraphs.reactions import reactions
from semantics.errors import RuleError
from semantics.transitions import Footprint, Label, Parts, Refusal, RuleName, Transition

Outcome = Transition | Refusal

Cmd = TypeVar("Cmd", bound=RequestCommand)


# ---- ⟨nil⟩ ⟨fun⟩ ⟨new⟩ ⟨rcv⟩: the actor rules ------------------------------------------
#
# Every rule takes ``only``: the instances of one bigActor (the trace checker asks for
# those an event names), or, with None, of all of them.


def actors_of(c: Configuration, only: str | None):
    """(name, state) of every live bigActor, or of ``only``."""
    if only is None:
        return c.actors
    state = c.actor(only)
    return () if state is None else ((only, state),)


def nil(system: System, c: Configuration, only: str | None = None) -> Iterator[Outcome]:
    """⟨nil : a⟩: a bigActor whose behaviour is nil leaves α; host is written unchanged
    (Fig 3.13), so a's pending requests can still be served.  The reading
    ``nil = drop-host`` (the former D5) removes a from host too."""
    drop = system.readings["nil"] == "drop-host"
    for a, actor in actors_of(c, only):
        if actor.next is None:
            alpha = c.alpha
            del alpha[a]
            hosts = dict(c.hosts)
            if drop:
                hosts.pop(a, None)
            dropped = frozenset({a}) if drop else frozenset()
            footprint = Footprint(Parts(actors=frozenset({a})), Parts(actors=frozenset({a}), hosts=dropped))
            yield Transition(
                Label(RuleName.NIL, a),
                c.replace(actors=alpha, hosts=hosts),
                {"rule": "nil", "actor": a},
                footprint=footprint,
            )


def fun(system: System, c: Configuration, only: str | None = None) -> Iterator[Outcome]:
    """⟨fun : a⟩: one step ``E →λ E'`` of the host language."""
    for a, actor in actors_of(c, only):
        step = actor.next
        if not isinstance(step, FUN_STATEMENTS):
            continue
        try:
            after, output = host_step(system, a, actor, step)
        except EvalError as e:
            yield Refusal(RuleName.FUN, a, f"{a} at {step}", "E →λ E'", str(e))
            continue
        alpha = c.alpha
        alpha[a] = after
        yield Transition(
            Label(RuleName.FUN, a),
            c.replace(actors=alpha),
            {"rule": "fun", "actor": a},
            output=output,
            footprint=_own(a),
        )


def host_step(system: System, a: str, actor: Actor, step: Stmt) -> tuple[Actor, str | None]:
    """``[E ⊢ e_λ; b]_a →λ [E' ⊢ b']_a``: the actor after one host-language step, and
    what it printed.  Raises :class:`EvalError`."""
    env = actor.environment
    rest = actor.continuation[1:]
    output = None
    if isinstance(step, Assign):
        env[step.var] = evaluate(step.expr, env, a)
        continuation = rest
    elif isinstance(step, If):
        continuation = (step.then if _condition(step.cond, env, a) else step.otherwise) + rest
    elif isinstance(step, While):
        continuation = (step.body + (step,) + rest) if _condition(step.cond, env, a) else rest
    elif isinstance(step, CallDef):
        definition = system.definitions[step.name]
        values = [evaluate(arg, env, a) for arg in step.args]
        env.update(zip(definition.params, values, strict=False))
        continuation = definition.body + rest
    elif isinstance(step, Print):
        output = show(evaluate(step.expr, env, a))
        continuation = rest
    else:  # pragma: no cover - FUN_STATEMENTS lists the cases above
        raise TypeError(step)
    return Actor.make(env, continuation, actor.created), output


def _condition(expr, env, a) -> bool:
    value = evaluate(expr, env, a)
    if not isinstance(value, bool):
        raise EvalError(f"the condition {expr} is {type_name(value)}, {show(value)}, not a boolean")
    return value


def new(system: System, c: Configuration, only: str | None = None) -> Iterator[Outcome]:
    """⟨new : a, a'⟩: a creates a' (named a.k, D9) with behaviour b' and a's environment,
    hosted where a is (D6)."""
    for a, actor in actors_of(c, only):
        step = actor.next
        if not isinstance(step, New):
            continue
        child = f"{a}.{actor.created + 1}"
        env = actor.environment
        parent_env = dict(env)
        if step.bind is not None:
            parent_env[step.bind] = ActorName(child)
        alpha = c.alpha
        alpha[a] = Actor.make(parent_env, actor.continuation[1:], actor.created + 1)
        alpha[child] = Actor.make(env, step.body)
        hosts = dict(c.hosts)
        if (h := c.host(a)) is not None:
            hosts[child] = h
        target = c.replace(actors=alpha, hosts=hosts)
        footprint = Footprint(
            Parts(actors=frozenset({a, child}), hosts=frozenset({a})),
            Parts(actors=frozenset({a, child}), hosts=frozenset({child})),
        )
        yield Transition(
            Label(RuleName.NEW, a, (child,)), target, {"rule": "new", "actor": a, "child": child}, footprint=footprint
        )


def rcv(system: System, c: Configuration, only: str | None = None) -> Iterator[Outcome]:
    """⟨rcv : a, ⟨a ⇐ v⟩⟩: a, at ready(x), takes any message addressed to it."""
    for a, actor in actors_of(c, only):
        step = actor.next
        if not isinstance(step, Ready):
            continue
        mine = [(i, m) for i, m in enumerate(c.messages) if m.to == a]
        if len(mine) > 1:
            mine = _distinct(mine)
        for i, m in mine:
            env = actor.environment
            env[step.var] = m.value
            alpha = c.alpha
            alpha[a] = Actor.make(env, actor.continuation[1:], actor.created)
            target = c.replace(actors=alpha, messages=c.messages[:i] + c.messages[i + 1 :])
            label = Label(RuleName.RCV, a, (str(m),))
            yield Transition(
                label,
                target,
                {"rule": "rcv", "actor": a, "value": to_json(m.value)},
                message=m,
                footprint=_receiving(a),
            )


def _distinct(messages: list[tuple[int, Message]]) -> list[tuple[int, Message]]:
    """The first of each group of equal messages: μ is a multiset, so equal messages
    are one instance (their keys are only worth computing when there is a choice)."""
    seen = set()
    found = []
    for i, m in messages:
        if m.key() not in seen:
            seen.add(m.key())
            found.append((i, m))
    return found


# ---- ⟨req⟩ ---------------------------------------------------------------------------


def at_command(c: Configuration, only: str | None, kinds: tuple[type, ...], rule: RuleName, premise: str):
    """Each bigActor whose next statement is a command of ``kinds``: ``(a, step, command,
    α′)`` — the command's arguments evaluated in E, α′ with a past the statement — or the
    Refusal of ``rule`` when an argument has no value.  The rules that issue commands
    (⟨req⟩ here, ⟨snd⟩ of Fig 3.6, ⟨req_obs⟩ and ⟨req_ctr⟩ of §5.5) differ only after it."""
    for a, actor in actors_of(c, only):
        step = actor.next
        if not isinstance(step, kinds):
            continue
        try:
            command = request_command(step, actor.environment, a)
        except EvalError as e:
            yield Refusal(rule, a, f"{a} at {step}", premise, str(e))
            continue
        alpha = c.alpha
        alpha[a] = Actor.make(actor.environment, actor.continuation[1:], actor.created)
        yield a, step, command, alpha


def req(system: System, c: Configuration, only: str | None = None) -> Iterator[Outcome]:
    """⟨req : a, r⟩: a command's arguments are evaluated in E and (a, r) joins η."""
    for found in at_command(
        c, only, (Send, Observe, ControlCommand, Migrate), RuleName.REQ, "the command's arguments have values"
    ):
        if isinstance(found, Refusal):
            yield found
            continue
        a, step, command, alpha = found
        target = c.replace(actors=alpha, requests=c.requests + (Request(a, command, str(step)),))
        yield Transition(
            Label(RuleName.REQ, a, (str(step),)),
            target,
            {"rule": "req", "actor": a, "cmd": str(step)},
            footprint=requesting(a),
        )


def request_command(step, env, a: str):
    """The command of a request, its arguments evaluated (raises EvalError)."""
    if isinstance(step, Send):
        to = evaluate(step.to, env, a)
        if not isinstance(to, ActorName):
            raise EvalError(f"send's first argument must be a bigActor, got {type_name(to)} {show(to)}")
        return SendRequest(to.name, evaluate(step.value, env, a))
    if isinstance(step, Observe):
        return ObserveRequest(step.query)
    if isinstance(step, ControlCommand):
        return ControlRequest(step.rule, tuple(_name(evaluate(x, env, a), step.rule) for x in step.args))
    to = evaluate(step.to, env, a)
    if not isinstance(to, NodeName):
        raise EvalError(f"migrate needs a node, got {type_name(to)} {show(to)}")
    return MigrateRequest(to.name)


def _name(value, rule: str) -> str:
    """An argument of a rule: a node name, or a name for a link parameter."""
    if isinstance(value, (NodeName, Atom)):
        return value.name
    if isinstance(value, str):
        return value
    raise EvalError(f"the arguments of {rule} are node names, got {type_name(value)} {show(value)}")


# ---- ⟨obs⟩ ⟨ctr⟩ ⟨mgrt⟩ ⟨snd⟩: serving requests ------------------------------------------


def waits(rule: RuleName, r: Request, premise, reason) -> Refusal:
    """The request r stays in η (D8): ``premise`` is false, for ``reason``."""
    return Refusal(rule, r.actor, str(r), premise, reason, request=r)


def pending_requests(c: Configuration, kind: type[Cmd], only: str | None = None) -> Iterator[tuple[int, Request, Cmd]]:
    """``(i, r, cmd)`` for each request r = (a, cmd) at place i of η whose command is of
    ``kind`` (of the bigActor ``only``, if given)."""
    for i, r in enumerate(c.requests):
        command = r.command
        if isinstance(command, kind) and (only is None or r.actor == only):
            yield i, r, command


def without_request(c: Configuration, i: int) -> tuple[Request, ...]:
    return c.requests[:i] + c.requests[i + 1 :]


def _hosted(c: Configuration, r: Request, rule: RuleName) -> str | Refusal:
    """host(a) for the requester, or the refusal saying it has none."""
    h = c.host(r.actor)
    if h is None:
        return waits(
            rule,
            r,
            f"host({r.actor}) is defined",
            f"{r.actor} is no longer hosted (it ended, and the reading nil = drop-host dropped its host)",
        )
    if h not in c.bigraph:
        return waits(rule, r, f"host({r.actor}) ∈ V_B", f"its host {h} is not a node of the bigraph")
    return h


def obs(system: System, c: Configuration, only: str | None = None) -> Iterator[Outcome]:
    """⟨obs : a, q, B_obs⟩: B_obs = [[q]]^B_host(a) is defined; ⟨a ⇐ B_obs⟩ joins μ."""
    for i, r, command in pending_requests(c, ObserveRequest, only):
        h = _hosted(c, r, RuleName.OBS)
        if isinstance(h, Refusal):
            yield h
            continue
        query = command.query
        try:
            observation = interpret(query, c.bigraph, h, c.hosted)
        except QueryUndefined as e:
            if system.readings["undefined-query"] == "waits":
                yield waits(RuleName.OBS, r, f"[[{query}]] at {h} is defined (q ∈ Q)", str(e))
                continue
            observation = empty_observation(c.bigraph)
        message = Message(r.actor, observation_value(observation))
        target = c.replace(requests=without_request(c, i), messages=c.messages + (message,))
        label = Label(RuleName.OBS, r.actor, (str(query), show(message.value)))
        event = {"rule": "obs", "actor": r.actor, "query": str(query), "observation": to_json(message.value)}
        yield Transition(
            label, target, event, served=r, message=message, footprint=observing(c, r.actor, h, observation)
        )


def observing(c: Configuration, a: str, h: str, observation) -> Footprint:
    """⟨obs⟩ reads a's host, the observed places and their links (HOSTED_AT: every
    host), and moves a request of a from η to a message for a in μ."""
    if isinstance(observation, tuple):  # HOSTED_AT(q) reads the hosts of everyone
        return _observing(a, frozenset({h}), frozenset(a for a, _ in c.actors) | {a}, c.bigraph)
    return _observing_places(a, h, observation, c.bigraph)


_OBSERVED_FOOTPRINTS: dict[tuple[str, str, int, int], tuple[Bigraph, Bigraph, Footprint]] = {}
"""⟨obs⟩'s footprint for each observation (one object per bigraph, query and host:
queries.observed) and bigraph, by identity: bigraphs equal up to support name other
nodes, so equality would give one the other's places.  Few are kept (the entries hold
bigraphs, and a trace's stream should keep none of them)."""


def _observing_places(a: str, h: str, observation: Bigraph, B: Bigraph) -> Footprint:
    key = (a, h, id(observation), id(B))
    found = _OBSERVED_FOOTPRINTS.get(key)
    if found is not None and found[0] is observation and found[1] is B:
        return found[2]
    if len(_OBSERVED_FOOTPRINTS) >= 256:
        _OBSERVED_FOOTPRINTS.clear()
    footprint = _observing(a, frozenset(observation.nodes) | {h}, frozenset({a}), B)
    _OBSERVED_FOOTPRINTS[key] = (observation, B, footprint)
    return footprint


def _observing(a: str, places: frozenset[str], hosts: frozenset[str], B: Bigraph) -> Footprint:
    links = frozenset(link for n in places if n in B for link in B.ports(n))
    reads = Parts(hosts=hosts, places=places, links=links, requests=frozenset({a}))
    return Footprint(reads, Parts(requests=frozenset({a}), messages=frozenset({a})))


def empty_observation(B: Bigraph) -> Bigraph:
    """ε over B's signature: what an undefined query observes under the reading
    ``undefined-query = empty``."""
    return Bigraph(B.signature, controls={}, parent={}, regions=0)


def observation_value(observation):
    if isinstance(observation, tuple):  # HOSTED_AT: the names of bigActors
        return ListV(tuple(ActorName(a) for a in observation))
    return observation


def ctr(system: System, c: Configuration, only: str | None = None) -> Iterator[Outcome]:
    """⟨ctr : a, u⟩: u = R → R' with HOST bound to host(a) now (D7), local to a's host,
    and B = C ∘ R ∘ d; then B' = C ∘ R' ∘ d.  Each occurrence is an instance."""
    assert system.model is not None
    for i, r, command in pending_requests(c, ControlRequest, only):
        h = _hosted(c, r, RuleName.CTR)
        if isinstance(h, Refusal):
            missing = [n for n in command.args if n not in c.bigraph and n not in c.bigraph.outer]
            if missing:  # say what else is wrong, for who reads why it waits
                also = f"; and {', '.join(missing)} {'is not a node' if len(missing) == 1 else 'are not nodes'} of the bigraph"
                h = waits(RuleName.CTR, r, h.premise, h.reason + also)
            yield h
            continue
        call = command.call
        try:
            rule = system.model.use(command.rule, command.args, c.bigraph, h)
        except RuleError as e:
            yield waits(RuleName.CTR, r, f"u = {call} is a rule R → R'", str(e))
            continue
        found = reactions(c.bigraph, rule)
        if not found:
            yield waits(
                RuleName.CTR,
                r,
                lambda rule=rule: f"B = C ∘ R ∘ d for R = {rule.redex}",
                lambda rule=rule: why_no_occurrence(c.bigraph, rule),
            )
            continue
        locality = system.locality_of(r.actor)
        for k, (reaction, after, on_b) in enumerate(found):
            verdict = locality.check(rule, reaction.occurrence, c.bigraph, h, reaction.changed)
            if not verdict.holds:
                yield waits(RuleName.CTR, r, f"local({call}) at {h}", lambda verdict=verdict: verdict.reason)
                continue
            if isinstance(after, RuleError):
                yield waits(RuleName.CTR, r, "B' = C ∘ R' ∘ d is a bigraph", str(after))
                continue
            target = c.replace(requests=without_request(c, i), bigraph=after)
            event = {"rule": "ctr", "actor": r.actor, "reaction": call, "match": k}
            yield Transition(
                Label(RuleName.CTR, r.actor, (call,)),
                target,
                event,
                served=r,
                reaction=reaction,
                footprint=reacting(on_b, r.actor),
            )


def why_no_occurrence(B: Bigraph, rule) -> str:
    """Words for why a redex has no occurrence: the first of its nodes that is missing,
    or placed or linked otherwise than the redex asks."""
    R = rule.redex
    missing = sorted(v for v in R.nodes if not v.startswith("#") and v not in B)
    if missing:
        return f"{', '.join(missing)} {'is not a node' if len(missing) == 1 else 'are not nodes'} of the bigraph"
    for v in sorted(R.nodes):
        if v.startswith("#"):
            continue
        if B.control_name(v) != R.control_name(v):
            return f"{v} is a {B.control_name(v)}, the redex needs a {R.control_name(v)}"
        parent = R.parent(v)
        if isinstance(parent, str) and not parent.startswith("#") and B.parent(v) != parent:
            return f"{v} is in {_where(B.parent(v))}, not in {parent} as the redex asks"
    siblings: dict[Parent, list[str]] = {}
    for v in sorted(R.nodes):
        if not v.startswith("#"):
            siblings.setdefault(R.parent(v), []).append(v)
    for group in siblings.values():
        places = {B.parent(v) for v in group}
        if len(places) > 1:
            return (
                " and ".join(f"{v} is in {_where(B.parent(v))}" for v in group) + ": the redex puts them side by side"
            )
    return f"the redex {R} does not occur in {B}"


def _where(place) -> str:
    return f"region {place.index}" if not isinstance(place, str) else place


def mgrt(system: System, c: Configuration, only: str | None = None) -> Iterator[Outcome]:
    """⟨mgrt : a, h'⟩: h' ∈ V_B and a port of host(a) and a port of h' share a link."""
    for i, r, command in pending_requests(c, MigrateRequest, only):
        h = _hosted(c, r, RuleName.MGRT)
        if isinstance(h, Refusal):
            yield h
            continue
        to = command.to
        if to not in c.bigraph:
            yield waits(RuleName.MGRT, r, f"{to} ∈ V_B", f"{to} is not a node of the bigraph")
            continue
        if not _share_link(c.bigraph, h, to):
            yield waits(
                RuleName.MGRT,
                r,
                f"a port of {h} and a port of {to} share a link",
                lambda h=h, to=to: _links_text(c.bigraph, h, to),
            )
            continue
        hosts = dict(c.hosts)
        hosts[r.actor] = to
        target = c.replace(requests=without_request(c, i), hosts=hosts)
        places = frozenset({h, to})
        reads = Parts(
            hosts=frozenset({r.actor}), places=places, links=_links(c.bigraph, places), requests=frozenset({r.actor})
        )
        footprint = Footprint(reads, Parts(hosts=frozenset({r.actor}), requests=frozenset({r.actor})))
        yield Transition(
            Label(RuleName.MGRT, r.actor, (to,)),
            target,
            {"rule": "mgrt", "actor": r.actor, "to": to},
            served=r,
            footprint=footprint,
        )


def snd(system: System, c: Configuration, only: str | None = None) -> Iterator[Outcome]:
    """⟨snd : a, ⟨a' ⇐ m⟩⟩: the hosts of a and a' share a link or are the same node;
    ⟨a' ⇐ m⟩ joins μ.  The rule asks nothing of a' but its host: a message to a bigActor
    that has ended joins μ and stays there (the reading ``snd = to-alive`` asks a' ∈ Dom(α))."""
    alive_only = system.readings["snd"] == "to-alive"
    for i, r, command in pending_requests(c, SendRequest, only):
        to = command.to
        if alive_only and c.actor(to) is None:
            yield waits(RuleName.SND, r, f"{to} ∈ Dom(α)", f"{to} is not a live bigActor")
            continue
        h = _hosted(c, r, RuleName.SND)
        if isinstance(h, Refusal):
            yield h
            continue
        h2 = c.host(to)
        if h2 is None or h2 not in c.bigraph:
            yield waits(RuleName.SND, r, f"host({to}) ∈ V_B", f"{to} has no host in the bigraph")
            continue
        if h != h2 and not _share_link(c.bigraph, h, h2):
            yield waits(
                RuleName.SND,
                r,
                f"host({r.actor}) and host({to}) share a link or are equal",
                _links_text(c.bigraph, h, h2),
            )
            continue
        message = Message(to, command.value)
        target = c.replace(requests=without_request(c, i), messages=c.messages + (message,))
        event = {"rule": "snd", "actor": r.actor, "to": to, "value": to_json(message.value)}
        places = frozenset({h, h2})
        reads = Parts(
            actors=frozenset({to}),
            hosts=frozenset({r.actor, to}),
            places=places,
            links=_links(c.bigraph, places),
            requests=frozenset({r.actor}),
        )
        footprint = Footprint(reads, Parts(requests=frozenset({r.actor}), messages=frozenset({to})))
        yield Transition(
            Label(RuleName.SND, r.actor, (str(message),)), target, event, served=r, message=message, footprint=footprint
        )


# A footprint that depends on the bigActor alone is made once for it: one is on every
# ⟨fun⟩ and ⟨req⟩ step's path (a bounded cache: ⟨new⟩ makes names without end).
@lru_cache(maxsize=4096)
def _own(a: str) -> Footprint:
    """A step of a alone: it reads and writes α(a) and nothing else (⟨fun⟩)."""
    mine = Parts(actors=frozenset({a}))
    return Footprint(mine, mine)


@lru_cache(maxsize=4096)
def _receiving(a: str) -> Footprint:
    """⟨rcv⟩: a moves past ready(x) and takes a message of its own from μ."""
    mailbox = Parts(actors=frozenset({a}), messages=frozenset({a}))
    return Footprint(mailbox, mailbox)


@lru_cache(maxsize=4096)
def requesting(a: str) -> Footprint:
    """⟨req⟩ (and ⟨req_obs⟩, ⟨req_ctr⟩): a moves past its command, and η gains a's request."""
    return Footprint(Parts(actors=frozenset({a})), Parts(actors=frozenset({a}), requests=frozenset({a})))


def reacting(on_b: Footprint, a: str) -> Footprint:
    """⟨ctr⟩ (and ⟨actuate⟩): the reaction's footprint on the bigraph, and a's host and request."""
    mine = frozenset({a})
    reads, writes = on_b.reads, on_b.writes
    # built whole, not by dataclasses.replace: this is on every ⟨ctr⟩ step's path
    return Footprint(
        Parts(hosts=mine, places=reads.places, links=reads.links, requests=mine),
        Parts(places=writes.places, links=writes.links, requests=mine),
    )


def _links(B: Bigraph, places) -> frozenset[str]:
    return frozenset(link for n in places for link in B.ports(n))


def _share_link(B: Bigraph, u: str, v: str) -> bool:
    return bool(set(B.ports(u)) & set(B.ports(v)))


def _links_text(B: Bigraph, u: str, v: str) -> str:
    def links(n: str) -> str:
        return "{" + ", ".join(sorted(set(B.ports(n)))) + "}" if B.ports(n) else "none (no port)"

    return f"{u} and {v} share no link; {u}'s links: {links(u)}, {v}'s: {links(v)}"


RULES = (nil, fun, new, rcv, req, obs, ctr, mgrt, snd)
"""The rules of Fig 3.13, in the figure's order."""
