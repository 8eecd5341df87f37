"""The commands of ``bigactor repl``: stepping a configuration by hand.

Each command is one method whose docstring is its help (the first line is the summary
``help`` lists).  A command that cannot be carried out raises :class:`CommandError`,
whose text the session prints as one line before it goes on.  Nothing here reads the
terminal: :mod:`checker.repl.shell` feeds lines in, from prompt_toolkit or from stdin.


    >>> import io
    >>> from specs.language import load_spec
    >>> from checker.repl.shell import scripted
    >>> out = io.StringIO()
    >>> scripted(Repl(load_spec("paper_examples/ex3_5_app2_social2.bas"), "ex35", out), ["step 1"])
    0
    >>> out.getvalue().splitlines()[1]
    '  #1: ⟨req : app2, control(MOVE_HOST_TO(street1))⟩'
"""

from __future__ import annotations

import inspect
import math
import shlex
from collections.abc import Callable
from typing import TextIO

from checker.engine.budget import UNBOUNDED, Bounds, anew
from checker.engine.checking import UnknownProperty, explore_system, property_names
from checker.engine.choices import SCHEDULES
from checker.engine.properties import BIGACTOR_PROPERTIES
from checker.engine.scheduling import SeededScheduler
from checker.engine.simulate import simulate
from checker.loading import UserError, write_text
from checker.pictures.drawing import configuration_dot
from checker.pictures.render import svg
from checker.repl.session import Session
from checker.reports.configuration_diff import configuration_diff
from checker.reports.exploration import Shown, print_report
from checker.reports.occurrences import occurrence_text
from checker.reports.pretty import (
    actors_lines,
    as_text,
    bigraph_lines,
    configuration_text,
    messages_lines,
    requests_lines,
)
from checker.reports.trace_verdicts import verdict_lines
from checker.traces.check import derivation_steps, load_checked
from checker.traces.writing import trace_text, write_trace
from semantics.bigactors.configuration import ActorConfiguration
from semantics.bigactors.executions import BigActorSystem, explain
from semantics.bigactors.rules import why_no_occurrence
from semantics.bigactors.system import System
from semantics.bigraphs.matching import occurrences
from semantics.bigraphs.queries import QueryUndefined, interpret, parse_query
from semantics.bigraphs.terms import format_term
from semantics.errors import RuleError, SourceError
from semantics.transitions import Transition


class CommandError(Exception):
    """A command that cannot be carried out: one line, and the session goes on."""


def _term_lines(c) -> list[str]:
    return [format_term(c.bigraph)] if not isinstance(c, ActorConfiguration) else ["no bigraph (actor semantics)"]


SECTIONS: dict[str, Callable] = {
    "actors": actors_lines,
    "mailbox": messages_lines,
    "requests": requests_lines,
    "bigraph": bigraph_lines,
    "term": _term_lines,
}


ORDER = (
    "show",
    "render",
    "enabled",
    "step",
    "run",
    "back",
    "forward",
    "goto",
    "history",
    "why",
    "diff",
    "query",
    "matches",
    "check",
    "save",
    "load",
    "help",
    "quit",
)
"""The commands, in the order help lists them."""


