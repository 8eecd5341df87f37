"""Scheduling disciplines for ``run``: restrictions of the transition relation, kept
by the monitors of :mod:`checker.engine.monitors`.

* ``any``: every interleaving the rules allow;
* ``fcfs``: Def 3.4 — a request is served only when it is the oldest pending request
  (the original runtime's scheduler read its mailbox in this order);
* ``fcfs-actor``: the weaker per-bigActor order;
* ``atomic-rw``: Def 3.13 — after an ⟨obs⟩ of a, no other bigActor's ⟨ctr⟩, ⟨mgrt⟩ or
  ⟨snd⟩ until a's next one.


    >>> from specs.language import load_spec
    >>> from semantics.bigactors.executions import successors
    >>> system = load_spec("paper_examples/ex3_5_app2_social2.bas")
    >>> c0 = system.initial()
    >>> str(SeededScheduler(system, 0, "fcfs").choose(c0, successors(system, c0)).label)
    '⟨req : app2, control(MOVE_HOST_TO(street1))⟩'
"""

from __future__ import annotations

import random
from collections.abc import Sequence

from checker.engine.choices import SCHEDULES
from checker.engine.monitors import SCHEDULE_MONITORS, Monitor
from semantics.bigactors.configuration import Configuration
from semantics.bigactors.system import System
from semantics.transitions import Transition


def schedule_monitor(schedule: str) -> Monitor | None:
    """The monitor that keeps a schedule (None for ``any``)."""
    if schedule == "any":
        return None
    if schedule not in SCHEDULE_MONITORS:
        raise ValueError(f"unknown schedule {schedule!r} (known: {', '.join(SCHEDULES)})")
    return SCHEDULE_MONITORS[schedule]()


class SeededScheduler:
    """Picks one of the transitions the schedule allows at random, the same way in every
    process for the same seed (the transitions come in a deterministic order)."""

    def __init__(self, system: System, seed: int, schedule: str = "any", history: Sequence[Transition] = ()) -> None:
        """``history``: the execution so far, from the initial configuration (a REPL runs
        from where its session stands); ValueError if it does not keep the schedule."""
        self.system = system
        self.random = random.Random(seed)
        self.monitor = schedule_monitor(schedule)
        self.state = None if self.monitor is None else self.monitor.start(system, system.initial())
        c = system.initial()
        for k, t in enumerate(history, 1):
            if self.monitor is not None:
                step = self.monitor.step(system, self.state, c, t)
                if not step.ok:
                    raise ValueError(f"step {k}, {t.label}, does not keep {schedule}: {step.reason}")
                self.state = step.state
            c = t.target

    def choose(self, c: Configuration, transitions: list[Transition]) -> Transition | None:
        if self.monitor is None:
            allowed = transitions
            states = [None] * len(allowed)
        else:
            steps = [self.monitor.step(self.system, self.state, c, t) for t in transitions]
            allowed = [t for t, s in zip(transitions, steps, strict=False) if s.ok]
            states = [s.state for s in steps if s.ok]
        if not allowed:
            return None
        k = self.random.randrange(len(allowed))
        self.state = states[k]
        return allowed[k]
