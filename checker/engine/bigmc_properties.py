"""BigMC's ``%property`` lines, evaluated over an explored state space, so that BigMC
users can run their models unchanged (``bigactor explore model.bgm``).

    terminal()   no reaction applies            size()    the number of nodes
    empty()      no node                        matches(t)  t occurs in the state
    equal(t)     t occurs and covers the whole state
    $pred->f()   f at the state it was reached from (one check per incoming reaction;
                 at the initial state, which has none, such a property is not checked)

A property holds when it is true in every reachable state.


    >>> from semantics.bigraphs.bgm import read_model
    >>> from semantics.bigraphs.reactive_system import ReactiveSystem
    >>> from checker.engine.explore import explore
    >>> m = read_model("%active A : 0; %active B : 0; %rule r A -> B; A | A; %property none_left !matches(A);")
    >>> space = explore(ReactiveSystem(m), keep_edges=True)
    >>> space.states, check_properties(m, space)["none_left"].reason
    (3, '!matches(A) is false here')
"""

from __future__ import annotations

from checker.engine.explore import StateSpace, Violation
from semantics.bigraphs.bgm import Model
from semantics.bigraphs.bigraph import Bigraph
from semantics.bigraphs.matching import occurrences
from semantics.bigraphs.syntax import PBinary, PCall, PInt, PNot, PPred, PropertyDecl, format_property


class _Evaluation:
    def __init__(self, model: Model, space: StateSpace) -> None:
        self.model = model
        self.space = space
        self.terminal = set(space.terminal)
        self.patterns: dict[int, Bigraph] = {}

    def pattern(self, call: PCall) -> Bigraph:
        found = self.patterns.get(id(call))
        if found is None:
            built = self.model.reader().read(call.argument, any_site_labels=True, unwritten_links="any")
            found = self.patterns[id(call)] = built.bigraph
        return found

    def value(self, expr, state: int, pred: int | None):
        if isinstance(expr, PInt):
            return expr.value
        if isinstance(expr, PNot):
            return not self.value(expr.operand, state, pred)
        if isinstance(expr, PPred):
            if pred is None:
                raise _NoPredecessor
            return self.value(expr.call, pred, None)
        if isinstance(expr, PBinary):
            if expr.op == "||":
                return self.value(expr.left, state, pred) or self.value(expr.right, state, pred)
            if expr.op == "&&":
                return self.value(expr.left, state, pred) and self.value(expr.right, state, pred)
            left, right = self.value(expr.left, state, pred), self.value(expr.right, state, pred)
            return {
                "==": left == right,
                "!=": left != right,
                "<": left < right,
                "<=": left <= right,
                ">": left > right,
                ">=": left >= right,
            }[expr.op]
        b: Bigraph = self.space.configurations[state]
        name = expr.function
        if name == "terminal":
            return state in self.terminal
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


class _NoPredecessor(Exception):
    pass


def check_properties(model: Model, space: StateSpace) -> dict[str, Violation]:
    """The first state (in exploration order: shortest first) where each property is
    false, if any."""
    evaluation = _Evaluation(model, space)
    incoming: dict[int, list[int]] = {}
    for src, _, dst in space.edges:
        incoming.setdefault(dst, []).append(src)
    found: dict[str, Violation] = {}
    for prop in model.properties:
        for state in range(space.states):
            preds = incoming.get(state) or [None]
            if any(not _holds(evaluation, prop, state, p) for p in preds):
                found[prop.name] = Violation(state, f"{format_property(prop.expr)} is false here")
                break
    return found


def _holds(evaluation: _Evaluation, prop: PropertyDecl, state: int, pred: int | None) -> bool:
    try:
        return bool(evaluation.value(prop.expr, state, pred))
    except _NoPredecessor:
        return True
