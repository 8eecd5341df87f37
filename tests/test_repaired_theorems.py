"""The repaired Theorems 3.1r, 3.2r, 3.3r, 3.4r (docs/ERRATA.md) on generated BigActor
systems (specs/generated.py): a few hundred, drawn by Hypothesis, explored exhaustively —
never a violation of a repaired statement, nor of its proof obligation (query-frame,
current-observations);
and what each repair adds is shown needed.  benchmarks/bench_theorems.py runs ten
thousand per theorem."""

from __future__ import annotations

from functools import partial

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from strategies import Drawn

from checker.engine import theorems
from checker.engine.explore import Bounds
from checker.engine.theorems import check_theorem
from conftest import PAPER, read_as
from specs.generated import Odometer, Scope, Seeded, every_system, system
from specs.language import load_spec, read_spec

BOUNDS = Bounds(max_states=2000, timeout=30)


SYSTEMS = settings(max_examples=100, deadline=None)


def never_violated(statement: str, text: str) -> None:
    report = check_theorem(statement, read_spec(text + "reading feedback = whole;\n"), bounds=BOUNDS)
    assert report.verdict != "violated", (text, report.conclusion.reason)
    assert all(o.verdict != "violated" for o in report.obligations), (text, report.obligations)


@SYSTEMS
@given(st.data())
def test_theorem_3_1r_holds_on_generated_systems(data):
    never_violated("3.1r", system(Drawn(data), Scope(actors=(2, 3))))


@SYSTEMS
@given(st.data())
def test_theorem_3_2r_holds_on_generated_single_bigactor_systems(data):
    never_violated("3.2r", system(Drawn(data), Scope(actors=(1, 1))))


@SYSTEMS
@given(st.data())
def test_theorem_3_3r_holds_on_generated_systems(data):
    never_violated("3.3r", system(Drawn(data), Scope(actors=(2, 3))))


@SYSTEMS
@given(st.data())
def test_theorem_3_4r_holds_on_generated_systems(data):
    never_violated("3.4r", system(Drawn(data), Scope(actors=(2, 3))))


def test_the_literal_theorem_3_2_fails_on_some_generated_system():
    """The generator reaches what the thesis's examples do not: among the first few
    hundred seeds, a single feedback bigActor within Thm 3.2's hypotheses, as written,
    gets stuck (feedback read on the whole bigraph; seed 86 is E2's kind)."""
    texts = (system(Seeded(seed), Scope(actors=(1, 1))) + "reading feedback = whole;\n" for seed in range(300))
    assert any(check_theorem("3.2", read_spec(t)).verdict == "violated" for t in texts)


def test_the_odometer_makes_every_sequence_of_choices_once():
    """Three choices among 2, then 3 or 1 depending on the first: 2·3 + 1·1… in order."""

    def generate(choices) -> tuple[int, ...]:
        first = choices.below(2)
        second = choices.below(3 if first == 0 else 1)
        return first, second, choices.below(2)

    odometer, made = Odometer(), []
    while True:
        made.append(generate(odometer))
        if not odometer.advance():
            break
    expected = [(0, s, t) for s in range(3) for t in range(2)] + [(1, 0, t) for t in range(2)]
    assert made == expected


def test_every_system_of_a_tiny_scope_is_enumerated_and_reads():
    texts = list(every_system(Scope(nodes=3, actors=(1, 1), rules=1, commands=1, depth=0)))
    assert len(texts) > 100 and len(set(texts)) > 50
    for text in texts[::25]:
        assert len(read_spec(text).initial().actors) == 1


def test_a_seed_makes_the_same_system_every_time():
    assert system(Seeded(42)) == system(Seeded(42)) != system(Seeded(43))


def test_the_proof_obligation_holds_under_3_2r_and_not_under_the_literal_fcfs():
    overtaken = load_spec(str(PAPER / "errata" / "thm3_2_overtaken.bas"))
    (obligation,) = check_theorem("3.2r", overtaken).obligations
    assert obligation.verdict == "holds"
    assert check_theorem("3.2", overtaken).obligations == []  # the thesis's statement has none
    weaker = check_theorem("3.2r", overtaken, without=frozenset({"strict-fcfs"}))
    assert [o.verdict for o in weaker.obligations] == ["violated"]


