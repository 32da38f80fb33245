"""Lexicographic search on the vector cost of a commonsense ranking (equation 6 of the paper).

The cost of a route has one component per level of the ranking: the length inside the
regions of that level, and at ``len``'s level the route length, each in whole quanta per
edge (:mod:`cors.core.cost`), summed exactly along the route. Routes compare component by
component from the most avoided level. On small maps the search is A* with the Euclidean
distance to the goal on the ``len`` component only (in quanta, scaled as in
:attr:`cors.maps.TopologicalMap.quantum_heuristic_scale`, so admissible and consistent).
Both return a lexicographically optimal route; edges are only taken in their direction.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from itertools import count, pairwise

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import breadth_first_order, dijkstra

from cors.core.ranking import LEN, Ranking, RankingLike, as_ranking
from cors.errors import NoRoute
from cors.maps.topological import MapArrays, Place, TopologicalMap


@dataclass(frozen=True)
class Route:
    """A route on a map: its places, its length and the length inside each region crossed."""

    places: tuple[Place, ...]
    length: float
    inside: Mapping[str, float] = field(default_factory=dict)
    cost: tuple[int, ...] = ()  # its vector cost in whole quanta (cors.core.cost), level by level

    def crossed(self, eps: float = 1e-6) -> frozenset[str]:
        """The regions with more than ``eps`` metres of the route inside them."""
        return frozenset(r for r, m in self.inside.items() if m > eps)

    @property
    def edges(self) -> list[tuple[Place, Place]]:
        return list(pairwise(self.places))


def route_on(tmap: TopologicalMap, places: list[Place] | tuple[Place, ...]) -> Route:
    """The :class:`Route` through ``places``.

    Each step must follow an edge in its direction; otherwise :class:`~cors.errors.MapError`
    names the step.
    """
    length: list[float] = []
    inside: dict[str, list[float]] = {}
    for u, v in pairwise(places):
        length.append(tmap.length(u, v))
        for r, m in tmap.inside(u, v).items():
            inside.setdefault(r, []).append(m)
    return Route(
        tuple(places),
        math.fsum(length),
        {r: math.fsum(ms) for r, ms in inside.items()},
    )


def levels_of(
    tmap: TopologicalMap, ranking: RankingLike | None
) -> tuple[int, int, list[int | None]]:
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
    method: str = "auto",
) -> Route:
    """The lexicographically cheapest route from ``start`` to ``goal`` under ``ranking``.

    Implements the search of Section IV-D of the CoRS paper: the vector cost of
    equation 6, compared lexicographically and exactly (integer quanta per edge,
    :mod:`cors.core.cost`). ``ranking`` must rank exactly the map's regions; ``None`` searches
    on length alone. One-way edges are only taken in their direction. Raises
    :class:`~cors.errors.MapError` for an unknown start or goal before searching,
    :class:`~cors.errors.RankingError` for a ranking that does not fit the map, and
    :class:`~cors.errors.NoRoute` when the goal cannot be reached.

    ``method`` picks the strategy: ``"astar"`` (lexicographic A*, fastest on small maps),
    ``"levels"`` (one compiled Dijkstra per level, for large maps) or ``"auto"`` (A* below
    :data:`LEVELS_FROM` places). Both return a route of the same, optimal cost; between
    several routes of exactly that cost, A* returns the first it settles (places reached
    earlier, and edges given earlier, first) and the level search the goal's path in its
    last Dijkstra's shortest-path tree, so the two may pick different ones of the tied routes.
    """
    if method not in ("auto", "astar", "levels"):
        raise ValueError(f"method must be 'auto', 'astar' or 'levels', got {method!r}")
    tmap.require_place(start, "start")
    tmap.require_place(goal, "goal")
    n, len_at, level = levels_of(tmap, ranking)
    arrays = tmap.arrays
    if method == "levels" or (method == "auto" and len(arrays.places) >= LEVELS_FROM):
        found = _by_levels(tmap, start, goal, n, len_at, level)
    else:
        found = _astar(tmap, start, goal, n, len_at, level, heuristic)
    if found is None:
        raise NoRoute(start, goal)
    return _route(arrays, *found, n, len_at, level)


def _route(
    arrays: MapArrays,
    nodes: list[int],
    edges: list[int],
    n: int,
    len_at: int,
    level: list[int | None],
) -> Route:
    """The :class:`Route` through place indices ``nodes`` along edges ``edges`` (as route_on)."""
    regions = arrays.region_ids
    ptr, reg, lens, q_in = arrays.in_ptr, arrays.in_region, arrays.in_len, arrays.q_in
    inside: dict[str, list[float]] = {}
    vec = [0] * n
    vec[len_at] = int(arrays.q_len[edges].sum()) if edges else 0
    for e in edges:
        a, b = int(ptr[e]), int(ptr[e + 1])
        for r, m, q in zip(reg[a:b].tolist(), lens[a:b].tolist(), q_in[a:b].tolist(), strict=True):
            inside.setdefault(regions[r], []).append(m)
            if level[r] is not None:
                vec[level[r]] += q
    return Route(
        tuple(arrays.places[i] for i in nodes),
        math.fsum(arrays.length[edges].tolist()),
        {r: math.fsum(ms) for r, ms in inside.items()},
        tuple(vec),
    )


LEVELS_FROM = 2000
"""Maps with at least this many places are searched level by level (:func:`_by_levels`)."""


def level_costs(
    arrays: MapArrays, n: int, len_at: int, level: list[int | None]
) -> list[np.ndarray | None]:
    """Per level, every edge's cost in quanta (float64, exact below 2**53), or None if all zero."""
    m = len(arrays.edge_u)
    lv = np.array([-1 if x is None else x for x in level], dtype=np.int64)
    entry_level = lv[arrays.in_region] if len(lv) else np.zeros(0, dtype=np.int64)
    out: list[np.ndarray | None] = []
    for k in range(n):
        sel = entry_level == k
        c = None
        if sel.any():
            c = np.bincount(arrays.in_edge[sel], weights=arrays.q_in[sel], minlength=m)
        if k == len_at:
            c = arrays.q_len.astype(np.float64) if c is None else c + arrays.q_len
        out.append(c)
    return out


