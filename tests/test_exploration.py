"""The explorer: bounds, orders, exact state identity, BRS models and their %property
lines, and the ``explore`` / ``areas`` commands."""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest
from paths import corpus_root

from checker.cli.main import main
from checker.engine.bigmc_properties import check_model
from checker.engine.explore import Bounds, Stop, explore
from checker.engine.monitors import AtomicReadWrite, FCFSPerActor, OldestFirst
from conftest import paper_system
from semantics.bigactors.executions import BigActorSystem
from semantics.bigraphs import canonical
from semantics.bigraphs.bgm import read_model
from semantics.bigraphs.reactive_system import ReactiveSystem
from semantics.bigraphs.signature import Signature
from semantics.bigraphs.terms import parse_term
from specs.language import load_spec

# Every model of the corpus, explored to the end (or to 2 000 states): states,
# transitions, terminal states, complete.  Anonymous nodes are identified up to
# isomorphism, exactly.
CORPUS_SPACES = {
    "bars-scala/ICCPS.bgm": (1, 0, 1, True),
    "bars-scala/REP13.bgm": (296, 1114, 0, True),
    "bars-scala/qualsEx1.bgm": (1, 0, 1, True),
    "bars-scala/qualsEx2.bgm": (1, 0, 1, True),
    "bars-scala/robots.bgm": (1, 0, 1, True),
    "bars-scala/simple.bgm": (1, 0, 1, True),
    "bars-scala/smartphone.bgm": (1, 0, 1, True),
    "bars-scala/airport.bmg": (6, 5, 1, True),
    "bigmc/addition.bgm": (16, 24, 1, True),
    "bigmc/airport.bgm": (6, 5, 1, True),
    "bigmc/airport2.bgm": (1715, 5782, 1, True),
    "bigmc/ccs.bgm": (4, 3, 1, True),
    "bigmc/ccs2.bgm": (8, 9, 2, True),
    "bigmc/clone.bgm": (12, 18, 2, True),
    "bigmc/dining.bgm": (242, 805, 1, True),
    "bigmc/dining_mutex.bgm": (21, 30, 0, True),
    "bigmc/dining_nil.bgm": (242, 805, 1, True),
    "bigmc/diverge.bgm": (2000, 13544, 5, False),
    "bigmc/diverge_prop.bgm": (2000, 13544, 5, False),
    "bigmc/foo.bgm": (7, 6, 1, True),
    "bigmc/foo2.bgm": (7, 6, 1, True),
    "bigmc/foo3.bgm": (7, 6, 1, True),
    "bigmc/hole.bgm": (2, 1, 1, True),
    "bigmc/hole2.bgm": (2, 1, 1, True),
    "bigmc/link.bgm": (8, 7, 2, True),
    "bigmc/match.bgm": (24, 52, 1, True),
    "bigmc/matches.bgm": (4, 4, 1, True),
    "bigmc/nil.bgm": (2, 1, 1, True),
    "bigmc/notify.bgm": (2000, 7857, 0, False),
    "bigmc/par.bgm": (4, 4, 1, True),
    "bigmc/par2.bgm": (2, 1, 1, True),
    "bigmc/par3.bgm": (1, 1, 0, True),
    "bigmc/par4.bgm": (2, 1, 1, True),
    "bigmc/prop.bgm": (3, 2, 1, True),
    "bigmc/subtree.bgm": (2, 1, 1, True),
    "bigmc/terminal.bgm": (1, 0, 1, True),
    "bigmc/unary.bgm": (10, 12, 1, True),
    "bigmc/unordered_subtree.bgm": (2, 1, 1, True),
    "bigmc/wide.bgm": (16, 29, 4, True),
    "bigmc/wide2.bgm": (3, 2, 2, True),
    "bigmc/wide3.bgm": (50, 135, 10, True),
}
# The %property lines each violates, and the length of the shortest counterexample.
CORPUS_VIOLATIONS = {
    "bigmc/ccs.bgm": {"shrink": 1},
    "bigmc/dining.bgm": {"deadlock_free": 5},
    "bigmc/diverge_prop.bgm": {"growth": 1},
    "bigmc/matches.bgm": {"cc": 1},
    "bigmc/prop.bgm": {"finished": 2},
}


