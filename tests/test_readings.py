"""Each reading (semantics.readings) changes a verdict: for every one, a system on which
``explore`` decides differently under its default (the thesis's words) and under an
alternative.  A reading that changed nothing would be a name without a meaning."""

from __future__ import annotations

from pathlib import Path

import pytest

from checker.engine.checking import explore_system
from checker.engine.explore import Bounds, explore
from checker.engine.monitors import FCFS, FCFSPerActor, OldestFirst
from checker.engine.theorems import check_theorem
from conftest import paper_system, read_as
from semantics.bigactors.executions import BigActorSystem
from semantics.readings import BY_NAME, READINGS, Readings
from specs.language import read_spec

MODEL = """nodes r9;
model {
  %active Room : 0; %active Bot : 1; %active Box : 0; %name w; %name lan;
  %rule GO(r) HOST.$0 || r.$1 -> nil || r.(HOST.$0 | $1);
  %rule PACK HOST.$0 | Box -> HOST.($0 | Box);
  r0:Room.(b0:Bot[w] | Box | Box) | r1:Room.(b1:Bot[w] | b2:Bot[lan]);
}
"""
SPILL = Path("paper_examples/ex5_4_oil_spill.bas").read_text(encoding="utf-8")
SPILL_HEAD = SPILL[: SPILL.index("bigactor uav")].replace(
    'model "fig4_17_oil_spill.bgm"', 'model "paper_examples/fig4_17_oil_spill.bgm"'
)


def verdict(text: str, prop: str, reading: str | None = None, **explore) -> str:
    system = read_spec(text, "readings.bas")
    if reading is not None:
        name, value = reading.split("=")
        system = read_as(system, **{name.replace("-", "_"): value})
    _, (found,) = explore_system(system, [prop], **explore)
    return found.verdict


def flips(text: str, prop: str, name: str, **explore) -> tuple[str, str]:
    """The verdict under the default, and under the first alternative of ``name``."""
    other = BY_NAME[name].choices[1]
    return verdict(text, prop, **explore), verdict(text, prop, f"{name}={other}", **explore)


def test_nil():
    """⟨nil⟩ keeps host: an ended bigActor's request is still served."""
    spec = MODEL + "bigactor a hosted_at b0 { control(GO(r1)); }"
    assert flips(spec, "progress", "nil") == ("holds", "violated")


def test_snd():
    """A send to an ended bigActor joins μ (to-any) — or waits (to-alive): the shortest
    execution to a stuck configuration ends with the ⟨snd⟩, or with b ending first."""
    spec = MODEL + "bigactor a hosted_at b0 { send(b, 1); } bigactor b hosted_at b1 { nil; }"
    ends = {}
    for value in BY_NAME["snd"].choices:
        _, (found,) = explore_system(read_as(read_spec(spec, "snd.bas"), snd=value), ["progress"])
        ends[value] = (found.verdict, str(found.counterexample[-1].label), found.details)
    assert ends["to-any"][:2] == ("violated", "⟨snd : a, ⟨b ⇐ 1⟩⟩")
    assert ends["to-alive"][0] == "violated" and any("b is not a live bigActor" in d for d in ends["to-alive"][2])


def test_fcfs():
    """An overtaken request that is never served constrains nothing (literal); the strict
    reading forbids the overtaking itself."""
    spec = MODEL + "bigactor a hosted_at b0 { control(GO(r9)); observe(HOST); ready(x); }"
    assert flips(spec, "fcfs", "fcfs") == ("holds", "violated")


def test_atomic_rw():
    """A read-write window never closed constrains nothing (literal)."""
    spec = MODEL + (
        "bigactor a hosted_at b0 { observe(HOST); ready(x); control(GO(r9)); } "
        "bigactor b hosted_at b1 { observe(HOST); ready(x); control(GO(r0)); }"
    )
    assert flips(spec, "atomic-rw", "atomic-rw") == ("holds", "violated")


