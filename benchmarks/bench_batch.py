"""Batch jobs (checker.engine.batch) on this machine: the same batch in one process, on
two forked workers, and as Ray tasks on a local instance (2 CPUs), each in a fresh
process, in rounds (one way after the other in each: a shared machine drifts), the wall
time of the whole command (Ray's start included, and measured alone: the speed-up net of
it is the one a long batch sees) and the median of each over the rounds.

- ``check-trace`` of the original runtime's 318 logs (``tests/corpus/bars-scala/logs``);
- ``bench_theorems.py``'s generated systems, Theorem 3.3 and its repair, ``--count`` of them.

    python benchmarks/bench_batch.py [--rounds 3] [--count 1000]
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BARS = ROOT / "tests" / "corpus" / "bars-scala"
WAYS = {"1 process": ["--workers", "1"], "2 workers": ["--workers", "2"], "Ray, 2 CPUs": ["--ray"]}


def timed(command: list[str]) -> float:
    started = time.perf_counter()
    subprocess.run(command, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
    return time.perf_counter() - started


def batches(count: int) -> dict[str, dict[str, list[str]]]:
    trace = [sys.executable, "-m", "checker", "check-trace", str(BARS), str(BARS / "logs"), "--rules", "bars"]
    theorems = [sys.executable, "benchmarks/bench_theorems.py", "--count", str(count)]
    theorems += ["--theorems", "3.3", "--readings", "default"]
    jobs = {"--workers": "--jobs"}
    return {
        "check-trace, 318 logs": {way: trace + options for way, options in WAYS.items()},
        f"Theorem 3.3 and 3.3r, {count} generated systems": {
            way: theorems + [jobs.get(o, o) for o in options] for way, options in WAYS.items()
        },
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--count", type=int, default=1000)
    args = parser.parse_args()
    start = [sys.executable, "-c", "from checker.engine import on_ray; on_ray.connect(on_ray.LOCAL)"]
    starts = sorted(timed(start) for _ in range(args.rounds))
    ray_start = starts[len(starts) // 2]
    print(
        f"Ray's start alone (a local instance, 2 CPUs, the process included): {ray_start:.1f} s (the rounds: {', '.join(f'{t:.1f}' for t in starts)})\n"
    )
    print("| batch | " + " | ".join(WAYS) + " | speed-up, 2 workers | speed-up, Ray | … net of its start |")
    print("|---|" + "---:|" * (len(WAYS) + 3))
    for name, commands in batches(args.count).items():
        runs: dict[str, list[float]] = {way: [] for way in commands}
        for _ in range(args.rounds):
            for way, command in commands.items():
                runs[way].append(timed(command))
        med = {way: statistics.median(times) for way, times in runs.items()}
        one = med["1 process"]
        cells = " | ".join(f"{med[way]:.1f} s ({', '.join(f'{t:.1f}' for t in runs[way])})" for way in commands)
        ray = med["Ray, 2 CPUs"]
        speed_ups = f"{one / med['2 workers']:.2f}× | {one / ray:.2f}× | {one / (ray - ray_start):.2f}×"
        print(f"| {name} | {cells} | {speed_ups} |", flush=True)


if __name__ == "__main__":
    main()
