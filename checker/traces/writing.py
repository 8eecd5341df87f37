"""Writing traces in the trace format (docs/TRACE_FORMAT.md, version 1): JSON Lines,
a header, then one event per transition in execution order.

    >>> from specs.language import load_spec
    >>> from semantics.bigactors.executions import successors
    >>> from semantics.transitions import Path
    >>> system = load_spec("paper_examples/ex3_5_app2_social2.bas")
    >>> events(Path(system.initial(), tuple(successors(system, system.initial()))))
    [{'rule': 'req', 'actor': 'app2', 'cmd': 'control(MOVE_HOST_TO(street1))', 'seq': 1}]
"""

from __future__ import annotations

import json
from typing import Any

from checker.loading import write_text
from semantics.bigactors.configuration import ActorConfiguration
from semantics.bigactors.system import System
from semantics.bigraphs.terms import format_term
from semantics.transitions import Path, Transition


def header(system: System, spec: str, complete: bool = True) -> dict[str, Any]:
    return {
        "format": "bigactor-trace",
        "version": 1,
        "semantics": system.semantics,
        "spec": spec,
        "complete": complete,
    }


def events(execution: Path, *, states: bool = False) -> list[dict[str, Any]]:
    """The events of an execution; with ``states``, each carries the bigraph and the
    hosts after it (the part of the state a checker can compare)."""
    return [event(seq, t, states=states) for seq, t in enumerate(execution.steps, start=1)]


def event(seq: int, t: Transition, *, states: bool = False) -> dict[str, Any]:
    """The event of the ``seq``-th step ``t``."""
    found = {**t.event, "seq": seq}
    if states:
        state: dict[str, Any] = {"hosts": dict(t.target.hosts), "pending": len(t.target.requests)}
        if not isinstance(t.target, ActorConfiguration):
            state["bigraph"] = format_term(t.target.bigraph)
        found["state"] = state
    return found


def trace_text(system: System, spec: str, execution: Path, *, states: bool = False) -> str:
    lines = [header(system, spec), *events(execution, states=states)]
    return "".join(json.dumps(line, ensure_ascii=False) + "\n" for line in lines)


def write_trace(path: str, text: str) -> None:
    write_text(path, text, "the trace")
