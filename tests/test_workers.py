"""Both cores (checker/engine/workers.py): explored by worker processes, a space is the
one a single process explores — the same states in the same order, the same parents
(so the same counterexamples), the same counts — and bounds, errors and Ctrl-C reach
the explorer as they do without workers."""

from __future__ import annotations

import io
import multiprocessing
import os
import pickle
import queue
import signal
import time
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from paths import corpus_root
from strategies import bigactor_specs

from checker.cli.main import main
from checker.engine import explore as explore_module
from checker.engine import workers as workers_module
from checker.engine.bigmc_properties import check_model
from checker.engine.budget import stoppable
from checker.engine.explore import Bounds, Stop, explore
from checker.engine.monitors import FCFS
from checker.engine.workers import Processes, cores
from conftest import PAPER
from semantics.bigactors.executions import BigActorSystem
from semantics.bigraphs.bgm import read_model
from semantics.bigraphs.bigraph import Bigraph
from semantics.bigraphs.reactive_system import ReactiveSystem
from semantics.transitions import Label, RuleName, Transition
from specs.language import load_spec, read_spec


def spelled(c) -> tuple:
    b = c if isinstance(c, Bigraph) else getattr(c, "bigraph", None)
    return (b._control, b._parent, b._ports) if b is not None else (c,)


def same_space(ts, **options) -> tuple:
    """The space explored by one process and by two, asserted the same; both."""
    one = explore(ts, workers=1, **options)
    two = explore(ts, workers=2, **options)
    assert two.workers == 2  # they did run
    assert one.keys == two.keys and one.configurations == two.configurations
    # and spelled the same: an equal configuration may name its anonymous nodes apart
    assert [spelled(c) for c in one.configurations] == [spelled(c) for c in two.configurations]
    assert [p and (p[0], str(p[1].label)) for p in one.parent] == [p and (p[0], str(p[1].label)) for p in two.parent]
    assert (one.transitions, one.rules, one.stuck, one.terminal, one.depth) == (
        two.transitions,
        two.rules,
        two.stuck,
        two.terminal,
        two.depth,
    )
    assert (one.complete, one.stop, one.violations.keys()) == (two.complete, two.stop, two.violations.keys())
    return one, two


@pytest.mark.parametrize("path", sorted(PAPER.glob("*.bas")), ids=lambda p: p.stem)
def test_every_paper_example_is_explored_the_same_by_two_workers(path):
    ts = BigActorSystem(load_spec(str(path)))
    one, two = same_space(ts, state_checks=ts.properties(), goals=frozenset({"progress"}), bounds=Bounds(400))
    for s in one.stuck:  # a worker's step is computed again along an execution: the same one
        assert one.path(s).labels == two.path(s).labels and one.path(s).last == two.path(s).last


@pytest.mark.parametrize("name", ["dining.bgm", "airport2.bgm", "wide3.bgm", "diverge.bgm"])
def test_corpus_models_are_explored_the_same_by_two_workers(name):
    path = corpus_root() / "bigmc" / name
    same_space(ReactiveSystem(read_model(path.read_text(), str(path))), bounds=Bounds(1500), keep_edges=True)


def test_a_bgm_property_is_decided_the_same_by_two_workers():
    path = corpus_root() / "bigmc" / "dining.bgm"
    model = read_model(path.read_text())
    (one, (a,)), (two, (b,)) = check_model(model, workers=1), check_model(model, workers=2)
    assert two.workers == 2 and one.states == two.states
    assert a.counterexample.labels == b.counterexample.labels and a.counterexample.last == b.counterexample.last


def test_the_depth_bound_holds_with_workers():
    path = corpus_root() / "bigmc" / "dining.bgm"
    one, _ = same_space(ReactiveSystem(read_model(path.read_text())), bounds=Bounds(max_depth=3))
    assert one.stop == Stop("max-depth", 3)


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(bigactor_specs())
def test_generated_systems_are_explored_the_same_by_two_workers(text):
    ts = BigActorSystem(read_spec(text, "generated.bas", base=Path(__file__).resolve().parent))
    same_space(ts, state_checks=ts.properties(), goals=frozenset({"progress"}), bounds=Bounds(300), stop_early=False)


