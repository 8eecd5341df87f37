"""``bigactor run`` and ``bigactor show``: one execution of a spec, and its start.

``run`` exits 0 when the execution reaches a terminal configuration (Def 3.9), 1 when
it is stuck in one that is not terminal (unsafe, Def 3.10: the waiting premises are
printed), 3 when it stops at ``--max-steps`` without either.


    >>> import io
    >>> from checker.cli.main import main
    >>> out = io.StringIO()
    >>> main(["run", "paper_examples/ex3_5_app2_social2.bas", "--seed", "6", "--schedule", "fcfs"], stdout=out)
    0
    >>> out.getvalue().splitlines()[-1]
    'terminal after 15 steps'
"""

from __future__ import annotations

import json
import os
import sys
from argparse import Namespace

from checker.engine.scheduling import SeededScheduler
from checker.engine.simulate import simulate
from checker.loading import UserError, load_system, silence_stdout
from checker.reports.exploration import readings_text
from checker.reports.pretty import configuration_json, configuration_text, label_text
from checker.traces.writing import trace_text, write_trace
from semantics.bigactors.executions import BigActorSystem, explain
from semantics.bigactors.system import System
from semantics.bigraphs.bigraph import Bigraph
from semantics.transitions import Transition
from semantics.words import plural


def show_command(args: Namespace) -> int:
    system = load_system(args.spec, args.reading)
    if args.json:
        c = system.initial()
        data = {
            "spec": args.spec,
            "system": system.name,
            "semantics": system.semantics,
            "readings": dict(system.readings.all()),
            "configuration": configuration_json(c),
            "sorting": None if system.sorting is None else [str(v) for v in system.sorting.violations(c.bigraph)],
        }
        print(json.dumps(data, indent=2, ensure_ascii=False), file=args.stdout)
        return 0
    print(f"{system.name} ({system.semantics} semantics, {args.spec})", file=args.stdout)
    print(configuration_text(system.initial(), args.ascii), file=args.stdout)
    _sorting_report(system, system.initial().bigraph, args)
    return 0


def _sorting_report(system: System, bigraph: Bigraph, args: Namespace) -> None:
    """The spec's sorting (Def 2.2) on a bigraph, when the spec has one."""
    if system.sorting is None:
        return
    found = system.sorting.violations(bigraph)
    if not found:
        print("sorting (Def 2.2): well sorted", file=args.stdout)
        return
    print("sorting (Def 2.2): broken", file=args.stdout)
    for violation in found:
        print(f"  {violation}", file=args.stdout)


def run_command(args: Namespace) -> int:
    system = load_system(args.spec, args.reading)
    if args.max_steps < 0:
        raise UserError(f"--max-steps {args.max_steps}: must be 0 or more")
    scheduler = SeededScheduler(system, args.seed, args.schedule)

    def say(k: int, t: Transition) -> None:
        if args.json:  # the steps are in the JSON, at the end
            return
        line = f"{k}. {label_text(t.label, args.ascii)}"
        if t.output is not None:
            line += f"   printed: {t.output}"
        _say(args, line)

    run = simulate(
        BigActorSystem(system),
        scheduler.choose,
        max_steps=args.max_steps,
        on_step=say,
        timeout=args.timeout,
        max_memory_mb=args.max_memory,
    )
    # written whatever happened to stdout (``| head`` closes it) or to the run (Ctrl-C):
    # the steps taken are an execution either way
    if args.trace_out:
        write_trace(args.trace_out, trace_text(system, args.spec, run.path))
        print(f"wrote {args.trace_out} (the execution as a trace, {plural(len(run.path), 'step')})", file=args.stderr)
    c, steps = run.path.last, len(run.path)
    if args.json:
        return _run_json(args, system, run)
    print("", file=args.stdout)
    print(f"readings: {readings_text(dict(system.readings.all()))}", file=args.stdout)
    print(configuration_text(c, args.ascii), file=args.stdout)
    _sorting_report(system, c.bigraph, args)
    if run.status == "terminal":
        print(f"terminal after {steps} steps", file=args.stdout)
        return 0
    if run.status == "stuck" and run.blocked:
        print(
            f"stuck after {steps} steps: the {args.schedule} schedule allows none of the steps enabled here "
            "(a dead end of the schedule; some rule applies, so not unsafe in the sense of Def 3.10)",
            file=args.stdout,
        )
        return 1
    if run.status == "stuck":
        print(f"stuck after {steps} steps: not terminal, and no rule applies", file=args.stdout)
        for refusal in explain(system, c):
            print(f"  {refusal}", file=args.stdout)
        return 1
    if run.stop is not None:
        print(f"stopped by {run.stop} after {steps} steps: neither terminal nor stuck yet", file=args.stdout)
        return 3
    print(f"stopped at --max-steps {args.max_steps}: neither terminal nor stuck yet", file=args.stdout)
    return 3


def _run_json(args: Namespace, system: System, run) -> int:
    c = run.path.last
    status = "stopped" if run.status not in ("terminal", "stuck") else run.status
    data = {
        "spec": args.spec,
        "seed": args.seed,
        "schedule": args.schedule,
        "readings": dict(system.readings.all()),
        "steps": [{"label": str(t.label), **({"printed": t.output} if t.output is not None else {})} for t in run.path],
        "status": status,
        "stopped": None if run.stop is None else str(run.stop),
        "waiting": [str(r) for r in explain(system, c)] if run.status == "stuck" else [],
        "configuration": configuration_json(c),
    }
    print(json.dumps(data, indent=2, ensure_ascii=False), file=args.stdout)
    return {"terminal": 0, "stuck": 1}.get(run.status, 3)


def _say(args: Namespace, line: str) -> None:
    """Print a step; if the reader has gone (``| head``), the run and its trace go on."""
    try:
        print(line, file=args.stdout, flush=True)
    except BrokenPipeError:
        if getattr(args.stdout, "stream", args.stdout) is sys.stdout:
            silence_stdout()
        else:
            args.stdout = open(os.devnull, "w", encoding="utf-8")
