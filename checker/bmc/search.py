"""The shortest violation within K steps (``bigactor bmc``), found by z3 and replayed
through the rules.

Depth by depth, state i is asked to be bad — stuck (Def 3.10) for ``progress``, where
``explore --max-depth K`` asks it too: at the configurations within K−1 steps, which it
expands; an invariant broken, at those within K steps — so the first answer is a
shortest counterexample.  Its steps are then taken again by the semantics itself
(:func:`~semantics.bigactors.executions.successors`), the one whose target has the
model's components each time, and the last configuration is checked again the way
``explore`` checks it: what bmc prints is an execution of the rules, never only a model
of the encoding.  A disagreement is a bug of the encoding, said as one
(:class:`EncodingDisagrees`).

    >>> from specs.language import load_spec
    >>> report = bmc(load_spec("paper_examples/ex3_10_grabber.bas"), ["progress"], 5)
    >>> [(f.name, f.verdict, len(f.counterexample or ())) for f in report.findings]
    [('progress', 'violated', 4)]
    >>> [f.verdict for f in bmc(load_spec("paper_examples/ex3_10_grabber.bas"), ["progress"], 4).findings]
    ['none']
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from checker.bmc.encoding import Encoding
from checker.bmc.ground import Ground, OutsideFragment, ground
from checker.engine.budget import STOPPING, Stop, stop_of
from semantics import budget
from semantics.bigactors.configuration import Configuration
from semantics.bigactors.executions import explain, successors
from semantics.bigactors.system import System
from semantics.transitions import Path

BMC_PROPERTIES = ("progress",)
"""The built-in properties bmc decides (besides a spec's invariants): the others are
properties of executions, which explore's monitors follow."""


class EncodingDisagrees(AssertionError):
    """z3's execution is not one the rules take: a bug of the encoding."""


@dataclass
class Finding:
    name: str
    verdict: str
    """``violated``, or ``none``: no violation within the depth."""
    reason: str = ""
    counterexample: Path | None = None
    state: Configuration | None = None
    details: list[str] = field(default_factory=list)


@dataclass
class BmcReport:
    depth: int
    ground: Ground | None
    """None when a bound stopped the search while the instances were being found."""
    findings: list[Finding]
    elapsed: float
    solving: float
    stop: Stop | None = None
    """The bound or signal that stopped the search before the depth, if one did."""


def bmc(
    system: System,
    names: Sequence[str],
    depth: int,
    initial: Sequence[Configuration] | None = None,
    progress: Callable[[str], None] | None = None,
) -> BmcReport:
    """Each property of ``names`` (``progress``, or an invariant of the spec) decided on
    every execution of at most ``depth`` steps from ``initial`` (the spec's initial
    configurations by default); ``progress`` is told each depth as it is reached."""
    import z3

    started = time.monotonic()
    starts = list(initial) if initial is not None else list(system.initial_configurations())
    invariants = {i.name: i for i in system.invariants}
    unknown = [n for n in names if n not in BMC_PROPERTIES and n not in invariants]
    if unknown:
        raise OutsideFragment(
            f"{', '.join(unknown)}: bmc decides progress and the spec's invariants; the properties of executions "
            "(feedback, fcfs, …) are explore's"
        )
    found: dict[str, Finding] = {}
    solving, reached = 0.0, -1  # the depth every property has been decided to
    g: Ground | None = None
    stop = None
    try:
        g = ground(system, starts, depth)
        encoding = Encoding(g)
        solver = z3.SolverFor("QF_LIA")  # 2–3 times faster here than the default portfolio
        solver.add(encoding.domains(0), encoding.initial())
        for i in range(depth + 1):
            if progress is not None:
                progress(f"depth {i} of {depth}, {len(g.instances)} ground instances, {solving:.1f} s in z3")
            for name in names:
                if name in found or (name == "progress" and i == depth):
                    continue
                bad = encoding.stuck(i) if name == "progress" else encoding.violates(i, invariants[name])
                if z3.is_false(z3.simplify(bad)):
                    continue
                solver.push()
                solver.add(bad)
                t0 = time.monotonic()
                answer = solve(solver)
                solving += time.monotonic() - t0
                if answer == z3.sat:
                    found[name] = _finding(system, encoding, solver.model(), i, name, starts)
                solver.pop()
            reached = i
            if i < depth and len(found) < len(names):
                solver.add(encoding.step(i))
    except STOPPING as e:
        stop = stop_of(e)
    findings = []
    for n in names:
        if n in found:
            findings.append(found[n])
        elif stop is None:
            findings.append(Finding(n, "none", f"no violation within {depth} steps"))
        else:
            within = f"no violation within {reached} steps" if reached >= 0 else "not decided"
            findings.append(Finding(n, "unknown", f"{within}: stopped at {stop}"))
    return BmcReport(depth, g, findings, time.monotonic() - started, solving, stop)


def solve(solver):
    """solver.check(), interrupted when the command's budget is (``--timeout``,
    ``--max-memory``, Ctrl-C: semantics.budget), which then raises as everywhere."""
    import z3

    done = threading.Event()

    def watch() -> None:
        while not done.wait(0.05):
            if budget.stopped() is not None:
                solver.ctx.interrupt()
                return

    watcher = threading.Thread(target=watch, daemon=True)
    watcher.start()
    try:
        answer = solver.check()
    finally:
        done.set()
        watcher.join()
    budget.check()
    if answer == z3.unknown:
        raise RuntimeError(f"z3 gave no answer: {solver.reason_unknown()}")
    return answer


def replay(
    system: System, encoding: Encoding, model, last: int, starts: Sequence[Configuration], monitors: Sequence = ()
) -> Path | int:
    """The first ``last`` steps of the model's execution taken by the rules, every way
    that keeps every monitor (equal components, but η in another order, are other ways:
    FCFS reads that order): a path when one way gets to the end, else how many steps no
    way gets past.  A step no rule takes at all is :class:`EncodingDisagrees`."""
    values, counts = encoding.decoded(model, 0)
    c0 = next((c for c in starts if encoding.agrees(c, values, counts)), None)
    if c0 is None:
        raise EncodingDisagrees("z3's state 0 is no initial configuration")
    start = tuple(m.start(system, c0) for m in monitors)
    ways: dict[tuple, Path] = {(c0, start): Path(c0)}
    for j in range(1, last + 1):
        values, counts = encoding.decoded(model, j)
        after: dict[tuple, Path] = {}
        matched = False
        for (c, states), path in ways.items():
            for t in successors(system, c):
                if not encoding.agrees(t.target, values, counts):
                    continue
                matched = True
                steps = [m.step(system, s, c, t) for m, s in zip(monitors, states, strict=True)]
                if all(step.ok for step in steps):
                    after.setdefault((t.target, tuple(step.state for step in steps)), path.then(t))
        if not matched:
            instance = encoding.ground.instances[encoding.chosen(model, j - 1)]
            raise EncodingDisagrees(f"step {j} of z3's execution, {instance.label}, is no step of the rules")
        if not after:
            return j
        # without a monitor every way is as good: one is followed
        ways = after if monitors else dict([next(iter(after.items()))])
    return next(iter(ways.values()))


def _finding(system: System, encoding: Encoding, model, last: int, name: str, starts) -> Finding:
    path = replay(system, encoding, model, last, starts)
    assert isinstance(path, Path), "with no monitor, every step z3 takes is a way"
    c = path.last
    if name == "progress":
        if c.is_terminal() or successors(system, c):
            raise EncodingDisagrees(f"z3's stuck configuration after {last} steps is not stuck")
        reason = "no rule applies and the configuration is not terminal (Def 3.10)"
        return Finding(name, "violated", reason, path, c, [str(r) for r in explain(system, c)])
    invariant = next(i for i in system.invariants if i.name == name)
    broken = invariant.check(c)
    if broken is None:
        raise EncodingDisagrees(f"invariant {name} holds at z3's configuration after {last} steps")
    return Finding(name, "violated", broken, path, c)
