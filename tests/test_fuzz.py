"""Fuzzing every reader and command (issue 14): Hypothesis mutates real inputs — the
thesis's models and specs, traces and state logs the tools wrote, REPL scripts,
command lines — and every command must end with a status of 0–3, never an internal
error or a traceback, within a bounded time.  The causes found earlier are kept as
examples, so each run tries them first."""

from __future__ import annotations

import contextlib
import functools
import io
import json
import os
import signal
import tempfile
from collections.abc import Iterator
from pathlib import Path

import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from checker.cli.main import main
from conftest import PAPER

ROOT = Path(__file__).resolve().parent.parent
FUZZ = settings(max_examples=60, deadline=None)
HANG = 30
"""Seconds an input may take before it counts as a hang (the commands are bounded
below it, with --timeout where they have one)."""


class Hang(Exception):
    pass


def _alarm(signum, frame):
    raise Hang(f"no answer in {HANG} s")


def command(argv: list[str], stdin: str = "") -> tuple[int, str]:
    """Run a command in this process, in a scratch directory (a fuzzed REPL may ``save``
    anywhere): its status and what it printed on stderr."""
    out, err = io.StringIO(), io.StringIO()
    previous = signal.signal(signal.SIGALRM, _alarm)
    here = os.getcwd()
    signal.alarm(HANG)
    try:
        with tempfile.TemporaryDirectory() as scratch:
            os.chdir(scratch)
            status = main(argv, stdout=out, stderr=err, stdin=io.StringIO(stdin))
    finally:
        os.chdir(here)
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
    return status, err.getvalue()


def sane(status: int, err: str) -> None:
    assert status in (0, 1, 2, 3), (status, err)
    assert "internal error" not in err and "Traceback" not in err, err


TOKENS = [
    "%active", "%passive", "%name", "%rule", "%check", "%property", ";", ":", ".", "|", "||", "[", "]", "(",
    ")", "$0", "$1", "$99999999999999999999", "->", ",", "-", "\t", "\n", '"', "\\", "\x00", "\ud800", "é",
    "A", "x", "0", "99999999999999999999", "{", "}", "=", "bigactor", "hosted_at", "model", "system",
    "control(", "observe(", "send(", "ready(", "new", "loop", "if", "reading", "option", "locality",
    "HOST", "PARENT(", "CHILDREN(", "LINKED_TO(", "HOSTED_AT(", "nil", "9" * 5000,
]  # fmt: skip


@st.composite
def mutated(draw, text: str) -> str:
    """``text`` with a few spans deleted, repeated or replaced by tokens of the languages."""
    for _ in range(draw(st.integers(1, 4))):
        if not text:
            text = draw(st.sampled_from(TOKENS))
            continue
        i = draw(st.integers(0, len(text) - 1))
        j = draw(st.integers(i, min(len(text), i + 40)))
        how = draw(st.sampled_from(["delete", "repeat", "token", "text"]))
        if how == "delete":
            text = text[:i] + text[j:]
        elif how == "repeat":
            text = text[:j] + text[i:j] * draw(st.integers(1, 3)) + text[j:]
        elif how == "token":
            text = text[:i] + draw(st.sampled_from(TOKENS)) + text[j:]
        else:
            text = text[:i] + draw(st.text(max_size=12)) + text[j:]
    return text


MODELS = sorted(PAPER.glob("*.bgm")) + sorted((ROOT / "tests" / "corpus" / "bigmc").glob("*.bgm"))
SPECS = sorted(PAPER.glob("*.bas"))


@contextlib.contextmanager
def written(name: str, text: str) -> Iterator[str]:
    """``text`` in a file of its own (surrogates and all), for one example."""
    with tempfile.TemporaryDirectory() as scratch:
        path = Path(scratch) / name
        path.write_text(text, encoding="utf-8", errors="surrogatepass")
        yield str(path)


def source(path: Path) -> str:
    """A spec's text with its model's path made absolute, so it reads from anywhere."""
    text = path.read_text(encoding="utf-8")
    return text.replace('model "', f'model "{path.parent}/')


@FUZZ
@given(st.sampled_from(MODELS).flatmap(lambda p: mutated(p.read_text(encoding="utf-8"))))
@example("r:R.A.$99999999999999999999;")
@example("%active A : 0;\nA.$0 | " + "9" * 5000 + ";")
def test_bgm_models(text):
    with written("m.bgm", text) as path:
        for argv in (["parse", path], ["react", path, "--timeout", "5"], ["explore", path, "--timeout", "5"]):
            sane(*command(argv))


@FUZZ
@given(st.sampled_from(SPECS).flatmap(lambda p: mutated(source(p))))
@example('system s; model { %active A : 0; a:A; } bigactor b hosted_at a { send(b, "\\x41"); }')
@example('system s; model { %active A : 0; a:A; } bigactor b hosted_at a { send(b, "\t"); }')
def test_bas_specs(text):
    with written("s.bas", text) as path:
        for argv in (
            ["show", path],
            ["run", path, "--max-steps", "30", "--timeout", "5"],
            ["explore", path, "--max-states", "200", "--timeout", "5"],
        ):
            sane(*command(argv))


SPEC = PAPER / "ex3_5_app2_social2.bas"


