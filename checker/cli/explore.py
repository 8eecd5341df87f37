"""``bigactor explore``: every interleaving of a spec (or every reaction of a BGM model),
with the properties and theorems it is asked to check.

Exit status: 0 every checked property holds over the whole space; 1 a violation
(its shortest counterexample is printed); 2 bad input; 3 a bound was reached, or the
run was interrupted, before a verdict.


    >>> import io
    >>> from checker.cli.main import main
    >>> out = io.StringIO()
    >>> main(["explore", "paper_examples/ex3_10_grabber.bas"], stdout=out)
    1
    >>> out.getvalue().splitlines()[0]
    'explored paper_examples/ex3_10_grabber.bas (bigactor, schedule any, breadth-first)'
"""

from __future__ import annotations

import json
from argparse import Namespace
from pathlib import Path

from checker.cli.progress import ProgressLine
from checker.engine.bigmc_properties import check_model
from checker.engine.budget import STOPPING, limits, stop_of
from checker.engine.checking import UnknownProperty, explore_system, property_names
from checker.engine.explore import Bounds, StateSpace
from checker.engine.on_ray import RayUnavailable
from checker.engine.properties import Verdict, backchannel_condition
from checker.engine.theorems import check_theorem
from checker.loading import UserError, load_model, load_system, write_text
from checker.reports.exploration import (
    Shown,
    counterexample_words,
    exit_status,
    print_report,
    readings_text,
    report_json,
    statistics,
    stop_text,
)
from checker.reports.pretty import configuration_text, label_text
from checker.traces.writing import trace_text, write_trace
from semantics.bigactors.system import System
from semantics.bigraphs.bgm import Model
from semantics.logical_space.system import SpatialSystem
from semantics.words import plural

EXIT_FOR = {"holds": 0, "violated": 1, "unknown": 3, "vacuous": 3}


def explore_command(args: Namespace) -> int:
    if args.dfs and (args.ray or (args.workers or 1) > 1):
        raise UserError("--workers and --ray explore breadth-first: not with --dfs")
    try:
        return _explore(args)
    except RayUnavailable as e:
        raise UserError(str(e)) from None


def _explore(args: Namespace) -> int:
    bounds = Bounds(args.max_states, args.max_depth, args.timeout, args.max_memory)
    order = "dfs" if args.dfs else "bfs"
    progress = _progress(args)
    is_model = Path(args.file).suffix in (".bgm", ".bmg")
    if is_model:
        if args.theorem:
            raise UserError("--theorem needs a BigActor spec (.bas), not a BGM model")
        return _explore_model(args, load_model(args.file, bigmc=args.bigmc), bounds, order, progress)
    if args.symmetry:
        raise UserError("--symmetry reduces BGM models (renamings of names); a spec's symmetries are not looked for")
    system = load_system(args.file, args.reading)
    if args.without and not args.theorem:
        raise UserError("--without leaves out a hypothesis of a theorem: it needs --theorem")
    if args.theorem:
        return _theorem(args, system, bounds, order, progress)
    try:
        names = property_names(system, args.check, "--check ")
    except UnknownProperty as e:
        raise UserError(str(e)) from None
    space, found = explore_system(
        system,
        names,
        schedule=args.schedule,
        bounds=bounds,
        order=order,
        progress=progress,
        keep_edges=args.dot is not None,
        reduce=args.reduce,
        workers=args.workers,
        ray=args.ray,
    )
    return report(
        args,
        space,
        found,
        {
            "spec": args.file,
            "semantics": system.semantics,
            "schedule": args.schedule,
            "readings": dict(system.readings.all()),
        },
        system,
    )


def report(args: Namespace, space: StateSpace, found: list[Verdict], header: dict, system: System | None) -> int:
    """Print the report, write the files asked for, and say the exit status."""
    _clear_progress(args)
    print_report(Shown(args.stdout, args.json, args.dfs, args.ascii), space, found, header)
    if (args.ray or (args.workers or 1) > 1) and space.workers == 1 and space.states > 1:
        print(
            "(one process explored: a monitor or the partial-order reduction reads whole transitions, which "
            "workers do not send; --reduce none and no --check, --schedule or --theorem let them work)",
            file=args.stderr,
        )
    _write_outputs(args, space, found, system)
    return exit_status(space, found)


