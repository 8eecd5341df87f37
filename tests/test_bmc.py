"""``bigactor bmc`` (issue 17): z3 finds a violation within K steps iff ``explore
--max-depth K`` does — on every paper example and test spec inside bmc's fragment, and
on Hypothesis-generated systems — with a counterexample of the same length (both are
shortest); families of initial bigraphs; what is outside the fragment, said plainly.

Explore runs with ``--reduce eta`` here: the partial-order reduction keeps the length
of a path to a stuck state but not to a broken invariant (explore says so: "the
shortest among the executions the partial-order reduction explored"), and bmc's are
the shortest of all.
"""

from __future__ import annotations

import io
from collections.abc import Iterator
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from strategies import Drawn

from checker.bmc import ground as ground_module
from checker.bmc.ground import OutsideFragment, check_fragment
from checker.bmc.search import EncodingDisagrees, bmc
from checker.bmc.theorem import THEOREMS, bmc_theorem
from checker.cli.main import main
from checker.engine.checking import explore_system, property_names
from checker.engine.choices import BMC_THEOREMS
from checker.engine.explore import Bounds
from checker.engine.theorems import check_theorem
from semantics.bigactors.family import Family
from semantics.bigactors.system import System
from semantics.errors import SourceError
from specs.generated import Scope, Seeded, system
from specs.language import load_spec, read_spec

ROOT = Path(__file__).resolve().parent.parent
FAMILY = ROOT / "tests" / "specs" / "token_family.bas"


def run(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    status = main(list(argv), stdout=out, stderr=err)
    return status, out.getvalue(), err.getvalue()


def verdicts_of_explore(s: System, names: list[str], depth: int) -> dict[str, int | None]:
    """Each property → the length of explore's counterexample within the depth, or None."""
    _, found = explore_system(s, names, bounds=Bounds(None, depth, 60, None), reduce=("eta",))
    return {v.name: len(v.counterexample) if v.verdict == "violated" and v.counterexample else None for v in found}


def verdicts_of_bmc(s: System, names: list[str], depth: int) -> dict[str, int | None]:
    found = bmc(s, names, depth).findings
    return {f.name: len(f.counterexample) if f.counterexample is not None else None for f in found}


def agree(s: System, depths: range) -> Iterator[tuple[int, dict]]:
    """Asserts that bmc and explore agree at every depth; yields bmc's verdicts."""
    names = property_names(s, None)
    for k in depths:
        mine = verdicts_of_bmc(s, names, k)
        assert mine == verdicts_of_explore(s, names, k), (s.source, k)
        yield k, mine


def in_fragment() -> list[Path]:
    found = []
    for path in sorted([*ROOT.glob("paper_examples/**/*.bas"), *ROOT.glob("tests/specs/*.bas")]):
        if "printed" in path.parts or path.name in ("endless_add.bas", "token_family.bas"):
            continue  # the printed errata do not load; endless_add has no end; the family is below
        try:
            check_fragment(load_spec(str(path)))
        except OutsideFragment:
            continue
        found.append(path)
    return found


IN_FRAGMENT = in_fragment()


def test_most_specs_are_inside_the_fragment():
    names = {p.name for p in IN_FRAGMENT}
    assert len(IN_FRAGMENT) >= 35
    assert {"ex3_10_grabber.bas", "ex3_11_grabbers.bas", "ex3_9_backchannel.bas", "fig6_16_handover.bas"} <= names


@pytest.mark.parametrize("path", IN_FRAGMENT, ids=lambda p: p.name)
def test_bmc_finds_a_violation_iff_explore_does_on_every_spec(path):
    list(agree(load_spec(str(path)), range(1, 8)))


def test_the_cross_check_sees_violations_too():
    """Not only agreement on "none": the specs have violations within the depths."""
    grabber = dict(agree(load_spec(str(ROOT / "paper_examples" / "ex3_10_grabber.bas")), range(4, 6)))
    assert grabber == {4: {"progress": None}, 5: {"progress": 4}}  # stuck after 4 steps (Ex 3.10)
    prose = load_spec(str(ROOT / "paper_examples" / "errata" / "ex3_11_fig3_22.bas"))
    assert dict(agree(prose, range(5, 6)))[5]["not_the_prose_run"] == 5


GENERATED = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow], derandomize=False)


