"""Every property ``explore --check`` offers can say both things: a system where it
holds over the whole space and one where it is violated, with the reason naming the
definition.  A property that accepted everything, or refused everything, fails here."""

from __future__ import annotations

from pathlib import Path

import pytest

from checker.engine.checking import explore_system
from checker.engine.explore import Bounds
from checker.engine.properties import BIGACTOR_PROPERTIES
from conftest import PAPER, read_as
from specs.language import load_spec

SPECS = Path(__file__).resolve().parent / "specs"


def system(name: str, **readings: str):
    path = next(p for p in (SPECS / name, PAPER / name, PAPER / "errata" / name) if p.exists())
    return read_as(load_spec(str(path)), **readings)


BOTH_WAYS = {
    # property: (a system where it holds, one where it is violated, words of the reason)
    "progress": (("thm3_2_ends.bas", {}), ("ex3_10_grabber.bas", {}), "(Def 3.10)"),
    "terminates": (("thm3_2_ends.bas", {}), ("thm3_4_grabbers.bas", {}), "it reaches a cycle"),
    "feedback": (("thm3_2_ends.bas", {"feedback": "whole"}), ("blind_second.bas", {}), "(Def 3.12)"),
    "partitioning": (("ex3_10_grabber.bas", {}), ("race_once.bas", {}), "(Def 3.14)"),
    "no-backchannel": (("ex3_10_grabber.bas", {}), ("thm3_1_created_in_view.bas", {}), "changes what watcher"),
    "fcfs": (("ex3_10_grabber.bas", {}), ("thm3_2_overtaken.bas", {}), "(Def 3.4)"),
    "fcfs-actor": (("race_once.bas", {}), ("ex3_11_grabbers.bas", {}), "before grabberBA0's older"),
    "atomic-rw": (("race_once.bas", {}), ("race_once.bas", {"atomic_rw": "strict"}), "(Def 3.13)"),
    "current-observations": (("def3_13_req.bas", {}), ("thm3_2_overtaken.bas", {}), "no longer current"),
}


LAWS = {
    # a property no system breaks unless the checker is wrong: shown violated by breaking
    # the checker (a mutation), in the test named, and holding here on a system it reads
    "query-frame": ("thm3_1_hosted_at.bas", "test_repaired_theorems.py::test_the_frame_is_what_3_1r_rests_on"),
}


def test_every_property_is_in_the_table():
    assert set(BOTH_WAYS) | set(LAWS) == set(BIGACTOR_PROPERTIES)
    assert not set(BOTH_WAYS) & set(LAWS)


@pytest.mark.parametrize("name", sorted(LAWS))
def test_a_law_holds_and_a_test_breaks_it(name):
    good, breaker = LAWS[name]
    _, (holds,) = explore_system(system(good), [name], bounds=Bounds(max_states=5000))
    assert holds.verdict == "holds", holds.reason
    module, test = breaker.split("::")
    assert f"def {test}(" in (Path(__file__).parent / module).read_text(encoding="utf-8")


@pytest.mark.parametrize("name", sorted(BOTH_WAYS))
def test_a_property_holds_on_one_system_and_is_violated_on_another(name):
    (good, good_readings), (bad, bad_readings), words = BOTH_WAYS[name]
    bounds = Bounds(max_states=5000)
    _, (holds,) = explore_system(system(good, **good_readings), [name], bounds=bounds)
    space, (violated,) = explore_system(system(bad, **bad_readings), [name], bounds=bounds)
    assert holds.verdict == "holds", holds.reason
    assert violated.verdict == "violated" and words in violated.reason, violated.reason
    assert violated.counterexample is not None


def _first(system, rule):
    """The first configuration on the leftmost execution where a ``rule`` step is
    enabled, and that step."""
    from semantics.bigactors.executions import successors

    c = system.initial()
    while not (steps := [t for t in successors(system, c) if t.rule is rule]):
        c = successors(system, c)[0].target
    (t,) = steps
    return c, t


def _without(physical, name):
    """The physical model with the location ``name`` taken out."""
    from semantics.logical_space.physical import PhysicalModel

    return PhysicalModel.make([l for l in physical.locations if l.name != name], physical.connections)


