"""Where the robot is: a place, or a point on an edge (a *virtual place*), and the ways on.

A robot reports its position as a place id or as ``(x, y)`` in the map's metres. A point is
snapped to the nearest edge (its drawing: the ``path`` where given, else the straight line
between its places) and becomes a :class:`Position` on it; a point within
:data:`AT_PLACE` of one of that edge's places is that place. From a position the robot can
go on to the edge's second place, and back to its first unless the edge is one-way:
:func:`ways_on` gives each way with its length and the length inside each region, measured
along the drawing and scaled to the edge's length as ``e_r`` is.
"""

from __future__ import annotations

import math
import weakref
from collections.abc import Sequence
from dataclasses import dataclass
from itertools import pairwise
from numbers import Real

import numpy as np
from shapely.geometry import LineString

from cors.errors import MapError
from cors.maps.topological import Place, TopologicalMap

AT_PLACE = 1e-3
"""Metres. A point this close to a place along its edge is at the place."""


@dataclass(frozen=True)
class Position:
    """A point on the edge written ``(u, v)``, ``offset`` metres along its drawing from ``u``.

    ``x``, ``y`` are the point on the drawing (the snapped position); ``off`` how far the
    reported point was from it."""

    x: float
    y: float
    u: Place
    v: Place
    offset: float
    off: float = 0.0

    def to_json(self) -> dict[str, object]:
        return {"x": self.x, "y": self.y, "edge": [self.u, self.v], "offset": self.offset}

    def __str__(self) -> str:
        return f"({self.x:.2f}, {self.y:.2f}) on {self.u}–{self.v}"


@dataclass(frozen=True)
class Way:
    """From a position onto the map: to ``place``, ``length`` metres, ``inside`` per region."""

    place: Place
    length: float
    inside: dict[str, float]


class _Segments:
    """Every edge's drawing as straight segments, for the nearest-edge query (numpy).

    Built from the map's arrays: a straight edge is one segment between its places, an edge
    with a ``path`` one segment per step of it, in the order the edges were given."""

    def __init__(self, tmap: TopologicalMap):
        arrays = tmap.arrays
        self.places, self.xy = arrays.places, arrays.xy
        self.u, self.v = arrays.edge_u, arrays.edge_v
        m = len(self.u)
        self.paths = {
            e: tuple((float(x), float(y)) for x, y in given["path"])
            for e, given in tmap.edges_given().items()
            if given.get("path")
        }
        counts = np.ones(m, dtype=np.int64)
        for e, path in self.paths.items():
            counts[e] = len(path) - 1
        ptr = np.zeros(m + 1, dtype=np.int64)
        np.cumsum(counts, out=ptr[1:])
        total = int(ptr[-1])
        self.a, self.b = np.empty((total, 2)), np.empty((total, 2))
        self.before = np.zeros(total)
        straight = np.ones(m, dtype=bool)
        straight[list(self.paths)] = False
        at = ptr[:-1][straight]
        self.a[at], self.b[at] = self.xy[self.u[straight]], self.xy[self.v[straight]]
        for e, path in self.paths.items():
            pts = np.asarray(path, dtype=np.float64)
            lo, hi = int(ptr[e]), int(ptr[e + 1])
            self.a[lo:hi], self.b[lo:hi] = pts[:-1], pts[1:]
            steps = np.hypot(*(pts[1:] - pts[:-1]).T)
            self.before[lo:hi] = np.concatenate(([0.0], np.cumsum(steps)[:-1]))
        self.owner = np.repeat(np.arange(m, dtype=np.int64), counts)
        self.d = self.b - self.a
        self.norm = np.einsum("ij,ij->i", self.d, self.d)

    def edge(self, k: int) -> tuple[Place, Place]:
        return self.places[int(self.u[k])], self.places[int(self.v[k])]

    def drawing(self, k: int) -> tuple[tuple[float, float], ...]:
        """Edge ``k``'s drawing from its first place to its second, as written."""
        path = self.paths.get(k)
        if path is not None:
            return path
        (ux, uy), (vx, vy) = self.xy[self.u[k]].tolist(), self.xy[self.v[k]].tolist()
        return ((ux, uy), (vx, vy))

    def nearest(self, x: float, y: float) -> tuple[int, float, tuple[float, float], float]:
        """``(edge, metres along its drawing, the point on it, distance)`` for the nearest."""
        d, norm = self.d, self.norm
        safe = np.where(norm > 0, norm, 1.0)
        dot = (x - self.a[:, 0]) * d[:, 0] + (y - self.a[:, 1]) * d[:, 1]
        t = np.where(norm > 0, dot / safe, 0.0)
        t = np.clip(t, 0.0, 1.0)
        fx, fy = self.a[:, 0] + d[:, 0] * t, self.a[:, 1] + d[:, 1] * t
        dist = np.hypot(fx - x, fy - y)
        i = int(np.argmin(dist))  # the first of equals: edges in the order given
        along = float(self.before[i] + t[i] * math.sqrt(norm[i]))
        return int(self.owner[i]), along, (float(fx[i]), float(fy[i])), float(dist[i])


