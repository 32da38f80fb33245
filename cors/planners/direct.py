"""Direct planning: the model writes the route from an adjacency list and the regions' texts.

The baseline of Section VI-A of the CoRS paper (after MapGPT and NavGPT): one call per
problem. The model sees the map with neutral place names (``n0``, ``n1``, …), every edge's
length, each region's text and the edges it covers, the start and the goal; on a map with
one-way edges each place lists only the places the robot may go to from it. A route that
is absent from the map (an unknown place, a step between places that share no edge, a
one-way edge taken the wrong way) or that does not run from the start to the goal is
invalid: the planner then takes the shortest path (:func:`fallback_route`: among equally
short routes the one least inside regions, then the first in the map's order of places),
with status ``fallback_shortest``, and the problem counts as an invalid route.

The helpers the model-driven baselines share (neutral place names, the shortest route,
trace entries) live here too.
"""

from __future__ import annotations

import json
import weakref
from collections.abc import Mapping, Sequence
from itertools import pairwise
from typing import Any, Protocol

from cors.core.ranking import LEN, Ranking
from cors.core.search import Route, first_optimal_route, route_on, search
from cors.core.sort import Judgment
from cors.errors import NoRoute
from cors.judges.base import Answer
from cors.judges.prompts import MapListing
from cors.maps.topological import Place, TopologicalMap
from cors.planners.base import BasePlanner, PlanResult, Problem, Status, total_usage


class RouteWriter(Protocol):
    """What Direct planning asks: ``await judge.write_route(instruction, listing)``, its
    ``value`` a list of place names."""

    async def write_route(self, instruction: str, listing: MapListing) -> Answer: ...


def neutral_names(tmap: TopologicalMap) -> dict[Place, str]:
    """``n0``, ``n1``, … for the map's places in their order: names that say nothing of a place."""
    return {place: f"n{i}" for i, place in enumerate(tmap.places)}


def shortest_route(tmap: TopologicalMap, start: Place, goal: Place) -> Route:
    """The shortest route by length alone (:class:`NoRoute` if none): the route the
    Shortest path planner returns, so that Candidate selection's first candidate (and its
    fallback) is exactly that baseline."""
    return search(tmap, start, goal)


def fallback_route(tmap: TopologicalMap, start: Place, goal: Place) -> Route:
    """Direct planning's shortest-path fallback (:class:`NoRoute` if there is no route).

    The shortest route; among equally short ones, the one least inside regions (the lengths
    inside each region summed, as one level of tied regions below ``len``); among those, the
    first in the map's order of places (:func:`~cors.core.search.first_optimal_route`). So the
    fallback depends neither on how a search breaks ties nor on the order the edges were
    given. Its :attr:`~cors.core.search.Route.cost` is ``(length, length inside regions)`` in
    quanta (``(length,)`` on a map without regions).
    """
    ranking = Ranking(((LEN,), tuple(tmap.region_ids))) if tmap.region_ids else None
    return first_optimal_route(tmap, start, goal, ranking)


def fallback_or_none(problem: Problem) -> Route | None:
    """:func:`fallback_route` for the problem, or ``None`` when the goal cannot be reached."""
    try:
        return fallback_route(problem.map, problem.start, problem.goal)
    except NoRoute:
        return None


_DRAWINGS: weakref.WeakKeyDictionary[
    TopologicalMap, dict[tuple[Place, Place], tuple[tuple[float, float], ...]]
] = weakref.WeakKeyDictionary()


def edge_drawings(
    tmap: TopologicalMap,
) -> dict[tuple[Place, Place], tuple[tuple[float, float], ...]]:
    """Every way an edge can be taken, ``(u, v)``, with its drawing from ``u`` to ``v``.

    The drawing is the edge's ``path`` where it has one (reversed for a two-way edge taken
    against the way it was written), else the straight line between the two places. A
    one-way edge appears only in its own direction. Computed once per map.
    """
    cached = _DRAWINGS.get(tmap)
    if cached is None:
        cached = {}
        for u, v, _ in tmap.edges():
            path = tmap.edge_attrs(u, v)["path"]
            cached[(u, v)] = (
                tuple(map(tuple, path)) if path else (tmap.position(u), tmap.position(v))
            )
        for u, v, _ in tmap.edges():
            if not tmap.is_oneway(u, v):
                cached.setdefault((v, u), tuple(reversed(cached[(u, v)])))
        _DRAWINGS[tmap] = cached
    return cached


