"""The trace checker: real logs of the original runtime, traces our own commands
write, and traces mutated from them."""

from __future__ import annotations

import io
import json
import random

import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from paths import corpus_root

from checker.cli.main import main
from checker.engine.explore import explore
from checker.loading import load_model, read_state_log
from checker.traces.check import check_trace
from checker.traces.reading import Event, Trace
from checker.traces.state_logs import CorruptedLine, check_state_log, choose_model
from checker.traces.writing import events
from conftest import paper_system
from semantics.bigactors.executions import BigActorSystem, successors
from semantics.transitions import Path as Execution

LOGS = sorted((corpus_root() / "bars-scala" / "logs").glob("*.log"))

# Every log of the corpus is explained, step by step, by the rules of its model and the
# runtime's move/connect rules, except these: (line, what changed there).
#  * "appearing: p0_Person": an environment actor adds persons to the room (corpus README,
#    *Quals 1/2*); its program built that rule in Scala, the qualsEx models do not have it
#    (test_the_persons_come_from_a_rule_the_models_lack checks this is all that is missing);
#  * "gone: drifter_Drifter, vessel_Vessel": the runtime breaking the semantics.  Line 2 is
#    uav0 moved into oilSpill, as in the other ICCPS logs, but the vessel and its drifter,
#    siblings untouched by the move, are gone with it; ICCPS.bgm has no rule and no move or
#    connect removes a node, so no reaction explains the line: the runtime lost part of
#    the root when it wrote the moved state.
REJECTED = {
    "LOG_2013-05-14_20-02-16.log": (2, "appearing: p0_Person"),
    "LOG_2013-05-14_20-04-20.log": (2, "appearing: p0_Person"),
    "LOG_2013-05-14_20-10-01.log": (2, "appearing: p0_Person"),
    "LOG_2013-05-14_20-11-13.log": (2, "appearing: p0_Person"),
    "LOG_2013-05-14_20-12-50.log": (2, "appearing: p0_Person"),
    "LOG_2013-05-15_11-19-59.log": (2, "appearing: p0_Person"),
    "LOG_2013-05-15_11-25-55.log": (2, "appearing: p0_Person"),
    "LOG_2013-05-15_13-25-06.log": (2, "appearing: p0_Person"),
    "LOG_2013-05-15_13-39-51.log": (2, "appearing: p0_Person"),
    "LOG_2013-05-17_18-06-43.log": (2, "appearing: p0_Person"),
    "LOG_2013-05-18_19-27-43.log": (2, "appearing: p0_Person"),
    "LOG_2013-05-18_19-28-25.log": (2, "appearing: p0_Person"),
    "LOG_2013-05-18_19-30-12.log": (2, "appearing: p0_Person"),
    "LOG_2013-11-02_01-00-44.log": (2, "gone: drifter_Drifter, vessel_Vessel"),
}
# Lines that are not states of any model: the identifier room_Room (room0_Room) lost its first
# letter.  The corpus README names LOG_2013-05-09_22-13-50.log; the same run wrote it in these.
CORRUPTED = {
    "LOG_2013-05-09_21-59-08.log",
    "LOG_2013-05-09_22-01-39.log",
    "LOG_2013-05-09_22-03-41.log",
    "LOG_2013-05-09_22-08-06.log",
    "LOG_2013-05-09_22-09-49.log",
    "LOG_2013-05-09_22-13-50.log",
    "LOG_2013-05-09_22-15-07.log",
    "LOG_2013-05-09_22-16-11.log",
    "LOG_2013-05-09_22-17-22.log",
    "LOG_2013-05-09_22-18-01.log",
    "LOG_2013-05-09_22-19-43.log",
    "LOG_2013-05-09_22-20-20.log",
    "LOG_2013-05-09_22-52-01.log",
    "LOG_2013-05-09_22-52-54.log",
    "LOG_2013-05-09_22-54-18.log",
    "LOG_2013-05-15_11-22-10.log",
    "LOG_2013-05-15_11-26-44.log",
}
CHOSEN = {"simple.bgm": 225, "REP13.bgm": 37, "qualsEx1.bgm": 42, "qualsEx2.bgm": 5, "ICCPS.bgm": 9}


@pytest.fixture(scope="module")
def models():
    paths = [*sorted((corpus_root() / "bars-scala").glob("*.bgm")), corpus_root() / "bars-scala" / "airport.bmg"]
    return [load_model(str(p), bigmc=True) for p in paths if p.name != "oilSpill.bgm"]


