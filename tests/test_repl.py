"""``bigactor repl``: the session tree, each command, scripted stdin, and the
interactive front end driven through prompt_toolkit's pipe input (completion, history)."""

from __future__ import annotations

import io
import json
import re
import threading
import time
from pathlib import Path

from hypothesis import given, settings
from hypothesis import strategies as st
from prompt_toolkit import PromptSession
from prompt_toolkit.completion import CompleteEvent
from prompt_toolkit.document import Document
from prompt_toolkit.history import InMemoryHistory
from prompt_toolkit.input import create_pipe_input
from prompt_toolkit.output import DummyOutput

from checker.cli.main import main
from checker.engine import scheduling
from checker.repl.commands import Repl
from checker.repl.session import Session
from checker.repl.shell import ReplCompleter, interactive
from semantics.bigactors.executions import successors
from specs.language import load_spec

APP = "paper_examples/ex3_5_app2_social2.bas"
GRABBERS = "paper_examples/ex3_11_grabbers.bas"


def transcript(spec: str, script: str) -> tuple[int, str]:
    out = io.StringIO()
    status = main(["repl", spec], stdout=out, stderr=out, stdin=io.StringIO(script))
    return status, out.getvalue()


def answer(out: str, command: str) -> str:
    """What the session printed for the first ``command`` of the transcript."""
    after = out.split(f"> {command}\n", 1)[1]
    return after.split("\n" + after.split("\n")[0][:0], 1)[0].split("> ", 1)[0].rsplit("\n", 1)[0]


def test_a_script_is_echoed_after_the_prompt_and_each_step_is_numbered():
    status, out = transcript(GRABBERS, "enabled\nstep 2\nstep ctr grabberBA1\n")
    assert status == 0
    lines = out.splitlines()
    assert lines[0] == f"ex3_11_grabbers (bigactor semantics, {GRABBERS})"
    assert "ex3_11_grabbers #0> enabled" in lines
    assert (
        "  1. ⟨req : grabberBA0, control(GRAB(t0))⟩" in lines and "  2. ⟨req : grabberBA1, control(GRAB(t1))⟩" in lines
    )
    assert "  #1: ⟨req : grabberBA1, control(GRAB(t1))⟩" in lines
    assert "ex3_11_grabbers #2> " in out or lines[-1] == "  2 transitions enabled"


def test_errors_are_one_line_and_the_session_goes_on():
    script = (
        "bogus\nstep 9\nstep 'unclosed\nstep req\nshow nothing\ngoto 7\nback\nforward\nrun\nrun 2 --seed x\nstep 1\n"
    )
    status, out = transcript(GRABBERS, script)
    assert status == 2
    errors = [line for line in out.splitlines() if line.startswith("error: ")]
    assert errors == [
        "error: bogus: no such command (help lists them)",
        "error: step 9: 2 transitions enabled (numbered from 1)",
        "error: cannot read the line: No closing quotation",
        "error: step req: 2 enabled transitions fit (1. ⟨req : grabberBA0, control(GRAB(t0))⟩; "
        "2. ⟨req : grabberBA1, control(GRAB(t1))⟩): say which by number",
        "error: show nothing: expected one of actors, mailbox, requests, bigraph, term",
        "error: #7: no such configuration (visited: #0 to #0)",
        "error: already at the initial configuration (#0)",
        "error: nothing to go forward to: no step has been taken from here",
        "error: run K [--seed S] [--schedule S]: K, the number of steps, is needed",
        "error: --seed x: expected a int",
    ]
    assert "  #1: ⟨req : grabberBA0, control(GRAB(t0))⟩" in out  # the last command still ran
    assert "Traceback" not in out


def test_a_bad_spec_is_one_line_and_exit_2():
    out = io.StringIO()
    assert main(["repl", "paper_examples/missing.bas"], stdout=out, stderr=out, stdin=io.StringIO("")) == 2
    assert out.getvalue() == "bigactor: paper_examples/missing.bas: no such file\n"


