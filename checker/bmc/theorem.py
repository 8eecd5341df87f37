"""Theorems 3.2–3.4 and their repairs within K steps (``bigactor bmc --theorem``).

A theorem's hypotheses on c0 choose the initial configurations it speaks of (each member
of a family is judged alone).  Its hypotheses on executions — FCFS, feedback, atomic
read-write, partitioning, a single bigActor, a total host language — are explore's
monitors (checker/engine/monitors.py), run on the executions z3 proposes, not encoded:
z3 is asked for an execution of at most K steps to a configuration that breaks the
conclusion (an unsafe one, Def 3.10; for 3.3r and 3.4r, messages left to bigActors that
have ended excused), its steps are taken again by the rules — every way they can be
where η's order tells them apart, which the monitors read — and if no way keeps every
hypothesis, the shortest prefix none keeps is cut from z3's problem and z3 is asked
again.  The answer is the shortest execution within the hypotheses that breaks the
conclusion, as ``explore --theorem T --max-depth K`` finds it (tests/test_bmc.py), or
none within K.  The proof obligations (``current-observations``) are explore's.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from checker.bmc.encoding import Encoding
from checker.bmc.ground import OutsideFragment, ground
from checker.bmc.search import EncodingDisagrees, replay, solve
from checker.engine.budget import STOPPING, Stop, stop_of
from checker.engine.choices import BMC_THEOREMS
from checker.engine.explore import Bounds
from checker.engine.monitors import Monitor
from checker.engine.theorems import HYPOTHESES, LETTERS_LEFT, STRICT, hypotheses_of, terminal_but_for_letters
from semantics.bigactors.configuration import Configuration
from semantics.bigactors.executions import explain, successors
from semantics.bigactors.system import System
from semantics.transitions import Path

THEOREMS = BMC_THEOREMS
"""The theorems bmc decides: those whose conclusion is a configuration's safety.  3.1 and
3.1r speak of areas over the whole state space, and Ch. 5's of logical space: explore's."""


@dataclass
class TheoremFinding:
    theorem: str
    verdict: str
    """``violated``, ``none`` (within K), ``vacuous`` (no c0 meets the hypotheses on
    c0, or none of their steps keeps those on executions) or ``unknown`` (a bound)."""
    reason: str
    hypotheses: list[str]
    initial: list[tuple[str, int, int]]
    """Each hypothesis on c0: how many initial configurations meet it, of how many."""
    counterexample: Path | None = None
    state: Configuration | None = None
    details: list[str] = field(default_factory=list)
    cut: int = 0
    """How many executions z3 proposed that a hypothesis rules out."""
    elapsed: float = 0.0
    stop: Stop | None = None


def bmc_theorem(
    system: System,
    theorem: str,
    depth: int,
    without: frozenset[str] = frozenset(),
    progress: Callable[[str], None] | None = None,
) -> TheoremFinding:
    """Theorem ``theorem`` on every execution of at most ``depth`` steps (``without``:
    hypotheses left out); ``progress`` is told each depth and each cut."""
    import z3

    if theorem not in THEOREMS:
        raise OutsideFragment(
            f"bmc decides Theorems {', '.join(THEOREMS)}, whose conclusion is a configuration's safety; Theorem "
            f"{theorem} is explore's (bigactor explore SPEC --theorem {theorem})"
        )
    unknown = sorted(without - set(HYPOTHESES[theorem]))
    if unknown:
        raise OutsideFragment(f"Theorem {theorem} has no hypothesis {', '.join(unknown)}")
    started = time.monotonic()
    starts = list(system.initial_configurations())
    judged = [(c, hypotheses_of(theorem, system, c, without, Bounds())) for c in starts]
    kept, monitors, _ = judged[0][1]
    names = [STRICT.get(h, m.name) for h, m in zip(kept, monitors, strict=True)]
    texts = [text for text, _ in judged[0][1][2]]
    initial = [
        (text, sum(1 for _, (_, _, on_c0) in judged if on_c0[k][1]), len(starts)) for k, text in enumerate(texts)
    ]
    members = [c for c, (_, _, on_c0) in judged if all(ok for _, ok in on_c0)]
    finding = TheoremFinding(
        theorem, "none", f"no execution within the hypotheses breaks it within {depth} steps", names, initial
    )
    if not members:
        finding.verdict, finding.reason = "vacuous", "no initial configuration meets the hypotheses on c0"
        return finding
    if not any(_kept_steps(system, monitors, c) for c in members) and any(successors(system, c) for c in members):
        finding.verdict, finding.reason = "vacuous", "every step from c0 leaves the hypotheses"
        return finding
    letters = theorem in LETTERS_LEFT
    reached = -1
    try:
        g = ground(system, members, depth)
        encoding = Encoding(g)
        solver = z3.SolverFor("QF_LIA")
        solver.add(encoding.domains(0), encoding.initial())
        for i in range(depth):
            bad = encoding.stuck(i, letters)
            while not z3.is_false(z3.simplify(bad)):
                solver.push()
                solver.add(bad)
                answer = solve(solver)
                model = solver.model() if answer == z3.sat else None
                solver.pop()
                if model is None:
                    break
                if progress is not None:
                    progress(f"depth {i} of {depth}, {finding.cut} executions cut by a hypothesis")
                path = replay(system, encoding, model, i, members, monitors)
                if isinstance(path, int):  # no way of the first `path` steps keeps the hypotheses
                    solver.add(z3.Not(_prefix(encoding, model, path)))
                    finding.cut += 1
                    continue
                c = path.last
                excused = terminal_but_for_letters(c) if letters else c.is_terminal()
                if excused or successors(system, c):
                    raise EncodingDisagrees(f"z3's unsafe configuration after {i} steps is not unsafe")
                finding.verdict = "violated"
                finding.reason = "no rule applies and the configuration is not terminal (Def 3.10)"
                finding.counterexample, finding.state = path, c
                finding.details = [str(r) for r in explain(system, c)]
                finding.elapsed = time.monotonic() - started
                return finding
            reached = i
            solver.add(encoding.step(i))
    except STOPPING as e:
        finding.stop = stop_of(e)
        finding.verdict = "unknown"
        within = f"none within {reached} steps" if reached >= 0 else "not decided"
        finding.reason = f"{within}: stopped at {finding.stop}"
    finding.elapsed = time.monotonic() - started
    return finding


def _kept_steps(system: System, monitors: Sequence[Monitor], c0: Configuration) -> bool:
    states = [m.start(system, c0) for m in monitors]
    return any(
        all(m.step(system, s, c0, t).ok for m, s in zip(monitors, states, strict=True)) for t in successors(system, c0)
    )


def _prefix(encoding: Encoding, model, steps: int):
    """The model's initial state and its first ``steps`` choices: an execution prefix."""
    import z3

    s0 = encoding.state(0)
    start = [s0[k] == model.eval(s0[k], model_completion=True) for k in (*encoding.valued, *encoding.counted)]
    chosen = [encoding.choices[j] == encoding.chosen(model, j) for j in range(steps)]
    return z3.And(start + chosen)