class Counter:
    """A model of ints: n → n + 1 … up to ``last``; ``fail_at`` raises, ``slow`` sleeps."""

    system = None

    def __init__(self, last: int, fail_at: int | None = None, slow: float = 0.0) -> None:
        self.last, self.fail_at, self.slow = last, fail_at, slow

    def initial_states(self):
        return [0]

    def transitions(self, n):
        if n == self.fail_at:
            raise ValueError(f"no way on from {n}")
        time.sleep(self.slow)
        return [Transition(Label(RuleName.REACT, "", ("inc",)), n + 1, {})] if n < self.last else []

    def explain(self, n):
        return []

    def is_terminal(self, n):
        return True

    def properties(self):
        return ()


def test_the_explorer_and_a_worker_process_share_the_states(monkeypatch):
    """The explorer's process expands what the worker process is not sent: with a small
    DEPTH both have a share, interleaved, and the space is still one process's."""
    monkeypatch.setattr(workers_module, "DEPTH", 4)
    monkeypatch.setattr(workers_module, "HERE", 2)
    here = []
    expand = Processes.expand
    monkeypatch.setattr(Processes, "expand", lambda self, c: here.append(c) or expand(self, c))
    one, _ = same_space(ReactiveSystem(read_model(DINING_5, "dining5.bgm")))
    assert one.states == 3**5 - 1
    assert 0 < len(here) < one.states, (len(here), one.states)


def test_each_process_expands_the_states_it_made_with_what_they_carry(monkeypatch):
    """A state expanded where it was made carries its parent's occurrences, and its own
    are found from them (semantics.bigraphs.reactions); one sent to the other process
    arrives without them.  So each process expands what it made where it can: of the
    explorer's share, all but the few states the worker sent it whole carry them (those
    it remakes from their key carry them too: workers.remade) — and
    what a process gives away whole it forgets (it keeps nothing of its parent), so that
    at the end no state of the space carries anything."""
    monkeypatch.setattr(workers_module, "DEPTH", 16)
    monkeypatch.setattr(workers_module, "HERE", 4)
    carrying = []  # of each state the explorer expands, whether it carries its parent's occurrences
    expand = Processes.expand
    monkeypatch.setattr(
        Processes, "expand", lambda self, c: expand(self, c) if carries(c, carrying) else expand(self, c)
    )
    sent = []
    batch = workers_module.Expansions._batch
    monkeypatch.setattr(
        workers_module.Expansions,
        "_batch",
        lambda self, w, states, cs, keys: (
            sent.extend(i for i in states if self.number.get(i, (0,))[0] != w) or batch(self, w, states, cs, keys)
        ),
    )
    # alone: a result equal to a live bigraph (another exploration's) is that one, which carries nothing
    two = explore(ReactiveSystem(read_model(dining(7), "dining7.bgm")), workers=2)
    assert two.states == 3**7 - 1
    # (given out in order, whoever made them, a half of the explorer's share arrives pickled)
    assert sum(carrying) >= 0.8 * len(carrying) > 200, (sum(carrying), len(carrying))
    assert sent  # the worker was given states the explorer made …
    assert all(c._matched_from is None for c in two.configurations)  # … forgotten there, as the rest


class Idle:
    """A transport that is never used: the order in which states are given out (_take)."""

    workers = 2
    ts = None

    def here(self, c):
        raise AssertionError("not expanded")


@settings(max_examples=300, deadline=None)
@given(
    st.lists(st.tuples(st.sampled_from(["reach", "take"]), st.integers(0, 1), st.integers(1, 6), st.integers(0, 12)))
)
def test_a_worker_process_is_given_states_in_increasing_order_its_own_first(operations):
    """A worker stands for a configuration it made before by that one: right only if it
    expands states in the explorer's order, as one process would (else, found on CI, an
    equal state spelled otherwise).  So each worker process is given states in
    increasing order, each once; its own first, the others' only where it has none
    left below the bound."""
    expansions = workers_module.Expansions(Idle())  # type: ignore[arg-type]
    reached, given = 0, {0: [], 1: []}
    for op, w, count, ahead in operations:
        if op == "reach":  # a new state, numbered above every other, held by w
            expansions.queues[w].append(reached)
            reached += 1
            continue
        own = [i for i in expansions.queues[w] if i < reached - ahead]
        taken = expansions._take(w, count, reached - ahead)
        assert taken == sorted(taken) and len(taken) <= count and all(i < reached - ahead for i in taken)
        assert taken == own[:count] if len(own) >= count else set(own) <= set(taken)  # its own first
        given[w].extend(taken)
    assert given[1] == sorted(set(given[1]))  # increasing, each once
    assert not set(given[0]) & set(given[1])


