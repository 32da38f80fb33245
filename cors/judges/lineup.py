"""The planners of a run, built by name with their model settings: what ``cors plan``,
``cors bench run`` and ``cors serve`` use.

Planners without a model need nothing; the model planners share one
:class:`~cors.models.ModelClient` (one cache, one concurrency limit) and one
:class:`~cors.judges.llm.LLMJudge`. ``--max-cost`` is one :class:`~cors.models.SpendCap`
(:attr:`Lineup.spend`) that the run's VLM describer draws on too, so that the run as a
whole stays under it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from cors.errors import CorsError
from cors.judges.prompts import PROMPT_VERSION
from cors.planners.base import Planner
from cors.planners.registry import planner_names, planner_spec


class LineupError(CorsError):
    """The planners or model settings of a run do not fit together."""


@dataclass
class Lineup:
    """The planners of a run by name, the model client and judge they share (``None``
    without a model planner), the settings a run stores, and the run's spend cap."""

    planners: dict[str, Planner]
    client: Any | None  # cors.models.ModelClient
    judge: Any | None  # cors.judges.llm.LLMJudge
    settings: dict[str, Any]
    spend: Any | None = None  # cors.models.SpendCap


def build_lineup(names: Sequence[str], options: Any = None) -> Lineup:
    """The planners ``names`` (see :mod:`cors.planners.registry`), with one shared model
    client and judge for those that need one; ``options`` a
    :class:`~cors.models.options.ModelOptions`.

    The lineup's :attr:`~Lineup.spend` is the run's spend cap; give it to every other model
    client of the run (the describer's) so that they share it."""
    from cors.models.options import ModelOptions

    options = options or ModelOptions()
    unknown = [n for n in names if n not in planner_names()]
    if unknown:
        raise LineupError(
            f"unknown planner {', '.join(map(repr, unknown))}; "
            f"choose from {', '.join(planner_names())}"
        )
    if len(set(names)) != len(names):
        raise LineupError("a planner is named twice in --planners")
    specs = [planner_spec(n) for n in names]
    spend = options.spend_cap()
    wanted = [s.name for s in specs if s.needs_model]
    client = judge = None
    settings: dict[str, Any] = {}
    if wanted:
        if not options.model:
            raise LineupError(
                f"the {', '.join(wanted)} planner"
                + (" needs" if len(wanted) == 1 else "s need")
                + " a model: add --model, e.g. "
                "--model anthropic:claude-haiku-4-5 or --model openai:gpt-4o-mini --base-url URL"
            )
        from cors.judges.llm import LLMJudge

        sampling = options.settings()
        client = options.open_client(spend)
        judge = LLMJudge(client, settings=sampling, both_orders=options.both_orders)
        settings = {**options.provenance(), "prompt_version": PROMPT_VERSION}
    planners = {
        s.name: s.make(judge if s.needs_model else None, seed=options.seed, dry_run=options.dry_run)
        for s in specs
    }
    return Lineup(planners, client, judge, settings, spend)


__all__ = ["Lineup", "LineupError", "build_lineup"]
