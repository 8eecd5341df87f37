"""Evaluation of host-language expressions: ``E ⊢ e ⇓ v`` (the e_λ of Fig 3.12).

Deterministic and total on well-typed input; anything else raises :class:`EvalError`
saying which function got what, so that the ⟨fun⟩ or ⟨req⟩ premise that needs the
value is reported false with that reason.

Built-in functions, with the observation helpers the thesis's programs use
(``obs.contains(srv)``, ``obs.filter(isUav)``, ``uavs[0]``, ``tankers.isEmpty``):

    contains(c, x)  nodes(obs)  nodes(obs, Control)  control(obs, n)  parent(obs, n)
    size(c)  empty(c)  first(l)  rest(l)  last(l)  reverse(l)
    filter(l, x => p)  map(l, x => e)  any(l, x => p)  all(l, x => p)
    get(m, k)  put(m, k, v)  keys(m)  str(v)  kind(v)

    >>> from semantics.bigactors.values import ListV
    >>> bigger = Lambda("x", BinOp(">", Var("x"), Lit(1)))
    >>> evaluate(Apply("filter", (Var("xs"), bigger)), {"xs": ListV((1, 2, 3))}, "a")
    ListV(items=(2, 3))
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import TypeGuard

from semantics.bigactors.behaviour import (
    Apply,
    BinOp,
    Expr,
    Index,
    Lambda,
    ListE,
    Lit,
    MapE,
    Not,
    SelfName,
    TupleE,
    Var,
)
from semantics.bigactors.values import (
    ActorName,
    ControlName,
    ListV,
    MapV,
    NodeName,
    TupleV,
    Value,
    canonical,
    show,
    type_name,
)
from semantics.bigraphs.bigraph import Bigraph, Region


class EvalError(Exception):
    """An expression has no value: the message says why, with the values involved."""


Env = Mapping[str, Value]

Builtin = tuple[frozenset[int], Callable[..., Value] | None]
"""A function's accepted numbers of arguments, and its implementation (None for the
higher-order ones, which :func:`_apply` evaluates itself)."""

Functions = Mapping[str, Builtin]


def evaluate(expr: Expr, env: Env, me: str, functions: Functions | None = None) -> Value:
    """The value of ``expr`` in environment ``env``, for the bigActor ``me``; ``functions``
    replaces the built-in functions (the invariants of a spec add their own)."""
    functions = BUILTINS if functions is None else functions
    if isinstance(expr, Lit):
        return expr.value
    if isinstance(expr, Var):
        if expr.name not in env:
            raise EvalError(f"variable {expr.name} has no value yet")
        return env[expr.name]
    if isinstance(expr, SelfName):
        return ActorName(me)
    if isinstance(expr, ListE):
        return ListV(tuple(evaluate(e, env, me, functions) for e in expr.items))
    if isinstance(expr, TupleE):
        return TupleV(tuple(evaluate(e, env, me, functions) for e in expr.items))
    if isinstance(expr, MapE):
        return MapV.of((evaluate(k, env, me, functions), evaluate(v, env, me, functions)) for k, v in expr.pairs)
    if isinstance(expr, Not):
        return not _truth(evaluate(expr.operand, env, me, functions), "!")
    if isinstance(expr, BinOp):
        return _binary(expr, env, me, functions)
    if isinstance(expr, Index):
        return _index(evaluate(expr.target, env, me, functions), evaluate(expr.index, env, me, functions))
    if isinstance(expr, Apply):
        return _apply(expr, env, me, functions)
    if isinstance(expr, Lambda):
        raise EvalError(f"a function ({expr}) is not a value; pass it to filter, map, any or all")
    raise TypeError(expr)  # pragma: no cover


def _truth(value: Value, where: str) -> bool:
    if not isinstance(value, bool):
        raise EvalError(f"{where} needs a boolean, got {type_name(value)} {show(value)}")
    return value


def _binary(expr: BinOp, env: Env, me: str, functions: Functions) -> Value:
    op = expr.op
    if op in ("&&", "||"):
        first = _truth(evaluate(expr.left, env, me, functions), op)
        if (op == "&&" and not first) or (op == "||" and first):
            return first
        return _truth(evaluate(expr.right, env, me, functions), op)
    left, right = evaluate(expr.left, env, me, functions), evaluate(expr.right, env, me, functions)
    if op == "==":
        return canonical(left) == canonical(right)
    if op == "!=":
        return canonical(left) != canonical(right)
    if op == "::":
        if not isinstance(right, ListV):
            raise EvalError(f":: needs a list on its right, got {type_name(right)} {show(right)}")
        return ListV((left, *right.items))
    if op == "+":
        if isinstance(left, ListV) and isinstance(right, ListV):
            return ListV(left.items + right.items)
        if isinstance(left, str) and isinstance(right, str):
            return left + right
    if op in _ON_NUMBERS:
        if not (_is_int(left) and _is_int(right)):
            raise EvalError(f"{op} needs two numbers, got {show(left)} and {show(right)}")
        if op in ("/", "%") and right == 0:
            raise EvalError(f"{show(left)} {op} 0 has no value")
        return _ON_NUMBERS[op](left, right)
    raise EvalError(f"unknown operator {op}")  # pragma: no cover - the grammar has no other


_ON_NUMBERS: dict[str, Callable[[int, int], Value]] = {
    "+": lambda m, n: m + n,
    "-": lambda m, n: m - n,
    "*": lambda m, n: m * n,
    "/": lambda m, n: m // n,
    "%": lambda m, n: m % n,
    "<": lambda m, n: m < n,
    "<=": lambda m, n: m <= n,
    ">": lambda m, n: m > n,
    ">=": lambda m, n: m >= n,
}
"""The operators on two numbers (``/`` divides integers), applied once both operands are
checked to be numbers."""


def _is_int(value: Value) -> TypeGuard[int]:
    """A number: an int that is not a boolean (``true + 1`` has no value)."""
    return isinstance(value, int) and not isinstance(value, bool)


def _items(value: Value, function: str) -> tuple[Value, ...]:
    """The elements of a collection: a list, a tuple, or an observation's nodes."""
    if isinstance(value, (ListV, TupleV)):
        return value.items
    if isinstance(value, Bigraph):
        return tuple(NodeName(v) for v in sorted(value.nodes))
    if isinstance(value, MapV):
        return tuple(k for k, _ in value.entries)
    raise EvalError(f"{function}() needs a list or an observation, got {type_name(value)} {show(value)}")


