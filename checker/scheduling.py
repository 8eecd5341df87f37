"""Scheduling disciplines: restrictions of the transition relation.

* ``any``: every interleaving the rules allow;
* ``fcfs``: Def 3.4 as a scheduler — a request is served only when it is the oldest
  pending request (the original runtime's scheduler read its mailbox in this order);
* ``fcfs-actor``: the weaker per-bigActor order — a request is served only when it is
  the oldest pending request of its bigActor.

Transitions that serve no request (nil, fun, new, rcv, req) are never restricted.
"""

from __future__ import annotations

import random

from semantics.configuration import Configuration
from semantics.transitions import Transition

SCHEDULES = ("any", "fcfs", "fcfs-actor")


def allowed(schedule: str, c: Configuration, t: Transition) -> bool:
    if t.served is None or schedule == "any":
        return True
    if schedule == "fcfs":
        return t.served is c.requests[0]
    if schedule == "fcfs-actor":
        return t.served is next(r for r in c.requests if r.actor == t.served.actor)
    raise ValueError(f"unknown schedule {schedule!r} (known: {', '.join(SCHEDULES)})")


def restrict(schedule: str, c: Configuration, transitions: list[Transition]) -> list[Transition]:
    return [t for t in transitions if allowed(schedule, c, t)]


class SeededScheduler:
    """Picks one of the allowed transitions at random, the same way in every process
    for the same seed (the transitions come in a deterministic order)."""

    def __init__(self, seed: int, schedule: str = "any") -> None:
        if schedule not in SCHEDULES:
            raise ValueError(f"unknown schedule {schedule!r} (known: {', '.join(SCHEDULES)})")
        self.random = random.Random(seed)
        self.schedule = schedule

    def choose(self, c: Configuration, transitions: list[Transition]) -> Transition | None:
        allowed_now = restrict(self.schedule, c, transitions)
        return self.random.choice(allowed_now) if allowed_now else None
