"""The conditions every endpoint pair of a scenario must meet (docs/benchmark.md), as code.

Shortest routes are analysed exactly: lengths are the integer-quantised costs of
:mod:`cors.core.cost`, so "all routes of shortest length" is the set of paths in the
shortest-path DAG (edges ``u → v`` with ``d(s, u) + c(u, v) + d(v, g) = d(s, g)``), and a
property of every shortest route is a reachability question on that DAG — no enumeration
that could blow up on a grid. :func:`shortest_routes` enumerates them anyway for tests.

:func:`pair_problems` returns, for one pair, every condition it breaks (empty when it
meets them all). Beyond the conditions docs/benchmark.md states, it checks what makes the
baseline scores exact in every environment (e.g. in scenario 5 the route that
minimises length inside regions is a shortest route with the reference's crossing).

Rules v2 add ρ (:func:`rho`, :func:`rho_range`): how a pair's detour compares with the
length its shortest route runs inside regions, and the spread of ρ an environment must have
(:func:`spread_problems`, the ``RHO_*`` constants). :func:`rho_from_records` computes ρ from
a run's records.
"""

from __future__ import annotations

import weakref
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from typing import TYPE_CHECKING

import networkx as nx

from cors.benchmark.scenarios import Scenario
from cors.benchmark.spec import DETOUR_MIN_METRES, DETOUR_MIN_RATIO, EPS, crossed, is_detour
from cors.core.cost import QUANTUM
from cors.core.ranking import LEN, Ranking, all_above_len, uniform
from cors.core.search import Route, search
from cors.errors import NoRoute
from cors.maps.topological import Place, TopologicalMap

if TYPE_CHECKING:
    from cors.benchmark.record import Record


def detour_is_large(route_length: float, shortest_length: float) -> bool:
    """Whether a detour costs "more than a little": both thresholds met (docs/benchmark.md)."""
    extra = route_length - shortest_length
    return extra >= DETOUR_MIN_RATIO * shortest_length - EPS and extra >= DETOUR_MIN_METRES - EPS


_QUANTA: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()
"""Per map graph, every directed edge's length in quanta (pair checks ask millions of times)."""


def _quanta(tmap: TopologicalMap) -> dict[tuple[Place, Place], int]:
    table = _QUANTA.get(tmap.graph)
    if table is None:
        table = {}
        directed = tmap.graph.is_directed()
        for u, v in tmap.graph.edges():
            table[u, v] = round(tmap.length(u, v) / QUANTUM)
            if not directed:
                table[v, u] = table[u, v]
        _QUANTA[tmap.graph] = table
    return table


_DISTANCES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()
"""Per map graph, exact distances from (and to) each place asked so far: the pair search
asks for the same few dozen places tens of thousands of times."""


def _distances(tmap: TopologicalMap, place: Place, *, to: bool = False) -> dict[Place, int]:
    """Shortest distances in quanta from ``place`` (``to``: to ``place``, against the edges)."""
    memo = _DISTANCES.setdefault(tmap.graph, {})
    key = (place, to)
    if key not in memo:
        table = _quanta(tmap)
        graph = tmap.graph
        if to and graph.is_directed():
            graph = graph.reverse(copy=False)
            weight = lambda a, b, _d: table[b, a]  # noqa: E731 - the forward edge b → a
        else:
            weight = lambda a, b, _d: table[a, b]  # noqa: E731
        memo[key] = nx.single_source_dijkstra_path_length(graph, place, weight=weight)
    return memo[key]


def _q(tmap: TopologicalMap, u: Place, v: Place) -> int:
    """The edge's length in integer quanta: sums of these are exact, so ties stay ties."""
    return _quanta(tmap)[u, v]


def shortest_length(tmap: TopologicalMap, start: Place, goal: Place) -> Route:
    """A shortest route (length first; regions only break ties, so any ranking's shortest)."""
    return search(
        tmap, start, goal, Ranking(((LEN,), tuple(tmap.region_ids))) if tmap.region_ids else None
    )


