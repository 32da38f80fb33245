"""Planners by name with their model settings: what ``cors plan`` and ``cors bench run`` use.

Planners without a model (``shortest``, ``uniform``, ``oracle``, ``reference``) need
nothing; the model-based ones (``cors``, ``absolute``, ``direct``, ``candidates``) share
one :class:`~cors.models.ModelClient` — one cache, one concurrency limit — and one
:class:`~cors.judges.llm.LLMJudge`. ``--max-cost`` is one :class:`~cors.models.SpendCap`
(:attr:`Lineup.spend`) that the run's VLM describer draws on too, so the run as a whole
stays under it. API keys are read by the SDKs from the
environment and never enter the settings that are stored.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from cors.errors import CorsError
from cors.planners import PLANNERS, Planner, make_planner

MODEL_PLANNER_NAMES = ("cors", "absolute", "direct", "candidates")


class LineupError(CorsError):
    """The planners or model settings of a run do not fit together."""


def default_cache_path() -> Path:
    """Where model answers are cached unless a run says otherwise: shared by every run, so
    that a second run of the same calls costs nothing (``$CORS_CACHE``, else the user cache)."""
    if os.environ.get("CORS_CACHE"):
        return Path(os.environ["CORS_CACHE"])
    base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")
    return base / "cors" / "models.sqlite"


@dataclass(frozen=True)
class ModelOptions:
    """The model settings of a run (everything but secrets)."""

    model: str | None = None
    base_url: str | None = None
    max_tokens_field: str | None = None
    cache: str | None = None
    max_connections: int = 8
    max_requests_per_minute: float | None = None
    max_cost: float | None = None
    timeout: float = 120.0
    max_tokens: int = 1024
    temperature: float | None = None
    thinking: int | None = None
    both_orders: bool = False
    dry_run: bool = False
    defer: bool = False
    seed: int = 0
    retry_delay: float = 1.0

    def provenance(self) -> dict[str, Any]:
        from cors.judges.prompts import PROMPT_VERSION

        out = {k: v for k, v in asdict(self).items() if k not in ("dry_run", "defer", "cache")}
        out["prompt_version"] = PROMPT_VERSION
        return out


@dataclass
class Lineup:
    planners: dict[str, Planner]
    client: Any | None  # cors.models.ModelClient when a planner uses a model
    judge: Any | None  # cors.judges.llm.LLMJudge
    settings: dict[str, Any]
    spend: Any | None = None  # cors.models.SpendCap of --max-cost, for every client of the run


def build_lineup(names: Sequence[str], options: ModelOptions | None = None) -> Lineup:
    """The planners named, with a shared model client for those that need one.

    The lineup's :attr:`~Lineup.spend` is the run's spend cap; give it to every other model
    client of the run (the describer's) so that they share it."""
    options = options or ModelOptions()
    unknown = [n for n in names if n not in PLANNERS and n not in MODEL_PLANNER_NAMES]
    if unknown:
        raise LineupError(
            f"unknown planner {', '.join(map(repr, unknown))}; choose from "
            f"{', '.join([*PLANNERS, *MODEL_PLANNER_NAMES])}"
        )
    if len(set(names)) != len(names):
        raise LineupError("a planner is named twice in --planners")
    wanted_models = [n for n in names if n in MODEL_PLANNER_NAMES]
    planners: dict[str, Planner] = {}
    client = judge = None
    settings: dict[str, Any] = {}
    spend = None
    if options.max_cost is not None:
        from cors.models import SpendCap

        spend = SpendCap(options.max_cost)  # a bad amount is a ModelConfigError naming it
    if wanted_models:
        if not options.model:
            raise LineupError(
                f"the {', '.join(wanted_models)} planner"
                + (" needs" if len(wanted_models) == 1 else "s need")
                + " a model: add --model, e.g. "
                "--model anthropic:claude-haiku-4-5 or --model openai:gpt-4o-mini --base-url URL"
            )
        from cors.judges.llm import LLMJudge, make_model_planner
        from cors.models import RetryPolicy, make_model
        from cors.models.types import Settings

        provider_options = {"base_url": options.base_url}
        if options.max_tokens_field:
            provider_options["max_tokens_field"] = options.max_tokens_field
        cache = options.cache or str(default_cache_path())
        Path(cache).parent.mkdir(parents=True, exist_ok=True)
        try:
            settings_obj = Settings(
                max_tokens=options.max_tokens, temperature=options.temperature, thinking_budget=options.thinking
            )
        except ValueError as exc:
            raise LineupError(str(exc)) from None
        client = make_model(
            options.model,
            provider_options=provider_options,
            cache=cache,
            max_connections=options.max_connections,
            max_requests_per_minute=options.max_requests_per_minute,
            timeout=options.timeout,
            spend_cap=spend,
            dry_run=options.dry_run,
            defer=options.defer,
            retry=RetryPolicy(base_delay=options.retry_delay),
        )
        judge = LLMJudge(client, settings=settings_obj, both_orders=options.both_orders)
        settings = options.provenance()
    for name in names:
        if name == "cors" and options.dry_run:
            planners[name] = DryRunCoRS(judge, seed=options.seed)
        elif name in MODEL_PLANNER_NAMES:
            extra = {"seed": options.seed} if name == "cors" else {}
            planners[name] = make_model_planner(name, judge, **extra)
        else:
            planners[name] = make_planner(name)
    return Lineup(planners, client, judge, settings, spend)


class _Shadow:
    """Sends (in a dry run: counts) every question to the model judge, answers from the
    reference judge, so that the sort asks what it would ask a judge that agrees with the
    ground truth. Used only to count a dry run's calls; no answer of it is ever kept."""

    is_reference = False

    def __init__(self, model_judge: Any, reference_judge: Any):
        self.model, self.reference = model_judge, reference_judge
        self.name = f"dry run of {model_judge.name}"

    async def worth_detour(self, instruction: str, text: str):
        await self.model.worth_detour(instruction, text)
        return await self.reference.worth_detour(instruction, text)

    async def compare(self, instruction: str, text_a: str, text_b: str):
        await self.model.compare(instruction, text_a, text_b)
        return await self.reference.compare(instruction, text_a, text_b)


class DryRunCoRS:
    """CoRS for ``--dry-run`` only: the sort's later rounds depend on the answers, which a
    dry run does not have; it goes on as if the model agreed with the reference, so the
    count covers every round. The runner keeps no result of a dry run."""

    name = "cors"
    uses_model = True
    reads_instruction = True
    needs_reference = True

    def __init__(self, judge: Any, *, seed: int = 0):
        self.judge, self.seed = judge, seed

    async def plan(self, problem):
        from cors.judges.reference import ReferenceJudge
        from cors.planners import CoRS

        reference = ReferenceJudge(problem.reference, problem.region_texts())
        return await CoRS(_Shadow(self.judge, reference), seed=self.seed).plan(problem)
