"""The LLM judge: CoRS's questions (and the baselines') asked of a chat model, parsed strictly.

:class:`LLMJudge` implements :class:`cors.judges.Judge` over a
:class:`~cors.models.ModelClient`, with the prompts of :mod:`cors.judges.prompts`. An answer that is
not usable — not JSON, outside its schema, cut off at ``max_tokens``, refused, or not sent
because of a dry run — is asked again a few times by the client (never cached; see
:meth:`ModelClient.usable <cors.models.client.ModelClient.usable>`); if it stays unusable it
takes a defined fallback, for this run only, and is marked ``fallback=True``:

* WorthDetour → ``none`` (no basis: the region stays above ``len``, as the paper places it);
* Compare → ``tie``;
* Absolute score → 3 (neutral: the region costs its plain length);
* a written or selected route → no route (the planner falls back to the shortest path).

A model that fails outright (an HTTP error after the retries, a spend cap) raises its
:class:`~cors.errors.ModelError`: a failed call is not a judgment.
"""

from __future__ import annotations

import asyncio
from collections.abc import Mapping, Sequence
from typing import Any

from cors.errors import JudgeError
from cors.judges import prompts
from cors.judges.base import Answer, Verdict
from cors.judges.prompts import PROMPT_VERSION, CandidateListing, MapListing, Prompt
from cors.maps.images import media_type
from cors.models.client import Check, ModelClient
from cors.models.spec import make_model
from cors.models.types import Image, Message, Request, Response, Settings

SCORE_FALLBACK = 3
"""The score an unusable Absolute-scoring answer takes: neutral (the factor 6**0 = 1)."""


def _usage(*responses: Response) -> dict[str, Any]:
    total = {"input_tokens": 0, "output_tokens": 0, "cache_read_tokens": 0, "cache_write_tokens": 0}
    cost: float | None = 0.0
    for r in responses:
        for k in total:
            total[k] += getattr(r.usage, k)
        cost = None if cost is None or r.usage.cost is None else cost + r.usage.cost
    out: dict[str, Any] = {**total, "cost": cost}
    out["cached"] = all(r.cached for r in responses)
    out["attempts"] = sum(r.attempts for r in responses)
    # answers that were not usable: each asked again, never cached; the last counts if it stays so
    out["unusable"] = sum(
        len(r.rejected) + (r.parse_error is not None and r.stop_reason != "dry_run")
        for r in responses
    )
    return out


def _has_description(answer: Any) -> str | None:
    """A description answer is usable only with some text in it."""
    return None if str(answer.get("description", "")).strip() else "the description is empty"


