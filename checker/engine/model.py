"""The transition systems the explorer runs on: a BigActor system (Fig 3.13 or Fig 3.6,
via :func:`semantics.bigactors.executions.successors`), or a plain bigraphical reactive system
read from a BGM file (Def 2.5: every occurrence of every rule is a reaction)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from semantics.bigraphs.bigraph import Bigraph
from semantics.bigactors.configuration import Configuration
from semantics.bigraphs.decomposition import react
from semantics.errors import RuleError
from semantics.bigactors.executions import explain, successors
from semantics.bigraphs.matching import occurrences
from semantics.bigraphs.bgm import Model
from semantics.bigraphs.rules import Rule
from semantics.bigactors.system import System
from semantics.transitions import Refusal


class TransitionSystem:
    system: Any

    def initial(self) -> Any:
        raise NotImplementedError

    def transitions(self, state) -> list:
        raise NotImplementedError

    def is_terminal(self, state) -> bool:
        raise NotImplementedError

    def explain(self, state) -> list[Refusal]:
        return []


class BigActorSystem(TransitionSystem):
    """A spec's configurations and the rules of its semantics, from its initial
    configuration or from ``start`` (where a REPL session stands)."""

    def __init__(self, system: System, start: Configuration | None = None) -> None:
        self.system = system
        self.start = start

    def initial(self) -> Configuration:
        return self.system.initial() if self.start is None else self.start

    def transitions(self, c: Configuration) -> list:
        return successors(self.system, c)

    def is_terminal(self, c: Configuration) -> bool:
        return c.is_terminal()

    def explain(self, c: Configuration) -> list[Refusal]:
        return explain(self.system, c)


@dataclass(frozen=True)
class BrsLabel:
    rule: str
    actor: str = ""

    def __str__(self) -> str:
        return self.rule

    def ascii(self) -> str:
        return self.rule


@dataclass(frozen=True)
class Reaction:
    """One reaction of a BRS: the rule, the occurrence's index, the result."""

    label: BrsLabel
    target: Bigraph
    event: dict = field(compare=False)
    served: None = None


class ReactiveSystem(TransitionSystem):
    """Def 2.5, ``Bg(K, R)`` from a model file: the agent, and every reaction of every
    rule (the rules without parameters; D2 against each state)."""

    def __init__(self, model: Model) -> None:
        if model.agent is None:
            raise ValueError(f"{model.source} has no model term to start from")
        self.system = model

    def initial(self) -> Bigraph:
        return self.system.agent

    def rules(self, b: Bigraph) -> list[Rule]:
        return [self.system.use(t.name, (), b, None) for t in self.system.templates if not t.parameters and not t.uses_host]

    def transitions(self, b: Bigraph) -> list[Reaction]:
        found = []
        seen = set()
        for rule in self.rules(b):
            for k, occurrence in enumerate(occurrences(b, rule.redex, rule.literal)):
                try:
                    after = react(b, rule, occurrence)
                except RuleError:
                    continue
                # every decomposition is a reaction; the state graph keeps one edge per result
                key = (rule.name, after)
                if key in seen:
                    continue
                seen.add(key)
                found.append(Reaction(BrsLabel(rule.name), after, {"rule": rule.name, "match": k}))
        return found

    def is_terminal(self, b: Bigraph) -> bool:
        return True  # a BRS state where no rule applies is terminal (BigMC's terminal())
