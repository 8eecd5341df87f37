"""``bigactor bmc``: bounded model checking with z3 — a violation within K steps, or
"none within K".

``--depth K`` asks what ``explore --max-depth K`` asks: a stuck configuration
(progress, Def 3.10) among those within K−1 steps, which explore expands, and an
invariant broken within K steps; the counterexample is a shortest one, printed as
explore prints it.

Exit status: 0 no violation within K steps; 1 a violation; 2 bad input, or a construct
of the spec outside bmc's fragment (said with its place); 3 a bound (``--timeout``,
``--max-memory``) or Ctrl-C before the depth was reached.

    >>> import io
    >>> from checker.cli.main import main
    >>> out = io.StringIO()
    >>> main(["bmc", "paper_examples/ex3_10_grabber.bas", "--depth", "5"], stdout=out)
    1
    >>> print("\\n".join(out.getvalue().splitlines()[4:6]))
    progress: violated — no rule applies and the configuration is not terminal (Def 3.10)
      shortest counterexample (4 steps):
"""

from __future__ import annotations

import json
from argparse import Namespace
from typing import TYPE_CHECKING

from checker.cli.progress import ProgressLine
from checker.loading import UserError, load_system
from semantics.words import plural

if TYPE_CHECKING:  # the modules bmc runs on are imported when it runs: `bigactor --help` starts fast
    from checker.bmc.search import BmcReport
    from semantics.bigactors.system import System


def bmc_command(args: Namespace) -> int:
    from checker.bmc.ground import OutsideFragment
    from checker.bmc.search import bmc
    from checker.engine.budget import limits
    from checker.engine.checking import UnknownProperty, property_names

    system = load_system(args.file, args.reading)
    if args.without and not args.theorem:
        raise UserError("--without leaves out a hypothesis of a theorem: it needs --theorem")
    if args.theorem:
        if args.check:
            raise UserError("--theorem decides the theorem's conclusion: not with --check")
        return _theorem(args, system)
    try:
        names = property_names(system, args.check, "--check ")
    except UnknownProperty as e:
        raise UserError(str(e)) from None
    try:
        line = ProgressLine(args.stderr)
        try:
            with limits(args.timeout, args.max_memory):
                report = bmc(system, names, args.depth, progress=line.show if line.live else None)
        finally:
            line.close()
    except OutsideFragment as e:
        raise UserError(str(e)) from None
    if args.json:
        print(json.dumps(_json(args, system, report), indent=2, ensure_ascii=False), file=args.stdout)
    else:
        _print(args, system, report)
    verdicts = {f.verdict for f in report.findings}
    return 1 if "violated" in verdicts else 3 if "unknown" in verdicts else 0


