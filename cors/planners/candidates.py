"""Candidate selection: the model picks one of m routes that differ in shape.

The baseline of Section VI-A of the CoRS paper (after Song et al. and Fang et al.): the
candidates come from geometry alone — the shortest route, then, among the shortest routes
through every place (start → p → goal for each place p), greedily the one farthest in
Hausdorff distance from those already chosen, up to ``m`` (3 in the paper). A route
through a place that visits a place twice (out to a far place and back along the same
way) is first shortened to the simple path it contains, so no candidate visits a place
twice or turns back on itself; on a map with one-way edges every candidate follows them.
The Hausdorff distance is taken between the routes as drawn (polylines, along each edge's
``path`` where given), not between their places: two routes along the same line are 0
apart. One call shows the candidates as place lists with their lengths and the regions each
crosses. An answer that names no candidate falls back to the shortest route (status
``fallback_shortest``, counted). The right route may not be among the candidates:
``benchmarks/candidate_ceiling.py`` measures how often it is.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from itertools import pairwise
from typing import Any, Protocol

import networkx as nx
import shapely
from shapely.geometry import LineString

from cors.core.search import Route, route_on
from cors.errors import NoRoute
from cors.judges.base import Answer
from cors.judges.prompts import CandidateListing
from cors.maps.topological import Place, TopologicalMap
from cors.planners.base import BasePlanner, PlanResult, Problem, Status, total_usage
from cors.planners.direct import edge_drawings, judgment, neutral_names, shortest_route


class RouteSelector(Protocol):
    """What Candidate selection asks: ``await judge.select_route(instruction, texts, candidates)``,
    its ``value`` the 1-based number of a candidate."""

    async def select_route(
        self, instruction: str, texts: Sequence[str], candidates: Sequence[CandidateListing]
    ) -> Answer: ...


HAUSDORFF_STEP = 0.25
"""Metres between the points at which :func:`hausdorff` samples a route (see there)."""


def route_line(tmap: TopologicalMap, places: Sequence[Place]) -> LineString:
    """A route as drawn: its edges' drawings (``path`` where given) joined (a point for one
    place)."""
    drawings = edge_drawings(tmap)
    points = [tmap.position(places[0])]
    for u, v in pairwise(places):
        points += drawings[(u, v)][1:]
    return LineString(points if len(points) > 1 else points * 2)


def hausdorff(
    tmap: TopologicalMap, a: Sequence[Place], b: Sequence[Place], *, step: float = HAUSDORFF_STEP
) -> float:
    """The Hausdorff distance between two routes as drawn (polylines), in metres.

    Each route is sampled every ``step`` metres at most and the distance from every sample
    of one to the other polyline (not to its samples) is taken both ways (GEOS). The
    distance to a polyline changes by at most the distance moved, so the result is never
    above the exact Hausdorff distance and below it by at most ``step / 2``.
    """
    la = shapely.segmentize(route_line(tmap, a), step)
    lb = shapely.segmentize(route_line(tmap, b), step)
    return float(shapely.hausdorff_distance(la, lb))


def simple_path(places: Sequence[Place]) -> tuple[Place, ...]:
    """The simple path a walk contains: each loop (a place visited again) cut out.

    From the start, the walk jumps to the last visit of each place it reaches, so every
    place appears once and every step is a step of the walk.
    """
    last = {p: i for i, p in enumerate(places)}
    out: list[Place] = []
    i = 0
    while i < len(places):
        out.append(places[i])
        i = last[places[i]] + 1
    return tuple(out)


def candidate_routes(tmap: TopologicalMap, start: Place, goal: Place, m: int = 3) -> list[Route]:
    """Up to ``m`` candidates: the shortest route first, then the farthest-apart via-place routes.

    Every candidate is a simple path (no place twice). Raises
    :class:`~cors.errors.NoRoute` when the goal cannot be reached.
    """
    if m < 1:
        raise ValueError(f"m must be at least 1, got {m}")
    shortest = shortest_route(tmap, start, goal)
    graph = tmap.graph
    _, from_start = nx.single_source_dijkstra(graph, start, weight="length")
    # the shortest route from each place to the goal: backwards from the goal, against the
    # direction of one-way edges
    _, from_goal = nx.single_source_dijkstra(
        graph.reverse(copy=False) if graph.is_directed() else graph, goal, weight="length"
    )
    pool: list[tuple[Place, ...]] = []
    seen = {shortest.places}
    for p in tmap.places:
        if p not in from_start or p not in from_goal:
            continue
        places = simple_path(tuple(from_start[p]) + tuple(reversed(from_goal[p]))[1:])
        if places not in seen:
            seen.add(places)
            pool.append(places)
    chosen = [shortest.places]
    lengths = {places: route_on(tmap, places).length for places in pool}
    # Each route's distance to the nearest chosen one, updated as routes are chosen.
    spread = {places: math.inf for places in pool}
    while len(chosen) < m and pool:
        for places in pool:
            # Rounded to micrometres so that sampling noise never breaks a tie.
            spread[places] = min(spread[places], round(hausdorff(tmap, places, chosen[-1]), 6))
        # Farthest first; among equals the shorter, then the earlier place (deterministic).
        best = max(pool, key=lambda ps: (spread[ps], -lengths[ps]))
        if spread[best] <= 0.0:
            break
        chosen.append(best)
        pool.remove(best)
    return [shortest] + [route_on(tmap, places) for places in chosen[1:]]


def _listing(route: Route, names: Mapping[Place, str], regions: Sequence[str]) -> CandidateListing:
    crossed = [
        (i, route.inside[r]) for i, r in enumerate(regions) if route.inside.get(r, 0.0) > 1e-6
    ]
    return CandidateListing([names[p] for p in route.places], route.length, crossed)


class CandidateSelection(BasePlanner):
    """Build ``m`` candidates from geometry, ask the judge to pick one, check the answer."""

    uses_model = True
    reads_instruction = True

    def __init__(self, judge: RouteSelector, *, m: int = 3, name: str = "candidates"):
        if m < 1:
            raise ValueError(f"m must be at least 1, got {m}")
        self.judge = judge
        self.m = m
        self.name = name
        # The candidates of each (map, start, goal), built once: the problems of a pair share
        # them (one per instruction), and the Hausdorff distances are the cost. The map is
        # kept with its routes, so that its id is never another map's.
        self._built: dict[tuple[int, Place, Place], tuple[TopologicalMap, tuple[Route, ...]]] = {}

    def candidates(self, problem: Problem) -> list[Route]:
        """The routes this planner shows for ``problem`` (from geometry alone; no model).

        Raises :class:`~cors.errors.NoRoute` when the goal cannot be reached."""
        key = (id(problem.map), problem.start, problem.goal)
        if key not in self._built:
            routes = candidate_routes(problem.map, problem.start, problem.goal, self.m)
            self._built[key] = (problem.map, tuple(routes))
        return list(self._built[key][1])

    async def _plan(self, problem: Problem) -> PlanResult:
        texts = problem.region_texts()
        try:
            candidates = self.candidates(problem)
        except NoRoute:
            return PlanResult(self.name, Status.NO_ROUTE, None)
        names = neutral_names(problem.map)
        regions = list(texts)
        notes: dict[str, Any] = {"candidates": [list(c.places) for c in candidates]}
        if len(candidates) == 1:
            # Nothing to choose: asking would pay for an answer that cannot change the route.
            notes["chosen"] = 1
            return PlanResult(self.name, Status.OK, candidates[0], notes=notes)
        listings = [_listing(c, names, regions) for c in candidates]
        got = await self.judge.select_route(
            problem.instruction, [texts[r] for r in regions], listings
        )
        value = got.value
        valid = (
            not isinstance(value, bool) and isinstance(value, int) and 1 <= value <= len(candidates)
        )
        if valid:
            route, status = candidates[value - 1], Status.OK
            notes["chosen"] = value
        else:
            route, status = candidates[0], Status.FALLBACK_SHORTEST
            notes["invalid_answer"] = repr(value)
        record = judgment("select_route", tuple(regions), value, got, fallback=not valid)
        return PlanResult(
            self.name,
            status,
            route,
            judgments=(record,),
            usage=total_usage([record.usage]),
            rounds=1,
            calls=record.calls,
            fallbacks=int(not valid),
            notes=notes,
        )
