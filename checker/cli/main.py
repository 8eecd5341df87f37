"""The ``bigactor`` command.

    bigactor readings                             where the thesis reads more than one way, and the defaults
    bigactor parse FILE…                          read and print normalised terms
    bigactor query FILE --host NODE 'QUERY'       the observation [[QUERY]] at NODE
    bigactor react FILE [--rule R] [--apply K]    every occurrence of each rule; apply one
    bigactor show SPEC                            a spec's initial configuration
    bigactor run SPEC [--seed N] [--schedule S]   one execution, chosen by a seeded scheduler
    bigactor explore SPEC|FILE.bgm [--check P,…]  every interleaving; properties and theorems
    bigactor bmc SPEC --depth K [--check P,…]     a violation within K steps, by z3 (or none)
    bigactor areas SPEC                           areas of influence and observation (Defs 3.5–3.8)
    bigactor check-trace SPEC TRACE               a recorded trace against the semantics
    bigactor repl SPEC [--script FILE]            step configurations by hand
    bigactor render FILE|SPEC [-o OUT.svg]        a picture of a bigraph or configuration
    bigactor render SPEC --trace T -o OUT.html    a page that steps through a trace

Exit status: 0 success, 1 a negative answer, 2 bad input or usage, 70 an internal
error (a bug: reported in one line; ``BIGACTOR_DEBUG=1`` shows the traceback).  Bad
input is reported in one line (``FILE:LINE:COL: message`` for text, then that line of the
file with a caret under the column), never as a traceback.


    >>> import io
    >>> out = io.StringIO()
    >>> main(["query", "paper_examples/fig2_3_city.bgm", "--host", "sp", "PARENT(PARENT(HOST))"], stdout=out)
    1
    >>> print(out.getvalue().strip())
    PARENT(PARENT(HOST)) is undefined: the parent of street2 (PARENT(HOST)) is region 0 (D3)
"""

from __future__ import annotations

import argparse
import math
import os
import re
import sys
from collections.abc import Sequence
from typing import TextIO

import shtab

from checker.engine.budget import stop_of, stoppable
from checker.engine.choices import BMC_THEOREMS, PARALLEL_FROM, REDUCTIONS, SCHEDULES, THEOREMS
from checker.loading import MAX_INPUT, UserError, excerpt, limit_inputs, silence_stdout
from semantics.budget import OverBudget

BMC_HELP = (
    "properties: progress, or an invariant of the spec (default: progress and the spec's invariants); the "
    "properties of executions (feedback, fcfs, …) are explore's"
)
"""What bmc's --check takes (checker.bmc.search.BMC_PROPERTIES, and the invariants)."""


def _command(module: str, function: str):
    """A command's function, imported when it runs: ``bigactor --help`` and every
    command pay only for their own modules."""

    def run(args: argparse.Namespace) -> int:
        import importlib

        return getattr(importlib.import_module(f"checker.{module}"), function)(args)

    return run


