"""The nine rules of Fig 3.13, one by one: each premise true and false, with what the
explanation says, and the decisions D5–D9."""

from __future__ import annotations

import os
import subprocess
import sys

from semantics.bigactors.executions import explain, is_safe, successors
from semantics.bigactors.values import ActorName, ListV
from specs.language import read_spec

MODEL = """model {
  %active Room : 0; %active Bot : 1; %active Box : 0; %name w; %name lan;
  %rule GO(r) HOST.$0 || r.$1 -> nil || r.(HOST.$0 | $1);
  %rule PACK HOST.$0 | Box -> HOST.($0 | Box);
  r0:Room.(b0:Bot[w] | Box | Box) | r1:Room.(b1:Bot[w] | b2:Bot[lan]);
}
"""


def system(body: str, extra: str = ""):
    return read_spec(MODEL + extra + body, "t.bas")


def step(s, c, prefix: str):
    """The first enabled transition whose label starts with ``prefix``."""
    return next(t for t in successors(s, c) if str(t.label).startswith(prefix)).target


def run(s, *prefixes):
    c = s.initial()
    for p in prefixes:
        c = step(s, c, p)
    return c


def labels(s, c) -> list[str]:
    return [str(t.label) for t in successors(s, c)]


def why(s, c) -> list[str]:
    return [f"{r.premise} | {r.reason}" for r in explain(s, c)]


def test_nil_removes_the_actor_and_keeps_its_host():
    """Fig 3.13: ⟨nil, a⟩ ⟨α, [E ⊢ nil]_a | host | μ | η | B⟩ → ⟨α | host | μ | η | B⟩ —
    a leaves α, host is written unchanged.  The reading nil = drop-host (the former D5)
    removes a from host too."""
    s = system("bigactor a hosted_at b0 { nil; } bigactor b hosted_at b1 { ready(x); }")
    assert labels(s, s.initial()) == ["⟨nil : a⟩"]
    c = run(s, "⟨nil : a⟩")
    assert c.actor("a") is None and c.host("a") == "b0" and c.is_terminal()
    s = system("bigactor a hosted_at b0 { nil; } bigactor b hosted_at b1 { ready(x); }", "reading nil = drop-host;\n")
    c = run(s, "⟨nil : a⟩")
    assert c.actor("a") is None and c.host("a") is None and c.is_terminal()


def test_fun_is_one_host_language_step():
    s = system("bigactor a hosted_at b0 with n = 0 { while n < 2 { n = n + 1; } print(n); }")
    c = run(s, "⟨fun : a⟩", "⟨fun : a⟩", "⟨fun : a⟩", "⟨fun : a⟩", "⟨fun : a⟩")
    assert c.actor("a").environment["n"] == 2 and str(c.actor("a").next) == "print(n)"
    (t,) = successors(s, c)
    assert t.output == "2"


def test_fun_waits_when_the_expression_has_no_value():
    s = system("bigactor a hosted_at b0 with l = [] { x = first(l); }")
    assert successors(s, s.initial()) == []
    assert why(s, s.initial()) == ["E →λ E' | first() of an empty collection, []"]
    assert not is_safe(s, s.initial())


def test_new_names_children_deterministically_d9_and_hosts_them_at_the_creator_d6():
    s = system(
        "bigactor a hosted_at b0 with v = 7 { x = new { nil; }; y = new { ready(m); } }".replace("; }; ", "; } ")
    )
    c = run(s, "⟨new : a, a.1⟩", "⟨new : a, a.2⟩")
    assert c.host("a.1") == c.host("a.2") == "b0"
    assert c.actor("a").environment["x"] == ActorName("a.1") and c.actor("a.2").environment["v"] == 7


def test_rcv_takes_any_message_addressed_to_the_actor():
    s = system("bigactor a hosted_at b0 { ready(x); } bigactor b hosted_at b0 { send(a, 1); send(a, 2); send(a, 1); }")
    c = run(s, "⟨req : b, send(a, 1)", "⟨req : b, send(a, 2)", "⟨req : b, send(a, 1)", "⟨snd", "⟨snd", "⟨snd")
    assert [str(m) for m in c.messages] == ["⟨a ⇐ 1⟩", "⟨a ⇐ 1⟩", "⟨a ⇐ 2⟩"]  # a multiset
    assert [l for l in labels(s, c) if "rcv" in l] == ["⟨rcv : a, ⟨a ⇐ 1⟩⟩", "⟨rcv : a, ⟨a ⇐ 2⟩⟩"]
    after = step(s, c, "⟨rcv : a, ⟨a ⇐ 1⟩⟩")
    assert [str(m) for m in after.messages] == ["⟨a ⇐ 1⟩", "⟨a ⇐ 2⟩"]