def test_the_session_is_a_tree_and_nothing_visited_is_lost():
    system = load_spec(GRABBERS)
    session = Session(system)
    first, second = session.enabled()
    a = session.take(first)
    session.back()
    b = session.take(second)
    assert (a.number, b.number) == (1, 2) and session.visits[0].children == [1, 2]
    session.back()
    assert session.take(first) is a  # the same instance leads to the same node
    session.back()
    assert session.forward() is a  # forward: where we last went from here
    assert session.goto(2).configuration == second.target
    assert [t.label for t in session.path()] == [second.label]


@settings(max_examples=25, deadline=None)
@given(st.lists(st.tuples(st.sampled_from(["step", "back", "goto"]), st.integers(0, 50)), max_size=30))
def test_every_node_is_where_its_path_from_the_start_leads(moves):
    """A law of the tree: replaying path(n) from c0 by the rules reaches node n."""
    system = load_spec(GRABBERS)
    session = Session(system)
    for move, k in moves:
        if move == "step" and session.enabled():
            session.take(session.enabled()[k % len(session.enabled())])
        elif move == "back":
            session.back(k % 3 + 1)
        elif move == "goto":
            session.goto(k % len(session.visits))
    for visit in session.visits:
        c = system.initial()
        for t in session.path(visit.number):
            assert t in successors(system, c)
            c = t.target
        assert c == visit.configuration


def test_history_draws_the_branches():
    status, out = transcript(GRABBERS, "step 1\nstep 1\nback\nstep 2\ngoto 1\nhistory\n")
    assert status == 0
    history = out.split("#1> history\n")[1].splitlines()
    assert history == [
        "   #0 start",
        " * #1 ⟨req : grabberBA0, control(GRAB(t0))⟩",
        "   ├ #2 ⟨req : grabberBA0, control(GRAB(t1))⟩",
        "   └ #3 ⟨req : grabberBA1, control(GRAB(t1))⟩",
    ]


def test_show_diff_query_and_matches():
    script = (
        "step req app2\nstep ctr app2\ndiff\nshow requests\nshow term\nquery app2 'CHILDREN(PARENT(HOST))'\n"
        "query app2 'PARENT(PARENT(PARENT(HOST)))'\nquery nowhere HOST\nmatches MOVE_HOST_TO(street3) at app2\n"
        "matches MOVE_HOST_TO(street3)\nmatches CONNECT_HOST_TO(wlan1) at app2\nmatches\n"
    )
    status, out = transcript(APP, script)
    assert status == 2
    assert "    η: − (app2, control(MOVE_HOST_TO(street1)))\n    B: moved sp into street1 (was in street2)\n" in out
    assert "requests (η, oldest first): none" in out
    assert "  build2:Building.$0 | build3:Building.$1 | sp:Smart[e].$2\n    : ⟨3, ∅⟩ → ⟨1, {e}⟩" in out
    assert "  undefined (D3): " in out
    assert "error: query: nowhere is neither a node of the bigraph nor a hosted bigActor" in out
    assert "  1. MOVE_HOST_TO(street3): Street=street1, sp=sp, street3=street3" in out and "local to app2" in out
    assert "error: MOVE_HOST_TO(street3) uses HOST: say where, e.g. matches MOVE_HOST_TO(street3) at app2" in out
    assert "  MOVE_HOST_TO(loc)" in out and "  CONNECT_HOST_TO(w)" in out


def test_diff_shows_variables_messages_and_hosts():
    steps = "step req app2\nstep ctr app2\nstep req app2\nstep obs app2\ndiff\nstep rcv app2\ndiff\n"
    status, out = transcript(APP, steps + "step req app2\nstep ctr app2\nstep req app2\nstep ctr app2\ndiff\n")
    assert status == 0
    photo = "build2:Building.$0 | build3:Building.$1 | sp:Smart[e].$2"
    assert f"    μ: + ⟨app2 ⇐ {photo}⟩\n    η: − (app2, observe(CHILDREN(PARENT(HOST))))\n" in out
    assert (
        f"    α: app2 next: control(MOVE_HOST_TO(street3)) (was ready(photo))\n    α: app2: photo = {photo} (new)\n"
        in out
    )
    assert f"    μ: − ⟨app2 ⇐ {photo}⟩\n" in out
    assert "    B: relinked sp: [network] (was [e])\n" in out  # CONNECT_HOST_TO(wlan0)


