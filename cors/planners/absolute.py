"""Absolute scoring: each region scored 1–5 on its own, its length scaled by the score.

The baseline of Section VI-A of the CoRS paper (after Sugino et al., 2026): one call per
region gives a score ``s`` in 1–5; the length inside region ``r`` is scaled by ``6**z_r``
with ``z_r = (s_r - 3) / 2``, so an edge costs ``(d - Σ_r e_r) + Σ_r e_r · 6**z_r``. The
route minimises this scalar cost (Dijkstra). A scalar cost has no lower component that
round-off could hide, so float sums are exact enough: round-off can only choose between
routes of equal cost. No comparison enters a score, so the same region costs the same in
any situation.
"""

from __future__ import annotations

import asyncio
import math
import time
from collections.abc import Mapping
from typing import Any, ClassVar, Protocol

import networkx as nx

from cors.cost import QUANTUM
from cors.errors import NoRoute
from cors.maps import Place, TopologicalMap
from cors.planners.base import PlanResult, Problem, route_or_no_route, total_usage
from cors.planners.direct import judgment
from cors.search import Route, route_on

NEUTRAL_SCORE = 3
"""The score taken for an unusable answer: factor ``6**0 = 1``, the region's plain length."""


class ScoreJudge(Protocol):
    """What Absolute scoring asks: ``await judge.score(instruction, text)`` with ``.value`` 1–5."""

    async def score(self, instruction: str, text: str) -> Any: ...


def score_factor(score: int) -> float:
    """The factor ``6**z`` with ``z = (score - 3) / 2`` that scales the length inside a region."""
    return 6.0 ** ((score - 3) / 2)


def scaled_search(tmap: TopologicalMap, start: Place, goal: Place, factor: Mapping[str, float]) -> Route:
    """The route of least ``Σ (d - Σ_r e_r) + Σ_r e_r · factor_r`` from ``start`` to ``goal``.

    Edge costs are never negative (where overlapping regions would make an edge's cost
    negative it counts as zero), so Dijkstra applies. ``Route.cost`` is the total in
    :data:`cors.cost.QUANTUM` units. Raises :class:`~cors.errors.NoRoute` when the goal
    cannot be reached.
    """
    tmap.require_place(start, "start")
    tmap.require_place(goal, "goal")

    def weight(u: Place, v: Place, data: Mapping[str, Any]) -> float:
        extra = math.fsum(e * (factor.get(r, 1.0) - 1.0) for r, e in data["inside"].items())
        return max(0.0, data["length"] + extra)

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


class AbsoluteScoring:
    """Score every region 1–5 with the judge (concurrently), search on the scaled lengths."""

    uses_model: ClassVar[bool] = True
    reads_instruction: ClassVar[bool] = True
    needs_reference: ClassVar[bool] = False

    label = "Absolute scoring"

    def __init__(self, judge: ScoreJudge, *, name: str = "absolute"):
        self.judge = judge
        self.name = name

    async def plan(self, problem: Problem) -> PlanResult:
        problem.check()
        texts = problem.region_texts()
        t0 = time.perf_counter()
        regions = list(texts)
        answers = await asyncio.gather(*(self.judge.score(problem.instruction, texts[r]) for r in regions))
        scores: dict[str, int] = {}
        judgments = []
        fallbacks = 0
        for region, got in zip(regions, answers):
            score = _valid_score(getattr(got, "value", None))
            fell_back = score is None or bool(getattr(got, "fallback", False))
            scores[region] = NEUTRAL_SCORE if score is None else score
            fallbacks += fell_back
            judgments.append(judgment("score", (region,), str(scores[region]), got, fallback=fell_back))
        factors = {r: score_factor(s) for r, s in scores.items()}
        route, status = route_or_no_route(
            lambda: scaled_search(problem.map, problem.start, problem.goal, factors)
        )
        return PlanResult(
            self.name,
            status,  # type: ignore[arg-type]
            route,
            judgments=tuple(judgments),
            rounds=1 if regions else 0,
            calls=sum(j.calls for j in judgments),
            fallbacks=fallbacks,
            seconds=time.perf_counter() - t0,
            usage=total_usage(j.usage for j in judgments),
            notes={"scores": scores},
        )
