"""Streaming trace checking (checker/traces/check.py, reading.py): a trace is read once,
an event at a time; each step of the derivation leaves as soon as the trace determines
it (``--derivation F``), so that nothing grows with the trace; ``--follow`` checks a
trace while it is being written."""

from __future__ import annotations

import io
import json
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from test_trace_check import SYSTEMS, as_trace, run_trace

from checker.cli.main import main
from checker.traces.check import UNKNOWN_SHOWN, check_trace
from checker.traces.reading import Event, Trace, open_trace, read_trace
from checker.traces.writing import events
from conftest import PAPER, paper_system

ROOT = Path(__file__).resolve().parents[1]
GRABBERS = str(PAPER / "thm3_3_grabbers.bas")
HEADER = {"format": "bigactor-trace", "version": 1, "semantics": "bigactor", "complete": True}


def write_trace(path: Path, name: str, seed: int, steps: int, header: dict = HEADER) -> list[dict]:
    found = events(run_trace(paper_system(name), seed, steps))
    path.write_text("".join(json.dumps(e) + "\n" for e in [header, *found]), encoding="utf-8")
    return found


@settings(max_examples=40, deadline=None)
@given(st.sampled_from(sorted(SYSTEMS)), st.integers(0, 10_000), st.booleans())
def test_each_step_leaves_before_the_next_event_is_read_where_one_candidate_is_left(name, seed, complete):
    """Read lazily, the trace's events and the sink's steps interleave: when an event
    leaves one candidate, every step up to it has been given before the next is read.
    And the derivation given is the one a whole trace gets, step for step."""
    system = SYSTEMS[name]
    whole = as_trace(system, run_trace(system, seed, 40), complete=complete)
    order: list[tuple[str, int]] = []
    given_steps: list = []

    def lazily():
        for e in whole.events:
            order.append(("read", e.line))
            yield e

    def sink(step):
        order.append(("given", len(given_steps)))
        given_steps.append(step)

    streamed = check_trace(system, Trace("<lazy>", whole.header, lazily()), derivation=sink)
    kept = check_trace(system, whole)
    assert (streamed.verdict, streamed.events, streamed.explained) == (kept.verdict, kept.events, kept.explained)
    assert streamed.derivation == [] and [s.label for s in given_steps] == [s.label for s in kept.derivation]
    assert streamed.inserted == kept.inserted
    if streamed.max_frontier == 1:  # one candidate throughout: each event's steps leave before the next is read
        reads = [k for k, (what, _) in enumerate(order) if what == "read"]
        for before, after in zip(reads, reads[1:], strict=False):
            assert any(what == "given" for what, _ in order[before:after])


def test_a_trace_is_read_as_it_is_checked(tmp_path):
    """A bad line far into the trace is found when the replay reaches it, not before:
    the events before it are checked already (and given to the sink)."""
    path = tmp_path / "t.jsonl"
    found = write_trace(path, "thm3_3_grabbers.bas", 1, 30)
    with path.open("a", encoding="utf-8") as f:
        f.write("this is not JSON\n")
    given_steps = []
    with pytest.raises(Exception, match=rf"t.jsonl:{len(found) + 2}: not JSON"):
        check_trace(paper_system("thm3_3_grabbers.bas"), open_trace(str(path)), derivation=given_steps.append)
    assert len(given_steps) == len(found)


def test_the_derivation_goes_to_a_file_as_json_lines(tmp_path):
    path, out_file = tmp_path / "t.jsonl", tmp_path / "derivation.jsonl"
    found = write_trace(path, "thm3_3_grabbers.bas", 2, 50)
    out = io.StringIO()
    assert main(["check-trace", GRABBERS, str(path), "--derivation", str(out_file)], stdout=out) == 0
    lines = [json.loads(line) for line in out_file.read_text(encoding="utf-8").splitlines()]
    kept = check_trace(paper_system("thm3_3_grabbers.bas"), read_trace(str(path)))
    assert lines == [step.to_json() for step in kept.derivation]
    assert [d["line"] for d in lines] == list(range(2, len(found) + 2))
    text = out.getvalue()
    assert f"derivation: {len(found)} steps written to {out_file}" in text
    assert "line 2:" not in text  # not printed as well
    out = io.StringIO()
    assert main(["check-trace", GRABBERS, str(path), "--derivation", str(out_file), "--json"], stdout=out) == 0
    shown = json.loads(out.getvalue())
    assert "derivation" not in shown and shown["derivation_steps"] == len(found)