@GENERATED
@given(st.data())
def test_bmc_finds_a_violation_iff_explore_does_on_generated_systems(data):
    text = system(Drawn(data), Scope(actors=(1, 3), new=False))
    list(agree(read_spec(text, "generated"), range(1, 7)))


def test_generated_systems_have_violations_bmc_finds():
    violated = 0
    for seed in range(30):
        s = read_spec(system(Seeded(seed), Scope(actors=(1, 3), new=False)), f"seed {seed}")
        violated += any(v is not None for _, found in agree(s, range(8, 9)) for v in found.values())
    assert violated >= 3


# ---- what the cross-check rests on: the components each rule reads ----------------------


def test_the_cross_check_fails_when_a_rule_reads_what_the_encoding_leaves_out(monkeypatch):
    """⟨snd⟩ reads the receiver's host: without it among the instances' premises, z3
    finds a stuck configuration the rules do not reach, and bmc says so."""
    original = ground_module._reads_of_request
    monkeypatch.setattr(
        ground_module,
        "_reads_of_request",
        lambda closure, r: [k for k in original(closure, r) if k[0] == "B" or k[1] == r.actor],
    )
    with pytest.raises(EncodingDisagrees, match="is not stuck"):
        list(agree(load_spec(str(ROOT / "paper_examples" / "errata" / "thm3_3_letter_left.bas")), range(1, 8)))


def test_the_cross_check_fails_when_a_host_step_reads_what_the_encoding_leaves_out(monkeypatch):
    """⟨fun⟩ reads the variables its statement mentions: with none, a condition is
    judged on the wrong E."""
    monkeypatch.setattr(ground_module, "_free", lambda node: iter(()))
    failures = 0
    for seed in range(20):
        s = read_spec(system(Seeded(seed), Scope(actors=(1, 2), new=False)), f"seed {seed}")
        try:
            list(agree(s, range(1, 7)))
        except (AssertionError, EncodingDisagrees):
            failures += 1
    assert failures > 0


# ---- theorems ------------------------------------------------------------------------------


def theorem_lengths(s: System, theorem: str, depth: int) -> tuple[tuple[str, int | None], tuple[str, int | None]]:
    """(bmc's verdict, its counterexample's length), and explore's, the verdicts in
    explore's words (bmc's "none" is explore's "holds" or "unknown")."""
    mine = bmc_theorem(s, theorem, depth)
    theirs = check_theorem(theorem, s, bounds=Bounds(max_depth=depth), reduce=("eta",))
    verdict = {"none": "neither"}.get(mine.verdict, mine.verdict)
    other = "neither" if theirs.verdict in ("holds", "unknown") else theirs.verdict
    length = len(theirs.conclusion.counterexample or ()) if theirs.verdict == "violated" else None
    return (verdict, len(mine.counterexample) if mine.counterexample else None), (other, length)


THEOREM_SPECS = sorted(
    p
    for p in [*ROOT.glob("paper_examples/thm3_*.bas"), *ROOT.glob("paper_examples/errata/thm3_[234]*.bas")]
    if p in IN_FRAGMENT
)


@pytest.mark.parametrize("path", THEOREM_SPECS, ids=lambda p: p.name)
def test_bmc_decides_the_theorems_as_explore_does(path):
    s = load_spec(str(path))
    for theorem in BMC_THEOREMS:
        for depth in (6, 10):
            mine, theirs = theorem_lengths(s, theorem, depth)
            assert mine == theirs, (path.name, theorem, depth)