def test_the_explorer_and_a_slow_worker_explore_one_process_s_space(monkeypatch):
    """Whatever the speeds — the explorer taking the worker's states, the worker the
    explorer's — the space is one process's, spelled the same (the test above's order
    kept: without it, most of these runs differed)."""
    import random

    monkeypatch.setattr(workers_module, "DEPTH", 4)
    monkeypatch.setattr(workers_module, "HERE", 2)
    expand, here = workers_module.Worker.expand, Processes.expand
    monkeypatch.setattr(
        workers_module.Worker, "expand", lambda self, b: time.sleep(random.random() / 100) or expand(self, b)
    )
    monkeypatch.setattr(Processes, "expand", lambda self, c: time.sleep(random.random() / 500) or here(self, c))
    for seed in range(4):
        random.seed(seed)
        same_space(ReactiveSystem(read_model(dining(6), "dining6.bgm")))


def carries(c, carrying: list) -> bool:
    """Whether c carries its parent's occurrences, noted in ``carrying``: built first
    where it is known by its key alone (a result is given them as it is built — the
    explorer's copy too, made by taking the step again: workers.remade)."""
    c._control  # noqa: B018
    carrying.append(c._matched_from is not None)
    return carrying[-1]


def test_a_worker_keeps_what_the_last_states_it_made_carry(monkeypatch):
    """A worker holds every configuration it made, but only the last CARRIED keep their
    parent's occurrences: the rest may never be expanded there."""
    model = read_model(DINING_5, "dining5.bgm")
    ts = ReactiveSystem(model)
    worker = workers_module.Worker(ts, lambda c: c)
    kind, done = worker.expand([(model.agent,)])
    assert kind == "done" and len(worker.held) == 1 + len(done[0][1]) > 3
    carried: list[bool] = []
    assert all(carries(c, carried) for c in worker.held[1:])
    monkeypatch.setattr(workers_module, "CARRIED", 2)
    worker.expand([1])
    made = len(worker.held) - 1 - len(done[0][1])
    assert made >= 2 and all(carries(c, carried) for c in worker.held[-2:])
    assert not any(carries(c, carried) for c in worker.held[:-2])


def test_a_worker_sends_a_result_known_by_its_key_as_that_key():
    """``by_key``: a result a worker knows by its key alone is neither built to be sent
    nor sent whole, but as its key; the explorer's own, remade from its copy of the
    state expanded, is the same bigraph, spelled the same, with the same hash — built
    only when read, and then carrying its parent's occurrences, as where it was made:
    the explorer that takes it from the worker matches it from them, to the same
    steps."""
    model = read_model(DINING_5, "dining5.bgm")
    ts = ReactiveSystem(model)
    worker = workers_module.Worker(ts, lambda c: c, by_key=True)
    worker.expand([(model.agent,)])
    kind, done = worker.expand([1])  # a state that carries its parent's occurrences: results known by key
    parent = worker.held[1]
    known = [(k, step) for k, step in enumerate(done[0][1]) if isinstance(step[3], workers_module.Known)]
    assert kind == "done" and known
    for k, (_, _, n, sent, key) in known:
        assert key is None and worker.held[n].unbuilt  # not built to be sent
        mine = workers_module.remade(ts, parent, k, sent)
        target = ts.transitions(parent)[k].target
        assert mine.unbuilt and hash(mine) == hash(target) and mine == target
        assert spelled(mine) == spelled(target) and not mine.unbuilt
        assert mine._matched_from is not None  # built by taking the step again, it carries its parent's
        whole = Bigraph.trusted(  # the same, carrying nothing: matched whole
            mine.signature, *spelled(mine), mine._site_parent, mine.regions, mine.outer, mine.edges, mine._inner
        )
        assert [(t.label, spelled(t.target)) for t in ts.transitions(mine)] == [
            (t.label, spelled(t.target)) for t in ts.transitions(whole)
        ]
        assert mine._matched_from is None  # read once, as every state's
    # without by_key, each is sent whole (and built to be)
    worker = workers_module.Worker(ts, lambda c: c)
    worker.expand([(model.agent,)])
    _, done = worker.expand([1])
    assert not any(isinstance(step[3], workers_module.Known) for step in done[0][1])


