"""Laws over generated BigActor systems (tests/strategies.py: bigActors in bags of a room,
observing, grabbing tokens that may be nowhere, sending, creating children): the
explorer against a plain breadth-first search of ``successors`` (every configuration
once, none lost, shortest counterexamples), and the trace checker against the runs the
semantics makes."""

from __future__ import annotations

from pathlib import Path

from hypothesis import given, reject, settings
from hypothesis import strategies as st
from strategies import bigactor_specs

from checker.engine.explore import explore
from checker.engine.scheduling import SeededScheduler
from checker.engine.simulate import simulate
from checker.traces.check import check_trace
from checker.traces.reading import Event, Trace
from checker.traces.writing import events
from semantics.bigactors.executions import BigActorSystem, successors
from specs.language import read_spec

TESTS = Path(__file__).resolve().parent
LAWS = settings(max_examples=80, deadline=None)


def read(text: str):
    return read_spec(text, "generated.bas", base=TESTS)


ORACLE_UP_TO = 20_000
"""Configurations the oracle enumerates at most: a program has no loop, so every space
is finite, but a rare one — children created, each with its sends and grabs, η in
order — has millions (one grew past 9 GB in the suite); such a system is not an
example (hypothesis.reject), the others are most of them small (dozens of states)."""


def reachable(system) -> dict:
    """Every configuration reachable from c0, with its breadth-first depth: the oracle."""
    depth = {system.initial(): 0}
    frontier = [system.initial()]
    while frontier:
        following = []
        for c in frontier:
            for t in successors(system, c):
                if t.target not in depth:
                    depth[t.target] = depth[c] + 1
                    following.append(t.target)
                    if len(depth) > ORACLE_UP_TO:
                        reject()
        frontier = following
    return depth


@LAWS
@given(bigactor_specs())
def test_exploration_visits_every_reachable_configuration_once(text):
    system = read(text)
    oracle = reachable(system)
    full = BigActorSystem(system, eta_as_multiset=False)
    for order in ("bfs", "dfs"):
        space = explore(full, order=order)
        assert space.complete and space.reductions == ()
        assert sorted(map(repr, space.configurations)) == sorted(map(repr, oracle))
        ends = {s for s, c in enumerate(space.configurations) if not successors(system, c)}
        assert ends == set(space.terminal) | set(space.stuck)
        assert all(space.configurations[s].is_terminal() for s in space.terminal)


@LAWS
@given(bigactor_specs())
def test_a_progress_counterexample_is_a_shortest_execution_to_a_stuck_configuration(text):
    system = read(text)
    oracle = reachable(system)
    stuck = [d for c, d in oracle.items() if not successors(system, c) and not c.is_terminal()]
    space = explore(BigActorSystem(system), goals=frozenset({"progress"}))
    if stuck:
        path = space.path(space.violations["progress"].state)
        assert len(path) == min(stuck) and not successors(system, path.last)
    else:
        assert "progress" not in space.violations and space.complete


@LAWS
@given(bigactor_specs(), st.integers(0, 1000), st.booleans())
def test_every_run_is_a_trace_the_checker_accepts(text, seed, with_states):
    system = read(text)
    run = simulate(BigActorSystem(system), SeededScheduler(system, seed, "any").choose, max_steps=200)
    found = events(run.path, states=with_states)
    trace = Trace("<run>", {"semantics": "bigactor"}, [Event(k, e) for k, e in enumerate(found, start=2)])
    verdict = check_trace(system, trace)
    assert verdict.verdict == "accepted", verdict.reasons
    assert len(verdict.derivation) == len(run.path)