def test_the_theorem_cross_check_sees_violations_and_cuts():
    s = load_spec(str(ROOT / "paper_examples" / "errata" / "thm3_2_overtaken.bas"))
    literal, repaired = bmc_theorem(s, "3.2", 10), bmc_theorem(s, "3.2r", 10)
    assert (literal.verdict, len(literal.counterexample or ())) == ("violated", 9)  # ERRATA E1
    assert repaired.verdict == "none" and repaired.cut > 0  # strict FCFS cuts what z3 proposes


def test_the_hypotheses_are_what_cuts(monkeypatch):
    """With the monitors' verdicts ignored, bmc finds the execution strict FCFS rules
    out, which explore does not: the hypotheses are checked, not assumed."""
    from checker.engine.monitors import KEPT, OldestFirst

    monkeypatch.setattr(OldestFirst, "step", lambda self, system, state, c, t: KEPT)
    s = load_spec(str(ROOT / "paper_examples" / "errata" / "thm3_2_overtaken.bas"))
    assert bmc_theorem(s, "3.2r", 10).verdict == "violated"


@GENERATED
@given(st.data(), st.sampled_from(BMC_THEOREMS))
def test_bmc_decides_the_theorems_as_explore_does_on_generated_systems(data, theorem):
    s = read_spec(system(Drawn(data), Scope(actors=(1, 2), new=False)), "generated")
    mine, theirs = theorem_lengths(s, theorem, 6)
    assert mine == theirs


def test_bmc_knows_the_theorems_the_command_offers():
    assert BMC_THEOREMS == THEOREMS


def test_a_theorem_bmc_does_not_decide_is_said_plainly():
    with pytest.raises(OutsideFragment, match="Theorem 3.1 is explore's"):
        bmc_theorem(load_spec(str(ROOT / "paper_examples" / "ex3_9_backchannel.bas")), "3.1", 4)
    status, _, err = run(
        "bmc", str(ROOT / "paper_examples" / "ex3_9_backchannel.bas"), "--depth", "3", "--theorem", "3.1"
    )
    assert status == 2 and "Theorem 3.1 is explore's (bigactor explore SPEC --theorem 3.1)" in err


# ---- families of initial bigraphs --------------------------------------------------------


def test_a_family_is_every_placement_of_its_nodes():
    s = load_spec(str(FAMILY))
    (family,) = s.families
    assert family == Family("t", "Token", 0, 3, ("room", "bag1"), family.position)
    members = list(s.initial_configurations())
    assert len(members) == family.size == 1 + 2 + 4 + 8
    assert len({str(c.bigraph) for c in members}) == 15
    assert s.initial().bigraph == members[0].bigraph and len(members[0].bigraph) == 3  # the smallest first


def test_bmc_checks_a_whole_family_at_once_and_names_the_member():
    status, out, _ = run("bmc", str(FAMILY), "--depth", "16", "--check", "one_token_in_bag0")
    assert status == 1, out
    assert "from 15 initial configurations" in out
    assert "shortest counterexample (16 steps):" in out
    (start,) = [line.strip() for line in out.splitlines() if "from the initial bigraph" in line]
    member = start.removeprefix("from the initial bigraph ")
    loose = member.count("Token") - member.count("bag1:Bag.t") - member.count("bag1:Bag.(t")
    assert loose >= 2, member  # the two tokens it grabs are loose in the room


def test_bmc_and_explore_agree_on_a_family():
    s = load_spec(str(FAMILY))
    found = dict(agree(s, range(16, 17)))  # both shortest: neither finds one within 15
    assert found[16]["one_token_in_bag0"] == 16


def test_explore_explores_every_member_and_names_the_one_it_starts_from():
    status, out, _ = run("explore", str(FAMILY), "--check", "one_token_in_bag0", "--reduce", "eta")
    assert status == 1
    assert "from the initial bigraph room:Room." in out
    single = read_spec(FAMILY.read_text().replace("family t: 0..3 Token in room, bag1;", "nodes t0, t1, t2;"), "one")
    space_all, _ = explore_system(load_spec(str(FAMILY)), ["progress"], reduce=("eta",))
    space_one, _ = explore_system(single, ["progress"], reduce=("eta",))
    assert space_all.states > 10 * space_one.states


