"""Chapter 3 of the thesis, example by example, as executions of the specs in this
folder: what the thesis says, asserted."""

from __future__ import annotations

from pathlib import Path

from conftest import eager, paper_model, paper_system, replay
from semantics.bigactors.configuration import ActorConfiguration, Configuration
from semantics.bigactors.executions import actor_trace, explain, project_actors, project_bigraphs, successors
from semantics.bigactors.values import ListV, MapV, NodeName
from semantics.bigraphs.bigraph import Region
from semantics.bigraphs.terms import parse_term


def env(c: Configuration, actor: str) -> dict:
    return c.actor(actor).environment


# ---- Example 3.1 (Figs 3.1-3.3) ----


def test_example_3_1_the_robots_gather_in_room0():
    system = paper_system("ex3_1_robots.bas")
    execution = replay(
        system,
        [
            "⟨req : a0, observe",
            "⟨obs : a0",
            "⟨rcv : a0",
            "⟨req : a0, send",
            "⟨snd : a0",
            "⟨new : a0, a0.1",
            "⟨req : a0.1, migrate",
            "⟨mgrt : a0.1, robot2",
            "⟨req : a0.1, control",
            "⟨ctr : a0.1",
            "⟨rcv : a1",
            "⟨req : a1, control",
            "⟨ctr : a1",
            "⟨nil : a0⟩",
            "⟨nil : a0.1⟩",
            "⟨nil : a1⟩",
        ],
    )
    end = execution.last
    assert end.is_terminal() and not end.actors
    assert {end.bigraph.parent(r) for r in ("robot0", "robot1", "robot2")} == {"room0"}
    # a2 (here a0.1, D9) was created at robot0 and migrated to robot2 (Fig 3.3)
    assert execution.steps[5].target.host("a0.1") == "robot0"
    assert execution.steps[7].target.host("a0.1") == "robot2"


# ---- Example 3.2 (Figs 3.7, 3.8): the actor semantics ----


def test_example_3_2_the_actor_trace_of_fig_3_8():
    system = paper_system("ex3_2_app_social.bas")
    assert system.semantics == "actor" and isinstance(system.initial(), ActorConfiguration)
    execution = replay(system, ["⟨snd : app", "⟨nil : app⟩", "⟨rcv : social", "⟨fun : social⟩", "⟨nil : social⟩"])
    assert [str(l) for l in execution.labels] == [
        '⟨snd : app, ⟨social ⇐ ("Nina", "Feeling good")⟩⟩',
        "⟨nil : app⟩",
        '⟨rcv : social, ⟨social ⇐ ("Nina", "Feeling good")⟩⟩',
        "⟨fun : social⟩",
        "⟨nil : social⟩",
    ]
    before_nil = execution.configurations[-2]
    assert env(before_nil, "social")["statusMap"] == MapV.of([("Miles", "Kind of Blue"), ("Nina", "Feeling good")])
    assert execution.last.is_terminal() and not execution.last.actors and not execution.last.messages


# ---- Example 3.4 (Fig 3.10) ----


def test_example_3_4_app_moves_connects_then_sends():
    system = paper_system("ex3_4_app_social.bas")
    execution = replay(
        system,
        [
            "⟨req : app, observe",
            "⟨obs : app",
            "⟨rcv : app",
            "⟨fun : app⟩",  # srv not linked: move, connect
            "⟨req : app, control(MOVE",
            "⟨ctr : app",
            "⟨req : app, control(CONNECT",
            "⟨ctr : app",
            "⟨req : app, observe",
            "⟨obs : app",
            "⟨rcv : app",
            "⟨fun : app⟩",  # now srv is linked: send
            "⟨req : app, send",
            "⟨snd : app",
            "⟨rcv : social",
            "⟨fun : social⟩",
        ],
    )
    first, second = [t for t in execution.steps if t.label.rule == "obs"]
    assert first.message.value.regions == 0  # LINKED_TO(HOST) at street2: nothing shares sp's link
    assert "srv" in second.message.value  # after CONNECT_HOST_TO(wlan0)
    assert env(execution.last, "social")["statusMap"].get("Nina") == "Feeling good"
    assert str(execution.steps[-3].label) == '⟨snd : app, ⟨social ⇐ ("Nina", "Feeling good")⟩⟩'


# ---- Example 3.5 (Figs 3.14-3.17), Examples 3.6 and 3.7 ----