def test_every_log_is_checked_against_the_model_of_its_controls(models):
    chosen: dict[str, int] = {}
    rejected = {}
    corrupted = set()
    for log in LOGS:
        states = read_state_log(str(log))
        model = choose_model(states, models)
        name = model.source.rsplit("/", 1)[-1]
        chosen[name] = chosen.get(name, 0) + 1
        try:
            verdict = check_state_log(states, model, library=True)
        except CorruptedLine as e:
            corrupted.add(log.name)
            assert e.line == 2 and "oom" in str(e)
            continue
        assert verdict.explained == (verdict.states - 1 if verdict.verdict == "accepted" else verdict.rejected_line - 2)
        if verdict.verdict == "rejected":
            rejected[log.name] = (verdict.rejected_line, " / ".join(verdict.reasons[1:]))
    assert chosen == CHOSEN
    assert rejected == REJECTED
    assert corrupted == CORRUPTED


def test_the_rep13_run_is_explained_by_its_model_and_the_runtime_s_moves(models):
    log = corpus_root() / "bars-scala" / "logs" / "LOG_2013-04-29_22-12-19.log"
    states = read_state_log(str(log))
    model = choose_model(states, models)
    assert model.source.endswith("REP13.bgm")
    verdict = check_state_log(states, model, library=True)
    assert verdict.verdict == "accepted"
    assert [rule for _, rule in verdict.derivation] == [
        "search0",
        "genTanker0",
        "MOVE(u0_UAV, airfield_Location)",
        "connVessel0",
        "navVessel0",
        "deployDrifter0",
        "deployDrifter1",
    ]
    # Without the runtime's moves, u0's return is not a reaction of REP13.bgm's rth0: with
    # D2, x is a link of the current bigraph (vessel0's), so rth0's u0_UAV[x] is literal,
    # and u0 is on wifi.  BigMC read x as a variable.
    alone = check_state_log(states, model, library=False)
    assert (alone.verdict, alone.rejected_line) == ("rejected", 4)


def test_the_corrupted_line_is_an_input_error_with_its_file_and_line():
    log = corpus_root() / "bars-scala" / "logs" / "LOG_2013-05-09_22-13-50.log"
    err = io.StringIO()
    status = main(
        ["check-trace", str(corpus_root() / "bars-scala"), str(log), "--rules", "bars"],
        stdout=io.StringIO(),
        stderr=err,
    )
    assert status == 2
    assert err.getvalue().startswith(f"bigactor: {log}:2: oom_Room: a control neither ")
    assert "this line is corrupted (oom_Room for room_Room of line 1?)" in err.getvalue()


def test_the_persons_come_from_a_rule_the_models_lack(tmp_path, models):
    """With the environment actor's rule (a person enters room0) added to qualsEx1.bgm,
    every log rejected for "appearing: p…_Person" is accepted."""
    source = (corpus_root() / "bars-scala" / "qualsEx1.bgm").read_text()
    rules = "".join(f"%rule enter{i} room0_Room.$0 -> room0_Room.($0 | p{i}_Person);\n" for i in range(3))
    extended = tmp_path / "qualsEx1_environment.bgm"
    extended.write_text(source.replace("%name x;", "%name x;\n" + rules))
    model = load_model(str(extended), bigmc=True)
    persons = [name for name, (_, why) in REJECTED.items() if why.startswith("appearing: p")]
    assert len(persons) == 13
    for name in persons:
        verdict = check_state_log(
            read_state_log(str(corpus_root() / "bars-scala" / "logs" / name)), model, library=True
        )
        assert verdict.verdict == "accepted", (name, verdict.reasons)
        assert any(rule.startswith("enter") for _, rule in verdict.derivation)


def run_trace(system, seed: int, steps: int = 60) -> Execution:
    rng = random.Random(seed)
    c = system.initial()
    taken = []
    for _ in range(steps):
        enabled = successors(system, c)
        if not enabled:
            break
        t = rng.choice(enabled)
        taken.append(t)
        c = t.target
    return Execution(system.initial(), tuple(taken))


def as_trace(system, execution: Execution, states: bool = False, complete: bool = True) -> Trace:
    found = [Event(k + 2, e) for k, e in enumerate(events(execution, states=states))]
    return Trace("<test>", {"semantics": system.semantics, "complete": complete}, found)


EXAMPLES = [
    "ex3_1_robots.bas",
    "ex3_2_app_social.bas",
    "ex3_4_app_social.bas",
    "ex3_5_app2_social2.bas",
    "ex3_10_grabber.bas",
    "ex3_11_grabbers.bas",
    "ex4_2_oil_spill.bas",
    "fig4_26_broadcast.bas",
]
SYSTEMS = {name: paper_system(name) for name in EXAMPLES}


