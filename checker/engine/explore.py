"""Exhaustive exploration of a model: every interleaving, breadth-first by default so
that the first violation found has a shortest execution, depth-first on request.

The explorer works on any :class:`~semantics.transitions.Model` (a BigActor, actor or
logical-space system, or a plain BRS read from a BGM file).  States are kept in a visited table keyed by their stable
fingerprints, with exact comparison behind (no two distinct states are merged), and a
parent map, so that every reached state has an execution back to the start.  The
state is the configuration together with the states of the monitors:

* *restricting* monitors (a schedule) prune the steps that break them, counted per
  monitor; a state none of whose steps the schedule allows is stuck;
* *hypotheses* (a theorem's) prune the same way, but they choose executions, not the
  relation: a state is stuck only if no step at all is enabled (Def 3.10);
* *checking* monitors (feedback, partitioning) report the first step that breaks them.

*Reductions*, each applied where it is sound for what the exploration decides, and
reported in ``StateSpace.reductions``:

* ``eta`` — η as a multiset: where no monitor reads the order of the pending requests
  (FCFS does: Def 3.4 is about that order), two configurations that differ only in it
  are one state.  No rule of Fig 3.13 reads the order — ⟨ctr⟩, ⟨obs⟩, ⟨snd⟩, ⟨mgrt⟩
  serve any pending request — and neither do the spec's invariants (they count), so
  such configurations have the same steps, to configurations that again differ only
  there (a bisimulation): every verdict, every stuck configuration up to that order,
  and the length of every shortest counterexample are kept.
* ``por`` — partial-order reduction (checker.engine.partial_order): a state is expanded
  by one step alone where that step is a bigActor's own and nothing checked sees it.
  Every verdict and every stuck configuration are kept; a counterexample to a monitor
  or an invariant is the shortest among the executions explored, which may be longer
  than the shortest of all.

    >>> from specs.language import load_spec
    >>> from semantics.bigactors.executions import BigActorSystem
    >>> space = explore(BigActorSystem(load_spec("paper_examples/ex3_10_grabber.bas")))
    >>> space.states, space.complete, len(space.stuck)
    (7, True, 1)
    >>> print(space.path(space.stuck[0]).labels[0])
    ⟨req : grabberBA, control(GRAB(t0))⟩
"""

from __future__ import annotations

import time
from collections import Counter, deque
from collections.abc import Callable, Hashable, Sequence
from contextlib import ExitStack
from dataclasses import dataclass, field
from typing import Any

from checker.engine.budget import STOPPING, UNBOUNDED, Bounds, Stop, limits, stop_of
from checker.engine.choices import PARALLEL_FROM
from checker.engine.collector import FREEZE_EVERY, kept_out_of_sight
from checker.engine.monitors import Monitor
from checker.engine.partial_order import AmpleSets
from checker.engine.workers import Expansions, Processes, Step, Transport, cores
from semantics import budget
from semantics.transitions import Model, Path, StateProperty

PROGRESS_EVERY = 500
"""``progress`` is called each time the states reached pass a multiple of this (a state's
expansion may add many at once, so not at the multiple itself)."""


@dataclass(frozen=True)
class Violation:
    """A step (or a state) that breaks a property, and the execution that reaches it."""

    state: int
    """The state reached (for a step: its source)."""
    reason: str
    step: Any = None
    """The breaking step, for monitors."""


@dataclass(frozen=True)
class ExpansionCheck:
    """A property of a state that reads its steps (BigMC's ``terminal()``), checked when
    the state is expanded: ``check(state, n)``, n the number of its steps, is None where
    it holds, else why not."""

    name: str
    check: Callable[[Any, int], str | None]


@dataclass
class StateSpace:
    """What an exploration found."""

    ts: Model
    """The model explored."""
    keys: list[Hashable] = field(default_factory=list)
    configurations: list[Any] = field(default_factory=list)
    parent: list[tuple[int, Any] | None] = field(default_factory=list)
    depth: list[int] = field(default_factory=list)
    edges: list[tuple[int, str, int]] = field(default_factory=list)
    transitions: int = 0
    rules: Counter = field(default_factory=Counter)
    pruned: Counter = field(default_factory=Counter)
    """How many steps each restricting monitor cut (a schedule, a theorem's hypothesis)."""
    first_cut: dict[str, str] = field(default_factory=dict)
    """Why each restricting monitor cut the first step it cut, in exploration order."""
    stuck: list[int] = field(default_factory=list)
    terminal: list[int] = field(default_factory=list)
    violations: dict[str, Violation] = field(default_factory=dict)
    complete: bool = True
    stop: Stop | None = None
    """Why exploration stopped early: a bound, or an interruption."""
    reductions: tuple[str, ...] = ()
    """The reductions the exploration applied (see the module's docstring)."""
    reduced: int = 0
    """How many states the partial-order reduction expanded by one step alone."""
    workers: int = 1
    """How many processes expanded states (checker.engine.workers)."""
    symmetric: int = 0
    """With a symmetry: the states the orbits explored hold, together (each orbit is
    one state of ``states``); 0 without one."""
    symmetries: int = 1
    """The order of the symmetry group (1: none)."""
    elapsed: float = 0.0

    @property
    def states(self) -> int:
        return len(self.configurations)

    @property
    def max_depth(self) -> int:
        return max(self.depth, default=0)

    def path(self, state: int) -> Path:
        """The execution from the start to ``state``."""
        steps = []
        while (step := self.parent[state]) is not None:
            state, t = step
            # a worker's step is computed again, where an execution goes through it
            steps.append(t.resolve(self.ts, self.configurations[state]) if isinstance(t, Step) else t)
        return Path(self.configurations[state], tuple(steps[::-1]))


