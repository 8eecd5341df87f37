"""The real input in ../shared/corpus: every model and every log line is read, or
refused with FILE:LINE:COL and a reason."""

from __future__ import annotations

import io
from pathlib import Path

import pytest
from paths import corpus_root

from checker.cli.main import main
from checker.loading import UserError, load_model, read_state_log
from semantics.bigraphs.bgm import format_model, read_model
from semantics.bigraphs.terms import format_term, parse_term

CORPUS = corpus_root()
MODELS = sorted(CORPUS.glob("*/*.bgm")) + sorted(CORPUS.glob("*/*.bmg"))
LOGS = sorted((CORPUS / "bars-scala" / "logs").glob("*.log"))

# The only model the readers refuse, and why: it is not BGM as BARS wrote it.
REFUSED = {
    "oilSpill.bgm": "oilSpill.bgm:15:14: unexpected end of input; expected ';', '->'",
}


def test_the_corpus_is_there():
    assert len(MODELS) == 42 and len(LOGS) == 318


def test_the_copy_in_tests_is_the_corpus():
    copy = Path(__file__).resolve().parent / "corpus"
    if CORPUS == copy:
        return  # no ../shared here: the copy is all there is
    originals = sorted(p.relative_to(CORPUS) for p in CORPUS.rglob("*") if p.is_file())
    assert originals == sorted(p.relative_to(copy) for p in copy.rglob("*") if p.is_file())
    assert all((CORPUS / p).read_bytes() == (copy / p).read_bytes() for p in originals)


@pytest.mark.parametrize("path", MODELS, ids=lambda p: p.name)
@pytest.mark.parametrize("bigmc", [False, True], ids=["concrete", "bigmc"])
def test_every_model_reads_or_is_refused_with_its_position(path, bigmc):
    if path.name in REFUSED:
        with pytest.raises(UserError) as refused:
            load_model(str(path), bigmc=bigmc)
        assert str(refused.value).endswith(REFUSED[path.name])
        assert str(refused.value).startswith(str(path))
        return
    model = load_model(str(path), bigmc=bigmc)
    # The normalised file reads back as the same model.
    again = read_model(format_model(model), "again", bigmc=bigmc)
    assert again.agent == model.agent
    assert [t.name for t in again.templates] == [t.name for t in model.templates]
    assert again.signature == model.signature


def test_what_the_readings_make_of_the_bars_models():
    concrete = load_model(str(CORPUS / "bars-scala" / "REP13.bgm"))
    assert concrete.signature["Vessel"].arity == 2 and concrete.ids["vessel0"] == "Vessel"
    assert "u0" in concrete.agent and concrete.agent.control_name("u0") == "UAV"
    bigmc = load_model(str(CORPUS / "bars-scala" / "REP13.bgm"), bigmc=True)
    assert bigmc.agent.anonymous and "u0_UAV" in bigmc.signature
    # Files without declarations have their controls inferred from the term.
    robots = load_model(str(CORPUS / "bars-scala" / "robots.bgm"))
    assert robots.signature["Robot"].arity == 1 and len(robots.agent) == 10


def test_every_line_of_every_log_reads_with_bigmc_s_reading():
    lines = 0
    for log in LOGS:
        states = read_state_log(str(log))
        assert states, log.name
        for state in states:
            lines += 1
            # printing the state gives a term that reads back as the same state
            assert parse_term(format_term(state.bigraph), state.bigraph.signature, bigmc=True) == state.bigraph
    assert lines == 649


def test_the_same_token_twice_is_legal_only_under_bigmc_s_reading():
    log = CORPUS / "bars-scala" / "logs" / "LOG_2013-04-29_22-12-19.log"
    states = read_state_log(str(log))
    assert len(states[2].bigraph.nodes_of_control("tanker0_Tanker")) == 2
    with pytest.raises(UserError) as refused:
        read_state_log(str(log), bigmc=False)
    assert str(refused.value).startswith(f"{log}:3:")
    assert "node tanker0 occurs twice" in str(refused.value)


def test_the_line_the_corpus_calls_corrupted():
    """LOG_2013-05-09_22-13-50.log:2 lost the first letter of ``room_Room``.  It is still a
    well-formed term — no line of the 318 logs is malformed — so the term reader accepts
    it; ``bigactor parse`` rejects it with its file and line (a token of the line before,
    its first letters lost), and prints the other lines.  The same truncation is at line 2
    of sixteen other logs of that day and the next week, and nowhere else."""
    log = CORPUS / "bars-scala" / "logs" / "LOG_2013-05-09_22-13-50.log"
    first, second = read_state_log(str(log))
    assert (first.line, second.line) == (1, 2)
    assert "room_Room" in first.bigraph.signature and "oom_Room" in second.bigraph.signature
    truncated = [p.name for p in LOGS if any(line.startswith("oom") for line in p.read_text().splitlines())]
    assert len(truncated) == 17 and log.name in truncated
    rejected = []
    for path in LOGS:
        out, err = io.StringIO(), io.StringIO()
        status = main(["parse", str(path)], stdout=out, stderr=err)
        if status != 0:
            rejected.append(path.name)
            assert err.getvalue().startswith(f"{path}:2: oom") and "this line is corrupted" in err.getvalue()
            assert len(out.getvalue().splitlines()) == len(read_state_log(str(path))) - 1
    assert sorted(rejected) == sorted(truncated)
    out, err = io.StringIO(), io.StringIO()
    assert main(["parse", str(log)], stdout=out, stderr=err) == 2
    assert (
        err.getvalue() == f"{log}:2: oom_Room is room_Room of line 1 without its first letter: this line is corrupted\n"
    )