def _by_levels(
    tmap: TopologicalMap, start: Place, goal: Place, n: int, len_at: int, level: list[int | None]
) -> tuple[list[int], list[int]] | None:
    """Exact lexicographic search, one level after another, with SciPy's compiled graph routines.

    It keeps a set of *allowed* arcs, at first every arc, such that every start-to-goal walk
    along allowed arcs is optimal at the levels done so far and every optimal route is
    made of allowed arcs. A level is done in one of two ways:

    * if the goal can be reached from the start on allowed arcs that cost nothing at this
      level (a breadth-first search), the optimum is zero: allowed become the zero-cost
      arcs; consecutive levels are taken together while the goal stays reachable at zero
      cost on all of them (found by bisection, the furthest first);
    * otherwise Dijkstra from the start with this level's integer costs: allowed become the
      *tight* arcs (``dist[u] + c(u, v) == dist[v]``) from whose head the goal can be
      reached along tight arcs; every walk along them costs exactly ``dist[goal]`` (the
      costs telescope).

    Levels whose costs are zero on every allowed arc are skipped. The route is a
    breadth-first path from the start in the last allowed set: of the optimal routes, one
    with the fewest edges. Integer costs in float64 are exact while sums stay below
    ``2**53`` quanta (9·10⁹ km at 1 µm).
    """
    s, t = tmap.index_of(start), tmap.index_of(goal)
    if s == t:
        return [s], []
    arrays = tmap.arrays
    costs = level_costs(arrays, n, len_at, level)
    g = _Arcs(arrays.arc_src, arrays.arc_dst, arrays.arc_eid, arrays.arc_by_dst, len(arrays.places))
    nodes = np.arange(len(arrays.places), dtype=np.int64)  # current node -> place index
    ls, lt = s, t
    k = 0
    while k < n:
        c = costs[k]
        w = None if c is None else c[g.eid]
        if w is None or not w.any():
            k += 1
            continue
        zero = w == 0
        forward = g.reached(ls, zero) if zero.any() else None
        if forward is not None and forward[lt]:
            keep, k = _zero_levels(g, costs, k, zero, forward, ls, lt)
        else:
            dist = dijkstra(g.csr(w), directed=True, indices=ls)
            if not np.isfinite(dist[lt]):
                return None
            ds = dist[g.src]
            tight = np.isfinite(ds) & (ds + w == dist[g.dst])
            back = g.reached(lt, tight, reverse=True)
            keep = tight & back[g.dst]
            k += 1
        size = g.size
        used = g.keep(keep, (ls, lt))
        if g.size < size:
            new = np.cumsum(used) - 1
            ls, lt = int(new[ls]), int(new[lt])
            nodes = nodes[used]
    _, pred = breadth_first_order(g.csr(), ls, directed=True, return_predecessors=True)
    if pred[lt] < 0:
        return None  # only when no level had a cost to minimise (a map without edges)
    path = [lt]
    while path[-1] != ls:
        path.append(int(pred[path[-1]]))
    path.reverse()
    # the edge of each step: find its head in its tail's row of the allowed arcs
    rows = np.searchsorted(g.src, path[:-1]).tolist()
    dst, eid = g.dst, g.eid
    edges = []
    for row, head in zip(rows, path[1:], strict=True):
        while dst[row] != head:
            row += 1
        edges.append(int(eid[row]))
    return nodes[path].tolist(), edges


