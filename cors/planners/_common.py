"""Helpers the model-driven baselines share: neutral place names, the shortest-path fallback."""

from __future__ import annotations

import json
from typing import Any

from cors.errors import NoRoute
from cors.maps import Place, TopologicalMap
from cors.planners.base import Problem
from cors.ranking import LEN, Ranking
from cors.search import Route, search
from cors.sort import Judgment


def neutral_names(tmap: TopologicalMap) -> dict[Place, str]:
    """``n0``, ``n1``, … for the map's places in their order: names that say nothing of a place."""
    return {place: f"n{i}" for i, place in enumerate(tmap.places)}


def shortest_route(tmap: TopologicalMap, start: Place, goal: Place) -> Route:
    """The shortest route (:class:`NoRoute` if none); among equally short ones, the one least
    inside regions, so that the fallback does not depend on how the search breaks ties.

    The ranking ``len > every region`` puts length first, so the route is a shortest one.
    """
    regions = tuple(tmap.region_ids)
    ranking = Ranking(((LEN,), regions) if regions else ((LEN,),))
    return search(tmap, start, goal, ranking)


def shortest_or_none(problem: Problem) -> Route | None:
    """The shortest route (see :func:`shortest_route`), or ``None`` when the goal cannot be reached."""
    try:
        return shortest_route(problem.map, problem.start, problem.goal)
    except NoRoute:
        return None


def judgment(kind: str, regions: tuple[str, ...], answer: Any, got: Any, *, fallback: bool | None = None) -> Judgment:
    """A trace entry for one model answer (``got`` has reason, fallback, calls, usage).

    ``fallback`` overrides the answer's own flag (the planner found it unusable itself)."""
    shown = answer if isinstance(answer, str) else json.dumps(answer, default=str)
    return Judgment(
        kind,
        regions,
        shown,
        str(getattr(got, "reason", "")),
        bool(getattr(got, "fallback", False)) if fallback is None else fallback,
        int(getattr(got, "calls", 0) or 0),
        1,
        dict(getattr(got, "usage", {}) or {}),
    )