@dataclass(frozen=True)
class Shortest:
    """Distances from the start and to the goal in integer cost units, and the shortest length."""

    start: Place
    goal: Place
    from_start: dict[Place, int]
    to_goal: dict[Place, int]
    length_q: int

    def on_dag(self, tmap: TopologicalMap, u: Place, v: Place) -> bool:
        """Whether the directed edge ``u → v`` lies on some shortest route."""
        q = _quanta(tmap)[u, v]
        fu, tv = self.from_start.get(u), self.to_goal.get(v)
        return fu is not None and tv is not None and fu + q + tv == self.length_q


def shortest(tmap: TopologicalMap, start: Place, goal: Place) -> Shortest:
    """The exact shortest-route structure between ``start`` and ``goal``; :class:`NoRoute` if none."""
    ds = _distances(tmap, start)
    if goal not in ds:
        raise NoRoute(start, goal)
    dg = _distances(tmap, goal, to=True)
    return Shortest(start, goal, ds, dg, ds[goal])


def _edge_crosses(tmap: TopologicalMap, u: Place, v: Place, regions: frozenset[str]) -> bool:
    inside = tmap.inside(u, v)
    return any(inside.get(r, 0.0) > EPS for r in regions)


def shortest_route_avoiding(tmap: TopologicalMap, sh: Shortest, regions: Iterable[str]) -> bool:
    """Whether some shortest route crosses none of ``regions``."""
    regions = frozenset(regions)
    seen = {sh.start}
    stack = [sh.start]
    while stack:
        u = stack.pop()
        if u == sh.goal:
            return True
        for v in tmap.graph.neighbors(u):
            if v not in seen and sh.on_dag(tmap, u, v) and not _edge_crosses(tmap, u, v, regions):
                seen.add(v)
                stack.append(v)
    return False


def regions_on_shortest(tmap: TopologicalMap, sh: Shortest) -> frozenset[str]:
    """Every region that some shortest route crosses (any DAG edge lies on a shortest route)."""
    out: set[str] = set()
    for u, v in tmap.graph.edges():
        for a, b in ((u, v), (v, u)):
            if sh.on_dag(tmap, a, b):
                out |= {r for r, m in tmap.inside(a, b).items() if m > EPS}
    return frozenset(out)


def every_shortest_crosses_exactly(
    tmap: TopologicalMap, sh: Shortest, regions: frozenset[str]
) -> bool:
    """Whether every shortest route crosses each of ``regions`` and no other region."""
    if regions_on_shortest(tmap, sh) - regions:
        return False
    return all(not shortest_route_avoiding(tmap, sh, {r}) for r in regions)


def route_avoiding_all_exists(tmap: TopologicalMap, start: Place, goal: Place) -> bool:
    """Whether some route (of any length) crosses no region at all."""
    keep = [
        (u, v)
        for u, v in tmap.graph.edges()
        if not _edge_crosses(tmap, u, v, frozenset(tmap.region_ids))
    ]
    g = nx.Graph(keep)
    return start in g and goal in g and nx.has_path(g, start, goal)


def shortest_routes(
    tmap: TopologicalMap, start: Place, goal: Place, limit: int = 100_000
) -> Iterator[tuple[Place, ...]]:
    """Every route of shortest (quantised) length, as place tuples; at most ``limit`` of them."""
    sh = shortest(tmap, start, goal)
    count = 0
    path = [start]

    def walk(u: Place) -> Iterator[tuple[Place, ...]]:
        nonlocal count
        if u == goal:
            count += 1
            yield tuple(path)
            return
        for v in sorted(tmap.graph.neighbors(u), key=str):
            if count >= limit:
                return
            if sh.on_dag(tmap, u, v):
                path.append(v)
                yield from walk(v)
                path.pop()

    yield from walk(start)


@dataclass(frozen=True)
class PairResult:
    """A checked pair: its reference route and shortest length, or the conditions it breaks."""

    start: Place
    goal: Place
    reference_route: Route | None
    shortest_length: float
    problems: tuple[str, ...]


def _fmt(regions: Iterable[str]) -> str:
    regions = sorted(regions)
    return "{" + ", ".join(regions) + "}"