def test_req_appends_in_request_order():
    s = system("bigactor a hosted_at b0 { observe(HOST); control(GO(r1)); migrate(b1); send(a, 3); }")
    c = run(s, "⟨req", "⟨req", "⟨req", "⟨req")
    assert [str(r) for r in c.requests] == [
        "(a, observe(HOST))",
        "(a, control(GO(r1)))",
        "(a, migrate(b1))",
        "(a, send(a, 3))",
    ]


def test_obs_waits_on_an_undefined_query_d3_and_hosted_at_gives_actors():
    s = system(
        "bigactor a hosted_at b0 { observe(PARENT(PARENT(HOST))); observe(HOSTED_AT(LINKED_TO(HOST))); } "
        "bigactor b hosted_at b1 { ready(x); }"
    )
    c = run(s, "⟨req : a, observe(PARENT", "⟨req : a, observe(HOSTED")
    assert [l.split(",")[0] for l in labels(s, c) if "obs" in l] == ["⟨obs : a"]  # only the defined one
    assert "[[PARENT(PARENT(HOST))]] at b0 is defined (q ∈ Q) | PARENT(PARENT(HOST)) is undefined" in why(s, c)[0]
    c = step(s, c, "⟨obs : a, HOSTED_AT")
    assert c.messages[0].value == ListV((ActorName("b"),)) and len(c.requests) == 1  # the other stays (D8)


def test_ctr_binds_host_when_served_d7():
    s = system("bigactor a hosted_at b0 { control(PACK); migrate(b1); }")
    c = run(s, "⟨req : a, control(PACK)", "⟨req : a, migrate(b1)", "⟨mgrt : a, b1⟩")
    # HOST is b1 now, and nothing is beside b1 to pack
    assert labels(s, c) == ["⟨nil : a⟩"]
    assert why(s, c) == [
        f"B = C ∘ R ∘ d for R = Box | b1:Bot[_b1_0].$0 | the redex Box | b1:Bot[_b1_0].$0 does not occur in {c.bigraph}"
    ]


def test_ctr_each_occurrence_is_an_instance():
    s = system("bigactor a hosted_at b0 { control(PACK); }")
    c = run(s, "⟨req : a, control(PACK)")
    ctrs = [t for t in successors(s, c) if t.label.rule == "ctr"]
    assert [t.event["match"] for t in ctrs] == [0, 1] and ctrs[0].target == ctrs[1].target


def test_ctr_must_be_local_d4():
    s = system("bigactor a hosted_at b0 { control(GO(r1)); }", extra="locality PARENT(HOST);\n")
    c = run(s, "⟨req : a, control(GO(r1))")
    assert [l for l in labels(s, c) if "ctr" in l] == []
    assert why(s, c) == ["local(GO(r1)) at b0 | GO(r1) changes b0, but PARENT(HOST) at b0 does not observe b0"]
    s = system("bigactor a hosted_at b0 { control(GO(r1)); }", extra="locality HOST;\n")
    assert [l for l in labels(s, run(s, "⟨req : a, control(GO(r1))")) if "ctr" in l] == ["⟨ctr : a, GO(r1)⟩"]


def test_mgrt_needs_a_node_sharing_a_link():
    s = system("bigactor a hosted_at b0 { migrate(b2); migrate(b1); }")
    c = run(s, "⟨req : a, migrate(b2)", "⟨req : a, migrate(b1)")
    assert [l for l in labels(s, c) if "mgrt" in l] == ["⟨mgrt : a, b1⟩"]
    assert why(s, c) == [
        "a port of b0 and a port of b2 share a link | b0 and b2 share no link; b0's links: {w}, b2's: {lan}"
    ]