def _parser() -> argparse.ArgumentParser:
    top = argparse.ArgumentParser(
        prog="bigactor",
        description="BigActors over bigraphs: the reference semantics of Pereira's thesis.",
        epilog="Exit status: 0 success, 1 a negative answer, 2 bad input or usage, 3 a bound reached "
        "before an answer (or Ctrl-C), 70 an internal error (a bug: BIGACTOR_DEBUG=1 shows its traceback), "
        "130 interrupted while nothing was being computed.",
    )
    top.add_argument("--version", action="version", version=f"bigactor {_version()}")
    shtab.add_argument_to(
        top,
        ["--print-completion"],
        help="print the shell's completion script for bigactor (bash, zsh or tcsh), e.g. "
        'eval "$(bigactor --print-completion bash)" in ~/.bashrc',
    )
    top.add_argument(
        "--max-input",
        type=_positive,
        default=MAX_INPUT // (1024 * 1024),
        metavar="MB",
        help=f"read no input file larger than MB megabytes, no line of a trace longer (a trace is read as a "
        f"stream, of any length) (default {MAX_INPUT // (1024 * 1024)})",
    )
    commands = top.add_subparsers(dest="command", metavar="COMMAND", required=True)

    def reading(p: argparse.ArgumentParser) -> None:
        p.add_argument(
            "--bigmc",
            action="store_true",
            help="BigMC's reading: a token id_Control is one control, not an id and a control (D1)",
        )
        p.add_argument("--bars", action="store_true", help="print identified nodes as id_Control")

    def bounded(p: argparse.ArgumentParser) -> None:
        p.add_argument(
            "--timeout",
            type=_seconds,
            metavar="S",
            help="stop after S seconds, even in the middle of a step, with what was found so far (exit 3)",
        )
        p.add_argument(
            "--max-memory",
            type=_positive,
            default=_default_memory(),
            metavar="MB",
            help="stop when the process holds more than MB megabytes (default: 3/4 of this machine's memory)",
        )

    def on_ray(p: argparse.ArgumentParser, what: str, how_many: str) -> None:
        p.add_argument(
            "--ray",
            nargs="?",
            const="local",
            metavar="ADDRESS",
            help=f"{what} on the Ray cluster at ADDRESS (without one: a Ray instance started on this machine); "
            f"{how_many} (pip install '.[ray]'; docs/scaling.md)",
        )

    def readings(p: argparse.ArgumentParser) -> None:
        p.add_argument(
            "--reading",
            action="append",
            default=[],
            metavar="NAME=VALUE",
            help="read the thesis another way where it can be read more than one way, e.g. fcfs=strict "
            "(repeatable; `bigactor readings` lists them, with their defaults)",
        )

    p = commands.add_parser(
        "readings",
        help="list the readings: where the thesis can be read more than one way",
        description="List every reading: the thesis text it interprets, its default (the thesis's literal "
        "text where that is well defined) and its alternatives.  A spec chooses with `reading NAME = VALUE;`, "
        "a command with --reading NAME=VALUE; every report says which readings it ran under.",
    )
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(run=_command("cli.readings", "readings_command"))

    p = commands.add_parser(
        "parse",
        help="read BGM files and print them normalised",
        description="Read BGM model files (and state logs: *.log, one term per line) and print "
        "them normalised: siblings sorted, nodes as id:Control.  A model reads with the "
        "concrete reading (id_Control is an id and a control), a state log with BigMC's.",
    )
    p.add_argument("files", nargs="+", metavar="FILE", help="BGM model files, or state logs")
    reading(p)
    p.add_argument("--state-log", action="store_true", help="read every FILE as a state log")
    p.add_argument("--concrete", action="store_true", help="read state logs with the concrete reading")
    p.set_defaults(run=_command("cli.terms", "parse_command"))

    p = commands.add_parser(
        "query",
        help="interpret a query at a host",
        description="Print [[QUERY]] at NODE in FILE's model term (thesis §2.2), with its interface. "
        "QUERY is HOST, PARENT(q), CHILDREN(q), LINKED_TO(q) or HOSTED_AT(q).",
    )
    p.add_argument("file", metavar="FILE", help="a BGM model file (its model term is the bigraph)")
    p.add_argument("query", metavar="QUERY", help="the query, e.g. 'CHILDREN(PARENT(HOST))'")
    p.add_argument("--host", required=True, metavar="NODE", help="the node the query is relative to")
    p.add_argument(
        "--actor",
        action="append",
        default=[],
        metavar="NAME=NODE",
        help="a bigActor NAME hosted at NODE, for HOSTED_AT (repeatable)",
    )
    p.add_argument("--json", action="store_true", help="print a JSON object")
    reading(p)
    p.set_defaults(run=_command("cli.terms", "query_command"))

    p = commands.add_parser(
        "react",
        help="list the occurrences of reaction rules, or apply one",
        description="List every occurrence (decomposition B = C∘(R⊗id)∘d) of each rule of FILE in "
        "its model term, numbered from 1; with --apply K, print the result of the K-th.",
    )
    p.add_argument("file", metavar="FILE", help="a BGM model file (its rules, applied to its model term)")
    p.add_argument(
        "--rule",
        metavar="RULE",
        help="only this rule, with its arguments if it has parameters: 'MOVE_HOST_TO(street1)'",
    )
    p.add_argument("--host", metavar="NODE", help="the node HOST stands for in --rule")
    p.add_argument("--apply", type=int, metavar="K", help="apply the K-th occurrence and print the result")
    p.add_argument("--json", action="store_true", help="print JSON")
    bounded(p)
    reading(p)
    p.set_defaults(run=_command("cli.terms", "react_command"))

    p = commands.add_parser(
        "show",
        help="print a spec's initial configuration",
        description="Print the initial configuration ⟨α | host | μ | η | B⟩ of a .bas spec: the "
        "bigActors with their next command and environment, μ, η in request order, the bigraph.",
    )
    p.add_argument("spec", metavar="SPEC", help="a BigActor spec (.bas)")
    p.add_argument("--ascii", action="store_true", help="ASCII only (<, >, <=)")
    p.add_argument("--json", action="store_true", help="print the configuration as JSON")
    readings(p)
    p.set_defaults(run=_command("cli.run", "show_command"))

    p = commands.add_parser(
        "run",
        help="one execution of a spec",
        description="Run one execution of a .bas spec, each step chosen at random by a scheduler "
        "seeded with --seed (same seed, same execution, in every process).  Prints each label and "
        "the final configuration.  Exit 0: terminal; 1: stuck (not terminal, no rule applies: the "
        "waiting premises are printed); 3: --max-steps, --timeout or --max-memory reached, or Ctrl-C (the steps so far are printed and written).",
    )
    p.add_argument("spec", metavar="SPEC", help="a BigActor spec (.bas)")
    p.add_argument("--seed", type=int, default=0, help="the scheduler's seed (default 0)")
    p.add_argument("--schedule", choices=SCHEDULES, default="any", help="scheduling discipline (default any)")
    p.add_argument("--max-steps", type=int, default=1000, metavar="N", help="stop after N steps (default 1000)")
    p.add_argument("--trace-out", metavar="FILE", help="write the execution in the trace format")
    p.add_argument("--ascii", action="store_true", help="ASCII labels (<req : a, …>)")
    p.add_argument(
        "--json", action="store_true", help="print the steps and the configuration reached as JSON, at the end"
    )
    bounded(p)
    readings(p)
    p.set_defaults(run=_command("cli.run", "run_command"))

    p = commands.add_parser(
        "explore",
        help="explore every interleaving and check properties",
        description="Explore every configuration a .bas spec can reach (or every state of a BGM "
        "model's reactive system), breadth-first, and check properties over all of them; a violation "
        "is reported with a shortest execution to it.  Exit 0: every checked property holds over the "
        "whole space; 1: a violation; 2: bad input; 3: a bound was reached (or Ctrl-C) before a verdict.",
    )
    p.add_argument("file", metavar="SPEC|FILE.bgm", help="a BigActor spec (.bas), or a BGM model")
    p.add_argument(
        "--schedule",
        choices=SCHEDULES,
        default="any",
        help="restrict the interleavings: fcfs (Def 3.4), fcfs-actor, atomic-rw (Def 3.13)",
    )
    p.add_argument(
        "--check",
        metavar="P,…",
        help="properties: progress, terminates, feedback, partitioning, no-backchannel, fcfs, fcfs-actor, atomic-rw (checked, not imposed), current-observations (the proof obligation of Thms 3.2r, 3.3r), query-frame (of Thm 3.1r), or an "
        "invariant of the spec (default: progress and the spec's invariants; a BGM model: its %%property lines)",
    )
    p.add_argument(
        "--theorem",
        choices=THEOREMS,
        help="check a theorem: its hypotheses as monitors, its conclusion in every state they reach (D11); "
        "3.1r, 3.2r, 3.3r, 3.4r: the repaired statements of docs/ERRATA.md",
    )
    p.add_argument(
        "--without",
        action="append",
        default=[],
        metavar="HYPOTHESIS",
        help="with --theorem, leave a hypothesis out (repeatable), to see whether this system needs it: "
        "3.1 disjoint-areas; 3.2 single-actor, feedback, fcfs, empty-start, safe-start; 3.3 and 3.4 the "
        "same with atomic-rw or partitioning for single-actor; 5.4 partitioning-control, unobtrusive, consistent-start; "
        "3.1r disjoint-reached-areas; 3.2r–3.4r as 3.2–3.4 with strict-fcfs, strict-atomic-rw and total-host",
    )
    order = p.add_mutually_exclusive_group()
    order.add_argument("--bfs", action="store_true", help="breadth-first (the default: shortest counterexamples)")
    order.add_argument("--dfs", action="store_true", help="depth-first")
    p.add_argument("--max-states", type=_positive, metavar="N", help="stop after N states")
    p.add_argument("--max-depth", type=_positive, metavar="N", help="do not expand states deeper than N")
    p.add_argument(
        "--reduce",
        type=_reductions,
        default=REDUCTIONS,
        metavar="LIST",
        help="the reductions to apply where they are sound, or none (default: all, "
        f"{', '.join(REDUCTIONS)}): eta explores η as a multiset when nothing reads its order; por expands a "
        "state by one step of a bigActor's own (⟨fun⟩, ⟨req⟩) when nothing checked sees it",
    )
    p.add_argument(
        "--workers",
        type=_workers,
        default=None,
        metavar="N",
        help="processes that expand states, breadth-first (this one and N − 1 forked), where no monitor or reduction reads the "
        "transitions (the space and its counterexamples are those of one process); default auto: the "
        f"machine's cores once {PARALLEL_FROM} states are reached",
    )
    p.add_argument(
        "--symmetry",
        action="store_true",
        help="BGM models: explore one state per orbit of the renamings of names that map the model term onto "
        "itself and move no name a rule or a property reads (BigMC's dining ring: its rotations); the report "
        "gives the states both ways",
    )
    on_ray(p, "the workers as Ray actors", "as many as --workers, or as the cluster has CPUs")
    bounded(p)
    p.add_argument("--json", action="store_true", help="print the report as JSON")
    p.add_argument("--dot", metavar="FILE", help="write the state graph (Graphviz DOT), the counterexample in red")
    p.add_argument("--trace-out", metavar="FILE", help="write the counterexample in the trace format")
    p.add_argument(
        "--html", metavar="FILE", help="write the counterexample as an HTML page that steps through it (pictures)"
    )
    p.add_argument("--ascii", action="store_true", help="ASCII labels")
    p.add_argument("--bigmc", action="store_true", help="read a BGM model with BigMC's reading of id_Control (D1)")
    readings(p)
    p.set_defaults(run=_command("cli.explore", "explore_command"))

    p = commands.add_parser(
        "bmc",
        help="bounded model checking with z3: a violation within K steps",
        description="Encode a .bas spec's transition relation (Fig 3.13's rules, ground over the values "
        "its components take within K steps) for z3, and ask for a violation within K steps: a stuck "
        "configuration (progress) within K−1 steps, as explore --max-depth K expands them, or a broken "
        "invariant within K.  A violation is printed as explore prints it, a shortest one, taken again "
        "by the rules themselves.  Exit 0: none within K steps; 1: a violation; 2: bad input, or a "
        "construct outside bmc's fragment (new, the semantics of Fig 3.6 and Ch. 5); 3: a bound (or "
        "Ctrl-C) before depth K.",
    )
    p.add_argument("file", metavar="SPEC", help="a BigActor spec (.bas)")
    p.add_argument("--depth", type=_positive, required=True, metavar="K", help="the steps to look within")
    p.add_argument("--check", metavar="P,…", help=BMC_HELP)
    p.add_argument(
        "--theorem",
        choices=THEOREMS,
        metavar="T",
        help=f"Theorem {', '.join(BMC_THEOREMS)} (the others are explore's; vacuous: exit 3): its hypotheses on c0 choose the initial configurations, those on "
        "executions (explore's monitors) are checked on each execution z3 proposes, and the shortest within them "
        "to an unsafe configuration is the answer",
    )
    p.add_argument(
        "--without",
        action="append",
        default=[],
        metavar="HYPOTHESIS",
        help="with --theorem, leave a hypothesis out (repeatable), as explore's --without",
    )
    bounded(p)
    p.add_argument("--json", action="store_true", help="print the report as JSON")
    p.add_argument("--ascii", action="store_true", help="ASCII labels")
    readings(p)
    p.set_defaults(run=_command("cli.bmc", "bmc_command"))

    p = commands.add_parser(
        "areas",
        help="areas of influence and of observation of each bigActor",
        description="Print, for each bigActor of a spec at its initial configuration, its area of influence "
        "(Def 3.5) and reachable area (Def 3.6), its area of observation (Def 3.7) and reachable area "
        "(Def 3.8), and Theorem 3.1's condition for every pair.",
    )
    p.add_argument("spec", metavar="SPEC", help="a BigActor spec (.bas)")
    p.add_argument("--json", action="store_true", help="print the areas as JSON")
    bounded(p)
    readings(p)
    p.set_defaults(run=_command("cli.explore", "areas_command"))

    p = commands.add_parser(
        "check-trace",
        help="check a recorded trace against the semantics",
        description="Replay TRACE (the trace format, JSON Lines) from SPEC's initial configuration over "
        "every candidate configuration, and accept it with a derivation or reject it at the first event "
        "no rule explains, saying why.  A state log (one bigraph term per line, as the original runtime "
        "wrote them) is checked against a BGM model instead: SPEC is then the model, or a directory whose "
        "models are the candidates.  TRACE may be a directory: each of its traces (*.jsonl, *.log) is checked "
        "as it would be alone, on the machine's cores or as Ray tasks, a line each as the verdicts come.  Exit 0 "
        "accepted, 1 rejected, 2 input error, 3 unknown: --timeout, --max-memory or Ctrl-C came first (the events "
        "explained so far are said); a directory's, its worst trace's.",
    )
    p.add_argument(
        "spec", metavar="SPEC", help="a BigActor spec (.bas); for state logs, a BGM model or a directory of them"
    )
    p.add_argument("trace", metavar="TRACE", help="a trace (docs/TRACE_FORMAT.md), a state log, or a directory of them")
    p.add_argument(
        "--format", choices=["auto", "jsonl", "state-log"], default="auto", help="the trace's format (default: auto)"
    )
    p.add_argument("--partial", action="store_true", help="the trace may leave out fun, rcv, req, new and nil steps")
    p.add_argument(
        "--max-inserted",
        type=int,
        default=2,
        metavar="N",
        help="for a partial trace (--partial, or complete: false in its header): at most N unlogged steps before an event (default 2)",
    )
    p.add_argument("--rules", choices=["bars"], help="state logs: also the original runtime's move/connect rules")
    p.add_argument(
        "--derivation",
        metavar="FILE",
        help="write the derivation to FILE (JSON Lines, one step a line) as the trace determines it, instead of "
        "keeping it to print: memory then does not grow with the trace",
    )
    p.add_argument(
        "--follow",
        action="store_true",
        help="check a trace that is still being written: print each step of the derivation as the events "
        "determine it, and wait for more at the end of the file, until a rejection, --timeout or Ctrl-C",
    )
    p.add_argument(
        "--workers",
        type=_workers,
        default=None,
        metavar="N",
        help="a directory of traces: the processes that check them, on this machine (default auto: its cores)",
    )
    on_ray(p, "a directory of traces: each checked as a Ray task", "one task per CPU at a time")
    p.add_argument("--json", action="store_true", help="print the verdict as JSON")
    bounded(p)
    readings(p)
    p.set_defaults(run=_command("cli.check_trace", "check_trace_command"))

    p = commands.add_parser(
        "repl",
        help="step a spec's configurations by hand",
        description="An interactive session on a .bas spec: see every enabled transition with its label, take "
        "one, go back and take another (the session is a tree: nothing visited is lost), inspect the bigraph, "
        "the hosts, μ and η, ask why something waits, explore from here, save the path as a trace or replay "
        "one.  `help` in the session lists the commands.  When stdin is not a terminal (or with --script) "
        "it reads one command per line and prints the session's transcript.  Exit 0: every command was "
        "carried out; 2: one was not (its error is printed, the session goes on).",
    )
    p.add_argument("spec", metavar="SPEC", help="a BigActor spec (.bas)")
    p.add_argument("--script", metavar="FILE", help="read the commands from FILE instead of the terminal")
    bounded(p)  # each check and run of the session
    readings(p)
    p.set_defaults(run=_command("repl.shell", "repl_command"))

    p = commands.add_parser(
        "render",
        help="draw a bigraph or a configuration (SVG)",
        description="Draw a BGM model's term, or a spec's initial configuration, as the thesis draws them: "
        "regions as dashed rectangles, nodes as nested rounded shapes labelled id : Control, sites grey, "
        "ports as dots, links as lines (outer names on top), each bigActor as a badge on its host and μ, η "
        "beside.  Laid out by Graphviz's dot, or graphviz-pure (the pictures extra).",
    )
    p.add_argument("file", metavar="FILE|SPEC", help="a BGM model file, or a BigActor spec (.bas)")
    p.add_argument(
        "-o",
        "--output",
        metavar="OUT",
        help="where to write: a .svg or .dot file, or - for the standard output (default: FILE's name with "
        ".svg or .dot, or the trace's with .html, here)",
    )
    p.add_argument(
        "--trace",
        metavar="TRACE",
        help="draw a trace of SPEC (JSON Lines: a run, a counterexample, a saved REPL path) as an HTML page that steps through it",
    )
    p.add_argument(
        "--format",
        choices=["svg", "dot"],
        help="svg, or the DOT text (default: from OUT's suffix, else svg)",
    )
    p.add_argument("--bigmc", action="store_true", help="read a BGM model with BigMC's reading of id_Control (D1)")
    readings(p)
    p.set_defaults(run=_command("pictures.render", "render_command"))
    for command in _commands(top).choices.values():  # the shell completes file names where a file goes
        for action in command._actions:
            if action.dest in FILE_ARGUMENTS:
                action.complete = shtab.FILE  # type: ignore[attr-defined]
    return top