def explore(
    ts: Model,
    *,
    restrict: Sequence[Monitor] = (),
    hypotheses: Sequence[Monitor] = (),
    check: Sequence[Monitor] = (),
    state_checks: Sequence[StateProperty] = (),
    expansion_checks: Sequence[ExpansionCheck] = (),
    order: str = "bfs",
    bounds: Bounds = UNBOUNDED,
    keep_edges: bool = False,
    progress: Callable[[StateSpace], None] | None = None,
    goals: frozenset[str] = frozenset(),
    stop_early: bool = True,
    partial_order: bool = False,
    workers: int | None = 1,
    ray: str | None = None,
    symmetry: Sequence[Callable[[Any], Any]] = (),
) -> StateSpace:
    """Explore every state ``ts`` can reach under the restricting monitors.

    ``state_checks`` are properties of states, each checked at every state reached;
    ``expansion_checks`` at every state expanded (no partial order then).  A stuck state (no step allowed, not terminal) is recorded in
    ``stuck``, and, if ``"progress"`` is a goal, as a violation of progress.  When every
    goal has a violation, there is nothing more to learn and exploration stops (unless
    ``stop_early`` is false: then every stuck state is found).  ``partial_order``: expand
    by one step where checker.engine.partial_order allows.  ``workers``: processes that
    expand states ahead (checker.engine.workers), breadth-first only; None: the
    machine's cores once the space passes ``PARALLEL_FROM`` states.  ``ray``: the
    workers are Ray actors on the cluster at that address (checker.engine.on_ray;
    ``"local"``: a Ray instance on this machine), as many as ``workers`` or as the
    cluster has CPUs.  ``symmetry``: the other elements π of a group of symmetries of the
    model (each commutes with every step and keeps every property and monitor state),
    each given as the function from a configuration c to the key of π(c) (what the
    visited set holds: π(c) itself where configurations are their own keys), one
    state explored per orbit; the monitors must keep no state that a symmetry would
    move.  Ctrl-C stops cleanly: the space says ``stop = "interrupted"``."""
    monitors = [*restrict, *hypotheses, *check]
    pruning = [*restrict, *hypotheses]
    space = StateSpace(ts)
    unordered = _eta_as_multiset(ts, monitors)
    # the reduction knows what state_checks see, not what expansion checks read: it stays off with them
    ample = AmpleSets(ts, monitors, state_checks) if partial_order and not expansion_checks else None
    if ample is not None and not ample.applies:
        ample = None
    space.reductions = ("eta",) * (unordered is not None)

    config_key = _itself if unordered is None else unordered
    # the workers report steps, not transitions: enough unless a monitor or the reduction reads them
    parallel = order == "bfs" and not monitors and not ample
    wanted = (cores() if workers is None else workers) if parallel else 1
    parallel_from = PARALLEL_FROM if workers is None and ray is None else 0
    expansions: Expansions | None = None

    started = time.monotonic()
    index: dict[Hashable, int] = {}

    def add(key, config, parent, depth) -> int | None:
        if key in index:
            return None
        if bounds.max_states is not None and len(space.configurations) >= bounds.max_states:
            space.complete = False
            space.stop = space.stop or Stop("max-states", bounds.max_states)
            return None
        index[key] = len(space.configurations)
        if index[key] and index[key] % FREEZE_EVERY == 0:
            freeze()  # what the space keeps, out of the collector's sight
        if symmetry:  # its orbit: every image is this state (the images may coincide)
            images = {key[0]} | {image(config) for image in symmetry}
            for image in images:
                index.setdefault((image, key[1]), index[key])
            space.symmetric += len(images)
        space.keys.append(key)
        space.configurations.append(config)
        space.parent.append(parent)
        space.depth.append(depth)
        for p in state_checks:
            if p.name not in space.violations:
                reason = p.check(config)
                if reason is not None:
                    space.violations[p.name] = Violation(index[key], reason)
        return index[key]

    frontier: deque[int] = deque()
    reported = 0  # the multiple of PROGRESS_EVERY last reported
    with limits(bounds.timeout, bounds.max_memory_mb), kept_out_of_sight() as freeze, ExitStack() as pool:
        try:
            for c0 in ts.initial_states():  # within the bounds: a monitor's start may be costly (areas)
                s0 = add((config_key(c0), tuple(m.start(ts.system, c0) for m in monitors)), c0, None, 0)
                if s0 is not None:
                    frontier.append(s0)
            while frontier:
                if stop_early and goals and goals <= space.violations.keys():
                    break
                s = frontier.popleft() if order == "bfs" else frontier.pop()
                if bounds.max_depth is not None and space.depth[s] >= bounds.max_depth:
                    space.complete = False
                    space.stop = space.stop or Stop("max-depth", bounds.max_depth)
                    continue
                budget.check()
                c, states = space.configurations[s], space.keys[s][1]  # the configuration reached, not its key
                states_before = space.states
                allowed = False  # whether the relation (the schedule) allows some step
                if expansions is None and parallel and (wanted > 1 or ray) and space.states >= parallel_from:
                    # a state read as it is reached is built there: then the workers send it built
                    by_key = not (state_checks or expansion_checks or symmetry)
                    expansions = pool.enter_context(
                        Expansions(_transport(ts, workers, wanted, config_key, ray, by_key))
                    )
                    space.workers = expansions.transport.workers
                ahead = None  # the transitions with their targets' keys, if computed ahead
                if expansions is not None:
                    ahead = expansions.of(s, space.configurations, space.keys)
                    steps = ahead.steps  # in their order: the reduction, which reorders, is off
                else:
                    steps = ts.transitions(c)
                for p in expansion_checks:
                    if p.name not in space.violations and (reason := p.check(c, len(steps))) is not None:
                        space.violations[p.name] = Violation(s, reason)
                first = ample.steps(c, steps) if ample is not None else []
                if first:  # C3: they alone, if each leads somewhere new
                    steps = [*first, *(t for t in steps if all(t is not u for u in first))]
                for n, t in enumerate(steps):
                    if first and n == len(first) and space.states - states_before == n:
                        space.reduced += 1
                        break
                    new_states = []
                    broken = None
                    for k, m in enumerate(pruning):
                        step = m.step(ts.system, states[k], c, t)
                        if not step.ok:
                            broken = m
                            break
                        new_states.append(step.state)
                    if broken is None or broken in hypotheses:
                        allowed = True
                    if broken is not None:
                        space.pruned[broken.name] += 1
                        space.first_cut.setdefault(broken.name, step.reason or "")
                        continue
                    for k, m in enumerate(check, start=len(pruning)):
                        step = m.step(ts.system, states[k], c, t)
                        if not step.ok and m.name not in space.violations:
                            space.violations[m.name] = Violation(s, step.reason, t)
                        new_states.append(step.state if step.ok else states[k])
                    space.transitions += 1
                    space.rules[t.label.name] += 1
                    key = (config_key(t.target) if ahead is None else ahead.keys[n], tuple(new_states))
                    target = index.get(key)
                    if target is None:
                        target = add(key, t.target, (s, t), space.depth[s] + 1)
                        if target is not None:
                            frontier.append(target)
                    if ahead is not None and expansions is not None and target is not None:
                        expansions.holds(target, space.configurations[target], ahead.held[n])
                    if keep_edges and target is not None:
                        space.edges.append((s, str(t.label), target))
                if not allowed:
                    if ts.is_terminal(c):
                        space.terminal.append(s)
                    else:
                        space.stuck.append(s)
                        if "progress" in goals and "progress" not in space.violations:
                            space.violations["progress"] = Violation(s, _stuck_reason(len(steps), restrict))
                if progress is not None and space.states >= reported + PROGRESS_EVERY:
                    reported = space.states - space.states % PROGRESS_EVERY
                    progress(space)
        except STOPPING as e:  # a bound, or Ctrl-C, even in the middle of a step
            space.complete = False
            space.stop = stop_of(e)
    if space.reduced:  # it applied where it took a step alone somewhere
        space.reductions += ("por",)
    if symmetry:
        space.reductions += ("symmetry",)
        space.symmetries = len(symmetry) + 1
    if frontier and space.stop is None:
        space.complete = False
        space.stop = Stop("violated")
    space.elapsed = time.monotonic() - started
    return space


