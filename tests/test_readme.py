"""The README's tour, run (issue 18): every ``$ …`` line of its examples is run from a
fresh directory holding the repository's examples, and what it prints is compared with
what the README shows under it — timings masked, ``…`` standing for whatever the README
leaves out (a whole line alone, part of a line within one) — so that the README and the
tool cannot drift apart."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

# each example runs where the ones before it ran, after them (one reads what another wrote):
# under `pytest -n`, in one process (pyproject.toml: --dist loadgroup)
pytestmark = pytest.mark.xdist_group("readme")
README = ROOT / "README.md"
TIMINGS = [
    (re.compile(r"\d[\d,]*(\.\d+)? s\b"), "T s"),
    (re.compile(r"\([\d,]+ states/s\)"), "(R states/s)"),
]


def examples() -> list[tuple[int, list[str], list[str]]]:
    """(line, commands, output shown) of every example: a command, with the ones right
    after it that show no output of their own, and the lines under the last."""
    found: list[tuple[int, list[str], list[str]]] = []
    lines = README.read_text(encoding="utf-8").split("\n")
    block = False
    for number, line in enumerate(lines, 1):
        indented = line.startswith("    ")
        if indented and line[4:].startswith("$ "):
            command = line[6:]
            if found and found[-1][2] == [] and block:  # commands in a row: one example
                found[-1][1].append(command)
            else:
                found.append((number, [command], []))
            block = True
        elif block and (indented or not line.strip()):
            found[-1][2].append(line[4:])
        else:
            block = False
    return [(n, commands, _trimmed(shown)) for n, commands, shown in found]


def _trimmed(shown: list[str]) -> list[str]:
    while shown and not shown[-1].strip():
        shown.pop()
    return shown


def masked(line: str) -> str:
    for pattern, words in TIMINGS:
        line = pattern.sub(words, line)
    return line.rstrip()


def matches(shown: list[str], printed: list[str]) -> bool:
    """Whether the printed lines are the shown ones, ``…`` alone standing for any lines
    and within a line for any text."""
    patterns = [
        None if line.strip() == "…" else re.compile(".*".join(re.escape(p) for p in masked(line).split("…")) + r"\Z")
        for line in shown
    ]

    def at(i: int, j: int) -> bool:
        if i == len(patterns):
            return j == len(printed)
        if patterns[i] is None:
            return any(at(i + 1, k) for k in range(j, len(printed) + 1))
        return j < len(printed) and bool(patterns[i].match(printed[j])) and at(i + 1, j + 1)

    printed = [masked(line) for line in printed]
    return at(0, 0)


EXAMPLES = examples()


def test_the_readme_has_its_tour():
    assert len(EXAMPLES) >= 25


@pytest.fixture(scope="module")
def here(tmp_path_factory):
    """A fresh directory with the repository's examples in it (linked), and a docs/ of its
    own for what the tour writes."""
    where = tmp_path_factory.mktemp("tour")
    for name in ("paper_examples", "tests", "benchmarks", "specs"):
        (where / name).symlink_to(ROOT / name)
    (where / "docs").mkdir()
    return where


@pytest.mark.parametrize("line, commands, shown", EXAMPLES, ids=[f"README:{n}" for n, _, _ in EXAMPLES])
def test_the_readme_shows_what_the_command_prints(here, line, commands, shown):
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}", "COLUMNS": "200"}
    printed = ""
    for command in commands:
        done = subprocess.run(  # what a terminal shows: both streams, in the order written
            ["bash", "-c", command], cwd=here, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
            timeout=300,
        )  # fmt: skip
        printed = done.stdout
    if not shown:  # the README shows the command alone (its output is a file, or a picture)
        assert done.returncode in (0, 1), f"README line {line}: {commands[-1]}\n--- printed:\n{printed}"
        return
    assert matches(shown, printed.rstrip("\n").split("\n") if printed else []), (
        f"README line {line}: {commands[-1]}\n--- printed:\n{printed}"
    )
