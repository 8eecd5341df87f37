"""Bounds and signals (issue 14): --timeout and --max-memory hold inside a step — in the
middle of one matching — on every long command; SIGTERM and a second Ctrl-C end with
the partial report and complete files; outputs are written whole or not at all.

The margins asserted are generous (seconds against a computation that would take
minutes or hours): they say the bound held, not how fast anything is."""

from __future__ import annotations

import io
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from checker.cli.main import main
from checker.loading import UserError, write_text
from conftest import PAPER

ROOT = Path(__file__).resolve().parent.parent


def many(n: int, redex: int) -> str:
    """A model whose one rule has n!/(n-redex)! matchings of its redex: hours of them."""
    return (
        "%active R : 0; %active A : 0; %active B : 0;\n"
        f"%rule many {' | '.join(['A'] * redex)} -> B;\n"
        f"r:R.({' | '.join(['A'] * n)});\n"
    )


@pytest.fixture
def slow(tmp_path) -> str:
    path = tmp_path / "slow.bgm"
    path.write_text(many(14, 7))
    return str(path)


def run(*argv: str) -> tuple[int, str, str, float]:
    out, err = io.StringIO(), io.StringIO()
    started = time.monotonic()
    status = main(list(argv), stdout=out, stderr=err)
    return status, out.getvalue(), err.getvalue(), time.monotonic() - started


def test_a_timeout_holds_inside_one_matching(slow):
    status, out, _, took = run("react", slow, "--timeout", "0.5")
    assert status == 3 and "stopped by the time bound of 0.5 s" in out
    assert took < 5


def test_explore_stops_inside_the_expansion_of_its_first_state(slow):
    status, out, _, took = run("explore", slow, "--timeout", "0.5")
    assert status == 3 and "stopped at --timeout" in out and "1 state, 0 transitions" in out
    assert took < 5


def test_a_state_log_check_stops_with_unknown(slow, tmp_path):
    log = tmp_path / "slow.log"
    log.write_text(Path(slow).read_text().splitlines()[-1][:-1] + "\nr:R.(B | B)\n")
    status, out, _, took = run("check-trace", slow, str(log), "--timeout", "0.5")
    assert status == 3 and out.startswith("unknown: stopped by the time bound of 0.5 s with 0 of 1 steps explained")
    assert took < 5


def test_run_and_the_repl_keep_the_steps_taken(tmp_path):
    spec = str(PAPER / "thm3_2_feedback.bas")  # a grabber that loops for ever
    trace = tmp_path / "run.jsonl"
    status, out, _, _ = run("run", spec, "--max-steps", "100000000", "--timeout", "0.5", "--trace-out", str(trace))
    steps = int(out.rsplit("stopped by the time bound of 0.5 s after ", 1)[1].split()[0])
    assert status == 3 and steps > 0 and len(trace.read_text().splitlines()) == steps + 1
    script = tmp_path / "script"
    script.write_text("run 100000000\nback 1\n")
    status, out, _, _ = run("repl", spec, "--timeout", "0.5", "--script", str(script))
    assert status == 0 and "stopped by the time bound of 0.5 s after" in out and "at #" in out.splitlines()[-1]


def test_areas_of_the_oil_spill_are_bounded():
    """`areas` on ex4_2 ran six minutes and took 6 GB: bounded, it prints what it has."""
    status, out, _, took = run("areas", str(PAPER / "ex4_2_oil_spill.bas"), "--timeout", "1")
    assert status == 3 and out.rstrip().endswith(
        "stopped by the time bound of 1 s: what is not printed above was not computed"
    )
    assert took < 10


def bigactor(*argv: str, **kwargs) -> subprocess.Popen:
    return subprocess.Popen(
        [sys.executable, "-m", "checker", *argv],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        **kwargs,
    )


def test_a_memory_bound_holds_inside_one_matching(tmp_path):
    big = tmp_path / "big.bgm"
    big.write_text(many(120, 3))  # 1.7 million occurrences, each kept
    process = bigactor("react", str(big), "--max-memory", "300")
    out, _ = process.communicate(timeout=300)
    assert process.returncode == 3 and "stopped by the memory bound of 300 MB" in out


def started_run(tmp_path) -> tuple[subprocess.Popen, Path]:
    trace = tmp_path / "run.jsonl"
    process = bigactor("run", str(PAPER / "thm3_2_feedback.bas"), "--max-steps", "100000000", "--trace-out", str(trace))
    deadline = time.monotonic() + 60
    while process.stdout.readline().split(".")[0] != "50" and time.monotonic() < deadline:
        pass  # until 50 steps are printed
    return process, trace


@pytest.mark.parametrize("signals", [[signal.SIGTERM], [signal.SIGINT, signal.SIGINT]])
def test_a_signal_ends_with_the_partial_report_and_a_whole_trace(tmp_path, signals):
    process, trace = started_run(tmp_path)
    for s in signals:
        process.send_signal(s)
        time.sleep(0.005)
    out, _ = process.communicate(timeout=60)
    assert process.returncode == 3
    steps = int(out.rsplit("stopped by an interruption after ", 1)[1].split()[0])
    lines = trace.read_text().splitlines()
    assert len(lines) == steps + 1 and all(json.loads(line) for line in lines)
    status, checked, _, _ = run("check-trace", str(PAPER / "thm3_2_feedback.bas"), str(trace))
    assert status == 0 and checked.startswith(f"accepted: {steps} events explained")


def test_an_output_is_written_whole_or_not_at_all(tmp_path, monkeypatch):
    target = tmp_path / "out.jsonl"
    target.write_text("the old file\n")

    def full_disk(src, dst):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "replace", full_disk)
    with pytest.raises(UserError, match=r"out.jsonl: cannot write the trace \(No space left on device\)"):
        write_text(str(target), "a new file\n", "the trace")
    assert target.read_text() == "the old file\n" and os.listdir(tmp_path) == ["out.jsonl"]


def test_a_full_device_is_an_error_not_half_a_trace():
    status, _, err, _ = run("run", str(PAPER / "ex3_5_app2_social2.bas"), "--trace-out", "/dev/full")
    assert status == 2 and err == "bigactor: /dev/full: cannot write the trace (No space left on device)\n"


def test_a_full_standard_output_is_a_resource_error():
    with open("/dev/full", "w") as full:
        done = subprocess.run(
            [sys.executable, "-m", "checker", "explore", str(PAPER / "ex3_10_grabber.bas")],
            cwd=ROOT,
            stdout=full,
            stderr=subprocess.PIPE,
            text=True,
            timeout=120,
        )
    assert done.returncode == 2 and done.stderr == "bigactor: No space left on device\n"


@pytest.mark.parametrize(
    ("option", "value", "bound"),
    [("--timeout", "0.5", "time bound of 0.5 s"), ("--max-memory", "1", "memory bound of 1 MB")],
)
def test_a_theorem_is_bounded_before_its_first_step(option, value, bound):
    """Theorem 3.4 asks for disjoint areas at c0 (Def 3.14): on forty tokens and a rule of
    three parameters, seconds of work before exploration starts, bounded as well — by
    time and by memory (a process is past 1 MB from its start)."""
    status, out, err, _ = run(
        "explore", str(ROOT / "tests" / "specs" / "forty_tokens.bas"), "--theorem", "3.4", option, value
    )
    assert status == 3 and f"stopped by the {bound} before a result" in err, (out, err)