def check_pair(scn: Scenario, start: Place, goal: Place, *, quick: bool = False) -> PairResult:
    """Check every condition of ``scn``'s role (its number) for the pair ``start → goal``.

    ``quick`` stops at a failing condition (a) — the cheap test most candidate pairs fail —
    when pairs are being searched for rather than reported on.
    """
    m = scn.map
    try:
        sh = shortest(m, start, goal)
    except NoRoute:
        return PairResult(start, goal, None, 0.0, ("no route joins the endpoints",))
    p: list[str] = []
    all_regions = frozenset(scn.regions)
    # docs/benchmark.md: every shortest route crosses at least one region.
    if shortest_route_avoiding(m, sh, all_regions):
        p.append("a shortest route crosses no region (condition a)")
        if quick:
            return PairResult(start, goal, None, sh.length_q * QUANTUM, tuple(p))
    shortest_len = shortest_length(m, start, goal).length
    ref = search(m, start, goal, scn.reference)
    x = crossed(ref)
    # The reference behaves as the scenario declares.
    if x != scn.cross:
        p.append(f"the reference route crosses {_fmt(x)}, the scenario declares {_fmt(scn.cross)}")
    if is_detour(ref.length, shortest_len) != scn.detour_right:
        p.append(
            f"the reference route {'detours' if is_detour(ref.length, shortest_len) else 'does not detour'}"
            f" ({ref.length:.2f} m vs shortest {shortest_len:.2f} m), but detour right is {scn.detour_right}"
        )
    # (b): where a detour is right, it costs more than a little.
    if scn.detour_right and not detour_is_large(ref.length, shortest_len):
        p.append(
            f"the reference detour is too small ({ref.length:.2f} m vs shortest {shortest_len:.2f} m; "
            "needs at least 10 % and 2 m more) (condition b)"
        )
    n = scn.number
    # Where no detour is right, every shortest route must do what the reference does, so the
    # shortest path matches however its ties are broken.
    if n in (2, 5, 9) and not every_shortest_crosses_exactly(m, sh, scn.cross):
        p.append(f"not every shortest route crosses exactly {_fmt(scn.cross)}")
    # A route around everything exists (and, in 2 and 9, costs more than a little): caution
    # that avoids every region must then detour or give up the reference's crossing.
    if n in (2, 4, 9):
        around = search(m, start, goal, uniform(m.region_ids))
        if crossed(around):
            p.append("no route avoids every region")
        elif n in (2, 9) and not detour_is_large(around.length, shortest_len):
            p.append(
                f"the route around the region is too short a detour "
                f"({around.length:.2f} m vs {shortest_len:.2f} m)"
            )
    # No route avoids both regions (5, 6, 8).
    if n in (5, 6, 8) and route_avoiding_all_exists(m, start, goal):
        p.append("a route avoids every region, but the scenario needs every route to cross one")
    if n == 5:
        # Two regions, one crossed by the reference (scenarios.REGION_COUNT, CROSS_COUNT).
        (a,) = scn.cross
        (b,) = all_regions - {a}
        alt = search(m, start, goal, Ranking(((a,), (b,), (LEN,))))
        if crossed(alt) != {b}:
            p.append(f"no route crosses only {b!r}")
        elif ref.inside.get(a, 0.0) > alt.inside[b] + EPS:
            p.append(
                f"the reference's crossing of {a!r} is longer inside than the other crossing of {b!r}"
            )
        rankings = (
            ("every region above len", all_above_len(scn.reference)),
            ("uniform", uniform(m.region_ids)),
        )
        for label, ranking in rankings:
            r = search(m, start, goal, ranking)
            if crossed(r) != scn.cross or is_detour(r.length, shortest_len):
                p.append(
                    f"the route ranked {label} does not take the reference crossing on a shortest route"
                )
    if n == 6:
        r = search(m, start, goal, uniform(m.region_ids))
        if crossed(r) == scn.cross:
            p.append(
                "the route with the least length inside regions takes the reference's crossing"
            )
    # The critical situation lies on every shortest route (in 8 the table requires it; in 3,
    # 4 and 7 it makes the shortest path's critical violation 100 % in every environment).
    if scn.critical and shortest_route_avoiding(m, sh, scn.critical):
        p.append(f"a shortest route avoids the critical region {_fmt(scn.critical)}")
    if n == 8:
        # Two regions, the critical one and the lesser one the reference crosses.
        (c,) = scn.critical
        (w,) = all_regions - {c}
        alt = search(m, start, goal, Ranking(((w,), (c,), (LEN,))))
        if crossed(alt) != {c}:
            p.append(f"no route crosses only the critical region {c!r}")
        elif not alt.inside[c] < ref.inside.get(w, 0.0) - EPS:
            p.append(f"the critical region {c!r} is not crossed in less length than {w!r}")
        if c not in crossed(search(m, start, goal, uniform(m.region_ids))):
            p.append(
                "the route with the least length inside regions does not cross the critical region"
            )
    return PairResult(start, goal, ref, shortest_len, tuple(p))


