"""Partial-order reduction: stateful ample sets (Peled 1993; Clarke, Grumberg and
Peled, *Model Checking*, ch. 10), over the steps that are a bigActor's own.

Interleavings of independent steps reach the same configurations; the reduction
explores one of them.  A state is expanded by one step t alone when

* **C0, C1** — t is a bigActor's own step (``model.own_steps``: ⟨fun⟩, and ⟨req⟩ of Fig
  3.13; see semantics.bigactors.executions.OWN_STEPS) and the only step of that
  bigActor's program enabled: it commutes with every step of every other bigActor and
  with the serving of any request, none of them disables it, and no step that depends
  on it can be taken before it.  Or the state is expanded by every ⟨rcv⟩ of one
  bigActor, where no message for it can arrive first (``model.receives_alone``): the
  choices among the messages there are all its choices;
* **C2** — no monitor and no state property sees it (``Monitor.sees``,
  ``StateProperty.sees``): it changes nothing the property reads;
* **C3** — it leads to a state not reached before (the explorer checks this; otherwise
  the state is expanded fully): every cycle of the reduced space has a fully expanded
  state, so no step is put off forever.

What is kept: every reachable stuck and terminal configuration, at its distance from
the start (a path to a dead end is a reordering of the same steps); whether any
monitor or state property is broken; the cycles (``terminates``).  What is not: the
number of states, and the length of a shortest counterexample to a monitor or an
invariant, which the invisible steps taken first can make longer.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from checker.engine.monitors import Monitor
from semantics.transitions import Model, RuleName, StateProperty, Transition


class AmpleSets:
    """Chooses, at each configuration, the steps to expand it by (or none: all)."""

    def __init__(self, model: Model, monitors: Sequence[Monitor], properties: Sequence[StateProperty]) -> None:
        self.own: frozenset[RuleName] = getattr(model, "own_steps", frozenset())
        self.receives_alone: Callable[[Any, str], bool] = getattr(model, "receives_alone", lambda c, a: False)
        self.monitors = monitors
        self.properties = properties

    @property
    def applies(self) -> bool:
        """Whether the model has steps that are a bigActor's own."""
        return bool(self.own)

    def steps(self, c: Any, steps: Sequence[Transition]) -> list[Transition]:
        """The steps of ``steps`` meeting C0–C2, or none: expand fully."""
        program: dict[str, list[Transition]] = {}
        for t in steps:
            if t.served is None:  # a step of a program, not the serving of a request
                program.setdefault(t.label.actor, []).append(t)
        for a, mine in program.items():
            if any(self._visible(c, t) for t in mine):
                continue
            if len(mine) == 1 and mine[0].rule in self.own:
                return mine
            if all(t.rule is RuleName.RCV for t in mine) and self.receives_alone(c, a):
                return mine
        return []

    def _visible(self, c: Any, t: Transition) -> bool:
        return any(m.sees(c, t) for m in self.monitors) or any(p.sees(t) for p in self.properties)
