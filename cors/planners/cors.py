"""CoRS, commonsense ranked search (Algorithm 1 of the paper): judge, sort, search."""

from __future__ import annotations

from cors.core.search import search
from cors.core.sort import commonsense_sort
from cors.errors import RankingError
from cors.judges.base import Judge
from cors.judges.reference import ReferenceJudge
from cors.planners.base import BasePlanner, PlanResult, Problem, route_or_no_route, total_usage


class CoRS(BasePlanner):
    """Ask the judge about every region, sort regions and ``len`` into a ranking, search on it.

    The route always exists on the map and reaches the goal whenever any route does,
    whatever the judge answers: the judge only sets the ranking the search runs on.
    With a :class:`~cors.judges.ReferenceJudge` the result is an upper bound and is
    labelled ``upper_bound``.
    """

    uses_model = True
    reads_instruction = True

    def __init__(self, judge: Judge, *, seed: int = 0, name: str = "cors"):
        self.judge = judge
        self.seed = seed
        self.name = name

    async def _plan(self, problem: Problem) -> PlanResult:
        texts = problem.region_texts()
        sorted_ = await commonsense_sort(problem.instruction, texts, self.judge, seed=self.seed)
        route, status = route_or_no_route(
            lambda: search(problem.map, problem.start, problem.goal, sorted_.ranking)
        )
        return PlanResult(
            self.name,
            status,
            route,
            sorted_.ranking,
            judgments=sorted_.judgments,
            rounds=sorted_.rounds,
            calls=sorted_.calls,
            fallbacks=sorted_.fallbacks,
            upper_bound=self.judge.is_reference,
            usage=total_usage(j.usage for j in sorted_.judgments),
        )


class ReferenceCoRS(BasePlanner):
    """CoRS with the reference judge built from each problem's ground truth: an upper bound.

    Its answers come from the benchmark's reference ranking, not from a model, so its
    scores show what a perfect judge would reach; results carry ``upper_bound``.
    """

    name = "reference"
    reads_instruction = True
    needs_reference = True

    def __init__(self, *, seed: int = 0):
        self.seed = seed

    async def _plan(self, problem: Problem) -> PlanResult:
        if problem.reference is None:
            raise RankingError("the reference planner needs the problem's reference ranking")
        judge = ReferenceJudge(problem.reference, problem.region_texts(), problem.rationale)
        return await CoRS(judge, seed=self.seed, name=self.name)._plan(problem)