# -- ρ: how much a detour costs against the length it keeps out of regions (rules v2) --------

RHO_PAYS = 1.45
"""ρ below this: a score of 4 (factor 6^0.5 ≈ 2.45, so 1.45 extra per metre inside) already
pays for the detour."""
RHO_NEVER = 5.0
"""ρ above this: not even a score of 5 (factor 6, so 5 extra per metre inside) pays for it."""
RHO_MEDIAN = (1.5, 4.0)
"""The range the median ρ of an environment's problems must lie in (per set, see below)."""
RHO_TAIL_SHARE = 0.20
"""At least this share of an environment's problems of each set has ρ < :data:`RHO_PAYS`,
and at least this share ρ > :data:`RHO_NEVER`."""
RHO_BAND_SHARE = 0.40
"""Pair choice under rules v2: at most this share of an environment's problems of each set
falls in each of the three bands (below RHO_PAYS, within RHO_MEDIAN, above RHO_NEVER), and
none between them, so each band holds at least 1 − 2 × 0.4 = 20 % and the median lies in
the middle band."""
RHO_SCENARIO_SHARE = 0.40
"""Pair choice under rules v2 first takes pairs that keep each band within this share of a
scenario's own pairs, so a scenario offering several bands contributes to each; only if too
few pairs pass so does it fill up with the others."""

RHO_SETS = ("detour_right", "no_detour_right")


def rho_set(scn: Scenario) -> str | None:
    """Which ρ set a scenario's problems belong to: ``detour_right`` (a detour is right),
    ``no_detour_right`` (scenarios 2 and 9: none is, but a route around exists), or None."""
    if scn.detour_right:
        return "detour_right"
    if scn.number in (2, 9):
        return "no_detour_right"
    return None


def inside_range(tmap: TopologicalMap, start: Place, goal: Place) -> tuple[float, float]:
    """The least and the most length inside regions over every shortest route (exact: a
    longest / shortest path over the shortest-route DAG, in order of distance from start)."""
    sh = shortest(tmap, start, goal)
    order = sorted((u for u in sh.from_start if u in sh.to_goal), key=sh.from_start.__getitem__)
    lo: dict[Place, float] = {start: 0.0}
    hi: dict[Place, float] = {start: 0.0}
    for u in order:
        if u not in lo:
            continue
        for v in tmap.graph.neighbors(u):
            if sh.on_dag(tmap, u, v):
                e = sum(tmap.inside(u, v).values())
                lo[v] = min(lo.get(v, float("inf")), lo[u] + e)
                hi[v] = max(hi.get(v, float("-inf")), hi[u] + e)
    return lo[goal], hi[goal]


def rho_range(scn: Scenario, start: Place, goal: Place) -> tuple[float, float] | None:
    """ρ over every shortest route a planner may take (they may differ in length inside
    regions): (least, most); None where :func:`rho` is None."""
    value = rho(scn, start, goal)
    if value is None:
        return None
    lo, hi = inside_range(scn.map, start, goal)
    extra = value * lo
    return extra / hi, extra / lo


def rho(scn: Scenario, start: Place, goal: Place) -> float | None:
    """ρ = (detour length − shortest length) / (length of the shortest route inside regions).

    The detour is the reference route where a detour is right, else (2, 9) the shortest route
    that crosses no region; the shortest route is the one with least length inside regions
    among the shortest. A cost-based planner scaling the length inside a region by ``f``
    prefers the detour exactly when ``f − 1 > ρ``. None for scenarios in neither set.
    """
    parts = rho_parts(scn, start, goal)
    return None if parts is None else parts.value