def _explore_model(args: Namespace, model: Model, bounds: Bounds, order: str, progress) -> int:
    if model.agent is None:
        raise UserError(f"{args.file}: the model has no model term to start from")
    if args.check or args.schedule != "any":
        raise UserError(
            "--check and --schedule are for BigActor specs; a BGM model is checked against its %property lines"
        )
    space, found = check_model(
        model,
        order=order,
        bounds=bounds,
        keep_edges=args.dot is not None,
        progress=progress,
        workers=args.workers,
        ray=args.ray,
        symmetry=args.symmetry,
    )
    return report(args, space, found, {"model": args.file, "semantics": "brs"}, None)


def _theorem(args: Namespace, system, bounds: Bounds, order: str, progress) -> int:
    spatial = isinstance(system, SpatialSystem)
    if spatial != args.theorem.startswith("5."):
        raise UserError(
            f"Theorem {args.theorem} is about {'logical-space' if args.theorem.startswith('5.') else 'BigActor'} "
            f"specs; {args.file} has {system.semantics} semantics"
        )
    try:
        report = check_theorem(
            args.theorem, system, bounds, order, progress, frozenset(args.without), reduce=args.reduce
        )
    except ValueError as e:
        raise UserError(str(e)) from None
    _clear_progress(args)
    space = report.space
    weaker = f" without {', '.join(report.dropped)}" if report.dropped else ""
    out = args.stdout
    info = {
        "theorem": report.theorem,
        "hypotheses": report.hypotheses,
        "without": list(report.dropped),
        "initial": [{"hypothesis": h, "holds": ok} for h, ok in report.initial],
        "verdict": report.verdict,
        "details": report.details,
        "obligations": [{"name": v.name, "verdict": v.verdict, "reason": v.reason} for v in report.obligations],
        "violations": [
            {
                "counterexample": [str(t.label) for t in v.counterexample],
                "hypotheses": report.trail(system, v.counterexample),
                "details": v.details,
            }
            for v in report.violations
        ],
    }
    if args.json:
        shown = Shown(out, True, args.dfs, args.ascii)
        data = report_json(
            shown,
            space,
            [report.conclusion],
            {"spec": args.file, "semantics": system.semantics, "readings": dict(system.readings.all())},
        )
        data["theorem"] = info
        print(json.dumps(data, indent=2, ensure_ascii=False), file=out)
    else:
        print(f"Theorem {report.theorem}{weaker} on {args.file}", file=out)
        print(f"  readings: {readings_text(dict(system.readings.all()))}", file=out)
        print(f"  hypotheses on executions: {', '.join(report.hypotheses) or 'none'}", file=out)
        if report.dropped:
            print(f"  left out: {', '.join(report.dropped)} (a weaker statement than the thesis's)", file=out)
        for h, ok in report.initial:
            print(f"  {h}: {'yes' if ok else 'NO'}", file=out)
        for line in report.details:
            print(f"  {line}", file=out)
        print(statistics(space), file=out)
        if space.pruned:
            print(
                "  executions leaving the hypotheses were cut at: "
                + ", ".join(f"{n} ({k})" for n, k in sorted(space.pruned.items())),
                file=out,
            )
            for name, reason in sorted(space.first_cut.items()):
                print(f"    the first cut by {name}: {reason}", file=out)
        for obligation in report.obligations:
            reason = f" — {obligation.reason}" if obligation.reason else ""
            print(f"  proof obligation {obligation.name}: {obligation.verdict}{reason}", file=out)
        conclusion = report.conclusion
        if report.verdict == "violated" and not report.violations:  # 5.3: a trajectory that does not exist
            print(f"VIOLATED: {conclusion.reason}; the theorem, as stated, is false for this system.", file=out)
        elif report.verdict == "violated":
            print(
                "VIOLATED: an execution satisfying every hypothesis breaks the conclusion "
                f"({conclusion.reason}); "
                + (
                    f"this system needs {', '.join(report.dropped)}: without, the theorem fails."
                    if report.dropped
                    else "the theorem, as stated, is false for this system."
                ),
                file=out,
            )
            _theorem_violations(args, report, system)
        elif report.verdict == "vacuous":
            print(
                "WARNING: vacuous — "
                + (
                    "a hypothesis on c0 does not hold"
                    if not all(ok for _, ok in report.initial)
                    else report.why_vacuous or "no execution step satisfies the hypotheses"
                )
                + "; the theorem says nothing here.",
                file=out,
            )
        elif report.verdict == "holds":
            print(
                "holds: "
                + (
                    report.summary
                    or f"the conclusion is true in all {space.states} configurations reached under the hypotheses"
                ),
                file=out,
            )
        else:
            print(f"unknown: {conclusion.reason}", file=out)
    _write_outputs(args, space, [report.conclusion], system)
    return EXIT_FOR[report.verdict]


