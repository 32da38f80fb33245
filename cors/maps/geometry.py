"""Region geometry: polygons and the length of an edge inside a region, ``e_r(u, v)``."""

from __future__ import annotations

import math
from collections.abc import Sequence

from shapely.geometry import LineString, Point, Polygon, box
from shapely.validation import explain_validity


def rect(x0: float, y0: float, x1: float, y1: float) -> Polygon:
    """An axis-aligned rectangle from two opposite corners (in any order)."""
    return box(min(x0, x1), min(y0, y1), max(x0, x1), max(y0, y1))


def polygon(points: Sequence[Sequence[float]]) -> Polygon:
    """A polygon from its corner points (the ring is closed automatically)."""
    return Polygon([(float(x), float(y)) for x, y in points])


def polygon_problem(poly: Polygon) -> str | None:
    """Why ``poly`` cannot be a region (empty, zero area, self-intersecting), or None."""
    if poly.is_empty:
        return "the polygon is empty"
    if poly.area <= 0.0:
        return "the polygon has zero area (its corners lie on one line or coincide)"
    if not poly.is_valid:
        return f"the polygon is invalid ({explain_validity(poly)})"
    return None


def length_inside(
    p: Sequence[float], q: Sequence[float], region: Polygon, edge_length: float | None = None
) -> float:
    """The length of the straight edge from ``p`` to ``q`` that lies inside ``region``.

    The region is a closed set: a segment lying along its boundary counts as inside, one
    that only touches a corner or a side at a point does not (zero length). When the edge's
    length is set to something other than the distance between its ends, the inside length
    is scaled by ``edge_length / distance``, so a region covering the whole edge counts the
    edge's whole length. An edge whose ends coincide counts its whole length when that
    point lies in the region.
    """
    seg_len = math.dist(p, q)
    if edge_length is None:
        edge_length = seg_len
    if seg_len == 0.0:
        return edge_length if region.covers(Point(p)) else 0.0
    inside = LineString([p, q]).intersection(region).length
    if inside <= 0.0:
        return 0.0
    inside = min(inside, seg_len)
    return edge_length * (inside / seg_len) if edge_length != seg_len else inside
