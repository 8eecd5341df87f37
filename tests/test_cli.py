"""The ``bigactor`` command: parse, query, react; exit statuses; no traceback for bad input."""

from __future__ import annotations

import io
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from paths import corpus_root

from checker.cli.main import main

CITY = "paper_examples/fig2_3_city.bgm"


def run(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    status = main(list(argv), stdout=out, stderr=err)
    return status, out.getvalue(), err.getvalue()


def test_parse_prints_a_normalised_model_that_reads_back(tmp_path):
    status, out, _ = run("parse", CITY)
    assert status == 0
    assert (
        "%rule MOVE_HOST_TO(loc) Street[r].(HOST.$0 | $1) || loc[r].$2 -> Street[r].$1 || loc[r].(HOST.$0 | $2);" in out
    )
    again = tmp_path / "again.bgm"
    again.write_text(out)
    assert run("parse", str(again))[1] == out


def test_parse_refuses_bad_files_with_file_line_column():
    status, out, err = run("parse", str(corpus_root() / "bars-scala" / "oilSpill.bgm"), CITY)
    assert status == 2
    message, line, caret = err.strip("\n").split("\n")
    assert message.endswith("oilSpill.bgm:15:14: unexpected end of input; expected ';', '->'")
    assert line == "    emsa[network]" and caret == " " * 17 + "^"  # under column 14 of the line
    assert "# paper_examples/fig2_3_city.bgm" in out  # the good file is still printed


def test_parse_reads_state_logs_line_by_line():
    log = corpus_root() / "bars-scala" / "logs" / "LOG_2013-02-20_02-01-14.log"
    status, out, _ = run("parse", str(log))
    assert status == 0
    assert out.splitlines() == [
        "l0_Location[x].(u0_UAV[y] | u1_UAV[y]) | l1_Location[x]",
        "l0_Location[x].u1_UAV[y] | l1_Location[x].u0_UAV[y]",
    ]


def test_query_prints_the_observation_and_its_interface():
    status, out, _ = run("query", CITY, "--host", "srv", "LINKED_TO(HOST)")
    assert status == 0
    assert out.splitlines() == [
        "wlan0:Wlan[network].$0 || wlan1:Wlan[network].$1 || wlan2:Wlan[network].$2",
        "  : ⟨3, ∅⟩ → ⟨3, {network}⟩",
    ]
    status, out, _ = run("query", CITY, "--host", "srv", "LINKED_TO(HOST)", "--json")
    report = json.loads(out)
    assert report["nodes"] == ["wlan0", "wlan1", "wlan2"] and report["outer"] == {"regions": 3, "names": ["network"]}


def test_an_undefined_query_is_a_negative_answer():
    status, out, _ = run("query", CITY, "--host", "sp", "PARENT(PARENT(HOST))")
    assert status == 1 and "is undefined" in out and "(D3)" in out


def test_hosted_at_takes_actors_from_the_command_line():
    status, out, _ = run("query", CITY, "--host", "sp", "HOSTED_AT(LINKED_TO(PARENT(HOST)))", "--actor", "a=street3")
    assert (status, out.strip()) == (0, "{a}")


@pytest.mark.parametrize(
    "argv, message",
    [
        (("query", CITY, "--host", "nobody", "HOST"), "--host nobody: not a node"),
        (("query", CITY, "--host", "sp", "CHILDREN(CHILDREN(HOST))"), "<query>:1:10: unexpected 'CHILDREN'"),
        (("query", "missing.bgm", "--host", "sp", "HOST"), "missing.bgm: no such file"),
        (("react", CITY, "--rule", "MOVE_HOST_TO(street1)"), "uses HOST, but no host is given"),
        (("react", CITY, "--rule", "MOVE_HOST_TO", "--host", "sp"), "takes 1 argument, 0 given"),
        (("react", CITY, "--rule", "FLY(street1)", "--host", "sp"), "has no rule FLY"),
        (("react", CITY, "--apply", "9"), "--apply 9: there are 4 occurrences"),
        (("react", CITY, "--rule", "MOVE_HOST_TO(street1", "--host", "sp"), "cannot read the rule"),
    ],
)
def test_bad_input_is_one_line_and_status_2(argv, message):
    status, out, err = run(*argv)
    assert status == 2 and message in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1


def test_react_lists_every_occurrence_and_applies_one():
    status, out, _ = run("react", CITY, "--rule", "MOVE")
    assert status == 0 and len(out.splitlines()) == 4  # street5 is not on road
    assert out.splitlines()[1].startswith(
        "2. MOVE: Street#0=street2, Smart=sp, Street#2=street1  in region 0, region 0"
    )
    status, out, _ = run("react", CITY, "--rule", "MOVE_HOST_TO(street1)", "--host", "sp", "--apply", "1")
    assert status == 0 and "street1:Street[road].(build2:Building | build3:Building | sp:Smart[e])" in out
    status, out, _ = run("react", CITY, "--rule", "CONNECT_HOST_TO(wlan0)", "--host", "sp")
    assert (status, out.strip()) == (1, "no occurrence")


def test_react_json_lists_context_and_parameter():
    status, out, _ = run("react", CITY, "--rule", "MOVE_HOST_TO(street3)", "--host", "sp", "--json")
    (only,) = json.loads(out)["occurrences"]
    assert only["nodes"] == {"#0": "street2", "sp": "sp", "street3": "street3"}
    assert only["parameter"] == "nil || nil || wlan0:Wlan[network]"


def test_usage_errors_are_status_2(capsys):
    assert main(["react"]) == 2
    assert main(["nonsense"]) == 2
    assert main(["--help"]) == 0


def test_the_installed_command_runs():
    done = subprocess.run(
        [sys.executable, "-m", "checker", "query", CITY, "--host", "sp", "PARENT(HOST)"],
        capture_output=True,
        text=True,
    )
    assert done.returncode == 0 and done.stdout.startswith("street2:Street[road].$0")


EX35 = "paper_examples/ex3_5_app2_social2.bas"


def test_show_prints_the_initial_configuration():
    status, out, _ = run("show", EX35)
    assert status == 0
    assert "  app2    at sp  next: control(MOVE_HOST_TO(street1))" in out
    assert "  social2 at srv  next: ready(photo)  [log = []]" in out
    assert "requests (η, oldest first): none" in out and "      sp:Smart[e]" in out


def test_run_is_the_same_for_the_same_seed_in_every_process(tmp_path):
    traces = []
    for k, hashseed in enumerate(("1", "2")):
        out = tmp_path / f"t{k}.jsonl"
        done = subprocess.run(
            [sys.executable, "-m", "checker", "run", EX35, "--seed", "7", "--trace-out", str(out)],
            capture_output=True,
            text=True,
            env={**__import__("os").environ, "PYTHONHASHSEED": hashseed},
        )
        traces.append((done.returncode, done.stdout, out.read_text()))
    assert traces[0] == traces[1]
    header, *events = [json.loads(line) for line in traces[0][2].splitlines()]
    assert header == {"format": "bigactor-trace", "version": 1, "semantics": "bigactor", "spec": EX35, "complete": True}
    assert [e["seq"] for e in events] == list(range(1, len(events) + 1))
    assert events[0] == {"rule": "req", "actor": "app2", "cmd": "control(MOVE_HOST_TO(street1))", "seq": 1}


def test_run_exit_status_says_terminal_stuck_or_bound():
    # ⟨nil⟩ keeps host (Fig 3.13): app2's requests are served even after it ends
    assert {run("run", EX35, "--seed", str(seed))[0] for seed in range(12)} == {0}
    # under the former D5 some schedules end app2 before its requests are served
    assert {run("run", EX35, "--seed", str(seed), "--reading", "nil=drop-host")[0] for seed in range(12)} == {0, 1}
    # Fig 3.16: under the FCFS scheduler every run of Ex 3.5 ends terminal
    assert {run("run", EX35, "--seed", str(seed), "--schedule", "fcfs")[0] for seed in range(51)} == {0}
    status, out, _ = run("run", EX35, "--seed", "6", "--schedule", "fcfs")
    assert (status, out.splitlines()[-1]) == (0, "terminal after 15 steps")
    status, out, _ = run("run", EX35, "--max-steps", "3")
    assert status == 3 and out.splitlines()[-1] == "stopped at --max-steps 3: neither terminal nor stuck yet"
    status, out, _ = run("run", "paper_examples/ex3_10_grabber.bas")
    assert status == 1 and "t is t1, which is not a node of the bigraph" in out


def test_a_bad_spec_is_one_line_with_its_position(tmp_path):
    bad = tmp_path / "bad.bas"
    bad.write_text('model "../nowhere.bgm";\n')
    status, _, err = run("run", str(bad))
    assert status == 2 and err.startswith(f"bigactor: {bad}:1:1: ") and "nowhere.bgm: no such file" in err


def test_input_nested_too_deep_or_numbers_too_long_are_input_errors(tmp_path):
    deep = tmp_path / "deep.bgm"
    deep.write_text("%active A : 0;\n" + "(" * 3000 + "A" + ")" * 3000 + ";\n")
    status, _, err = run("parse", str(deep))
    assert status == 2 and err.startswith(f"bigactor: {deep}:") and "nests deeper than this reader can follow" in err
    chain = tmp_path / "chain.bgm"
    chain.write_text("%active A : 0;\n" + "A." * 3000 + "A;\n")
    status, _, err = run("parse", str(chain))
    assert status == 2 and err.startswith(f"bigactor: {chain}:2:") and "Traceback" not in err
    status, out, err = run("query", CITY, "--host", "sp", "PARENT(" * 800 + "HOST" + ")" * 800)
    assert status == 2 and "nests deeper" in err
    # a spec's numbers may grow past Python's 4300-digit guard on int-to-text conversion
    big = tmp_path / "big.bas"
    big.write_text(
        f'model "{Path(CITY).resolve()}";\n'
        "bigactor a hosted_at sp { x = 10; while x > 0 { x = x * 99999999999; } }\n"
    )
    status, out, err = run("run", str(big), "--max-steps", "2000")
    assert status == 3 and err == "" and "stopped at --max-steps 2000" in out


def test_a_malformed_state_snapshot_is_an_input_error(tmp_path):
    trace = tmp_path / "t.jsonl"
    for state, message in [
        ('{"hosts": 5}', "state.hosts must map bigActor names to node names"),
        ('{"bigraph": 3}', "state.bigraph must be a term (a string)"),
        ('{"pending": -1}', "state.pending must be a count"),
        ("[]", "state must be an object"),
    ]:
        trace.write_text('{"rule": "req", "actor": "app2", "state": ' + state + "}\n")
        status, _, err = run("check-trace", "paper_examples/ex3_5_app2_social2.bas", str(trace))
        assert status == 2 and err.startswith(f"bigactor: {trace}:1: {message}"), err


def test_run_writes_its_whole_trace_even_when_the_reader_of_its_output_leaves(tmp_path):
    trace = tmp_path / "run.jsonl"
    command = (
        f"{sys.executable} -m checker run paper_examples/ex3_9_backchannel.bas --max-steps 300 "
        f"--trace-out {trace} | head -1"
    )
    done = subprocess.run(command, shell=True, capture_output=True, text=True, timeout=120)
    assert done.stdout == "1. ⟨req : a2, observe(HOST)⟩\n"
    assert done.stderr == f"wrote {trace} (the execution as a trace, 300 steps)\n"  # and nothing else
    assert len(trace.read_text().splitlines()) == 301  # the header and 300 events


# ---- conventions (issue 18) ---------------------------------------------------------------


def test_the_version_and_every_exit_status_are_in_the_top_level_help(capsys):
    assert main(["--version"]) == 0
    assert capsys.readouterr().out.strip() == "bigactor 0.1.0"
    assert main(["--help"]) == 0
    words = " ".join(capsys.readouterr().out.split())
    assert all(f"{code} " in words for code in ("0", "1", "2", "3", "70", "130"))


def test_every_argument_of_every_command_has_help():
    from checker.cli.main import _commands, _parser

    bare = [
        f"{name} {action.metavar or action.dest}"
        for name, command in _commands(_parser()).choices.items()
        for action in command._actions
        if not action.help and action.dest != "help"
    ]
    assert bare == []


def test_a_misspelt_option_is_told_with_the_commands_usage(capsys):
    assert main(["explore", "paper_examples/ex3_10_grabber.bas", "--chek", "progress"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("usage: bigactor explore")
    assert "unrecognized arguments: --chek progress (did you mean --check?)" in err


def test_the_files_explore_and_run_write_are_said(tmp_path):
    files = [tmp_path / "g.dot", tmp_path / "t.jsonl", tmp_path / "p.html"]
    status, _, err = run(
        "explore", "paper_examples/ex3_10_grabber.bas", "--dot", str(files[0]), "--trace-out", str(files[1]),
        "--html", str(files[2]),
    )  # fmt: skip
    assert status == 1 and all(f.exists() for f in files)
    assert f"wrote {files[0]} (the state graph, 6 states)" in err
    assert f"wrote {files[1]} (the counterexample to progress as a trace, 4 steps)" in err
    assert f"wrote {files[2]} (the counterexample to progress as a page)" in err
    trace = tmp_path / "run.jsonl"
    status, _, err = run("run", "paper_examples/ex3_10_grabber.bas", "--trace-out", str(trace))
    assert trace.exists() and f"wrote {trace} (the execution as a trace" in err


def test_the_choices_the_command_line_offers_are_the_ones_implemented():
    """checker/engine/choices.py names them apart, for a fast start: they must agree."""
    from checker.engine import choices, theorems
    from checker.engine.monitors import SCHEDULE_MONITORS

    assert choices.SCHEDULES == ("any", *SCHEDULE_MONITORS)
    assert choices.REPAIRED == tuple(theorems.REPAIRED)
    assert set(choices.THEOREMS) == set(theorems.HYPOTHESES)
    assert set(choices.BMC_THEOREMS) <= set(choices.THEOREMS)


def test_the_command_line_starts_without_the_engine():
    """`bigactor --help` imports no command's modules (benchmarks/RESULTS.md times it)."""
    code = (
        "import json, sys, checker.cli.main; print(json.dumps(sorted(m for m in sys.modules if m.startswith("
        "('checker.', 'specs', 'z3', 'lark', 'shapely', 'networkx', 'prompt_toolkit')))))"
    )
    loaded = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert json.loads(loaded) == sorted(
        [
            "checker.cli",
            "checker.cli.main",
            "checker.engine",
            "checker.engine.budget",
            "checker.engine.choices",
            "checker.loading",
        ]
    )


@pytest.mark.parametrize(
    "argv",
    [
        ["show", "nosuch.bas"],
        ["explore", "nosuch.bgm"],
        ["bmc", "nosuch.bas", "--depth", "2"],
        ["check-trace", "paper_examples/ex3_10_grabber.bas", "nosuch.jsonl"],
        ["render", "nosuch.bgm"],
        ["query", "nosuch.bgm", "--host", "x", "HOST"],
        ["parse", "nosuch.bgm"],
    ],
)
def test_a_missing_file_is_said_one_way(argv):
    status, _, err = run(*argv)
    missing = next(a for a in argv if a.startswith("nosuch"))
    assert status == 2 and err == f"bigactor: {missing}: no such file\n"


def test_show_run_and_areas_speak_json():
    status, out, _ = run("show", "paper_examples/ex3_5_app2_social2.bas", "--json")
    shown = json.loads(out)
    assert status == 0 and [a["name"] for a in shown["configuration"]["bigactors"]] == ["app2", "social2"]
    assert shown["configuration"]["bigactors"][1]["env"] == {"log": []} and shown["readings"]["nil"] == "keep-host"
    status, out, _ = run("run", "paper_examples/ex3_10_grabber.bas", "--json")
    ran = json.loads(out)
    assert status == 1 and ran["status"] == "stuck" and len(ran["steps"]) == 4
    assert ran["waiting"] and ran["configuration"]["requests"] == [
        {"actor": "grabberBA", "command": "control(GRAB(t1))"}
    ]
    status, out, _ = run("areas", "paper_examples/ex3_9_backchannel.bas", "--json")
    areas = json.loads(out)
    assert status == 0 and areas["bigactors"][0]["observation"] == ["sp", "street2"]
    assert areas["theorem_3_1"] and areas["stopped"] is None


class Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_a_long_command_shows_its_progress_on_a_terminal_and_clears_it(monkeypatch):
    from checker.cli import progress
    from checker.engine import explore

    monkeypatch.setattr(progress, "EVERY", 0.0)
    monkeypatch.setattr(explore, "PROGRESS_EVERY", 2)
    out, err = io.StringIO(), Terminal()
    assert main(["explore", "paper_examples/ex3_11_grabbers.bas"], stdout=out, stderr=err) == 1
    shown = err.getvalue()
    assert "\r  2 states, " in shown and " states/s, " in shown and " MB\033[K" in shown
    assert shown.endswith("\r\033[K")  # cleared before the report
    err = Terminal()
    assert main(["bmc", "paper_examples/ex3_10_grabber.bas", "--depth", "5"], stdout=io.StringIO(), stderr=err) == 1
    assert "depth 0 of 5, 4 ground instances" in err.getvalue() and err.getvalue().endswith("\r\033[K")
    err = io.StringIO()  # not a terminal: nothing
    assert main(["explore", "paper_examples/ex3_11_grabbers.bas"], stdout=io.StringIO(), stderr=err) == 1
    assert err.getvalue() == ""


def test_exploring_a_bigactor_spec_loads_neither_shapely_nor_z3():
    """Ch. 5's libraries are loaded by what uses them (README, "Dependencies")."""
    code = (
        "import json, sys; from checker.cli.main import main; "
        "main(['explore', 'paper_examples/ex3_10_grabber.bas'], stdout=open('/dev/null', 'w')); "
        "print(json.dumps(sorted({m.split('.')[0] for m in sys.modules} & {'shapely', 'z3', 'numpy'})))"
    )
    loaded = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert json.loads(loaded) == []


def test_check_trace_shows_the_events_it_has_read_on_a_terminal(tmp_path, monkeypatch):
    from checker.cli import progress

    monkeypatch.setattr(progress, "EVERY", 0.0)
    trace = tmp_path / "long.jsonl"
    spec = "paper_examples/thm3_2_feedback.bas"  # a grabber that loops for ever
    assert run("run", spec, "--max-steps", "2500", "--trace-out", str(trace))[0] == 3
    err = Terminal()
    assert main(["check-trace", spec, str(trace)], stdout=io.StringIO(), stderr=err) == 0
    assert "\r  2,000 events read, " in err.getvalue() and err.getvalue().endswith("\r\033[K")


def test_the_shell_completes_commands_and_options():
    """``bigactor --print-completion bash`` (shtab): commands, a command's options."""
    script = (
        "source <(bigactor --print-completion bash); "
        'COMP_WORDS=(bigactor exp); COMP_CWORD=1; _shtab_bigactor; echo "${COMPREPLY[@]}"; '
        'COMP_WORDS=(bigactor bmc --dep); COMP_CWORD=2; _shtab_bigactor; echo "${COMPREPLY[@]}"'
    )
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}
    done = subprocess.run(["bash", "-c", script], capture_output=True, text=True, env=env, timeout=60)
    assert done.stdout.split("\n")[:2] == ["explore", "--depth"], done.stderr
