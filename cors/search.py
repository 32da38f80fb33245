"""Lexicographic A* on the vector cost of a commonsense ranking (equation 6 of the paper).

The cost of a route has one component per level of the ranking: the length inside the
regions of that level, and at ``len``'s level the route length. Routes compare component by
component from the most avoided level. The heuristic is the Euclidean distance to the goal
on the ``len`` component only and zero elsewhere; scaled as in
:func:`cors.maps._heuristic_scale` it is admissible and consistent, so the search returns
a lexicographically optimal route. Costs are compared by :func:`cors.cost.key`, so float
round-off never orders two routes.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from itertools import count

from cors.cost import add, key
from cors.errors import NoRoute
from cors.maps import Place, TopologicalMap
from cors.ranking import LEN, Ranking, RankingLike, as_ranking


@dataclass(frozen=True)
class Route:
    """A route on a map: its places, its length and the length inside each region crossed."""

    places: tuple[Place, ...]
    length: float
    inside: Mapping[str, float] = field(default_factory=dict)
    cost: tuple[int, ...] = ()  # the comparison key of its vector cost, in quanta (cors.cost)

    def crossed(self, eps: float = 1e-6) -> frozenset[str]:
        """The regions with more than ``eps`` metres of the route inside them."""
        return frozenset(r for r, m in self.inside.items() if m > eps)

    @property
    def edges(self) -> list[tuple[Place, Place]]:
        return list(zip(self.places, self.places[1:]))


def route_on(tmap: TopologicalMap, places: list[Place] | tuple[Place, ...]) -> Route:
    """The :class:`Route` through ``places`` (consecutive places must share an edge)."""
    length: list[float] = []
    inside: dict[str, list[float]] = {}
    for u, v in zip(places, places[1:]):
        length.append(tmap.length(u, v))
        for r, m in tmap.inside(u, v).items():
            inside.setdefault(r, []).append(m)
    return Route(
        tuple(places),
        math.fsum(length),
        {r: math.fsum(ms) for r, ms in inside.items()},
    )


def search(
    tmap: TopologicalMap,
    start: Place,
    goal: Place,
    ranking: RankingLike | None = None,
    *,
    heuristic: bool = True,
) -> Route:
    """The lexicographically cheapest route from ``start`` to ``goal`` under ``ranking``.

    Implements the search of Section IV-D of the CoRS paper: the vector cost of
    equation 6, compared lexicographically, minimised by A* with the Euclidean distance to
    the goal on the ``len`` component (admissible and consistent). ``ranking`` must rank
    exactly the map's regions; ``None`` searches on length alone. Costs are compared by
    :func:`cors.cost.key`, so round-off never orders two routes. Raises
    :class:`~cors.errors.MapError` for an unknown start or goal before searching,
    :class:`~cors.errors.RankingError` for a ranking that does not fit the map, and
    :class:`~cors.errors.NoRoute` when the goal cannot be reached.
    """
    tmap.require_place(start, "start")
    tmap.require_place(goal, "goal")
    if ranking is None:
        n, len_at, level = 1, 0, {}
    else:
        rank: Ranking = as_ranking(ranking)
        rank.check_regions(tmap.region_ids)
        n, len_at = len(rank.groups), rank.len_level
        level = {r: lv for r, lv in rank.level.items() if r != LEN}

    graph = tmap.graph
    scale = tmap.heuristic_scale if heuristic else 0.0
    gx, gy = tmap.position(goal)

    def h(place: Place) -> float:
        x, y = tmap.position(place)
        return scale * math.hypot(x - gx, y - gy)

    edge_cost: dict[tuple[Place, Place], tuple[float, ...]] = {}

    def cost(u: Place, v: Place) -> tuple[float, ...]:
        c = edge_cost.get((u, v))
        if c is None:
            data = graph.edges[u, v]
            vec = [0.0] * n
            vec[len_at] = data["length"]
            if level:  # on length alone, regions play no part
                for r, m in data["inside"].items():
                    vec[level[r]] += m
            c = edge_cost[(u, v)] = edge_cost[(v, u)] = tuple(vec)
        return c

    def f_key(g: tuple[float, ...], place: Place) -> tuple[int, ...]:
        if scale == 0.0:
            return key(g)
        f = list(g)
        f[len_at] += h(place)
        return key(tuple(f))

    # The counter breaks ties so that places are never compared (they may be unorderable).
    tie = count()
    zero = (0.0,) * n
    best: dict[Place, tuple[int, ...]] = {start: key(zero)}
    parent: dict[Place, Place | None] = {start: None}
    heap: list[tuple[tuple[int, ...], int, tuple[float, ...], Place]] = [
        (f_key(zero, start), next(tie), zero, start)
    ]
    while heap:
        _, _, g, u = heapq.heappop(heap)
        if key(g) != best[u]:
            continue  # a stale entry: u was reached more cheaply since
        if u == goal:
            places = [u]
            while parent[places[-1]] is not None:
                places.append(parent[places[-1]])  # type: ignore[arg-type]
            places.reverse()
            route = route_on(tmap, places)
            return Route(route.places, route.length, route.inside, key(g))
        for v in graph.neighbors(u):
            gv = add(g, cost(u, v))
            kv = key(gv)
            old = best.get(v)
            if old is None or kv < old:
                best[v] = kv
                parent[v] = u
                heapq.heappush(heap, (f_key(gv, v), next(tie), gv, v))
    raise NoRoute(start, goal)
