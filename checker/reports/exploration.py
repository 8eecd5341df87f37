"""An exploration's report, as ``explore`` and the REPL's ``check`` print it: what was
explored, and each property's verdict with its shortest counterexample; or the same as
JSON.

    >>> import io
    >>> from specs.language import load_spec
    >>> from checker.engine.checking import explore_system
    >>> space, found = explore_system(load_spec("paper_examples/ex3_10_grabber.bas"), ["progress"])
    >>> out = io.StringIO()
    >>> print_report(Shown(out), space, found, {"spec": "ex3_10", "semantics": "bigactor"})
    >>> for line in out.getvalue().splitlines()[4:6]: print(line)
    progress: violated — no rule applies and the configuration is not terminal (Def 3.10)
      shortest counterexample (4 steps):
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, TextIO

from checker.engine.explore import StateSpace, Stop
from checker.engine.properties import Verdict
from checker.reports.pretty import configuration_text, label_text
from semantics.bigraphs.bigraph import Bigraph
from semantics.transitions import Transition
from semantics.words import plural


@dataclass(frozen=True)
class Shown:
    """How a report is printed."""

    out: TextIO
    json: bool = False
    dfs: bool = False
    """The space was explored depth-first (its counterexamples are not the shortest)."""
    ascii: bool = False


OPTION_OF = {
    "max-states": "--max-states",
    "max-depth": "--max-depth",
    "timeout": "--timeout",
    "max-memory": "--max-memory",
}


def stop_text(stop: Stop | None) -> str | None:
    """Why exploration stopped, as the command line's user set it: the option of the
    bound reached (``--max-states 40``), an interruption, or every property violated."""
    if stop is None:
        return None
    if stop.reason == "timeout":
        return f"--timeout {stop.limit:g}s"
    if stop.reason == "max-memory":
        return f"--max-memory {stop.limit:g} MB"
    if stop.reason in OPTION_OF:
        return f"{OPTION_OF[stop.reason]} {stop.limit:g}"
    return "interrupted" if stop.reason == "interrupted" else str(stop)


def readings_text(readings: dict[str, str]) -> str:
    """``nil=keep-host, snd=to-any, …``: the readings a verdict was reached under."""
    return ", ".join(f"{name}={value}" for name, value in readings.items())


def print_report(shown: Shown, space: StateSpace, found: list[Verdict], header: dict[str, Any]) -> None:
    out = shown.out
    if shown.json:
        print(json.dumps(report_json(shown, space, found, header), indent=2, ensure_ascii=False), file=out)
        return
    what = header.get("spec") or header.get("model")
    extra = f", schedule {header['schedule']}" if header.get("schedule") else ""
    print(f"explored {what} ({header['semantics']}{extra}, {'depth' if shown.dfs else 'breadth'}-first)", file=out)
    if "readings" in header:
        print(f"  readings: {readings_text(header['readings'])}", file=out)
    print(statistics(space), file=out)
    for v in found:
        line = f"{v.name}: {v.verdict}"
        if v.reason and v.verdict != "holds":
            line += f" — {v.reason}"
        print(line, file=out)
        for d in v.details if v.verdict != "violated" else []:
            print(f"  {d}", file=out)
        if v.verdict == "violated":
            _counterexample(shown, space, v)
    if not found:
        print("no property to check", file=out)


def exit_status(space: StateSpace, found: list[Verdict]) -> int:
    """0 every property holds over the whole space, 1 a violation, 3 no verdict yet."""
    verdict_set = {v.verdict for v in found}
    if "violated" in verdict_set:
        return 1
    if "unknown" in verdict_set or not space.complete:
        return 3
    return 0


def counterexample_words(space: StateSpace, v: Verdict, dfs: bool) -> str:
    """What the counterexample is: the shortest (breadth-first), or not — depth-first,
    or after the partial-order reduction took invisible steps first (which keeps the
    length of a path to a stuck state only)."""
    if dfs:
        return "counterexample"
    if "por" in space.reductions and v.name != "progress":
        return "counterexample, the shortest among the executions the partial-order reduction explored,"
    return "shortest counterexample"


def _counterexample(shown: Shown, space: StateSpace, v: Verdict) -> None:
    state = space.configurations[v.state] if v.state is not None else None
    words = counterexample_words(space, v, shown.dfs).rstrip(",")
    several = sum(1 for p in space.parent if p is None) > 1  # a spec's family: say which member
    start = v.counterexample.start if several and v.counterexample is not None else None
    print_counterexample(shown, words, v.name, v.counterexample or [], state, v.details, v.cycle, start)


def print_counterexample(
    shown: Shown,
    words: str,
    name: str,
    steps: Sequence[Transition],
    state: Any,
    details: Sequence[str],
    cycle: Sequence[object] | None = None,
    start: object = None,
) -> None:
    """An execution to a violation of property ``name``, step by step — from
    ``start``, when there were several initial configurations to start from (a spec's
    family) — the configuration it reaches (for progress), and why what waits there
    waits (what ``explore`` and ``bmc`` print alike)."""
    out = shown.out
    count = plural(len(steps), "step")
    print(f"  {words} ({count}):", file=out)
    if start is not None:
        B = getattr(start, "bigraph", start)
        print(f"    from the initial bigraph {B}", file=out)
    for k, t in enumerate(steps, 1):
        print(f"    {k}. {label_text(t.label, shown.ascii)}", file=out)
    if cycle:
        print("  then for ever:", file=out)
        for k, label in enumerate(cycle, 1):
            print(f"    {k}. {label}", file=out)
    if state is not None and name in ("progress", "terminates") and not isinstance(state, Bigraph):
        print("  reaching:", file=out)
        print("\n".join("    " + line for line in configuration_text(state, shown.ascii).splitlines()), file=out)
    elif isinstance(state, Bigraph):
        print(f"  reaching: {state}", file=out)
    for d in details:
        print(f"  {d}", file=out)


REDUCTION_WORDS = {
    "eta": "η as a multiset (nothing reads its order)",
    "por": "partial order ({reduced} expanded by a bigActor's own steps alone)",
    "symmetry": "symmetry ({orbits}, one per orbit of {symmetries} renamings of names: {symmetric} states in all)",
}


def _reduction_words(space: StateSpace, reduction: str) -> str:
    return REDUCTION_WORDS[reduction].format(
        reduced=plural(space.reduced, "state"),
        orbits=plural(space.states, "state"),
        symmetries=space.symmetries,
        symmetric=space.symmetric,
    )


def statistics(space: StateSpace) -> str:
    rate = space.states / space.elapsed if space.elapsed > 0 else float("inf")
    rules = ", ".join(f"{r} {n}" for r, n in sorted(space.rules.items()))
    lines = [
        f"  {plural(space.states, 'state')}, {plural(space.transitions, 'transition')}, depth {space.max_depth}, "
        f"{space.elapsed:.2f} s ({rate:,.0f} states/s){f', {space.workers} workers' if space.workers > 1 else ''}",
        f"  {len(space.terminal)} terminal, {len(space.stuck)} stuck; transitions by rule: {rules or 'none'}",
        f"  reductions: {', '.join(_reduction_words(space, r) for r in space.reductions) or 'none'}",
    ]
    if not space.complete:
        lines.append(f"  incomplete: stopped at {stop_text(space.stop)}")
    return "\n".join(lines)


def report_json(shown: Shown, space: StateSpace, found: list[Verdict], header: dict[str, Any]) -> dict[str, Any]:
    return {
        **header,
        "order": "dfs" if shown.dfs else "bfs",
        "complete": space.complete,
        "stopped": stop_text(space.stop),
        "statistics": {
            "states": space.states,
            "transitions": space.transitions,
            "max_depth": space.max_depth,
            "seconds": round(space.elapsed, 3),
            "states_per_second": round(space.states / space.elapsed, 1) if space.elapsed else None,
            "terminal": len(space.terminal),
            "stuck": len(space.stuck),
            "rules": dict(sorted(space.rules.items())),
            "reductions": list(space.reductions),
            "expanded_by_one_step": space.reduced,
            "workers": space.workers,
            **({"states_in_orbits": space.symmetric, "symmetries": space.symmetries} if space.symmetric else {}),
            "pruned": dict(sorted(space.pruned.items())),
            "first_cut": dict(sorted(space.first_cut.items())),
        },
        "properties": [
            {
                "name": v.name,
                "verdict": v.verdict,
                "reason": v.reason or None,
                "counterexample": [str(t.label) for t in v.counterexample] if v.counterexample is not None else None,
                "cycle": v.cycle,
                "details": v.details,
            }
            for v in found
        ],
    }
