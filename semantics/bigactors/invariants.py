"""Invariants a spec states about configurations (``invariant NAME = e;``): boolean
expressions of the host language over the functions below, which read the
configuration ``⟨α | host | μ | η | B⟩``.

    observe(n, "Q")   [[Q]] at node n (a bigraph, or a list of bigActors for HOSTED_AT)
    env(a, "x")       the value of bigActor a's variable x
    alive(a)          a ∈ Dom(α)          host(a)   host(a), a node name
    pending()         |η|   pending(a): a's requests     messages(): |μ|   messages(a)
    terminal()        Def 3.9

    e.g.  invariant t1_somewhere = contains(observe(room, "CHILDREN(HOST)"), t1) || pending() > 0;

    >>> from specs.language import read_spec
    >>> system = read_spec('model "paper_examples/fig2_3_city.bgm"; invariant home = host(app2) == sp; '
    ...     'invariant away = host(app2) == street1; bigactor app2 hosted_at sp { control(MOVE_HOST_TO(street1)); }')
    >>> [invariant.check(system.initial()) for invariant in system.invariants]
    [None, 'away is false: (host(app2) == street1)']
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from functools import cached_property

from semantics.bigactors.behaviour import Apply, Expr, subterms
from semantics.bigactors.configuration import Configuration, Message, Request
from semantics.bigactors.host_language import BUILTINS, Builtin, EvalError, evaluate
from semantics.bigactors.values import ActorName, ListV, NodeName, Value, show, type_name
from semantics.bigraphs.queries import QueryUndefined, interpret, parse_query
from semantics.errors import Position
from semantics.transitions import NOTHING, Transition

CONFIGURATION_FUNCTIONS = {
    "observe": frozenset({2}),
    "env": frozenset({2}),
    "alive": frozenset({1}),
    "host": frozenset({1}),
    "pending": frozenset({0, 1}),
    "messages": frozenset({0, 1}),
    "terminal": frozenset({0}),
}
"""The functions an invariant may call besides the host language's, and their arities."""


@dataclass(frozen=True)
class Invariant:
    name: str
    expr: Expr
    position: Position | None = None

    @cached_property
    def functions(self) -> frozenset[str]:
        """The configuration functions the expression calls."""
        return frozenset(call.function for call in applications(self.expr) if call.function in CONFIGURATION_FUNCTIONS)

    def sees(self, t: Transition) -> bool:
        """Whether step t may change the invariant's value: it writes a part of the
        configuration one of its functions reads (``terminal()`` reads every part)."""
        w = t.footprint.writes
        writes = {
            "env": bool(w.actors),
            "alive": bool(w.actors),
            "host": bool(w.hosts),
            "observe": bool(w.places or w.links or w.hosts),
            "pending": bool(w.requests),
            "messages": bool(w.messages),
            "terminal": w != NOTHING,
        }
        return any(writes[f] for f in self.functions)

    def check(self, c: Configuration) -> str | None:
        """None if the invariant holds at c; else why not."""
        try:
            value = evaluate(self.expr, {}, "invariant", functions_at(c))
        except EvalError as e:
            return f"{self.name} has no value here: {e}"
        if value is not True:
            if value is False:
                return f"{self.name} is false: {self.expr}"
            return f"{self.name} is {type_name(value)}, {show(value)}, not a boolean"
        return None


def applications(node: object) -> Iterator[Apply]:
    """The function calls in an expression, at any depth."""
    return (n for n in subterms(node) if isinstance(n, Apply))


def _actor(value: Value, function: str) -> str:
    if not isinstance(value, ActorName):
        raise EvalError(f"{function}() needs a bigActor, got {type_name(value)} {show(value)}")
    return value.name


def functions_at(c: Configuration) -> dict[str, Builtin]:
    """The built-in functions, and those reading configuration c."""

    def observe(node, query):
        if not isinstance(node, NodeName) or node.name not in c.bigraph:
            raise EvalError(f"observe() needs a node of the bigraph, got {show(node)}")
        try:
            result = interpret(parse_query(query), c.bigraph, node.name, c.hosted)
        except QueryUndefined as e:
            raise EvalError(str(e)) from None
        return ListV(tuple(ActorName(a) for a in result)) if isinstance(result, tuple) else result

    def env(actor, var):
        a = _actor(actor, "env")
        state = c.actor(a)
        if state is None:
            raise EvalError(f"{a} is not alive")
        if var not in state.environment:
            raise EvalError(f"{a} has no variable {var}")
        return state.environment[var]

    def host(actor):
        h = c.host(_actor(actor, "host"))
        if h is None:
            raise EvalError(f"{show(actor)} has no host")
        return NodeName(h)

    def count(items: tuple[Request, ...] | tuple[Message, ...], field: str, actor: Value | None) -> int:
        return len(items) if actor is None else sum(1 for x in items if getattr(x, field) == _actor(actor, "count"))

    def pending(actor: Value | None = None) -> int:
        return count(c.requests, "actor", actor)

    def messages(actor: Value | None = None) -> int:
        return count(c.messages, "to", actor)

    table = dict(BUILTINS)
    table.update(
        {
            "observe": (CONFIGURATION_FUNCTIONS["observe"], observe),
            "env": (CONFIGURATION_FUNCTIONS["env"], env),
            "alive": (CONFIGURATION_FUNCTIONS["alive"], lambda a: c.actor(_actor(a, "alive")) is not None),
            "host": (CONFIGURATION_FUNCTIONS["host"], host),
            "pending": (CONFIGURATION_FUNCTIONS["pending"], pending),
            "messages": (CONFIGURATION_FUNCTIONS["messages"], messages),
            "terminal": (CONFIGURATION_FUNCTIONS["terminal"], c.is_terminal),
        }
    )
    return table