FIG_3_16 = [
    "⟨req : app2, control(MOVE_HOST_TO(street1))⟩",
    "⟨ctr : app2, MOVE_HOST_TO(street1)⟩",
    "⟨req : app2, observe(CHILDREN(PARENT(HOST)))⟩",
    "⟨obs : app2, CHILDREN(PARENT(HOST)), build2:Building.$0 | build3:Building.$1 | sp:Smart[e].$2⟩",
    "⟨rcv : app2, ⟨app2 ⇐ build2:Building.$0 | build3:Building.$1 | sp:Smart[e].$2⟩⟩",
    "⟨req : app2, control(MOVE_HOST_TO(street3))⟩",
    "⟨ctr : app2, MOVE_HOST_TO(street3)⟩",
    "⟨req : app2, control(CONNECT_HOST_TO(wlan0))⟩",
    "⟨ctr : app2, CONNECT_HOST_TO(wlan0)⟩",
    "⟨req : app2, send(social2, photo)⟩",
    "⟨snd : app2, ⟨social2 ⇐ build2:Building.$0 | build3:Building.$1 | sp:Smart[e].$2⟩⟩",
    "⟨rcv : social2, ⟨social2 ⇐ build2:Building.$0 | build3:Building.$1 | sp:Smart[e].$2⟩⟩",
    "⟨fun : social2⟩",
    "⟨nil : app2⟩",
    "⟨nil : social2⟩",
]


def test_fig_3_16_is_an_execution_of_example_3_5():
    system = paper_system("ex3_5_app2_social2.bas")
    execution = replay(system, FIG_3_16)
    assert [str(l) for l in execution.labels] == FIG_3_16  # the exact 15 labels
    configurations = execution.configurations
    # 0: app2 at sp, social2 at srv, μ = η = ∅, B0
    assert dict(configurations[0].hosts) == {"app2": "sp", "social2": "srv"}
    # 1: the request is in η; 2: served, B1
    assert [str(r) for r in configurations[1].requests] == ["(app2, control(MOVE_HOST_TO(street1)))"]
    assert configurations[2].bigraph.parent("sp") == "street1" and not configurations[2].requests
    # 4: the observation is a message to app2; 5: bound to photo
    assert [m.to for m in configurations[4].messages] == ["app2"]
    photo = env(configurations[5], "app2")["photo"]
    assert set(photo.nodes) == {"build2", "build3", "sp"}
    # 12: social2 has it; 15: ⟨∅ | host | ∅ | ∅ | B3⟩
    assert env(configurations[12], "social2")["photo"] == photo
    assert env(configurations[13], "social2")["log"] == ListV((photo,))
    end = configurations[15]
    assert not end.actors and not end.messages and not end.requests and end.is_terminal()


def test_example_3_6_the_bigraph_projection_is_fig_2_7(city_model):
    execution = replay(paper_system("ex3_5_app2_social2.bas"), FIG_3_16)
    bigraphs, reactions = project_bigraphs(execution)
    assert reactions == ["MOVE_HOST_TO(street1)", "MOVE_HOST_TO(street3)", "CONNECT_HOST_TO(wlan0)"]
    from test_chapter2 import B1, B2, B3

    K = city_model.signature
    assert bigraphs == [city_model.agent, parse_term(B1, K), parse_term(B2, K), parse_term(B3, K)]


def test_example_3_7_the_actor_projection_has_five_labels():
    execution = replay(paper_system("ex3_5_app2_social2.bas"), FIG_3_16)
    assert [(l.rule, l.actor) for l in project_actors(execution)] == [
        ("snd", "app2"),
        ("rcv", "social2"),
        ("fun", "social2"),
        ("nil", "app2"),
        ("nil", "social2"),
    ]


def test_example_3_7_the_actor_trace_is_of_actor_configurations_without_observations():
    """Eq 3.7: project_Act maps c_i to the actor configurations c_i^a = ⟨α | μ⟩, the
    observation messages left out: after ⟨obs : app2⟩ μ holds app2's observation, its
    actor projection does not; the send's message is there until social2 takes it."""
    execution = replay(paper_system("ex3_5_app2_social2.bas"), FIG_3_16)
    trace = actor_trace(execution)
    assert all(isinstance(c, ActorConfiguration) for c in trace.configurations)
    assert len(trace.configurations) == 6 and trace.start.messages == ()
    observed = next(k for k, t in enumerate(execution.steps, 1) if t.rule == "obs")
    assert execution.configurations[observed].messages and all(not c.messages for c in trace.configurations[:1])
    assert [str(m) for m in trace.configurations[1].messages] == [str(execution.steps[-5].message)]
    assert trace.configurations[-1] == ActorConfiguration.of({})