SHOWN_VIOLATIONS = 5


def _theorem_violations(args: Namespace, report, system) -> None:
    """Every violation (up to a few; --json has them all), each a shortest execution with
    the hypothesis monitors' state after each step."""
    out = args.stdout
    found = report.violations
    print(
        f"  {len(found)} configuration{'s' if len(found) > 1 else ''} reached within the hypotheses "
        f"{'break' if len(found) > 1 else 'breaks'} the conclusion; a shortest execution to each, with the hypotheses' state:",
        file=out,
    )
    for i, v in enumerate(found[:SHOWN_VIOLATIONS], 1):
        steps = v.counterexample
        print(f"  violation {i} ({plural(len(steps), 'step')}):", file=out)
        for k, (t, states) in enumerate(zip(steps, report.trail(system, steps), strict=False), 1):
            print(f"    {k}. {label_text(t.label, args.ascii)}", file=out)
            if states:
                print(f"         [{'; '.join(states)}]", file=out)
        if i == 1:
            print("  reaching:", file=out)
            state = report.space.configurations[v.state]
            print("\n".join("    " + line for line in configuration_text(state, args.ascii).splitlines()), file=out)
        for d in v.details:
            print(f"  {d}", file=out)
    if len(found) > SHOWN_VIOLATIONS:
        print(f"  … and {len(found) - SHOWN_VIOLATIONS} more (--json lists them all)", file=out)


def _write_outputs(args: Namespace, space: StateSpace, found: list[Verdict], system) -> None:
    if args.dot:
        _write_dot(args.dot, space, found, args.stderr)
    violated = [v for v in found if v.verdict == "violated" and v.counterexample is not None]
    for option, path in (("--trace-out", args.trace_out), ("--html", getattr(args, "html", None))):
        if not path:
            continue
        if not violated:
            print(f"(no counterexample: {path} not written)", file=args.stderr)
        elif system is None:
            raise UserError(f"{option} is for BigActor specs; a BGM model's counterexample is printed instead")
        elif option == "--trace-out":
            write_trace(path, trace_text(system, args.file, violated[0].counterexample))
            steps = plural(len(violated[0].counterexample), "step")
            print(f"wrote {path} (the counterexample to {violated[0].name} as a trace, {steps})", file=args.stderr)
        else:
            from checker.pictures.trace_page import trace_page

            v = violated[0]
            note = f"The {counterexample_words(space, v, args.dfs)} to {v.name}: {v.reason}."
            write_text(path, trace_page(f"{system.name}: {v.name} violated", v.counterexample, note))
            print(f"wrote {path} (the counterexample to {v.name} as a page)", file=args.stderr)


DRAWN_STATES = 400
"""A state graph larger than this is drawn around the counterexample (a picture of more
states is not read)."""


def _write_dot(path: str, space: StateSpace, found: list[Verdict], stderr) -> None:
    """The state graph in Graphviz's DOT, the first counterexample's path in red; past
    DRAWN_STATES states, only the path and its neighbours (or, with no counterexample,
    the states nearest the start), and the file and stderr say so."""
    on_path: set[tuple[int, int]] = set()
    for v in found:
        if v.verdict == "violated" and v.state is not None:
            s = v.state
            while space.parent[s] is not None:
                p, _ = space.parent[s]
                on_path.add((p, s))
                s = p
            break
    kept: set[int] | None = None
    if space.states > DRAWN_STATES:
        path_states = {0} | {s for edge in on_path for s in edge}
        if on_path:
            kept = (
                path_states
                | {d for src, _, d in space.edges if src in path_states}
                | {src for src, _, d in space.edges if d in path_states}
            )
        else:
            kept = set(range(DRAWN_STATES))
        what = "the counterexample's path and its neighbours" if on_path else "the states nearest the start"
        print(f"({path}: the state graph has {space.states} states; drawn: {what}, {len(kept)} states)", file=stderr)
    lines = ["digraph states {", '  node [shape=circle, label=""];']
    if kept is not None:
        lines.append(f"  // {len(kept)} of {space.states} states drawn")
    for k in range(space.states):
        if kept is not None and k not in kept:
            continue
        style = "doublecircle" if k in space.terminal else "circle"
        color = ', color=red, style=filled, fillcolor="#ffdddd"' if k in space.stuck else ""
        lines.append(f'  s{k} [shape={style}, tooltip="state {k}"{color}];')
    for src, label, dst in space.edges:
        if kept is not None and (src not in kept or dst not in kept):
            continue
        extra = ", color=red, penwidth=2" if (src, dst) in on_path else ""
        lines.append(f"  s{src} -> s{dst} [label={json.dumps(label, ensure_ascii=False)}{extra}];")
    lines.append("}")
    write_text(path, "\n".join(lines) + "\n", "the graph")
    drawn = space.states if kept is None else len(kept)
    print(f"wrote {path} (the state graph, {plural(drawn, 'state')})", file=stderr)


