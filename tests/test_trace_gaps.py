"""Corners of the trace checker and of the no-backchannel and progress checks a user
meets: which events are refused as input errors and with what message, what a
rejection's reasons say, and verdicts that hang on one field of one event."""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest
from test_readings import MODEL

from checker.cli.main import main
from checker.engine.checking import explore_system
from checker.engine.explore import explore
from checker.engine.monitors import FCFSPerActor
from checker.engine.scheduling import schedule_monitor
from checker.loading import UserError
from checker.traces.check import check_trace, load_checked
from checker.traces.reading import Event, Trace
from semantics.bigactors.executions import BigActorSystem
from semantics.bigactors.system import System
from specs.language import load_spec, read_spec

ROOT = Path(__file__).resolve().parent.parent
SPECS = ROOT / "tests" / "specs"
EVERY_RULE = load_spec(str(SPECS / "every_rule.bas"))
RACE_ONCE = load_spec(str(SPECS / "race_once.bas"))
OIL_SPILL = load_spec(str(ROOT / "paper_examples" / "ex5_4_oil_spill.bas"))
FEEDBACK = load_spec(str(ROOT / "paper_examples" / "fig5_10_feedback.bas"))
ORIGINAL = [json.loads(line) for line in (SPECS / "traces" / "every_rule.jsonl").read_text().splitlines()[1:]]
"""The events of tests/specs/traces/every_rule.jsonl; the event of seq k is ORIGINAL[k - 1]
and on line k + 1 of a trace with a header."""


def check(system: System, events: list[dict], **kw):
    """Check ``events`` as a complete trace, numbered from line 2 (after a header)."""
    trace = Trace(
        "<t>", {"semantics": system.semantics, "complete": True}, [Event(k, e) for k, e in enumerate(events, 2)]
    )
    return check_trace(system, trace, **kw)


def changed(seq: int, **fields) -> dict:
    """The event of every_rule.jsonl with the given seq, these fields changed."""
    return {**ORIGINAL[seq - 1], **fields}


def write(path: Path, lines: list[dict]) -> str:
    path.write_text("".join(json.dumps(line) + "\n" for line in lines), encoding="utf-8")
    return str(path)


# -- input errors ---------------------------------------------------------------------


def test_a_value_with_an_undeclared_control_is_an_input_error():
    """A value is read with the model's signature: a control the model does not
    declare (Smrt) is an input error naming line and control, not a rejection."""
    events = [*ORIGINAL[:3], changed(4, value={"bigraph": "sp:Smrt[e].$0"}), *ORIGINAL[4:]]
    with pytest.raises(
        ValueError, match=r"^line 5: value is not a value: <trace value>:1:1: control Smrt is not declared"
    ):
        check(EVERY_RULE, events)


def test_a_query_that_does_not_parse_is_an_input_error_with_its_line():
    """An ⟨obs⟩ whose query does not parse is an input error giving its line and what
    the parser expected."""
    with pytest.raises(ValueError, match=r"^line 4: query: unexpected end of input; expected 'HOST', 'PARENT'"):
        check(EVERY_RULE, [*ORIGINAL[:2], changed(3, query="CHILDREN(")])


def test_a_logical_space_query_that_does_not_parse_is_an_input_error():
    """The same for a logical-space ⟨req_obs⟩: an input error at its line."""
    with pytest.raises(ValueError, match=r"^line 2: query: unexpected end of input"):
        check(FEEDBACK, [{"rule": "req_obs", "actor": "controller", "query": "CHILDREN("}])


def test_check_trace_reports_an_unreadable_query_as_an_input_error(tmp_path):
    """check-trace exits 2 on an unreadable query, printing the file, the line and
    what the parser expected."""
    path = write(
        tmp_path / "q.jsonl", [ORIGINAL[0], ORIGINAL[1], {"rule": "obs", "actor": "app", "query": "CHILDREN("}]
    )
    err = io.StringIO()
    status = main(["check-trace", str(SPECS / "every_rule.bas"), path], stdout=io.StringIO(), stderr=err)
    assert status == 2
    assert err.getvalue().startswith(f"bigactor: {path}: line 3: query: unexpected end of input; expected 'HOST'")