class LLMJudge:
    """A judge over a chat model: WorthDetour, Compare, Absolute scores, routes, descriptions.

    ``model`` is a :class:`ModelClient` (with its cache, retries and cost settings) or a spec
    such as ``"anthropic:claude-haiku-4-5"`` for a client with default settings and no cache.

    ``both_orders`` asks every Compare twice, as (A, B) and (B, A), and takes a tie when the
    two answers disagree (position bias shows up as disagreement); it doubles the calls.
    """

    is_reference = False

    def __init__(
        self,
        model: ModelClient | str,
        *,
        settings: Settings | None = None,
        both_orders: bool = False,
        name: str | None = None,
    ):
        if isinstance(model, str):
            model = make_model(model)  # a spec such as "anthropic:claude-haiku-4-5", default client
        if not isinstance(model, ModelClient):
            raise TypeError(
                "LLMJudge needs a ModelClient or a model spec such as "
                "'anthropic:claude-haiku-4-5', "
                f"got {type(model).__name__}"
            )
        self.model = model
        self.settings = settings or Settings(max_tokens=1024)
        self.both_orders = both_orders
        self.name = name or f"llm:{model.name}"

    def __repr__(self) -> str:
        return f"LLMJudge({self.model.name}, both_orders={self.both_orders})"

    async def _ask(self, prompt: Prompt, *extra: Image, check: Check | None = None) -> Response:
        request = Request(
            (Message("user", (prompt.user, *extra)),),
            system=prompt.system,
            schema=prompt.schema,
            schema_name=prompt.kind,
            settings=self.settings,
            prompt_version=PROMPT_VERSION,
        )
        return await self.model.generate(request, check=check)

    @staticmethod
    def _reason(r: Response) -> str:
        if r.answer is not None:
            return str(r.answer.get("reason", ""))
        return f"unusable answer: {r.parse_error}"

    async def worth_detour(self, instruction: str, text: str) -> Verdict:
        r = await self._ask(prompts.worth_detour(instruction, text))
        if r.answer is None:
            return Verdict("none", self._reason(r), True, r.calls, _usage(r))
        return Verdict(r.answer["answer"], self._reason(r), False, r.calls, _usage(r))

    async def _compare_once(
        self, instruction: str, text_a: str, text_b: str
    ) -> tuple[str | None, Response]:
        r = await self._ask(prompts.compare(instruction, text_a, text_b))
        if r.answer is None:
            return None, r
        return {"A": "a", "B": "b", "tie": "tie"}[r.answer["answer"]], r

    async def compare(self, instruction: str, text_a: str, text_b: str) -> Verdict:
        if not self.both_orders:
            answer, r = await self._compare_once(instruction, text_a, text_b)
            if answer is None:
                return Verdict("tie", self._reason(r), True, r.calls, _usage(r))
            return Verdict(answer, self._reason(r), False, r.calls, _usage(r))
        (first, r1), (second, r2) = await asyncio.gather(
            self._compare_once(instruction, text_a, text_b),
            self._compare_once(instruction, text_b, text_a),
        )
        calls, usage = r1.calls + r2.calls, _usage(r1, r2)
        if first is None or second is None:
            bad = r1 if first is None else r2
            return Verdict("tie", self._reason(bad), True, calls, usage)
        swapped = {"a": "b", "b": "a", "tie": "tie"}[second]
        if first == swapped:
            return Verdict(first, self._reason(r1), False, calls, usage)
        return Verdict(
            "tie",
            f"the two orders disagreed ({first} as shown, {swapped} swapped): "
            f"{self._reason(r1)} | {self._reason(r2)}",
            False,
            calls,
            usage,
        )

    async def score(self, instruction: str, text: str) -> Answer:
        """Absolute scoring: 1 (pass freely) to 5 (avoid as much as possible)."""
        r = await self._ask(prompts.score(instruction, text))
        if r.answer is None:
            return Answer(SCORE_FALLBACK, self._reason(r), True, r.calls, _usage(r), r.parse_error)
        return Answer(int(r.answer["answer"]), self._reason(r), False, r.calls, _usage(r))

    async def write_route(self, instruction: str, listing: MapListing) -> Answer:
        """Direct planning: the route the model writes, as place names (not yet checked)."""
        r = await self._ask(prompts.direct_plan(instruction, listing))
        if r.answer is None:
            return Answer(None, self._reason(r), True, r.calls, _usage(r), r.parse_error)
        return Answer(list(r.answer["route"]), self._reason(r), False, r.calls, _usage(r))

    async def select_route(
        self, instruction: str, texts: Sequence[str], candidates: Sequence[CandidateListing]
    ) -> Answer:
        """Candidate selection: the number (1-based) of the route the model picks."""
        r = await self._ask(prompts.select_candidate(instruction, texts, candidates))
        if r.answer is None:
            return Answer(None, self._reason(r), True, r.calls, _usage(r), r.parse_error)
        return Answer(int(r.answer["answer"]), self._reason(r), False, r.calls, _usage(r))

    async def describe(self, images: Sequence[bytes | Image]) -> Answer:
        """Describe: a neutral text of what a region's images show. :class:`JudgeError` if
        unusable."""
        # bytes are labelled by their signature: a JPEG read from a map's folder is sent as one
        parts = tuple(
            i if isinstance(i, Image) else Image(i, media_type(i) or "image/png") for i in images
        )
        if not parts:
            raise JudgeError("describe needs at least one image of the region")
        r = await self._ask(prompts.describe(len(parts)), *parts, check=_has_description)
        if r.answer is None or not str(r.answer.get("description", "")).strip():
            raise JudgeError(
                f"{self.model.name} gave no usable description: {r.parse_error or 'it is empty'}"
            )
        return Answer(str(r.answer["description"]).strip(), "", False, r.calls, _usage(r))


async def describe_regions(
    judge: LLMJudge, images: Mapping[str, Sequence[bytes | Image]]
) -> dict[str, Answer]:
    """Describe every region's images at once (Algorithm 1, line 2): region id → its text.

    The texts go into :class:`~cors.planners.Problem` as ``texts={r: a.value for r, a in …}``.
    Raises :class:`JudgeError` naming the region whose description is unusable.
    """
    regions = list(images)

    async def one(region: str) -> Answer:
        try:
            return await judge.describe(images[region])
        except JudgeError as exc:
            raise JudgeError(f"region {region!r}: {exc}") from None

    answers = await asyncio.gather(*(one(r) for r in regions))
    return dict(zip(regions, answers, strict=True))