def _zero_levels(
    g: _Arcs,
    costs: list[np.ndarray | None],
    k: int,
    zero: np.ndarray,
    forward: np.ndarray,
    ls: int,
    lt: int,
) -> tuple[np.ndarray, int]:
    """The allowed arcs that cost nothing at level ``k`` (``zero``, on which the goal is
    reached: ``forward``) and at as many next levels as keep the goal reachable at zero
    cost, and the level after those."""
    masks = [zero]  # masks[i]: the allowed arcs that cost nothing at levels k .. k + i
    for c in costs[k + 1 :]:
        more = masks[-1] if c is None else masks[-1] & (c[g.eid] == 0)
        if not more.any():
            break
        masks.append(more)
    reach = {0: forward}
    lo, hi = 0, len(masks) - 1  # masks[lo] reaches the goal; find the last that does
    while lo < hi:
        mid = hi if len(reach) == 1 else (lo + hi + 1) // 2  # the furthest first
        reach[mid] = g.reached(ls, masks[mid])
        if reach[mid][lt]:
            lo = mid
        else:
            hi = mid - 1
    return masks[lo], k + lo + 1


class _Arcs:
    """The allowed arcs of :func:`_by_levels`: ``src`` sorted, ``by_dst`` the order by ``dst``."""

    def __init__(self, src, dst, eid, by_dst, size):
        self.src, self.dst, self.eid, self.by_dst, self.size = src, dst, eid, by_dst, size
        self._ones = np.ones(len(src))

    def _indptr(self, heads: np.ndarray) -> np.ndarray:
        indptr = np.zeros(self.size + 1, dtype=np.int32)
        np.cumsum(np.bincount(heads, minlength=self.size), out=indptr[1:])
        return indptr

    def csr(
        self,
        weights: np.ndarray | None = None,
        sel: np.ndarray | None = None,
        reverse: bool = False,
    ) -> csr_matrix:
        """The (selected) arcs as a CSR matrix, explicit zero weights kept as arcs;
        ``reverse`` turns every arc around."""
        if reverse:
            order = self.by_dst if sel is None else self.by_dst[sel[self.by_dst]]
            tails, heads = self.dst[order], self.src[order]
        elif sel is None:
            tails, heads, order = self.src, self.dst, None
        else:
            tails, heads, order = self.src[sel], self.dst[sel], sel
        if weights is None:
            data = self._ones[: len(tails)]
        else:
            data = weights if order is None else weights[order]
        return csr_matrix((data, heads, self._indptr(tails)), shape=(self.size, self.size))

    def reached(
        self, root: int, sel: np.ndarray | None = None, reverse: bool = False
    ) -> np.ndarray:
        """Which nodes ``root`` reaches along the (selected) arcs, or reaches ``root`` if
        ``reverse``."""
        seen = np.zeros(self.size, dtype=bool)
        graph = self.csr(None, sel, reverse)
        seen[breadth_first_order(graph, root, directed=True, return_predecessors=False)] = True
        return seen

    def keep(self, sel: np.ndarray, also: tuple[int, ...]) -> np.ndarray:
        """Keep the selected arcs and renumber the nodes still in use (and ``also``), in order,
        so both orders stay sorted; returns the mask of nodes kept."""
        moved = np.cumsum(sel, dtype=self.src.dtype) - 1
        by_dst = moved[self.by_dst[sel[self.by_dst]]]
        src, dst, eid = self.src[sel], self.dst[sel], self.eid[sel]
        used = np.zeros(self.size, dtype=bool)
        used[src] = used[dst] = True
        used[list(also)] = True
        if used.sum() > 0.75 * self.size:  # not worth renumbering: keep every node
            used[:] = True
            self.src, self.dst, self.eid, self.by_dst = src, dst, eid, by_dst
            return used
        new = np.cumsum(used, dtype=src.dtype) - 1
        self.src, self.dst, self.eid, self.by_dst = new[src], new[dst], eid, by_dst
        self.size = int(used.sum())
        return used


def edge_costs(
    tmap: TopologicalMap, n: int, len_at: int, level: list[int | None]
) -> Callable[[int], tuple[int, ...]]:
    """``cost(e)``: edge ``e``'s integer cost vector under the levels, computed once per edge."""
    arrays = tmap.arrays
    quanta, q_len = arrays.edge_quanta, arrays.q_len
    use_regions = any(lv is not None for lv in level)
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

    return cost


