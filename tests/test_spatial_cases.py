"""Theorem 5.4's conclusion (every pending, logically executable control request can be
actuated) on the cases mutation testing found no test for: which pending requests it
speaks of when η also holds an observation request, a control whose rule cannot be
used, or a redex with a literal link name, and which refusal it reports."""

from __future__ import annotations

from pathlib import Path

import pytest

from checker.engine.theorems import check_theorem
from specs.language import load_spec, read_spec

SPECS = Path(__file__).resolve().parent / "specs"
WORLD = (SPECS / "erase_area.bas").read_text().split("bigactor")[0]
"""erase_area.bas's world: Example 5.4's, with an environment that may erase the search
area (and add a spill)."""


def uav(*program: str, nodes: str = "") -> str:
    """A spec in that world whose UAV runs ``program``."""
    return WORLD + nodes + "bigactor uav hosted_at uav0 { " + " ".join(program) + " }\n"


ERASED = "(uav, control(MOVE_HOST_TO(searchArea0))) cannot be actuated: searchArea0 is not in the model"

CASES = [
    pytest.param(
        uav("observe(CHILDREN(PARENT(HOST)));", "control(MOVE_HOST_TO(searchArea0));", "ready(obs);"),
        "violated",
        ERASED,
        [
            "⟨req_obs : uav, observe(CHILDREN(PARENT(HOST)))⟩",
            "⟨env : erase⟩",
            "⟨req_ctr : uav, control(MOVE_HOST_TO(searchArea0))⟩",
        ],
        id="a-control-request-behind-an-observation-request",
    ),
    pytest.param(
        uav("control(MOVE_HOST_TO(ghost));", "control(MOVE_HOST_TO(searchArea0));", nodes="nodes ghost;\n"),
        "violated",
        ERASED,
        [
            "⟨req_ctr : uav, control(MOVE_HOST_TO(ghost))⟩",
            "⟨env : erase⟩",
            "⟨req_ctr : uav, control(MOVE_HOST_TO(searchArea0))⟩",
        ],
        id="a-control-request-behind-one-whose-rule-cannot-be-used",
    ),
    pytest.param(SPECS / "literal_link.bas", "holds", "", None, id="a-literal-link-that-does-not-match"),
]


@pytest.mark.parametrize(("spec", "verdict", "reason", "labels"), CASES)
def test_theorem_5_4_speaks_of_every_pending_logically_executable_control(spec, verdict, reason, labels):
    """Thm 5.4 (with Defs 5.14, 5.15 as hypotheses): the conclusion reads every pending
    control request in η, past an observation request and past a control request whose
    rule has no redex here (MOVE_HOST_TO(ghost), ghost not a node); once the
    environment has erased the search area, the request to go there is logically
    executable and cannot be actuated, and the report gives that request's refusal,
    not the other's.  A redex's outer name a0 in use in the model is matched literally,
    as ⟨actuate⟩ matches it: vessel0 is on a1, so the redex has no occurrence, there is
    no R to check, and the theorem holds."""
    system = load_spec(str(spec)) if isinstance(spec, Path) else read_spec(spec, "uav.bas", base=SPECS)
    report = check_theorem("5.4", system)
    assert (report.verdict, report.conclusion.reason) == (verdict, reason)
    counterexample = report.conclusion.counterexample
    assert (None if counterexample is None else [str(label) for label in counterexample.labels]) == labels