def test_feedback():
    """GRAB's redex needs the room, which the grabber's observation does not show: not
    executable on B_obs itself, executable on the bigraph it was observed in."""
    system = paper_system("thm3_2_feedback.bas")
    found = {}
    for value in BY_NAME["feedback"].choices:
        _, (v,) = explore_system(read_as(system, feedback=value), ["feedback"], schedule="fcfs")
        found[value] = v.verdict
    assert found == {"observed": "violated", "whole": "holds"}


def test_single_actor():
    """Thm 3.2's α_i = {a} for all i leaves out the executions in which a ends."""
    former = dict(nil="drop-host", feedback="whole", fcfs="strict")
    system = read_as(paper_system("thm3_2_ends.bas"), **former)
    assert check_theorem("3.2", system).verdict == "holds"
    assert check_theorem("3.2", read_as(system, single_actor="at-most-one")).verdict == "violated"


def test_rcv_obs():
    """Two pending READYs of one agent: either is an instance (any), or the oldest only —
    fewer executions, so fewer ⟨rcv_obs⟩ steps in the explored space."""
    spec = SPILL_HEAD + "bigactor uav hosted_at uav0 { observe(HOST); observe(PARENT(HOST)); ready(x); ready(y); }"
    counts = {}
    for value in BY_NAME["rcv-obs"].choices:
        # on the whole relation: η as a list (oldest reads its order, so it is never reduced)
        space, _ = explore_system(read_as(read_spec(spec, "rcv.bas"), rcv_obs=value), ["progress"], reduce=())
        counts[value] = space.rules["rcv_obs"]
    assert counts["any"] > counts["oldest"] > 0


def test_eta():
    """η is a set (Def 5.9): the same request twice is one request."""
    spec = SPILL_HEAD + (  # the query is undefined: both requests stay in η
        "invariant one = pending() <= 1;\nbigactor uav hosted_at uav0 { observe(PARENT(PARENT(HOST))); "
        "observe(PARENT(PARENT(HOST))); }"
    )
    assert flips(spec, "one", "eta") == ("holds", "violated")


def test_undefined_query():
    """PARENT of a node whose parent is a region is undefined: the request waits, or
    the observation is ε."""
    spec = MODEL + "bigactor a hosted_at b0 { observe(PARENT(PARENT(HOST))); ready(x); }"
    assert flips(spec, "progress", "undefined-query") == ("violated", "holds")


def test_backchannel():
    """§3.5: a migration modifies no bigraph, yet it changes what HOSTED_AT observes:
    back-channelling only under ``backchannel = observed`` (docs/ERRATA.md E7)."""
    spec = MODEL + (
        "bigactor a hosted_at b0 { migrate(b1); } "
        "bigactor b hosted_at b2 { observe(HOSTED_AT(CHILDREN(PARENT(HOST)))); ready(x); }"
    )
    assert flips(spec, "no-backchannel", "backchannel") == ("holds", "violated")


def test_actuate():
    """Eq 5.8 leaves P′ to its premises: D13's centroid of the area lies in the island, so
    the reactum premise fails and the request waits for ever (centroid); some P′ meets
    it (exists)."""
    spec = """semantics logical-space;
model {
  %active Loc : 0; %active Uav : 0;
  %rule MOVE_HOST_TO(loc) HOST.$0 || loc.$1 -> nil || loc.(HOST.$0 | $1);
  nil;
}
bigraph { area:Loc.island:Loc | shore:Loc.uav0:Uav }
physical {
  area: polygon (37.04, -8.59), (37.04, -8.79), (36.94, -8.79), (36.94, -8.59);
  island: circle (36.99, -8.69) radius 0.01;
  shore: polygon (37.17, -8.61), (37.17, -8.56), (37.11, -8.56), (37.11, -8.61);
  uav0: point (37.15, -8.58);
}
bigactor uav hosted_at uav0 { control(MOVE_HOST_TO(area)); }
"""
    assert flips(spec, "progress", "actuate") == ("holds", "violated")


def test_every_reading_has_its_test():
    tested = {name.removeprefix("test_").replace("_", "-") for name in globals() if name.startswith("test_")}
    assert {r.name for r in READINGS} <= tested