def test_why_on_a_request_that_can_be_served_and_on_a_waiting_actor():
    status, out = transcript(APP, "step req app2\nwhy 1\nwhy social2\nwhy app2\nwhy 5\nwhy nobody\n")
    assert status == 2
    assert "  (app2, control(MOVE_HOST_TO(street1))) can be served: 2. ⟨ctr : app2, MOVE_HOST_TO(street1)⟩" in out
    assert (
        "  ⟨rcv⟩ social2 at ready(photo) waits: “⟨social2 ⇐ v⟩ ∈ μ” does not hold — no message for social2 in μ" in out
    )
    assert (
        "  app2 does not wait: 1. ⟨req : app2, observe(CHILDREN(PARENT(HOST)))⟩, 2. ⟨ctr : app2, MOVE_HOST_TO(street1)⟩"
        in out
    )
    assert "error: why 5: 1 request pending (numbered from 1)" in out
    assert "error: why nobody: neither a bigActor nor a request number here" in out


def test_run_takes_the_steps_bigactor_run_takes_for_the_same_seed():
    out = io.StringIO()
    main(["run", "paper_examples/ex3_9_backchannel.bas", "--seed", "7", "--max-steps", "12"], stdout=out)
    expected = [line.split(". ", 1)[1] for line in out.getvalue().splitlines() if line[:1].isdigit()]
    status, got = transcript("paper_examples/ex3_9_backchannel.bas", "run 12 --seed 7\n")
    assert status == 0
    assert [line.split(": ", 1)[1] for line in got.splitlines() if line.startswith("  #")] == expected


def test_run_keeps_a_schedule_from_the_start(monkeypatch):
    status, out = transcript(GRABBERS, "step 1\nstep 2\nstep ctr grabberBA1\nrun 3 --schedule fcfs\n")
    assert status == 2
    assert (
        "error: cannot run with --schedule fcfs from here: step 3, ⟨ctr : grabberBA1, GRAB(t1)⟩, does not keep "
        "fcfs: ⟨ctr : grabberBA1, GRAB(t1)⟩ serves (grabberBA1, control(GRAB(t1))) before the older "
        "(grabberBA0, control(GRAB(t0))) (Def 3.4)"
    ) in out


def test_ctrl_c_interrupts_a_run_and_keeps_its_steps(monkeypatch):
    calls = []
    choose = scheduling.SeededScheduler.choose

    def interrupted(self, c, transitions):
        calls.append(c)
        if len(calls) == 3:
            raise KeyboardInterrupt
        return choose(self, c, transitions)

    monkeypatch.setattr(scheduling.SeededScheduler, "choose", interrupted)
    status, out = transcript(GRABBERS, "run 10\nshow requests\n")
    assert status == 0
    assert "  stopped by an interruption after 2 steps\n  2 steps taken;" in out and "#2> show requests" in out


def test_check_explores_from_where_the_session_stands():
    back = "paper_examples/ex3_9_backchannel.bas"
    status, out = transcript(back, "check\nstep 1\ncheck progress,no-backchannel --max-depth 3\ncheck liveness\n")
    assert status == 2
    assert f"explored {back} from #0 (bigactor, schedule any, breadth-first)" in out
    assert "progress: holds" in out
    assert f"explored {back} from #1" in out and "  incomplete: stopped at --max-depth 3" in out
    assert "error: liveness: unknown property (known: progress, terminates" in out
    status, out = transcript(APP, "check progress,feedback\n")
    assert "progress: violated" in out and "feedback: violated" in out and "shortest counterexample" in out


def test_save_writes_the_path_and_load_replays_it(tmp_path):
    saved = tmp_path / "path.jsonl"
    status, out = transcript(
        GRABBERS, f"step 1\nstep 2\nstep ctr grabberBA1\nsave {saved}\nback 3\nstep 2\nload {saved}\nhistory\n"
    )
    assert status == 0
    assert f"  wrote 3 events to {saved}" in out
    lines = [json.loads(line) for line in saved.read_text().splitlines()]
    assert lines[0]["format"] == "bigactor-trace" and [e["rule"] for e in lines[1:]] == ["req", "req", "ctr"]
    assert "accepted: 3 events explained" in out and "  at #3, 3 steps from the start" in out
    assert "#3> history" in out  # load went back through the nodes already visited
    # and the trace checker accepts what save wrote
    assert main(["check-trace", GRABBERS, str(saved)], stdout=io.StringIO()) == 0


