"""Readings: the places where the code interprets the thesis, each with a name, the
thesis text it interprets, a default and its alternatives.  The default is the thesis's
literal text wherever that is well defined, otherwise the decision of docs/SEMANTICS.md;
every other choice is a named alternative.  A verdict is only meaningful with the
readings it was reached under, so every report names them.

A spec chooses with ``reading fcfs = strict;``, a command with ``--reading fcfs=strict``
(repeatable); ``bigactor readings`` lists them all.

    >>> r = Readings().choose("nil", "drop-host")
    >>> r["nil"], r["snd"], r.chosen
    ('drop-host', 'to-any', (('nil', 'drop-host'),))
    >>> Readings().choose("fcfs", "eager")
    Traceback (most recent call last):
    ...
    ValueError: reading fcfs = eager: no such value (fcfs is literal or strict)
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass


@dataclass(frozen=True)
class Reading:
    """One place the code interprets: its name, where in the thesis, the text, and the
    values it can take (the default first), each with what it means."""

    name: str
    where: str
    thesis: str
    values: tuple[tuple[str, str], ...]
    """(value, what it means); the first is the default."""

    @property
    def default(self) -> str:
        return self.values[0][0]

    @property
    def choices(self) -> tuple[str, ...]:
        return tuple(v for v, _ in self.values)


READINGS: tuple[Reading, ...] = (
    Reading(
        "nil",
        "Fig 3.13 ⟨nil⟩",
        "⟨nil, a⟩ ⟨α, [E ⊢ nil]_a | host | μ | η | B⟩ → ⟨α | host | μ | η | B⟩: a leaves α; host is unchanged.",
        (
            ("keep-host", "host(a) stays defined, so a's pending requests can still be served (the rule as written)"),
            ("drop-host", "a leaves host too (the former D5): its pending requests wait for ever"),
        ),
    ),
    Reading(
        "snd",
        "Fig 3.13 ⟨snd⟩",
        "(a, send(a′, m)) ∈ η, host(a) and host(a′) share a link or are equal ⇒ ⟨a′ ⇐ m⟩ joins μ.",
        (
            ("to-any", "no premise that a′ is still in α: a message to an ended bigActor joins μ (as written)"),
            ("to-alive", "a′ must be alive (a ∈ Dom(α)); a send to an ended bigActor waits"),
        ),
    ),
    Reading(
        "fcfs",
        "Def 3.4",
        "λi ≺t λj ⇒ schd(λi) ≺t schd(λj) where λi, λj ∈ Λπ: requests are served in the order they are requested.",
        (
            ("literal", "only pairs of requests that are both served are constrained (as written)"),
            ("strict", "nothing younger is served while an older request waits (the scheduler's discipline)"),
        ),
    ),
    Reading(
        "atomic-rw",
        "Def 3.13, D10",
        "Between an ⟨obs⟩ of a and a's next ⟨ctr⟩/⟨mgrt⟩/⟨snd⟩ (k = min{…}), no other bigActor's ⟨ctr⟩/⟨mgrt⟩/⟨snd⟩.",
        (
            ("literal", "a window constrains only once a's next serve closes it (as written: k must exist)"),
            ("strict", "another bigActor may not act inside a window that is still open"),
        ),
    ),
    Reading(
        "feedback",
        "Def 3.12(3)",
        "Each control, migrate or send request r of a is executable on ⟨α | ∅ | {r} | B_obs⟩, B_obs the "
        "last observation of a before it.",
        (
            ("observed", "on the observed bigraph B_obs itself, its sites empty (as written)"),
            ("whole", "on the bigraph B_obs was observed in, using no node but the host and B_obs's nodes"),
        ),
    ),
    Reading(
        "single-actor",
        "Thm 3.2",
        "α_i = {a} for all i.",
        (
            ("for-all", "every configuration of the execution has exactly the bigActor a (as written)"),
            ("at-most-one", "no configuration has more than one bigActor (a may end)"),
        ),
    ),
    Reading(
        "rcv-obs",
        "Eq 5.6 ⟨rcv_obs⟩",
        "[E ⊢ react(x); b]_a, READY(a, obs) ∈ η ⇒ [E[x/obs] ⊢ b]_a.",
        (
            ("any", "any pending READY of a is an instance (as written)"),
            ("oldest", "only a's oldest READY"),
        ),
    ),
    Reading(
        "eta",
        "Def 5.9",
        "η is a set of requests OBS(a, q), READY(a, obs), CTR(a, R ⇒ R′).",
        (
            ("set", "a request already pending is not added again (as written)"),
            ("multiset", "each request joins η, equal ones too"),
        ),
    ),
    Reading(
        "backchannel",
        "§3.5, Thm 3.1",
        "Communication back-channelling is the explicit use of the bigraph between two bigActors for "
        "exchanging information: one can modify the bigraph and the other can observe such modification.",
        (
            ("bigraph", "a step that modifies the bigraph (⟨ctr⟩) changes what another bigActor observes (as written)"),
            (
                "observed",
                "any step changes what another bigActor observes: a migration, a creation or an ending too, "
                "which change what HOSTED_AT sees",
            ),
        ),
    ),
    Reading(
        "actuate",
        "Eq 5.8, D13",
        "R ⊆L L, R′ ⊆L L′, P_R ⊆P P, P_R′ ⊆P P′ ⇒ ⟨α | (L, P, β) | η, CTR(a, R ⇒ R′)⟩ → ⟨α | (L′, P′, β) | η⟩.",
        (
            (
                "exists",
                "some P′ meets the premises: z3 places each node whose logical parent changes inside its new "
                "parent's region (the nearest place), or says why none exists (as written: P′ is left to the premises)",
            ),
            (
                "centroid",
                "D13's actuator model: the node's centroid goes to its new parent's centroid (§6.4's waypoint)",
            ),
        ),
    ),
    Reading(
        "undefined-query",
        "§2.2, D3",
        "⟨obs⟩ needs [[q]]^B_host(a) defined (q ∈ Q); PARENT of a node whose parent is a region is undefined.",
        (
            ("waits", "the premise is false: the request stays in η (D3, D8)"),
            ("empty", "the observation is the empty bigraph ε, and the request is served"),
        ),
    ),
)

BY_NAME = {r.name: r for r in READINGS}


@dataclass(frozen=True)
class Readings:
    """The value of every reading: the defaults, and the choices made."""

    chosen: tuple[tuple[str, str], ...] = ()
    """The readings that are not the default, by name."""

    def __getitem__(self, name: str) -> str:
        for n, v in self.chosen:
            if n == name:
                return v
        return BY_NAME[name].default

    def choose(self, name: str, value: str) -> Readings:
        """These readings with ``name`` set to ``value``; ValueError for an unknown name
        or value, saying which there are."""
        reading = BY_NAME.get(name)
        if reading is None:
            raise ValueError(f"reading {name} = {value}: no such reading (known: {', '.join(BY_NAME)})")
        if value not in reading.choices:
            raise ValueError(f"reading {name} = {value}: no such value ({name} is {' or '.join(reading.choices)})")
        kept = tuple((n, v) for n, v in self.chosen if n != name)
        return Readings(tuple(sorted(kept + (((name, value),) if value != reading.default else ()))))

    def choose_all(self, pairs: Iterable[tuple[str, str]]) -> Readings:
        readings = self
        for name, value in pairs:
            readings = readings.choose(name, value)
        return readings

    def all(self) -> list[tuple[str, str]]:
        """Every reading with its value, in the order of READINGS."""
        return [(r.name, self[r.name]) for r in READINGS]

    def __str__(self) -> str:
        return ", ".join(f"{n}={v}" for n, v in self.all())


def parse_choice(text: str) -> tuple[str, str]:
    """``NAME=VALUE`` (as ``--reading`` takes it); ValueError if it is not of that form."""
    name, sep, value = text.partition("=")
    if not sep or not name.strip() or not value.strip():
        raise ValueError(f"--reading {text}: write NAME=VALUE, e.g. fcfs=strict")
    return name.strip(), value.strip()
