"""``bigactor run`` and ``bigactor show``: one execution of a spec, and its start.

``run`` exits 0 when the execution reaches a terminal configuration (Def 3.9), 1 when
it is stuck in one that is not terminal (unsafe, Def 3.10: the waiting premises are
printed), 3 when it stops at ``--max-steps`` without either.
"""

from __future__ import annotations

import os
import sys
from argparse import Namespace
from dataclasses import replace

from semantics.errors import SourceError
from semantics.bigactors.executions import Execution, explain, successors
from semantics.bigactors.system import System
from specs.language import load_spec

from checker.loading import UserError, silence_stdout
from checker.reports.pretty import configuration_text, label_text
from checker.engine.scheduling import SeededScheduler
from checker.traces.writing import trace_text, write_trace


def load_system(path: str, keep_hosts: bool = False) -> System:
    """Read a spec; ``keep_hosts`` switches on the spec's ``option keep_hosts``."""
    try:
        system = load_spec(path)
    except SourceError as e:
        raise UserError(str(e)) from None
    return replace(system, keep_hosts=True) if keep_hosts else system


def show_command(args: Namespace) -> int:
    system = load_system(args.spec)
    print(f"{system.name} ({system.semantics} semantics, {args.spec})", file=args.stdout)
    print(configuration_text(system.initial(), args.ascii), file=args.stdout)
    _sorting_report(system, system.initial().bigraph, args)
    return 0


def _sorting_report(system: System, bigraph, args: Namespace) -> None:
    """The spec's sorting (Def 2.2) on a bigraph, when the spec has one."""
    if system.sorting is None or bigraph is None:
        return
    found = system.sorting.violations(bigraph)
    if not found:
        print("sorting (Def 2.2): well sorted", file=args.stdout)
        return
    print("sorting (Def 2.2): broken", file=args.stdout)
    for violation in found:
        print(f"  {violation}", file=args.stdout)


def run_command(args: Namespace) -> int:
    system = load_system(args.spec, args.keep_hosts)
    if args.max_steps < 0:
        raise UserError(f"--max-steps {args.max_steps}: must be 0 or more")
    scheduler = SeededScheduler(system, args.seed, args.schedule)
    steps: list = []
    try:
        return _run(system, scheduler, steps, args)
    finally:
        # written whatever happens to stdout (``| head`` closes it) or to the run (Ctrl-C):
        # the steps taken are an execution either way
        if args.trace_out:
            write_trace(args.trace_out, trace_text(system, args.spec, Execution(system.initial(), tuple(steps))))


def _say(args: Namespace, line: str) -> None:
    """Print a step; if the reader has gone (``| head``), the run and its trace go on."""
    try:
        print(line, file=args.stdout, flush=True)
    except BrokenPipeError:
        if args.stdout is sys.stdout:
            silence_stdout()
        else:
            args.stdout = open(os.devnull, "w", encoding="utf-8")


def _run(system: System, scheduler: SeededScheduler, steps: list, args: Namespace) -> int:
    c = system.initial()
    status = 3
    while True:
        enabled = successors(system, c)
        if c.is_terminal() and not enabled:
            status = 0
            break
        if len(steps) >= args.max_steps:
            break
        t = scheduler.choose(c, enabled)
        if t is None:
            status = 0 if c.is_terminal() else 1
            break
        steps.append(t)
        line = f"{len(steps)}. {label_text(t.label, args.ascii)}"
        if t.output is not None:
            line += f"   printed: {t.output}"
        _say(args, line)
        c = t.target
    print("", file=args.stdout)
    print(configuration_text(c, args.ascii), file=args.stdout)
    _sorting_report(system, c.bigraph, args)
    if status == 0:
        print(f"terminal after {len(steps)} steps", file=args.stdout)
    elif status == 1:
        print(f"stuck after {len(steps)} steps: not terminal, and no rule applies", file=args.stdout)
        for refusal in explain(system, c):
            print(f"  {refusal}", file=args.stdout)
    else:
        print(f"stopped at --max-steps {args.max_steps}: neither terminal nor stuck yet", file=args.stdout)
    return status