@settings(max_examples=60, deadline=None)
@given(st.sampled_from(EXAMPLES), st.integers(0, 10_000), st.booleans())
def test_every_trace_run_writes_is_accepted(name, seed, states):
    system = SYSTEMS[name]
    execution = run_trace(system, seed)
    verdict = check_trace(system, as_trace(system, execution, states))
    assert verdict.verdict == "accepted", verdict.reasons
    assert [s.label for s in verdict.derivation] == [str(t.label) for t in execution.steps]


@pytest.mark.parametrize("name", ["ex3_10_grabber.bas", "ex3_11_grabbers.bas", "ex3_5_app2_social2.bas"])
def test_explore_counterexamples_are_accepted(name):
    system = paper_system(name)
    space = explore(BigActorSystem(system), goals=frozenset({"progress"}))
    steps = space.path(space.violations["progress"].state)
    assert check_trace(system, as_trace(system, Execution(system.initial(), tuple(steps)))).verdict == "accepted"


def valid(system, trace: Trace) -> bool:
    """Whether the events, as they stand, are an execution: decided by exploring."""
    frontier = {system.initial()}
    for event in trace.events:
        nxt = set()
        for c in frontier:
            for t in successors(system, c):
                if all(t.event.get(k) == v for k, v in event.data.items() if k != "seq"):
                    nxt.add(t.target)
        frontier = nxt
        if not frontier:
            return False
    return True


@settings(max_examples=80, deadline=None)
@given(st.sampled_from(EXAMPLES), st.integers(0, 10_000), st.data())
def test_mutated_traces_are_rejected_unless_they_are_executions(name, seed, data):
    system = SYSTEMS[name]
    execution = run_trace(system, seed, 20)
    trace = as_trace(system, execution)
    assume(len(trace.events) >= 2)
    events_ = list(trace.events)
    kind = data.draw(st.sampled_from(["swap", "drop", "field"]))
    i = data.draw(st.integers(0, len(events_) - 1))
    if kind == "swap":
        j = data.draw(st.integers(0, len(events_) - 1))
        events_[i], events_[j] = events_[j], events_[i]
    elif kind == "drop":
        del events_[i]
    else:
        event = events_[i]
        field = data.draw(
            st.sampled_from(sorted(k for k in event.data if k not in ("rule", "seq")))
            if len(event.data) > 2
            else st.just("actor")
        )
        changed = dict(event.data)
        changed[field] = (
            "nobody" if field in ("actor", "to", "child") else {"atom": "mutated"} if field == "value" else "mutated"
        )
        if field == "match":
            changed[field] = 99
        events_[i] = Event(event.line, changed)
    mutated = Trace("<mutated>", trace.header, events_)
    try:
        verdict = check_trace(system, mutated).verdict
    except ValueError as unreadable:  # an input error, not a verdict: it names the event's line
        assert str(unreadable).startswith(f"line {events_[i].line}:"), unreadable
    else:
        assert (verdict == "accepted") == valid(system, mutated)


def test_a_rejection_says_what_the_candidates_offered():
    system = paper_system("ex3_5_app2_social2.bas")
    execution = run_trace(system, 3, 4)
    trace = as_trace(system, execution)
    trace.events.append(Event(99, {"rule": "snd", "actor": "app2", "to": "social2"}))
    verdict = check_trace(system, trace)
    assert verdict.verdict == "rejected" and verdict.explained == 4 and verdict.rejected_at.line == 99
    assert any("no pending send request" in r or "waits" in r for r in verdict.reasons)
    assert verdict.reasons[-1].startswith("enabled here: ")


def test_partial_traces_insert_only_what_the_next_event_needs():
    system = paper_system("ex3_5_app2_social2.bas")
    execution = run_trace(system, 11, 40)
    full = as_trace(system, execution)
    logged = Trace(
        "<partial>",
        {"semantics": "bigactor", "complete": False},
        [e for e in full.events if e.data["rule"] not in ("req", "fun")],
    )
    verdict = check_trace(system, logged)
    assert verdict.verdict == "accepted" and verdict.inserted == len(full.events) - len(logged.events)
    assert check_trace(system, logged, partial=False).verdict == "rejected"
    assert check_trace(system, logged, max_inserted=0).verdict == "rejected"


