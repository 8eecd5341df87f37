"""``bigactor repl SPEC``: step a spec's configurations by hand.

Interactive on a terminal (prompt_toolkit: line editing, history, tab completion of
commands, bigActor, node and rule names and transition numbers); otherwise it reads
one command per line from stdin and prints what the interactive session would, prompt
and command included, so that a script's output reads as a session transcript.

Exit status: 0 when every command was carried out, 2 when one was not (its error was
printed and the session went on), 130 on Ctrl-C while reading a script.


    >>> import io
    >>> from specs.language import load_spec
    >>> from checker.repl.commands import Repl
    >>> out = io.StringIO()
    >>> scripted(Repl(load_spec("paper_examples/ex3_5_app2_social2.bas"), "ex35", out), ["step 1", "show requests"])
    0
    >>> out.getvalue().splitlines()[-1]
    '  1. (app2, control(MOVE_HOST_TO(street1)))'
"""

from __future__ import annotations

import os
from argparse import Namespace
from collections.abc import Iterable, Iterator
from pathlib import Path

from prompt_toolkit import PromptSession
from prompt_toolkit.completion import CompleteEvent, Completer, Completion
from prompt_toolkit.document import Document
from prompt_toolkit.history import FileHistory, History, InMemoryHistory

from checker.engine.budget import Bounds
from checker.loading import load_system, read_text
from checker.repl.commands import Repl


def repl_command(args: Namespace) -> int:
    system = load_system(args.spec, args.reading)
    script = read_text(args.script).splitlines() if args.script else None
    repl = Repl(system, args.spec, args.stdout, Bounds(timeout=args.timeout, max_memory_mb=args.max_memory))
    repl.print(f"{system.name} ({system.semantics} semantics, {args.spec})")
    repl.print(f"#0 is the initial configuration; {repl.status()}.  help lists the commands.")
    stdin = args.stdin
    if script is not None or not (stdin.isatty() and args.stdout.isatty()):
        return scripted(repl, script if script is not None else stdin)
    return interactive(
        repl, PromptSession(history=_history(), completer=ReplCompleter(repl), complete_while_typing=False)
    )


def scripted(repl: Repl, lines: Iterable[str]) -> int:
    """One command per line, each echoed after the prompt as a terminal would show it."""
    status = 0
    try:
        for line in lines:
            line = line.rstrip("\n")
            repl.print(repl.prompt() + line)
            try:
                if not repl.execute(line):
                    status = 2
            except EOFError:
                break
    except KeyboardInterrupt:
        repl.print("interrupted")
        return 130
    return status


def interactive(repl: Repl, session: PromptSession) -> int:
    """Read commands until Ctrl-D or quit; Ctrl-C abandons the line being typed or the
    command being carried out, never the session."""
    status = 0
    while True:
        try:
            line = session.prompt(repl.prompt())
        except KeyboardInterrupt:
            continue
        except EOFError:
            return status
        try:
            if not repl.execute(line):
                status = 2
        except KeyboardInterrupt:
            repl.print("interrupted")
        except EOFError:
            return status


def _history() -> History:
    """Commands typed in earlier sessions, kept where the XDG base directories say."""
    state = Path(os.environ.get("XDG_STATE_HOME") or Path.home() / ".local" / "state") / "bigactor"
    try:
        state.mkdir(parents=True, exist_ok=True)
        path = state / "repl_history"
        path.touch()
        return FileHistory(str(path))
    except OSError:
        return InMemoryHistory()


class ReplCompleter(Completer):
    """Completes the word under the cursor from what the command expects there; inside
    a call (``CHILDREN(PAR``, ``MOVE_HOST_TO(str``), the part after the parenthesis."""

    def __init__(self, repl: Repl) -> None:
        self.repl = repl

    def get_completions(self, document: Document, complete_event: CompleteEvent) -> Iterator[Completion]:
        text = document.text_before_cursor
        words = text.split()
        if text and not text[-1].isspace() and words:
            current = words.pop()
        else:
            current = ""
        inside = max(current.rfind("("), current.rfind(","))
        fragment = current[inside + 1 :]
        candidates = self.repl.completions(words, inside >= 0)
        for candidate in dict.fromkeys(candidates):
            if candidate.startswith(fragment) and candidate != fragment:
                yield Completion(candidate, start_position=-len(fragment))