def test_the_weaker_conclusion_of_3_3r_is_needed(monkeypatch):
    """E3: without "terminal but for messages to the ended", the letter left to reader
    breaks 3.3r and 3.4r."""
    letter = load_spec(str(PAPER / "errata" / "thm3_3_letter_left.bas"))
    assert [check_theorem(t, letter).verdict for t in ("3.3r", "3.4r")] == ["holds", "holds"]
    monkeypatch.setattr(theorems, "LETTERS_LEFT", ())
    assert [check_theorem(t, letter).verdict for t in ("3.3r", "3.4r")] == ["violated", "violated"]


def test_the_literal_theorem_3_1_fails_where_3_1r_does_not_apply():
    """E13, E14: the thesis's areas are disjoint, the parts meet, and the conclusion fails."""
    for name in ("thm3_1_given_back", "thm3_1_created_in_view", "thm3_1_migrate_then_control"):
        spec = load_spec(str(PAPER / "errata" / f"{name}.bas"))
        assert check_theorem("3.1", spec).verdict == "violated", name
        assert check_theorem("3.1r", spec).verdict == "vacuous", name
        weaker = check_theorem("3.1r", spec, without=frozenset({"disjoint-reached-areas"}))
        assert weaker.verdict == "violated", name


def test_the_frame_is_what_3_1r_rests_on(monkeypatch):
    """Read_parts without the hosting HOSTED_AT reads (E7): the proof obligation fails,
    and so does 3.1r itself, counting the migration seen as back-channelling (the
    reading backchannel = observed) — its hypothesis then holds."""
    from checker.engine import properties
    from semantics.bigactors import areas
    from semantics.bigraphs import queries

    def blind(query, B, host):
        return frozenset(p for p in queries.read_parts(query, B, host) if p[0] != "hosted")

    migrated = read_as(load_spec(str(PAPER / "errata" / "thm3_1_hosted_at.bas")), backchannel="observed")
    assert check_theorem("3.1r", migrated).verdict == "vacuous"
    monkeypatch.setattr(properties, "read_parts", blind)
    monkeypatch.setattr(areas, "read_parts", blind)
    report = check_theorem("3.1r", migrated)
    assert report.verdict == "violated"
    assert [o.verdict for o in report.obligations] == ["violated"]


def test_an_unfinished_search_leaves_3_1r_undecided():
    """Â⁺ and Ô⁺ are over the configurations reached: cut the search, and disjoint areas
    say nothing of the rest."""
    example = load_spec(str(PAPER / "ex3_9_backchannel.bas"))
    assert check_theorem("3.1r", example).verdict == "holds"
    report = check_theorem("3.1r", example, bounds=Bounds(max_states=20))
    assert report.verdict == "unknown" and "undecided" in report.conclusion.reason


@pytest.mark.parametrize("theorem", ["3.1r", "3.2r", "3.3r", "3.4r"])
def test_every_paper_example_keeps_the_repaired_theorems(theorem):
    for path in sorted(PAPER.glob("*.bas")) + sorted(PAPER.glob("errata/*.bas")):
        spec = load_spec(str(path))
        if spec.semantics != "bigactor":
            continue
        report = check_theorem(theorem, spec, bounds=BOUNDS)
        assert report.verdict != "violated", (path.name, report.conclusion.reason)
        assert all(o.verdict != "violated" for o in report.obligations), (path.name, report.obligations)


def test_an_undecided_hypothesis_of_theorem_3_1_gives_no_verdict(monkeypatch):
    """A disjointness seen in part of Â or Ô is not one: with the area searches cut,
    Thm 3.1 says neither holds nor violated."""
    from checker.engine import properties
    from semantics.bigactors import areas

    monkeypatch.setattr(properties, "reachable_influence", partial(areas.reachable_influence, limit=50))
    monkeypatch.setattr(properties, "reachable_observation", partial(areas.reachable_observation, limit=50))
    endless = load_spec(str(PAPER.parent / "tests" / "specs" / "endless_add.bas"))
    report = check_theorem("3.1", endless, bounds=Bounds(max_states=200))
    assert report.verdict == "unknown"
    assert "searched within a bound" in report.conclusion.reason
