"""Absolute scoring: each region scored 1–5 on its own, its length scaled by the score.

The baseline of Section VI-A of the CoRS paper (after Sugino et al., 2026): one call per
region gives a score ``s`` in 1–5; the length inside region ``r`` is scaled by ``6**z_r``
with ``z_r = (s_r - 3) / 2``. Where regions overlap, the overlap is costed once, with the
largest factor of the regions it lies in: an edge costs the sum, over the parts of the edge
that lie in the same set of regions, of each part's length times the largest factor of
that set (1 outside every region). Without overlaps this is the paper's
``(d - Σ_r e_r) + Σ_r e_r · 6**z_r``; with them it never counts a metre twice nor turns
negative. The route minimises this scalar cost (Dijkstra). A scalar cost has no lower
component that round-off could hide, so float sums are exact enough: round-off can only
choose between routes of equal cost. No comparison enters a score, so the same region
costs the same in any situation.
"""

from __future__ import annotations

import asyncio
import math
import weakref
from collections.abc import Mapping, Sequence
from itertools import pairwise
from typing import Any, Protocol

import networkx as nx
from shapely.geometry import LineString, Point

from cors.core.cost import QUANTUM
from cors.core.search import Route, route_on
from cors.errors import NoRoute
from cors.judges.base import Answer
from cors.maps.topological import Place, TopologicalMap
from cors.planners.base import BasePlanner, PlanResult, Problem, route_or_no_route, total_usage
from cors.planners.direct import edge_drawings, judgment

NEUTRAL_SCORE = 3
"""The score taken for an unusable answer: factor ``6**0 = 1``, the region's plain length."""


class ScoreJudge(Protocol):
    """What Absolute scoring asks: ``await judge.score(instruction, text)``, its ``value`` 1–5."""

    async def score(self, instruction: str, text: str) -> Answer: ...


def score_factor(score: int) -> float:
    """The factor ``6**z`` with ``z = (score - 3) / 2`` that scales the length inside a region."""
    return 6.0 ** ((score - 3) / 2)


Pieces = tuple[tuple[frozenset[str], float], ...]
"""An edge cut into parts by region boundaries: (regions containing the part, metres), one
entry per distinct set of regions (the empty set for the part outside every region)."""

_PIECES: weakref.WeakKeyDictionary[TopologicalMap, dict[tuple[Place, Place], Pieces]] = (
    weakref.WeakKeyDictionary()
)


def _intervals(line: LineString, shape: Any) -> list[tuple[float, float]]:
    """The stretches ``(from, to)`` (metres along the straight ``line``) that lie in ``shape``."""
    inter = line.intersection(shape)
    parts = getattr(inter, "geoms", [inter])
    out = []
    for part in parts:
        if part.is_empty or part.length <= 0.0:
            continue  # a point where the line touches the shape: no length
        ts = [line.project(Point(c)) for c in part.coords]
        out.append((min(ts), max(ts)))
    return out


def edge_pieces(
    points: Sequence[tuple[float, float]], length: float, regions: Mapping[str, Any]
) -> Pieces:
    """Cut the edge drawn through ``points`` into parts lying in the same set of ``regions``.

    ``regions`` maps region ids to shapely polygons (closed: a stretch along a boundary is
    inside). Each straight stretch of the drawing is cut exactly (shapely) at every region
    boundary it crosses; a part's length is scaled by ``length`` over the drawn length, as
    :func:`cors.maps.geometry.length_inside` scales ``e_r``.
    """
    drawn = math.fsum(math.dist(p, q) for p, q in pairwise(points))
    if drawn == 0.0:
        inside = frozenset(r for r, shape in regions.items() if shape.covers(Point(points[0])))
        return ((inside, length),)
    scale = length / drawn
    total: dict[frozenset[str], float] = {}
    for p, q in pairwise(points):
        if p == q:
            continue
        line = LineString([p, q])
        spans = {r: _intervals(line, shape) for r, shape in regions.items()}
        cuts = sorted(
            {0.0, line.length} | {t for iv in spans.values() for span in iv for t in span}
        )
        for t0, t1 in pairwise(cuts):
            if t1 <= t0:
                continue
            mid = (t0 + t1) / 2
            inside = frozenset(r for r, iv in spans.items() if any(a <= mid <= b for a, b in iv))
            total[inside] = total.get(inside, 0.0) + (t1 - t0) * scale
    return tuple(total.items())