@functools.cache
def a_trace() -> str:
    with tempfile.TemporaryDirectory() as scratch:
        path = Path(scratch) / "t.jsonl"
        command(["run", str(SPEC), "--seed", "3", "--trace-out", str(path)])
        return path.read_text(encoding="utf-8")


JSON_VALUES = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats(allow_nan=True) | st.text(max_size=8),
    lambda inner: st.lists(inner, max_size=3) | st.dictionaries(st.text(max_size=6), inner, max_size=3),
    max_leaves=6,
)
FIELDS = ["rule", "actor", "cmd", "query", "observation", "reaction", "match", "to", "value", "child", "state", "seq"]


@FUZZ
@given(st.data())
@example(data=None)
def test_traces(data):
    lines = a_trace().splitlines()
    if data is None:  # the causes found before: a rule that is not a string, a lone surrogate
        lines[1] = json.dumps({"rule": ["nil"]})
        lines[2] = '{"rule": "req", "actor": "\\ud800"}'
    else:
        k = data.draw(st.integers(0, len(lines) - 1))
        if data.draw(st.booleans()):
            event = json.loads(lines[k])
            event[data.draw(st.sampled_from(FIELDS))] = data.draw(JSON_VALUES)
            lines[k] = json.dumps(event)
        else:
            lines[k] = data.draw(mutated(lines[k]))
    with written("fuzzed.jsonl", "\n".join(lines) + "\n") as path:
        for extra in ([], ["--partial", "--json"]):
            sane(*command(["check-trace", str(SPEC), path, "--timeout", "5", *extra]))


LOG = ROOT / "tests" / "corpus" / "bars-scala" / "logs"


@FUZZ
@given(st.sampled_from(sorted(LOG.glob("*.log"))[:20]).flatmap(lambda p: mutated(p.read_text(encoding="utf-8"))))
@example("")
def test_state_logs(text):
    models = str(ROOT / "tests" / "corpus" / "bars-scala")
    with written("fuzzed.log", text) as path:
        sane(*command(["check-trace", models, path, "--format", "state-log", "--timeout", "5"]))
        sane(*command(["parse", "--state-log", path]))


REPL_WORDS = st.sampled_from(
    [
        "show", "enabled", "step", "run", "back", "forward", "goto", "history", "why", "diff", "query", "check",
        "save", "load", "help", "quit", "1", "0", "-1", "99999999999999999999", "--max-states", "--timeout",
        "nan", "inf", "--seed", "--schedule", "fcfs", "HOST", "CHILDREN(PARENT(HOST))", "progress", "'", '"', "#",
    ]
)  # fmt: skip


@FUZZ
@given(st.lists(st.lists(REPL_WORDS | st.text(max_size=6), min_size=1, max_size=4).map(" ".join), max_size=8))
@example(["check --max-states 0", "run 5", "back 99", "goto -1"])
def test_repl_scripts(script):
    with written("script", "\n".join(script) + "\n") as path:
        sane(*command(["repl", str(SPEC), "--script", path, "--timeout", "5"]))


OPTIONS = st.sampled_from(
    [
        "--max-states", "--max-depth", "--timeout", "--max-memory", "--seed", "--max-steps", "--schedule",
        "--check", "--theorem", "--without", "--reading", "--json", "--dfs", "--ascii", "--partial",
        "--max-inserted", "--host", "--rule", "--apply", "--format", "--actor",
    ]
)  # fmt: skip
VALUES = st.sampled_from(["0", "-1", "1", "nan", "inf", "1e309", "99999999999999999999", "x", "", "fcfs=strict", "3.2"])


@FUZZ
@given(
    st.sampled_from(
        ["explore", "run", "show", "areas", "react", "query", "check-trace", "render", "readings", "parse"]
    ),
    st.lists(OPTIONS | VALUES, max_size=6),
)
@example("explore", ["--timeout", "nan"])
@example("run", ["--max-steps", "-1"])
def test_command_lines(name, words):
    with tempfile.TemporaryDirectory() as scratch:
        files = {
            "react": [str(PAPER / "fig2_3_city.bgm")],
            "query": [str(PAPER / "fig2_3_city.bgm"), "HOST"],
            "parse": [str(PAPER / "fig2_3_city.bgm")],
            "check-trace": [str(SPEC), f"{scratch}/none.jsonl"],
            "readings": [],
            "render": [str(SPEC), "-o", f"{scratch}/out.svg"],
        }.get(name, [str(PAPER / "ex3_10_grabber.bas")])
        sane(*command([name, *files, *words]))


@pytest.mark.parametrize(
    "argv",
    [
        ["show", f"{PAPER}/{'x' * 5000}.bas"],  # ENAMETOOLONG
        ["show", f"{PAPER}/ex3_10\x00.bas"],  # a NUL in the name
        ["parse", "/dev/zero"],  # no end: the input cap
        ["check-trace", f"{ROOT}/tests/corpus/bars-scala", "/dev/null", "--format", "state-log"],  # an empty log
    ],
)
def test_the_causes_found_before_are_errors(argv):
    status, err = command(argv)
    assert status == 2 and len(err.splitlines()) == 1 and "internal error" not in err, err
