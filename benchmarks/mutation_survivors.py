"""The mutation score of the checking layer and every surviving mutant, argued.

Run after ``mutmut run`` (in the directory that holds ``mutants/``)::

    python benchmarks/mutation_survivors.py [--write docs/MUTATION.md]

It reads mutmut's results, shows each survivor's change (``mutmut show``), and pairs it
with what ``benchmarks/mutation_equivalents.json`` says of it: under ``"equivalent"``, why
no test can tell it from the original; under ``"open"``, the input that would kill it (a
gap in the tests).  The command exits 1 while a survivor is open or not argued."""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from collections import Counter
from pathlib import Path

HERE = Path(__file__).resolve().parent
ARGUMENTS = HERE / "mutation_equivalents.json"
KILLED = {"killed", "timeout"}
UNRUN = {"not checked"}
"""Mutants no run reached: left out of the score, counted apart."""
MUTMUT = str(Path(sys.executable).with_name("mutmut"))
"""mutmut, from the environment this script runs in."""


def results() -> dict[str, str]:
    """mutant name ↦ status, as ``mutmut results --all true`` prints them."""
    out = subprocess.run([MUTMUT, "results", "--all", "true"], capture_output=True, text=True, check=True).stdout
    found = {}
    for line in out.splitlines():
        name, _, status = line.strip().rpartition(": ")
        if name:
            found[name] = status
    return found


def change(name: str) -> list[str]:
    """The lines a mutant removes and adds."""
    out = subprocess.run([MUTMUT, "show", name], capture_output=True, text=True, check=True).stdout
    return [line for line in out.splitlines() if line[:2] in ("- ", "+ ")]


def module_of(name: str) -> str:
    return name.split(".x")[0]


def report(status: dict[str, str], arguments: dict[str, str], open_: dict[str, str], measured: str) -> tuple[str, int]:
    by_module: dict[str, Counter] = {}
    for name, s in status.items():
        by_module.setdefault(module_of(name), Counter())[s] += 1
    lines = [
        "# Mutation score of the checking layer",
        "",
        "Score = killed (or timed out) / mutants run; an *equivalent* survivor is a mutant no",
        "test can tell from the original (each argued below); *not run*: no run reached it.",
        "`mutmut run`, then `python benchmarks/mutation_survivors.py --write docs/MUTATION.md`.",
        "",
        measured,
        "",
        "| module | mutants | not run | killed | survived | argued equivalent | score | score, equivalents left out |",
        "|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    survivors = sorted(n for n, s in status.items() if s not in KILLED | UNRUN)
    argued = [n for n in survivors if n in arguments]

    def row(name: str, counts: Counter, equivalent: int) -> str:
        killed = sum(counts[s] for s in KILLED)
        unrun = sum(counts[s] for s in UNRUN)
        run = sum(counts.values()) - unrun
        return (
            f"| {name} | {sum(counts.values())} | {unrun} | {killed} | {run - killed} | {equivalent} "
            f"| {100 * killed / run:.1f} % | {100 * killed / (run - equivalent):.1f} % |"
        )

    for module, counts in sorted(by_module.items()):
        lines.append(row(module, counts, sum(1 for n in argued if module_of(n) == module)))
    lines.append(row("all", sum(by_module.values(), Counter()), len(argued)))
    lines += ["", "## The survivors", ""]
    gaps = 0
    for name in survivors:
        why = arguments.get(name)
        if why is None:
            gaps += 1
            why = f"**open**: {open_[name]}" if name in open_ else "**not argued**"
        lines.append(f"- `{name}` ({status[name]}): {why}")
        lines += [f"  `{line}`" for line in change(name)]
    return "\n".join(lines) + "\n", gaps


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--write", metavar="FILE", help="write the report there (else stdout)")
    args = parser.parse_args(argv)
    said = json.loads(ARGUMENTS.read_text(encoding="utf-8")) if ARGUMENTS.exists() else {}
    text, gaps = report(results(), said.get("equivalent", {}), said.get("open", {}), said.get("measured", ""))
    if args.write:
        Path(args.write).write_text(text, encoding="utf-8")
    else:
        sys.stdout.write(text)
    print(f"{gaps} survivors open or not argued", file=sys.stderr)
    return 1 if gaps else 0


if __name__ == "__main__":
    sys.exit(main())
