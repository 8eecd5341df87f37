"""Batch jobs (checker/engine/batch.py): many independent checks run on the machine's
cores, their results in order, and ``check-trace SPEC DIR``, which checks each trace of a
directory so — every log of the original runtime's corpus at once, each with the
verdict it has alone (tests/test_trace_check.py)."""

from __future__ import annotations

import io
import json
import os
import signal
import subprocess
import sys
import threading
from pathlib import Path

import pytest
from paths import corpus_root
from test_trace_check import CORRUPTED, LOGS, REJECTED

from checker.cli.main import main
from checker.engine.batch import run_batch

BARS = corpus_root() / "bars-scala"
SPEC = "paper_examples/ex3_5_app2_social2.bas"


def square(n: int) -> int:
    return n * n


def fails_at_three(n: int) -> int:
    if n == 3:
        raise ValueError("three")
    return n


def killed(n: int) -> int:
    os.kill(os.getpid(), signal.SIGKILL)  # as the kernel's out-of-memory killer does
    return n


@pytest.mark.parametrize("workers, chunk", [(1, 1), (2, 1), (2, 3), (3, 50)])
def test_the_results_come_in_the_jobs_order_wherever_they_run(workers, chunk):
    items = list(range(37))
    assert list(run_batch(square, items, workers=workers, chunk=chunk)) == [n * n for n in items]


def test_a_job_s_exception_ends_the_batch_and_what_cannot_be_sent_is_said():
    with pytest.raises(ValueError, match="three"):
        list(run_batch(fails_at_three, list(range(8)), workers=2))
    with pytest.raises(TypeError, match="pickle"):  # said at once: the pool alone would wait for ever
        list(run_batch(square, [threading.Lock(), 2], workers=2))


def test_a_worker_killed_is_running_out_of_memory():
    with pytest.raises(MemoryError, match="killed"):
        list(run_batch(killed, [1, 2], workers=2))


def test_every_log_of_the_corpus_has_in_a_directory_the_verdict_it_has_alone():
    out = io.StringIO()
    status = main(
        ["check-trace", str(BARS), str(BARS / "logs"), "--rules", "bars", "--json", "--workers", "2"], stdout=out
    )
    report = json.loads(out.getvalue())
    assert status == 2  # the worst of them: the corrupted logs are input errors
    assert report["where"] == "on 2 workers"
    statuses = {Path(t["trace"]).name: t["status"] for t in report["traces"]}
    assert list(statuses) == [log.name for log in LOGS]  # every one, in order
    assert statuses == {log.name: 1 if log.name in REJECTED else 2 if log.name in CORRUPTED else 0 for log in LOGS}
    rejected = {Path(t["trace"]).name: t["rejected_at"]["line"] for t in report["traces"] if t["status"] == 1}
    assert rejected == {name: line for name, (line, _) in REJECTED.items()}
    assert all("oom" in t["error"] and ":2:" in t["error"] for t in report["traces"] if t["status"] == 2)
    assert report["summary"] == {
        "traces": 318,
        "checked": 318,
        "accepted": 318 - len(REJECTED) - len(CORRUPTED),
        "rejected": len(REJECTED),
        "unreadable": len(CORRUPTED),
        "seconds": report["summary"]["seconds"],
    }


def recorded(folder: Path) -> Path:
    """A trace of the social network example, written by ``run``: accepted."""
    trace = folder / "good.jsonl"
    argv = ["run", SPEC, "--seed", "6", "--schedule", "fcfs", "--trace-out", str(trace)]
    assert main(argv, stdout=io.StringIO(), stderr=io.StringIO()) == 0
    return trace


def test_a_directory_s_status_is_its_worst_trace_s(tmp_path):
    good = recorded(tmp_path)
    lines = good.read_text().splitlines()
    event = json.loads(lines[3])
    event["rule"] = "rcv" if event["rule"] != "rcv" else "fun"
    (tmp_path / "changed.jsonl").write_text("\n".join([*lines[:3], json.dumps(event), *lines[4:]]) + "\n")
    (tmp_path / "broken.jsonl").write_text(lines[0] + "\n{not json\n")
    (tmp_path / "notes.txt").write_text("not a trace: not read\n")

    def check(*options: str) -> tuple[int, list[str]]:
        out = io.StringIO()
        status = main(["check-trace", SPEC, str(tmp_path), *options], stdout=out, stderr=io.StringIO())
        return status, out.getvalue().splitlines()

    status, said = check("--workers", "2")
    assert status == 2
    assert said[0] == "broken.jsonl: unreadable" and said[1].startswith(
        f"  bigactor: {tmp_path / 'broken.jsonl'}:2: not JSON"
    )
    assert any(line.startswith("changed.jsonl: rejected") for line in said)
    assert any(line.startswith("good.jsonl: accepted") for line in said)
    assert said[-1].startswith(f"3 traces in {tmp_path}, checked on 2 workers in ")
    assert said[-1].endswith(": 1 accepted, 1 rejected, 1 unreadable")
    (tmp_path / "broken.jsonl").unlink()
    assert check("--workers", "1")[0] == 1
    (tmp_path / "changed.jsonl").unlink()
    status, said = check()
    assert status == 0 and said[-1].endswith(": 1 accepted")


def test_what_is_for_one_trace_or_for_a_directory_is_refused_for_the_other(tmp_path):
    good = recorded(tmp_path)
    for argv, said in [
        ([SPEC, str(good), "--workers", "2"], "--workers and --ray share out a directory's traces"),
        ([SPEC, str(tmp_path), "--follow"], "--follow and --derivation are for one trace"),
        ([SPEC, str(tmp_path / "empty")], "no trace in it (*.jsonl, *.log)"),
        (["missing.bas", str(tmp_path)], "missing.bas: no such file or directory"),
        ([SPEC, str(tmp_path), "--reading", "fcfs=never"], "fcfs"),
    ]:
        (tmp_path / "empty").mkdir(exist_ok=True)
        err = io.StringIO()
        assert main(["check-trace", *argv], stdout=io.StringIO(), stderr=err) == 2
        assert said in err.getvalue() and err.getvalue().count("bigactor:") == 1  # said once


def test_without_ray_a_directory_on_ray_says_how_to_have_it(tmp_path, monkeypatch):
    recorded(tmp_path)
    monkeypatch.setitem(sys.modules, "ray", None)  # import ray fails, as where it is not installed
    err = io.StringIO()
    assert main(["check-trace", SPEC, str(tmp_path), "--ray"], stdout=io.StringIO(), stderr=err) == 2
    assert err.getvalue() == "bigactor: --ray needs Ray: pip install '.[ray]' (or pip install ray)\n"


def test_ctrl_c_keeps_the_verdicts_given_and_says_how_far_it_went():
    command = [sys.executable, "-m", "checker", "check-trace", str(BARS), str(BARS / "logs"), "--rules", "bars"]
    run = subprocess.Popen(command, stdout=subprocess.PIPE, text=True, start_new_session=True)
    assert run.stdout is not None
    first = run.stdout.readline()  # a verdict given: the workers are at work
    os.killpg(run.pid, signal.SIGINT)  # the terminal's Ctrl-C: the command and its workers
    rest = run.stdout.read().splitlines()
    assert run.wait(timeout=60) == 3
    given = [first.rstrip("\n"), *rest[:-1]]
    assert 1 <= len(given) < 318 and all(line.startswith("LOG_") for line in given)
    assert rest[-1].endswith(f"stopped by an interruption after {len(given)} of 318")
