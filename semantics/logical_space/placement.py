"""Where an actuated node can go: ⟨actuate⟩'s P′ under the reading ``actuate = exists``.

Eq 5.8 leaves P′ to its premises: the rule applies when *some* physical model meets
``P_R′ ⊆P P′``.  For a node v whose logical parent changes to p, that asks for a place
of v's shape with β(p) as its parent_P — the smallest region that totally contains it
(§6.4).  z3 decides it in linear real arithmetic over a translation (dx, dy) of v:

* inside β(p): β(p) is cut into triangles by shapely (constrained to its edges, so a
  non-convex region is covered exactly), and every vertex of v lies inside one and the
  same triangle — exact for a point; for a polygon or a circle (its polygon), sound but
  not complete: a shape that fits only across two triangles is not found;
* outside every region that would be a smaller parent: some vertex of v lies outside
  each of its triangles.

Inequalities keep a margin of MARGIN (degrees): shapely's "within" wants the interior.
Of the placements, the step takes the one nearest where v is (the least L1 translation):
a node already where it should be stays.  With none, the unsat core names the regions
whose constraints conflict.

    >>> from semantics.logical_space.physical import Location, PhysicalModel
    >>> ring = Location("ring", "polygon", ((0, 0), (4, 0), (4, 4), (0, 4), (0, 3), (3, 3), (3, 1), (0, 1)))
    >>> ring.geometry.contains(ring.geometry.centroid)  # the centroid of this C lies outside it
    False
    >>> bot = Location("bot", "point", ((-1.0, 2.0),))
    >>> moved = placement(PhysicalModel.make([ring, bot]), bot, ring)
    >>> ring.geometry.contains(moved.geometry), moved.coordinates[0][0] < 0.1
    (True, True)
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, replace
from fractions import Fraction

from semantics.logical_space.physical import Coordinate, Location, PhysicalModel

MARGIN = Fraction(1, 10**7)
"""How far inside a triangle (or outside one) a vertex is kept, in degrees (about 1 cm)."""


SLIVER = 1e-9
"""A triangle with less than this part of its region's area counts as none: where two
vertices nearly coincide, its inside is the boundary as shapely computes it."""


@dataclass(frozen=True)
class NoPlacement:
    """No place for ``node`` inside ``target`` with ``target`` as its parent: the
    regions of the unsat core (``target`` among them, or not: then v does not fit)."""

    node: str
    target: str
    conflicts: tuple[str, ...]

    def __str__(self) -> str:
        others = [c for c in self.conflicts if c != self.target]
        if not others:
            return f"{self.node} fits nowhere inside {self.target} (z3: the constraints of {self.target} alone are unsatisfiable)"
        return (
            f"no place for {self.node} inside {self.target} outside {', '.join(others)} "
            f"(z3's unsat core: inside {self.target}, outside {', '.join(others)}, each a smaller parent)"
        )


def placement(P: PhysicalModel, node: Location, target: Location) -> Location | NoPlacement:
    """``node`` translated so that ``target`` is its parent_P in P, the nearest such; or why none."""
    import z3  # only the existential reading pays for it

    dx, dy = z3.Reals("dx dy")
    vertices = _vertices(node)
    solver = z3.Solver()
    constraints = {target.name: _inside(target, vertices, dx, dy)}
    area, name = target.geometry.area, target.name
    for r in P.locations:
        smaller = (r.geometry.area, r.name) < (area, name)
        if r.is_region and r.name not in (node.name, target.name) and smaller and r.geometry.area >= node.geometry.area:
            constraints[r.name] = _outside(r, vertices, dx, dy)
    for label, constraint in constraints.items():
        solver.assert_and_track(constraint, z3.Bool(label))
    if solver.check() != z3.sat:
        core = sorted(str(b) for b in solver.unsat_core())
        return NoPlacement(node.name, target.name, tuple(core))
    nearest = z3.Optimize()
    nearest.add(*constraints.values())
    ax, ay = z3.Reals("ax ay")
    nearest.add(ax >= dx, ax >= -dx, ay >= dy, ay >= -dy)
    nearest.minimize(ax + ay)
    assert nearest.check() == z3.sat, "the constraints were satisfiable just above"
    model = nearest.model()
    shift = (_number(model.eval(dx, model_completion=True)), _number(model.eval(dy, model_completion=True)))
    return _translated(node, shift)


def _vertices(node: Location) -> list[tuple[Fraction, Fraction]]:
    """The node's vertices (a circle's: those of the polygon shapely makes of it)."""
    import shapely

    coordinates = node.coordinates if node.kind != "circle" else shapely.get_coordinates(node.geometry)[:-1]
    return [(Fraction(float(x)), Fraction(float(y))) for x, y in coordinates]


def _triangles(region: Location) -> list[list[tuple[Fraction, Fraction]]]:
    """The region's triangles, counter-clockwise (a constrained Delaunay triangulation),
    each with an interior."""
    import shapely

    found = []
    for triangle in shapely.constrained_delaunay_triangles(region.geometry).geoms:
        a, b, c = [(Fraction(float(x)), Fraction(float(y))) for x, y in shapely.get_coordinates(triangle)[:3]]
        if triangle.area <= SLIVER * region.geometry.area:  # no interior that floats can tell
            continue
        if _cross(a, b, c) < 0:
            b, c = c, b
        found.append([a, b, c])
    return found


def _cross(p, q, r) -> Fraction:
    return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])


def _edges(triangle):
    return [(triangle[i], triangle[(i + 1) % 3]) for i in range(3)]


def _left_of(edge, x, y, margin_sign: int, margin: Fraction = MARGIN):
    """``(x, y)`` at least ``margin`` to the left of ``edge`` (margin_sign 1), or to its
    right (margin_sign -1): a linear inequality, the margin scaled by the edge's length
    (L1, which keeps it rational)."""
    (px, py), (qx, qy) = edge
    bound = margin * (abs(qx - px) + abs(qy - py))
    cross = _q(qx - px) * (y - _q(py)) - _q(qy - py) * (x - _q(px))
    return cross >= _q(bound) if margin_sign > 0 else cross <= _q(-bound)


def _q(value: Fraction):
    import z3

    return z3.Q(value.numerator, value.denominator)


def _inside(region: Location, vertices, dx, dy):
    """Inside one closed triangle, MARGIN from the region's boundary: from the edges on
    it, and from the triangle's corners (the region's vertices); none from an edge two
    triangles share (a point on it is inside the region)."""
    import z3

    triangles = _triangles(region)
    shared = Counter(frozenset(e) for t in triangles for e in _edges(t))

    def margin(edge) -> Fraction:
        return Fraction(0) if shared[frozenset(edge)] > 1 else MARGIN

    def away(corner, x, y):  # L∞ distance at least MARGIN: linear, by cases
        cx, cy = _q(corner[0]), _q(corner[1])
        m = _q(MARGIN)
        return z3.Or(x - cx >= m, cx - x >= m, y - cy >= m, cy - y >= m)

    return z3.Or(
        [
            z3.And(
                [_left_of(e, _q(x) + dx, _q(y) + dy, 1, margin(e)) for x, y in vertices for e in _edges(t)]
                + [away(corner, _q(x) + dx, _q(y) + dy) for x, y in vertices for corner in t]
            )
            for t in triangles
        ]
    )


def _outside(region: Location, vertices, dx, dy):
    import z3

    return z3.Or(
        [
            z3.And([z3.Or([_left_of(e, _q(x) + dx, _q(y) + dy, -1) for e in _edges(t)]) for t in _triangles(region)])
            for x, y in vertices
        ]
    )


def _number(value) -> float:
    return float(Fraction(value.as_fraction()))


def _translated(node: Location, shift: Coordinate) -> Location:
    dx, dy = shift
    return replace(node, coordinates=tuple((x + dx, y + dy) for x, y in node.coordinates))
