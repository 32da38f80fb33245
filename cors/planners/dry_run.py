"""CoRS for ``--dry-run``: counts what the sort would ask, answering as the reference would.

A dry run sends nothing, so it has no answers; the sort's later rounds depend on them. This
planner asks (that is, counts) every question of the model judge and takes the reference
judge's answer, so the count covers every round a judge that agrees with the ground truth
would need. No answer of it is ever kept: the runner keeps no record of a dry run.
"""

from __future__ import annotations

from typing import Any

from cors.judges.base import Judge, Verdict
from cors.judges.reference import ReferenceJudge
from cors.planners.base import BasePlanner, PlanResult, Problem
from cors.planners.cors import CoRS


class _Shadow:
    """Sends (in a dry run: counts) every question to the model judge, answers from the
    reference judge."""

    is_reference = False

    def __init__(self, model_judge: Judge, reference_judge: Judge):
        self.model, self.reference = model_judge, reference_judge
        self.name = f"dry run of {model_judge.name}"

    async def worth_detour(self, instruction: str, text: str) -> Verdict:
        await self.model.worth_detour(instruction, text)
        return await self.reference.worth_detour(instruction, text)

    async def compare(self, instruction: str, text_a: str, text_b: str) -> Verdict:
        await self.model.compare(instruction, text_a, text_b)
        return await self.reference.compare(instruction, text_a, text_b)


class DryRunCoRS(BasePlanner):
    """CoRS whose questions go to ``judge`` (a dry-run client counts them) and whose
    answers come from the problem's reference ranking."""

    name = "cors"
    uses_model = True
    reads_instruction = True
    needs_reference = True

    def __init__(self, judge: Any, *, seed: int = 0):
        self.judge, self.seed = judge, seed

    async def _plan(self, problem: Problem) -> PlanResult:
        if problem.reference is None:
            raise ValueError("a dry run of CoRS needs the problem's reference ranking")
        reference = ReferenceJudge(problem.reference, problem.region_texts())
        return await CoRS(_Shadow(self.judge, reference), seed=self.seed)._plan(problem)