def _progress(args: Namespace):
    """The progress line's callback (the explorer calls it every PROGRESS_EVERY states);
    the report clears the line (args.progress_line) before it prints."""
    line = args.progress_line = ProgressLine(args.stderr)

    def show(space: StateSpace) -> None:
        rate = space.states / line.elapsed if line.elapsed else 0.0
        line.show(
            f"{plural(space.states, 'state')}, {plural(space.transitions, 'transition')}, depth {space.max_depth}, "
            f"{rate:,.0f} states/s"
        )

    return show if line.live else None


def _clear_progress(args: Namespace) -> None:
    line = getattr(args, "progress_line", None)
    if line is not None:
        line.close()


def areas_command(args: Namespace) -> int:
    """``bigactor areas SPEC``: Defs 3.5–3.8 at the initial configuration, and Thm 3.1's
    condition pair by pair."""
    from semantics.bigactors.areas import (
        area_of_influence,
        area_of_observation,
        links_of,
        reachable_influence,
        reachable_observation,
    )

    system = load_system(args.spec, args.reading)
    if system.semantics != "bigactor":
        raise UserError("areas are about bigActors: the spec's semantics is actor")
    c0 = system.initial()
    found: list[dict] = []
    theorem: list[str] = []
    stopped = None
    with limits(args.timeout, args.max_memory):
        try:
            for a, _ in c0.actors:
                influence = area_of_influence(system, c0, a)
                entry: dict = {"name": a, "host": c0.host(a), "influence": sorted(influence)}
                found.append(entry)
                entry["influence_links"] = sorted(links_of(c0.bigraph, influence))
                reach = reachable_influence(system, c0, a)
                entry["reachable_influence"] = {"nodes": sorted(reach.nodes), "complete": reach.complete}
                entry["observation"] = sorted(area_of_observation(system, c0, a))
                reach = reachable_observation(system, c0, a)
                entry["reachable_observation"] = {"nodes": sorted(reach.nodes), "complete": reach.complete}
            theorem = backchannel_condition(system)
        except STOPPING as e:  # R_a ranges over every tuple of nodes: it can be long
            stopped = stop_of(e)
    if args.json:
        data = {"spec": args.spec, "bigactors": found, "theorem_3_1": theorem, "stopped": stop_text(stopped)}
        print(json.dumps(data, indent=2, ensure_ascii=False), file=args.stdout)
    else:
        _print_areas(args.stdout, found, theorem, stopped)
    return 3 if stopped is not None else 0


def _print_areas(out, found: list[dict], theorem: list[str], stopped) -> None:
    def nodes(s) -> str:
        return "{" + ", ".join(s) + "}"

    def bounded(reach: dict) -> str:
        return nodes(reach["nodes"]) + ("" if reach["complete"] else " (bounded)")

    lines = {
        "influence_links": None,  # printed with the area of influence
        "influence": "area of influence A (Def 3.5)",
        "reachable_influence": "reachable area of influence Â (Def 3.6)",
        "observation": "area of observation O (Def 3.7)",
        "reachable_observation": "reachable area of observation Ô (Def 3.8)",
    }
    for entry in found:
        print(f"{entry['name']} at {entry['host']}", file=out)
        for key, words in lines.items():
            if words is None or key not in entry:
                continue
            value = entry[key]
            text = bounded(value) if isinstance(value, dict) else nodes(value)
            if key == "influence" and "influence_links" in entry:
                text += f"  links {nodes(entry['influence_links'])}"
            print(f"  {words}: {text}", file=out)
    if stopped is not None:
        print(f"stopped by {stopped}: what is not printed above was not computed", file=out)
        return
    print("Theorem 3.1:", file=out)
    for line in theorem:
        print(f"  {line}", file=out)