def _index(target: Value, index: Value) -> Value:
    items = _items(target, "[ ]")
    if not _is_int(index):
        raise EvalError(f"an index must be a number, got {show(index)}")
    if not -len(items) <= index < len(items):
        raise EvalError(f"index {index} is outside {show(target)} ({len(items)} elements)")
    return items[index]


def _node(value: Value, function: str) -> str:
    if not isinstance(value, NodeName):
        raise EvalError(f"{function}() needs a node name, got {type_name(value)} {show(value)}")
    return value.name


def _observation(value: Value, function: str) -> Bigraph:
    if not isinstance(value, Bigraph):
        raise EvalError(f"{function}() needs an observation, got {type_name(value)} {show(value)}")
    return value


def _call(fn: Expr, env: Env, me: str, param: Value, function: str, functions: Functions) -> Value:
    if not isinstance(fn, Lambda):
        raise EvalError(f"{function}() takes a function x => … as its second argument")
    return evaluate(fn.body, {**env, fn.param: param}, me, functions)


def _apply(expr: Apply, env: Env, me: str, functions: Functions) -> Value:
    name, args = expr.function, expr.args
    spec = functions.get(name)
    if spec is None:
        raise EvalError(f"unknown function {name}()")  # pragma: no cover - checked when read
    arity, run = spec
    if len(args) not in arity:
        raise EvalError(f"{name}() takes {' or '.join(map(str, sorted(arity)))} arguments")
    if name in ("filter", "map", "any", "all"):
        items = _items(evaluate(args[0], env, me, functions), name)
        results = [_call(args[1], env, me, item, name, functions) for item in items]
        if name == "map":
            return ListV(tuple(results))
        truths = [_truth(r, f"{name}()'s function") for r in results]
        if name == "filter":
            return ListV(tuple(item for item, keep in zip(items, truths, strict=False) if keep))
        return any(truths) if name == "any" else all(truths)
    assert run is not None, f"{name}() has an implementation: only filter, map, any and all, evaluated above, have none"
    return run(*(evaluate(a, env, me, functions) for a in args))


