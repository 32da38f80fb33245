"""Lexicographic search on the vector cost of a commonsense ranking (equation 6 of the paper).

The cost of a route has one component per level of the ranking: the length inside the
regions of that level, and at ``len``'s level the route length, each in whole quanta per
edge (:mod:`cors.cost`), summed exactly along the route. Routes compare component by
component from the most avoided level. On small maps the search is A* with the Euclidean
distance to the goal on the ``len`` component only (in quanta, scaled as in
:attr:`cors.maps.TopologicalMap.quantum_heuristic_scale`, so admissible and consistent).
Both return a lexicographically optimal route; edges are only taken in their direction.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from itertools import count

from cors.errors import NoRoute
from cors.maps import Place, TopologicalMap
from cors.ranking import LEN, Ranking, RankingLike, as_ranking


@dataclass(frozen=True)
class Route:
    """A route on a map: its places, its length and the length inside each region crossed."""

    places: tuple[Place, ...]
    length: float
    inside: Mapping[str, float] = field(default_factory=dict)
    cost: tuple[int, ...] = ()  # its vector cost in whole quanta (cors.cost), level by level

    def crossed(self, eps: float = 1e-6) -> frozenset[str]:
        """The regions with more than ``eps`` metres of the route inside them."""
        return frozenset(r for r, m in self.inside.items() if m > eps)

    @property
    def edges(self) -> list[tuple[Place, Place]]:
        return list(zip(self.places, self.places[1:]))


def route_on(tmap: TopologicalMap, places: list[Place] | tuple[Place, ...]) -> Route:
    """The :class:`Route` through ``places``.

    Each step must follow an edge in its direction; otherwise :class:`~cors.errors.MapError`
    names the step.
    """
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


def levels_of(tmap: TopologicalMap, ranking: RankingLike | None) -> tuple[int, int, list[int | None]]:
    """``(number of levels, len's level, level of each map region or None)`` for ``ranking``."""
    if ranking is None:
        return 1, 0, [None] * len(tmap.region_ids)
    rank: Ranking = as_ranking(ranking)
    rank.check_regions(tmap.region_ids)
    return len(rank.groups), rank.len_level, [rank.level[r] for r in tmap.region_ids if r != LEN]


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
    equation 6, compared lexicographically and exactly (integer quanta per edge,
    :mod:`cors.cost`). ``ranking`` must rank exactly the map's regions; ``None`` searches
    on length alone. One-way edges are only taken in their direction. Raises
    :class:`~cors.errors.MapError` for an unknown start or goal before searching,
    :class:`~cors.errors.RankingError` for a ranking that does not fit the map, and
    :class:`~cors.errors.NoRoute` when the goal cannot be reached.
    """
    tmap.require_place(start, "start")
    tmap.require_place(goal, "goal")
    n, len_at, level = levels_of(tmap, ranking)
    places = _astar(tmap, start, goal, n, len_at, level, heuristic)
    if places is None:
        raise NoRoute(start, goal)
    route = route_on(tmap, places)
    return Route(route.places, route.length, route.inside, cost_of(tmap, places, n, len_at, level))


def cost_of(tmap: TopologicalMap, places, n: int, len_at: int, level: list[int | None]) -> tuple[int, ...]:
    """The integer vector cost of the walk through ``places`` (sum over its edges)."""
    vec = [0] * n
    quanta = tmap._edge_quanta
    for u, v in zip(places, places[1:]):
        e = tmap._edge(u, v)
        vec[len_at] += int(tmap._q_len[e])
        for r, q in quanta[e]:
            lv = level[r]
            if lv is not None:
                vec[lv] += q
    return tuple(vec)


def _astar(tmap, start, goal, n, len_at, level, heuristic) -> list[Place] | None:
    arcs, quanta, q_len = tmap._arcs, tmap._edge_quanta, tmap._q_len
    s, t = tmap.index_of(start), tmap.index_of(goal)
    scale = tmap.quantum_heuristic_scale if heuristic else 0.0
    gx, gy = tmap._xy[t].tolist() if len(tmap._xy) else (0.0, 0.0)
    xy = tmap._xy
    use_regions = any(lv is not None for lv in level)
    hcache: dict[int, int] = {}

    def h(i: int) -> int:
        x = hcache.get(i)
        if x is None:
            px, py = xy[i].tolist()
            x = hcache[i] = math.floor(scale * math.hypot(px - gx, py - gy))
        return x

    edge_cost: dict[int, tuple[int, ...]] = {}

    def cost(e: int) -> tuple[int, ...]:
        c = edge_cost.get(e)
        if c is None:
            vec = [0] * n
            vec[len_at] = int(q_len[e])
            if use_regions:
                for r, q in quanta[e]:
                    lv = level[r]
                    if lv is not None:
                        vec[lv] += q
            c = edge_cost[e] = tuple(vec)
        return c

    def f_key(g: tuple[int, ...], i: int) -> tuple[int, ...]:
        if scale == 0.0:
            return g
        f = list(g)
        f[len_at] += h(i)
        return tuple(f)

    tie = count()  # the counter breaks ties in the order places were reached
    zero = (0,) * n
    best: dict[int, tuple[int, ...]] = {s: zero}
    parent: dict[int, int | None] = {s: None}
    heap = [(f_key(zero, s), next(tie), zero, s)]
    while heap:
        _, _, g, u = heapq.heappop(heap)
        if g != best[u]:
            continue  # a stale entry: u was reached more cheaply since
        if u == t:
            path = [u]
            while parent[path[-1]] is not None:
                path.append(parent[path[-1]])  # type: ignore[arg-type]
            path.reverse()
            return [tmap._places[i] for i in path]
        for v, e in arcs[u]:
            c = cost(e)
            gv = tuple(a + b for a, b in zip(g, c))
            old = best.get(v)
            if old is None or gv < old:
                best[v] = gv
                parent[v] = u
                heapq.heappush(heap, (f_key(gv, v), next(tie), gv, v))
    return None