def judgment(
    kind: str, regions: tuple[str, ...], answer: Any, got: Answer, *, fallback: bool | None = None
) -> Judgment:
    """A trace entry for one model answer: what was taken (``answer``) and what the judge said.

    ``fallback`` overrides the answer's own flag (the planner found it unusable itself)."""
    shown = answer if isinstance(answer, str) else json.dumps(answer, default=str)
    return Judgment(
        kind,
        regions,
        shown,
        got.reason,
        got.fallback if fallback is None else fallback,
        got.calls,
        1,
        dict(got.usage),
    )


def map_listing(
    tmap: TopologicalMap,
    start: Place,
    goal: Place,
    names: Mapping[Place, str],
    texts: Mapping[str, str],
) -> MapListing:
    """The map as Direct planning shows it, in neutral ``names``, with each region's text.

    Each place lists the places the robot can go to from it along one edge; on a map with
    one-way edges that is said, and a one-way edge is listed only from its start.
    """
    order = {p: i for i, p in enumerate(tmap.places)}
    number = {names[p]: i for p, i in order.items()}
    adjacency = {
        names[u]: [
            (names[v], tmap.length(u, v))
            for v in sorted(set(tmap.successors(u)), key=order.__getitem__)
        ]
        for u in tmap.places
    }
    regions = []
    for rid in tmap.region_ids:
        shown = []
        for u, v in tmap.edges_in(rid):
            if order[u] > order[v] and not tmap.is_oneway(u, v):
                u, v = v, u  # a two-way edge is shown from its earlier place
            shown.append((names[u], names[v], tmap.e(rid, u, v)))
        shown.sort(key=lambda e: (number[e[0]], number[e[1]]))
        regions.append((texts[rid], shown))
    return MapListing(adjacency, regions, names[start], names[goal], directed=tmap.directed)


def check_route(
    answer: Any, tmap: TopologicalMap, start: Place, goal: Place, names: Mapping[Place, str]
) -> tuple[list[Place] | None, str | None]:
    """The places of a written route if it is valid on the map, else ``None`` and why not."""
    if not isinstance(answer, Sequence) or isinstance(answer, (str, bytes)) or not answer:
        return None, "the answer is not a non-empty list of places"
    place_of = {name: place for place, name in names.items()}
    places: list[Place] = []
    for i, name in enumerate(answer):
        if not isinstance(name, str) or name.strip() not in place_of:
            return None, f"step {i} names {name!r}, not a place on the map"
        places.append(place_of[name.strip()])
    if places[0] != start:
        return None, f"the route starts at {names[places[0]]}, not at the start {names[start]}"
    if places[-1] != goal:
        return None, f"the route ends at {names[places[-1]]} and misses the goal {names[goal]}"
    for u, v in pairwise(places):
        if not tmap.has_edge(u, v):
            if tmap.has_edge(v, u):
                return (
                    None,
                    f"the edge between {names[u]} and {names[v]} is one-way, "
                    f"from {names[v]} to {names[u]}",
                )
            return None, f"{names[u]} and {names[v]} share no edge on the map"
    return places, None


class DirectPlanning(BasePlanner):
    """Ask the judge to write the route; check it on the map; fall back to the shortest path."""

    uses_model = True
    reads_instruction = True

    def __init__(self, judge: RouteWriter, *, name: str = "direct"):
        self.judge = judge
        self.name = name

    async def _plan(self, problem: Problem) -> PlanResult:
        texts = problem.region_texts()
        tmap = problem.map
        names = neutral_names(tmap)
        listing = map_listing(tmap, problem.start, problem.goal, names, texts)
        got = await self.judge.write_route(problem.instruction, listing)
        places, problem_text = check_route(got.value, tmap, problem.start, problem.goal, names)
        notes: dict[str, Any] = {}
        route: Route | None
        if places is not None:
            route, status = route_on(tmap, places), Status.OK
        else:
            route = fallback_or_none(problem)
            status = Status.FALLBACK_SHORTEST if route is not None else Status.NO_ROUTE
            notes = {"invalid_route": problem_text}
        record = judgment("direct_plan", tuple(texts), got.value, got, fallback=places is None)
        return PlanResult(
            self.name,
            status,
            route,
            judgments=(record,),
            usage=total_usage([record.usage]),
            rounds=1,
            calls=record.calls,
            fallbacks=int(places is None),
            notes=notes,
        )
