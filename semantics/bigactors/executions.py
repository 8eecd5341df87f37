"""Executions (Def 3.3), safety (Def 3.10) and the projections (Eqs 3.4–3.7), over the
rules of whichever semantics the system has: Fig 3.13, Fig 3.6 or the seven rules of
§5.5.  :class:`BigActorSystem` is that transition relation as a
:class:`~semantics.transitions.Model`, the one every tool runs on.

    >>> from specs.language import load_spec
    >>> system = load_spec("paper_examples/ex3_5_app2_social2.bas")
    >>> [str(t.label) for t in successors(system, system.initial())]
    ['⟨req : app2, control(MOVE_HOST_TO(street1))⟩']
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterator

from semantics import budget
from semantics.bigactors.areas import statements
from semantics.bigactors.behaviour import Ready, Send
from semantics.bigactors.configuration import ActorConfiguration, Configuration, ObserveRequest, Request, SendRequest
from semantics.bigactors.system import System
from semantics.bigraphs.bigraph import Bigraph
from semantics.transitions import Label, Path, Refusal, RuleName, StateProperty, Transition


def outcomes(system: System, c: Configuration) -> Iterator[Transition | Refusal]:
    for rule in system.rules:
        budget.check()
        yield from rule(system, c)


def successors(system: System, c: Configuration) -> list[Transition]:
    """Every enabled instance of every rule, in a deterministic order (the rules in the
    figure's order; bigActors by name; η in request order; μ sorted)."""
    return [o for o in outcomes(system, c) if isinstance(o, Transition)]


def explain(system: System, c: Configuration) -> list[Refusal]:
    """Why each waiting thing waits: every request of η that no instance serves, with
    the premise that is false and its values, and every bigActor that cannot take its
    next step (no message for its ready(x), an expression without a value)."""
    found = list(outcomes(system, c))
    served = {id(t.served) for t in found if isinstance(t, Transition) and t.served is not None}
    refusals = [o for o in found if isinstance(o, Refusal) and (o.request is None or id(o.request) not in served)]
    for a, state in c.actors:
        if isinstance(state.next, Ready) and not any(m.to == a for m in c.messages):
            refusals.append(
                Refusal(RuleName.RCV, a, f"{a} at {state.next}", f"⟨{a} ⇐ v⟩ ∈ μ", f"no message for {a} in μ")
            )
    unique: dict[str, Refusal] = {}
    for refusal in refusals:
        unique.setdefault(str(refusal), refusal)
    return list(unique.values())


def is_safe(system: System, c: Configuration) -> bool:
    """Def 3.10: terminal, or some rule applies."""
    return c.is_terminal() or bool(successors(system, c))


OWN_STEPS = {
    "bigactor": frozenset({RuleName.FUN, RuleName.REQ}),
    "actor": frozenset({RuleName.FUN}),
}
"""Per semantics, the rules whose steps are a bigActor's own: independent of every step
of every other bigActor and of the serving of any request, never disabled by one, and
followed by no step that depends on them but the bigActor's next.  ⟨fun⟩ reads and
writes α(a) alone (the host language reads nothing else, Fig 3.13 and Fig 3.6); ⟨req⟩
of Fig 3.13 also appends (a, r) to η, which only the serving of a request removes from
(another one: r is new), whatever its order, and its arguments are evaluated in a's E
alone — which makes two requests of two bigActors commute up to the order of η: they
are independent only where η is a multiset (``eta_as_multiset``; a monitor that reads
the order sees every ⟨req⟩).  ⟨rcv⟩ is one only where no message for a can arrive
before it (``receives_alone``: one that arrives later is another choice for a).  A step
of a that another rule reads is not among them: ⟨new⟩ and ⟨nil⟩ (HOSTED_AT reads who is hosted, ⟨snd⟩
who is alive), and every rule of §5.5 (⟨rcv_obs⟩ writes α(a) while a's program runs on).
The partial-order reduction (checker/engine/partial_order.py) rests on this."""


class BigActorSystem:
    """A spec's configurations and the rules of its semantics as a
    :class:`~semantics.transitions.Model`, from its initial configuration or from
    ``start`` (where a REPL session stands)."""

    def __init__(self, system: System, start: Configuration | None = None, *, eta_as_multiset: bool = True) -> None:
        self.system = system
        self.start = start
        self.eta_as_multiset = eta_as_multiset and not self.reads_request_order
        """Whether an explorer may key configurations by η as a multiset
        (without_request_order): asked for, and no rule reads η's order."""

    def initial(self) -> Configuration:
        return self.system.initial() if self.start is None else self.start

    def initial_states(self) -> list[Configuration]:
        """Where executions start: ``start``, or every initial configuration of the spec
        (one per member of its families)."""
        return [self.start] if self.start is not None else list(self.system.initial_configurations())

    def transitions(self, c: Configuration) -> list[Transition]:
        return successors(self.system, c)

    def explain(self, c: Configuration) -> list[Refusal]:
        return explain(self.system, c)

    def is_terminal(self, c: Configuration) -> bool:
        return c.is_terminal()

    @property
    def reads_request_order(self) -> bool:
        """Whether a rule reads the order of η: none of Fig 3.13 does; Eq 5.6's
        ⟨rcv_obs⟩ does under the reading ``rcv-obs = oldest`` (a's oldest READY)."""
        return self.system.readings["rcv-obs"] == "oldest"

    def without_request_order(self, c: Configuration) -> Configuration:
        """c with η in a canonical order: what the explorer keys a state by when nothing
        reads that order (see reads_request_order; Def 3.4's FCFS does too)."""
        if len(c.requests) < 2:
            return c
        ordered = tuple(sorted(c.requests, key=Request.key))
        return c if ordered == c.requests else c.replace(requests=ordered)

    def properties(self) -> tuple[StateProperty[Configuration], ...]:
        """The spec's invariants (``invariant NAME = e;``)."""
        return tuple(StateProperty(i.name, i.check, i.sees) for i in self.system.invariants)

    def receives_alone(self, c: Configuration, a: str) -> bool:
        """Whether a's ⟨rcv⟩ steps at c, all of them, are its own (see OWN_STEPS): no
        message for a can join μ before a takes one — no request of η whose serving
        writes one (an observation of a's, a send to a) and no other bigActor that may
        still send (a send in its program, the behaviours it calls, the bigActors it
        creates).  Then ⟨rcv⟩ commutes with every other step (it takes one message for
        a and writes α(a)), and the messages it chooses among are all there already."""
        if self.system.semantics not in OWN_STEPS:
            return False
        for r in c.requests:
            if (r.actor == a and isinstance(r.command, ObserveRequest)) or (
                isinstance(r.command, SendRequest) and r.command.to == a
            ):
                return False
        return not any(
            isinstance(stmt, Send)
            for b, state in c.actors
            if b != a
            for stmt in statements(self.system, state.continuation, children=True)
        )

    @property
    def own_steps(self) -> frozenset[RuleName]:
        """The rules whose steps are a bigActor's own (see OWN_STEPS)."""
        own = OWN_STEPS.get(self.system.semantics, frozenset())
        return own if self.eta_as_multiset else own - {RuleName.REQ}


def project_bigraphs(execution: Path[Configuration]) -> tuple[list[Bigraph], list[str]]:
    """Eqs 3.4–3.5, ``project_Bg``: the bigraph trace ``B0 —r0→ B1 —r1→ …`` of the
    reactions the ⟨ctr⟩ steps perform (the rules by their uses, ``MOVE_HOST_TO(street1)``)."""
    bigraphs = [execution.start.bigraph]
    reactions = []
    for t in execution.steps:
        if t.rule is RuleName.CTR:
            bigraphs.append(t.target.bigraph)
            reactions.append(t.label.parts[0])
    return bigraphs, reactions


def actor_trace(execution: Path[Configuration]) -> Path[ActorConfiguration]:
    """Eqs 3.6–3.7, ``project_Act``: the actor trace ``c0^a —λ0^a→ c1^a …``.  Each
    configuration is ``⟨α | μ⟩`` with the messages an ⟨obs⟩ put in μ removed; req, ctr,
    obs and mgrt go, and so does every rcv of such a message; fun, new, snd, rcv and nil
    stay.  (When a sent message equals a pending observation for the same bigActor, the
    observation is taken to be the one received.)"""
    observations: Counter = Counter()  # the messages in μ that ⟨obs⟩ steps put there

    def actor_part(c: Configuration) -> ActorConfiguration:
        hidden = Counter(observations)
        kept = []
        for m in c.messages:
            if hidden[m.key()]:
                hidden[m.key()] -= 1
                continue
            kept.append(m)
        return ActorConfiguration.of(dict(c.actors), kept)

    start = actor_part(execution.start)
    steps: list[Transition[ActorConfiguration]] = []
    for t in execution.steps:
        rule = t.rule
        if rule is RuleName.OBS:
            observations[t.message.key()] += 1
            continue
        if rule in (RuleName.REQ, RuleName.CTR, RuleName.MGRT):
            continue
        if rule is RuleName.RCV and observations[t.message.key()]:
            observations[t.message.key()] -= 1
            continue
        steps.append(Transition(t.label, actor_part(t.target), t.event, output=t.output, message=t.message))
    return Path(start, tuple(steps))


def project_actors(execution: Path[Configuration]) -> list[Label]:
    """The labels of the actor trace (:func:`actor_trace`)."""
    return actor_trace(execution).labels
