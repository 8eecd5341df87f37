"""Partial-order reduction: stateful ample sets (Peled 1993; Clarke, Grumberg and
Peled, *Model Checking*, ch. 10), over the steps that are a bigActor's own.

Interleavings of independent steps reach the same configurations; the reduction
explores one of them.  A state is expanded by one step t alone when

* **C0, C1** — t is a bigActor's own step (``model.own_steps``: ⟨fun⟩, and ⟨req⟩ of Fig
  3.13; see semantics.bigactors.executions.OWN_STEPS) and the only step of that
  bigActor's program enabled: it commutes with every step of every other bigActor and
  with the serving of any request, none of them disables it, and no step that depends
  on it can be taken before it;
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

from collections.abc import Sequence
from typing import Any

from checker.engine.monitors import Monitor
from semantics.transitions import Model, RuleName, StateProperty, Transition


class AmpleSets:
    """Chooses, at each configuration, the one step to expand it by (or none)."""

    def __init__(self, model: Model, monitors: Sequence[Monitor], properties: Sequence[StateProperty]) -> None:
        self.own: frozenset[RuleName] = getattr(model, "own_steps", frozenset())
        self.monitors = monitors
        self.properties = properties

    @property
    def applies(self) -> bool:
        """Whether the model has steps that are a bigActor's own."""
        return bool(self.own)

    def step(self, c: Any, steps: Sequence[Transition]) -> Transition | None:
        """A step t of ``steps`` meeting C0–C2, or None: expand fully."""
        program: dict[str, list[Transition]] = {}
        for t in steps:
            if t.served is None:  # a step of a program, not the serving of a request
                program.setdefault(t.label.actor, []).append(t)
        for mine in program.values():
            if len(mine) == 1 and mine[0].rule in self.own and not self._visible(c, mine[0]):
                return mine[0]
        return None

    def _visible(self, c: Any, t: Transition) -> bool:
        return any(m.sees(c, t) for m in self.monitors) or any(p.sees(t) for p in self.properties)
