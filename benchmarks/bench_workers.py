"""``--workers``: the same space explored by one process and by two, side by side on
this machine: BigMC's dining philosophers (``dining.bgm`` scaled to N, 3^N − 1 states)
from N=9 to N=11 (177 146 states), each run in a fresh process, one worker and two
interleaved, with the states, transitions and CPU time of every process.  A shared
virtual machine's speed drifts by ±25 % over minutes: the runs are made in rounds (one
worker, then two), ROUNDS of them, and the speed-up is the median of the rounds' (each
shown), the times the medians.

    python benchmarks/bench_workers.py [N …]
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bench_explore import dining_model  # noqa: E402

RUN = r"""
import json, resource, sys, time
sys.path.insert(0, {root!r})
from checker.engine.explore import explore
from semantics.bigraphs.bgm import read_model
from semantics.bigraphs.reactive_system import ReactiveSystem
ts = ReactiveSystem(read_model({text!r}, "bench.bgm"))
start = time.perf_counter()
space = explore(ts, workers={workers})
seconds = time.perf_counter() - start
me, them = (resource.getrusage(w) for w in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN))
print(json.dumps({{"states": space.states, "transitions": space.transitions, "workers": space.workers,
    "seconds": seconds, "cpu_explorer": me.ru_utime + me.ru_stime, "cpu_workers": them.ru_utime + them.ru_stime,
    "peak_mb": max(me.ru_maxrss, them.ru_maxrss) / 1024}}))
"""


ROUNDS = 3
"""Rounds of one worker then two, for each size (N=11: five minutes each)."""


def run(n: int, workers: int) -> dict:
    code = RUN.format(root=str(ROOT), text=dining_model(n), workers=workers)
    return json.loads(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout)


def main() -> None:
    sizes = [int(a) for a in sys.argv[1:]] or [9, 10, 11]
    print(
        "| system | states | transitions | 1 worker | 2 workers | speed-up | CPU: explorer + workers (2) | peak RSS (1 / 2) |"
    )
    print("|---|---:|---:|---:|---:|---:|---|---|")
    for n in sizes:
        rounds = [(run(n, 1), run(n, 2)) for _ in range(ROUNDS)]
        for one, two in rounds:
            assert (one["states"], one["transitions"]) == (two["states"], two["transitions"]) and two["workers"] == 2
        speedups = sorted(one["seconds"] / two["seconds"] for one, two in rounds)
        one = median([one for one, _ in rounds])
        two = median([two for _, two in rounds])
        each = f" ({', '.join(f'{x:.2f}' for x in speedups)})"
        print(
            f"| dining N={n} | {one['states']:,} | {one['transitions']:,} | {one['seconds']:.1f} s | "
            f"{two['seconds']:.1f} s | {speedups[len(speedups) // 2]:.2f}×{each} | "
            f"{two['cpu_explorer']:.1f} s + {two['cpu_workers']:.1f} s | "
            f"{one['peak_mb']:.0f} / {two['peak_mb']:.0f} MiB |"
        )


def median(runs: list[dict]) -> dict:
    """The run of median time."""
    return sorted(runs, key=lambda r: r["seconds"])[len(runs) // 2]


if __name__ == "__main__":
    main()