def test_load_checked_names_the_file_of_an_input_error(tmp_path):
    """Loading a trace (REPL load) reports an unreadable query as a UserError with the
    file and line."""
    path = write(
        tmp_path / "q.jsonl", [ORIGINAL[0], ORIGINAL[1], {"rule": "obs", "actor": "app", "query": "CHILDREN("}]
    )
    with pytest.raises(UserError) as e:
        load_checked(EVERY_RULE, path)
    assert str(e.value).startswith(f"{path}: line 3: query: unexpected end of input")


def test_load_checked_refuses_a_trace_of_another_semantics(tmp_path):
    """Loading a logical-space trace against a bigActor spec is refused, saying both
    semantics."""
    header = {"format": "bigactor-trace", "version": 1, "semantics": "logical-space"}
    path = write(tmp_path / "ls.jsonl", [header, {"rule": "fun"}])
    with pytest.raises(UserError) as e:
        load_checked(RACE_ONCE, path)
    assert str(e.value) == f"{path} is a logical-space trace; this spec has bigactor semantics"


# -- verdicts that hang on one field ----------------------------------------------------


@pytest.mark.parametrize("field", ["XXactorXX", "ACTOR"])
def test_a_field_the_format_does_not_define_is_kept_but_not_read(field):
    """An unknown field is neither the event's actor nor an error: a ⟨fun⟩ without
    'actor' is social's, and one naming social stays social's whatever the field says."""
    alone = check(EVERY_RULE, [{"rule": "fun", field: "x"}])
    assert alone.verdict == "accepted" and [s.label for s in alone.derivation] == ["⟨fun : social⟩"]
    assert check(EVERY_RULE, [{"rule": "fun", "actor": "social", field: "app"}]).verdict == "accepted"


def test_an_env_event_is_the_environment_s_whatever_actor_it_names():
    """An ⟨env⟩ event given an 'actor' field (not in the format) is not thereby any
    actor's: no environment step is the actor spill's, so the trace is rejected."""
    assert check(OIL_SPILL, [{"rule": "env", "event": "spill", "actor": "spill"}]).verdict == "rejected"


def test_a_match_field_on_a_req_ctr_is_not_read():
    """'match' is not a field of ⟨req_ctr⟩: kept, it does not stop the event being
    accepted."""
    verdict = check(OIL_SPILL, [{"rule": "req_ctr", "actor": "uav", "match": 0}])
    assert verdict.verdict == "accepted"
    assert [s.label for s in verdict.derivation] == ["⟨req_ctr : uav, control(MOVE_HOST_TO(searchArea0))⟩"]


def test_a_ctr_match_may_list_the_redex_nodes():
    """A ⟨ctr⟩'s match given as the nodes of the redex is accepted when they are the
    step's, in any order; other nodes are rejected, the reason naming both sets."""
    right = check(EVERY_RULE, [*ORIGINAL[:5], changed(6, match=["street3", "sp", "street2"])])
    assert right.verdict == "accepted"
    wrong = check(EVERY_RULE, [*ORIGINAL[:5], changed(6, match=["b", "a"])])
    assert wrong.verdict == "rejected" and wrong.rejected_at.data["seq"] == 6
    assert wrong.reasons[0].endswith("the event's redex is at a, b, this step's at sp, street2, street3")


def test_a_send_is_matched_with_its_value_evaluated():
    """A runtime may log a ⟨req⟩ of send with the value it sends: it is the program's
    send(social, view)."""
    events = [*ORIGINAL[:15], changed(16, cmd="send(social, sp:Smart[e].$0)")]
    assert check(EVERY_RULE, events).verdict == "accepted"


def test_a_request_differing_in_its_argument_names_both():
    """A wrong control request is rejected saying what the event and the program ask,
    without repeating the program's request when its arguments evaluate to itself."""
    verdict = check(EVERY_RULE, [*ORIGINAL[:4], changed(5, cmd="control(MOVE_HOST_TO(street4))")])
    assert verdict.verdict == "rejected"
    assert verdict.reasons[0].endswith(
        "but the event requests control(MOVE_HOST_TO(street4)); app requests control(MOVE_HOST_TO(street3))"
    )


def test_a_wrong_host_in_a_state_names_both_hosts():
    """A state placing app elsewhere is rejected, naming its host and the semantics'."""
    verdict = check(EVERY_RULE, [{"rule": "fun", "actor": "social", "state": {"hosts": {"app": "street0"}}}])
    assert verdict.reasons[0] == "⟨fun : social⟩ happens, but the state has app at street0, the semantics at sp"


