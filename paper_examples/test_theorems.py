"""Theorems 3.1–3.4 checked both ways under the thesis's words (the default readings): a
system where each holds, and one where an execution satisfies every hypothesis and
breaks the conclusion — a finding about the thesis, shown by its shortest
counterexample (the specs are in paper_examples/errata/).  A "holds" is only worth
something if the same check can say "violated"."""

from __future__ import annotations

from checker.engine.theorems import check_theorem
from conftest import PAPER, paper_system, read_as
from specs.language import load_spec

OVERTAKEN = load_spec(str(PAPER / "errata" / "thm3_2_overtaken.bas"))
HOSTED_AT = load_spec(str(PAPER / "errata" / "thm3_1_hosted_at.bas"))
CREATED = load_spec(str(PAPER / "errata" / "thm3_1_created_in_view.bas"))


def labels(report) -> list[str]:
    return [str(t.label) for t in report.conclusion.counterexample]


def test_theorem_3_1_holds_on_example_3_9():
    report = check_theorem("3.1", paper_system("ex3_9_backchannel.bas"))
    assert report.verdict == "holds" and report.space.complete


def test_theorem_3_1_fails_through_a_node_created_in_view():
    """Def 3.7's O^B_a is the nodes of [[q]]: CHILDREN(HOST) of an empty room observes none,
    so the hypothesis holds, yet maker's MAKE creates a box there (docs/ERRATA.md E14)."""
    report = check_theorem("3.1", CREATED)
    assert all(ok for _, ok in report.initial)
    assert report.verdict == "violated" and labels(report)[-1] == "⟨ctr : maker, MAKE⟩"
    assert "changes what watcher observes with CHILDREN(HOST)" in report.conclusion.reason


def test_a_migration_back_channels_only_if_the_hosting_counts():
    """§3.5: back-channelling is "one can modify the bigraph and the other can observe
    such modification".  a has no rule (Â_a = ∅, so the hypothesis holds), and its
    migration changes what b's HOSTED_AT observes but modifies no bigraph: Thm 3.1 holds
    as written, and fails under ``backchannel = observed`` (E7)."""
    assert check_theorem("3.1", HOSTED_AT).verdict == "holds"
    report = check_theorem("3.1", read_as(HOSTED_AT, backchannel="observed"))
    assert report.verdict == "violated" and labels(report)[-1] == "⟨mgrt : a, b1⟩"
    assert "changes what b observes with HOSTED_AT(CHILDREN(PARENT(HOST)))" in report.conclusion.reason


def test_theorem_3_2_holds_on_a_grabber_that_stops():
    assert check_theorem("3.2", paper_system("thm3_2_ends.bas")).verdict == "holds"


def test_theorems_3_2_to_3_4_fail_when_an_observation_overtakes_a_control():
    """Def 3.4 as written (λi ≺t λj ⇒ schd(λi) ≺t schd(λj)) constrains only requests
    that are both served: the packer's second observation is served before its first
    PACK, which may then never be served; the second PACK takes the only Box and the
    first waits for ever — unsafe (Def 3.10) in an execution within every hypothesis.
    The proof of Thm 3.2 assumes "all requests of a are served in order"."""
    for theorem in ("3.2", "3.3", "3.4"):
        report = check_theorem(theorem, OVERTAKEN)
        assert all(ok for _, ok in report.initial), theorem
        assert report.verdict == "violated", theorem
        assert labels(report)[-1] == "⟨ctr : packer, PACK⟩"
        assert report.conclusion.details[0].startswith("⟨ctr⟩ (packer, control(PACK)) waits")


def test_with_fcfs_read_strictly_the_overtaking_is_excluded():
    """The repair the counterexample suggests: nothing younger served while an older
    request waits (the strict reading) — then Theorems 3.2–3.4 hold on the packer."""
    strict = read_as(OVERTAKEN, fcfs="strict")
    assert [check_theorem(th, strict).verdict for th in ("3.2", "3.3", "3.4")] == ["holds"] * 3


def test_theorems_3_3_and_3_4_hold_on_the_grabbers():
    assert check_theorem("3.3", paper_system("thm3_3_grabbers.bas")).verdict == "holds"
    assert check_theorem("3.4", paper_system("thm3_4_grabbers.bas")).verdict == "holds"
    assert check_theorem("3.4", paper_system("thm3_3_grabbers.bas")).verdict == "vacuous"
