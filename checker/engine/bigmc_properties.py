"""BigMC's ``%property`` lines, checked on the fly while a model is explored, so that
BigMC users can run their models unchanged (``bigactor explore model.bgm``).

    terminal()   no reaction applies            size()    the number of nodes
    empty()      no node                        matches(t)  t occurs in the state
    equal(t)     t occurs and covers the whole state
    $pred->f()   f at the state it was reached from (one check per incoming reaction;
                 at the initial state, which has none, such a property is not checked)

A property holds when it is true in every reachable state.  Each is checked as soon as
it can be decided — a property of the state alone when the state is expanded (its
reactions say whether it is ``terminal()``), a property that reads ``$pred`` at every
reaction — so breadth-first exploration stops at the first violation of the last
property still undecided, with a shortest execution to it (as BigMC's checker does).

    >>> from semantics.bigraphs.bgm import read_model
    >>> m = read_model("%active A : 0; %active B : 0; %rule r A -> B; A | A; %property some_a matches(A);")
    >>> space, (verdict,) = check_model(m)
    >>> verdict.verdict, verdict.reason, str(verdict.counterexample.last)
    ('violated', 'matches(A) is false here', 'B | B')
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from checker.engine.explore import ExpansionCheck, StateSpace, explore
from checker.engine.monitors import KEPT, Monitor, MonitorStep, refused
from checker.engine.properties import Verdict, verdicts
from semantics.bigraphs.bgm import Model
from semantics.bigraphs.bigraph import Bigraph
from semantics.bigraphs.matching import occurrences
from semantics.bigraphs.reactive_system import ReactiveSystem
from semantics.bigraphs.symmetry import NameRenamings, name_symmetries
from semantics.bigraphs.syntax import (
    PBinary,
    PCall,
    PInt,
    PNot,
    PPred,
    PropertyDecl,
    PropertyExpr,
    format_property,
)

_COMPARE: dict[str, Callable[[Any, Any], bool]] = {
    "==": lambda a, b: a == b,
    "!=": lambda a, b: a != b,
    "<": lambda a, b: a < b,
    "<=": lambda a, b: a <= b,
    ">": lambda a, b: a > b,
    ">=": lambda a, b: a >= b,
}


class _Evaluation:
    """The value of a property's expression at a state, its predecessor (if any) and a
    way to tell whether a state is terminal."""

    def __init__(self, model: Model) -> None:
        self.model = model
        self.patterns: dict[int, Bigraph] = {}

    def pattern(self, call: PCall) -> Bigraph:
        found = self.patterns.get(id(call))
        if found is None:
            built = self.model.reader().read(call.argument, any_site_labels=True, unwritten_links="any")
            found = self.patterns[id(call)] = built.bigraph
        return found

    def value(self, expr: PropertyExpr, b: Bigraph, pred: Bigraph | None, terminal: Callable[[Bigraph], bool]):
        if isinstance(expr, PInt):
            return expr.value
        if isinstance(expr, PNot):
            return not self.value(expr.operand, b, pred, terminal)
        if isinstance(expr, PPred):
            assert pred is not None, "a $pred property is checked at reactions only"
            return self.value(expr.call, pred, None, lambda _: False)  # pred has a reaction: to b
        if isinstance(expr, PBinary):
            if expr.op == "||":
                return self.value(expr.left, b, pred, terminal) or self.value(expr.right, b, pred, terminal)
            if expr.op == "&&":
                return self.value(expr.left, b, pred, terminal) and self.value(expr.right, b, pred, terminal)
            return _COMPARE[expr.op](
                self.value(expr.left, b, pred, terminal), self.value(expr.right, b, pred, terminal)
            )
        name = expr.function
        if name == "terminal":
            return terminal(b)
        if name == "size":
            return len(b)
        if name == "empty":
            return len(b) == 0
        pattern = self.pattern(expr)
        literal = frozenset(self.model.names) | frozenset(y for y in b.outer if b.points(y))
        found = occurrences(b, pattern, literal & pattern.outer)
        if name == "matches":
            return next(iter(found), None) is not None
        return any(len(o.image) == len(b) and not any(o.parameters) for o in found)  # equal


def _symmetries(model: Model, ts: ReactiveSystem, evaluation: _Evaluation) -> list[dict[str, str]]:
    """The renamings of the agent's names that are symmetries of the model and of its
    properties: none moves a name that a rule (its redex or reactum) or a property's
    pattern names (a declared name that none names is free to move, as any other)."""
    agent = ts.initial()
    read: set[str] = set()
    for rule in ts.rules(agent):
        read |= rule.redex.outer | rule.reactum.outer
    for prop in model.properties:
        read |= {
            y
            for call in _calls(prop.expr)
            if call.function in ("matches", "equal")
            for y in evaluation.pattern(call).outer
        }
    return name_symmetries(agent, frozenset(read))


def _calls(expr: PropertyExpr) -> list[PCall]:
    if isinstance(expr, PCall):
        return [expr]
    if isinstance(expr, PPred):
        return [expr.call]
    if isinstance(expr, PNot):
        return _calls(expr.operand)
    if isinstance(expr, PBinary):
        return _calls(expr.left) + _calls(expr.right)
    return []


def _reads_pred(expr: PropertyExpr) -> bool:
    if isinstance(expr, PPred):
        return True
    if isinstance(expr, PNot):
        return _reads_pred(expr.operand)
    if isinstance(expr, PBinary):
        return _reads_pred(expr.left) or _reads_pred(expr.right)
    return False


def _false_here(prop: PropertyDecl) -> str:
    return f"{format_property(prop.expr)} is false here"


class _AtReactions(Monitor):
    """A property that reads ``$pred``, checked at each reaction: at its target, with
    its source as the predecessor."""

    def __init__(self, prop: PropertyDecl, evaluation: _Evaluation, ts: ReactiveSystem) -> None:
        self.name = prop.name
        self.prop = prop
        self.evaluation = evaluation
        self.ts = ts

    def step(self, system, state, c, t) -> MonitorStep:
        def terminal(b: Bigraph) -> bool:  # only a property that asks pays for the target's reactions
            return not self.ts.transitions(b)

        if self.evaluation.value(self.prop.expr, t.target, c, terminal):
            return KEPT
        return refused(_false_here(self.prop))


def _at_expansion(prop: PropertyDecl, evaluation: _Evaluation) -> ExpansionCheck:
    """A property of the state alone, checked when it is expanded (its reactions known)."""

    def check(b: Bigraph, steps: int) -> str | None:
        return None if evaluation.value(prop.expr, b, None, lambda _: not steps) else _false_here(prop)

    return ExpansionCheck(prop.name, check)


def check_model(
    model: Model, *, stop_early: bool = True, symmetry: bool = False, **options
) -> tuple[StateSpace, list[Verdict]]:
    """Explore ``model`` (``options`` as :func:`~checker.engine.explore.explore`'s),
    checking every ``%property`` on the fly; a verdict per property, in order.
    ``symmetry``: one state per orbit of the renamings of names that map the agent
    onto itself and move no name a rule or a property reads
    (:mod:`semantics.bigraphs.symmetry`)."""
    ts = ReactiveSystem(model)
    evaluation = _Evaluation(model)
    if symmetry:
        options["symmetry"] = NameRenamings(_symmetries(model, ts, evaluation)[1:]).images()
    at_reactions = [_AtReactions(p, evaluation, ts) for p in model.properties if _reads_pred(p.expr)]
    at_expansion = [_at_expansion(p, evaluation) for p in model.properties if not _reads_pred(p.expr)]
    names = [p.name for p in model.properties]
    space = explore(
        ts,
        check=at_reactions,
        expansion_checks=at_expansion,
        goals=frozenset(names),
        stop_early=stop_early,
        **options,
    )
    return space, verdicts(space, names)