def _theorem(args: Namespace, system: System) -> int:
    from checker.bmc.ground import OutsideFragment
    from checker.bmc.theorem import bmc_theorem
    from checker.engine.budget import limits
    from checker.engine.theorems import OBLIGATIONS
    from checker.reports.exploration import Shown, print_counterexample, readings_text

    try:
        line = ProgressLine(args.stderr)
        try:
            with limits(args.timeout, args.max_memory):
                found = bmc_theorem(
                    system, args.theorem, args.depth, frozenset(args.without), progress=line.show if line.live else None
                )
        finally:
            line.close()
    except OutsideFragment as e:
        raise UserError(str(e)) from None
    out = args.stdout
    if args.json:
        data = {
            "spec": args.file,
            "theorem": found.theorem,
            "readings": dict(system.readings.all()),
            "depth": args.depth,
            "hypotheses": found.hypotheses,
            "initial": [{"hypothesis": h, "meet": k, "of": n} for h, k, n in found.initial],
            "verdict": found.verdict,
            "reason": found.reason,
            "cut": found.cut,
            "counterexample": None if found.counterexample is None else [str(t.label) for t in found.counterexample],
            "details": found.details,
        }
        print(json.dumps(data, indent=2, ensure_ascii=False), file=out)
    else:
        weaker = f" without {', '.join(args.without)}" if args.without else ""
        print(f"Theorem {found.theorem}{weaker} on {args.file} (bmc, depth {args.depth}, z3)", file=out)
        print(f"  readings: {readings_text(dict(system.readings.all()))}", file=out)
        print(f"  hypotheses on executions: {', '.join(found.hypotheses) or 'none'}", file=out)
        for h, k, n in found.initial:
            print(f"  {h}: {'yes' if k == n else 'NO' if k == 0 else f'{k} of {n} initial configurations'}", file=out)
        print(
            f"  executions of at most {args.depth} steps; {found.cut} that z3 proposed left a hypothesis and were cut, "
            f"{found.elapsed:.2f} s",
            file=out,
        )
        if found.theorem in OBLIGATIONS:
            print("  proof obligation current-observations: not checked by bmc (explore --theorem checks it)", file=out)
        if found.verdict == "violated" and found.counterexample is not None:
            print(
                f"VIOLATED: an execution satisfying every hypothesis breaks the conclusion ({found.reason}); "
                + (
                    f"this system needs {', '.join(args.without)}: without, the theorem fails."
                    if args.without
                    else "the theorem, as stated, is false for this system."
                ),
                file=out,
            )
            start = found.counterexample.start if system.families else None
            steps = list(found.counterexample)
            shown = Shown(out, ascii=args.ascii)
            print_counterexample(
                shown, "shortest counterexample", "progress", steps, found.state, found.details, start=start
            )
        elif found.verdict == "vacuous":
            print(f"WARNING: vacuous — {found.reason}; the theorem says nothing here.", file=out)
        elif found.verdict == "none":
            print(f"none within {args.depth} steps: {found.reason}", file=out)
        else:
            print(f"unknown: {found.reason}", file=out)
    return {"violated": 1, "none": 0, "vacuous": 3, "unknown": 3}[found.verdict]


def _size(report: BmcReport) -> str:
    g = report.ground
    if g is None:
        return "  stopped while finding the ground instances"
    return (
        f"  {len(g.instances)} ground instances over {len(g.values) + len(g.counted)} components "
        f"({len(g.values[('B',)])} bigraphs, {len(g.counted)} requests and messages), {report.elapsed:.2f} s "
        f"({report.solving:.2f} s in z3)"
    )


def _print(args: Namespace, system: System, report: BmcReport) -> None:
    from checker.reports.exploration import Shown, print_counterexample, readings_text

    out = args.stdout
    print(f"bounded model checking of {args.file} (bigactor, depth {report.depth}, z3)", file=out)
    print(f"  readings: {readings_text(dict(system.readings.all()))}", file=out)
    print(_size(report), file=out)
    starts = 0 if report.ground is None else len(report.ground.initial)
    print(
        f"  executions of at most {report.depth} steps from {plural(starts, 'initial configuration')} "
        f"(stuck ones looked for within {report.depth - 1}, as explore --max-depth {report.depth} expands them)",
        file=out,
    )
    for f in report.findings:
        if f.verdict == "none":
            print(f"{f.name}: none within {report.depth} steps", file=out)
            continue
        print(f"{f.name}: {f.verdict} — {f.reason}", file=out)
        if f.verdict == "violated" and f.counterexample is not None:
            shown = Shown(out, ascii=args.ascii)
            steps = list(f.counterexample)
            start = f.counterexample.start if system.families else None
            print_counterexample(shown, "shortest counterexample", f.name, steps, f.state, f.details, start=start)


def _json(args: Namespace, system: System, report: BmcReport) -> dict:
    g = report.ground
    return {
        "spec": args.file,
        "semantics": system.semantics,
        "readings": dict(system.readings.all()),
        "depth": report.depth,
        "instances": None if g is None else len(g.instances),
        "elapsed": round(report.elapsed, 3),
        "solving": round(report.solving, 3),
        "stop": None if report.stop is None else str(report.stop),
        "properties": [
            {
                "name": f.name,
                "verdict": f.verdict,
                "reason": f.reason,
                "counterexample": None if f.counterexample is None else [str(t.label) for t in f.counterexample],
                "initial": None if f.counterexample is None else str(f.counterexample.start.bigraph),
                "details": f.details,
            }
            for f in report.findings
        ],
    }
