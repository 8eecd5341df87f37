"""Frozen records made fast: a frozen dataclass whose ``__init__`` writes the new
instance's ``__dict__`` at once.

The dataclass's own ``__init__`` sets each field through ``object.__setattr__`` (it
must get past the ``__setattr__`` that refuses every change), which costs twice as much
as the object's dictionary being written: configurations, labels and transitions are
made at every step of every search and every event of a trace.  Everything else —
equality, hashing, the refusal to change, ``dataclasses.replace``, pickling — is the
dataclass's own, untouched.

    >>> from dataclasses import FrozenInstanceError, dataclass, field
    >>> @fast_init
    ... @dataclass(frozen=True)
    ... class Point:
    ...     x: int
    ...     y: int = 0
    ...     seen: list = field(default_factory=list, compare=False)
    >>> Point(1), Point(1, 2) == Point(1, 2), Point(1).seen is not Point(1).seen
    (Point(x=1, y=0, seen=[]), True, True)
    >>> Point(1).x = 2
    Traceback (most recent call last):
    dataclasses.FrozenInstanceError: cannot assign to field 'x'
"""

from __future__ import annotations

import dataclasses
from typing import Any, TypeVar

T = TypeVar("T")

_FACTORY = object()
"""The default of a parameter whose field has a default factory: called if it is left out."""


def fast_init(cls: type[T]) -> type[T]:
    """``cls`` (a frozen dataclass with a ``__dict__``, every field an argument of
    ``__init__``, no ``__post_init__``) with the same ``__init__``, made faster."""
    fields = dataclasses.fields(cls)  # type: ignore[arg-type]
    if "__slots__" in cls.__dict__ or hasattr(cls, "__post_init__") or not all(f.init for f in fields):
        raise TypeError(f"fast_init: {cls.__name__} is not a plain frozen dataclass")
    names: dict[str, Any] = {"_FACTORY": _FACTORY}
    parameters, made = [], []
    for f in fields:
        if f.default is not dataclasses.MISSING:
            names[f"_default_{f.name}"] = f.default
            parameters.append(f"{f.name}=_default_{f.name}")
        elif f.default_factory is not dataclasses.MISSING:
            names[f"_factory_{f.name}"] = f.default_factory
            parameters.append(f"{f.name}=_FACTORY")
            made.append(f"    if {f.name} is _FACTORY: {f.name} = _factory_{f.name}()")
        else:
            parameters.append(f.name)
    written = [f"    d[{f.name!r}] = {f.name}" for f in fields]
    source = "\n".join([f"def __init__(self, {', '.join(parameters)}):", *made, "    d = self.__dict__", *written])
    exec(source, names)  # as dataclasses itself makes __init__: from the fields' text
    init = names["__init__"]
    init.__qualname__ = f"{cls.__qualname__}.__init__"
    init.__doc__ = cls.__init__.__doc__
    cls.__init__ = init  # type: ignore[method-assign]
    return cls
