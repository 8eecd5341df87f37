"""``check-trace`` on long traces, as a user runs it: the whole command in a fresh
process — reading the trace as a stream, checking it, writing the derivation to a file
(``--derivation F``) — its events per second and its peak resident memory, against the
trace's length (10⁴ to 10⁶ events), and the same without ``--derivation`` (the
derivation kept, to be printed) for comparison.

A trace is a seeded random run of a paper example that runs for ever, written as
``run --trace-out`` writes it (bench_trace_check.run).

    python benchmarks/bench_trace_stream.py [--max 1000000] [--examples NAME …]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bench_trace_check import run  # noqa: E402

HEADER = {"format": "bigactor-trace", "version": 1, "semantics": "bigactor", "complete": True}


def command(spec: str, trace: str, *extra: str) -> tuple[float, float, str]:
    """Seconds and peak RSS (MiB) of one ``check-trace`` process, and its first line."""
    start = time.perf_counter()
    with tempfile.TemporaryFile("w+") as out:
        process = subprocess.Popen(
            [sys.executable, "-m", "checker", "check-trace", spec, trace, *extra], cwd=ROOT, stdout=out
        )
        _, status, usage = os.wait4(process.pid, 0)  # this child's own peak, not the largest so far
        seconds = time.perf_counter() - start
        process.returncode = os.waitstatus_to_exitcode(status)
        out.seek(0)
        first = out.readline()
    if process.returncode != 0:
        raise SystemExit(f"check-trace failed ({process.returncode}): {first}")
    return seconds, usage.ru_maxrss / 1024, first


def write_traces(name: str, lengths: list[int], scratch: str) -> None:
    """The traces of a run, one file per length (prefixes of one run)."""
    longest = run(name, lengths[-1])
    for n in lengths:
        with (Path(scratch) / f"{name}_{n}.jsonl").open("w", encoding="utf-8") as f:
            f.write(json.dumps(HEADER) + "\n")
            for e in longest[:n]:
                f.write(json.dumps(e, ensure_ascii=False) + "\n")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max", type=int, default=1_000_000)
    parser.add_argument("--examples", nargs="*", default=["thm3_3_grabbers", "ex3_9_backchannel"])
    parser.add_argument("--write", nargs=2, metavar=("NAME", "DIR"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    lengths = [n for n in (10_000, 100_000, 1_000_000) if n <= args.max]
    if args.write:
        return write_traces(args.write[0], lengths, args.write[1])
    print(
        "| example | events | trace (MiB) | `--derivation F`: events/s | peak RSS | kept and printed: events/s | peak RSS |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|")
    with tempfile.TemporaryDirectory() as scratch:
        for name in args.examples:
            spec = str(ROOT / "paper_examples" / f"{name}.bas")
            # written by a process of their own: a check-trace process forked from one that
            # holds a million events would count them in its peak (Linux keeps it across exec)
            subprocess.run(
                [sys.executable, __file__, "--max", str(args.max), "--write", name, scratch], check=True, cwd=ROOT
            )
            for n in lengths:
                trace = Path(scratch) / f"{name}_{n}.jsonl"
                streamed, streamed_peak, first = command(
                    spec, str(trace), "--derivation", str(Path(scratch) / "d.jsonl")
                )
                assert first.startswith("accepted"), first
                kept, kept_peak, _ = command(spec, str(trace))
                size = trace.stat().st_size / 2**20
                print(
                    f"| {name} | {n:,} | {size:,.0f} | {n / streamed:,.0f} | {streamed_peak:,.0f} MiB | "
                    f"{n / kept:,.0f} | {kept_peak:,.0f} MiB |",
                    flush=True,
                )


if __name__ == "__main__":
    main()
