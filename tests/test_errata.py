"""docs/ERRATA.md cannot drift from the code (issue 16): every command it lists is run,
and gives the verdict (or prints the words) the page says it does."""

from __future__ import annotations

import io
import re
import shlex
from pathlib import Path

import pytest

from checker.cli.main import main

ROOT = Path(__file__).resolve().parent.parent
ERRATA = (ROOT / "docs" / "ERRATA.md").read_text(encoding="utf-8")
CLAIM = re.compile(r"^- `bigactor ([^`]+)` → (?:\*\*(\w+)\*\*|\"([^\"]+)\")$", re.MULTILINE)
CLAIMS = [(m.group(1), m.group(2), m.group(3)) for m in CLAIM.finditer(ERRATA)]
VERDICT_LINE = {"holds": "holds: ", "violated": "VIOLATED: ", "vacuous": "WARNING: vacuous", "unknown": "unknown: "}


def run(argv: str, monkeypatch) -> str:
    monkeypatch.chdir(ROOT)
    out, err = io.StringIO(), io.StringIO()
    main(shlex.split(argv), stdout=out, stderr=err)
    return out.getvalue() + err.getvalue()


def test_the_page_has_its_entries_and_their_commands():
    entries = re.findall(r"^## (E\d+) ", ERRATA, re.MULTILINE)
    assert entries == [f"E{k}" for k in range(1, 16)]
    for section in re.split(r"^## ", ERRATA, flags=re.MULTILINE)[2:]:  # after the summary
        assert "**Reproduce.**" in section and CLAIM.search(section), section.splitlines()[0]
    # every errata spec is on the page, and every spec the page names exists
    named = set(re.findall(r"paper_examples/errata/((?:printed/)?\w+)\.bas", ERRATA))
    errata = ROOT / "paper_examples" / "errata"
    assert named == {str(p.relative_to(errata).with_suffix("")) for p in errata.rglob("*.bas")}


@pytest.mark.parametrize(("argv", "verdict", "words"), CLAIMS, ids=[c[0] for c in CLAIMS])
def test_each_command_gives_what_the_page_says(argv, verdict, words, monkeypatch):
    printed = run(argv, monkeypatch)
    if verdict:
        (line,) = [s for s in printed.splitlines() if s.startswith(tuple(VERDICT_LINE.values()))]
        assert line.startswith(VERDICT_LINE[verdict]), line
    else:
        assert words in printed