@pytest.mark.parametrize("name", sorted(CORPUS_SPACES))
def test_every_corpus_model_is_explored(name):
    path = corpus_root() / name
    model = read_model(path.read_text(), str(path))
    space, found = check_model(model, bounds=Bounds(max_states=2000), stop_early=False)
    assert (space.states, space.transitions, len(space.terminal), space.complete) == CORPUS_SPACES[name]
    lengths = {v.name: len(v.counterexample) for v in found if v.verdict == "violated"}
    assert lengths == CORPUS_VIOLATIONS.get(name, {})


def test_dining_philosophers_deadlock_is_found_on_the_fly_with_a_shortest_trace():
    """BigMC's ``!terminal()`` is decided at each state's expansion, and exploration stops
    at the first terminal state, breadth-first: before the 242 states of the whole space."""
    path = corpus_root() / "bigmc" / "dining.bgm"
    space, (v,) = check_model(read_model(path.read_text()))
    assert v.verdict == "violated" and space.states < 242 and space.stop == Stop("violated")
    steps = v.counterexample
    assert len(steps) == 5 and all(str(t.label) == "r_0" for t in steps)  # every philosopher takes a left fork
    assert not ReactiveSystem(space.ts.system).transitions(steps.last)


PRED_MODEL = """%active A : 0; %active B : 0; %active C : 0; %active D : 0;
%rule r1 A -> B; %rule r2 A -> C; %rule r3 B -> D; %rule r4 C -> D; A;
"""
"""D is reached twice, first (breadth-first) from B, then from C; it is terminal."""


@pytest.mark.parametrize(
    ("line", "verdict", "length"),
    [
        # broken by the second reaction into D only: every reaction is checked, not the first
        ("%property from_b !matches(D) || $pred->matches(B);", "violated", 2),
        # $pred is the source, not the target
        ("%property from_b_or_c !matches(D) || $pred->matches(B) || $pred->matches(C);", "holds", None),
        ("%property same size() == $pred->size();", "holds", None),
        # terminal() at the target (its reactions computed for it), and at the source: it has one
        ("%property ends $pred->terminal() || !terminal();", "violated", 2),
        ("%property never !$pred->terminal();", "holds", None),
        # a property of the state alone, at its expansion
        ("%property end_is_d !terminal() || matches(D);", "holds", None),
        ("%property not_c !matches(C);", "violated", 1),
    ],
)
def test_a_pred_property_is_checked_at_every_reaction_into_a_state(line, verdict, length):
    model = read_model(PRED_MODEL + line)
    space, (v,) = check_model(model)
    assert space.states == 4 or v.verdict == "violated"
    assert v.verdict == verdict
    assert (len(v.counterexample) if v.counterexample else None) == length


def test_distinct_states_are_never_merged_even_when_hashes_collide(monkeypatch):
    """The fingerprint only buckets: equality is decided exactly (here every bigraph with
    shared edges gets the same hash, and still the two below stay apart)."""
    monkeypatch.setattr(canonical, "_h", lambda *parts: b"\0" * 16)
    K = Signature.of(L=1, T=2)
    a = parse_term("/e /f (T[e,f] | T[e,f] | L[x])", K)
    b = parse_term("/e /f (T[e,e] | T[f,f] | L[x])", K)
    assert a.fingerprint() == b.fingerprint() and hash(a) == hash(b)
    assert a != b and len({a, b}) == 2
    assert parse_term("/g /h (T[h,g] | T[h,g] | L[x])", K) == a


def test_bounds_stop_without_a_verdict():
    system = paper_system("ex3_4_app_social.bas")  # app loops for ever: infinitely many states
    space = explore(BigActorSystem(system), bounds=Bounds(max_states=50))
    assert (space.states, space.complete, space.stop) == (50, False, Stop("max-states", 50))
    space = explore(BigActorSystem(system), bounds=Bounds(max_depth=3))
    assert space.max_depth == 3 and space.stop == Stop("max-depth", 3)
    space = explore(BigActorSystem(system), bounds=Bounds(timeout=0.0))
    assert space.stop == Stop("timeout", 0.0)
    space = explore(BigActorSystem(system), bounds=Bounds(max_memory_mb=1))
    assert space.stop == Stop("max-memory", 1)


def test_an_interruption_keeps_what_was_found():
    def interrupt(space):
        raise KeyboardInterrupt

    space = explore(BigActorSystem(paper_system("ex3_4_app_social.bas")), progress=interrupt)
    assert space.stop == Stop("interrupted") and not space.complete and space.states >= 500


