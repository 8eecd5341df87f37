"""Random simulation: one execution of a model, each step chosen among the enabled ones
(by a seeded scheduler, so that a seed always takes the same steps), until a terminal
configuration (Def 3.9), a stuck one (Def 3.10), or a bound.  ``bigactor run`` and the
REPL's ``run`` are this.

    >>> from specs.language import load_spec
    >>> from semantics.bigactors.executions import BigActorSystem
    >>> from checker.engine.scheduling import SeededScheduler
    >>> system = load_spec("paper_examples/ex3_5_app2_social2.bas")
    >>> run = simulate(BigActorSystem(system), SeededScheduler(system, 6, "fcfs").choose, max_steps=100)
    >>> run.status, len(run.path), str(run.path[0].label)
    ('terminal', 15, '⟨req : app2, control(MOVE_HOST_TO(street1))⟩')
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Generic, TypeVar

from checker.engine.budget import STOPPING, Stop, limits, stop_of
from semantics.transitions import Model, Path, Transition

S = TypeVar("S")

Chooser = Callable[[Any, list[Transition[Any]]], "Transition[Any] | None"]
"""``choose(state, enabled)``: the step to take, or None when the discipline it keeps
allows none of them."""


@dataclass
class Run(Generic[S]):
    """What a simulation did: the execution, and how it ended."""

    path: Path[S]
    status: str
    """``terminal`` (Def 3.9), ``stuck`` (not terminal, and no step allowed), ``bound``
    (``max_steps`` taken, neither yet), ``timeout``, ``max-memory`` or ``interrupted``."""
    blocked: bool = False
    """Stuck only for the chooser's discipline: some step was enabled, none allowed."""
    stop: Stop | None = None
    """What cut the run short (a time or memory bound, an interruption)."""


def simulate(
    model: Model[S],
    choose: Chooser,
    *,
    max_steps: int,
    start: Path[S] | None = None,
    on_step: Callable[[int, Transition[S]], None] | None = None,
    timeout: float | None = None,
    max_memory_mb: float | None = None,
) -> Run[S]:
    """Take up to ``max_steps`` steps from ``start`` (an execution so far; by default the
    model's first initial state), calling ``on_step(k, t)`` after each.  A time or memory
    bound, or Ctrl-C, ends the run with the steps taken so far — even in the middle of a
    step (status ``timeout``, ``max-memory``, ``interrupted``)."""
    first = start if start is not None else Path(model.initial_states()[0])
    steps = list(first.steps)

    def ended(status: str, blocked: bool = False, stop: Stop | None = None) -> Run[S]:
        return Run(Path(first.start, tuple(steps)), status, blocked, stop)

    with limits(timeout, max_memory_mb):
        try:
            c = first.last
            for _ in range(max_steps + 1):
                enabled = model.transitions(c)
                if model.is_terminal(c) and not enabled:
                    return ended("terminal")
                if len(steps) - len(first.steps) >= max_steps:
                    break
                t = choose(c, enabled)
                if t is None:
                    return ended("terminal" if model.is_terminal(c) else "stuck", blocked=bool(enabled))
                steps.append(t)
                c = t.target
                if on_step is not None:
                    on_step(len(steps), t)
        except STOPPING as e:  # a bound, or Ctrl-C, even in the middle of a step
            return ended(stop_of(e).reason, stop=stop_of(e))
    return ended("bound")