def test_a_theorem_over_a_family_is_bmcs(tmp_path):
    status, _, err = run("explore", str(FAMILY), "--theorem", "3.2")
    assert status == 2 and "bigactor bmc --theorem 3.2 judges each member" in err
    status, out, _ = run("bmc", str(FAMILY), "--theorem", "3.2", "--depth", "4")
    assert status == 0 and "η = μ = ∅ at c0: yes" in out and "none within 4 steps" in out


@pytest.mark.parametrize(
    "line, words",
    [
        ("family t: 3..1 Token in room;", "3..1 is empty"),
        ("family t: 0..1 Cup in room;", "Cup is not a control"),
        ("family t: 0..1 Token in attic;", "attic is not a node of the initial bigraph"),
        ("family bag: 0..1 Token in room;", "bag0 is already a node name"),
        ("family t: 0..1 Port in room;", "Port has 1 port(s)"),
    ],
)
def test_a_bad_family_is_an_error_with_its_place(line, words):
    text = FAMILY.read_text().replace("%active Token : 0;", "%active Token : 0; %active Port : 1;")
    text = text.replace("family t: 0..3 Token in room, bag1;", line)
    with pytest.raises(SourceError) as e:
        read_spec(text, "bad.bas")
    assert words in str(e.value) and "bad.bas:12:1" in str(e.value)


# ---- outside the fragment, bounds ---------------------------------------------------------


@pytest.mark.parametrize(
    "spec, args, words",
    [
        ("paper_examples/ex3_1_robots.bas", (), "ex3_1_robots.bas:11:3: new(…) creates bigActors"),
        ("paper_examples/ex3_2_app_social.bas", (), "has actor semantics"),
        ("paper_examples/ex5_5_handover.bas", (), "has logical-space semantics"),
        ("paper_examples/ex3_10_grabber.bas", ("--check", "feedback"), "are explore's"),
        ("paper_examples/ex3_10_grabber.bas", ("--check", "nosuch"), "nosuch: unknown property"),
    ],
)
def test_what_bmc_does_not_encode_is_said_plainly(spec, args, words):
    status, out, err = run("bmc", str(ROOT / spec), "--depth", "3", *args)
    assert status == 2 and words in err and "Traceback" not in err, err


def test_an_invariant_on_the_sizes_of_eta_and_mu_is_outside(tmp_path):
    spec = tmp_path / "counted.bas"
    spec.write_text(
        (ROOT / "paper_examples" / "ex3_10_grabber.bas")
        .read_text()
        .replace("bigactor", "invariant few = pending() < 3;\nbigactor", 1)
        .replace('model "', f'model "{ROOT / "paper_examples"}/')
    )
    status, _, err = run("bmc", str(spec), "--depth", "3")
    assert status == 2 and "invariant few calls pending()" in err and f"{spec}:" in err


def test_the_time_bound_leaves_what_was_decided(monkeypatch):
    status, out, _ = run("bmc", str(FAMILY), "--depth", "40", "--timeout", "1")
    assert status == 3, out
    assert "progress: unknown — no violation within" in out and "the time bound of 1 s" in out


def test_the_time_bound_leaves_what_a_theorem_check_decided():
    status, out, _ = run(
        "bmc", str(ROOT / "paper_examples" / "thm3_2_feedback.bas"), "--depth", "60", "--theorem", "3.2",
        "--timeout", "1",
    )  # fmt: skip
    (verdict,) = [line for line in out.splitlines() if line.startswith("unknown: ")]
    assert status == 3 and "none within" in verdict and "the time bound of 1 s" in verdict, out
    within = int(verdict.split("none within ")[1].split(" steps")[0])
    assert 0 <= within < 60