class Repl:
    """A session on one spec, and the commands that read and move it."""

    def __init__(self, system: System, spec: str, out: TextIO, bounds: Bounds = UNBOUNDED) -> None:
        self.system = system
        self.bounds = bounds
        """The session's --timeout and --max-memory: each check and run keeps them."""
        self.spec = spec
        self.session = Session(system)
        self.out = out
        self.commands: dict[str, Callable[[list[str]], None]] = {name: getattr(self, f"do_{name}") for name in ORDER}

    # -- the loop's interface ------------------------------------------------

    def prompt(self) -> str:
        return f"{self.system.name} #{self.session.here}> "

    def execute(self, line: str) -> bool:
        """Carry out one command line; False if it failed (its error is printed)."""
        anew()  # a Ctrl-C of the last command is over
        if line.lstrip().startswith("#"):
            return True
        try:
            words = shlex.split(line)
        except ValueError as e:
            self._error(f"cannot read the line: {e}")
            return False
        if not words:
            return True
        name, *arguments = words
        command = self.commands.get(self.aliases().get(name, name))
        if command is None:
            self._error(f"{name}: no such command (help lists them)")
            return False
        try:
            command(arguments)
        except (CommandError, UserError) as e:
            self._error(str(e))
            return False
        except RecursionError:
            self._error("the command nests deeper than this reader can follow (Python's recursion limit)")
            return False
        return True

    @staticmethod
    def aliases() -> dict[str, str]:
        return {"exit": "quit", "?": "help"}

    def _error(self, text: str) -> None:
        self.print(f"error: {text}")

    def print(self, text: str = "") -> None:
        print(text, file=self.out, flush=True)

    # -- looking ---------------------------------------------------------------

    def do_help(self, words: list[str]) -> None:
        """help [COMMAND] — the commands, or one command's help."""
        if words:
            name = self.aliases().get(words[0], words[0])
            if name not in self.commands:
                raise CommandError(f"{words[0]}: no such command")
            self.print(inspect.cleandoc(self.commands[name].__doc__))
            return
        for command in self.commands.values():
            self.print(f"  {command.__doc__.strip().splitlines()[0]}")
        self.print("Ctrl-C interrupts a long run or check; Ctrl-D (or quit) leaves.")

    def do_show(self, words: list[str]) -> None:
        """show [actors|mailbox|requests|bigraph|term|--svg FILE] — the current configuration ⟨α | host | μ | η | B⟩.

        Without an argument, every part: the bigActors with their host, next command
        and variables; μ; η in request order; the bigraph as an indented tree and as a
        term.  With one, only that part."""
        c = self.session.configuration
        if words and words[0] == "--svg":
            self.do_render(words[1:])
            return
        if words and (words[0] not in SECTIONS or len(words) > 1):
            raise CommandError(f"show {' '.join(words)}: expected one of {', '.join(SECTIONS)}")
        self.print(f"#{self.session.here}, {self._where()}")
        self.print(as_text(SECTIONS[words[0]](c)) if words else configuration_text(c))

    def do_render(self, words: list[str]) -> None:
        """render FILE — draw the configuration here (SVG; FILE.dot for the DOT text): the bigraph, each bigActor on its host, μ and η beside.

        The nodes the step into here matched are outlined in red."""
        if len(words) != 1:
            raise CommandError("render FILE: one file name (.svg, or .dot for the DOT text)")
        step = self.session.current.step
        changed = step.matched if step is not None and step.matched else frozenset()
        dot = configuration_dot(self.session.configuration, f"{self.system.name} #{self.session.here}", changed)
        text = dot if words[0].endswith(".dot") else svg(dot)
        write_text(words[0], text)
        self.print(f"  wrote {words[0]}")

    def do_enabled(self, words: list[str]) -> None:
        """enabled — the transitions enabled here, numbered for step, with their labels (Fig 3.13).

        A transition already taken from here says which configuration it led to."""
        self._no_arguments("enabled", words)
        enabled = self.session.enabled()
        for k, t in enumerate(enabled, 1):
            seen = self.session.child_by(t)
            self.print(f"  {k}. {t.label}" + (f"   → #{seen.number}" if seen else ""))
        if not enabled:
            self.print(f"  none — {self.status()}")

    def _where(self) -> str:
        depth = self.session.depth()
        return "the initial configuration" if depth == 0 else f"{_count(depth, 'step')} from the start"

    def status(self) -> str:
        c = self.session.configuration
        enabled = self.session.enabled()
        if enabled:
            return f"{_count(len(enabled), 'transition')} enabled"
        if c.is_terminal():
            return "terminal (Def 3.9): every bigActor has ended and nothing is pending"
        return "stuck: not terminal, and no rule applies (Def 3.10); why says what waits"

    def do_why(self, words: list[str]) -> None:
        """why [ACTOR|N] — why a waiting bigActor or pending request cannot move: the false premise and its values.

        N is a request's number in show requests; with no argument, everything that
        waits here."""
        c = self.session.configuration
        refusals = explain(self.system, c)
        if words:
            target = " ".join(words)
            if target.lstrip("#").isdigit() and not any(a == target for a, _ in c.actors):
                k = int(target.lstrip("#"))
                if not 1 <= k <= len(c.requests):
                    raise CommandError(f"why {target}: {_count(len(c.requests), 'request')} pending (numbered from 1)")
                request = c.requests[k - 1]
                refusals = [r for r in refusals if r.request is request]
                if not refusals:
                    self.print(f"  {request} can be served: {self._serving(request)}")
                    return
            elif target in c.alpha or target in dict(c.hosts) or any(r.actor == target for r in c.requests):
                refusals = [r for r in refusals if r.actor == target]
                if not refusals:
                    self.print(f"  {target} does not wait: " + self._moves(target))
                    return
            else:
                raise CommandError(f"why {target}: neither a bigActor nor a request number here")
        for refusal in refusals:
            self.print(f"  {refusal}")
        if not refusals:
            self.print(f"  nothing waits: {self.status()}")

    def _serving(self, request) -> str:
        found = [f"{k}. {t.label}" for k, t in enumerate(self.session.enabled(), 1) if t.served is request]
        return ", ".join(found)

    def _moves(self, actor: str) -> str:
        found = [f"{k}. {t.label}" for k, t in enumerate(self.session.enabled(), 1) if t.label.actor == actor]
        if found:
            return ", ".join(found)
        return "it has ended" if actor not in self.session.configuration.alpha else "nothing enabled"

    def do_query(self, words: list[str]) -> None:
        """query NODE|ACTOR QUERY — the observation [[QUERY]] at a node (or at a bigActor's host) of the bigraph here (§2.2)."""
        if len(words) < 2:
            raise CommandError("query NODE|ACTOR QUERY: say where and what, e.g. query app2 'CHILDREN(PARENT(HOST))'")
        c = self.session.configuration
        if isinstance(c, ActorConfiguration):
            raise CommandError("there is no bigraph to query (actor semantics)")
        where = self._node(words[0], "query")
        try:
            query = parse_query(" ".join(words[1:]))
            result = interpret(query, c.bigraph, where, c.hosted)
        except SourceError as e:
            raise CommandError(str(e)) from None
        except QueryUndefined as e:
            self.print(f"  undefined (D3): {e}")
            return
        if isinstance(result, tuple):
            self.print("  {" + ", ".join(result) + "}")
        else:
            self.print(f"  {format_term(result)}")
            self.print(f"    : {result.inner_face} → {result.outer_face}")

    def _node(self, name: str, command: str) -> str:
        """A node of the bigraph, or the host of a bigActor."""
        c = self.session.configuration
        if name in c.bigraph:
            return name
        host = c.host(name)
        if host is not None:
            return host
        if name in c.alpha:
            raise CommandError(f"{command}: {name} is not hosted anywhere")
        raise CommandError(f"{command}: {name} is neither a node of the bigraph nor a hosted bigActor")

    def do_matches(self, words: list[str]) -> None:
        """matches [RULE [ARG…]] [at NODE|ACTOR] — the occurrences of a rule's redex in the bigraph here.

        RULE may be written as a call: MOVE_HOST_TO(street1).  A rule that uses HOST
        needs at: a node, or a bigActor (its host); for a bigActor, each occurrence also
        says whether the reaction is local to it (⟨ctr⟩'s premise, D4).  With no
        RULE, the model's rules."""
        c = self.session.configuration
        model = self.system.model
        if model is None or isinstance(c, ActorConfiguration):
            raise CommandError("there are no reaction rules here (actor semantics)")
        if not words:
            for template in model.templates:
                self.print(f"  {template.signature_text()}")
            return
        actor = None
        host = None
        if "at" in words:
            k = words.index("at")
            if k + 2 != len(words):
                raise CommandError("matches RULE [ARG…] at NODE|ACTOR: at names one place, at the end")
            host = self._node(words[k + 1], "matches")
            actor = words[k + 1] if words[k + 1] not in c.bigraph else None
            words = words[:k]
        call = words[0] if len(words) == 1 else f"{words[0]}({', '.join(words[1:])})"
        try:
            if model.rule(call.split("(")[0]).uses_host and host is None:
                raise CommandError(f"{call} uses HOST: say where, e.g. matches {call} at {next(iter(c.alpha), 'NODE')}")
            rule = model.instantiate(call, c.bigraph, host)
        except RuleError as e:
            raise CommandError(str(e)) from None
        found = list(occurrences(c.bigraph, rule.redex, rule.literal))
        locality = self.system.locality_of(actor) if actor is not None else None
        for k, occurrence in enumerate(found, 1):
            line = f"  {k}. {occurrence_text(c.bigraph, rule, occurrence)}"
            if locality is not None:
                verdict = locality.check(rule, occurrence, c.bigraph, host)
                line += f"   local to {actor}" if verdict.holds else f"   NOT local to {actor}: {verdict.reason}"
            self.print(line)
        if not found:
            self.print(f"  no occurrence: {why_no_occurrence(c.bigraph, rule)}")

    def do_diff(self, words: list[str]) -> None:
        """diff — what the step into here changed: bigActors, hosts, μ, η and the bigraph's edits."""
        self._no_arguments("diff", words)
        visit = self.session.current
        if visit.parent is None:
            raise CommandError("this is the initial configuration: no step led here")
        before = self.session.visits[visit.parent].configuration
        self.print(f"  #{visit.parent} → #{visit.number}: {visit.step.label}")
        for line in configuration_diff(before, visit.configuration):
            self.print(f"    {line}")

    # -- moving ----------------------------------------------------------------

    def do_step(self, words: list[str]) -> None:
        """step N | step LABEL — take the N-th enabled transition, or the one whose label starts with LABEL.

        A label is written as enabled prints it, with or without ⟨ ⟩ and punctuation,
        and may be cut short: step ctr app2, step req app2 control(MOVE_HOST_TO(street1))."""
        if not words:
            raise CommandError("step N | step LABEL: which transition? (enabled lists them)")
        self._report_step(self.session.take(self._chosen(words)))
        self.print(f"  {self.status()}")

    def _chosen(self, words: list[str]) -> Transition:
        enabled = self.session.enabled()
        if not enabled:
            raise CommandError(f"nothing to step: {self.status()}")
        text = " ".join(words)
        if len(words) == 1 and text.isdigit():
            k = int(text)
            if not 1 <= k <= len(enabled):
                raise CommandError(f"step {k}: {_count(len(enabled), 'transition')} enabled (numbered from 1)")
            return enabled[k - 1]
        wanted = label_words(text)
        found = [(k, t) for k, t in enumerate(enabled, 1) if label_words(str(t.label)).startswith(wanted)]
        whole = [(k, t) for k, t in found if _at_word_end(label_words(str(t.label)), wanted)]
        found = whole or found
        if not found:
            raise CommandError(f"step {text}: no enabled transition has such a label (enabled lists them)")
        if len(found) > 1:
            listed = "; ".join(f"{k}. {t.label}" for k, t in found)
            raise CommandError(f"step {text}: {len(found)} enabled transitions fit ({listed}): say which by number")
        return found[0][1]

    def _report_step(self, visit) -> None:
        t = visit.step
        self.print(f"  #{visit.number}: {t.label}" + (f"   printed: {t.output}" if t.output is not None else ""))

    def do_run(self, words: list[str]) -> None:
        """run K [--seed S] [--schedule any|fcfs|fcfs-actor|atomic-rw] — take up to K steps chosen by a seeded scheduler.

        The same seed takes the same steps (as bigactor run does).  A schedule is
        kept from the start of the session: the steps so far must keep it too."""
        options = _options(words, {"--seed": int, "--schedule": str})
        positional = options.pop("", [])
        if len(positional) != 1 or not positional[0].isdigit():
            raise CommandError("run K [--seed S] [--schedule S]: K, the number of steps, is needed")
        schedule = options.get("--schedule", "any")
        if schedule not in SCHEDULES:
            raise CommandError(f"--schedule {schedule}: unknown (known: {', '.join(SCHEDULES)})")
        try:
            scheduler = SeededScheduler(self.system, options.get("--seed", 0), schedule, self.session.path())
        except ValueError as e:
            raise CommandError(f"cannot run with --schedule {schedule} from here: {e}") from None
        here = self.session.execution()
        run = simulate(
            BigActorSystem(self.system),
            scheduler.choose,
            max_steps=int(positional[0]),
            start=here,
            on_step=lambda _, t: self._report_step(self.session.take(t)),
            timeout=self.bounds.timeout,
            max_memory_mb=self.bounds.max_memory_mb,
        )
        taken = len(run.path) - len(here)
        if run.stop is not None:
            self.print(f"  stopped by {run.stop} after {_count(taken, 'step')}")
        kept = f"; none of them keeps {schedule}" if run.blocked else ""
        self.print(f"  {_count(taken, 'step')} taken; {self.status()}{kept}")

    def do_back(self, words: list[str]) -> None:
        """back [K] — go back K steps (1 by default) towards the start; forward returns."""
        k = 1
        if words:
            if len(words) > 1 or not words[0].isdigit():
                raise CommandError("back [K]: K is a number of steps")
            k = int(words[0])
        if self.session.current.parent is None:
            raise CommandError("already at the initial configuration (#0)")
        visit = self.session.back(k)
        self.print(f"  at #{visit.number}, {self._where()}; {self.status()}")

    def do_forward(self, words: list[str]) -> None:
        """forward — go to the configuration this one was last left for (undo back)."""
        self._no_arguments("forward", words)
        visit = self.session.forward()
        if visit is None:
            raise CommandError("nothing to go forward to: no step has been taken from here")
        self._report_step(visit)
        self.print(f"  {self.status()}")

    def do_goto(self, words: list[str]) -> None:
        """goto N — go to configuration #N of the history."""
        if len(words) != 1 or not words[0].lstrip("#").isdigit():
            raise CommandError("goto N: N is a configuration's number (history lists them)")
        try:
            visit = self.session.goto(int(words[0].lstrip("#")))
        except IndexError as e:
            raise CommandError(str(e)) from None
        self.print(f"  at #{visit.number}, {self._where()}; {self.status()}")

    def do_history(self, words: list[str]) -> None:
        """history — the tree of the configurations visited, each with the step that led to it; * marks here."""
        self._no_arguments("history", words)
        visits = self.session.visits

        def walk(number: int, first: str, rest: str) -> None:
            # a chain keeps its column; where paths branch, each branch is drawn under it
            while True:
                visit = visits[number]
                mark = "*" if number == self.session.here else " "
                what = "start" if visit.step is None else str(visit.step.label)
                self.print(f" {mark} {first}#{number} {what}")
                first = rest
                if len(visit.children) != 1:
                    break
                number = visit.children[0]
            for k, child in enumerate(visit.children):
                last = k == len(visit.children) - 1
                walk(child, rest + ("└ " if last else "├ "), rest + ("  " if last else "│ "))

        walk(0, "", "")

    # -- checking and files ----------------------------------------------------

    def do_check(self, words: list[str]) -> None:
        """check [P,…] [--schedule S] [--max-states N] [--max-depth N] [--timeout S] — explore every interleaving from here.

        P: progress, terminates, feedback, partitioning, no-backchannel, or an invariant
        of the spec (default: progress and the invariants).  A violation is shown as
        the shortest execution from here to it; Ctrl-C stops with what was explored."""
        options = _options(words, {"--schedule": str, "--max-states": int, "--max-depth": int, "--timeout": float})
        positional = options.pop("", [])
        if len(positional) > 1:
            raise CommandError("check [P,…]: the properties are one comma-separated word")
        try:
            names = property_names(self.system, positional[0] if positional else None)
        except UnknownProperty as e:
            raise CommandError(str(e)) from None
        schedule = options.get("--schedule", "any")
        if schedule not in SCHEDULES:
            raise CommandError(f"--schedule {schedule}: unknown (known: {', '.join(SCHEDULES)})")
        for option in ("--max-states", "--max-depth"):
            if options.get(option) is not None and options[option] <= 0:
                raise CommandError(f"{option} {options[option]}: must be a positive number")
        timeout = options.get("--timeout")
        if timeout is not None and not (math.isfinite(timeout) and timeout >= 0):
            raise CommandError(f"--timeout {timeout}: must be a finite number of seconds, 0 or more")
        bounds = Bounds(
            options.get("--max-states"),
            options.get("--max-depth"),
            self.bounds.timeout if timeout is None else timeout,
            self.bounds.max_memory_mb,
        )
        space, found = explore_system(
            self.system,
            names,
            schedule=schedule,
            bounds=bounds,
            start=self.session.configuration,
        )
        header = {
            "spec": f"{self.spec} from #{self.session.here}",
            "semantics": self.system.semantics,
            "schedule": schedule,
        }
        print_report(Shown(self.out), space, found, header)

    def do_save(self, words: list[str]) -> None:
        """save FILE — write the execution from the start to here in the trace format (JSON Lines)."""
        if len(words) != 1:
            raise CommandError("save FILE: one file name")
        write_trace(words[0], trace_text(self.system, self.spec, self.session.execution()))
        self.print(f"  wrote {_count(self.session.depth(), 'event')} to {words[0]}")

    def do_load(self, words: list[str]) -> None:
        """load FILE — replay a trace from the start, stopping at the first event that does not apply, with why.

        The configurations it passes through join the history; the session ends at the
        last one the trace explains."""
        if len(words) != 1:
            raise CommandError("load FILE: one trace file")
        verdict = load_checked(self.system, words[0])
        self.session.goto(0)
        for t in derivation_steps(self.system, verdict):
            self.session.take(t)
        for line in verdict_lines(verdict):
            self.print(line)
        self.print(f"  at #{self.session.here}, {self._where()}; {self.status()}")
        if verdict.verdict != "accepted":
            raise CommandError(
                f"{words[0]}: stopped at line {verdict.rejected_at.line}, the first event that does not apply"
            )

    def do_quit(self, words: list[str]) -> None:
        """quit — leave the session (so does Ctrl-D)."""
        raise EOFError

    def _no_arguments(self, name: str, words: list[str]) -> None:
        if words:
            raise CommandError(f"{name} takes no argument")

    # -- what completion offers ------------------------------------------------

    def completions(self, words: list[str], inside_call: bool = False) -> list[str]:
        """The words that may come next after ``words`` (the command and its arguments so
        far); ``inside_call``: within the parentheses of a query or a rule call."""
        if not words:
            return [*self.commands, *self.aliases()]
        c = self.session.configuration
        name = self.aliases().get(words[0], words[0])
        actors = [a for a, _ in c.actors]
        nodes = (
            sorted(v for v in c.bigraph.nodes if not v.startswith("#")) if not isinstance(c, ActorConfiguration) else []
        )
        queries = ["HOST", "PARENT(", "CHILDREN(", "LINKED_TO(", "HOSTED_AT("]
        rules = [t.name for t in self.system.model.templates] if self.system.model is not None else []
        table = {
            "help": list(self.commands),
            "show": [*SECTIONS, "--svg"],
            "step": [str(k) for k in range(1, len(self.session.enabled()) + 1)],
            "goto": [str(v.number) for v in self.session.visits],
            "back": [str(k) for k in range(1, self.session.depth() + 1)],
            "why": [*actors, *(str(k) for k in range(1, len(c.requests) + 1))],
            "query": queries if len(words) > 1 or inside_call else [*actors, *nodes],
            "matches": ([*nodes, "HOST"] if inside_call else rules if len(words) == 1 else ["at", *actors, *nodes]),
            "run": ["--seed", "--schedule", *SCHEDULES],
            "check": [
                *BIGACTOR_PROPERTIES,
                *(i.name for i in self.system.invariants),
                "--schedule",
                *SCHEDULES,
                "--max-states",
                "--max-depth",
                "--timeout",
            ],
        }
        return table.get(name, [])


def _count(n: int, thing: str) -> str:
    return f"{n} {thing}{'' if n == 1 else 's'}"


def label_words(text: str) -> str:
    """A label with its brackets and punctuation dropped, ASCII or not: what step compares."""
    for old, new in (("⟨", " "), ("⟩", " "), ("<=", "⇐"), ("<", " "), (">", " "), (",", " "), (" : ", " "), (":", " ")):
        text = text.replace(old, new)
    return " ".join(text.split())


def _at_word_end(label: str, wanted: str) -> bool:
    return len(label) == len(wanted) or label[len(wanted)] == " "


def _options(words: list[str], known: dict[str, type]) -> dict:
    """``--name value`` options of a command; the other words under ``""``."""
    found: dict = {"": []}
    k = 0
    while k < len(words):
        word = words[k]
        if word.startswith("--"):
            if word not in known:
                raise CommandError(f"{word}: unknown option (known: {', '.join(known)})")
            if k + 1 == len(words):
                raise CommandError(f"{word} needs a value")
            try:
                found[word] = known[word](words[k + 1])
            except ValueError:
                raise CommandError(f"{word} {words[k + 1]}: expected a {known[word].__name__}") from None
            k += 2
            continue
        found[""].append(word)
        k += 1
    return found
