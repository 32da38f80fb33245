"""Planners that read no text and ask no model: Shortest path, Uniform caution, Oracle ranking,
and a planner on a fixed, user-given ranking."""

from __future__ import annotations

import time
from typing import ClassVar

from cors.core.ranking import Ranking, RankingLike, all_above_len, as_ranking, uniform
from cors.core.search import search
from cors.errors import RankingError
from cors.planners.base import PlanResult, Problem, route_or_no_route


def _plan_on(name: str, problem: Problem, ranking: Ranking | None, **extra) -> PlanResult:
    problem.check()
    t0 = time.perf_counter()
    route, status = route_or_no_route(lambda: search(problem.map, problem.start, problem.goal, ranking))
    return PlanResult(
        name, status, route, ranking, seconds=time.perf_counter() - t0, **extra  # type: ignore[arg-type]
    )


class ShortestPath:
    """The shortest route by length alone; regions play no part."""

    name = "shortest"
    label = "Shortest path"
    uses_model: ClassVar[bool] = False
    reads_instruction: ClassVar[bool] = False
    needs_reference: ClassVar[bool] = False

    async def plan(self, problem: Problem) -> PlanResult:
        return _plan_on(self.name, problem, None)


class UniformCaution:
    """Every region tied one level above ``len``, no text read: avoid all, least inside first."""

    name = "uniform"
    label = "Uniform caution"
    uses_model: ClassVar[bool] = False
    reads_instruction: ClassVar[bool] = False
    needs_reference: ClassVar[bool] = False

    async def plan(self, problem: Problem) -> PlanResult:
        return _plan_on(self.name, problem, uniform(problem.map.region_ids))


class OracleRanking:
    """The reference order of the regions, every region kept above ``len``.

    It shows the gain from the right order alone, without judging regions against length.
    """

    name = "oracle"
    label = "Oracle ranking"
    uses_model: ClassVar[bool] = False
    reads_instruction: ClassVar[bool] = False
    needs_reference: ClassVar[bool] = True

    async def plan(self, problem: Problem) -> PlanResult:
        if problem.reference is None:
            raise RankingError("the oracle planner needs the problem's reference ranking")
        return _plan_on(self.name, problem, all_above_len(problem.reference))


class FixedRanking:
    """The route for a ranking the user gives (``cors plan --ranking 'wet > len'``)."""

    uses_model: ClassVar[bool] = False
    reads_instruction: ClassVar[bool] = False
    needs_reference: ClassVar[bool] = False

    def __init__(self, ranking: RankingLike, name: str = "ranking"):
        self.ranking = as_ranking(ranking)
        self.name = name
        self.label = "given ranking"

    async def plan(self, problem: Problem) -> PlanResult:
        return _plan_on(self.name, problem, self.ranking)