def test_depth_first_finds_a_violation_too():
    system = paper_system("ex3_11_grabbers.bas")
    bfs = explore(BigActorSystem(system), goals=frozenset({"progress"}))
    dfs = explore(BigActorSystem(system), order="dfs", goals=frozenset({"progress"}))
    assert "progress" in bfs.violations and "progress" in dfs.violations
    assert len(bfs.path(bfs.violations["progress"].state)) <= len(dfs.path(dfs.violations["progress"].state))


def test_schedules_restrict_the_interleavings():
    """Compared on the whole relation: η explored as a list (FCFS reads its order)."""
    system = paper_system("ex3_11_grabbers.bas")
    counts = {}
    for name, monitors in [
        ("any", []),
        ("fcfs-actor", [FCFSPerActor()]),
        ("fcfs", [OldestFirst()]),  # the schedules: the strict disciplines
        ("atomic-rw", [AtomicReadWrite(strict=True)]),
    ]:
        space = explore(BigActorSystem(system, eta_as_multiset=False), restrict=monitors)
        counts[name] = (space.states, space.transitions)
        assert space.complete
    assert counts["fcfs"][1] < counts["fcfs-actor"][1] < counts["any"][1]
    assert counts["fcfs-actor"][0] < counts["any"][0]
    assert counts["atomic-rw"] == counts["any"]  # the grabbers never observe: atomic read-write restricts nothing
    # grabbers that observe first: a read-write window open, the other may not act
    looking = load_spec(str(Path(__file__).parent / "specs" / "race_once.bas"))
    free, atomic = (
        explore(BigActorSystem(looking, eta_as_multiset=False), restrict=m)
        for m in ([], [AtomicReadWrite(strict=True)])
    )
    assert atomic.complete and atomic.transitions < free.transitions and atomic.pruned["atomic-rw"] > 0


FORMER = (
    "--reading",
    "nil=drop-host",
    "--reading",
    "single-actor=at-most-one",
    "--reading",
    "feedback=whole",
    "--reading",
    "fcfs=strict",
)
"""The readings the first version ran under (before the thesis's words became the defaults)."""


