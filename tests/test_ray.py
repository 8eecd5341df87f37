"""Past one machine (checker/engine/on_ray.py): the workers as Ray actors, tested on a
local Ray instance (``ray.init()`` on this machine, as a cluster of one node).  The
actors run in processes of their own hash seed, started by Ray, not forked: the space
they explore is still the one a single process explores."""

from __future__ import annotations

import io
import sys

import pytest
import ray
from paths import corpus_root
from test_workers import same_space

from checker.cli.main import main
from checker.engine import on_ray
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