def test_load_stops_at_the_first_event_that_does_not_apply(tmp_path):
    trace = tmp_path / "bad.jsonl"
    trace.write_text(
        '{"format": "bigactor-trace", "version": 1, "semantics": "bigactor", "spec": "x", "complete": true}\n'
        '{"seq": 1, "rule": "req", "actor": "grabberBA0", "cmd": "control(GRAB(t0))"}\n'
        '{"seq": 2, "rule": "ctr", "actor": "grabberBA0", "reaction": "GRAB(t1)"}\n'
    )
    status, out = transcript(GRABBERS, f"load {trace}\nshow requests\n")
    assert status == 2
    assert "rejected at line 3 (event 2 of 2)" in out
    assert "  at #1, 1 step from the start" in out
    assert f"error: {trace}: stopped at line 3, the first event that does not apply" in out
    status, out = transcript(GRABBERS, f"load {tmp_path / 'none.jsonl'}\n")
    assert f"error: {tmp_path / 'none.jsonl'}: no such file" in out


def test_help_lists_every_command_and_explains_one():
    status, out = transcript(GRABBERS, "help\nhelp step\n")
    assert status == 0
    for command in Repl.__dict__:
        if command.startswith("do_"):
            assert f"\n  {command[3:]}" in out
    assert "A label is written as enabled prints it" in out


def test_quit_ends_a_script():
    status, out = transcript(GRABBERS, "quit\nstep 1\n")
    assert status == 0 and "#1:" not in out


def completions(repl: Repl, text: str) -> list[str]:
    return [c.text for c in ReplCompleter(repl).get_completions(Document(text), CompleteEvent())]


def test_completion_offers_what_each_command_expects_there():
    repl = Repl(load_spec(APP), APP, io.StringIO())
    assert completions(repl, "st") == ["step"]
    assert completions(repl, "show ") == ["actors", "mailbox", "requests", "bigraph", "term", "--svg"]
    assert completions(repl, "step ") == ["1"]
    assert completions(repl, "why ") == ["app2", "social2"]
    assert "street1" in completions(repl, "query ") and "app2" in completions(repl, "query ")
    assert completions(repl, "query app2 CHILDREN(PA") == ["PARENT("]
    assert {"MOVE", "MOVE_HOST_TO", "CONNECT_HOST_TO"} <= set(completions(repl, "matches "))
    assert completions(repl, "matches MOVE_HOST_TO(stre") == [f"street{k}" for k in range(6)]
    assert completions(repl, "check fe") == ["feedback"]


def test_the_terminal_session_completes_and_recalls_commands():
    """prompt_toolkit's own input pipe: Tab completes, the up arrow recalls earlier lines."""
    out = io.StringIO()
    repl = Repl(load_spec(GRABBERS), GRABBERS, out)
    with create_pipe_input() as keys:
        session = PromptSession(
            input=keys,
            output=DummyOutput(),
            completer=ReplCompleter(repl),
            history=InMemoryHistory(),
            complete_while_typing=False,
        )

        def until(condition) -> None:
            deadline = time.monotonic() + 20
            while not condition():
                assert time.monotonic() < deadline, "the session did not get there"
                time.sleep(0.01)

        def typist() -> None:
            typed = session.default_buffer
            until(lambda: session.app.is_running)
            keys.send_text("ena\t")
            until(lambda: typed.text == "enabled")
            keys.send_text("\r")
            until(lambda: "2. ⟨req" in out.getvalue())
            keys.send_text("step 1\r")
            until(lambda: "#1:" in out.getvalue())
            keys.send_text("\x1b[A")
            until(lambda: typed.text == "step 1")
            keys.send_text("\x1b[A")
            until(lambda: typed.text == "enabled")
            keys.send_text("\r")
            until(lambda: "3. ⟨ctr" in out.getvalue())
            keys.send_text("\x03")  # Ctrl-C abandons the line, not the session
            keys.send_text("\x04")  # Ctrl-D leaves

        thread = threading.Thread(target=typist, daemon=True)
        thread.start()
        status = interactive(repl, session)
        thread.join(timeout=20)
    assert status == 0
    assert out.getvalue().count("1. ⟨req : grabberBA0, control(GRAB(t0))⟩") == 1
    assert "  3. ⟨ctr : grabberBA0, GRAB(t0)⟩" in out.getvalue() and repl.session.here == 1