def test_snd_needs_a_link_or_the_same_host_and_nothing_of_the_receiver_but_its_host():
    """Fig 3.13's ⟨snd⟩: (a, send(a′, m)) ∈ η and host(a), host(a′) share a link or are
    equal — no premise that a′ is alive, so a message to an ended bigActor joins μ.  The
    reading snd = to-alive asks a′ ∈ Dom(α)."""
    actors = (
        "bigactor a hosted_at b0 { send(c, 1); send(b, 2); send(a, 3); } "
        "bigactor b hosted_at b1 { ready(x); } bigactor c hosted_at b2 { nil; }"
    )
    s = system(actors)
    c = run(s, "⟨req : a, send(c", "⟨req : a, send(b", "⟨req : a, send(a")
    assert sorted(l for l in labels(s, c) if "snd" in l) == ["⟨snd : a, ⟨a ⇐ 3⟩⟩", "⟨snd : a, ⟨b ⇐ 2⟩⟩"]
    assert [w for w in why(s, c) if "host" in w] == [
        "host(a) and host(c) share a link or are equal | b0 and b2 share no link; b0's links: {w}, b2's: {lan}"
    ]
    s = system(
        actors.replace("send(c, 1)", "send(b, 1)").replace(
            "bigactor b hosted_at b1 { ready(x); }", "bigactor b hosted_at b1 { nil; }"
        )
    )
    c = run(s, "⟨req : a, send(b, 1", "⟨nil : b⟩")
    assert "⟨snd : a, ⟨b ⇐ 1⟩⟩" in labels(s, c)  # b has ended: the message joins μ all the same
    alive = system(
        actors.replace("send(c, 1)", "send(b, 1)").replace(
            "bigactor b hosted_at b1 { ready(x); }", "bigactor b hosted_at b1 { nil; }"
        ),
        "reading snd = to-alive;\n",
    )
    c = run(alive, "⟨req : a, send(b, 1", "⟨nil : b⟩")
    assert "⟨snd : a, ⟨b ⇐ 1⟩⟩" not in labels(alive, c) and "b ∈ Dom(α) | b is not a live bigActor" in why(alive, c)


def test_requests_of_an_ended_bigactor_are_served_and_under_d5_wait_forever():
    """⟨nil⟩ keeps host(a), so a request a made before it ended is still served; under
    nil = drop-host it waits for ever (D8), for host(a) is undefined."""
    s = system("bigactor a hosted_at b0 { control(GO(r1)); }")
    c = run(s, "⟨req", "⟨nil : a⟩")
    assert labels(s, c) == ["⟨ctr : a, GO(r1)⟩"]
    s = system("bigactor a hosted_at b0 { control(GO(r1)); }", "reading nil = drop-host;\n")
    c = run(s, "⟨req", "⟨nil : a⟩")
    assert successors(s, c) == [] and not c.is_terminal() and len(c.requests) == 1
    assert why(s, c) == [
        "host(a) is defined | a is no longer hosted (it ended, and the reading nil = drop-host dropped its host)"
    ]


def test_terminal_configurations_def_3_9():
    s = system("bigactor a hosted_at b0 { ready(x); }")
    assert s.initial().is_terminal() and is_safe(s, s.initial())
    assert why(s, s.initial()) == ["⟨a ⇐ v⟩ ∈ μ | no message for a in μ"]


def test_configurations_are_values_with_stable_fingerprints():
    s = system('bigactor a hosted_at b0 { send(a, [1, \'x, "s"]); ready(m); }')
    c = run(s, "⟨req", "⟨snd")
    again = run(s, "⟨req", "⟨snd")
    assert c == again and hash(c) == hash(again) and c != s.initial()
    code = (
        "from specs.language import read_spec;"
        "from semantics.bigactors.executions import successors;"
        f"s = read_spec({MODEL + 'bigactor a hosted_at b0 { send(a, [1, ' + chr(39) + 'x, ' + chr(34) + 's' + chr(34) + ']); ready(m); }'!r}, 't.bas');"
        "c = s.initial()\n"
        "for _ in range(2): c = successors(s, c)[0].target\n"
        "print(c.fingerprint())"
    )
    prints = {
        subprocess.run(
            [sys.executable, "-c", code],
            capture_output=True,
            text=True,
            check=True,
            env={**os.environ, "PYTHONHASHSEED": seed},
        ).stdout.strip()
        for seed in ("1", "2")
    }
    assert prints == {c.fingerprint()}


def test_eta_holds_the_evaluated_request():
    """Fig 3.13 ⟨req⟩: (a, r) joins η with r's arguments evaluated in E — η shows
    control(GRAB(t0)), not the source text control(GRAB(first(tokens))), which the ⟨req⟩
    label and the trace keep."""
    from checker.reports.pretty import requests_lines
    from conftest import paper_system

    s = paper_system("thm3_2_ends.bas")
    c = run(s, "⟨req", "⟨obs", "⟨rcv", "⟨fun", "⟨fun")
    (t,) = [t for t in successors(s, c) if t.label.rule == "req"]
    assert str(t.label) == "⟨req : grabber, control(GRAB(first(tokens)))⟩"
    assert str(t.target.requests[0]) == "(grabber, control(GRAB(t0)))"
    assert "  1. (grabber, control(GRAB(t0)))" in requests_lines(t.target)