def test_two_ways_to_one_configuration_keep_the_first(tmp_path):
    """Two events both reached by either actor going first: the derivation shown is the
    first found, in actor order."""
    verdict = check(RACE_ONCE, [{"rule": "fun"}, {"rule": "fun"}])
    assert [s.label for s in verdict.derivation] == ["⟨fun : grabber0⟩", "⟨fun : grabber1⟩"]
    spec = tmp_path / "three.bas"
    spec.write_text(
        f'system three;\nmodel "{ROOT / "paper_examples" / "fig2_3_city.bgm"}";\n'
        + "".join(f"bigactor {a} hosted_at sp {{ x = 1; }}\n" for a in "abc"),
        encoding="utf-8",
    )
    verdict = check(load_spec(str(spec)), [{"rule": "fun"}, {"rule": "fun"}])
    assert [s.label for s in verdict.derivation] == ["⟨fun : a⟩", "⟨fun : b⟩"]


def test_load_checked_inserts_at_most_two_steps(tmp_path):
    """Loading a partial trace inserts at most two unlogged steps before an event: a
    ⟨req⟩ needing three (rcv, fun, fun) is rejected at its line."""
    header = {"format": "bigactor-trace", "version": 1, "semantics": "bigactor", "complete": False}
    path = write(
        tmp_path / "p.jsonl", [header, {"rule": "obs", "actor": "grabber0"}, {"rule": "req", "actor": "grabber0"}]
    )
    verdict = load_checked(RACE_ONCE, path)
    assert verdict.verdict == "rejected" and verdict.rejected_at.line == 3 and verdict.explained == 1


# -- rejection reasons ---------------------------------------------------------------------


def test_a_rejection_lists_every_candidate_s_refusals():
    """With two candidate configurations, the reasons of an impossible ⟨rcv⟩ cover
    both: each candidate's refusals are listed."""
    lines = (SPECS / "traces" / "two_candidates.jsonl").read_text().splitlines()[1:5]
    verdict = check(RACE_ONCE, [*map(json.loads, lines), {"rule": "rcv"}])
    assert verdict.verdict == "rejected"
    waits = [r for r in verdict.reasons if " waits: " in r]
    assert [r.split(":")[0] for r in waits] == ["candidate 1"] * 2 + ["candidate 2"] * 2
    assert sum(r.split(": ", 1)[1].startswith("enabled here: ") for r in verdict.reasons) == 2


def test_a_step_for_an_actor_that_has_ended():
    """A ⟨fun⟩ for app.1 once it has ended (its send still pending) is no step at all."""
    verdict = check(EVERY_RULE, [*ORIGINAL[:12], {"rule": "fun", "actor": "app.1"}])
    assert verdict.verdict == "rejected"
    assert verdict.reasons[0] == "no ⟨fun⟩ step is possible"


def test_a_step_for_an_actor_at_its_end_says_its_next_command_is_nil():
    """A ⟨fun⟩ for app.1 at the end of its program: its next command is nil."""
    verdict = check(EVERY_RULE, [*ORIGINAL[:11], {"rule": "fun", "actor": "app.1"}])
    assert "app.1's next command is nil, which is not a ⟨fun⟩ step" in verdict.reasons


def test_an_impossible_rule_says_so_and_what_is_enabled():
    """A ⟨new⟩ no one can do: 'no ⟨new⟩ step is possible', then what is enabled."""
    verdict = check(EVERY_RULE, [{"rule": "new"}])
    assert verdict.reasons[0] == "no ⟨new⟩ step is possible"
    assert verdict.reasons[-1].startswith("enabled here: ")


def test_after_everything_ended_nothing_is_enabled():
    """An event after every actor has ended: 'enabled here: nothing'."""
    verdict = check(EVERY_RULE, [*ORIGINAL, {"rule": "fun"}])
    assert verdict.verdict == "rejected" and verdict.reasons[-1] == "enabled here: nothing"


# -- no-backchannel and progress -------------------------------------------------------------

NIL_BACKCHANNEL = """
system nilbc;
model {
  %active Room : 0; %active Bot : 1; %name w; %name lan;
  r1:Room.(b1:Bot[w] | b2:Bot[lan]);
}
bigactor a hosted_at b1 { x = 1; }
bigactor b hosted_at b2 { observe(HOSTED_AT(CHILDREN(PARENT(HOST)))); ready(x); }
"""

