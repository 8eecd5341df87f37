"""Bad input gets a clear error, never a traceback or an "internal error" (exit 2, with
FILE:LINE:COL where there is a place), and what comes from the input is printed, never
obeyed by the terminal.  Each case here once ended in exit 70 or worse (issue 14's
fuzzing)."""

from __future__ import annotations

import io

from checker.cli.main import main

GRABBER = "paper_examples/ex3_10_grabber.bas"
HEADER = '{"format": "bigactor-trace", "version": 1, "semantics": "bigactor"}\n'


def run(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    return main(list(argv), stdout=out, stderr=err), out.getvalue(), err.getvalue()


def test_a_model_without_a_model_term(tmp_path):
    (tmp_path / "noterm.bgm").write_text("%active A : 0;\n")
    spec = tmp_path / "s.bas"
    spec.write_text('model "noterm.bgm";\nbigactor a hosted_at x { nil; }\n')
    status, _, err = run("show", str(spec))
    assert status == 2 and err.startswith(f"bigactor: {spec}:1:1: the model (") and "has no model term" in err


def test_string_literals_take_a_raw_tab_and_refuse_an_unknown_escape_at_its_column(tmp_path):
    tab = tmp_path / "tab.bas"
    tab.write_text('semantics actor;\nactor a { x = "a\tb"; print(x); }\n')
    status, out, _ = run("run", str(tab))
    assert status == 0 and 'printed: "a\\tb"' in out
    hexa = tmp_path / "hex.bas"
    hexa.write_text('semantics actor;\nactor a { x = "\\x41"; print(x); }\n')
    status, _, err = run("run", str(hexa))
    assert status == 2 and err.startswith(f"bigactor: {hexa}:2:16: \\x is not an escape of a string")


def test_a_rule_that_is_not_a_string(tmp_path):
    trace = tmp_path / "t.jsonl"
    trace.write_text(HEADER + '{"rule": ["nil"], "actor": "a"}\n')
    status, _, err = run("check-trace", GRABBER, str(trace))
    assert (status, err) == (2, f'bigactor: {trace}:2: rule must be a string (the rule\'s name), not ["nil"]\n')


def test_terminal_escapes_from_a_trace_are_shown_not_obeyed(tmp_path):
    trace = tmp_path / "t.jsonl"
    trace.write_text(HEADER + '{"rule": "nil", "actor": "\\u001b[31mred\\udc80"}\n')
    status, out, _ = run("check-trace", GRABBER, str(trace))
    assert status == 1 and "\x1b" not in out and "\udc80" not in out
    assert "\\x1b[31mred\\udc80 is not a live bigActor here" in out


def test_time_and_state_bounds_must_be_bounds(capsys):
    status, _, _ = run("explore", GRABBER, "--timeout", "nan")  # argparse writes the usage error itself
    assert status == 2 and "--timeout: nan: must be a finite number of seconds, 0 or more" in capsys.readouterr().err
    from checker.repl.commands import Repl
    from checker.repl.shell import scripted
    from specs.language import load_spec

    out = io.StringIO()
    assert scripted(Repl(load_spec(GRABBER), "g", out), ["check --max-states 0", "enabled"]) == 2
    assert "error: --max-states 0: must be a positive number" in out.getvalue()
    assert "1. ⟨req : grabberBA, control(GRAB(t0))⟩" in out.getvalue()  # the session goes on


def test_a_nul_in_a_file_name_and_an_endless_file(tmp_path):
    status, _, err = run("parse", "a\x00b.bgm")
    assert status == 2 and "'a\\x00b.bgm': a file name cannot hold a NUL character" in err
    big = tmp_path / "big.bgm"
    big.write_text("%active A : 0;\n" + "#" * (2 * 1024 * 1024) + "\na:A;\n")
    status, _, err = run("--max-input", "1", "parse", str(big))
    assert (
        status == 2
        and err == f"bigactor: {big}: larger than 1 MiB, more than an input may be (--max-input MB raises the bound)\n"
    )
    status, _, _ = run("--max-input", "3", "parse", str(big))
    assert status == 0


def test_a_closed_stdout_keeps_the_true_exit_status():
    """``explore … | head -1`` exits with explore's status, not 0: the reader going away
    is not the verdict."""
    import subprocess
    import sys

    done = subprocess.run(
        f"{sys.executable} -m checker explore paper_examples/ex3_11_grabbers.bas | head -1; exit ${{PIPESTATUS[0]}}",
        shell=True,
        executable="/bin/bash",
        capture_output=True,
        text=True,
    )
    assert done.returncode == 1 and done.stdout.startswith("explored ") and done.stderr == ""


def test_huge_numbers_in_the_input_are_refused_at_once(tmp_path):
    """A site $99999999999999999999 once made the reader build a set of that size; a
    10⁶-digit literal took 36 s to read."""
    model = tmp_path / "big.bgm"
    model.write_text("%active A : 0;\nA.$99999999999999999999;\n")
    status, out, err = run("parse", str(model))
    assert status == 2 and "the sites of a bigraph are numbered from $0: $0 is missing" in out + err
    spec = tmp_path / "digits.bas"
    spec.write_text("semantics actor;\nactor a { x = " + "9" * 5000 + "; }\n")
    status, _, err = run("run", str(spec))
    assert status == 2 and err.startswith(
        f"bigactor: {spec}:2:15: an integer literal of 5000 digits: at most 4300 are read"
    )
