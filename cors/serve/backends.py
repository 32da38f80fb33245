"""The model behind a service: one judge and one describer for every mission, over the
clients (cache, spend cap, rate limit, retries) that ``cors bench run`` opens with the same
options.

The judge is the lineup's (:func:`cors.judges.lineup.build_lineup`): one
:class:`~cors.models.ModelClient` and one :class:`~cors.judges.llm.LLMJudge` shared by every
mission. The describer turns an observation's images into a text as the benchmark's VLM
path does (:meth:`LLMJudge.describe <cors.judges.llm.LLMJudge.describe>`, at least 512
output tokens), drawing on the same spend cap; it shares the judge's client when it is the
same model at the same base URL.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

from cors.models.options import ModelOptions


@dataclass
class Backends:
    """The shared judge and describer (``None`` where no model was given)."""

    judge: Any = None  # cors.judges.llm.LLMJudge
    describer: Any = None  # cors.judges.llm.LLMJudge
    clients: list[tuple[str, Any]] = field(default_factory=list)  # (role, ModelClient)
    model: str | None = None

    @classmethod
    def open(
        cls,
        options: ModelOptions | None = None,
        describer: str | None = None,
        describer_base_url: str | None = None,
    ) -> Backends:
        """The judge of ``options.model`` and the VLM ``describer``; errors are
        :class:`~cors.errors.CorsError` naming the bad option."""
        from cors.judges.lineup import build_lineup
        from cors.judges.llm import LLMJudge
        from cors.models.types import Settings

        options = options or ModelOptions()
        out = cls(model=options.model)
        spend = options.spend_cap()
        if options.model:
            lineup = build_lineup(["cors"], options)
            out.judge, spend = lineup.judge, lineup.spend
            out.clients.append(("judge", lineup.client))
        if describer:
            base_url = describer_base_url or options.base_url
            if (
                out.judge is not None
                and describer == options.model
                and base_url == options.base_url
            ):
                client = out.judge.model
            else:
                client = replace(options, model=describer).open_client(spend, base_url=base_url)
                out.clients.append(("describer", client))
            # as on the benchmark's VLM path (cors.benchmark.describe.make_describer)
            out.describer = LLMJudge(
                client, settings=Settings(max_tokens=max(options.max_tokens, 512))
            )
        return out


__all__ = ["Backends"]
