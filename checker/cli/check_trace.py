"""``bigactor check-trace SPEC TRACE``: a recorded trace against the semantics.

A JSON Lines trace is checked against a spec (``.bas``); a state log (one term per line,
as the original runtime wrote them) against a BGM model — SPEC may then be a directory,
and the model is chosen among its ``*.bgm`` by the controls the log uses.

TRACE may be a directory: each of its traces (``*.jsonl``, ``*.log``) is then checked as
it would be alone, on the machine's cores (``--workers``) or as Ray tasks (``--ray``),
and its verdict printed as it comes, in the traces' order (checker.engine.batch).

Exit status: 0 accepted, 1 rejected, 2 input error, 3 unknown (a bound or Ctrl-C came
first).  A directory's is its worst trace's: an input error, else a rejection, else an
unknown verdict (and 3 if the run was stopped before every trace was checked).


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
import functools
import io
import json
import time
from argparse import Namespace
from collections import Counter
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, replace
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
    if Path(args.trace).is_dir():
        return _directory(args)
    if args.workers is not None or args.ray:
        raise UserError("--workers and --ray share out a directory's traces: give a directory, not one trace")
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
    for text in verdict_lines(verdict, partial):
        print(text, file=out)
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


TRACES = ("*.jsonl", "*.log")
"""The files of a directory that are its traces: JSON Lines, and the original runtime's
state logs."""

SUMMARY = {0: "accepted", 1: "rejected", 2: "unreadable", 3: "unknown"}
"""A trace's exit status, as a directory's summary counts it (any other: failed)."""

WORST = (70, 2, 1, 3)
"""A directory's exit status: the first of these that one of its traces had (70, an
internal error; 2, an input error; 1, a rejection; 3, unknown), else 0."""


@dataclass(frozen=True)
class Checked:
    """One trace of a directory, checked: what ``check-trace SPEC TRACE`` alone exits
    with and prints."""

    trace: str
    status: int
    out: str
    err: str


def check_one(options: dict[str, object], trace: str) -> Checked:
    """``trace`` checked as ``check-trace`` checks one trace (in a worker, a forked
    process or a Ray task: ``options`` are the command's, without its streams)."""
    from checker.cli.main import Printable, run_command  # (main imports this module when it runs it)

    out, err = io.StringIO(), io.StringIO()
    args = Namespace(
        **options,
        trace=trace,
        workers=None,
        ray=None,
        run=check_trace_command,
        stdout=Printable(out),
        stderr=err,
        stdin=None,
    )
    status = run_command(args, err)
    return Checked(trace, status, out.getvalue(), err.getvalue())


def _directory(args: Namespace) -> int:
    # (the workers' modules, for a directory only: checking one trace starts without them)
    from checker.engine.batch import run_batch
    from checker.engine.budget import STOPPING, stop_of
    from checker.engine.on_ray import RayUnavailable
    from checker.engine.workers import cores

    if args.follow or args.derivation:
        raise UserError("--follow and --derivation are for one trace, not a directory of them")
    folder = Path(args.trace)
    traces = sorted({str(p) for pattern in TRACES for p in folder.glob(pattern) if p.is_file()})
    if not traces:
        raise UserError(f"{folder}: no trace in it ({', '.join(TRACES)})")
    # what is wrong with the spec or the readings is said once, not once per trace
    if not Path(args.spec).exists():
        raise UserError(f"{args.spec}: no such file or directory")
    if Path(args.spec).suffix == ".bas":
        load_system(args.spec, args.reading)
    workers = 1 if args.ray else min(len(traces), cores() if args.workers is None else args.workers)
    options = {
        k: v for k, v in vars(args).items() if k not in ("trace", "workers", "ray", "run", "stdout", "stderr", "stdin")
    }
    if args.max_memory is not None and workers > 1:  # the machine's memory, shared out
        options["max_memory"] = max(1, args.max_memory // workers)
    out, started = args.stdout, time.monotonic()
    line = ProgressLine(args.stderr)
    done: list[Checked] = []
    stop: str | None = None
    try:
        # a trace of the corpus takes some 50 ms: a Ray task takes several
        chunk = 8 if args.ray else 1
        for checked in run_batch(
            functools.partial(check_one, options), traces, workers=workers, ray=args.ray, chunk=chunk
        ):
            done.append(checked)
            line.close()
            if not args.json:
                for text in _trace_lines(checked, folder):
                    print(text, file=out, flush=True)
            line.show(f"{len(done):,} of {len(traces):,} traces checked")
    except STOPPING as e:  # Ctrl-C or a bound: the verdicts so far are kept
        stop = f"stopped by {stop_of(e)}"
    except MemoryError as e:  # a worker killed: the others' verdicts are kept as well
        stop = f"stopped: {e or 'out of memory'}"
    except RayUnavailable as e:  # (when the first task is given out: nothing is done yet)
        raise UserError(str(e)) from None
    finally:
        line.close()
    _report(args, traces, done, stop, workers, time.monotonic() - started)
    if stop is not None:
        return 3
    statuses = {c.status for c in done}
    return next((s for s in WORST if s in statuses), 0)


def _report(
    args: Namespace, traces: list[str], done: list[Checked], stop: str | None, workers: int, seconds: float
) -> None:
    """A directory's count (after its traces' lines), or its JSON."""
    from checker.engine.on_ray import LOCAL

    out, folder = args.stdout, Path(args.trace)
    found = Counter(SUMMARY.get(c.status, "failed") for c in done)
    counts = {name: found[name] for name in [*SUMMARY.values(), "failed"] if found[name]}
    where = (
        ("as Ray tasks on a local instance" if args.ray == LOCAL else f"as Ray tasks at {args.ray}")
        if args.ray
        else f"on {plural(workers, 'worker')}"
    )
    if args.json:
        shown = [_trace_json(c) for c in done]
        summary = {"traces": len(traces), "checked": len(done), **counts, "seconds": round(seconds, 3)}
        print(
            json.dumps(
                {"directory": str(folder), "spec": args.spec, "where": where, "summary": summary, "traces": shown}
                | ({"stop": stop} if stop is not None else {}),
                indent=2,
                ensure_ascii=False,
            ),
            file=out,
        )
    else:
        tally = ", ".join(f"{n} {name}" for name, n in counts.items())
        stopped = f"; {stop} after {len(done)} of {len(traces)}" if stop is not None else ""
        print(
            f"{plural(len(traces), 'trace')} in {folder}, checked {where} in {seconds:.1f} s: "
            f"{tally or 'none checked'}{stopped}",
            file=out,
        )


def _trace_lines(checked: Checked, folder: Path) -> list[str]:
    """A trace's verdict in a directory's report: the first line the command alone
    prints of it, and the rest too unless it is accepted (a derivation is long: checking
    the trace alone prints it)."""
    name = Path(checked.trace).relative_to(folder)
    said = checked.out.splitlines() or [""]
    errors = [f"  {text}" for text in checked.err.splitlines()]
    if checked.status == 2 and errors:
        return [f"{name}: unreadable", *errors]
    if checked.status == 0:
        return [f"{name}: {said[0]}"]
    return [f"{name}: {said[0]}", *(f"  {text}" for text in said[1:]), *errors]


def _trace_json(checked: Checked) -> dict[str, object]:
    try:
        shown = json.loads(checked.out) if checked.out else {}
    except json.JSONDecodeError:  # a status whose output is not JSON: said in the error
        shown = {}
    return {"trace": checked.trace, "status": checked.status, **shown} | (
        {"error": checked.err.strip()} if checked.err.strip() else {}
    )
