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
    "thm3_1_vacuous": ["explore", "tests/specs/race_once.bas", "--theorem", "3.1", "--json"],
    "thm3_2_vacuous": ["explore", "paper_examples/thm3_3_grabbers.bas", "--theorem", "3.2"],
    "thm3_2_holds": ["explore", "paper_examples/thm3_2_ends.bas", "--theorem", "3.2"],
    "thm3_4_holds": [
        "explore", "paper_examples/thm3_4_grabbers.bas", "--theorem", "3.4", "--reading", "fcfs=strict",
        "--reading", "feedback=whole",
    ],
    "thm3_1_violated": ["explore", "paper_examples/errata/thm3_1_created_in_view.bas", "--theorem", "3.1", "--json"],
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
    "thm5_3_unknown_json": [
        "explore", "paper_examples/ex5_4_oil_spill.bas", "--theorem", "5.3", "--max-states", "3", "--json",
    ],
    "thm5_3_holds_text": ["explore", "paper_examples/ex5_4_oil_spill.bas", "--theorem", "5.3"],
    "thm5_3_two_missing": ["explore", "tests/specs/stay_twice.bas", "--theorem", "5.3", "--json"],
    "thm5_4_one_request": ["explore", "tests/specs/stay_ashore.bas", "--theorem", "5.4"],
    "thm5_4_without": [
        "explore", "tests/specs/two_uavs.bas", "--theorem", "5.4", "--without", "partitioning-control",
        "--without", "consistent-start", "--json",
    ],
    "thm5_3_holds_dfs": ["explore", "paper_examples/ex5_4_oil_spill.bas", "--theorem", "5.3", "--dfs"],
    "thm5_4_unknown_dfs": ["explore", "paper_examples/ex5_4_oil_spill.bas", "--theorem", "5.4", "--dfs", "--max-states", "6"],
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
    "terminates_stuck": ["explore", "paper_examples/ex3_10_grabber.bas", "--check", "terminates,progress"],
    "terminates_unknown": [
        "explore", "paper_examples/ex3_4_app_social.bas", "--check", "terminates,progress", "--max-states", "40",
    ],
    "terminates_no_terminal": [
        "explore", "paper_examples/fig5_10_feedback.bas", "--check", "terminates", "--max-states", "50",
    ],
    "terminates_holds": ["explore", "paper_examples/thm3_2_ends.bas", "--check", "terminates"],
    "terminates_bounded": ["explore", "tests/specs/two_rooms.bas", "--check", "terminates", "--dfs", "--max-states", "40"],
    "no_backchannel_two_rooms": ["explore", "tests/specs/two_rooms.bas", "--check", "no-backchannel,terminates", "--json"],
    "feedback_clause_2": ["explore", "tests/specs/blind_second.bas", "--check", "feedback", "--reading", "feedback=whole"],
    "feedback_unseen_whole": ["explore", "tests/specs/peek_host.bas", "--check", "feedback", "--reading", "feedback=whole"],
    "feedback_unseen_observed": ["explore", "tests/specs/peek_host.bas", "--check", "feedback"],
    "feedback_clause_3": ["explore", "paper_examples/thm3_2_feedback.bas", "--check", "feedback", "--max-states", "200"],
    "atomic_rw_literal": ["explore", "paper_examples/thm3_3_grabbers.bas", "--check", "atomic-rw", "--max-states", "3000"],
    "fcfs_actor": ["explore", "paper_examples/ex3_11_grabbers.bas", "--check", "fcfs-actor,atomic-rw", "--reading", "atomic-rw=strict"],
    "spatial": ["explore", "paper_examples/ex5_6_inconsistent.bas", "--check", "consistency,lemmas,thm5.1,thm5.2"],
    # trace checking
    "trace_accepted": ["check-trace", "tests/specs/every_rule.bas", "tests/specs/traces/every_rule.jsonl", "--json"],
    "trace_rejected": ["check-trace", "tests/specs/every_rule.bas", "tests/specs/traces/falsified.jsonl"],
    "trace_rejected_json": ["check-trace", "tests/specs/every_rule.bas", "tests/specs/traces/falsified.jsonl", "--json"],
    "trace_not_live": ["check-trace", "tests/specs/every_rule.bas", "tests/specs/traces/not_live.jsonl"],
    "trace_no_request": ["check-trace", "tests/specs/every_rule.bas", "tests/specs/traces/no_request.jsonl"],
    "trace_other_request": ["check-trace", "tests/specs/every_rule.bas", "tests/specs/traces/other_request.jsonl"],
    "trace_not_next": ["check-trace", "tests/specs/every_rule.bas", "tests/specs/traces/not_next.jsonl"],
    "trace_waits": ["check-trace", "paper_examples/ex3_10_grabber.bas", "tests/specs/traces/waits.jsonl"],
    "trace_candidates": ["check-trace", "tests/specs/race_once.bas", "tests/specs/traces/candidates.jsonl"],
    "trace_partial": ["check-trace", "tests/specs/every_rule.bas", "tests/specs/traces/partial.jsonl"],
    "trace_partial_json": ["check-trace", "tests/specs/every_rule.bas", "tests/specs/traces/partial_noted.jsonl", "--json"],
    "trace_refused": ["check-trace", "tests/specs/race_once.bas", "tests/specs/traces/refused.jsonl"],
    "trace_not_yours": ["check-trace", "tests/specs/race_once.bas", "tests/specs/traces/not_yours.jsonl"],
    "trace_two_candidates": ["check-trace", "tests/specs/race_once.bas", "tests/specs/traces/two_candidates.jsonl"],
    "trace_not_live_two": ["check-trace", "tests/specs/race_once.bas", "tests/specs/traces/not_live_two.jsonl"],
    "trace_other_actor": ["check-trace", "tests/specs/race_once.bas", "tests/specs/traces/other_actor.jsonl"],
    "trace_nobody_left": ["check-trace", "paper_examples/ex3_2_app_social.bas", "tests/specs/traces/nobody_left.jsonl"],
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
