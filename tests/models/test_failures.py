"""A model that fails, through the whole stack: client retries and budget → LLM judge →
planner → runner, which fails the problem (an error record), not the run.

The replies come from ScriptedProvider, scripted here (never a model's).
"""

from __future__ import annotations

import asyncio
import json

from cors.benchmark.runner import load_results, run_benchmark
from cors.judges.llm import LLMJudge
from cors.models import ModelClient, ProviderError, RetryPolicy
from cors.models.testing import ScriptedProvider
from cors.planners import make_planner
from tests.benchmark.fake import FakeProblemSet


class Sleeps:
    def __init__(self) -> None:
        self.waits: list[float] = []

    async def __call__(self, seconds: float) -> None:
        self.waits.append(seconds)


def scored(request):
    return json.dumps({"reason": "scripted", "answer": 2})


def test_when_the_retry_budget_is_spent_the_problem_fails_and_the_run_goes_on(tmp_path):
    ps = FakeProblemSet()
    sticker = next(
        r.text for p in ps.problems for rid, r in p.scenario.map.regions.items() if rid == "sticker"
    )

    def reply(request):  # the provider is overloaded for every question about the sticker
        if sticker in request.messages[0].text:
            return ProviderError("HTTP 529: overloaded", status=529, retryable=True)
        return scored(request)

    sleeps = Sleeps()
    client = ModelClient(
        ScriptedProvider(reply),
        sleep=sleeps,
        retry=RetryPolicy(max_attempts=5, budget_floor=2, budget_ratio=0.0),
    )
    planner = make_planner("absolute", LLMJudge(client))
    result = asyncio.run(run_benchmark(ps, {"absolute": planner}, tmp_path, retry_pause=0.0))
    records = load_results(tmp_path, errors=True)
    errors = [r for r in records if r.is_error]
    with_sticker = {p.id for p in ps.problems if "sticker" in p.scenario.map.regions}
    assert {r.id for r in errors} == with_sticker and result.failed == len(with_sticker)
    assert all("retry budget" in r.error or "gave up" in r.error for r in errors)
    assert any("retry budget" in r.error for r in errors)
    assert len(sleeps.waits) == 2  # the two retries budgeted, then none
    # the problems without the sticker finished, and only they count
    assert result.summary["planners"]["absolute"]["all"]["n"] == len(ps.problems) - len(
        with_sticker
    )
    assert len(records) == len(ps.problems)