@settings(max_examples=30, deadline=None)
@given(
    st.sampled_from(EXAMPLES),
    st.integers(0, 10_000),
    st.sets(st.sampled_from(["fun", "req", "rcv", "new", "nil"]), min_size=1),
)
def test_a_partial_trace_s_derivation_is_an_execution(name, seed, dropped):
    """Whatever kinds are left out, the derivation, inserted steps included, is itself
    a complete trace the checker accepts, and inserts no more steps than were dropped."""
    system = SYSTEMS[name]
    full = as_trace(system, run_trace(system, seed, 30))
    logged = Trace(
        "<partial>",
        {"semantics": system.semantics, "complete": False},
        [e for e in full.events if e.rule not in dropped],
    )
    verdict = check_trace(system, logged, max_inserted=len(full.events))
    assert verdict.verdict == "accepted"
    assert verdict.inserted <= len(full.events) - len(logged.events)
    derived = Trace(
        "<derived>",
        {"semantics": system.semantics, "complete": True},
        [Event(k + 2, step.instance) for k, step in enumerate(verdict.derivation)],
    )
    replay = check_trace(system, derived)
    # the replay explains each event by the same step; it may keep two candidates where η
    # holds two equal requests apart (a ⟨ctr⟩ event does not say which of them it serves,
    # and serving either leaves η in another order: Hypothesis found ex3_4, seed 358)
    assert replay.verdict == "accepted"
    assert [s.label for s in replay.derivation] == [s.label for s in verdict.derivation]


def test_check_trace_command(tmp_path):
    trace = tmp_path / "t.jsonl"
    main(
        [
            "run",
            "paper_examples/ex3_5_app2_social2.bas",
            "--seed",
            "6",
            "--schedule",
            "fcfs",
            "--trace-out",
            str(trace),
        ],
        stdout=io.StringIO(),
        stderr=io.StringIO(),
    )
    out = io.StringIO()
    assert main(["check-trace", "paper_examples/ex3_5_app2_social2.bas", str(trace), "--json"], stdout=out) == 0
    report = json.loads(out.getvalue())
    assert report["verdict"] == "accepted" and report["events"] == 15 and report["max_frontier"] == 1
    lines = trace.read_text().splitlines()
    lines[3] = lines[3][:-1] + ', "note": "kept"}'
    lines.insert(5, "{not json")
    trace.write_text("\n".join(lines) + "\n")
    err = io.StringIO()
    assert (
        main(["check-trace", "paper_examples/ex3_5_app2_social2.bas", str(trace)], stdout=io.StringIO(), stderr=err)
        == 2
    )
    assert f"{trace}:6: not JSON" in err.getvalue()
    del lines[5]
    trace.write_text("\n".join(lines) + "\n")
    out = io.StringIO()
    assert main(["check-trace", "paper_examples/ex3_5_app2_social2.bas", str(trace)], stdout=out) == 0
    assert 'line 4: fields the format does not define, kept: {"note": "kept"}' in out.getvalue()


@pytest.mark.parametrize(
    "name, seed", [("ex3_11_grabbers.bas", 4), ("thm3_3_grabbers.bas", 2), ("ex4_2_oil_spill.bas", 3)]
)
def test_the_frontier_is_the_set_of_configurations_the_prefix_allows(name, seed):
    """Events that give only their rule pin nothing down: the frontier after each is
    every configuration some history of those rules reaches, each once, however many
    histories reach it."""
    system = SYSTEMS.get(name) or paper_system(name)
    trace = as_trace(system, run_trace(system, seed, 40))
    vague = Trace("<vague>", trace.header, [Event(e.line, {"rule": e.rule}) for e in trace.events])
    verdict = check_trace(system, vague)
    widths, histories = [], {system.initial(): 1}
    for event in vague.events:
        following: dict = {}
        for c, n in histories.items():
            for t in successors(system, c):
                if t.label.rule == event.rule:
                    following[t.target] = following.get(t.target, 0) + n
        histories = following
        widths.append(len(histories))
    assert verdict.verdict == "accepted" and verdict.max_frontier == max(widths) > 1
    assert sum(histories.values()) > len(histories)


def test_a_replay_a_bound_ended_says_so_in_its_json_and_only_then():
    from checker.traces.check import TraceVerdict

    stopped = TraceVerdict("unknown", 5, 2, stop="the time bound of 1 s").to_json()
    assert stopped["verdict"] == "unknown" and stopped["stopped"] == "the time bound of 1 s"
    assert "stopped" not in TraceVerdict("accepted", 5, 5).to_json()
