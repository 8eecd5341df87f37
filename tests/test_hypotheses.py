"""Every hypothesis of Theorems 3.1–3.4 is shown necessary: for each, a system on which
the theorem holds (or says nothing, the hypothesis failing at c0) and on which, with
that hypothesis left out (``without``, ``--without``), an execution breaks the
conclusion.  A hypothesis whose monitor accepted everything, or whose check at c0 said
yes to everything, would leave the verdict unchanged and fail here.

The systems are read with the strict readings of FCFS and atomic read-write and with
feedback on the whole bigraph (the readings under which the thesis's proofs go through,
paper_examples/test_theorems.py): under the literal ones the theorems already fail on
some of them, and a hypothesis cannot be shown needed by a theorem that fails with it."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from checker.engine.budget import Stop
from checker.engine.explore import explore
from checker.engine.monitors import Feedback, Partitioning, SingleActor
from checker.engine.spatial_properties import PartitioningControl, UnobtrusiveEnvironment
from checker.engine.theorems import HYPOTHESES, REPAIRED, check_theorem
from conftest import PAPER, paper_system, read_as
from semantics.bigactors.configuration import Configuration, ControlRequest, Request
from semantics.bigactors.executions import BigActorSystem, successors
from semantics.bigactors.system import System
from semantics.logical_space.physical import EnvironmentEvent
from semantics.transitions import RuleName
from specs.language import load_spec, read_spec

SPECS = Path(__file__).resolve().parent / "specs"
PROOF_READINGS = dict(fcfs="strict", atomic_rw="strict", feedback="whole")


def spec(name: str) -> System:
    path = SPECS / name if (SPECS / name).exists() else PAPER / "errata" / name
    return read_as(load_spec(str(path)), **PROOF_READINGS)


def pending_grab(system: System, token: str) -> Configuration:
    """c0 with a request of GRAB(token) pending (no spec can say so: a spec's c0 has η = ∅)."""
    c0 = system.initial()
    (actor, _), *_ = c0.actors
    grab = Request(actor, ControlRequest("GRAB", (token,)), f"control(GRAB({token}))")
    return Configuration.make(c0.alpha, dict(c0.hosts), (), (grab,), c0.bigraph)


NEEDED = [
    # (theorem, hypothesis, system, verdict with every hypothesis)
    ("3.1", "disjoint-areas", "race_once.bas", "vacuous"),
    ("3.2", "single-actor", "race_once.bas", "vacuous"),
    ("3.2", "feedback", "blind_second.bas", "holds"),
    ("3.2", "fcfs", "thm3_2_overtaken.bas", "holds"),
    ("3.3", "atomic-rw", "race_once.bas", "holds"),
    ("3.3", "feedback", "blind_second.bas", "holds"),
    ("3.3", "fcfs", "thm3_2_overtaken.bas", "holds"),
    ("3.4", "partitioning", "race_once.bas", "vacuous"),
    ("3.4", "feedback", "blind_second.bas", "holds"),
    ("3.4", "fcfs", "thm3_2_overtaken.bas", "holds"),
    # the repaired statements (docs/ERRATA.md): the hypotheses they add are needed too
    ("3.1r", "disjoint-reached-areas", "thm3_1_given_back.bas", "vacuous"),
    ("3.2r", "single-actor", "race_once.bas", "vacuous"),
    ("3.2r", "feedback", "blind_second.bas", "holds"),
    ("3.2r", "strict-fcfs", "thm3_2_overtaken.bas", "holds"),
    ("3.2r", "total-host", "thm3_2_host_step.bas", "holds"),
    ("3.3r", "strict-atomic-rw", "thm3_3_open_window.bas", "holds"),
    ("3.3r", "feedback", "blind_second.bas", "holds"),
    ("3.3r", "strict-fcfs", "thm3_2_overtaken.bas", "holds"),
    ("3.3r", "total-host", "thm3_2_host_step.bas", "holds"),
    ("3.4r", "partitioning", "race_once.bas", "vacuous"),
    ("3.4r", "feedback", "blind_second.bas", "holds"),
    ("3.4r", "strict-fcfs", "thm3_2_overtaken.bas", "holds"),
    ("3.4r", "total-host", "thm3_2_host_step.bas", "holds"),
]


@pytest.mark.parametrize(("theorem", "hypothesis", "name", "verdict"), NEEDED)
def test_leaving_a_hypothesis_out_breaks_the_theorem(theorem, hypothesis, name, verdict):
    system = spec(name)
    assert check_theorem(theorem, system).verdict == verdict
    weaker = check_theorem(theorem, system, without=frozenset({hypothesis}))
    assert weaker.dropped == (hypothesis,)
    assert weaker.verdict == "violated"


def one_bag(program: str, name: str = "waiter", tokens: str = "") -> System:
    """A bigActor at bag0 in a room (with ``tokens``), running ``program``."""
    return read_as(
        read_spec(
            f'system {name}; model "../../paper_examples/fig3_20_tokens.bgm"; '
            f"bigraph {{ room:Room.(bag0:Bag{tokens}) }} locality HOST, CHILDREN(PARENT(HOST)); "
            f"bigactor {name} hosted_at bag0 {{ {program} }}",
            f"{name}.bas",
            base=SPECS,
        ),
        **PROOF_READINGS,
    )


LOOK = "observe(CHILDREN(PARENT(HOST))); ready(obs);"


@pytest.mark.parametrize(
    ("clause", "program", "verdict"),
    [
        ("(1) no ⟨obs⟩ of it before its first request", "control(GRAB(t1)); ready(done);", "vacuous"),
        (
            "(2) no ⟨obs⟩ of it since its previous request",
            f"{LOOK} control(GRAB(t0)); control(GRAB(t1)); ready(done);",
            "holds",
        ),
        ("(3) control(GRAB(t1)) is not executable", f"{LOOK} control(GRAB(t1)); ready(done);", "holds"),
    ],
)
def test_each_clause_of_feedback_is_needed(clause, program, verdict):
    """Def 3.12: each clause alone keeps a request that waits for ever out of Theorem 3.2's
    executions (t1 is nowhere)."""
    system = one_bag(program, "grabber", " | t0:Token")
    report = check_theorem("3.2", system)
    assert report.verdict == verdict and report.space.pruned["feedback"] > 0
    assert check_theorem("3.2", system, without=frozenset({"feedback"})).verdict == "violated"
    space = explore(BigActorSystem(system), check=[Feedback.under(system.readings)])
    assert clause in space.violations["feedback"].reason


@pytest.mark.parametrize("theorem", ["3.2", "3.3", "3.4", "3.2r", "3.3r", "3.4r"])
def test_the_hypotheses_on_c0_are_needed(theorem):
    """η = μ = ∅: from a c0 with GRAB(t1) pending (t1 nowhere) and a step left, the
    waiter takes the step and is stuck.  c0 safe: with no step left, c0 itself is stuck."""
    steps = one_bag("n = 1; ready(x);")
    start = pending_grab(steps, "t1")
    assert check_theorem(theorem, steps, start=start).verdict == "vacuous"
    weaker = check_theorem(theorem, steps, start=start, without=frozenset({"empty-start"}))
    assert weaker.verdict == "violated" and [str(t.label) for t in weaker.conclusion.counterexample] == [
        "⟨fun : waiter⟩"
    ]
    stuck = one_bag("ready(x);")
    start = pending_grab(stuck, "t1")
    only_empty = frozenset({"empty-start"})
    assert check_theorem(theorem, stuck, start=start, without=only_empty).verdict == "vacuous"
    both = check_theorem(theorem, stuck, start=start, without=only_empty | {"safe-start"})
    assert both.verdict == "violated" and not both.conclusion.counterexample.steps


def test_every_hypothesis_of_theorems_3_1_to_3_4_and_their_repairs_is_shown_needed():
    progress = ("3.2", "3.3", "3.4", *(r for r in REPAIRED if REPAIRED[r] != "3.1"))
    shown = {(th, h) for th, h, _, _ in NEEDED} | {(th, h) for th in progress for h in ("empty-start", "safe-start")}
    assert shown == {(th, h) for th in ("3.1", "3.1r", *progress) for h in HYPOTHESES[th]}


def test_a_hypothesis_the_theorem_does_not_have_is_refused():
    with pytest.raises(ValueError, match=r"Theorem 3.3 has no hypothesis partitioning \(its hypotheses: fcfs, "):
        check_theorem("3.3", spec("race_once.bas"), without=frozenset({"partitioning"}))


PARTITIONED = """
system linked;
model {
  %active Room : 0; %active Bot : 1; %active Box : 0; %name w; %name v;
  %rule PACK HOST.$0 | Box -> HOST.($0 | Box);
  r0:Room.(b0:Bot[w] | Box) | r1:Room.(b1:Bot[LINK] | Box);
}
locality HOST, CHILDREN(PARENT(HOST));
bigactor a hosted_at b0 { control(PACK); }
bigactor b hosted_at b1 { control(PACK); }
"""


def test_partitioning_is_about_links_as_well_as_nodes():
    """Def 3.14: disjoint areas *and* disjoint links.  The two bots' areas share no node;
    on one link they are not partitioned, on two they are."""
    shared = read_spec(PARTITIONED.replace("LINK", "w"), "shared.bas")
    apart = read_spec(PARTITIONED.replace("LINK", "v"), "apart.bas")
    assert Partitioning().violations_at_start(shared, shared.initial()) == [
        "the areas of influence of a and b share the links w"
    ]
    assert Partitioning().violations_at_start(apart, apart.initial()) == []


def test_theorem_5_4_needs_an_unobtrusive_environment():
    """From where the UAV has asked to go to the search area (a request pending at the
    start, so the theorem speaks), an environment that erases the area is obtrusive
    (Def 5.14): with the hypothesis those executions are cut and the theorem holds;
    without it, the request can never be actuated."""
    system = paper_system("ex5_4_oil_spill.bas")
    erase = EnvironmentEvent("erase", "remove", target="searchArea0")
    obtrusive = replace(system, environment=system.environment + (erase,))
    asked = next(t.target for t in successors(obtrusive, obtrusive.initial()) if t.rule is RuleName.REQ_CTR)
    assert check_theorem("5.4", obtrusive, start=asked).verdict == "holds"
    weaker = check_theorem("5.4", obtrusive, start=asked, without=frozenset({"unobtrusive"}))
    assert weaker.verdict == "violated"
    assert weaker.conclusion.reason.endswith("cannot be actuated: searchArea0 is not in the model")


def test_partitioning_control_is_broken_by_two_agents_sent_to_one_area():
    """Def 5.15: the names the actuated R and R′ use, per agent, never meet another's.
    Both UAVs move into searchArea0: the second actuation is the one that breaks it; under
    Thm 5.4 those executions are cut (the theorem then holds on what is left)."""
    system = load_spec(str(SPECS / "two_uavs.bas"))
    space = explore(BigActorSystem(system), check=[PartitioningControl()])
    reason = space.violations["partitioning control"].reason
    assert reason.endswith("both control 3G, searchArea0 (Def 5.15)") and reason.startswith("⟨actuate : CTR(")
    alone = read_spec((SPECS / "two_uavs.bas").read_text().rsplit("bigactor second", 1)[0], "one.bas", base=SPECS)
    assert "partitioning control" not in explore(BigActorSystem(alone), check=[PartitioningControl()]).violations
    report = check_theorem("5.4", system)
    assert report.verdict == "holds" and report.space.pruned["partitioning control"] == 2


def test_an_obtrusive_step_is_named():
    system = paper_system("ex5_4_oil_spill.bas")
    erase = EnvironmentEvent("erase", "remove", target="searchArea0")
    obtrusive = replace(system, environment=system.environment + (erase,))
    space = explore(BigActorSystem(obtrusive), check=[UnobtrusiveEnvironment()])
    assert space.violations["unobtrusive environment"].reason == (
        "⟨env : erase⟩ is obtrusive for (uav, control(MOVE_HOST_TO(searchArea0))): P_R ⊈P P′ (Def 5.14)"
    )
    assert "unobtrusive environment" not in explore(BigActorSystem(system), check=[UnobtrusiveEnvironment()]).violations


@pytest.mark.parametrize("reading", ["for-all", "at-most-one"])
def test_a_second_bigactor_leaves_theorem_3_2(reading):
    """α_i = {a}: a ⟨new⟩ makes two bigActors, under either reading; a's ⟨nil⟩ leaves
    the hypothesis only as written."""
    system = read_as(one_bag("new { n = 1; } ready(x);", "parent"), single_actor=reading)
    monitor = SingleActor.under(system.readings)
    c0 = system.initial()
    (new,) = [t for t in successors(system, c0) if t.rule is RuleName.NEW]
    step = monitor.step(system, monitor.start(system, c0), c0, new)
    assert not step.ok and step.reason == "after ⟨new : parent, parent.1⟩ there are 2 bigActors"
    ending = one_bag("", "alone")
    (nil,) = [t for t in successors(ending, ending.initial()) if t.rule is RuleName.NIL]
    alone = SingleActor.under(read_as(ending, single_actor=reading).readings)
    ends = alone.step(ending, alone.start(ending, ending.initial()), ending.initial(), nil)
    # as written (for all i, α_i = {a}) an execution in which a ends leaves the hypothesis
    assert (ends.ok, ends.reason) == (
        (False, "⟨nil : alone⟩ leaves α = {}, not {alone} (Thm 3.2)") if reading == "for-all" else (True, None)
    )


def test_theorem_5_4_is_about_logical_space_specs():
    with pytest.raises(ValueError, match=r"^Theorem 5.4 is about logical-space specs \(semantics logical-space;\)$"):
        check_theorem("5.4", spec("race_once.bas"))


def test_an_unknown_theorem_is_refused_with_the_known_ones():
    with pytest.raises(
        ValueError, match=r"^unknown theorem 9.9 \(known: 3.1, 3.2, 3.3, 3.4, 5.3, 5.4, 3.1r, 3.2r, 3.3r, 3.4r\)$"
    ):
        check_theorem("9.9", spec("race_once.bas"))


@pytest.mark.parametrize(
    ("stop", "words"),
    [
        (Stop("max-states", 40), "the bound of 40 states"),
        (Stop("max-depth", 3), "the depth bound 3"),
        (Stop("timeout", 0.5), "the time bound of 0.5 s"),
        (Stop("max-memory", 300), "the memory bound of 300 MB"),
        (Stop("interrupted"), "an interruption"),
        (Stop("violated"), "every checked property was already violated"),
    ],
)
def test_a_stop_says_which_bound(stop, words):
    assert str(stop) == words


def test_theorems_5_1_and_5_2_hold_by_their_hypotheses():
    """tests/specs/deploy_drifted.bas: the AUV is aboard in L, adrift in P.  For the
    pending DEPLOY(auv0), R ⊆L L holds and both conclusions fail — P_R ⊈P P (5.1's) and
    S not locally consistent with respect to R (5.2's) — so each theorem holds only by its
    other hypothesis: S consistent (5.1), P_R ⊆P P (5.2)."""
    from checker.engine.spatial_properties import _instances, theorem_5_1, theorem_5_2
    from semantics.logical_space.spatial import logical_relations, physical_relations

    system = spec("deploy_drifted.bas")
    (step,) = successors(system, system.initial())
    c = step.target
    ((_, R),) = _instances(system, c)
    S = c.structure
    assert R <= logical_relations(c.bigraph)
    assert not S.canonical(R) <= physical_relations(c.physical)  # 5.1's conclusion fails …
    assert not S.is_consistent()  # … where its hypothesis fails
    assert not S.is_locally_consistent(R)  # 5.2's conclusion fails …
    assert any(n in S.interpretation for n in R.domain)  # … with β interpreting R's names …
    assert theorem_5_1(system)(c) is None and theorem_5_2(system)(c) is None  # … so both hold
