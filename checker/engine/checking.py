"""Deciding named properties of a system: exploration with the monitors and state checks
the names call for, and a verdict for each (``explore --check``, the REPL's ``check``).

    >>> from specs.language import load_spec
    >>> system = load_spec("paper_examples/ex3_10_grabber.bas")
    >>> space, (progress,) = explore_system(system, property_names(system, "progress"))
    >>> progress.verdict, len(progress.counterexample)
    ('violated', 4)
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from checker.engine.choices import REDUCTIONS
from checker.engine.explore import UNBOUNDED, Bounds, StateSpace, explore
from checker.engine.monitors import Monitor
from checker.engine.properties import BIGACTOR_PROPERTIES, CHECK_MONITORS, Verdict, backchannel_condition, verdicts
from checker.engine.scheduling import schedule_monitor
from checker.engine.spatial_properties import SPATIAL_PROPERTIES, Lemmas, consistency, theorem_5_1, theorem_5_2
from semantics.bigactors.configuration import Configuration
from semantics.bigactors.executions import BigActorSystem
from semantics.bigactors.system import System
from semantics.logical_space.system import SpatialSystem
from semantics.transitions import StateProperty


class UnknownProperty(ValueError):
    """A property name that is neither built in nor one of the spec's invariants."""


def explore_system(
    system: System,
    names: list[str],
    *,
    schedule: str = "any",
    bounds: Bounds = UNBOUNDED,
    order: str = "bfs",
    progress: Callable[[StateSpace], None] | None = None,
    keep_edges: bool = False,
    start: Configuration | None = None,
    reduce: Sequence[str] = REDUCTIONS,
    workers: int | None = 1,
    ray: str | None = None,
) -> tuple[StateSpace, list[Verdict]]:
    """Explore from ``start`` (the initial configuration by default) and decide the
    properties ``names`` (built-in ones and the spec's invariants), with the reductions
    ``reduce`` where they are sound, by ``workers`` processes or on ``ray`` (as explore's)."""
    model = BigActorSystem(system, start, eta_as_multiset="eta" in reduce)
    restrict = [m] if (m := schedule_monitor(schedule)) else []
    check: list[Monitor] = [CHECK_MONITORS[n].under(system.readings) for n in names if n in CHECK_MONITORS]
    check += [Lemmas()] if "lemmas" in names else []
    state_checks: list[StateProperty] = [p for p in model.properties() if p.name in names]
    state_checks += [StateProperty("consistency", consistency)] if "consistency" in names else []
    if isinstance(system, SpatialSystem):
        theorems = (("thm5.1", theorem_5_1), ("thm5.2", theorem_5_2))
        state_checks += [StateProperty(n, f(system)) for n, f in theorems if n in names]
    space = explore(
        model,
        restrict=restrict,
        check=check,
        state_checks=state_checks,
        order=order,
        bounds=bounds,
        keep_edges=keep_edges or "terminates" in names,
        progress=progress,
        goals=frozenset(n for n in names if n != "terminates"),
        partial_order="por" in reduce,
        workers=workers,
        ray=ray,
    )
    found = verdicts(space, names)
    extra = {"no-backchannel": backchannel_condition(system)} if "no-backchannel" in names else {}
    for v in found:
        v.details += extra.get(v.name, [])
    return space, found


def property_names(system: System, text: str | None, what: str = "") -> list[str]:
    """The properties named in ``text`` (``P,…``); by default progress and the spec's
    invariants.  :class:`UnknownProperty` for a name that is neither."""
    spatial = SPATIAL_PROPERTIES if isinstance(system, SpatialSystem) else ()
    known = [*BIGACTOR_PROPERTIES, *spatial, *(i.name for i in system.invariants)]
    if not text:
        return ["progress", *(i.name for i in system.invariants)]
    names = [n.strip() for n in text.split(",") if n.strip()]
    unknown = [n for n in names if n not in known]
    if unknown:
        raise UnknownProperty(f"{what}{','.join(unknown)}: unknown property (known: {', '.join(known)})")
    return names
