"""Trace checking throughput: events per second against trace length (10 to 10⁶ events),
for complete traces and for partial ones, on paper examples that run forever.

A trace is a seeded random run written as our ``run --trace-out`` writes it; each
length is a prefix of the longest run.  The partial trace of a run is the same events
without its ⟨fun⟩ and ⟨req⟩ steps (``complete: false``), checked with ``max_inserted``
set to the longest stretch of dropped steps.  Timed: ``check_trace`` on a trace already
read (reading is reported on its own line), best of ``--repeat`` runs for short traces.

    python benchmarks/bench_trace_check.py                 # up to 10⁶ events: minutes
    python benchmarks/bench_trace_check.py --max 100000    # quicker
"""

from __future__ import annotations

import argparse
import json
import random
import resource
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from checker.traces.check import check_trace  # noqa: E402
from checker.traces.reading import Event, Trace, read_trace  # noqa: E402
from checker.traces.writing import event  # noqa: E402
from semantics.bigactors.executions import successors  # noqa: E402
from specs.language import load_spec  # noqa: E402

EXAMPLES = ["thm3_3_grabbers", "ex4_2_oil_spill", "ex3_9_backchannel", "ex3_4_app_social"]
DROPPED = ("fun", "req")


def system_of(name: str):
    return load_spec(str(ROOT / "paper_examples" / f"{name}.bas"))


def run(name: str, steps: int, seed: int = 0) -> list[dict]:
    """The events of a seeded random run of ``steps`` steps (configurations are not kept)."""
    system = system_of(name)
    rng = random.Random(seed)
    c = system.initial()
    found = []
    for seq in range(1, steps + 1):
        enabled = successors(system, c)
        if not enabled:
            raise SystemExit(f"{name} stops after {seq - 1} steps: not a benchmark for long traces")
        t = rng.choice(enabled)
        found.append(event(seq, t))
        c = t.target
    return found


def complete(name: str, events: list[dict]) -> Trace:
    return Trace(name, {"semantics": "bigactor", "complete": True}, [Event(k + 2, e) for k, e in enumerate(events)])


def partial(name: str, events: list[dict]) -> tuple[Trace, int, int]:
    """The trace without the dropped kinds of step, the longest stretch dropped, and how
    many dropped steps come before the last logged event (the checker inserts those)."""
    kept, longest, stretch = [], 0, 0
    for k, e in enumerate(events):
        if e["rule"] in DROPPED:
            stretch += 1
            continue
        longest, stretch = max(longest, stretch), 0
        kept.append(Event(k + 2, e))
    return Trace(name, {"semantics": "bigactor", "complete": False}, kept), longest, len(events) - len(kept) - stretch


def rate(name: str, trace: Trace, repeat: int, **options) -> tuple[float, int, int]:
    """(events per second, maximum frontier, inserted steps), best of ``repeat``."""
    best = float("inf")
    for _ in range(repeat):
        system = system_of(name)
        start = time.perf_counter()
        verdict = check_trace(system, trace, **options)
        best = min(best, time.perf_counter() - start)
        assert verdict.verdict == "accepted", (name, verdict.reasons[:3])
    return len(trace.events) / best, verdict.max_frontier, verdict.inserted


def reading_rate(name: str, events: list[dict]) -> float:
    with tempfile.NamedTemporaryFile("w", suffix=".jsonl", delete=False) as f:
        f.write(
            json.dumps({"format": "bigactor-trace", "version": 1, "semantics": "bigactor", "complete": True}) + "\n"
        )
        for e in events:
            f.write(json.dumps(e, ensure_ascii=False) + "\n")
    start = time.perf_counter()
    read_trace(f.name, None)
    seconds = time.perf_counter() - start
    Path(f.name).unlink()
    return len(events) / seconds


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max", type=int, default=1_000_000, help="the longest trace (default 10⁶)")
    parser.add_argument("--repeat", type=int, default=3, help="runs per length up to 10⁴ events (default 3)")
    parser.add_argument("--examples", nargs="*", default=EXAMPLES)
    args = parser.parse_args()
    lengths = [n for n in (10, 100, 1_000, 10_000, 100_000, 1_000_000) if n <= args.max]
    print(
        "| example | events | complete (events/s) | partial: logged events | max inserted | partial (events/s) | frontier (partial) |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|")
    for name in args.examples:
        longest = run(name, lengths[-1])
        for n in lengths:
            events = longest[:n]
            repeat = args.repeat if n <= 10_000 else 1
            full_rate, _, _ = rate(name, complete(name, events), repeat)
            logged, budget, dropped = partial(name, events)
            part_rate, width, inserted = rate(name, logged, repeat, max_inserted=budget)
            assert inserted <= dropped, (inserted, dropped)  # a dropped step no event needs stays out
            print(
                f"| {name} | {n} | {full_rate:,.0f} | {len(logged.events)} | {budget} | {part_rate:,.0f} | {width} |",
                flush=True,
            )
        print(
            f"\n{name}: reading {lengths[-1]} events from JSON Lines: {reading_rate(name, longest):,.0f} events/s\n",
            flush=True,
        )
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"peak resident memory: {peak:,.0f} MiB")


if __name__ == "__main__":
    main()
