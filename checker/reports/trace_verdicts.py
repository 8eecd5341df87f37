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

from checker.traces.check import DerivationStep, TraceVerdict


def step_line(step: DerivationStep) -> str:
    """A step of a derivation: the line of the event it explains (or that it was
    inserted), and the rule instance."""
    where = "   (inserted)" if step.event is None else f"line {step.event.line}"
    return f"  {where}: {step.label}"


def verdict_lines(verdict: TraceVerdict, partial: str = "") -> list[str]:
    """The verdict as ``check-trace`` prints it: the derivation, or the rejected event
    and why no candidate configuration has its step."""
    lines = []
    if verdict.verdict == "accepted":
        lines.append(
            f"accepted: {verdict.events} events explained{partial}; at most {verdict.max_frontier} "
            f"candidate configuration{'s' if verdict.max_frontier > 1 else ''} at once"
        )
        lines += [step_line(step) for step in verdict.derivation]
    elif verdict.verdict == "unknown":
        of = f"of {verdict.events}" if verdict.read_whole else f"of the {verdict.events} read"
        lines.append(f"unknown: stopped by {verdict.stop} with {verdict.explained} {of} events explained{partial}")
    else:
        event = verdict.rejected_at
        of = f" of {verdict.events}" if verdict.read_whole else ""
        lines.append(f"rejected at line {event.line} (event {verdict.explained + 1}{of}): {event}")
        lines.append(
            f"  the {verdict.explained} events before it are explained{partial}; here no candidate configuration "
            "has a step the event describes:"
        )
        lines += [f"    {reason}" for reason in verdict.reasons]
    for line, fields in verdict.unknown_fields:
        lines.append(
            f"  line {line}: fields the format does not define, kept: {json.dumps(fields, ensure_ascii=False)}"
        )
    if verdict.unknown_more:
        lines.append(f"  (and {verdict.unknown_more} more lines with fields the format does not define)")
    return lines + [f"  {remark}" for remark in verdict.end]
