"""e_r(u, v): the length of an edge inside a region, on edges that cross, touch, lie along or miss it."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from cors.core.cost import QUANTUM, quanta
from cors.maps.geometry import length_inside, polygon, polygon_problem, rect
from tests.strategies import small_maps

SQUARE = rect(2, -1, 4, 1)


def test_an_edge_that_crosses_a_region_counts_the_part_inside():
    assert length_inside((0, 0), (10, 0), SQUARE) == pytest.approx(2.0)


def test_an_edge_that_ends_inside_counts_up_to_its_end():
    assert length_inside((0, 0), (3, 0), SQUARE) == pytest.approx(1.0)


def test_an_edge_wholly_inside_counts_its_whole_length():
    assert length_inside((2.5, 0), (3.5, 0), SQUARE) == pytest.approx(1.0)


def test_a_diagonal_crossing_counts_the_diagonal_length():
    assert length_inside((2, -1), (4, 1), SQUARE) == pytest.approx(math.sqrt(8))


def test_an_edge_that_misses_the_region_counts_nothing():
    assert length_inside((0, 5), (10, 5), SQUARE) == 0.0


def test_an_edge_touching_a_corner_counts_nothing():
    assert length_inside((0, -3), (4, 1), rect(4, 1, 6, 3)) == 0.0


def test_an_edge_touching_a_side_at_one_point_counts_nothing():
    assert length_inside((3, 1), (3, 5), SQUARE) == 0.0


def test_an_edge_lying_along_the_boundary_counts_as_inside():
    # the region is a closed set: walking along its edge is walking in it
    assert length_inside((0, 1), (10, 1), SQUARE) == pytest.approx(2.0)


def test_a_set_edge_length_scales_the_inside_length():
    # the edge is 10 m long on the floor plan but 20 m to walk: the region covers a fifth
    assert length_inside((0, 0), (10, 0), SQUARE, edge_length=20.0) == pytest.approx(4.0)


def test_an_edge_between_coincident_places_counts_whole_when_the_point_is_inside():
    assert length_inside((3, 0), (3, 0), SQUARE, edge_length=1.5) == 1.5
    assert length_inside((9, 9), (9, 9), SQUARE, edge_length=1.5) == 0.0


def test_a_concave_polygon_counts_both_parts_of_a_crossing():
    u_shape = polygon([(0, 0), (6, 0), (6, 4), (4, 4), (4, 1), (2, 1), (2, 4), (0, 4)])
    assert length_inside((-1, 2), (7, 2), u_shape) == pytest.approx(4.0)


@pytest.mark.parametrize(
    ("shape", "problem"),
    [
        (rect(0, 0, 0, 5), "zero area"),
        (polygon([(0, 0), (4, 4), (4, 0), (0, 1)]), "invalid"),
        (polygon([(0, 0), (1, 1), (2, 2)]), "zero area"),
    ],
)
def test_degenerate_polygons_are_named(shape, problem):
    assert problem in polygon_problem(shape)


@given(st.booleans().flatmap(lambda grid: small_maps(grid=grid)))
def test_the_maps_in_region_lengths_are_the_segment_intersections(tmap):
    """The vectorised build (bounding boxes, covered segments, GEOS for the rest) gives every
    edge's e_r as length_inside does, to the last quantum, boundaries included."""
    for u, v, d in tmap.edges():
        for rid, region in tmap.regions.items():
            want = length_inside(tmap.position(u), tmap.position(v), region.shape, d)
            got = tmap.e(rid, u, v)
            assert got == pytest.approx(want, abs=1e-12)
            assert quanta(np.array([got]))[0] == round(want / QUANTUM)
