"""A stepping session: the tree of the configurations a user has visited.

Every configuration reached by hand (``step``), by a scheduler (``run``) or by replaying
a trace (``load``) becomes a node of the tree, numbered in the order it was first
reached (#0 is the initial configuration).  Going back and taking another branch adds a
sibling; nothing visited is ever dropped, so ``goto`` can return anywhere and ``save``
writes the execution (Def 3.3) from #0 to any node.


    >>> from specs.language import load_spec
    >>> from semantics.bigactors.executions import successors
    >>> system = load_spec("paper_examples/ex3_5_app2_social2.bas")
    >>> session = Session(system)
    >>> visit = session.take(successors(system, system.initial())[0])
    >>> session.here, session.depth(), str(session.back(1).number)
    (1, 1, '0')
"""

from __future__ import annotations

from dataclasses import dataclass, field

from semantics.bigactors.configuration import Configuration
from semantics.bigactors.executions import successors
from semantics.bigactors.system import System
from semantics.transitions import Path, Transition


@dataclass
class Visit:
    """A node of the tree: a configuration and the step that first led to it."""

    number: int
    configuration: Configuration
    parent: int | None = None
    step: Transition | None = None
    children: list[int] = field(default_factory=list)
    last_child: int | None = None
    """The child most recently gone to from here: where ``forward`` goes."""


class Session:
    def __init__(self, system: System) -> None:
        self.system = system
        self.visits: list[Visit] = [Visit(0, system.initial())]
        self.here = 0
        self._enabled: tuple[int, list[Transition]] | None = None

    @property
    def current(self) -> Visit:
        return self.visits[self.here]

    @property
    def configuration(self) -> Configuration:
        return self.current.configuration

    def enabled(self) -> list[Transition]:
        """The enabled transitions here, in :func:`successors`' order (computed once per node)."""
        if self._enabled is None or self._enabled[0] != self.here:
            self._enabled = (self.here, successors(self.system, self.configuration))
        return self._enabled[1]

    def child_by(self, t: Transition) -> Visit | None:
        """The child of here reached by the same instance (same event, same target)."""
        for k in self.current.children:
            step = self.visits[k].step
            if step is not None and step.event == t.event and step.target == t.target:
                return self.visits[k]
        return None

    def take(self, t: Transition) -> Visit:
        """Take an enabled transition: go to the child it leads to, made if new."""
        found = self.child_by(t)
        if found is None:
            found = Visit(len(self.visits), t.target, self.here, t)
            self.visits.append(found)
            self.current.children.append(found.number)
        self.current.last_child = found.number
        self.here = found.number
        return found

    def goto(self, number: int) -> Visit:
        if not 0 <= number < len(self.visits):
            raise IndexError(f"#{number}: no such configuration (visited: #0 to #{len(self.visits) - 1})")
        self.here = number
        return self.current

    def back(self, k: int = 1) -> Visit:
        for _ in range(k):
            if self.current.parent is None:
                break
            self.here = self.current.parent
        return self.current

    def forward(self) -> Visit | None:
        nxt = self.current.last_child
        if nxt is None:
            return None
        self.here = nxt
        return self.current

    def path(self, number: int | None = None) -> list[Transition]:
        """The steps from #0 to a node (here by default)."""
        visit = self.visits[self.here if number is None else number]
        steps = []
        while visit.step is not None:
            steps.append(visit.step)
            visit = self.visits[visit.parent]
        return steps[::-1]

    def execution(self) -> Path:
        return Path(self.visits[0].configuration, tuple(self.path()))

    def depth(self, number: int | None = None) -> int:
        return len(self.path(number))