def run(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    return main(list(argv), stdout=out, stderr=err), out.getvalue(), err.getvalue()


def test_explore_json_report_and_exit_status():
    status, out, _ = run("explore", "paper_examples/ex3_11_grabbers.bas", "--json")
    report = json.loads(out)
    assert (
        status == 1
        and report["complete"] is False
        and report["stopped"] == "every checked property was already violated"
    )
    (progress,) = report["properties"]
    assert progress["name"] == "progress" and progress["verdict"] == "violated"
    assert progress["counterexample"][0] == "⟨req : grabberBA0, control(GRAB(t0))⟩"
    assert set(report["statistics"]) == {
        "states",
        "transitions",
        "max_depth",
        "seconds",
        "states_per_second",
        "terminal",
        "stuck",
        "rules",
        "reductions",
        "expanded_by_one_step",
        "workers",
        "pruned",
        "first_cut",
    }
    status, out, _ = run("explore", "paper_examples/thm3_4_grabbers.bas", "--schedule", "fcfs", "--json")
    assert status == 0 and json.loads(out)["properties"][0]["verdict"] == "holds"
    status, out, _ = run("explore", "paper_examples/ex3_4_app_social.bas", "--max-states", "40")
    assert status == 3 and "incomplete: stopped at --max-states 40" in out and "progress: unknown" in out


def test_explore_writes_the_counterexample_and_the_state_graph(tmp_path):
    trace, dot = tmp_path / "c.jsonl", tmp_path / "g.dot"
    status, out, _ = run("explore", "paper_examples/ex3_10_grabber.bas", "--trace-out", str(trace), "--dot", str(dot))
    assert status == 1
    header, *events = [json.loads(line) for line in trace.read_text().splitlines()]
    assert header["spec"] == "paper_examples/ex3_10_grabber.bas" and [e["rule"] for e in events] == [
        "req",
        "req",
        "nil",
        "ctr",
    ]
    text = dot.read_text()
    assert text.startswith("digraph states {") and text.count("->") == 6 and "color=red, penwidth=2" in text
    # the partial-order reduction took one ⟨req⟩ alone at c0; the whole graph has 8 edges
    run("explore", "paper_examples/ex3_10_grabber.bas", "--reduce", "none", "--dot", str(dot))
    assert dot.read_text().count("->") == 8


def test_explore_a_bigmc_model_with_its_properties():
    status, out, _ = run("explore", str(corpus_root() / "bigmc" / "dining.bgm"))
    assert status == 1
    assert "deadlock_free: violated — !terminal() is false here" in out
    status, out, _ = run("explore", str(corpus_root() / "bigmc" / "dining_mutex.bgm"))
    assert status == 0 and "deadlock_free: holds" in out


def test_explore_theorem_report():
    # the theorem fails under the readings of the first version (D5, at most one bigActor)
    status, out, _ = run("explore", "paper_examples/thm3_2_ends.bas", "--theorem", "3.2", *FORMER)
    assert status == 1
    assert "VIOLATED: an execution satisfying every hypothesis breaks the conclusion" in out
    assert "the theorem, as stated, is false for this system" in out
    status, out, _ = run("explore", "paper_examples/thm3_3_grabbers.bas", "--theorem", "3.4")
    assert status == 3 and "WARNING: vacuous" in out


@pytest.mark.parametrize(
    "argv, message",
    [
        (("explore", "paper_examples/ex3_5_app2_social2.bas", "--check", "liveness"), "--check liveness: unknown"),
        (("explore", "paper_examples/fig2_3_city.bgm", "--theorem", "3.2"), "--theorem needs a BigActor spec"),
        (
            ("explore", "paper_examples/fig2_3_city.bgm", "--check", "progress"),
            "a BGM model is checked against its %property",
        ),
    ],
)
def test_explore_refuses_bad_usage(argv, message):
    status, _, err = run(*argv)
    assert status == 2 and message in err


def test_areas_command_prints_defs_3_5_to_3_8():
    status, out, _ = run("areas", "paper_examples/ex3_9_backchannel.bas")
    assert status == 0
    assert "  area of influence A (Def 3.5): {sp, street0, street1, street2, street3, street4}  links {e, road}" in out
    assert "  reachable area of observation Ô (Def 3.8): {srv, wlan2}" in out
    assert "  Â(a) ∩ Ô(a2) = ∅: a cannot back-channel to a2" in out


def test_invariants_are_checked_in_every_state(tmp_path):
    spec = tmp_path / "inv.bas"
    model = Path("paper_examples/fig3_20_tokens.bgm").resolve()
    spec.write_text(
        f'model "{model}";\n'
        "bigraph { room:Room.(bag0:Bag | t0:Token) }\nlocality CHILDREN(PARENT(HOST));\n"
        'invariant t0_in_the_room = contains(observe(room, "CHILDREN(HOST)"), t0) || pending() > 0;\n'
        "bigactor g hosted_at bag0 { control(GRAB(t0)); ready(x); }\n"
    )
    status, out, _ = run("explore", str(spec))
    assert status == 1
    assert "t0_in_the_room: violated — t0_in_the_room is false" in out


def test_a_schedule_can_be_checked_instead_of_imposed():
    """Each discipline is also a monitor that only checks.  Def 3.4 as written
    (λi ≺t λj ⇒ schd(λi) ≺t schd(λj)) is broken once a request a younger one overtook is
    served: some execution of Ex 3.11 serves GRAB(t1), then the older GRAB(t0).  Under the
    strict reading the overtaking itself breaks it; under ``--schedule fcfs`` nothing does."""
    status, out, _ = run("explore", "paper_examples/ex3_11_grabbers.bas", "--check", "fcfs")
    assert status == 1
    assert (
        "fcfs: violated — ⟨ctr : grabberBA0, GRAB(t0)⟩ serves (grabberBA0, control(GRAB(t0))), but a younger "
        "request was served before it (Def 3.4)"
    ) in out
    assert "    3. ⟨ctr : grabberBA0, GRAB(t1)⟩\n    4. ⟨ctr : grabberBA0, GRAB(t0)⟩" in out
    status, out, _ = run("explore", "paper_examples/ex3_11_grabbers.bas", "--check", "fcfs", "--reading", "fcfs=strict")
    assert status == 1
    assert (
        "fcfs: violated — ⟨ctr : grabberBA0, GRAB(t1)⟩ serves (grabberBA0, control(GRAB(t1))) before the older "
        "(grabberBA0, control(GRAB(t0))) (Def 3.4)"
    ) in out
    assert "    3. ⟨ctr : grabberBA0, GRAB(t1)⟩" in out and "    4." not in out
    status, out, _ = run(
        "explore", "paper_examples/ex3_11_grabbers.bas", "--schedule", "fcfs", "--check", "fcfs,fcfs-actor"
    )
    assert status == 0 and "fcfs: holds" in out and "fcfs-actor: holds" in out
    status, out, _ = run("explore", "paper_examples/ex3_5_app2_social2.bas", "--check", "atomic-rw")
    assert status == 0 and "atomic-rw: holds" in out  # a single bigActor observes: no one can interfere


def test_a_theorem_violation_shows_the_hypotheses_along_it_and_every_violation_is_listed():
    status, out, _ = run("explore", "paper_examples/thm3_2_ends.bas", "--theorem", "3.2", *FORMER)
    assert status == 1
    assert "  1 configuration reached within the hypotheses breaks the conclusion" in out
    steps = out.split("  violation 1 (7 steps):\n")[1].split("  reaching:")[0].splitlines()
    assert steps[0] == "    1. ⟨req : grabber, observe(CHILDREN(PARENT(HOST)))⟩"
    assert steps[1] == "         [feedback: nobody has observed yet]"
    assert steps[3] == "         [feedback: grabber observed since its last request]"
    assert steps[-3:] == [
        "         [feedback: grabber must observe before it requests]",
        "    7. ⟨nil : grabber⟩",
        "         [feedback: grabber must observe before it requests]",
    ]
    status, out, _ = run("explore", "paper_examples/thm3_2_ends.bas", "--theorem", "3.2", "--json", *FORMER)
    (violation,) = json.loads(out)["theorem"]["violations"]
    assert violation["counterexample"][-1] == "⟨nil : grabber⟩" and len(violation["hypotheses"]) == 7
    assert "no longer hosted (it ended, and the reading nil = drop-host dropped its host)" in violation["details"][0]


def test_pending_and_messages_count_all_of_eta_and_mu(tmp_path):
    """``pending()`` is |η| and ``messages()`` is |μ| (they once read the word "actor" as
    the bigActor to count, and had no value as soon as η was not empty)."""
    spec = tmp_path / "count.bas"
    model = Path("paper_examples/fig3_20_tokens.bgm").resolve()
    spec.write_text(
        f'model "{model}";\n'
        "bigraph { room:Room.(bag0:Bag | t0:Token) }\nlocality CHILDREN(PARENT(HOST));\n"
        "invariant few = pending() <= 1 && messages() == 0 && pending(g) == pending();\n"
        "invariant none = pending() == 0;\n"
        "bigactor g hosted_at bag0 { control(GRAB(t0)); ready(x); }\n"
    )
    status, out, _ = run("explore", str(spec), "--check", "few,none")
    assert status == 1
    assert "few: holds" in out
    assert "none: violated — none is false" in out


def test_the_time_an_exploration_reports_is_the_time_it_took():
    import time

    started = time.monotonic()
    space = explore(BigActorSystem(paper_system("ex3_11_grabbers.bas")))
    took = time.monotonic() - started
    assert 0 < space.elapsed <= took


class Tree:
    """A model whose every state has ``width`` successors, all new: the states reached
    jump by ``width`` at each expansion (1, 1 + width, 1 + 2 width, …)."""

    system = None

    def __init__(self, width: int) -> None:
        self.width = width

    def initial_states(self):
        return [0]

    def transitions(self, n):
        from semantics.transitions import Label, RuleName, Transition

        grow = Label(RuleName.REACT, "", ("grow",))
        return [Transition(grow, self.width * n + k, {}) for k in range(1, self.width + 1)]

    def is_terminal(self, n):
        return False


@pytest.mark.parametrize(("width", "reported"), [(1, [500, 1000, 1500]), (300, [601, 1201, 1501])])
def test_progress_is_reported_once_per_multiple_of_500_passed(width, reported):
    """Progress is reported when the states reached pass each multiple of 500: at the
    multiple itself on a chain; where an expansion passes it by far, then, and next when
    the count passes the next multiple (1000 at 1201), not 500 states after the count
    last reported."""
    calls = []
    explore(Tree(width), bounds=Bounds(max_states=1600), progress=lambda space: calls.append(space.states))
    assert calls == reported