def _contains(collection: Value, item: Value) -> bool:
    if isinstance(collection, Bigraph) and isinstance(item, NodeName):
        return item.name in collection
    if isinstance(collection, str) and isinstance(item, str):
        return item in collection
    wanted = canonical(item)
    return any(canonical(v) == wanted for v in _items(collection, "contains"))


def _nodes(observation: Value, control: Value | None = None) -> Value:
    b = _observation(observation, "nodes")
    if control is not None and not isinstance(control, ControlName):
        raise EvalError(f"nodes()'s second argument must be a control, got {show(control)}")
    return ListV(tuple(NodeName(v) for v in sorted(b.nodes) if control is None or b.control_name(v) == control.name))


def _control_of(observation: Value, node: Value) -> Value:
    b, v = _observation(observation, "control"), _node(node, "control")
    if v not in b:
        raise EvalError(f"node {v} is not in the observation {show(b)}")
    return ControlName(b.control_name(v))


def _parent_of(observation: Value, node: Value) -> Value:
    b, v = _observation(observation, "parent"), _node(node, "parent")
    if v not in b:
        raise EvalError(f"node {v} is not in the observation {show(b)}")
    p = b.parent(v)
    if isinstance(p, Region):
        raise EvalError(f"the parent of {v} is not in the observation (it is region {p.index})")
    return NodeName(p)


def _nonempty(value: Value, function: str) -> tuple[Value, ...]:
    items = _items(value, function)
    if not items:
        raise EvalError(f"{function}() of an empty collection, {show(value)}")
    return items


def _kind(value: Value) -> str:
    """What kind of value: Fig 6.16's ``case obs: Observation`` is
    ``case kind(m) == "observation"``."""
    if isinstance(value, Bigraph):
        return "observation"
    return type_name(value).split(" ", 1)[1].replace("node name", "node").replace("actor name", "actor")


def _map(value: Value, function: str) -> MapV:
    if not isinstance(value, MapV):
        raise EvalError(f"{function}() needs a map, got {type_name(value)} {show(value)}")
    return value


def _get(m: Value, key: Value) -> Value:
    found = _map(m, "get").get(key)
    if found is None:
        raise EvalError(f"{show(key)} is not a key of {show(m)}")
    return found


BUILTINS: dict[str, Builtin] = {
    "contains": (frozenset({2}), _contains),
    "nodes": (frozenset({1, 2}), _nodes),
    "control": (frozenset({2}), _control_of),
    "parent": (frozenset({2}), _parent_of),
    "size": (frozenset({1}), lambda c: len(c) if isinstance(c, str) else len(_items(c, "size"))),
    "empty": (frozenset({1}), lambda c: len(_items(c, "empty")) == 0),
    "first": (frozenset({1}), lambda l: _nonempty(l, "first")[0]),
    "last": (frozenset({1}), lambda l: _nonempty(l, "last")[-1]),
    "rest": (frozenset({1}), lambda l: ListV(_nonempty(l, "rest")[1:])),
    "reverse": (frozenset({1}), lambda l: ListV(tuple(reversed(_items(l, "reverse"))))),
    "filter": (frozenset({2}), None),
    "map": (frozenset({2}), None),
    "any": (frozenset({2}), None),
    "all": (frozenset({2}), None),
    "get": (frozenset({2}), _get),
    "put": (frozenset({3}), lambda m, k, v: MapV.of([*((a, b) for a, b in _map(m, "put").entries), (k, v)])),
    "keys": (frozenset({1}), lambda m: ListV(tuple(k for k, _ in _map(m, "keys").entries))),
    "str": (frozenset({1}), lambda v: v if isinstance(v, str) else show(v)),
    "kind": (frozenset({1}), lambda v: _kind(v)),
}
"""Name → (accepted numbers of arguments, implementation); the higher-order ones are
evaluated in :func:`_apply`."""
