"""Theorems 3.1–3.4, Thm 5.3 and Thm 5.4 checked, not assumed (D11).

A theorem's hypotheses on executions are monitors that restrict exploration to the
executions satisfying them; its hypotheses on c0 are checked on c0; its conclusion is
checked in every configuration those executions reach.  The report says how much was
explored, whether anything satisfied the hypotheses (vacuity is a warning, not a
pass), and any execution that satisfies them all but breaks the conclusion, shortest
first: then the theorem, as stated, is false for this system.

* 3.1 — Â_a ∩ Ô_a' = ∅ for all a ≠ a' ⇒ no back-channelling;
* 3.2 — a single feedback bigActor, FCFS, η = μ = ∅ and c0 safe ⇒ every c_n safe;
* 3.3 — FCFS, atomic read-write, every bigActor feedback, η = μ = ∅, c0 safe ⇒ safe;
* 3.4 — FCFS, partitioning, every bigActor feedback, η = μ = ∅, c0 safe ⇒ safe;
* 3.1r — the repaired 3.1 (docs/ERRATA.md E6, E7, E13, E14): Â⁺_a ∩ Ô⁺_a' = ∅ for all
  a ≠ a', where Â⁺_a is every part of the configuration a's steps change and Ô⁺_a' every
  part a''s queries read, over every configuration reached ⇒ no back-channelling; it
  checks its proof obligation, ``query-frame``, as it goes;
* 3.2r, 3.3r, 3.4r — the repaired statements (docs/ERRATA.md E1–E4): FCFS, and for 3.3
  atomic read-write, as the strict disciplines, the host language total; for 3.3r and
  3.4r, messages left to bigActors that have ended allowed at the end; 3.2r and 3.3r
  check their proof obligation, ``current-observations``, as they go;
* 5.3 — an agent that observes and then requests a control has a trajectory from c0 in
  which the request is made and actuated: searched for, the shortest one reported
  (logical-space specs);
* 5.4 — S0 consistent, the agents follow a partitioning control (Def 5.15), every
  environmental action unobtrusive (Def 5.14) ⇒ every pending, logically executable
  control request can be actuated (logical-space specs).


    >>> from specs.language import load_spec
    >>> report = check_theorem("3.1", load_spec("paper_examples/ex3_9_backchannel.bas"))
    >>> report.verdict, report.details[0]
    ('holds', 'Â(a) ∩ Ô(a2) = ∅: a cannot back-channel to a2')
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace

from checker.engine.budget import STOPPING, limits, stop_of
from checker.engine.choices import REDUCTIONS, THEOREMS
from checker.engine.explore import Bounds, StateSpace, explore
from checker.engine.monitors import (
    FCFS,
    AtomicReadWrite,
    CurrentObservations,
    Feedback,
    Monitor,
    OldestFirst,
    Partitioning,
    SingleActor,
    TotalHost,
    undefined_host_step,
)
from checker.engine.properties import (
    NoBackchannel,
    QueryFrame,
    ReachedInfluence,
    Verdict,
    backchannel_pairs,
    reached_area_pairs,
    verdicts,
    verdicts_without_violation,
)
from semantics.bigactors.configuration import Configuration
from semantics.bigactors.executions import BigActorSystem, is_safe
from semantics.bigactors.system import System
from semantics.logical_space.system import SpatialSystem
from semantics.transitions import RuleName, StateProperty
from semantics.words import plural

REPAIRED: dict[str, str] = {"3.1r": "3.1", "3.2r": "3.2", "3.3r": "3.3", "3.4r": "3.4"}
"""The repaired statements (docs/ERRATA.md), each of the theorem it repairs.  3.2r–3.4r:
the thesis's hypotheses with FCFS (and, for 3.3, atomic read-write) as the strict
disciplines — the ones the proofs use — whatever the readings say of the definitions,
and the host language total (TotalHost), which the proof of 3.2 assumes.  3.1r: the
areas taken as the parts a bigActor's steps change and its queries read, over every
configuration the system reaches (E6, E7, E13, E14)."""
STRICT = {
    "strict-fcfs": "fcfs, strictly (nothing younger is served while an older request waits)",
    "strict-atomic-rw": "atomic-rw, strictly (no other bigActor acts inside an open window)",
}
HYPOTHESES: dict[str, tuple[str, ...]] = {
    "3.1": ("disjoint-areas",),
    "3.2": ("single-actor", "feedback", "fcfs", "empty-start", "safe-start"),
    "3.3": ("fcfs", "atomic-rw", "feedback", "empty-start", "safe-start"),
    "3.4": ("fcfs", "partitioning", "feedback", "empty-start", "safe-start"),
    "5.3": (),
    "5.4": ("partitioning-control", "unobtrusive", "consistent-start"),
    "3.1r": ("disjoint-reached-areas",),
    "3.2r": ("single-actor", "feedback", "strict-fcfs", "total-host", "empty-start", "safe-start"),
    "3.3r": ("strict-fcfs", "strict-atomic-rw", "feedback", "total-host", "empty-start", "safe-start"),
    "3.4r": ("strict-fcfs", "partitioning", "feedback", "total-host", "empty-start", "safe-start"),
}
"""Each theorem's hypotheses, by the names ``without`` (``--without``) drops them by: a
hypothesis is worth stating only if some system needs it, which dropping it shows."""


@dataclass
class TheoremReport:
    theorem: str
    hypotheses: list[str]
    initial: list[tuple[str, bool]]
    """The hypotheses on c0, each with whether it holds."""
    space: StateSpace
    conclusion: Verdict
    vacuous: bool
    details: list[str] = field(default_factory=list)
    monitors: list[Monitor] = field(default_factory=list)
    """The hypotheses on executions, as monitors."""
    why_vacuous: str = ""
    """Why nothing is tested when the hypotheses on c0 hold but the theorem has its own
    reason to say nothing (5.3, 5.4: no control request); read only when vacuous."""
    summary: str = ""
    """What "holds" means, when it is not "true in every configuration reached" (5.3)."""
    violations: list[Verdict] = field(default_factory=list)
    """Every configuration reached within the hypotheses where the conclusion fails,
    each with a shortest execution to it (the first is ``conclusion``'s)."""
    start: Configuration | None = None
    """The configuration the executions start from (c0, unless a session's)."""
    obligations: list[Verdict] = field(default_factory=list)
    """The invariants the repaired statement's proof rests on (OBLIGATIONS), each checked
    in every configuration the hypotheses reach."""
    dropped: tuple[str, ...] = ()
    """The hypotheses left out (``without``): the report is then about a weaker theorem."""

    def trail(self, system: System, steps: list) -> list[list[str]]:
        """Each hypothesis monitor's state after each step of ``steps`` (from the start), in words."""
        c = self.start
        assert c is not None, "check_theorem gives every report its start"
        states = {m: m.start(system, c) for m in self.monitors}
        trail = []
        for t in steps:
            states = {m: m.step(system, states[m], c, t).state for m in self.monitors}
            trail.append([f"{m.name}: {text}" for m in self.monitors if (text := m.describe(states[m]))])
            c = t.target
        return trail

    @property
    def verdict(self) -> str:
        """``holds``, ``violated``, ``vacuous`` or ``unknown``."""
        if self.conclusion.verdict == "violated" and not self.vacuous:
            return "violated"
        if self.vacuous:
            return "vacuous"
        return self.conclusion.verdict


def check_theorem(
    theorem: str,
    system: System,
    bounds: Bounds | None = None,
    order: str = "bfs",
    progress=None,
    without: frozenset[str] = frozenset(),
    start: Configuration | None = None,
    reduce: Sequence[str] = REDUCTIONS,
) -> TheoremReport:
    """Check ``theorem`` on ``system`` from its c0, or from ``start`` (where a session
    stands); ``without`` names hypotheses (HYPOTHESES) to leave out; ``reduce``, the
    reductions to apply where they are sound."""
    bounds = bounds or Bounds()
    if theorem not in THEOREMS:
        raise ValueError(f"unknown theorem {theorem} (known: {', '.join(THEOREMS)})")
    unknown = sorted(without - set(HYPOTHESES[theorem]))
    if unknown:
        known = ", ".join(HYPOTHESES[theorem]) or "none"
        raise ValueError(f"Theorem {theorem} has no hypothesis {', '.join(unknown)} (its hypotheses: {known})")
    if system.families and start is None:
        raise ValueError(
            f"{system.source} has a family of initial configurations, and a theorem's hypotheses on c0 speak of "
            f"one: bigactor bmc --theorem {theorem} judges each member, or give the spec one initial bigraph"
        )
    ts = BigActorSystem(system, start, eta_as_multiset="eta" in reduce)
    if theorem == "3.1":
        report = _theorem_3_1(system, ts, bounds, order, progress, without)
    elif theorem == "3.1r":
        report = _theorem_3_1r(system, ts, bounds, order, progress, without)
    elif theorem == "5.4":
        report = _theorem_5_4(system, ts, bounds, order, progress, without)
    elif theorem == "5.3":
        report = _theorem_5_3(ts, bounds, order, progress)
    else:
        report = _theorem_3_2_to_3_4(theorem, system, ts, bounds, order, progress, without, "por" in reduce)
    report.dropped = tuple(h for h in HYPOTHESES[theorem] if h in without)
    report.start = ts.initial()
    return report


def _theorem_3_1(system: System, ts, bounds: Bounds, order: str, progress, without: frozenset[str]) -> TheoremReport:
    dropped = "disjoint-areas" in without
    undecided = ""
    started = time.monotonic()
    if dropped:
        details: list[str] = []
    else:
        try:
            with limits(bounds.timeout, bounds.max_memory_mb):  # Â, Ô may be large: bounded too
                pairs = backchannel_pairs(system)
        except STOPPING as e:
            pairs, undecided = [], f"Â and Ô were not computed ({stop_of(e)})"
        details = [pair.line for pair in pairs]
        if not undecided and all(p.disjoint for p in pairs) and not all(p.complete for p in pairs):
            # a disjointness seen in part of Â or Ô is not one: the hypothesis is not known
            undecided = "Â or Ô was searched within a bound: their disjointness is not known"
    applies = dropped or all(p.disjoint for p in pairs)
    if bounds.timeout is not None:  # the time bound is the whole check's
        bounds = replace(bounds, timeout=max(0.0, bounds.timeout - (time.monotonic() - started)))
    space = explore(
        ts,
        check=[NoBackchannel.under(system.readings)],
        order=order,
        bounds=bounds,
        progress=progress,
        goals=frozenset({"no-backchannel"}),
    )
    (conclusion,) = verdicts(space, ["no-backchannel"])
    if undecided:
        conclusion = Verdict("no-backchannel", "unknown", f"Thm 3.1's hypothesis is undecided: {undecided}")
    initial = [] if dropped else [("Â_a ∩ Ô_a' = ∅", applies)]
    return TheoremReport(
        "3.1",
        [] if dropped else ["Â_a ∩ Ô_a' = ∅ for every a ≠ a' (at c0)"],
        initial,
        space,
        conclusion,
        vacuous=not applies,
        details=details,
        violations=[conclusion] if conclusion.verdict == "violated" else [],
    )


def _theorem_3_1r(system: System, ts, bounds: Bounds, order: str, progress, without: frozenset[str]) -> TheoremReport:
    """Thm 3.1r: the areas are over the whole state space, so the whole of it is explored
    (no goal stops it early), collecting Â⁺ as it goes and Ô⁺ from every configuration."""
    dropped = "disjoint-reached-areas" in without
    influence = ReachedInfluence()
    obligation = QueryFrame()
    space = explore(
        ts,
        check=[NoBackchannel.under(system.readings), obligation, influence],
        order=order,
        bounds=bounds,
        progress=progress,
    )
    conclusion, frame = verdicts(space, ["no-backchannel", obligation.name])
    pairs = [] if dropped else reached_area_pairs(system, space, influence)
    meet = [pair.name for pair in pairs if not pair.disjoint]
    if not dropped and not meet and not space.complete:  # the unexplored configurations may make them meet
        conclusion = Verdict(
            "no-backchannel",
            "unknown",
            f"Thm 3.1r's hypothesis is undecided: Â⁺ and Ô⁺ are over the configurations reached, "
            f"and the search stopped ({space.stop})",
        )
    report = TheoremReport(
        "3.1r",
        [] if dropped else ["Â⁺_a ∩ Ô⁺_a' = ∅ for every a ≠ a', over the configurations reached"],
        [],
        space,
        conclusion,
        vacuous=bool(meet),
        details=[pair.line for pair in pairs],
        violations=[conclusion] if conclusion.verdict == "violated" else [],
        why_vacuous=f"the areas meet ({', '.join(meet)})",
    )
    report.obligations = [frame]
    return report


def hypotheses_of(
    theorem: str, system: System, c0: Configuration, without: frozenset[str], bounds: Bounds
) -> tuple[list[str], list[Monitor], list[tuple[str, bool]]]:
    """Theorems 3.2–3.4 and their repairs: the hypotheses on executions kept (names and
    monitors), and those on c0 with whether c0 meets each (what ``explore`` and ``bmc``
    check alike)."""
    readings = system.readings
    single = SingleActor.under(readings)
    on_executions: dict[str, Monitor] = {
        "single-actor": single,
        "feedback": Feedback.under(readings),
        "fcfs": FCFS.under(readings),
        "atomic-rw": AtomicReadWrite.under(readings),
        "partitioning": Partitioning(),
        "strict-fcfs": OldestFirst(),
        "strict-atomic-rw": AtomicReadWrite(strict=True),
        "total-host": TotalHost(),
    }
    kept = [h for h in HYPOTHESES[theorem] if h in on_executions and h not in without]
    monitors = [on_executions[h] for h in kept]
    problems = []
    if REPAIRED.get(theorem, theorem) == "3.4":
        with limits(bounds.timeout, bounds.max_memory_mb):  # the areas at c0 may be costly: bounded too
            problems = Partitioning().violations_at_start(system, c0)
    on_c0 = [
        ("empty-start", "η = μ = ∅ at c0", not c0.requests and not c0.messages),
        ("safe-start", "c0 is safe", is_safe(system, c0)),
        ("single-actor", "a single bigActor at c0", single.holds_at(c0)),
        ("partitioning", "partitioned at c0" + (f" ({problems[0]})" if problems else ""), not problems),
        (
            "total-host",
            "every host-language step at c0 defined",
            all(undefined_host_step(system, c0, a) is None for a, _ in c0.actors),
        ),
    ]
    initial = [(text, ok) for h, text, ok in on_c0 if h in HYPOTHESES[theorem] and h not in without]
    return kept, monitors, initial


def _theorem_3_2_to_3_4(
    theorem: str,
    system: System,
    ts,
    bounds: Bounds,
    order: str,
    progress,
    without: frozenset[str],
    partial_order: bool,
) -> TheoremReport:
    c0 = ts.initial()
    kept, monitors, initial = hypotheses_of(theorem, system, c0, without, bounds)
    # every violation is wanted, not only the first: exploration goes on past it
    obligations = [CurrentObservations()] if theorem in OBLIGATIONS else []  # 3.1r has its own
    space = explore(
        ts,
        hypotheses=monitors,
        check=obligations,
        order=order,
        bounds=bounds,
        progress=progress,
        goals=frozenset({"progress", *(m.name for m in obligations)}),
        stop_early=False,
        partial_order=partial_order,  # it keeps every stuck configuration
    )
    (conclusion,) = verdicts(space, ["progress"])
    excused = terminal_but_for_letters if theorem in LETTERS_LEFT else None
    violations = _stuck(space, conclusion, excused)
    if conclusion.verdict == "violated" and not violations:  # every stuck one excused
        conclusion = verdicts_without_violation(space, "progress")
    elif violations:
        conclusion = violations[0]
    # with every step of c0 cut, no execution but c0 itself is within the hypotheses; a
    # c0 with no step at all is an execution, and the conclusion speaks of it
    vacuous = not all(ok for _, ok in initial) or (space.transitions == 0 and bool(space.pruned))
    start = {"η = μ = ∅ at c0": "η = μ = ∅", "c0 is safe": "c0 safe"}
    stated = [start[text] for text, _ in initial if text in start]
    names = [STRICT.get(h, m.name) for h, m in zip(kept, monitors, strict=True)]
    names += [" and ".join(stated)] if stated else []
    report = TheoremReport(
        theorem, names, initial, space, conclusion, vacuous, monitors=monitors, violations=violations
    )
    report.obligations = verdicts(space, [m.name for m in obligations])
    return report


OBLIGATIONS = ("3.2r", "3.3r")
"""The repairs whose proof (docs/ERRATA.md) rests on CurrentObservations: every pending
control, migrate or send request rests on a current observation.  Not 3.4r: partitioning
lets another bigActor change B outside what one observed (docs/ERRATA.md, E1).  (3.1r's rests on
QueryFrame, which _theorem_3_1r checks.)"""
LETTERS_LEFT = ("3.3r", "3.4r")
"""The repairs whose conclusion is weaker: bigActors may end (3.2's α_i = {a} is not a
hypothesis), and one that ends leaves the messages sent to it in μ, which Def 3.9's
μ = ∅ counts against termination; the proofs reduce to Thm 3.2, where nobody ends."""


def terminal_but_for_letters(c: Configuration) -> bool:
    """Terminal (Def 3.9) once the messages to bigActors that have ended are set aside."""
    alive = {a for a, _ in c.actors}
    return c.replace(messages=[m for m in c.messages if m.to in alive]).is_terminal()


def _theorem_5_3(ts, bounds: Bounds, order: str, progress) -> TheoremReport:
    """The trajectory Theorem 5.3 claims, for every agent that requests a control: the
    shortest execution ending with the ⟨actuate⟩ of one of its requests."""
    space = explore(ts, order=order, bounds=bounds, progress=progress)
    requests = sorted(
        {(t.label.actor, t.event["reaction"]) for _, (_, t) in _steps(space) if t.rule is RuleName.REQ_CTR}
    )
    details, missing = [], []
    for a, reaction in requests:
        ends = [
            s
            for s, (_, t) in _steps(space)
            if t.rule is RuleName.ACTUATE and t.label.actor == a and t.event["reaction"] == reaction
        ]
        if not ends:
            missing.append(f"{a}'s {reaction}")
            details.append(f"{a} requests {reaction}, and no execution actuates it")
            continue
        path = space.path(min(ends, key=lambda s: space.depth[s]))
        details.append(
            f"{a}'s {reaction}: requested and actuated in {len(path)} steps: " + "; ".join(str(t.label) for t in path)
        )
    if missing and space.complete:
        conclusion = Verdict("trajectory", "violated", f"no execution actuates {', '.join(missing)}")
    elif missing:
        conclusion = Verdict(
            "trajectory",
            "unknown",
            f"none found for {', '.join(missing)} in {plural(space.states, 'state')} ({space.stop})",
        )
    else:
        conclusion = Verdict("trajectory", "holds")
    return TheoremReport(
        "5.3",
        ["none: a search for the trajectory, not a restriction"],
        [],
        space,
        conclusion,
        not requests,
        details,
        why_vacuous="no agent requests a control",
        summary=f"every control request an agent makes ({len(requests)}) is actuated in some trajectory",
    )


def _steps(space: StateSpace):
    """(state, (parent, transition)) for every state but the first: the step BFS reached it by."""
    return ((s, p) for s, p in enumerate(space.parent) if p is not None)


def _theorem_5_4(system: System, ts, bounds: Bounds, order: str, progress, without: frozenset[str]) -> TheoremReport:
    from checker.engine.spatial_properties import PartitioningControl, UnobtrusiveEnvironment, actuatable

    if not isinstance(system, SpatialSystem):
        raise ValueError("Theorem 5.4 is about logical-space specs (semantics logical-space;)")
    c0 = ts.initial()
    on_executions: dict[str, Monitor] = {
        "partitioning-control": PartitioningControl(),
        "unobtrusive": UnobtrusiveEnvironment(),
    }
    monitors = [m for h, m in on_executions.items() if h not in without]
    initial = [] if "consistent-start" in without else [("S0 is consistent", c0.structure.is_consistent())]
    space = explore(
        ts,
        hypotheses=monitors,
        state_checks=[StateProperty("actuatable", actuatable(system))],
        order=order,
        bounds=bounds,
        progress=progress,
        goals=frozenset({"actuatable"}),
    )
    (conclusion,) = verdicts(space, ["actuatable"])
    # with no control request made (or pending at the start), the theorem has nothing to say
    requested = space.rules.get(RuleName.REQ_CTR, 0) > 0 or any(r.kind == "control" for r in c0.requests)
    vacuous = not all(ok for _, ok in initial) or not requested
    return TheoremReport(
        "5.4",
        [m.name for m in monitors] + ([] if "consistent-start" in without else ["S0 consistent"]),
        initial,
        space,
        conclusion,
        vacuous,
        monitors=monitors,
        violations=[conclusion] if conclusion.verdict == "violated" else [],
        why_vacuous="no agent makes a control request",
    )


def _stuck(space: StateSpace, first: Verdict, excused: Callable[[Configuration], bool] | None = None) -> list[Verdict]:
    """One violation per distinct stuck configuration, shortest first (breadth-first
    numbering), ``first`` among them — but those ``excused`` says the conclusion allows."""
    if first.verdict != "violated":
        return []
    found: dict = {}
    for s in sorted(space.stuck):
        c = space.configurations[s]
        if c not in found and not (excused and excused(c)):
            details = [str(r) for r in space.ts.explain(c)]
            found[c] = Verdict("progress", "violated", first.reason, space.path(s), s, details=details)
    return list(found.values())