# ---- Examples 3.10 and 3.11: unsafe configurations ----


def test_example_3_10_the_grabber_reaches_an_unsafe_configuration():
    system = paper_system("ex3_10_grabber.bas")
    execution = replay(
        system, ["⟨req : grabberBA, control(GRAB(t0))", "⟨ctr : grabberBA", "⟨req : grabberBA, control(GRAB(t1))"]
    )
    waiting = execution.last
    assert [str(r) for r in waiting.requests] == ["(grabberBA, control(GRAB(t1)))"]
    (why,) = [r for r in explain(system, waiting) if r.rule == "ctr"]
    assert (
        why.premise == "u = GRAB(t1) is a rule R → R'" and "t is t1, which is not a node of the bigraph" in why.reason
    )
    # once grabberBA has ended, nothing can move and the configuration is not terminal
    stuck = replay(system, [*(str(l) for l in execution.labels), "⟨nil : grabberBA⟩"]).last
    assert not successors(system, stuck) and not stuck.is_terminal()


def test_example_3_11_the_grabbers_race_for_t1():
    system = paper_system("ex3_11_grabbers.bas")
    execution = replay(
        system,
        [
            "⟨req : grabberBA0, control(GRAB(t0))",
            "⟨ctr : grabberBA0",
            "⟨req : grabberBA1, control(GRAB(t1))",
            "⟨ctr : grabberBA1",
            "⟨req : grabberBA0, control(GRAB(t1))",
        ],
    )
    c = execution.last
    assert c.bigraph.parent("t0") == "bag0" and c.bigraph.parent("t1") == "bag1"
    (why,) = [r for r in explain(system, c) if r.actor == "grabberBA0"]
    assert why.premise == "B = C ∘ R ∘ d for R = bag0:Bag.$0 | t1:Token"
    assert why.reason == "bag0 is in room and t1 is in bag1: the redex puts them side by side"


# ---- Example 4.2 (§4.5) and Fig 4.26 ----


def test_example_4_2_the_oil_spill_mission():
    system = paper_system("ex4_2_oil_spill.bas")

    def done(c):
        log = c.actor("emsa").environment.get("log") if c.actor("emsa") else None
        sampled = c.bigraph.nodes_of_control("Sample")
        return bool(log and log.items) and sampled and c.bigraph.parent("auv0") == "vessel0"

    end = eager(system, until=done).last
    assert done(end)
    B = end.bigraph
    (sample,) = B.nodes_of_control("Sample")
    assert B.parent(sample) == "auv0"  # SAMPLE(auv0, spill0), then COLLECT(auv0)
    assert B.parent("uav0") == "spill0"  # the tracker followed the spill
    assert end.actor("emsa").environment["log"].items[0] == ListV((NodeName("tanker0"),))  # AIS report
    assert B.ports("uav0")[1] == B.ports("tanker0")[0]  # the environment's CONNECT_TO


def test_fig_4_26_broadcast_reaches_every_bigactor_linked_to_the_host():
    system = paper_system("fig4_26_broadcast.bas")
    end = eager(system).last
    received = {a: s.environment.get("m") for a, s in end.actors}
    assert received == {"l3": None}  # l1 and l2 got "gather" and ended; l3 is on another link
    assert end.actor("l3").next.var == "m" and not end.messages


def test_every_paper_example_reads():
    for name in [
        "ex3_1_robots.bas",
        "ex3_2_app_social.bas",
        "ex3_4_app_social.bas",
        "ex3_5_app2_social2.bas",
        "ex3_10_grabber.bas",
        "ex3_11_grabbers.bas",
        "ex4_2_oil_spill.bas",
        "fig4_26_broadcast.bas",
    ]:
        system = paper_system(name)
        assert successors(system, system.initial())


def test_models_of_the_examples_read(city_model):
    assert paper_model("fig3_1_robots.bgm").agent.parent("robot2") == "building1"
    assert isinstance(paper_model("fig3_20_tokens.bgm").agent.parent("room"), Region)