def test_the_derivation_file_keeps_what_was_derived_when_a_bound_stops_the_check(tmp_path, monkeypatch):
    from checker.traces import check

    path, out_file = tmp_path / "t.jsonl", tmp_path / "derivation.jsonl"
    write_trace(path, "thm3_3_grabbers.bas", 3, 60)
    calls = {"n": 0}
    original = check._instances

    def slowing(*args):  # the 21st event outlasts the time bound: the check stops at the 22nd
        calls["n"] += 1
        if calls["n"] == 21:
            time.sleep(1.0)
        return original(*args)

    monkeypatch.setattr(check, "_instances", slowing)
    out = io.StringIO()
    assert (
        main(["check-trace", GRABBERS, str(path), "--derivation", str(out_file), "--timeout", "0.3"], stdout=out) == 3
    )
    assert "unknown: stopped by the time bound of 0.3 s with 21 of the 22 read events explained" in out.getvalue()
    assert len(out_file.read_text(encoding="utf-8").splitlines()) == 21


def test_undefined_fields_are_listed_up_to_a_bound_then_counted(tmp_path):
    path = tmp_path / "t.jsonl"
    found = write_trace(path, "thm3_3_grabbers.bas", 4, 40)
    path.write_text(
        "".join(json.dumps(e) + "\n" for e in [HEADER, *({**e, "thread": 7} for e in found)]), encoding="utf-8"
    )
    verdict = check_trace(paper_system("thm3_3_grabbers.bas"), open_trace(str(path)))
    assert len(verdict.unknown_fields) == UNKNOWN_SHOWN and verdict.unknown_more == len(found) - UNKNOWN_SHOWN
    out = io.StringIO()
    main(["check-trace", GRABBERS, str(path)], stdout=out)
    assert f"(and {len(found) - UNKNOWN_SHOWN} more lines with fields the format does not define)" in out.getvalue()


def test_a_line_longer_than_the_input_bound_is_an_error_not_a_memory_exhaustion(tmp_path):
    path = tmp_path / "t.jsonl"
    path.write_text(json.dumps(HEADER) + "\n" + '{"rule": "fun", "actor": "' + "a" * 3_000_000 + '"}\n')
    err = io.StringIO()
    assert main(["--max-input", "1", "check-trace", GRABBERS, str(path)], stdout=io.StringIO(), stderr=err) == 2
    assert "t.jsonl:2: a line longer than 1048576 bytes" in err.getvalue()


def test_follow_reports_steps_as_the_trace_is_written_and_stops_at_a_rejection(tmp_path):
    path = tmp_path / "live.jsonl"
    found = write_trace(path, "thm3_3_grabbers.bas", 5, 20)
    lines = [json.dumps(e) + "\n" for e in [HEADER, *found]]
    path.write_text(lines[0] + lines[1], encoding="utf-8")
    process = subprocess.Popen(
        [sys.executable, "-m", "checker", "check-trace", GRABBERS, str(path), "--follow", "--timeout", "60"],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        text=True,
    )
    assert process.stdout is not None
    first = process.stdout.readline()  # the first event's step, before the rest is written
    assert first.startswith("  line 2: ")

    def writer():
        with path.open("a", encoding="utf-8") as f:
            for line in lines[2:]:
                f.write(line[: len(line) // 2])  # a line is written in two halves
                f.flush()
                time.sleep(0.01)
                f.write(line[len(line) // 2 :])
                f.flush()
            f.write(json.dumps({"rule": "mgrt", "actor": "nobody", "to": "nowhere"}) + "\n")

    thread = threading.Thread(target=writer)
    thread.start()
    out, _ = process.communicate(timeout=60)
    thread.join()
    assert process.returncode == 1, out
    assert out.count("  line ") >= len(found) - 1
    assert f"rejected at line {len(found) + 2}" in out


def test_follow_ends_with_the_acceptance_of_what_was_written_when_stopped(tmp_path):
    path = tmp_path / "live.jsonl"
    found = write_trace(path, "thm3_3_grabbers.bas", 6, 10)
    out = io.StringIO()
    assert main(["check-trace", GRABBERS, str(path), "--follow", "--timeout", "1"], stdout=out) == 0
    text = out.getvalue()
    assert text.count("  line ") == len(found)
    assert (
        f"unknown: stopped by the time bound of 1 s with {len(found)} of the {len(found)} read events explained" in text
    )


def test_follow_and_derivation_are_for_json_lines(tmp_path):
    log = tmp_path / "states.log"
    log.write_text("a_A\n", encoding="utf-8")
    err = io.StringIO()
    assert (
        main(
            ["check-trace", str(ROOT / "tests/corpus/bars-scala"), str(log), "--format", "state-log", "--follow"],
            stderr=err,
        )
        == 2
    )
    assert "--follow and --derivation are for JSON Lines traces" in err.getvalue()


def test_event_lines_are_numbered_as_in_the_file(tmp_path):
    path = tmp_path / "t.jsonl"
    path.write_text(json.dumps(HEADER) + "\n\n" + json.dumps({"rule": "fun", "actor": "x"}) + "\n", encoding="utf-8")
    trace = open_trace(str(path))
    assert trace.header == HEADER and [e.line for e in trace.events] == [3]
    assert isinstance(next(iter(open_trace(str(path)).events)), Event)
