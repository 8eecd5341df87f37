"""Signatures: the kinds of nodes a bigraph may have (thesis §2.1, Def 2.1).

A signature ``K = {Control : arity}`` assigns each control a number of ports.  Following
BigMC (D1), a control is also *active* or *passive*: no reaction happens inside a passive
node.

    >>> K = Signature.of(Street=1, Smart=1, Building=0)
    >>> K["Street"].arity
    1
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass

from semantics.errors import BigraphError

NAME_PATTERN = r"(?:[A-Za-z_][A-Za-z0-9_']*|[0-9]+[A-Za-z_][A-Za-z0-9_']*)"
"""Identifiers of controls, node ids and link names.

Fig 4.14 allows ``[a-zA-Z][a-zA-Z0-9]*``; the corpus also uses ``_`` (the BARS form
``id_Control``) and names that start with a digit (``3G`` in Fig 4.18), so those are
accepted too.  A name made of digits only is not a name (it would read as a number).
"""

_NAME = re.compile(NAME_PATTERN + r"\Z")


def is_name(text: str) -> bool:
    """Whether ``text`` can be written as a control, node id or link name in a term."""
    return bool(_NAME.match(text))


@dataclass(frozen=True, order=True)
class Control:
    """A kind of node: its name, its arity (number of ports) and whether it is active."""

    name: str
    arity: int
    active: bool = True

    def __post_init__(self) -> None:
        if not is_name(self.name):
            raise BigraphError(f"control name {self.name!r} is not a valid name")
        if self.arity < 0:
            raise BigraphError(f"control {self.name} has negative arity {self.arity}")


class Signature(Mapping[str, Control]):
    """An immutable map from control names to controls."""

    __slots__ = ("_controls", "_hash")

    def __init__(self, controls: Iterable[Control] = ()) -> None:
        table: dict[str, Control] = {}
        for control in controls:
            known = table.get(control.name)
            if known is not None and known != control:
                raise BigraphError(
                    f"control {control.name} declared twice: as {describe(known)} and as {describe(control)}"
                )
            table[control.name] = control
        self._controls = dict(sorted(table.items()))
        self._hash = hash(tuple(self._controls.values()))

    @classmethod
    def of(cls, **arities: int) -> Signature:
        """A signature of active controls, e.g. ``Signature.of(Street=1, Smart=1)``."""
        return cls(Control(name, arity) for name, arity in arities.items())

    def __getitem__(self, name: str) -> Control:
        return self._controls[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self._controls)

    def __len__(self) -> int:
        return len(self._controls)

    def __hash__(self) -> int:
        return self._hash

    def __reduce__(self) -> tuple:
        # built again where it is unpickled: its hash is that process's (another hash seed)
        return (Signature, (tuple(self._controls.values()),))

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Signature):
            return NotImplemented
        return self._controls == other._controls

    def union(self, other: Signature) -> Signature:
        """Both signatures' controls; a control in both must be declared alike."""
        return Signature([*self.values(), *other.values()])

    def __repr__(self) -> str:
        return "Signature(" + ", ".join(describe(c) for c in self.values()) + ")"


def describe(control: Control) -> str:
    """``Street : 1`` or ``Pax : 1 (passive)``, as in a BigMC declaration."""
    kind = "" if control.active else " (passive)"
    return f"{control.name} : {control.arity}{kind}"