def test_the_readme_transcript_is_what_the_session_prints(tmp_path, monkeypatch):
    """Docs that match behaviour: every line of the README's session comes out of it, in
    order (the README cuts one stretch short with …; timings differ)."""
    root = Path(__file__).resolve().parents[1]
    command = "$ bigactor repl paper_examples/ex3_11_grabbers.bas < paper_examples/ex3_11_tour.repl\n"
    block = (root / "README.md").read_text().split(command)[1].split("\n\n")[0]
    expected = [line[4:] for line in block.splitlines() if line.strip() != "…"]
    (tmp_path / "paper_examples").symlink_to(root / "paper_examples")
    monkeypatch.chdir(tmp_path)
    script = (root / "paper_examples" / "ex3_11_tour.repl").read_text()
    status, out = transcript("paper_examples/ex3_11_grabbers.bas", script)
    assert status == 0 and (tmp_path / "race.jsonl").exists()

    def timeless(line: str) -> str:
        return re.sub(r"\d[\d.,]* s \([\d,]+ states/s\)", "T", line)

    got = iter(timeless(line) for line in out.splitlines())
    for line in expected:
        assert any(timeless(line) == other for other in got), f"not printed (in this order): {line}"


def test_a_missing_script_is_an_input_error_before_anything_is_printed():
    out, err = io.StringIO(), io.StringIO()
    assert main(["repl", GRABBERS, "--script", "nowhere.repl"], stdout=out, stderr=err, stdin=io.StringIO("")) == 2
    assert out.getvalue() == "" and err.getvalue() == "bigactor: nowhere.repl: no such file\n"


def test_matches_names_an_unnamed_port_by_its_node():
    """Issue 18: the reader's name for a port the redex leaves unnamed (``_sp_0``) is not
    shown; the node and its port are."""
    out = io.StringIO()
    main(
        ["repl", "paper_examples/ex3_5_app2_social2.bas"],
        stdout=out,
        stdin=io.StringIO("matches MOVE_HOST_TO(street1) at app2\n"),
    )
    assert "links sp[0]=e, r=road" in out.getvalue() and "_sp_0" not in out.getvalue()


def test_two_identical_pending_sends_are_both_explained(tmp_path):
    """Issue 18: with two equal sends pending, why N says how each can be served, and a
    stuck configuration's summary names the send that waits."""
    spec = tmp_path / "two_sends.bas"
    body = 'model "{model}";\nbigactor a hosted_at sp {{ send(b, 1); send(b, 1); }}\nbigactor b hosted_at {host} {{ ready(x); }}\n'
    model = Path(__file__).resolve().parent.parent / "paper_examples" / "fig2_3_city.bgm"
    spec.write_text(body.format(model=model, host="sp"))
    out = io.StringIO()
    main(["repl", str(spec)], stdout=out, stdin=io.StringIO("step req a\nstep req a\nwhy 1\nwhy 2\n"))
    assert "(a, send(b, 1)) can be served: 2. ⟨snd : a, ⟨b ⇐ 1⟩⟩" in out.getvalue()
    assert "(a, send(b, 1)) can be served: 3. ⟨snd : a, ⟨b ⇐ 1⟩⟩" in out.getvalue()
    spec.write_text(body.format(model=model, host="srv"))  # no link between sp and srv: both wait
    out = io.StringIO()
    assert main(["explore", str(spec)], stdout=out) == 1
    assert "⟨snd⟩ (a, send(b, 1)) waits: “host(a) and host(b) share a link or are equal”" in out.getvalue()
