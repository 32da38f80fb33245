"""Planning again towards one goal, from wherever the robot is, under a ranking that changes.

A robot on its way asks again and again for the route from where it is now to the same goal.
What changes between two asks is the ranking (a region seen anew is judged again) and the
start; the map's places and edges do not. :class:`GoalSearch` keeps what does not change:
every place's shortest distance to the goal in whole quanta of length (:mod:`cors.core.cost`),
found once by one compiled Dijkstra over the reversed arcs. That distance is a consistent
lower bound of the ``len`` part of the vector cost of equation 6 of the CoRS paper and zero
on the other parts, so a lexicographic A* that adds it at ``len``'s level returns the
optimal cost exactly, as :func:`cors.core.search.search` does. Because it is exact on
length, the search walks down the shortest route when no region ranked above ``len`` lies
on it, and otherwise settles only the places that can still be on an optimal route; equal
keys go to the place nearer the goal.

A start need not be a place: a point on an edge enters the map at the edge's ends, each at
its own cost (:func:`cors.online.position.ways_on`), and the search starts from all of
them at once. Where the map is large and the ranking keeps the route far from the shortest
one, A* would settle most of the map in Python; past a budget of settled places
(:func:`default_budget`) it stops and the level search (one compiled Dijkstra per level)
answers instead, with the same cost.
"""

from __future__ import annotations

import heapq
from collections.abc import Sequence
from itertools import count

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from cors.core.cost import QUANTUM
from cors.core.ranking import RankingLike
from cors.core.search import Route, edge_costs, levels_of, route_on, search
from cors.errors import NoRoute
from cors.maps.topological import Place, TopologicalMap

Entry = tuple[Place, tuple[int, ...]]
"""A way onto the map: a place, and the vector cost of getting there (zeros for a place)."""