OWN_MIGRATION = """
system selfview;
model {
  %active Room : 0; %active Bot : 1; %name w; %name lan;
  r0:Room.b0:Bot[w] | r1:Room.(b1:Bot[w] | b2:Bot[lan]);
}
bigactor a hosted_at b0 { migrate(b1); observe(CHILDREN(PARENT(HOST))); ready(x); }
"""


def no_backchannel(text: str, name: str, backchannel: str = "bigraph"):
    (verdict,) = explore_system(read_spec(text + f"\nreading backchannel = {backchannel};", name), ["no-backchannel"])[
        1
    ]
    return verdict


def test_an_ending_actor_changes_what_hosted_at_observes():
    """a's ⟨nil⟩ removes it from what HOSTED_AT sees: b's later observation changes — a
    back-channel the check reports with the step and the query when the hosting counts
    (``backchannel = observed``); as §3.5 words it, no bigraph was modified."""
    assert no_backchannel(NIL_BACKCHANNEL, "nilbc.bas").verdict == "holds"
    verdict = no_backchannel(NIL_BACKCHANNEL, "nilbc.bas", "observed")
    assert verdict.verdict == "violated"
    assert "⟨nil : a⟩ changes what b observes with HOSTED_AT(CHILDREN(PARENT(HOST)))" in verdict.reason


def test_an_actor_changing_its_own_view_is_no_backchannel():
    """A bigActor migrating and then observing its new surroundings is not a
    back-channel to itself."""
    assert no_backchannel(OWN_MIGRATION, "selfview.bas", "observed").verdict == "holds"


def test_a_counterexample_path_starts_at_the_initial_configuration():
    """The execution to a state starts at the system's initial configuration."""
    system = read_spec(OWN_MIGRATION, "selfview.bas")
    space = explore(BigActorSystem(system))
    assert space.path(space.states - 1).start == system.initial()


STUCK = MODEL + "bigactor a hosted_at b0 { control(GO(r9)); observe(HOST); ready(x); }\n"
"""test_readings.py's rooms and bots, with a bigActor that asks to go to a room not there."""


def test_a_schedule_that_allows_nothing_is_named_in_the_progress_reason():
    """When the schedule forbids every enabled step, the progress reason names the
    schedule (or schedules) that did."""
    system = read_spec(STUCK, "readings.bas")
    (found,) = explore_system(system, ["progress"], schedule="fcfs")[1]
    assert "the schedule (fcfs) allows none of the 1 steps enabled here" in found.reason
    space = explore(
        BigActorSystem(system), restrict=[schedule_monitor("fcfs"), FCFSPerActor()], goals=frozenset({"progress"})
    )
    assert "the schedule (fcfs, fcfs-actor) allows none" in space.violations["progress"].reason


# -- the replay's bounds and side effects --------------------------------------------


def test_the_time_bound_reaches_the_replay():
    """``timeout`` bounds the replay itself: 3000 steps of a grabber that loops for ever
    (Fig 3.20's thm3_2_feedback) are accepted, and with a bound of 0.05 s the replay
    ends ``unknown``, stopped by it, with the events explained so far."""
    from checker.engine.scheduling import SeededScheduler
    from checker.engine.simulate import simulate

    looping = load_spec(str(ROOT / "paper_examples" / "thm3_2_feedback.bas"))
    run = simulate(BigActorSystem(looping), SeededScheduler(looping, 0, "any").choose, max_steps=3000)
    events = [t.event for t in run.path]
    assert check(looping, events).verdict == "accepted"
    bounded = check(looping, events, timeout=0.05)
    assert bounded.verdict == "unknown" and bounded.stop == "the time bound of 0.05 s"
    assert 0 < bounded.explained < len(events)


@pytest.mark.parametrize("frozen_before", [False, True])
def test_the_replay_leaves_the_collector_as_it_found_it(frozen_before):
    """The replay freezes the objects alive when it starts (so the collector does not
    walk them at every collection) and unfreezes them after — unless the caller had
    frozen some already: those it leaves frozen."""
    import gc

    if frozen_before:
        gc.freeze()
    try:
        check(EVERY_RULE, ORIGINAL[:3])
        # (a frozen object that dies leaves the count: it is not a constant)
        assert (gc.get_freeze_count() > 0) == frozen_before
    finally:
        gc.unfreeze()
