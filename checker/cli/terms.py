"""``bigactor parse``, ``query`` and ``react``: the bigraph core from the command line.

Each command returns its exit status: 0 success, 1 a negative answer (no occurrence,
an undefined query), 2 bad input (raised as :class:`~checker.loading.UserError`).


    >>> import io
    >>> from checker.cli.main import main
    >>> out = io.StringIO()
    >>> main(["parse", "paper_examples/fig2_3_city.bgm"], stdout=out)
    0
    >>> out.getvalue().splitlines()[:2]
    ['%active Building : 0;', '%active Server : 1;']
"""

from __future__ import annotations

import json
from argparse import Namespace
from pathlib import Path

from checker.engine.budget import STOPPING, limits, stop_of
from checker.loading import UserError, excerpt, load_model, read_state_log
from checker.reports.occurrences import describe, occurrence_text
from checker.traces.state_logs import truncated_line
from semantics.bigraphs.bgm import Model, format_model
from semantics.bigraphs.bigraph import Bigraph
from semantics.bigraphs.decomposition import react
from semantics.bigraphs.matching import Occurrence, occurrences
from semantics.bigraphs.queries import QueryUndefined, interpret, parse_query
from semantics.bigraphs.rules import Rule
from semantics.bigraphs.terms import format_term
from semantics.errors import RuleError, SourceError


def is_state_log(path: str, forced: bool) -> bool:
    return forced or Path(path).suffix == ".log"


def parse_command(args: Namespace) -> int:
    """Print each file normalised: a model as a model file, a state log line by line."""
    failed = False
    for path in args.files:
        try:
            if is_state_log(path, args.state_log):
                states = read_state_log(path, bigmc=not args.concrete)
                corrupted = truncated_line(states)
                if corrupted is not None:  # reported, and the other lines still printed
                    print(f"{path}:{corrupted.line}: {corrupted}", file=args.stderr)
                    failed = True
                    states = [s for s in states if s.line != corrupted.line]
                text = "".join(f"{format_term(s.bigraph, bars=args.bars)}\n" for s in states)
            else:
                text = format_model(load_model(path, bigmc=args.bigmc), bars=args.bars)
        except UserError as e:
            print(f"bigactor: {e}", file=args.stderr)
            if shown := excerpt(e.position):
                print(shown, file=args.stderr)
            failed = True
            continue
        if len(args.files) > 1:
            print(f"# {path}", file=args.stdout)
        print(text, end="", file=args.stdout)
    return 2 if failed else 0


def _agent(model: Model) -> Bigraph:
    if model.agent is None:
        raise UserError(f"{model.source}: the model has no model term (agent) to work on")
    return model.agent


def query_command(args: Namespace) -> int:
    model = load_model(args.file, bigmc=args.bigmc)
    agent = _agent(model)
    try:
        query = parse_query(args.query)
    except SourceError as e:
        raise UserError(str(e)) from None
    if args.host not in agent:
        raise UserError(f"--host {args.host}: not a node of {args.file}'s model term")
    hosted: dict[str, list[str]] = {}
    for pair in args.actor:
        name, sep, node = pair.partition("=")
        if not sep or not name or node not in agent:
            raise UserError(f"--actor {pair}: expected NAME=NODE with NODE a node of the model term")
        hosted.setdefault(node, []).append(name)
    try:
        result = interpret(query, agent, args.host, hosted)
    except QueryUndefined as e:
        if args.json:
            print(
                json.dumps({"query": str(query), "host": args.host, "defined": False, "reason": str(e)}),
                file=args.stdout,
            )
        else:
            print(e, file=args.stdout)
        return 1
    if args.json:
        report: dict = {"query": str(query), "host": args.host, "defined": True}
        if isinstance(result, tuple):
            report["actors"] = list(result)
        else:
            report["observation"] = {"bigraph": format_term(result, bars=args.bars)}
            report["inner"] = {"sites": result.sites, "names": sorted(result.inner)}
            report["outer"] = {"regions": result.regions, "names": sorted(result.outer)}
            report["nodes"] = sorted(result.nodes)
        print(json.dumps(report, indent=2), file=args.stdout)
    elif isinstance(result, tuple):
        print("{" + ", ".join(result) + "}", file=args.stdout)
    else:
        print(format_term(result, bars=args.bars), file=args.stdout)
        print(f"  : {result.inner_face} → {result.outer_face}", file=args.stdout)
    return 0


def _rules(model: Model, agent: Bigraph, args: Namespace) -> list[Rule]:
    try:
        if args.rule:
            return [model.instantiate(args.rule, agent, host=args.host)]
        if args.host:
            raise UserError("--host is only used with --rule")
        rules = model.rules(agent)
    except RuleError as e:
        raise UserError(str(e)) from None
    return rules


def react_command(args: Namespace) -> int:
    model = load_model(args.file, bigmc=args.bigmc)
    agent = _agent(model)
    if args.host is not None and args.host not in agent:
        raise UserError(f"--host {args.host}: not a node of {args.file}'s model term")
    found: list[tuple[Rule, Occurrence]] = []
    with limits(args.timeout, args.max_memory):
        try:
            for rule in _rules(model, agent, args):
                for o in occurrences(agent, rule.redex, rule.literal):
                    found.append((rule, o))
        except STOPPING as e:  # a redex can have exponentially many occurrences
            print(f"stopped by {stop_of(e)} after {len(found)} occurrences: not all are listed", file=args.stdout)
            return 3
    if args.apply is not None:
        if not 1 <= args.apply <= len(found):
            raise UserError(f"--apply {args.apply}: there are {len(found)} occurrences (numbered from 1)")
        rule, occurrence = found[args.apply - 1]
        try:
            result = react(agent, rule, occurrence)
        except RuleError as e:
            print(e, file=args.stdout)
            return 1
        if args.json:
            print(
                json.dumps(
                    {
                        "rule": rule.label,
                        "occurrence": args.apply,
                        **describe(agent, rule, occurrence, args.bars),
                        "result": {"bigraph": format_term(result, bars=args.bars)},
                    },
                    indent=2,
                ),
                file=args.stdout,
            )
        else:
            print(format_term(result, bars=args.bars), file=args.stdout)
        return 0
    if args.json:
        listing = [
            {"index": k, "rule": r.label, **describe(agent, r, o, args.bars)} for k, (r, o) in enumerate(found, 1)
        ]
        print(json.dumps({"occurrences": listing}, indent=2), file=args.stdout)
    else:
        skipped = [t.signature_text() for t in model.templates if (t.parameters or t.uses_host) and not args.rule]
        if skipped:
            print(f"(not listed, they need --rule with arguments and --host: {', '.join(skipped)})", file=args.stderr)
        for k, (rule, occurrence) in enumerate(found, 1):
            print(f"{k}. {occurrence_text(agent, rule, occurrence, args.bars)}", file=args.stdout)
        if not found:
            print("no occurrence", file=args.stdout)
    return 0 if found else 1
