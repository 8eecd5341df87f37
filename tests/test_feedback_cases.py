"""Def 3.12 (feedback bigActors) on the cases mutation testing found no test for: a send
to ``self``, an observation that is not a bigraph (HOSTED_AT's list of bigActors), the
``feedback = whole`` reading's account of which nodes a control needs, what the monitor
keeps of a bigActor between two of its steps (only what it reads), and ``ground`` on inner names."""

from __future__ import annotations

from pathlib import Path

import pytest

from checker.engine.checking import explore_system
from checker.engine.monitors import ground
from conftest import PAPER, read_as
from semantics.bigraphs.bigraph import Bigraph, Region
from semantics.bigraphs.signature import Control, Signature
from specs.language import load_spec, read_spec

SPECS = Path(__file__).resolve().parent / "specs"


def system(name: str, **readings: str):
    path = SPECS / name if (SPECS / name).exists() else PAPER / name
    return read_as(load_spec(str(path)), **readings)


def not_feedback(actor: str, command: str, reason: str) -> str:
    return f"{actor} is not feedback: (3) {command} is not executable on its last observation — {reason} (Def 3.12)"


WHOLE = {"feedback": "whole"}

VERDICTS = [
    pytest.param(
        "self_send.bas",
        {},
        "holds",
        "",
        id="send-to-self-is-a-send-to-the-bigactor-itself",
    ),
    pytest.param(
        "fig4_26_broadcast.bas",
        {},
        "violated",
        not_feedback("caller", "send(b, msg)", "its host robot0 is not a node of the bigraph"),
        id="hosted-at-observation-shows-no-node",
    ),
    pytest.param(
        "linked_token.bas",
        WHOLE,
        "holds",
        "",
        id="whole-the-host-need-not-be-observed",
    ),
    pytest.param(
        "grab_two.bas",
        WHOLE,
        "violated",
        not_feedback("grabber", "control(GRAB2(t0, t1))", "it needs t0, t1, which the observation does not show"),
        id="whole-two-unseen-nodes",
    ),
    pytest.param(
        "pair_rooms.bas",
        WHOLE,
        "violated",
        not_feedback("grabber", "control(PAIR)", "it needs u2, which the observation does not show"),
        id="whole-the-smallest-occurrence-is-named",
    ),
]


@pytest.mark.parametrize(("name", "readings", "verdict", "reason"), VERDICTS)
def test_feedback_verdict(name, readings, verdict, reason):
    """Def 3.12 (3): each control, migrate or send request is executable on the last
    observation.  ``self`` is the requester's own name (hosted at the node it saw).
    After ⟨obs⟩ of HOSTED_AT the observation is a list of bigActors, not a bigraph: the
    request is tried on the empty observation, where the caller's host is not.  Under
    ``feedback = whole`` a control may use the host and the nodes observed, nothing else:
    linked_token's grabber sees t0 by its link and not its own bag, which is enough;
    refused, the report names the unseen nodes of the occurrence that needs fewest."""
    _, (found,) = explore_system(system(name, **readings), ["feedback"])
    assert (found.verdict, found.reason) == (verdict, reason)


SENDER = """
bigactor b hosted_at bag0 {
  observe(HOST);
  ready(q);
  send(a, 1);
  observe(HOST);
  ready(q);
  send(a, 2);
}
"""
"""b of recheck.bas and two_views.bas: it sends a 1, then a 2, each after an observation
(which a reads first decides a's path)."""


KEPT_TOGETHER = [
    pytest.param("recheck.bas", {}, SENDER, id="whether-it-requested-before-its-last-obs"),
    pytest.param("two_views.bas", {}, SENDER, id="the-observation-after-a-request"),
    pytest.param("anon_ids.bas", WHOLE, "", id="the-nodes-seen-by-id-after-a-request"),
]


@pytest.mark.parametrize(("name", "readings", "more"), KEPT_TOGETHER)
def test_the_monitor_keeps_only_what_it_reads(name, readings, more):
    """Def 3.12's monitor keeps, for each bigActor, its last observation until it
    requests (B_obs, its nodes, the bigraph it was seen in: what (3) reads), then only
    that it has requested (what (2) reads).  Each spec reaches its one terminal
    configuration by two paths that differ in what the monitor no longer reads there
    (after an ⟨obs⟩, whether a had requested before; after a request, the observation
    before it): one terminal state, not two (without the reductions, which would merge
    the paths themselves)."""
    spec = read_as(read_spec((SPECS / name).read_text() + more, name, base=SPECS), **readings)
    space, (found,) = explore_system(spec, ["feedback"], reduce=())
    assert found.verdict == "holds"
    assert len(space.terminal) == 1


def test_ground_makes_the_inner_names_idle():
    """B_obs with its sites filled by nothing: an inner name y (here mapped to the outer
    name x) is made idle, the outer face kept — the agent is v:A[x], ⟨0, ∅⟩ → ⟨1, {x}⟩."""
    signature = Signature([Control("A", 1)])
    observation = Bigraph(
        signature,
        controls={"v": "A"},
        parent={"v": Region(0)},
        ports={"v": ["x"]},
        site_parents=["v"],
        outer=["x"],
        inner={"y": "x"},
    )
    agent = ground(observation)
    assert str(agent) == "v:A[x]"
    assert (str(agent.inner_face), str(agent.outer_face)) == ("⟨0, ∅⟩", "⟨1, {x}⟩")
