"""Past one machine (checker/engine/on_ray.py): the workers as Ray actors, tested on a
local Ray instance (``ray.init()`` on this machine, as a cluster of one node).  The
actors run in processes of their own hash seed, started by Ray, not forked: the space
they explore is still the one a single process explores."""

from __future__ import annotations

import io
import json
import shutil
import sys

import pytest
import ray
from paths import corpus_root
from test_batch import BARS
from test_trace_check import LOGS
from test_workers import same_space

from checker.cli.main import main
from checker.engine import on_ray
from checker.engine.batch import run_batch
from checker.engine.explore import Bounds, explore
from conftest import PAPER
from semantics.bigactors.executions import BigActorSystem
from semantics.bigraphs.bgm import read_model
from semantics.bigraphs.reactive_system import ReactiveSystem
from specs.language import load_spec


@pytest.fixture(scope="module", autouse=True)
def local_instance():
    on_ray.connect(on_ray.LOCAL)
    yield
    ray.shutdown()


def on_ray_too(ts, **options):
    """The space explored by one process, by two forked workers, and by two Ray actors."""
    one, _ = same_space(ts, **options)
    actors = explore(ts, ray=on_ray.LOCAL, workers=2, **options)
    assert actors.workers == 2
    assert one.keys == actors.keys and one.configurations == actors.configurations
    assert [p and (p[0], str(p[1].label)) for p in one.parent] == [p and (p[0], str(p[1].label)) for p in actors.parent]
    assert (one.transitions, one.stuck, one.terminal) == (actors.transitions, actors.stuck, actors.terminal)
    return one, actors


@pytest.mark.parametrize("name", ["dining.bgm", "airport2.bgm", "diverge.bgm"])
def test_ray_actors_explore_a_model_as_one_process_does(name):
    path = corpus_root() / "bigmc" / name
    on_ray_too(ReactiveSystem(read_model(path.read_text(), str(path))), bounds=Bounds(1200))


def test_ray_actors_explore_a_bigactor_system_and_its_counterexample_is_the_same():
    ts = BigActorSystem(load_spec(str(PAPER / "ex3_11_grabbers.bas")))
    one, actors = on_ray_too(ts, state_checks=ts.properties(), goals=frozenset({"progress"}))
    assert one.stuck and one.path(one.stuck[0]).labels == actors.path(actors.stuck[0]).labels


def test_the_command_runs_on_ray():
    out = io.StringIO()
    assert main(["explore", str(corpus_root() / "bigmc" / "dining.bgm"), "--ray", "--workers", "2"], stdout=out) == 1
    assert "2 workers" in out.getvalue().splitlines()[1] and "deadlock_free: violated" in out.getvalue()


def test_without_ray_the_option_says_how_to_have_it(monkeypatch):
    monkeypatch.setitem(sys.modules, "ray", None)  # import ray fails, as where it is not installed
    err = io.StringIO()
    assert main(["explore", str(corpus_root() / "bigmc" / "dining.bgm"), "--ray"], stderr=err) == 2
    assert "--ray needs Ray: pip install '.[ray]'" in err.getvalue()


def test_batch_jobs_run_as_ray_tasks_in_order():
    words = [chr(97 + k % 26) * k for k in range(30)]
    assert list(run_batch(len, words, ray=on_ray.LOCAL, chunk=4)) == list(range(30))


def test_a_directory_s_traces_checked_as_ray_tasks_have_the_verdicts_they_have_on_forked_workers(tmp_path):
    """Some of the corpus's logs, among them rejected and corrupted ones."""
    for log in LOGS[::12]:
        shutil.copy(log, tmp_path / log.name)
    reports = []
    for where in (["--workers", "2"], ["--ray"]):
        out = io.StringIO()
        status = main(["check-trace", str(BARS), str(tmp_path), "--rules", "bars", "--json", *where], stdout=out)
        reports.append((status, json.loads(out.getvalue())))
    (forked_status, forked), (ray_status, on_ray_) = reports
    assert on_ray_["where"] == "as Ray tasks on a local instance"
    assert forked_status == ray_status == 2 and on_ray_["traces"] == forked["traces"]
    assert {t["status"] for t in on_ray_["traces"]} == {0, 1, 2}
