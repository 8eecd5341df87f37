"""The theorems of Ch. 3 on generated systems (issue 16, docs/ERRATA.md): for each
theorem, ``--count`` systems of ``specs/generated.py`` (seeds 0 … count-1), each checked
against the thesis's statement and against its repair, under the default readings and
under ``feedback = whole``; and every system of a small scope, enumerated.

Per theorem and readings the table counts the systems *checked* (the hypotheses hold: the
check is not vacuous), where the literal statement is violated, where the repaired one
is (it must be 0), and where a bound left the verdict unknown.

    python benchmarks/bench_theorems.py [--count 10000] [--jobs 2] [--ray [ADDRESS]] [--theorems 3.1,…] [--timeout S] [--exhaustive]

The systems are checked on ``--jobs`` forked processes, or as Ray tasks on the cluster at
``--ray ADDRESS`` (without one: a Ray instance on this machine; checker.engine.batch).

Prints JSON lines (one per theorem, readings and kind of run), then the table.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import Counter
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from checker.engine.batch import run_batch  # noqa: E402
from checker.engine.explore import Bounds  # noqa: E402
from checker.engine.theorems import REPAIRED, check_theorem  # noqa: E402
from specs.generated import Scope, Seeded, every_system, system  # noqa: E402
from specs.language import read_spec  # noqa: E402

BOUNDS = Bounds(max_states=3000, timeout=20, max_memory_mb=3000)
SCOPES = {
    "3.1": Scope(actors=(2, 3)),
    "3.2": Scope(actors=(1, 1)),
    "3.3": Scope(actors=(2, 3)),
    "3.4": Scope(actors=(2, 3)),
}
SMALL = Scope(nodes=3, actors=(1, 1), rules=1, commands=3, depth=0)
"""The exhaustive scope of the single-actor theorem (3.2)."""
READINGS = {
    "default": "",
    "feedback=whole": "reading feedback = whole;\n",
    "backchannel=observed": "reading backchannel = observed;\n",
}


def verdicts(job: tuple[str, str, str, Bounds]) -> dict:
    """Theorem, readings, the system's text, the bounds → the verdicts of the statement
    and its repair."""
    theorem, readings, text, bounds = job
    found = {}
    for statement in [theorem] + [r for r, t in REPAIRED.items() if t == theorem]:
        report = check_theorem(statement, read_spec(text + READINGS[readings]), bounds=bounds)
        found[statement] = report.verdict
        for obligation in report.obligations:  # each repair has one at most
            found[f"{statement} obligation"] = obligation.verdict
    return found


def tally(theorem: str, readings: str, texts: list[str], jobs: int, ray: str | None, bounds: Bounds) -> dict:
    started = time.perf_counter()
    results = run_batch(verdicts, [(theorem, readings, t, bounds) for t in texts], workers=jobs, ray=ray, chunk=20)
    counts: Counter = Counter()
    for found in results:
        counts["systems"] += 1
        literal = found[theorem]
        counts["checked"] += literal in ("holds", "violated")
        counts["literal violated"] += literal == "violated"
        counts["unknown"] += literal == "unknown"
        for repaired, verdict in found.items():
            if repaired != theorem:
                counts[f"{repaired} holds"] += verdict == "holds"
                counts[f"{repaired} violated"] += verdict == "violated"
                counts[f"{repaired} unknown"] += verdict == "unknown"
    return {"theorem": theorem, "readings": readings, **counts, "seconds": round(time.perf_counter() - started, 1)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=10_000)
    parser.add_argument("--jobs", type=int, default=2, help="forked processes that check the systems")
    parser.add_argument("--ray", nargs="?", const="local", metavar="ADDRESS", help="Ray tasks instead, on this cluster")
    parser.add_argument("--theorems", default="3.1,3.2,3.3,3.4")
    parser.add_argument("--readings", default="default,feedback=whole", help="which of: " + ", ".join(READINGS))
    parser.add_argument("--exhaustive", action="store_true", help=f"also every system of {SMALL}, for 3.2")
    parser.add_argument("--timeout", type=float, default=BOUNDS.timeout, help="seconds per check (a bound: unknown)")
    args = parser.parse_args()
    bounds = replace(BOUNDS, timeout=args.timeout)
    rows = []
    for theorem in args.theorems.split(","):
        texts = [system(Seeded(seed), SCOPES[theorem]) for seed in range(args.count)]
        for readings in args.readings.split(","):
            rows.append({"run": f"{args.count} seeded", **tally(theorem, readings, texts, args.jobs, args.ray, bounds)})
            print(json.dumps(rows[-1]), flush=True)
    if args.exhaustive:
        texts = sorted(set(every_system(SMALL)))
        for readings in args.readings.split(","):
            rows.append(
                {"run": f"every system of {SMALL}", **tally("3.2", readings, texts, args.jobs, args.ray, bounds)}
            )
            print(json.dumps(rows[-1]), flush=True)
    print(
        "\n| run | theorem | readings | systems | checked | literal violated | unknown "
        "| repaired holds | repaired violated | obligation violated | s |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for row in rows:
        repaired = next((r for r, t in REPAIRED.items() if t == row["theorem"]), None)

        def count(key: str) -> str:
            return str(row.get(key, "—"))  # "—": no such statement, or no obligation

        print(
            f"| {row['run']} | {row['theorem']} | {row['readings']} | {row['systems']} | {row['checked']} "
            f"| {row['literal violated']} | {row['unknown']} | {count(f'{repaired} holds')} "
            f"| {count(f'{repaired} violated')} | {count(f'{repaired} obligation violated')} "
            f"| {row['seconds']} |"
        )


if __name__ == "__main__":
    main()