# ---- The same examples stepped by hand in the REPL (bigactor repl) ----


def repl_transcript(spec: str, script: str) -> tuple[int, str]:
    import io

    from checker.cli.main import main

    out = io.StringIO()
    status = main(["repl", f"paper_examples/{spec}"], stdout=out, stderr=out, stdin=io.StringIO(script))
    return status, out.getvalue()


def steps_taken(transcript: str) -> list[str]:
    """The labels of the steps the transcript reports, ``  #k: label``."""
    return [line.split(": ", 1)[1] for line in transcript.splitlines() if line.startswith("  #") and ": ⟨" in line]


def test_fig_3_16_is_stepped_in_the_repl_by_its_labels():
    script = "".join(f"step {label}\n" for label in FIG_3_16)
    status, out = repl_transcript("ex3_5_app2_social2.bas", script + "show actors\n")
    assert status == 0, out
    assert steps_taken(out) == FIG_3_16
    end = out.split("#15> show actors\n")[1]
    assert "terminal (Def 3.9)" in out.split("#15>")[0].splitlines()[-2] and "  none" in end
    # the labels may be cut short and written in ASCII
    short = "step req app2\nstep ctr app2\nstep req app2 observe\nstep <obs : app2\nstep rcv app2\n"
    status, out = repl_transcript("ex3_5_app2_social2.bas", short)
    assert status == 0 and steps_taken(out) == FIG_3_16[:5]


def test_example_3_11_back_and_another_branch_reach_the_unsafe_configuration():
    script = (Path(__file__).parent / "ex3_11_race.repl").read_text()
    status, out = repl_transcript("ex3_11_grabbers.bas", script)
    assert status == 0, out
    taken = steps_taken(out)
    # the first branch: grabberBA0 takes both tokens; the second starts at #2
    assert taken[3] == "⟨ctr : grabberBA0, GRAB(t1)⟩" and taken[4] == "⟨req : grabberBA1, control(GRAB(t1))⟩"
    assert "  #5: ⟨req : grabberBA1, control(GRAB(t1))⟩" in out
    assert "stuck: not terminal, and no rule applies (Def 3.10)" in out.split("#11> enabled")[1]
    # why on the request that waits names the token it wants and where it is
    why = out.split("#7> why 1\n")[1].splitlines()[0]
    assert "(grabberBA0, control(GRAB(t1))) waits" in why and "t1 is in bag1" in why
    # nothing visited is lost: the history holds both branches
    history = out.split("#11> history\n")[1]
    assert "├ #3 ⟨req : grabberBA0, control(GRAB(t1))⟩" in history and "└ #5 ⟨req : grabberBA1" in history


def test_example_3_10_why_names_the_missing_token():
    script = "step req grabberBA\nstep ctr grabberBA\nstep req grabberBA\nwhy 1\n"
    status, out = repl_transcript("ex3_10_grabber.bas", script)
    assert status == 0
    why = out.split("why 1\n")[1]
    assert "u = GRAB(t1) is a rule R → R'" in why and "t1, which is not a node of the bigraph" in why


def test_the_fig_3_16_trace_renders_as_a_page(tmp_path):
    """Fig 3.16's execution, saved from the REPL, drawn step by step (the page's labels
    are the figure's, and it has a picture of each of B0…B3's configurations)."""
    import io
    import json
    import re

    from checker.cli.main import main

    trace, page = tmp_path / "fig3_16.jsonl", tmp_path / "fig3_16.html"
    script = "".join(f"step {label}\n" for label in FIG_3_16) + f"save {trace}\n"
    assert repl_transcript("ex3_5_app2_social2.bas", script)[0] == 0
    assert (
        main(
            ["render", "paper_examples/ex3_5_app2_social2.bas", "--trace", str(trace), "-o", str(page)],
            stdout=io.StringIO(),
        )
        == 0
    )
    html = page.read_text()
    steps = json.loads(re.search(r"const steps = (.*);\n", html).group(1).replace("<\\/", "</"))
    assert [s["label"] for s in steps] == FIG_3_16
    assert html.count('<template id="picture-') == 16
    assert "B: relinked sp: [network] (was [e])" in steps[8]["diff"]  # ⟨ctr : app2, CONNECT_HOST_TO(wlan0)⟩
