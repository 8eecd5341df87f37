"""Executions (Def 3.3) and their projections (Eqs 3.4–3.7), over whichever semantics
the system chooses: Fig 3.13 (``bigactor``), Fig 3.6 (``actor``) or the seven rules of
§5.5 (``logical-space``).

:func:`successors` and :func:`explain` are the interface every tool uses: the
explorer, the REPL, ``run`` and the trace checker.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterator
from dataclasses import dataclass

from semantics.bigactors import actor_rules as actor
from semantics.bigactors import rules as bigactor
from semantics.logical_space import rules as logical_space
from semantics.bigactors.behaviour import Ready
from semantics.bigraphs.bigraph import Bigraph
from semantics.bigactors.configuration import Configuration
from semantics.bigactors.system import System
from semantics.transitions import Label, Refusal, Transition


def rules(system: System) -> tuple:
    return {"bigactor": bigactor.RULES, "actor": actor.RULES, "logical-space": logical_space.RULES}[system.semantics]


def outcomes(system: System, c: Configuration) -> Iterator[Transition | Refusal]:
    for rule in rules(system):
        yield from rule(system, c)


def rule_named(system: System, name: str):
    """The rule of the system's semantics whose label is ``name`` (``ctr``…), or None."""
    return next((r for r in rules(system) if r.__name__ == name), None)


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
            refusals.append(Refusal("rcv", a, f"{a} at {state.next}", f"⟨{a} ⇐ v⟩ ∈ μ", f"no message for {a} in μ"))
    unique: dict[str, Refusal] = {}
    for refusal in refusals:
        unique.setdefault(str(refusal), refusal)
    return list(unique.values())


def is_safe(system: System, c: Configuration) -> bool:
    """Def 3.10: terminal, or some rule applies."""
    return c.is_terminal() or bool(successors(system, c))


@dataclass(frozen=True)
class Execution:
    """``c0 —λ0→ c1 —λ1→ …`` (Def 3.3)."""

    start: Configuration
    steps: tuple[Transition, ...] = ()

    @property
    def configurations(self) -> list[Configuration]:
        return [self.start, *(t.target for t in self.steps)]

    @property
    def labels(self) -> list[Label]:
        return [t.label for t in self.steps]

    @property
    def last(self) -> Configuration:
        return self.steps[-1].target if self.steps else self.start


def project_bigraphs(execution: Execution) -> tuple[list[Bigraph], list[str]]:
    """Eqs 3.4–3.5, ``project_Bg``: the bigraph trace ``B0 —r0→ B1 —r1→ …`` of the
    reactions the ⟨ctr⟩ steps perform (the rules by their uses, ``MOVE_HOST_TO(street1)``)."""
    bigraphs = [execution.start.bigraph]
    reactions = []
    for t in execution.steps:
        if t.label.rule == "ctr":
            bigraphs.append(t.target.bigraph)
            reactions.append(t.label.parts[0])
    return bigraphs, reactions


def project_actors(execution: Execution) -> list[Label]:
    """Eqs 3.6–3.7, ``project_Act``: the actor trace's labels.  req, ctr, obs and mgrt
    go, and so does every rcv of a message an ⟨obs⟩ put in μ; fun, new, snd, rcv and
    nil stay.  (When a sent message equals a pending observation for the same
    bigActor, the observation is taken to be the one received.)"""
    observations: Counter = Counter()
    kept = []
    for t in execution.steps:
        rule = t.label.rule
        if rule == "obs":
            observations[t.message.key()] += 1
            continue
        if rule in ("req", "ctr", "mgrt"):
            continue
        if rule == "rcv":
            key = t.message.key()
            if observations[key]:
                observations[key] -= 1
                continue
        kept.append(t.label)
    return kept
