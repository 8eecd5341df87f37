"""``bigactor render``: pictures of bigraphs and configurations, laid out by Graphviz.

The layout program is Graphviz's ``dot`` if it is on the PATH, else ``graphviz-pure``
(the PyPI package this project depends on, a ``dot``-compatible binary installed beside
the Python that runs us).  Without either, the DOT text is written instead and the
message says so.


    >>> from semantics.bigraphs.signature import Signature
    >>> from semantics.bigraphs.terms import parse_term
    >>> from checker.pictures.drawing import bigraph_dot
    >>> svg(bigraph_dot(parse_term("A[x].B", Signature.of(A=1, B=0)))).startswith("<?xml")
    True
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from argparse import Namespace
from pathlib import Path

from checker.loading import UserError, load_model, load_system, read_text, write_text
from checker.pictures.drawing import bigraph_dot, configuration_dot
from semantics.bigactors.configuration import Configuration
from semantics.bigraphs import display


class NoLayout(UserError):
    """No layout program: the DOT text is all there is."""


def layout_program() -> str | None:
    found = shutil.which("dot")
    if found:
        return found
    beside = Path(sys.executable).parent / "graphviz-pure"
    return str(beside) if beside.exists() else shutil.which("graphviz-pure")


def svg(dot: str) -> str:
    """Lay out DOT text as SVG; NoLayout if no layout program is installed."""
    program = layout_program()
    if program is None:
        raise NoLayout(
            "no layout program: install Graphviz's dot (apt install graphviz), or the pictures extra "
            "(pip install 'bigactor-semantics[pictures]', which brings graphviz-pure)"
        )
    done = subprocess.run([program, "-Tsvg"], input=dot, capture_output=True, text=True, timeout=120)
    if done.returncode != 0:
        last = (done.stderr.strip().splitlines() or ["(no message)"])[-1]
        raise UserError(f"{Path(program).name} could not lay the picture out: {last}")
    return done.stdout


def picture(thing) -> str | None:
    """The SVG of a bigraph or configuration, or None without a layout program (Jupyter then shows text)."""
    dot = configuration_dot(thing) if isinstance(thing, Configuration) else bigraph_dot(thing)
    try:
        return svg(dot)
    except UserError:
        return None


display.register(picture)


def render_command(args: Namespace) -> int:
    path = args.file
    if args.trace:
        return _trace_page(args)
    if Path(path).suffix == ".dot":  # a DOT file, e.g. explore --dot's state graph: laid out as it is
        dot = read_text(path)
    elif Path(path).suffix == ".bas":
        system = load_system(path, args.reading)
        dot = configuration_dot(system.initial(), system.name)
    else:
        model = load_model(path, bigmc=args.bigmc)
        if model.agent is None:
            raise UserError(f"{path}: the model has no model term to draw")
        dot = bigraph_dot(model.agent, Path(path).stem)
    fmt = args.format or ("dot" if (args.output or "").endswith(".dot") else "svg")
    out = args.output or str(Path(path).with_suffix(f".{fmt}").name)
    if out != "-":
        suffix = Path(out).suffix
        if suffix not in (".svg", ".dot"):
            raise UserError(
                f"{out}: render writes SVG (.svg) or DOT (.dot), not {suffix or 'a file without a suffix'} "
                "(-o - writes to standard output)"
            )
        if suffix != f".{fmt}":
            raise UserError(f"{out}: --format {fmt} writes a .{fmt} file")
    if fmt == "dot":
        return _written(args, out, dot, "DOT")
    try:
        text = svg(dot)
    except NoLayout as e:
        fallback = "the standard output" if out == "-" else str(Path(out).with_suffix(".dot"))
        if out == "-":
            print(dot, file=args.stdout)
        else:
            write_text(fallback, dot)
        raise UserError(f"{e}; the DOT text is in {fallback}") from None
    return _written(args, out, text, "")


def _written(args: Namespace, out: str, text: str, what: str) -> int:
    """Write ``text`` to ``out`` (``-``: the standard output), and say where."""
    if out == "-":
        args.stdout.write(text if text.endswith("\n") else text + "\n")
    else:
        write_text(out, text)
        print(f"wrote {out}" + (f" ({what})" if what else ""), file=args.stdout)
    return 0


def _trace_page(args: Namespace) -> int:
    from checker.pictures.trace_page import trace_page
    from checker.traces.check import derivation_steps, load_checked

    if Path(args.file).suffix != ".bas":
        raise UserError(f"{args.file}: --trace draws a trace of a spec (.bas)")
    system = load_system(args.file, args.reading)
    verdict = load_checked(system, args.trace)
    steps = derivation_steps(system, verdict)
    note = ""
    if verdict.verdict != "accepted":
        event = verdict.rejected_at
        note = (
            f"The trace is rejected at line {event.line}: {'; '.join(verdict.reasons) or 'no rule explains it'}. "
            f"The page shows the {verdict.explained} events before it."
        )
    out = args.output or str(Path(args.trace).with_suffix(".html").name)
    write_text(out, trace_page(f"{system.name}: {args.trace}", steps, note))
    print(f"wrote {out} ({len(steps)} steps{', the trace rejected' if note else ''})", file=args.stdout)
    return 0 if not note else 1