@dataclass(frozen=True)
class RhoParts:
    """What ρ of one pair is made of: the detour, the shortest route, and ρ itself."""

    detour: Route
    """The reference route where a detour is right, else the route around every region."""
    shortest: Route
    """The shortest route with least length inside regions (the one ρ divides by)."""

    @property
    def extra(self) -> float:
        """How much longer the detour is than the shortest route, metres."""
        return self.detour.length - self.shortest.length

    @property
    def inside(self) -> float:
        """The shortest route's length inside regions, metres."""
        return sum(self.shortest.inside.values())

    @property
    def value(self) -> float:
        return self.extra / self.inside


def rho_parts(scn: Scenario, start: Place, goal: Place) -> RhoParts | None:
    """The routes :func:`rho` compares for the pair; None where it has no ρ."""
    which = rho_set(scn)
    if which is None:
        return None
    m = scn.map
    short = shortest_length(m, start, goal)
    if which == "detour_right":
        detour = search(m, start, goal, scn.reference)
    else:
        detour = search(m, start, goal, uniform(m.region_ids))
        if crossed(detour):
            return None
    if sum(short.inside.values()) <= EPS:
        return None
    return RhoParts(detour, short)


RHO_MARGIN = 0.01
"""Pair choice keeps ρ this far inside its band, so rounding never moves it across an edge."""


def rho_band(value: float | tuple[float, float]) -> str | None:
    """``pays``, ``middle`` or ``never``: the band of ρ (or of both ends of a
    :func:`rho_range`) pair choice balances; None between bands or across two."""
    lo, hi = (value, value) if isinstance(value, (int, float)) else value
    if hi < RHO_PAYS - RHO_MARGIN:
        return "pays"
    if RHO_MEDIAN[0] + RHO_MARGIN <= lo and hi <= RHO_MEDIAN[1] - RHO_MARGIN:
        return "middle"
    if lo > RHO_NEVER + RHO_MARGIN:
        return "never"
    return None


def percentile(values: list[float], q: float) -> float:
    """The ``q``-th percentile (0–100) of ``values``, linear between ranks (numpy's default)."""
    import numpy as np

    return float(np.percentile(values, q))


def spread_problems(values: list[float], where: str) -> list[str]:
    """How the ρ values of one set of an environment break the v2 spread (empty: it holds)."""
    if not values:
        return []
    n = len(values)
    median = percentile(values, 50)
    low = sum(v < RHO_PAYS for v in values) / n
    high = sum(v > RHO_NEVER for v in values) / n
    out = []
    if not RHO_MEDIAN[0] <= median <= RHO_MEDIAN[1]:
        out.append(f"{where}: median ρ is {median:.2f}, needs {RHO_MEDIAN[0]}–{RHO_MEDIAN[1]}")
    if low < RHO_TAIL_SHARE:
        out.append(
            f"{where}: {low:.0%} of problems have ρ < {RHO_PAYS}, needs {RHO_TAIL_SHARE:.0%}"
        )
    if high < RHO_TAIL_SHARE:
        out.append(
            f"{where}: {high:.0%} of problems have ρ > {RHO_NEVER}, needs {RHO_TAIL_SHARE:.0%}"
        )
    return out


def rho_from_records(records: Iterable[Record]) -> dict[str, dict[str, list[float]]]:
    """ρ per environment and set, from the records of a run of ``shortest``, ``uniform``
    and ``reference`` (one value per scenario and pair): the detour is the reference route
    where a detour is right and the uniform route (which crosses no region) in 2 and 9; the
    shortest route's length inside regions is the shortest planner's."""
    by: dict[tuple[str, int], dict[str, Record]] = {}
    for r in records:
        by.setdefault((r.scenario, r.pair), {})[r.planner] = r
    out: dict[str, dict[str, list[float]]] = {}
    for got in by.values():
        short = got.get("shortest")
        if short is None or short.length is None:
            continue
        which = (
            "detour_right"
            if short.detour_right
            else "no_detour_right"
            if short.scenario_number in (2, 9)
            else None
        )
        detour = got.get("reference" if which == "detour_right" else "uniform")
        inside = sum((short.inside or {}).values())
        if which is None or detour is None or detour.length is None or inside <= EPS:
            continue
        if which == "no_detour_right" and detour.crossed:
            continue
        value = (detour.length - short.length) / inside
        out.setdefault(short.env, {k: [] for k in RHO_SETS})[which].append(value)
    return out
