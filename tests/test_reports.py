"""The reports, whole: what explore, its theorems and check-trace print (text and JSON)
for one system of each verdict — holds, violated, vacuous, unknown — compared line by
line with the files in tests/golden/ (timings blanked).  Every word of a verdict is a
word a user may cite; mutation testing found reports whose branches no test printed.

After a deliberate change, ``BIGACTOR_GOLDEN=write pytest tests/test_reports.py`` writes
the files anew; the diff is then the change to review."""

from __future__ import annotations

import io
import json
import os
import re
from pathlib import Path

import pytest

from checker.cli.main import main

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = ROOT / "tests" / "golden"
TRACES = ROOT / "tests" / "specs" / "traces"

REPORTS = {
    # theorems: each verdict
    "thm3_1_holds": ["explore", "paper_examples/ex3_9_backchannel.bas", "--theorem", "3.1"],
    "thm3_1_violated": ["explore", "paper_examples/errata/thm3_1_hosted_at.bas", "--theorem", "3.1", "--json"],
    "thm3_2_violated": ["explore", "paper_examples/errata/thm3_2_overtaken.bas", "--theorem", "3.2"],
    "thm3_3_without": [
        "explore", "tests/specs/race_once.bas", "--theorem", "3.3", "--without", "atomic-rw",
        "--reading", "fcfs=strict", "--reading", "atomic-rw=strict", "--reading", "feedback=whole", "--json",
    ],
    "thm3_3_violated": ["explore", "paper_examples/errata/thm3_2_overtaken.bas", "--theorem", "3.3"],
    "thm3_4_violated": ["explore", "paper_examples/errata/thm3_2_overtaken.bas", "--theorem", "3.4", "--json"],
    "thm3_3_literal_race": ["explore", "tests/specs/race_once.bas", "--theorem", "3.3", "--reading", "feedback=whole"],
    "thm3_4_vacuous": ["explore", "tests/specs/race_once.bas", "--theorem", "3.4", "--json"],
    "thm3_2_unknown": [
        "explore", "paper_examples/thm3_2_feedback.bas", "--theorem", "3.2", "--reading", "feedback=whole",
        "--max-states", "40",
    ],
    "thm5_3_holds": ["explore", "paper_examples/ex5_4_oil_spill.bas", "--theorem", "5.3", "--json"],
    "thm5_3_violated": ["explore", "tests/specs/stay_ashore.bas", "--theorem", "5.3", "--json"],
    "thm5_3_violated_text": ["explore", "tests/specs/stay_ashore.bas", "--theorem", "5.3"],
    "thm5_3_unknown": ["explore", "paper_examples/ex5_4_oil_spill.bas", "--theorem", "5.3", "--max-states", "3"],
    "thm5_3_vacuous": ["explore", "paper_examples/ex5_6_inconsistent.bas", "--theorem", "5.3"],
    "thm5_4_holds": ["explore", "paper_examples/ex5_4_oil_spill.bas", "--theorem", "5.4", "--json"],
    "thm5_4_violated": ["explore", "tests/specs/erase_area.bas", "--theorem", "5.4"],
    "thm5_4_vacuous": ["explore", "paper_examples/ex5_5_handover.bas", "--theorem", "5.4"],
    # properties
    "properties": [
        "explore", "tests/specs/race_once.bas", "--check",
        "progress,terminates,feedback,partitioning,no-backchannel,fcfs,fcfs-actor,atomic-rw", "--json",
    ],
    "terminates_cycle": ["explore", "paper_examples/thm3_4_grabbers.bas", "--check", "terminates", "--max-states", "400"],
    "spatial": ["explore", "paper_examples/ex5_6_inconsistent.bas", "--check", "consistency,lemmas,thm5.1,thm5.2"],
    # trace checking
    "trace_accepted": ["check-trace", "tests/specs/every_rule.bas", "tests/specs/traces/every_rule.jsonl", "--json"],
    "trace_rejected": ["check-trace", "tests/specs/every_rule.bas", "tests/specs/traces/falsified.jsonl"],
    "trace_rejected_json": ["check-trace", "tests/specs/every_rule.bas", "tests/specs/traces/falsified.jsonl", "--json"],
    "trace_partial": ["check-trace", "tests/specs/every_rule.bas", "tests/specs/traces/partial.jsonl"],
}  # fmt: skip

TIMING = [
    (re.compile(r"\d+\.\d+ s \([\d,]+ states/s\)"), "T s (R states/s)"),
    (re.compile(r'"(seconds|states_per_second)": [\d.e+-]+'), r'"\1": 0'),
]


def blank(text: str) -> str:
    for pattern, replacement in TIMING:
        text = pattern.sub(replacement, text)
    return text


@pytest.mark.parametrize("name", sorted(REPORTS))
def test_the_report_is_what_it_was(name, monkeypatch):
    monkeypatch.chdir(ROOT)
    out, err = io.StringIO(), io.StringIO()
    status = main(REPORTS[name], stdout=out, stderr=err)
    text = f"exit {status}\n{blank(out.getvalue())}"
    if "--json" in REPORTS[name]:
        json.loads(out.getvalue())  # whole JSON
    path = GOLDEN / f"{name}.txt"
    if os.environ.get("BIGACTOR_GOLDEN") == "write":
        path.parent.mkdir(exist_ok=True)
        path.write_text(text, encoding="utf-8")
    assert text == path.read_text(encoding="utf-8")
