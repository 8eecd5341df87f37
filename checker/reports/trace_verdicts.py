"""A trace's verdict as ``check-trace`` and the REPL's ``load`` print it: the derivation
(event → rule instance), or the rejected event and why no candidate configuration has
its step.

    >>> from specs.language import load_spec
    >>> from checker.traces.check import check_trace
    >>> from checker.traces.reading import Trace
    >>> system = load_spec("paper_examples/ex3_10_grabber.bas")
    >>> verdict_lines(check_trace(system, Trace("<empty>", {"semantics": "bigactor"}, [])))[0]
    'accepted: 0 events explained; at most 1 candidate configuration at once'
"""

from __future__ import annotations

import json

from checker.traces.check import TraceVerdict


def verdict_lines(verdict: TraceVerdict, partial: str = "") -> list[str]:
    """The verdict as ``check-trace`` prints it: the derivation, or the rejected event
    and why no candidate configuration has its step."""
    lines = []
    if verdict.verdict == "accepted":
        lines.append(
            f"accepted: {verdict.events} events explained{partial}; at most {verdict.max_frontier} "
            f"candidate configuration{'s' if verdict.max_frontier > 1 else ''} at once"
        )
        for step in verdict.derivation:
            where = "   (inserted)" if step.event is None else f"line {step.event.line}"
            lines.append(f"  {where}: {step.label}")
    elif verdict.verdict == "unknown":
        lines.append(
            f"unknown: stopped by {verdict.stop} with {verdict.explained} of {verdict.events} events explained{partial}"
        )
    else:
        event = verdict.rejected_at
        lines.append(f"rejected at line {event.line} (event {verdict.explained + 1} of {verdict.events}): {event}")
        lines.append(
            f"  the {verdict.explained} events before it are explained{partial}; here no candidate configuration "
            "has a step the event describes:"
        )
        lines += [f"    {reason}" for reason in verdict.reasons]
    for line, fields in verdict.unknown_fields:
        lines.append(
            f"  line {line}: fields the format does not define, kept: {json.dumps(fields, ensure_ascii=False)}"
        )
    return lines + [f"  {remark}" for remark in verdict.end]
