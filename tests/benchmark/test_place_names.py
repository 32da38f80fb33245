"""Place names respect walls: a place is named after labelled furniture it can see.

The plans are made by hand: a corridor along y = 2 with a wall at y = 4, washbasins just
behind the wall (2.2 m from the corridor's end place at (5, 2)) and lounge chairs on the
corridor's side (2.69 m away). The washbasins are the nearer; only a doorway lets the place
see them.
"""

from __future__ import annotations

import math

import pytest
from shapely.geometry import Point, box

from cors.benchmark.floorplan import NAME_RADIUS, generate_map, seen_distance, sight_walls

WASHBASINS = [4, 4.2, 6, 5]
CHAIRS = [7.5, 0.5, 8.5, 1.0]


def plan(walls: list[tuple[float, float]]) -> dict:
    """The corridor plan with the wall at y = 4 made of segments spanning ``walls`` (x ranges:
    the gaps between them are doorways)."""
    return {
        "walls": [{"from": [a, 4], "to": [b, 4], "thickness": 0.2} for a, b in walls],
        "zones": [],
        "furniture": [
            {"id": "basins", "kind": "counter", "rect": WASHBASINS, "label": "the washbasins"},
            {"id": "chairs", "kind": "sofa", "rect": CHAIRS, "label": "the lounge chairs"},
        ],
        "aisles": [{"name": "the corridor", "from": [1, 2], "to": [5, 2]}],
        "landmarks": [{"id": "lounge", "name": "the lounge", "at": [1, 2]}],
    }


def name_at_5(data: dict) -> str:
    return generate_map(data)["places"]["p050_020"]["name"]


def test_furniture_behind_a_wall_is_not_what_a_place_is_named_after():
    here = Point(5, 2)
    # The premise: behind the wall, the washbasins are the nearest labelled furniture.
    assert box(*WASHBASINS).distance(here) < box(*CHAIRS).distance(here) <= NAME_RADIUS
    assert name_at_5(plan([(0, 10)])) == "the corridor by the lounge chairs"


def test_through_a_doorway_the_place_sees_the_nearer_furniture():
    assert name_at_5(plan([(0, 4.5), (5.5, 10)])) == "the corridor by the washbasins"


def test_a_part_seen_through_a_doorway_counts_at_its_own_distance():
    # The doorway at x 4.0–4.4 hides the washbasins' nearest point (5, 4.2) but shows their
    # western end: the distance is to the nearest point seen, not to the nearest point.
    data = plan([(0, 4.0), (4.4, 10)])
    got = seen_distance(box(*WASHBASINS), Point(5, 2), sight_walls(data))
    assert got is not None and 2.2 < got < math.hypot(1, 2.2) + 0.05
    assert name_at_5(data) == "the corridor by the washbasins"


@pytest.mark.parametrize("walls", [[(0, 10)], [(0, 4.5), (5.5, 10)]])
def test_without_seen_furniture_in_reach_a_place_is_named_by_its_coordinates(walls):
    data = plan(walls)
    data["furniture"].pop()  # no lounge chairs
    expected = "the corridor at (5, 2)" if walls == [(0, 10)] else "the corridor by the washbasins"
    assert name_at_5(data) == expected