FILE_ARGUMENTS = frozenset(
    {"file", "files", "spec", "trace", "trace_out", "dot", "html", "output", "script", "derivation"}
)
"""The arguments that name files (for the shell's completion)."""


def _commands(parser: argparse.ArgumentParser) -> argparse._SubParsersAction:
    """The parser's subcommands (argparse keeps them among its actions)."""
    return next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))


def _did_you_mean(parser: argparse.ArgumentParser, extra: list[str]) -> str:
    """`` (did you mean --check?)`` for a misspelt option, or nothing."""
    import difflib

    options = [o for a in parser._actions for o in a.option_strings]
    for word in extra:
        if word.startswith("--"):
            close = difflib.get_close_matches(word.split("=")[0], options, n=1)
            if close:
                return f" (did you mean {close[0]}?)"
    return ""


def _version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("bigactor-semantics")
    except PackageNotFoundError:  # run from a checkout that was never installed
        return "unknown (not installed)"


def _positive(text: str) -> int:
    value = int(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"{text}: must be a positive number")
    return value


def _workers(text: str) -> int | None:
    """``auto`` (None), or a positive number."""
    if text == "auto":
        return None
    if not text.isdigit():
        raise argparse.ArgumentTypeError(f"{text}: a number of processes (1, 2, …) or auto")
    return _positive(text)