_SEGMENTS: weakref.WeakKeyDictionary[TopologicalMap, _Segments] = weakref.WeakKeyDictionary()


def _segments(tmap: TopologicalMap) -> _Segments:
    seg = _SEGMENTS.get(tmap)
    if seg is None:
        seg = _SEGMENTS[tmap] = _Segments(tmap)
    return seg


def locate(tmap: TopologicalMap, at: object) -> Place | Position:
    """``at`` as a place (a place id of the map) or a :class:`Position` (a point ``(x, y)``).

    :class:`~cors.errors.MapError` for anything else, or a map without edges."""
    if tmap.has_place(at):
        return at
    xy = _point(at)
    if xy is None:
        raise MapError(
            f"position {at!r} is neither a place on the map nor a point [x, y]", tmap.source
        )
    seg = _segments(tmap)
    if not len(seg.owner):
        raise MapError("the map has no edge to place a position on", tmap.source)
    k, along, (fx, fy), off = seg.nearest(*xy)
    u, v = seg.edge(k)
    drawn = _drawn_length(seg.drawing(k))
    if along <= AT_PLACE:
        return u
    if drawn - along <= AT_PLACE:
        return v
    return Position(fx, fy, u, v, along, off)


def ways_on(tmap: TopologicalMap, pos: Position) -> list[Way]:
    """The ways from ``pos`` onto the map: to ``v``, and to ``u`` unless the edge is one-way."""
    path = tmap.edge_attrs(pos.u, pos.v)["path"]  # as written: a position's u, v are
    drawing = (
        tuple((float(x), float(y)) for x, y in path)
        if path
        else (tmap.position(pos.u), tmap.position(pos.v))
    )
    drawn = _drawn_length(drawing)
    scale = tmap.length(pos.u, pos.v) / drawn if drawn > 0 else 1.0
    to_v = _cut(drawing, pos.offset, drawn)
    to_u = list(reversed(_cut(drawing, 0.0, pos.offset)))
    regions = [r for r in tmap.inside(pos.u, pos.v)]
    ways = [_way(tmap, pos.v, to_v, scale, regions)]
    if tmap.has_edge(pos.v, pos.u):
        ways.append(_way(tmap, pos.u, to_u, scale, regions))
    return ways


def _way(
    tmap: TopologicalMap,
    place: Place,
    points: Sequence[tuple[float, float]],
    scale: float,
    regions: Sequence[str],
) -> Way:
    line = LineString(points)
    inside = {}
    for r in regions:
        m = line.intersection(tmap.regions[r].shape).length * scale
        if m > 0.0:
            inside[r] = m
    return Way(place, line.length * scale, inside)


def _cut(
    drawing: Sequence[tuple[float, float]], start: float, end: float
) -> list[tuple[float, float]]:
    """The part of the polyline ``drawing`` from ``start`` to ``end`` metres along it."""
    out: list[tuple[float, float]] = []
    run = 0.0
    for p, q in pairwise(drawing):
        seg = math.dist(p, q)
        lo, hi = max(start, run), min(end, run + seg)
        if hi >= lo and seg > 0:
            a = (p[0] + (q[0] - p[0]) * (lo - run) / seg, p[1] + (q[1] - p[1]) * (lo - run) / seg)
            b = (p[0] + (q[0] - p[0]) * (hi - run) / seg, p[1] + (q[1] - p[1]) * (hi - run) / seg)
            if not out:
                out.append(a)
            out.append(b)
        run += seg
    first = (drawing[0][0], drawing[0][1])
    return out if len(out) > 1 else (out * 2 if out else [first] * 2)


def _drawn_length(drawing: Sequence[tuple[float, float]]) -> float:
    return math.fsum(math.dist(p, q) for p, q in pairwise(drawing))


def _point(at: object) -> tuple[float, float] | None:
    if isinstance(at, (str, bytes)) or not isinstance(at, Sequence) or len(at) != 2:
        return None
    x, y = at
    if any(isinstance(c, bool) or not isinstance(c, Real) or not math.isfinite(c) for c in (x, y)):
        return None
    return float(x), float(y)


__all__ = ["AT_PLACE", "Position", "Way", "locate", "ways_on"]
