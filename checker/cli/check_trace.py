"""``bigactor check-trace SPEC TRACE``: a recorded trace against the semantics.

A JSON Lines trace is checked against a spec (``.bas``); a state log (one term per line,
as the original runtime wrote them) against a BGM model — SPEC may then be a directory,
and the model is chosen among its ``*.bgm`` by the controls the log uses.

Exit status: 0 accepted, 1 rejected, 2 input error.


    >>> import io
    >>> from checker.cli.main import main
    >>> out = io.StringIO()
    >>> log = "tests/corpus/bars-scala/logs/LOG_2013-04-29_22-12-19.log"
    >>> main(["check-trace", "tests/corpus/bars-scala", log, "--rules", "bars"], stdout=out)
    0
    >>> out.getvalue().splitlines()[0]
    'accepted against tests/corpus/bars-scala/REP13.bgm: 8 states, each step one reaction'
"""

from __future__ import annotations

import contextlib
import json
from argparse import Namespace
from collections.abc import Iterable, Iterator
from dataclasses import replace
from pathlib import Path

from checker.cli.progress import ProgressLine
from checker.loading import UserError, load_model, load_system, open_output, read_state_log
from checker.reports.exploration import readings_text
from checker.reports.trace_verdicts import step_line, verdict_lines
from checker.traces.check import DerivationStep, TraceVerdict, check_trace
from checker.traces.json_lines import dumps_line
from checker.traces.reading import Event, first_line, looks_like_state_log, open_trace
from checker.traces.state_logs import CorruptedLine, check_state_log, choose_model
from semantics.words import plural

EXIT_FOR = {"accepted": 0, "rejected": 1, "unknown": 3}


def check_trace_command(args: Namespace) -> int:
    form = args.format
    if form == "auto":
        form = "jsonl" if args.follow else "state-log" if looks_like_state_log(first_line(args.trace)) else "jsonl"
    if form == "state-log":
        if args.follow or args.derivation:
            raise UserError("--follow and --derivation are for JSON Lines traces, not state logs")
        return _state_log(args)
    if Path(args.spec).suffix != ".bas":
        raise UserError(f"{args.spec}: a JSON Lines trace is checked against a spec (.bas)")
    if args.max_inserted < 0:
        raise UserError(f"--max-inserted {args.max_inserted}: must be 0 or more")
    system = load_system(args.spec, args.reading)
    trace = open_trace(args.trace, None, follow=args.follow)
    line = ProgressLine(args.stderr)
    if line.live and not args.follow:  # a followed trace prints its steps as they come
        trace = replace(trace, events=_counted(trace.events, line))
    if trace.semantics != system.semantics:
        raise UserError(f"{args.trace} is a {trace.semantics} trace, but {args.spec} has {system.semantics} semantics")
    out = args.stdout
    with contextlib.ExitStack() as stack:
        sink, written = None, [0]
        if args.derivation:
            file = stack.enter_context(open_output(args.derivation, "the derivation"))

            def sink(step: DerivationStep) -> None:
                file.write(dumps_line(step.to_json()) + "\n")
                written[0] += 1

        elif args.follow:

            def sink(step: DerivationStep) -> None:
                print(step_line(step), file=out, flush=True)
                written[0] += 1

        try:
            verdict = check_trace(
                system,
                trace,
                partial=True if args.partial else None,
                max_inserted=args.max_inserted,
                timeout=args.timeout,
                max_memory_mb=args.max_memory,
                derivation=sink,
            )
        except ValueError as e:
            raise UserError(f"{args.trace}: {e}") from None
        finally:
            line.close()
    elsewhere = f"  derivation: {written[0]} steps written to {args.derivation}" if args.derivation else ""
    if args.json:
        shown = verdict.to_json()
        if sink is not None:
            del shown["derivation"]
            shown["derivation_steps"] = written[0]
            shown["derivation_file"] = args.derivation
        print(
            json.dumps(
                {"trace": args.trace, "spec": args.spec, "readings": dict(system.readings.all()), **shown},
                indent=2,
                ensure_ascii=False,
            ),
            file=out,
        )
        return _exit(verdict, args.follow)
    partial = (
        f" (partial: up to {args.max_inserted} unlogged steps inserted before an event, where it needs them)"
        if (args.partial or not trace.complete)
        else ""
    )
    for line in verdict_lines(verdict, partial):
        print(line, file=out)
    if elsewhere:
        print(elsewhere, file=out)
    print(f"  readings: {readings_text(dict(system.readings.all()))}", file=out)
    return _exit(verdict, args.follow)


def _exit(verdict: TraceVerdict, follow: bool) -> int:
    """A followed trace ends when the reader stops it: every event so far explained is
    its acceptance (exit 0)."""
    if follow and verdict.verdict == "unknown":
        return 0
    return EXIT_FOR[verdict.verdict]


def _counted(events: Iterable[Event], line: ProgressLine) -> Iterator[Event]:
    """The events, each counted on the progress line as the checker takes it."""
    for n, event in enumerate(events, 1):
        if n % 1000 == 0:
            line.show(f"{n:,} events read, {n / line.elapsed:,.0f} events/s")
        yield event


def _state_log(args: Namespace) -> int:
    spec = Path(args.spec)
    paths = sorted([*spec.glob("*.bgm"), *spec.glob("*.bmg")]) if spec.is_dir() else [spec]
    candidates = []
    for path in paths:
        try:
            candidates.append(load_model(str(path), bigmc=True))
        except UserError:
            if not spec.is_dir():
                raise
    states = read_state_log(args.trace)
    model = choose_model(states, candidates)
    if model is None:
        used = sorted(set().union(*(s.bigraph.signature for s in states)))
        raise UserError(f"{args.trace}: no model in {args.spec} has the controls this log uses ({', '.join(used)})")
    try:
        verdict = check_state_log(
            states, model, library=args.rules == "bars", timeout=args.timeout, max_memory_mb=args.max_memory
        )
    except CorruptedLine as e:
        raise UserError(f"{args.trace}:{e.line}: {e}") from None
    out = args.stdout
    if args.json:
        print(json.dumps({"trace": args.trace, **verdict.to_json()}, indent=2, ensure_ascii=False), file=out)
    elif verdict.verdict == "unknown":
        print(
            f"unknown: stopped by {verdict.stop} with {verdict.explained} of {verdict.states - 1} steps explained "
            f"against {model.source}",
            file=out,
        )
    elif verdict.verdict == "accepted":
        print(f"accepted against {model.source}: {plural(verdict.states, 'state')}, each step one reaction", file=out)
        for line, rule in verdict.derivation:
            print(f"  line {line}: {rule}", file=out)
    else:
        print(
            f"rejected at line {verdict.rejected_line} against {model.source} "
            f"({verdict.explained} of {verdict.states - 1} steps explained):",
            file=out,
        )
        for reason in verdict.reasons:
            print(f"  {reason}", file=out)
    return EXIT_FOR[verdict.verdict]