def test_the_lemma_checks_catch_a_step_that_forgets_the_physical_model():
    """Lemmas 5.2 and 5.3 are theorems: on the semantics here they never fail.  Each of
    the three checks must still be able to say so, on a step whose physical model lost
    the UAV: after a ⟨sense⟩ (Lemma 5.2: S′ locally consistent with respect to the
    observation), before an ⟨actuate⟩ (Lemma 5.3: S with respect to R), after one (S′
    with respect to R′; also an ⟨actuate⟩ whose P′ is the old P: the UAV moved in L, not
    in P)."""
    from dataclasses import replace

    from checker.engine.spatial_properties import Lemmas
    from semantics.transitions import RuleName

    spill = system("ex5_4_oil_spill.bas")
    c, sense = _first(spill, RuleName.SENSE)
    assert Lemmas().step(spill, None, c, sense).ok
    lost = replace(sense, target=sense.target.replace(physical=_without(sense.target.physical, "uav0")))
    step = Lemmas().step(spill, None, c, lost)
    assert not step.ok and step.reason == (
        "Lemma 5.2 fails: after ⟨sense : OBS(uav, CHILDREN(PARENT(HOST)))⟩, S′ is not locally consistent with "
        "respect to the observation uav0:Uav[3G,ais0].$0"
    )
    c, move = _first(spill, RuleName.ACTUATE)
    assert Lemmas().step(spill, None, c, move).ok
    step = Lemmas().step(spill, None, c.replace(physical=_without(c.physical, "uav0")), move)
    assert not step.ok and step.reason == (
        "Lemma 5.3 fails: before ⟨actuate : CTR(uav, MOVE_HOST_TO(searchArea0))⟩, S is not locally consistent "
        "with respect to R"
    )
    step = Lemmas().step(spill, None, c, replace(move, target=move.target.replace(physical=c.physical)))
    assert not step.ok and step.reason == (
        "Lemma 5.3 fails: after ⟨actuate : CTR(uav, MOVE_HOST_TO(searchArea0))⟩, S′ is not locally consistent "
        "with respect to R′"
    )


def test_fcfs_keeps_one_flag_per_pending_request_through_rcv_obs():
    """Def 3.4's monitor keeps, for each request of η in order, whether a younger one was
    served.  ⟨rcv_obs⟩ (Eq 5.6) takes a READY out of η without serving it: the flags
    must follow η there too, in every state of the executions that keep FCFS.  Two UAVs
    in two_uavs.bas's world: the first has two observations pending, their READYs taken
    by ⟨rcv_obs⟩."""
    from checker.engine.explore import explore
    from checker.engine.monitors import FCFS
    from semantics.bigactors.executions import BigActorSystem
    from specs.language import read_spec

    specs = Path(__file__).parent / "specs"
    world = (specs / "two_uavs.bas").read_text().split("bigactor")[0]
    spec = read_spec(
        world + "bigactor first hosted_at uav0 { observe(HOST); observe(PARENT(HOST)); ready(o); ready(p); "
        "control(MOVE_HOST_TO(searchArea0)); }\n"
        "bigactor second hosted_at uav1 { control(MOVE_HOST_TO(searchArea0)); observe(HOST); ready(o); }\n",
        "two_readies.bas",
        base=specs,
    )
    space = explore(BigActorSystem(spec), hypotheses=[FCFS()])
    assert space.complete and space.rules["rcv_obs"] > 0 and space.pruned["fcfs"] > 0
    assert all(len(flags) == len(c.requests) for c, (flags,) in space.keys)


def test_the_back_channel_condition_says_when_a_search_was_bounded(monkeypatch):
    """Thm 3.1's hypothesis, Â_a ∩ Ô_a′ = ∅ (Defs 3.6, 3.8), is decided on the bigraphs
    the rules reach, found up to a bound.  a's ADD makes a new bigraph every time, so a's
    search is cut at the bound (cut here at 50, not 10,000, to keep the test short); b's
    rules reach nothing new.  A line is bounded when either search it reads was:
    Â(a) for (a, b), Ô(a) for (b, a)."""
    from functools import partial

    import checker.engine.properties as properties
    from semantics.bigactors import areas

    monkeypatch.setattr(properties, "reachable_influence", partial(areas.reachable_influence, limit=50))
    monkeypatch.setattr(properties, "reachable_observation", partial(areas.reachable_observation, limit=50))
    assert properties.backchannel_condition(system("endless_add.bas")) == [
        "Â(a) ∩ Ô(b) = ∅: a cannot back-channel to b (search bounded)",
        "Â(b) ∩ Ô(a) = ∅: b cannot back-channel to a (search bounded)",
    ]