def test_the_explorer_takes_a_parent_s_steps_again_once_for_all_the_targets_it_remakes(monkeypatch):
    """The explorer's copy of a target known by its key is built by taking its parent's
    steps again (remade), and the worker's states it takes are often siblings: the steps
    are kept (Retaken) for the last RETAKEN parents, so that the parent is expanded
    once for all of them — matched whole the second time, it would cost more than the
    first — and each copy is still its own target, spelled the same."""
    model = read_model(DINING_5, "dining5.bgm")
    ts = ReactiveSystem(model)
    worker = workers_module.Worker(ts, lambda c: c, by_key=True)
    worker.expand([(model.agent,)])
    _, done = worker.expand([1, 2])  # states that carry their parents' occurrences: results known by key
    parents = [worker.held[1], worker.held[2]]
    known = [
        [(k, step[3]) for k, step in enumerate(steps) if isinstance(step[3], workers_module.Known)] for _, steps in done
    ]
    assert len(known[0]) >= 2 and known[1]
    taken: list[Bigraph] = []

    class Counted:
        def transitions(self, c):
            taken.append(c)
            return ts.transitions(c)

    def remake(retaken, p):
        copies = [workers_module.remade(retaken, parents[p], k, sent) for k, sent in known[p]]
        assert all(c.unbuilt for c in copies) and all(c._control for c in copies)  # built when read
        return copies

    retaken = workers_module.Retaken(Counted())
    copies = remake(retaken, 0)
    assert taken == [parents[0]]  # once, for all its targets
    expected = ts.transitions(parents[0])
    assert [spelled(c) for c in copies] == [spelled(expected[k].target) for k, _ in known[0]]
    assert all(c._matched_from is not None for c in copies)  # each carrying its parent's occurrences
    monkeypatch.setattr(workers_module, "RETAKEN", 1)
    retaken = workers_module.Retaken(Counted())
    taken.clear()
    for p in (0, 1, 0):
        remake(retaken, p)
    assert taken == [parents[0], parents[1], parents[0]]  # the first parent's steps were let go


def test_where_each_state_is_read_as_it_is_reached_the_workers_send_it_built(monkeypatch):
    """A property checked on each state reads it as it is reached: the explorer would
    build every state remade from a key, taking its step again.  The workers send them
    built there, and by their keys where nothing reads them."""
    remade = []
    made = workers_module.remade
    monkeypatch.setattr(workers_module, "remade", lambda *a: remade.append(a) or made(*a))
    model = read_model((corpus_root() / "bigmc" / "dining.bgm").read_text())
    (space, _) = check_model(model, workers=2)
    assert space.workers == 2 and not remade
    assert explore(ReactiveSystem(model), workers=2).states == 3**5 - 1 and remade


def dining(n: int) -> str:
    """BigMC's dining philosophers (``dining.bgm`` has eight) for n: 3^n − 1 states."""
    return "".join(f"%name P{i}; %name F{i};\n" for i in range(1, n + 1)) + (
        """%passive F : 1; %passive P : 3; %passive Q : 1;
%rule left P[lf,p,rf] || F[lf] -> P[lf,p,rf].F[lf] || Q[lf];
%rule right P[lf,p,rf].F[lf] || F[rf] -> P[lf,p,rf].(F[lf] | F[rf]) || Q[rf];
%rule dropl P[lf,p,rf].(F[lf] | F[rf]) || Q[lf] -> P[lf,p,rf].F[rf] || F[lf];
%rule dropr P[lf,p,rf].F[rf] || Q[rf] -> P[lf,p,rf] || F[rf];
"""
        + " | ".join(f"F[F{i}] | P[F{i},P{i},F{i % n + 1}]" for i in range(1, n + 1))
        + ";\n"
    )


DINING_5 = dining(5)
"""A space wide enough for both the explorer and a worker process to have a share."""


