"""Values of the host language ``e_λ``: what environments hold and messages carry.

Atoms, integers, booleans, strings, lists, tuples, maps, node names, actor names,
control names, and observed bigraphs.  All are immutable and hashable, and each has a
canonical text (:func:`canonical`) that is the same in every process, so that
configurations holding them have stable fingerprints.  :func:`to_json` and
:func:`from_json` give the form traces use (TRACE_FORMAT.md): a bigraph is
``{"bigraph": "<term>"}``.

    >>> print(show(ListV((Atom("ok"), 3, "Nina"))))
    ['ok, 3, "Nina"]
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass

from semantics.bigraphs.bigraph import Bigraph
from semantics.bigraphs.signature import Signature


@dataclass(frozen=True, order=True)
class Atom:
    """``'name``: a symbol, equal only to itself."""

    name: str


@dataclass(frozen=True, order=True)
class NodeName:
    """The name of a node of the bigraph."""

    name: str


@dataclass(frozen=True, order=True)
class ActorName:
    """The address of a bigActor."""

    name: str


@dataclass(frozen=True, order=True)
class ControlName:
    """A control, e.g. the ``Uav`` of ``nodes(obs, Uav)``."""

    name: str


@dataclass(frozen=True)
class ListV:
    items: tuple[Value, ...]


@dataclass(frozen=True)
class TupleV:
    items: tuple[Value, ...]


@dataclass(frozen=True)
class MapV:
    """A map with its entries sorted by canonical key, so equal maps are equal values."""

    entries: tuple[tuple[Value, Value], ...]

    @classmethod
    def of(cls, pairs) -> MapV:
        table = {}
        for key, value in pairs:
            table[canonical(key)] = (key, value)
        return cls(tuple(table[k] for k in sorted(table)))

    def get(self, key: Value) -> Value | None:
        wanted = canonical(key)
        for k, v in self.entries:
            if canonical(k) == wanted:
                return v
        return None


Value = bool | int | str | Atom | NodeName | ActorName | ControlName | ListV | TupleV | MapV | Bigraph


def canonical(value: Value) -> str:
    """A text that identifies the value, stable across processes."""
    # a bigraph first: every observation is one, and a trace checks one at each ⟨obs⟩
    if isinstance(value, Bigraph):
        return f"bigraph:{value.fingerprint()}"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, Atom):
        return f"'{value.name}"
    if isinstance(value, NodeName):
        return f"node:{value.name}"
    if isinstance(value, ActorName):
        return f"actor:{value.name}"
    if isinstance(value, ControlName):
        return f"control:{value.name}"
    if isinstance(value, ListV):
        return "[" + ",".join(canonical(v) for v in value.items) + "]"
    if isinstance(value, TupleV):
        return "(" + ",".join(canonical(v) for v in value.items) + ")"
    if isinstance(value, MapV):
        return "{" + ",".join(f"{canonical(k)}:{canonical(v)}" for k, v in value.entries) + "}"
    raise TypeError(f"not a value: {value!r}")


def show(value: Value) -> str:
    """The value as a user reads it (bigraphs as terms, names bare)."""
    if isinstance(value, Bigraph):  # first, as in canonical
        return str(value)
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)
    if isinstance(value, Atom):
        return f"'{value.name}"
    if isinstance(value, (NodeName, ActorName, ControlName)):
        return value.name
    if isinstance(value, ListV):
        return "[" + ", ".join(show(v) for v in value.items) + "]"
    if isinstance(value, TupleV):
        return "(" + ", ".join(show(v) for v in value.items) + ")"
    if isinstance(value, MapV):
        return "{" + ", ".join(f"{show(k)}: {show(v)}" for k, v in value.entries) + "}"
    raise TypeError(f"not a value: {value!r}")


def type_name(value: Value) -> str:
    """What kind of value it is, for error messages."""
    kinds = [
        (bool, "a boolean"),
        (int, "a number"),
        (str, "a string"),
        (Atom, "an atom"),
        (NodeName, "a node name"),
        (ActorName, "an actor name"),
        (ControlName, "a control"),
        (ListV, "a list"),
        (TupleV, "a tuple"),
        (MapV, "a map"),
        (Bigraph, "a bigraph"),
    ]
    for kind, name in kinds:
        if isinstance(value, kind):
            return name
    return type(value).__name__


def to_json(value: Value):
    """The JSON form of a value, as traces carry it."""
    if isinstance(value, Bigraph):  # first, as in canonical
        return {"bigraph": str(value)}
    if isinstance(value, (bool, int, str)):
        return value
    if isinstance(value, Atom):
        return {"atom": value.name}
    if isinstance(value, NodeName):
        return {"node": value.name}
    if isinstance(value, ActorName):
        return {"actor": value.name}
    if isinstance(value, ControlName):
        return {"control": value.name}
    if isinstance(value, ListV):
        return [to_json(v) for v in value.items]
    if isinstance(value, TupleV):
        return {"tuple": [to_json(v) for v in value.items]}
    if isinstance(value, MapV):
        return {"map": [[to_json(k), to_json(v)] for k, v in value.entries]}
    raise TypeError(f"not a value: {value!r}")


def from_json(data, signature: Signature) -> Value:
    """The value a trace's JSON denotes; bigraph terms read with ``signature``.

    Raises ValueError for JSON that is no value's form."""
    from semantics.bigraphs.terms import parse_term

    if isinstance(data, (bool, int, str)):
        return data
    if isinstance(data, list):
        return ListV(tuple(from_json(d, signature) for d in data))
    if isinstance(data, dict) and len(data) == 1:
        ((kind, inner),) = data.items()
        if kind == "bigraph" and isinstance(inner, str):
            return parse_term(inner, signature, source="<trace value>")
        simple: dict[str, Callable[[str], Value]] = {
            "atom": Atom,
            "node": NodeName,
            "actor": ActorName,
            "control": ControlName,
        }
        if kind in simple and isinstance(inner, str):
            return simple[kind](inner)
        if kind == "tuple" and isinstance(inner, list):
            return TupleV(tuple(from_json(d, signature) for d in inner))
        if kind == "map" and isinstance(inner, list):
            return MapV.of((from_json(k, signature), from_json(v, signature)) for k, v in inner)
    raise ValueError(f"not a value: {json.dumps(data)}")
