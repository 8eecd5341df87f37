"""How closely --timeout and --max-memory hold inside one step, and what the checks cost.

1. A model whose one rule has 14!/7! matchings of its redex (hours of them): ``bigactor
   react`` with --timeout S (in this process: the time the command took, less what it
   spends outside the bound).
2. A model whose one rule has 1.7 million occurrences, each kept: ``bigactor react``
   with --max-memory MB; the peak resident memory of the process.
3. The price of the safe points (``semantics.budget.check``) in matching: all 30 240
   matchings of a 5-node redex in a 10-node bigraph, how many safe points they pass
   and what one costs.

    python benchmarks/bench_bounds.py        # prints Markdown tables
"""

from __future__ import annotations

import io
import resource
import statistics
import subprocess
import sys
import tempfile
import time
import timeit
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from checker.cli.main import main as main_command  # noqa: E402
from semantics import budget  # noqa: E402
from semantics.bigraphs.bgm import read_model  # noqa: E402
from semantics.bigraphs.matching import occurrences  # noqa: E402


def many(n: int, redex: int) -> str:
    return (
        "%active R : 0; %active A : 0; %active B : 0;\n"
        f"%rule many {' | '.join(['A'] * redex)} -> B;\n"
        f"r:R.({' | '.join(['A'] * n)});\n"
    )


def command(*argv: str) -> tuple[float, float, str]:
    """Wall seconds, peak resident MB of the child, and its stdout."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    started = time.monotonic()
    done = subprocess.run([sys.executable, "-m", "checker", *argv], cwd=ROOT, capture_output=True, text=True)
    took = time.monotonic() - started
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    return took, max(peak, before) / 1024, done.stdout


def timeouts(path: str) -> None:
    """In this process (its start-up is not the bound's business): the command's time,
    less what it spends outside the bound (reading the model, printing), measured with
    --timeout 0.001."""

    def took(bound: float) -> float:
        out = io.StringIO()
        started = time.monotonic()
        main_command(["react", path, "--timeout", str(bound)], stdout=out)
        assert "stopped by the time bound" in out.getvalue(), out.getvalue()[-300:]
        return time.monotonic() - started

    outside = statistics.median(took(0.001) for _ in range(5))
    print(f"Reading the model and reporting: {outside:.3f} s (subtracted below).\n")
    print("| --timeout (s) | took (s) | over the bound |")
    print("|---:|---:|---:|")
    for bound in (0.5, 1, 2, 5):
        spent = took(bound) - outside
        print(f"| {bound:g} | {spent:.2f} | {100 * (spent - bound) / bound:+.1f} % |")


def memory(path: str) -> None:
    print("\n| --max-memory (MB) | peak resident (MB) | over the bound |")
    print("|---:|---:|---:|")
    for bound in (300, 500, 700):
        _, peak, out = command("react", path, "--max-memory", str(bound))
        assert "stopped by the memory bound" in out, out[-300:]
        print(f"| {bound} | {peak:.0f} | {100 * (peak - bound) / bound:+.1f} % |")


def price() -> None:
    model = read_model(many(10, 5), "<bench>")
    rule = model.templates[0].instantiate(model.agent)
    agent = model.agent

    def median_time() -> float:
        times = []
        for _ in range(7):
            started = time.perf_counter()
            count = sum(1 for _ in occurrences(agent, rule.redex, rule.literal))
            times.append(time.perf_counter() - started)
        assert count == 30240, count
        return statistics.median(times)

    took = median_time()
    calls = 0
    kept = budget.check

    def counted() -> None:
        nonlocal calls
        calls += 1
        kept()

    budget.check = counted
    try:
        sum(1 for _ in occurrences(agent, rule.redex, rule.literal))
    finally:
        budget.check = kept
    each = timeit.timeit(budget.check, number=1_000_000) / 1_000_000
    print("\n| matching 30 240 occurrences | |")
    print("|---|---:|")
    print(f"| time (median of 7) | {took:.3f} s |")
    print(f"| safe points passed | {calls:,} |")
    print(f"| one safe point | {each * 1e9:.0f} ns |")
    print(f"| their share of the time | {100 * calls * each / took:.1f} % |")


def main() -> None:
    with tempfile.TemporaryDirectory() as scratch:
        slow = Path(scratch) / "slow.bgm"
        slow.write_text(many(14, 7))
        big = Path(scratch) / "big.bgm"
        big.write_text(many(120, 3))
        timeouts(str(slow))
        memory(str(big))
    price()


if __name__ == "__main__":
    main()
