"""⟨actuate⟩'s P′ under ``actuate = exists`` (Eq 5.8; semantics/logical_space/placement.py):
every place z3 finds has the target as its smallest container, as shapely computes it;
for a point, "none" means none exists; and a non-convex region whose centroid lies outside
it is where the two readings part."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import Point
from shapely.ops import nearest_points, unary_union

from checker.engine.checking import explore_system
from conftest import read_as
from semantics.logical_space.physical import Location, PhysicalModel
from semantics.logical_space.placement import NoPlacement, placement
from specs.language import load_spec


@st.composite
def star_polygons(draw, name: str, centre: tuple[float, float], size: float) -> Location:
    """A star-shaped polygon around ``centre`` (non-convex, mostly): vertices at sorted
    angles, each at its own radius."""
    k = draw(st.integers(3, 7))
    angles = sorted(draw(st.lists(st.floats(0, 2 * math.pi - 0.01), min_size=k, max_size=k, unique=True)))
    radii = draw(st.lists(st.floats(0.2 * size, size), min_size=k, max_size=k))
    points = tuple(
        (centre[0] + r * math.cos(a), centre[1] + r * math.sin(a)) for a, r in zip(angles, radii, strict=True)
    )
    return Location(name, "polygon", points)


def _location_or_none(draw, strategy):
    try:
        return draw(strategy)
    except ValueError:  # a polygon that crosses itself (angles too close): none
        return None


@st.composite
def worlds(draw):
    """A target region, up to three smaller regions around, and a node to place: a
    point, a small polygon or a small circle."""
    target = _location_or_none(draw, star_polygons("target", (0.0, 0.0), 1.0))
    if target is None or target.geometry.area < 1e-3:
        return draw(st.nothing())
    at = (draw(st.floats(-3, 3)), draw(st.floats(-3, 3)))
    near = nearest_points(target.geometry, Point(at))[0]  # where the nearest place would be
    others = []
    for i in range(draw(st.integers(0, 3))):
        centre = (near.x, near.y) if draw(st.booleans()) else (draw(st.floats(-1, 1)), draw(st.floats(-1, 1)))
        other = _location_or_none(draw, star_polygons(f"r{i}", centre, draw(st.floats(0.1, 0.8))))
        if other is not None and other.geometry.area < target.geometry.area:
            others.append(other)
    kind, w = draw(st.sampled_from(["point", "polygon", "circle"])), draw(st.floats(0.01, 0.2))
    if kind == "point":
        node = Location("node", "point", (at,))
    elif kind == "polygon":
        node = Location("node", "polygon", (at, (at[0] + w, at[1]), (at[0], at[1] + w)))
    else:
        node = Location("node", "circle", (at,), radius=w / 4)
    return PhysicalModel.make([target, *others, node]), node, target


# shapely's nearest_points divides by a zero length where the drawn point lies on the
# target's boundary (numpy warns, the answer is right): the test's own geometry, not the code's
@pytest.mark.filterwarnings("ignore:divide by zero encountered in shortest_line:RuntimeWarning")
@settings(max_examples=60, deadline=None)
@given(worlds())
def test_a_place_found_has_the_target_as_its_parent_and_none_means_none(world):
    P, node, target = world
    found = placement(P, node, target)
    if isinstance(found, NoPlacement):
        assert found.node == "node" and found.target == "target"
        if node.kind == "point":  # exact for points: no interior point of the target is left
            smaller = [r.geometry for r in P.locations if r.is_region and r.name not in ("node", "target")]
            left = target.geometry.difference(unary_union(smaller)) if smaller else target.geometry
            assert left.area < 1e-9
    else:
        assert P.with_location(found).parent("node") == "target"
        assert found.kind == node.kind and len(found.coordinates) == len(node.coordinates)


def test_a_smaller_region_in_the_way_is_gone_around():
    """The nearest place in the square is under the smaller one, which would become the
    parent: the node goes to the other half."""
    square = Location("square", "polygon", ((0, 0), (2, 0), (2, 2), (0, 2)))
    inner = Location("inner", "polygon", ((0, 0), (1, 0), (1, 2), (0, 2)))
    bot = Location("bot", "point", ((-5.0, 1.0),))
    found = placement(PhysicalModel.make([square, inner, bot]), bot, square)
    assert found.coordinates[0][0] > 1 and found.coordinates[0][0] < 1.001


def test_a_node_already_in_place_stays():
    square = Location("square", "polygon", ((0, 0), (2, 0), (2, 2), (0, 2)))
    bot = Location("bot", "point", ((1.0, 1.0),))
    assert placement(PhysicalModel.make([square, bot]), bot, square) == bot


def test_a_non_convex_region_whose_centroid_lies_outside_it():
    """The bay is a C: its centroid is in the water it encloses, not in the bay.  D13's
    actuator puts the UAV there, and the reactum premise fails for ever; as written, some
    P′ has it in the bay."""
    system = load_spec(str(Path(__file__).parent / "specs" / "bay.bas"))
    bay = system.physical.location("bay")
    assert not bay.geometry.contains(bay.geometry.centroid)
    _, (centroid,) = explore_system(read_as(system, actuate="centroid"), ["progress"])
    assert centroid.verdict == "violated" and "P_R′ ⊆P P′" in " ".join(centroid.details)
    space, (exists,) = explore_system(system, ["progress"])
    assert exists.verdict == "holds"
    (end,) = [space.configurations[k] for k in space.terminal]
    assert end.physical.parent("uav0") == "bay" and end.structure.is_consistent()