def map_pieces(tmap: TopologicalMap) -> dict[tuple[Place, Place], Pieces]:
    """:func:`edge_pieces` of every way an edge can be taken, ``(u, v)``; computed once per map.

    Each edge is cut along its drawing (its ``path`` where given)."""
    cached = _PIECES.get(tmap)
    if cached is None:
        cached = {}
        for (u, v), drawing in edge_drawings(tmap).items():
            shapes = {r: tmap.regions[r].shape for r in tmap.inside(u, v)}
            cached[(u, v)] = edge_pieces(drawing, tmap.length(u, v), shapes)
        _PIECES[tmap] = cached
    return cached


def scaled_cost(pieces: Pieces, factor: Mapping[str, float]) -> float:
    """An edge's cost: each part's length times the largest factor of its regions (1 for none)."""
    return math.fsum(
        length * (max(factor.get(r, 1.0) for r in regions) if regions else 1.0)
        for regions, length in pieces
    )


def scaled_search(
    tmap: TopologicalMap, start: Place, goal: Place, factor: Mapping[str, float]
) -> Route:
    """The route of least scaled cost (:func:`scaled_cost`) from ``start`` to ``goal``.

    A region missing from ``factor`` counts at factor 1. Every factor is positive, so
    every edge costs more than zero and Dijkstra applies. ``Route.cost`` is the total in
    :data:`cors.core.cost.QUANTUM` units. Raises :class:`~cors.errors.NoRoute` when the goal
    cannot be reached.
    """
    tmap.require_place(start, "start")
    tmap.require_place(goal, "goal")
    pieces = map_pieces(tmap)
    bad = {
        r: f
        for r, f in factor.items()
        if not (isinstance(f, (int, float)) and math.isfinite(f) and f > 0)
    }
    if bad:
        raise ValueError(f"factors must be positive finite numbers, got {bad}")

    def weight(u: Place, v: Place, _data: Mapping[str, Any]) -> float:
        return scaled_cost(pieces[(u, v)], factor)

    try:
        cost, places = nx.single_source_dijkstra(tmap.graph, start, goal, weight=weight)
    except nx.NetworkXNoPath:
        raise NoRoute(start, goal) from None
    route = route_on(tmap, places)
    return Route(route.places, route.length, route.inside, (round(cost / QUANTUM),))


def _valid_score(value: Any) -> int | None:
    if isinstance(value, bool) or not isinstance(value, int) or not 1 <= value <= 5:
        return None
    return value


class AbsoluteScoring(BasePlanner):
    """Score every region 1–5 with the judge (concurrently), search on the scaled lengths."""

    uses_model = True
    reads_instruction = True

    def __init__(self, judge: ScoreJudge, *, name: str = "absolute"):
        self.judge = judge
        self.name = name

    async def _plan(self, problem: Problem) -> PlanResult:
        texts = problem.region_texts()
        regions = list(texts)
        answers = await asyncio.gather(
            *(self.judge.score(problem.instruction, texts[r]) for r in regions)
        )
        scores: dict[str, int] = {}
        judgments = []
        fallbacks = 0
        for region, got in zip(regions, answers, strict=True):
            score = _valid_score(got.value)
            fell_back = score is None or got.fallback
            scores[region] = NEUTRAL_SCORE if score is None else score
            fallbacks += fell_back
            judgments.append(
                judgment("score", (region,), str(scores[region]), got, fallback=fell_back)
            )
        factors = {r: score_factor(s) for r, s in scores.items()}
        route, status = route_or_no_route(
            lambda: scaled_search(problem.map, problem.start, problem.goal, factors)
        )
        return PlanResult(
            self.name,
            status,
            route,
            judgments=tuple(judgments),
            rounds=1 if regions else 0,
            calls=sum(j.calls for j in judgments),
            fallbacks=fallbacks,
            usage=total_usage(j.usage for j in judgments),
            notes={"scores": scores},
        )