def test_an_error_in_a_worker_is_raised_by_the_explorer():
    with pytest.raises(ValueError, match="no way on from 7"):
        explore(Counter(20, fail_at=7), workers=2)
    assert not multiprocessing.active_children()


def test_a_worker_killed_is_an_error_the_explorer_raises_not_a_wait():
    """A worker the kernel kills (its out-of-memory killer sends SIGKILL) is a resource
    failure: the explorer raises MemoryError, which the command reports as one (exit 3)."""
    ts = BigActorSystem(load_spec(str(PAPER / "ex3_10_grabber.bas")))
    transport = Processes(ts, 2, lambda c: c)
    try:
        os.kill(transport.processes[0].pid, signal.SIGKILL)
        transport.send(1, [(ts.initial_states()[0],)])
        with pytest.raises(MemoryError, match="worker 1 was killed"):
            transport.receive(1)
    finally:
        transport.close()
    assert not multiprocessing.active_children()


def test_a_result_that_cannot_be_read_is_raised_not_waited_for():
    class Broken:
        def recv(self):
            raise pickle.UnpicklingError("truncated")

    inbox: queue.SimpleQueue = queue.SimpleQueue()
    workers_module._collect(Broken(), inbox)  # type: ignore[arg-type]
    kind, error = inbox.get_nowait()
    assert kind == "error" and isinstance(error, pickle.UnpicklingError)


def test_the_time_bound_holds_while_the_explorer_waits_for_the_workers():
    started = time.monotonic()
    space = explore(Counter(10_000, slow=0.2), workers=2, bounds=Bounds(timeout=0.5))
    assert space.stop == Stop("timeout", 0.5) and not space.complete
    assert time.monotonic() - started < 5
    assert not multiprocessing.active_children()  # the workers are stopped


class Wide(Counter):
    """Many initial states, each with one large successor: a worker whose results the
    explorer is not reading yet (it waits for state 0, slow) blocks sending them."""

    def initial_states(self):
        return list(range(200))

    def transitions(self, n):
        if isinstance(n, tuple):
            return []
        if n == 0:
            time.sleep(3)
        return [Transition(Label(RuleName.REACT, "", ("grow",)), (n, b"x" * 1_000_000), {})]


def test_a_worker_blocked_sending_is_stopped_under_the_commands_signal_handlers():
    """Forked, a worker has the command's SIGTERM handler (a request to stop the
    computation): the worker must put the default back, or, blocked in a send, it would
    never end and the explorer would wait for it past the time bound (found on CI)."""

    def hung(signum, frame):
        raise AssertionError("the explorer still waits for its workers")

    previous = signal.signal(signal.SIGALRM, hung)
    signal.alarm(20)
    try:
        started = time.monotonic()
        with stoppable():
            space = explore(Wide(0), workers=2, bounds=Bounds(timeout=1))
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
        left = multiprocessing.active_children()
        for process in left:  # failing, not to hang the suite's end as well
            process.kill()
    assert space.stop == Stop("timeout", 1)
    assert time.monotonic() - started < 5
    assert not left


def test_by_default_the_workers_start_once_the_space_is_large(monkeypatch):
    monkeypatch.setattr(explore_module, "PARALLEL_FROM", 50)
    assert explore(Counter(40), workers=None).workers == 1
    assert explore(Counter(100), workers=None).workers == cores()
    assert explore(Counter(100), workers=None, order="dfs").workers == 1  # breadth-first only


def test_a_monitor_keeps_the_exploration_in_one_process():
    """Monitors read whole transitions, which the workers do not send."""
    ts = BigActorSystem(load_spec(str(PAPER / "ex3_10_grabber.bas")))
    assert explore(ts, check=[FCFS()], workers=2).workers == 1


def test_the_command_says_how_many_workers_expanded_states(capsys):
    out = io.StringIO()
    model = str(corpus_root() / "bigmc" / "dining.bgm")
    assert main(["explore", model, "--workers", "2"], stdout=out) == 1
    assert "2 workers" in out.getvalue().splitlines()[1]
    for wrong in ("none", "0", "-1"):
        assert main(["explore", model, "--workers", wrong]) == 2
        assert f"argument --workers: {wrong}:" in capsys.readouterr().err
