"""Physical-space models (thesis Def 5.2, §5.3, §6.4): named locations — points, circles
and polygons in (latitude, longitude), as the thesis writes its coordinates — and named
connections listing the locations they join.

Their relations are computed with a geometry library (shapely), never by hand:

* ``parent_P(p′, p)`` iff p is the smallest polygon or circle that totally contains p′
  (§6.4; a point is never a parent).  Equal smallest regions are told apart by name, so
  the relation is a function; ``overlaps`` lists the partial containments §5.3 forbids;
* ``linking_P(c, p)`` iff connection c lists location p.

A model is an immutable value (configurations are compared and hashed in exploration):
its geometry is built once, when first asked for.

    >>> from specs.language import load_spec
    >>> system = load_spec("paper_examples/ex5_4_oil_spill.bas")
    >>> system.physical.parent("uav0"), system.environment[0].apply(system.physical).parent("oilSpill0")
    ('shore', 'searchArea0')
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field, replace
from functools import cached_property
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # shapely (and numpy) is imported where a shape is made: a spec without one never pays for it
    from shapely import STRtree
    from shapely.geometry.base import BaseGeometry

Coordinate = tuple[float, float]
KINDS = ("point", "circle", "polygon")


@dataclass(frozen=True)
class Location:
    """``(name, poly)`` of §5.3: a point, a circle (centre and radius, in degrees) or a
    polygon (its vertices in order)."""

    name: str
    kind: str
    coordinates: tuple[Coordinate, ...]
    radius: float = 0.0

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"location {self.name}: kind {self.kind!r} is none of {', '.join(KINDS)}")
        wanted = {"point": 1, "circle": 1}.get(self.kind)
        if wanted is not None and len(self.coordinates) != wanted:
            raise ValueError(f"location {self.name}: a {self.kind} has one coordinate, not {len(self.coordinates)}")
        if self.kind == "polygon" and len(self.coordinates) < 3:
            raise ValueError(f"location {self.name}: a polygon needs at least 3 vertices, not {len(self.coordinates)}")
        if self.kind == "circle" and self.radius <= 0:
            raise ValueError(f"location {self.name}: a circle needs a positive radius")
        if self.kind == "polygon" and not self.geometry.is_valid:
            raise ValueError(f"location {self.name}: the polygon crosses itself")

    @cached_property
    def geometry(self) -> BaseGeometry:
        from shapely.geometry import Point, Polygon

        if self.kind == "point":
            return Point(self.coordinates[0])
        if self.kind == "circle":
            return Point(self.coordinates[0]).buffer(self.radius)
        return Polygon(self.coordinates)

    @property
    def is_region(self) -> bool:
        """Polygons and circles can contain; points cannot (§6.4)."""
        return self.kind != "point"

    @property
    def centroid(self) -> Coordinate:
        c = self.geometry.centroid
        return (c.x, c.y)

    def moved_to(self, centre: Coordinate) -> Location:
        """The same shape translated so that its centroid is ``centre`` (D13's actuator)."""
        if self.kind != "polygon":
            return replace(self, coordinates=(centre,))
        (x0, y0), (x, y) = self.centroid, centre
        return replace(self, coordinates=tuple((a - x0 + x, b - y0 + y) for a, b in self.coordinates))

    def __str__(self) -> str:
        points = ", ".join(f"({a:g}, {b:g})" for a, b in self.coordinates)
        radius = f", radius {self.radius:g}" if self.kind == "circle" else ""
        return f"{self.name}: {self.kind} {points}{radius}"


@dataclass(frozen=True)
class Connection:
    """A physical connection (a radio channel, a network) and the locations it joins."""

    name: str
    locations: frozenset[str]


@dataclass(frozen=True)
class PhysicalModel:
    locations: tuple[Location, ...] = ()
    connections: tuple[Connection, ...] = ()
    _index: dict = field(default_factory=dict, compare=False, hash=False, repr=False)

    @classmethod
    def make(cls, locations=(), connections=()) -> PhysicalModel:
        """Locations and connections in name order; a name is used once."""
        counts = Counter([l.name for l in locations] + [c.name for c in connections])
        twice = sorted(n for n, k in counts.items() if k > 1)
        if twice:
            raise ValueError(f"physical model: {', '.join(twice)} named twice")
        model = cls(tuple(sorted(locations, key=lambda l: l.name)), tuple(sorted(connections, key=lambda c: c.name)))
        unknown = sorted({p for c in model.connections for p in c.locations} - set(model.names))
        if unknown:
            raise ValueError(f"physical model: connections list {', '.join(unknown)}, which are not locations")
        return model

    @property
    def names(self) -> list[str]:
        return [l.name for l in self.locations]

    @cached_property
    def domain(self) -> frozenset[str]:
        """dom(P): the locations and the connections (a connection is a physical location of a link)."""
        return frozenset(self.names) | frozenset(c.name for c in self.connections)

    def location(self, name: str) -> Location | None:
        if not self._index:
            self._index.update({l.name: l for l in self.locations})
        return self._index.get(name)

    def connection(self, name: str) -> Connection | None:
        return next((c for c in self.connections if c.name == name), None)

    @cached_property
    def _regions(self) -> tuple[list[Location], STRtree]:
        """The polygons and circles, in a spatial index (containment queries in log time)."""
        from shapely import STRtree

        regions = [l for l in self.locations if l.is_region]
        return regions, STRtree([r.geometry for r in regions])

    @cached_property
    def parents(self) -> dict[str, str | None]:
        """parent_P as a function: each location's smallest containing region (or None)."""
        regions, tree = self._regions
        found: dict[str, str | None] = {}
        for l in self.locations:
            # the regions that totally contain l ("within": l has no point outside them
            # and shares an interior point with them)
            around = [regions[k] for k in tree.query(l.geometry, predicate="within")]
            around = [
                r
                for r in around
                if r.name != l.name and not (l.is_region and l.geometry.equals(r.geometry) and l.name < r.name)
            ]
            found[l.name] = min(around, key=lambda r: (r.geometry.area, r.name)).name if around else None
        return found

    def parent(self, name: str) -> str | None:
        return self.parents.get(name)

    @cached_property
    def overlaps(self) -> list[tuple[str, str]]:
        """Pairs of regions that overlap without one containing the other: §5.3 forbids
        them (parent_P would not be a tree)."""
        regions, tree = self._regions
        return sorted(
            {_pair(a.name, regions[k].name) for a in regions for k in tree.query(a.geometry, predicate="overlaps")}
        )

    def parent_pairs(self) -> frozenset[tuple[str, str]]:
        return self._pairs[0]

    def linking_pairs(self) -> frozenset[tuple[str, str]]:
        return self._pairs[1]

    @cached_property
    def _pairs(self) -> tuple[frozenset, frozenset]:
        return (
            frozenset((child, p) for child, p in self.parents.items() if p is not None),
            frozenset((c.name, p) for c in self.connections for p in c.locations),
        )

    def with_location(self, location: Location) -> PhysicalModel:
        """P with ``location`` added or replaced (an environment event, an actuation)."""
        others = [l for l in self.locations if l.name != location.name]
        return PhysicalModel.make([*others, location], self.connections)

    def without(self, name: str) -> PhysicalModel:
        return PhysicalModel.make(
            [l for l in self.locations if l.name != name], [c for c in self.connections if c.name != name]
        )

    def with_connection(self, connection: Connection) -> PhysicalModel:
        others = [c for c in self.connections if c.name != connection.name]
        return PhysicalModel.make(self.locations, [*others, connection])


def _pair(x: str, y: str) -> tuple[str, str]:
    """Two names as an unordered pair: in order."""
    return (x, y) if x <= y else (y, x)


@dataclass(frozen=True)
class EnvironmentEvent:
    """A named change of the physical model (D14): a location appears (or changes
    shape), moves (its centroid to a point), disappears; a connection comes up (or
    changes whom it joins) or goes down.  ⟨env⟩ steps are these events."""

    name: str
    action: str
    location: Location | None = None
    target: str | None = None
    to: Coordinate | None = None
    connection: Connection | None = None

    def apply(self, P: PhysicalModel) -> PhysicalModel:
        """P′; ValueError when the event cannot happen in P (it moves a location that is
        not there, for instance)."""
        if self.action == "add":
            assert self.location is not None, "an add event has the location it adds (the spec reader gives it)"
            return P.with_location(self.location)
        if self.action == "connect":
            assert self.connection is not None, "a connect event has the connection it adds (the spec reader gives it)"
            return P.with_connection(self.connection)
        target = self.target
        here = None if target is None else P.connection(target) if self.action == "disconnect" else P.location(target)
        if target is None or here is None:
            raise ValueError(f"{self.target} is not in the physical model")
        if self.action == "move":
            assert isinstance(here, Location), "a move's target is looked up among the locations, just above"
            assert self.to is not None, "a move event has the point it moves to (the spec reader gives it)"
            return P.with_location(here.moved_to(self.to))
        return P.without(target)

    def __str__(self) -> str:
        return self.name
