"""Planners that read no text and ask no model: Shortest path, Uniform caution, Oracle ranking,
and a planner on a fixed, user-given ranking."""

from __future__ import annotations

from cors.core.ranking import Ranking, RankingLike, all_above_len, as_ranking, uniform
from cors.core.search import search
from cors.errors import RankingError
from cors.planners.base import BasePlanner, PlanResult, Problem, route_or_no_route


def plan_on(problem: Problem, ranking: Ranking | None) -> PlanResult:
    """The route for ``ranking`` (``None``: length alone), or status ``no_route``."""
    route, status = route_or_no_route(
        lambda: search(problem.map, problem.start, problem.goal, ranking)
    )
    return PlanResult("", status, route, ranking)


class ShortestPath(BasePlanner):
    """The shortest route by length alone; regions play no part."""

    name = "shortest"

    async def _plan(self, problem: Problem) -> PlanResult:
        return plan_on(problem, None)


class UniformCaution(BasePlanner):
    """Every region tied one level above ``len``, no text read: avoid all, least inside first."""

    name = "uniform"

    async def _plan(self, problem: Problem) -> PlanResult:
        return plan_on(problem, uniform(problem.map.region_ids))


class OracleRanking(BasePlanner):
    """The reference order of the regions, every region kept above ``len``.

    It shows the gain from the right order alone, without judging regions against length.
    """

    name = "oracle"
    needs_reference = True

    async def _plan(self, problem: Problem) -> PlanResult:
        if problem.reference is None:
            raise RankingError("the oracle planner needs the problem's reference ranking")
        return plan_on(problem, all_above_len(problem.reference))


class FixedRanking(BasePlanner):
    """The route for a ranking the user gives (``cors plan --ranking 'wet > len'``)."""

    def __init__(self, ranking: RankingLike, name: str = "ranking"):
        self.ranking = as_ranking(ranking)
        self.name = name

    async def _plan(self, problem: Problem) -> PlanResult:
        return plan_on(problem, self.ranking)
