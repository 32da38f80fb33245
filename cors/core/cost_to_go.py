"""The cheapest cost from every place to one goal under a ranking: replanning in a lookup.

A robot on its way asks for the route from where it is now, again and again, to the same
goal under the same ranking. :class:`CostToGo` answers all of those at once: one backward
lexicographic search from the goal (the level method of :func:`cors.core.search.search`,
run over the reversed arcs and over every place instead of towards one start) gives every
place its optimal vector cost to the goal (equation 6 of the CoRS paper, in whole quanta,
:mod:`cors.core.cost`) and an optimal next step; the route from any place is then a walk
along next steps, linear in its length. Only a change of the ranking or the map needs a new
one.

Per level: Dijkstra from the goal over the arcs still allowed, with that level's integer
costs (exact in float64 below ``2**53`` quanta); the allowed arcs become the *tight* ones,
``c(u, v) + d(v) == d(u)``. Every walk along tight arcs is optimal at the levels done (the
costs telescope) and every optimal route is made of them, for every start at once. Levels
that cost nothing on any allowed arc are skipped. ``len`` costs at least one quantum on every
edge, so after its level every tight arc brings the goal strictly nearer: the walk along
next steps never cycles. Among optimal next steps the first arc in the map's adjacency order
is taken.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import breadth_first_order, dijkstra

from cors.core.cost import QUANTUM
from cors.core.ranking import RankingLike
from cors.core.search import Route, levels_of, route_on
from cors.core.search import _level_costs as level_costs  # TODO(maps arrays): public view
from cors.errors import NoRoute
from cors.maps.topological import Place, TopologicalMap


class CostToGo:
    """Every place's optimal vector cost to ``goal`` under ``ranking``, and its next step.

    ``ranking`` must rank exactly the map's regions (``None``: length alone). Raises
    :class:`~cors.errors.MapError` for a goal that is not a place.
    """

    def __init__(self, tmap: TopologicalMap, goal: Place, ranking: RankingLike | None = None):
        tmap.require_place(goal, "goal")
        self.map, self.goal = tmap, goal
        self.levels, self.len_level, level = levels_of(tmap, ranking)
        arrays = tmap.arrays
        n = len(arrays.places)
        # the arcs by their head: the reversed graph's rows, so no level sorts them again
        by_dst = np.argsort(arrays.arc_dst, kind="stable")
        src, dst = arrays.arc_src[by_dst].astype(np.int64), arrays.arc_dst[by_dst].astype(np.int64)
        eid = arrays.arc_eid[by_dst]
        t = tmap.index_of(goal)
        reach = np.zeros(n, dtype=bool)
        if len(src):
            reach[breadth_first_order(_reversed(src, dst, np.ones(len(src)), n), t, directed=True,
                                      return_predecessors=False)] = True
        else:
            reach[t] = True
        dist = np.zeros((self.levels, n))
        dist[:, ~reach] = np.inf
        keep = np.flatnonzero(reach[src] & reach[dst])  # the allowed arcs, as indices into by_dst
        src, dst, eid = src[keep], dst[keep], eid[keep]
        for k, cost in enumerate(level_costs(arrays, self.levels, self.len_level, level)):
            w = None if cost is None else cost[eid]
            if w is None or not w.any():
                continue  # nothing to pay at this level on any arc still allowed
            d = _level_distance(src, dst, w, reach, t, n)
            dist[k] = d
            tight = np.flatnonzero(w + d[dst] == d[src])
            src, dst, eid, keep = src[tight], dst[tight], eid[tight], keep[tight]
        self._dist = dist
        # each place's first allowed arc in the map's adjacency order (by tail, then edge)
        order = np.lexsort((by_dst[keep], src))
        tails, at = np.unique(src[order], return_index=True)
        self._next = np.full(n, -1, dtype=np.int64)
        self._next[tails] = dst[order][at]
        self._places = arrays.places

    def reaches(self, place: Place) -> bool:
        """Whether the goal can be reached from ``place``."""
        return bool(np.isfinite(self._dist[0, self.map.index_of(place)]))

    def cost(self, place: Place) -> tuple[int, ...]:
        """The optimal vector cost from ``place`` to the goal, in whole quanta, level by
        level; :class:`~cors.errors.NoRoute` if the goal cannot be reached from it."""
        i = self.map.index_of(place)
        if not np.isfinite(self._dist[0, i]):
            raise NoRoute(place, self.goal)
        return tuple(int(x) for x in self._dist[:, i])

    def places_from(self, place: Place) -> list[Place]:
        """The places of an optimal route from ``place`` to the goal."""
        self.map.require_place(place, "start")
        i = self.map.index_of(place)
        if not np.isfinite(self._dist[0, i]):
            raise NoRoute(place, self.goal)
        t = self.map.index_of(self.goal)
        path = [i]
        while path[-1] != t:
            path.append(int(self._next[path[-1]]))
        return [self._places[j] for j in path]

    def route_from(self, place: Place) -> Route:
        """An optimal :class:`~cors.core.search.Route` from ``place`` to the goal, with its cost."""
        route = route_on(self.map, self.places_from(place))
        return Route(route.places, route.length, route.inside, self.cost(place))

    def best_entry(self, entries: Sequence[tuple[Place, tuple[int, ...]]]) -> tuple[Place, tuple[int, ...]]:
        """Of ``(place, cost to reach it)`` pairs, the one whose total to the goal is least.

        For a start that is not a place (a point on an edge): its ways onto the map, each
        with its own vector cost. Ties go to the first given. :class:`NoRoute` if none of
        the places reaches the goal.
        """
        best: tuple[Place, tuple[int, ...]] | None = None
        for place, cost in entries:
            if not self.reaches(place):
                continue
            total = tuple(a + b for a, b in zip(cost, self.cost(place), strict=True))
            if best is None or total < best[1]:
                best = (place, total)
        if best is None:
            raise NoRoute(entries[0][0] if entries else None, self.goal)
        return best

    def __repr__(self) -> str:
        return f"CostToGo(goal={self.goal!r}, {self.levels} levels, {len(self._places)} places)"


def _level_distance(src: np.ndarray, dst: np.ndarray, w: np.ndarray, reach: np.ndarray,
                    t: int, n: int) -> np.ndarray:
    """Every place's least cost at one level to the goal ``t`` over the arcs ``src → dst``
    (the allowed ones, sorted by ``dst``), with costs ``w``.

    Most places reach the goal at no cost at a level (a region is avoided, or lies below
    ``len`` and off their way): those are found by one breadth-first search over the
    zero-cost arcs, and Dijkstra runs only over the rest, from a single source standing for
    every zero-cost place (an arc into one costs its own weight). On a level where every
    arc costs something (``len``'s) that is the whole map.
    """
    zero = w == 0
    free = np.zeros(n, dtype=bool)
    free[breadth_first_order(_reversed(src[zero], dst[zero], w[zero], n), t, directed=True,
                             return_predecessors=False)] = True
    rest = reach & ~free
    d = np.where(reach, 0.0, np.inf)
    if not rest.any():
        return d
    out = rest[src]
    inner, exits = out & rest[dst], out & free[dst]
    m = int(rest.sum())
    ids = np.full(n, -1, dtype=np.int64)
    ids[rest] = np.arange(1, m + 1)  # node 0 stands for every zero-cost place
    best_exit = np.full(n, np.inf)
    np.minimum.at(best_exit, src[exits], w[exits])  # one arc per place: csgraph would add duplicates
    leaving = np.flatnonzero(np.isfinite(best_exit))
    small = _reversed(
        np.concatenate([ids[leaving], ids[src[inner]]]),
        np.concatenate([np.zeros(len(leaving), dtype=np.int64), ids[dst[inner]]]),
        np.concatenate([best_exit[leaving], w[inner]]),
        m + 1,
        presorted=False,
    )
    d[rest] = dijkstra(small, directed=True, indices=0)[1:]
    return d


def _reversed(src: np.ndarray, dst: np.ndarray, weights: np.ndarray, n: int, *,
              presorted: bool = True) -> csr_matrix:
    """The arcs ``src → dst`` turned around (rows are heads), as CSR; explicit zero weights
    are kept as arcs. ``presorted``: the arcs are sorted by ``dst`` already."""
    if not presorted:
        order = np.argsort(dst, kind="stable")
        src, dst, weights = src[order], dst[order], weights[order]
    indptr = np.zeros(n + 1, dtype=np.int64)
    np.cumsum(np.bincount(dst, minlength=n), out=indptr[1:])
    return csr_matrix((weights, src, indptr), shape=(n, n))


def vector(tmap: TopologicalMap, ranking: RankingLike | None, length: float,
           inside: dict[str, float]) -> tuple[int, ...]:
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


__all__ = ["CostToGo", "vector"]