def _reductions(text: str) -> tuple[str, ...]:
    """``none``, or reductions by name, comma-separated."""
    if text == "none":
        return ()
    names = tuple(n.strip() for n in text.split(","))
    unknown = [n for n in names if n not in REDUCTIONS]
    if unknown:
        raise argparse.ArgumentTypeError(
            f"{', '.join(unknown)}: no such reduction (known: {', '.join(REDUCTIONS)}, none)"
        )
    return names


def _seconds(text: str) -> float:
    """A time bound: a finite number of seconds, 0 or more (``nan`` and ``inf`` bound nothing)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text}: not a number of seconds") from None
    if not math.isfinite(value) or value < 0:
        raise argparse.ArgumentTypeError(f"{text}: must be a finite number of seconds, 0 or more")
    return value


def _default_memory() -> int | None:
    try:
        return int(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") * 0.75 / 2**20)
    except (ValueError, OSError, AttributeError):  # pragma: no cover - not a POSIX system
        return None


UNPRINTABLE = re.compile(r"[\x00-\x08\x0b\x0c\x0e-\x1f\x7f-\x9f\ud800-\udfff]")


class Printable:
    """A text stream that writes the characters a terminal would obey rather than show
    (escape sequences, other controls, lone surrogates) as ``\\xNN`` / ``\\uNNNN``: what
    comes from the user's input is printed, never executed by the terminal."""

    def __init__(self, stream: TextIO) -> None:
        self.stream = stream

    def write(self, text: str) -> int:
        try:
            return self.stream.write(UNPRINTABLE.sub(_escaped, text))
        except BrokenPipeError:  # the reader has gone (`| head`): go on quietly, to the true exit status
            self._gone()
            return len(text)

    def flush(self) -> None:
        try:
            self.stream.flush()
        except BrokenPipeError:
            self._gone()

    def _gone(self) -> None:
        if self.stream is sys.stdout:
            silence_stdout()  # what is still buffered for the closed pipe goes nowhere at exit
        self.stream = open(os.devnull, "w", encoding="utf-8")

    def __getattr__(self, name: str):
        return getattr(self.stream, name)