def first_optimal_route(
    tmap: TopologicalMap, start: Place, goal: Place, ranking: RankingLike | None = None
) -> Route:
    """The lexicographically cheapest route, as :func:`search`, and of the routes of exactly
    that cost the **first in the map's order of places**: where two of them part, the one
    that goes on to the place listed earlier in :attr:`TopologicalMap.places`.

    :func:`search` breaks such ties by the order the edges were given; this choice depends
    only on the places (and their order), the edges and the regions, so the same map with
    its edges listed in another order gives the same route. Two exact Dijkstra passes over
    the integer cost vectors (from the start, and to the goal against the edges), in pure
    Python: meant for the small maps a model is shown, not for the level search's sizes.
    Every edge costs at least one quantum of length, so the walk along optimal edges ends.
    Raises as :func:`search` does.
    """
    tmap.require_place(start, "start")
    tmap.require_place(goal, "goal")
    n, len_at, level = levels_of(tmap, ranking)
    cost = edge_costs(tmap, n, len_at, level)
    s, t = tmap.index_of(start), tmap.index_of(goal)
    arcs = tmap.arrays.arcs
    back: list[list[tuple[int, int]]] = [[] for _ in arcs]
    for u, row in enumerate(arcs):
        for v, e in row:
            back[v].append((u, e))
    from_start = _vector_dijkstra(s, arcs, cost, n)
    if t not in from_start:
        raise NoRoute(start, goal)
    to_goal = _vector_dijkstra(t, back, cost, n)
    best = from_start[t]
    nodes, edges = [s], []
    while nodes[-1] != t:
        u = nodes[-1]
        v, e = min(
            (v, e)
            for v, e in arcs[u]
            if v in to_goal
            and tuple(a + b + c for a, b, c in zip(from_start[u], cost(e), to_goal[v], strict=True))
            == best
        )
        nodes.append(v)
        edges.append(e)
    return _route(tmap.arrays, nodes, edges, n, len_at, level)


def _vector_dijkstra(root: int, arcs, cost, n: int) -> dict[int, tuple[int, ...]]:
    """Exact least cost vectors from ``root`` along ``arcs`` (per place: ``(head, edge)``)."""
    dist = {root: (0,) * n}
    heap = [(dist[root], root)]
    while heap:
        d, u = heapq.heappop(heap)
        if d > dist[u]:
            continue  # a stale entry
        for v, e in arcs[u]:
            dv = tuple(a + b for a, b in zip(d, cost(e), strict=True))
            old = dist.get(v)
            if old is None or dv < old:
                dist[v] = dv
                heapq.heappush(heap, (dv, v))
    return dist


def _astar(
    tmap: TopologicalMap,
    start: Place,
    goal: Place,
    n: int,
    len_at: int,
    level: list[int | None],
    heuristic: bool,
) -> tuple[list[int], list[int]] | None:
    arrays = tmap.arrays
    arcs, xy = arrays.arcs, arrays.xy
    s, t = tmap.index_of(start), tmap.index_of(goal)
    scale = tmap.quantum_heuristic_scale if heuristic else 0.0
    gx, gy = xy[t].tolist() if len(xy) else (0.0, 0.0)
    hcache: dict[int, int] = {}

    def h(i: int) -> int:
        x = hcache.get(i)
        if x is None:
            px, py = xy[i].tolist()
            x = hcache[i] = math.floor(scale * math.hypot(px - gx, py - gy))
        return x

    cost = edge_costs(tmap, n, len_at, level)

    def f_key(g: tuple[int, ...], i: int) -> tuple[int, ...]:
        if scale == 0.0:
            return g
        f = list(g)
        f[len_at] += h(i)
        return tuple(f)

    tie = count()  # the counter breaks ties in the order places were reached
    zero = (0,) * n
    best: dict[int, tuple[int, ...]] = {s: zero}
    parent: dict[int, tuple[int, int] | None] = {s: None}
    heap = [(f_key(zero, s), next(tie), zero, s)]
    while heap:
        _, _, g, u = heapq.heappop(heap)
        if g != best[u]:
            continue  # a stale entry: u was reached more cheaply since
        if u == t:
            path, edges = [u], []
            step = parent[u]
            while step is not None:
                p, e = step
                path.append(p)
                edges.append(e)
                step = parent[p]
            path.reverse()
            edges.reverse()
            return path, edges
        for v, e in arcs[u]:
            c = cost(e)
            gv = tuple(a + b for a, b in zip(g, c, strict=True))
            old = best.get(v)
            if old is None or gv < old:
                best[v] = gv
                parent[v] = (u, e)
                heapq.heappush(heap, (f_key(gv, v), next(tie), gv, v))
    return None