def test_the_schedule_is_strict_whatever_the_reading():
    """--schedule fcfs is the scheduler's discipline: the reading fcfs = literal (the
    theorem hypothesis, the --check property) does not loosen it."""
    spec = MODEL + "bigactor a hosted_at b0 { control(GO(r9)); observe(HOST); ready(x); }"
    assert verdict(spec, "progress", schedule="fcfs") == "violated"
    system = read_spec(spec, "readings.bas")
    _, (found,) = explore_system(system, ["progress"], schedule="fcfs")
    assert found.reason == (
        "the schedule (fcfs) allows none of the 1 steps enabled here: a dead end of the schedule, "
        "not Def 3.10's unsafety (some rule applies)"
    )
    assert type(FCFS.under(Readings())) is FCFS
    # two disciplines at once (the explorer's restrict=): the dead end names both
    space = explore(BigActorSystem(system), restrict=[OldestFirst(), FCFSPerActor()], goals=frozenset({"progress"}))
    assert space.violations["progress"].reason.startswith("the schedule (fcfs, fcfs-actor) allows none of the 1 steps")


@pytest.mark.parametrize("bound", [Bounds(max_states=50)])
def test_a_report_names_its_readings(bound):
    import io

    from checker.cli.main import main

    out = io.StringIO()
    main(
        ["explore", "paper_examples/ex3_10_grabber.bas", "--reading", "nil=drop-host", "--max-states", "50"], stdout=out
    )
    assert "  readings: nil=drop-host, snd=to-any, fcfs=literal" in out.getvalue()


def test_the_semantics_reference_lists_every_reading_with_its_default():
    text = Path("docs/SEMANTICS.md").read_text(encoding="utf-8")
    for r in READINGS:
        assert f"| `{r.name}` | {r.where}: " in text and f"| `{r.default}`: " in text, r.name


def test_every_command_names_its_readings(tmp_path):
    import io
    import json

    from checker.cli.main import main

    spec, trace = "paper_examples/ex3_5_app2_social2.bas", tmp_path / "t.jsonl"
    out = io.StringIO()
    assert (
        main(
            ["run", spec, "--seed", "6", "--schedule", "fcfs", "--trace-out", str(trace), "--reading", "snd=to-alive"],
            stdout=out,
        )
        == 0
    )
    assert "readings: nil=keep-host, snd=to-alive," in out.getvalue()
    out = io.StringIO()
    assert main(["check-trace", spec, str(trace)], stdout=out) == 0
    assert "  readings: nil=keep-host, snd=to-any," in out.getvalue()
    out = io.StringIO()
    assert main(["check-trace", spec, str(trace), "--json", "--reading", "eta=multiset"], stdout=out) == 0
    assert json.loads(out.getvalue())["readings"]["eta"] == "multiset"
    out = io.StringIO()
    assert main(["readings", "--json"], stdout=out) == 0
    listed = json.loads(out.getvalue())
    assert [r["name"] for r in listed] == [r.name for r in READINGS] and all(
        r["default"] == r["values"][0]["value"] for r in listed
    )
    err = io.StringIO()
    assert main(["run", spec, "--reading", "fcfs=eager"], stdout=io.StringIO(), stderr=err) == 2
    assert err.getvalue() == "bigactor: reading fcfs = eager: no such value (fcfs is literal or strict)\n"


def test_a_spec_chooses_its_readings_and_the_old_option_says_what_replaced_it():
    from semantics.errors import SourceError

    spec = MODEL + "reading nil = drop-host;\nbigactor a hosted_at b0 { nil; }"
    assert read_spec(spec, "r.bas").readings["nil"] == "drop-host"
    with pytest.raises(SourceError, match="unknown option keep_hosts: ⟨nil⟩ keeps host"):
        read_spec(MODEL + "option keep_hosts;\nbigactor a hosted_at b0 { nil; }", "r.bas")
    with pytest.raises(SourceError, match=r"r\.bas:\d+:\d+: reading nil = forget: no such value"):
        read_spec(MODEL + "reading nil = forget;\nbigactor a hosted_at b0 { nil; }", "r.bas")