def _escaped(m: re.Match[str]) -> str:
    code = ord(m.group())
    return f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}"


def main(argv: Sequence[str] | None = None, stdout=None, stderr=None, stdin=None, *, process: bool = False) -> int:
    """Run the command line; returns the exit status.  ``process``: this is the whole
    process (``bigactor``), which ends with the command."""
    stdout = stdout or sys.stdout
    stderr = stderr or sys.stderr
    stdin = stdin or sys.stdin
    parser = _parser()
    try:
        args, extra = parser.parse_known_args(argv)
        if extra:  # said with the command's usage, not the top level's
            command = _commands(parser).choices[args.command]
            command.error(f"unrecognized arguments: {' '.join(extra)}{_did_you_mean(command, extra)}")
    except SystemExit as e:  # argparse has printed the usage error or the help
        return int(e.code or 0)
    args.stdout, args.stderr, args.stdin = Printable(stdout), Printable(stderr), stdin
    return run_command(args, stderr, for_good=process)


def run_command(args: argparse.Namespace, stderr: TextIO, *, for_good: bool = False) -> int:
    """The command ``args`` names, run: its exit status, and its errors said on
    ``stderr`` as the command line says them (a directory's traces are each checked so,
    in a worker, a Ray task's process too).  ``for_good``: the process ends with the command."""
    limit_inputs(args.max_input * 1024 * 1024)
    # A spec's numbers are the user's, however long they grow (Python guards int↔text
    # conversion at 4300 digits against hostile input; a spec is not that).
    sys.set_int_max_str_digits(0)
    try:
        with stoppable(for_good=for_good):
            return args.run(args)
    except UserError as e:
        print(f"bigactor: {e}", file=stderr)
        if shown := excerpt(e.position):
            print(shown, file=stderr)
        return 2
    except RecursionError:
        print("bigactor: the input nests deeper than this reader can follow (Python's recursion limit)", file=stderr)
        return 2
    except KeyboardInterrupt:
        print("bigactor: interrupted", file=stderr)
        return 130
    except OverBudget as e:  # a bound reached in a command that keeps no partial result
        print(f"bigactor: stopped by {stop_of(e)} before a result", file=stderr)
        return 3
    except MemoryError:
        print(
            "bigactor: out of memory: the input asks for more than this machine has (a bound, e.g. "
            "--max-memory or --max-states, stops short of it)",
            file=stderr,
        )
        return 3
    except OSError as e:
        if isinstance(e, BrokenPipeError):
            raise
        where = f"{e.filename}: " if e.filename else ""
        print(f"bigactor: {where}{e.strerror or e}", file=stderr)
        return 2
    except BrokenPipeError:  # the reader of our output went away: entry_point's business
        raise
    except Exception as e:  # a bug: one line for the user, the traceback on request
        if os.environ.get("BIGACTOR_DEBUG"):
            raise
        print(
            f"bigactor: internal error, please report it with the command that caused it "
            f"(BIGACTOR_DEBUG=1 shows the traceback): {type(e).__name__}: {e}",
            file=stderr,
        )
        return 70


def entry_point() -> None:
    try:
        sys.exit(main(process=True))
    except BrokenPipeError:  # the reader of our output went away (`| head`)
        silence_stdout()
        sys.exit(0)
