"""A bigraphical reactive system ``Bg(K, R)`` (Def 2.5) read from a BGM file, as a
:class:`~semantics.transitions.Model`: its agent, and every reaction of every rule
(the rules without parameters; D2 against each state).  BigMC explores these.

    >>> from semantics.bigraphs.bgm import read_model
    >>> brs = ReactiveSystem(read_model("%active A : 0; %active B : 0; %rule r A -> B; A | A;"))
    >>> [(str(t.label), str(t.target)) for t in brs.transitions(brs.initial())]
    [('r', 'A | B')]
"""

from __future__ import annotations

from semantics.bigraphs.bgm import Model
from semantics.bigraphs.bigraph import Bigraph
from semantics.bigraphs.reactions import reactions
from semantics.bigraphs.rules import Rule
from semantics.errors import RuleError
from semantics.transitions import Label, Refusal, RuleName, StateProperty, Transition


class ReactiveSystem:
    """``Bg(K, R)``: the model's agent and its reactions."""

    def __init__(self, model: Model) -> None:
        if model.agent is None:
            raise ValueError(f"{model.source} has no model term to start from")
        self.system = model
        self.agent: Bigraph = model.agent
        # the rules without parameters: read from the templates' terms once, not at every state
        self.templates = [t for t in model.templates if not t.parameters and not t.uses_host]
        self.labels = {t.name: Label(RuleName.REACT, "", (t.name,)) for t in self.templates}
        # the rules, for the names in use they were made for: without parameters, that is
        # all they depend on (D2; Model.use), and most states have the same names in use
        self._rules: tuple[frozenset[str], list[Rule]] | None = None
        self._events: dict[tuple[str, int], dict[str, object]] = {}  # read, never written

    def initial(self) -> Bigraph:
        return self.agent

    def initial_states(self) -> list[Bigraph]:
        return [self.agent]

    def rules(self, b: Bigraph) -> list[Rule]:
        in_use = self.system.names_in_use(b)
        if self._rules is None or self._rules[0] != in_use:
            self._rules = (in_use, [self.system.use(t.name, (), b, None) for t in self.templates])
        return self._rules[1]

    def transitions(self, b: Bigraph) -> list[Transition[Bigraph]]:
        found = []
        seen = set()
        for rule in self.rules(b):
            # explored once each: a BRS's states are its bigraphs, so nothing is met again
            for k, (reaction, after, footprint) in enumerate(reactions(b, rule, keep=False)):
                if isinstance(after, RuleError):
                    continue
                # every decomposition is a reaction; the state graph keeps one edge per result
                key = (rule.name, after)
                if key in seen:
                    continue
                seen.add(key)
                found.append(
                    Transition(
                        self.labels[rule.name],
                        after,
                        self._event(rule.name, k),
                        reaction=reaction,
                        footprint=footprint,
                    )
                )
        return found

    def _event(self, rule: str, match: int) -> dict[str, object]:
        found = self._events.get((rule, match))
        if found is None:
            found = self._events[(rule, match)] = {"rule": rule, "match": match}
        return found

    def explain(self, b: Bigraph) -> list[Refusal]:
        return []  # a reaction has no premise beyond its occurrence: nothing waits

    def is_terminal(self, b: Bigraph) -> bool:
        return True  # a BRS state where no rule applies is terminal (BigMC's terminal())

    def properties(self) -> tuple[StateProperty[Bigraph], ...]:
        """None per state: BigMC's ``%property`` lines may read the state a reaction came
        from (``$pred``), so they are decided over the explored graph
        (:mod:`checker.engine.bigmc_properties`)."""
        return ()