def default_budget(places: int) -> int:
    """Places A* may settle before the level search answers instead: a twentieth of the map
    (at least 1000), about as long as the level search itself takes in Python's place."""
    return max(1000, places // 20)


class GoalSearch:
    """Routes to ``goal`` on ``tmap``, from any place or set of entries, under any ranking.

    Raises :class:`~cors.errors.MapError` for a goal that is not a place.
    """

    def __init__(self, tmap: TopologicalMap, goal: Place, *, budget: int | None = None):
        tmap.require_place(goal, "goal")
        arrays = tmap.arrays
        n = len(arrays.places)
        self.map, self.goal = tmap, goal
        self.budget = default_budget(n) if budget is None else budget
        src, dst = arrays.arc_src.astype(np.int64), arrays.arc_dst.astype(np.int64)
        w = arrays.q_len[arrays.arc_eid].astype(np.float64)
        # one arc per (head, tail), the shortest: csgraph would add up parallel arcs
        order = np.lexsort((w, src, dst))
        src, dst, w = src[order], dst[order], w[order]
        first = np.ones(len(src), dtype=bool)
        first[1:] = (src[1:] != src[:-1]) | (dst[1:] != dst[:-1])
        reversed_arcs = csr_matrix((w[first], (dst[first], src[first])), shape=(n, n))
        h = dijkstra(reversed_arcs, directed=True, indices=tmap.index_of(goal))
        self._reach = np.isfinite(h)
        self._h: list[float] = h.tolist()

    def reaches(self, place: Place) -> bool:
        """Whether the goal can be reached from ``place``."""
        return bool(self._reach[self.map.index_of(place)])

    def distance(self, place: Place) -> float:
        """The shortest length from ``place`` to the goal in metres (inf if it cannot)."""
        return self._h[self.map.index_of(place)] * QUANTUM

    def route(self, start: Place, ranking: RankingLike | None = None) -> Route:
        """The lexicographically cheapest route from the place ``start`` (as ``search``)."""
        self.map.require_place(start, "start")
        n = levels_of(self.map, ranking)[0]
        return self.route_from([(start, (0,) * n)], ranking)[1]

    def route_from(
        self, entries: Sequence[Entry], ranking: RankingLike | None = None
    ) -> tuple[int, Route]:
        """The cheapest way to the goal through one of ``entries``: its index in
        ``entries`` and the route from its place, whose ``cost`` includes the entry's own.
        Of entries with equal totals, any may be taken. Raises :class:`~cors.errors.NoRoute` if no
        entry reaches the goal."""
        if not entries:
            raise ValueError("route_from needs at least one entry")
        tmap = self.map
        n, len_at, level = levels_of(tmap, ranking)
        for place, cost in entries:
            tmap.require_place(place, "start")
            if len(cost) != n:
                raise ValueError(
                    f"entry {place!r}: a cost of {len(cost)} levels, the ranking has {n}"
                )
        found = self._astar(entries, n, len_at, level)
        if found is None:  # the budget ran out: the level search, entry by entry
            found = self._by_levels(entries, ranking)
        k, places, total = found
        route = route_on(tmap, places)
        return k, Route(route.places, route.length, route.inside, total)

    def _astar(self, entries, n, len_at, level):
        tmap, h = self.map, self._h
        arcs = tmap.arrays.arcs
        cost = edge_costs(tmap, n, len_at, level)
        t = tmap.index_of(self.goal)
        tie = count()
        best: dict[int, tuple[int, ...]] = {}
        parent: dict[int, tuple[int, int]] = {}  # place -> (previous place or -1 - entry, edge)
        heap: list = []

        def push(v: int, g: tuple[int, ...], via: tuple[int, int]) -> None:
            old = best.get(v)
            if old is not None and g >= old:
                return
            best[v], parent[v] = g, via
            f = list(g)
            f[len_at] += int(h[v])
            heapq.heappush(heap, (tuple(f), -g[len_at], next(tie), g, v))

        for k, (place, g0) in enumerate(entries):
            i = tmap.index_of(place)
            if self._reach[i]:
                push(i, tuple(g0), (-1 - k, -1))
        settled = 0
        while heap:
            *_, g, u = heapq.heappop(heap)
            if g != best[u]:
                continue  # a stale entry: u was reached more cheaply since
            if u == t:
                return self._walk_back(parent, t, g)
            settled += 1
            if settled > self.budget:
                return None
            for v, e in arcs[u]:
                if self._reach[v]:
                    c = cost(e)
                    push(v, tuple(a + b for a, b in zip(g, c, strict=True)), (u, e))
        raise NoRoute(entries[0][0], self.goal)

    def _walk_back(self, parent, t: int, total: tuple[int, ...]):
        places = self.map.arrays.places
        path = [t]
        while True:
            prev, _ = parent[path[-1]]
            if prev < 0:
                break
            path.append(prev)
        path.reverse()
        return -1 - parent[path[0]][0], [places[i] for i in path], total

    def _by_levels(self, entries, ranking):
        best = None
        for k, (place, g0) in enumerate(entries):
            if not self.reaches(place):
                continue
            route = search(self.map, place, self.goal, ranking, method="levels")
            total = tuple(a + b for a, b in zip(g0, route.cost, strict=True))
            if best is None or total < best[2]:
                best = (k, list(route.places), total)
        if best is None:
            raise NoRoute(entries[0][0], self.goal)
        return best

    def __repr__(self) -> str:
        return f"GoalSearch(goal={self.goal!r}, {len(self._h)} places)"


def vector(
    tmap: TopologicalMap, ranking: RankingLike | None, length: float, inside: dict[str, float]
) -> tuple[int, ...]:
    """The vector cost, in whole quanta, of a piece of route with ``length`` metres and
    ``inside`` metres in each region (a part of an edge, from a point on it)."""
    n, len_at, level = levels_of(tmap, ranking)
    index = {r: i for i, r in enumerate(tmap.region_ids)}
    out = [0] * n
    out[len_at] = round(length / QUANTUM)
    for region, metres in inside.items():
        lv = level[index[region]]
        if lv is not None:
            out[lv] += round(metres / QUANTUM)
    return tuple(out)


__all__ = ["Entry", "GoalSearch", "default_budget", "vector"]