def _transport(ts: Model, workers: int | None, wanted: int, config_key, ray: str | None, by_key: bool) -> Transport:
    if ray is None:
        return Processes(ts, wanted, config_key, by_key)
    from checker.engine.on_ray import RayActors

    return RayActors(ts, workers, config_key, ray)


def _itself(c: Any) -> Any:
    return c


def _eta_as_multiset(ts: Model, monitors: Sequence[Monitor]) -> Callable[[Any], Any] | None:
    """The configuration with η in a canonical order, where that is sound: the model
    offers it (its rules do not read the order), and no monitor reads it."""
    if not getattr(ts, "eta_as_multiset", False) or any(m.reads_request_order for m in monitors):
        return None
    return ts.without_request_order  # type: ignore[attr-defined]


def _stuck_reason(enabled: int, restrict: Sequence[Monitor]) -> str:
    """Why a state with no step allowed is stuck: Def 3.10's unsafety (no rule applies),
    or a dead end of the schedule (rules apply, the schedule allows none of them)."""
    if enabled:
        names = ", ".join(m.name for m in restrict)
        return (
            f"the schedule ({names}) allows none of the {enabled} steps enabled here: a dead end of the "
            "schedule, not Def 3.10's unsafety (some rule applies)"
        )
    return "no rule applies and the configuration is not terminal (Def 3.10)"
