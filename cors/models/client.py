"""The wrapper around every provider: cache, concurrency limit, retries, timeout, cost, dry run.

:class:`ModelClient` is what judges and planners call. It applies, in this order: the
response cache (a hit sends nothing), the dry run (counts the call and its estimated cost,
sends nothing), single flight (identical requests in flight at once are sent once), the
spend cap (refuses a call whose worst case could pass it; a :class:`~cors.models.spend.SpendCap`
shared by several clients is one budget for all of them), the concurrency limit, the rate
limit (``max_requests_per_minute``), then up to ``retry.max_attempts`` attempts, each under
``timeout`` seconds, with exponential backoff and full jitter between them — or exactly the
``retry-after`` the provider asked for — while the client's retry budget lasts. SDK-level
retries are off in every backend (``max_retries=0``) so that attempts are never multiplied.

Only usable answers are cached. Whether an answer is usable is decided in one place,
:meth:`ModelClient.usable`: complete (not cut off at ``max_tokens``, not refused, not
empty), and — for a request with a schema — one JSON value that fits it, and accepted by the
caller's ``check``. An unusable answer is asked again up to ``retry.unusable_retries`` times
(each one counted in :attr:`Response.rejected` and ``stats.unusable``) and never stored; a
cache entry that is not usable (written by an older version, or by a batch import that
could not see the schema) is ignored.

An image edit (:meth:`ModelClient.edit_image`, for a provider that is also an
:class:`~cors.models.base.ImageEditor`) goes through the same spend cap, concurrency limit,
rate limit, attempts and cost accounting; it is not cached (the caller keeps the images it
wants, e.g. :class:`cors.sim.repaint.RepaintCache`), not shared in flight and never deferred.
"""

from __future__ import annotations

import asyncio
import dataclasses
import json
import random
import time
import weakref
from collections.abc import Awaitable, Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TypeVar

import jsonschema

from cors.models.base import ImageEditor, Provider
from cors.models.cache import ResponseCache, request_key
from cors.models.errors import (
    Deferred,
    ModelConfigError,
    ModelTimeout,
    ProviderError,
)
from cors.models.pricing import (
    ImagePrice,
    Price,
    image_price_for,
    price_for,
    with_cost,
    with_image_cost,
)
from cors.models.spend import SpendCap
from cors.models.types import Completion, ImageEdit, ImageEditRequest, Request, Response, Usage

T = TypeVar("T")

Check = Callable[[Any], "str | None"]
"""A caller's test of a parsed answer: ``None`` to accept it, or why it is not usable."""

# A rough upper bound on tokens per image, for the spend cap and dry-run estimates only.
IMAGE_TOKENS_ESTIMATE = 1600
# Characters per token, low on purpose: an estimate of input tokens that errs on the high side.
CHARS_PER_TOKEN_ESTIMATE = 3.0


@dataclass(frozen=True)
class RetryPolicy:
    """How often and how long to wait: attempt ``i`` (from 0) waits up to ``base * 2**i``.

    The retry budget bounds the retries of one client (one run): at most ``budget_floor +
    budget_ratio × requests sent`` in all, so a provider that is down fails the run's
    problems quickly instead of every request waiting through all its attempts.
    ``unusable_retries`` is how many more times a request is asked when its answer is not
    usable (not JSON, outside its schema, cut off, refused).
    """

    max_attempts: int = 5
    base_delay: float = 1.0
    max_delay: float = 60.0
    max_retry_after: float = 600.0
    """A provider that asks to wait longer than this (a daily limit) is not waited for."""
    budget_ratio: float = 1.0
    budget_floor: int = 100
    unusable_retries: int = 2

    def __post_init__(self) -> None:
        if self.max_attempts < 1:
            raise ValueError(f"max_attempts must be at least 1, got {self.max_attempts}")
        if self.base_delay < 0 or self.max_delay < 0:
            raise ValueError(
                f"backoff delays must not be negative, got {self.base_delay}, {self.max_delay}"
            )
        if self.budget_ratio < 0 or self.budget_floor < 0:
            raise ValueError(
                "the retry budget must not be negative, "
                f"got {self.budget_floor} + {self.budget_ratio}×"
            )
        if self.unusable_retries < 0:
            raise ValueError(f"unusable_retries must not be negative, got {self.unusable_retries}")

    def budget(self, requests: int) -> float:
        """How many retries a client that has sent ``requests`` requests may have made in all."""
        return self.budget_floor + self.budget_ratio * requests

    def delay(self, attempt: int, retry_after: float | None, rng: random.Random) -> float:
        """Seconds before the next attempt: ``retry_after`` when the provider gave one,
        otherwise full jitter on the exponential backoff (AWS's "full jitter")."""
        if retry_after is not None:
            return retry_after
        return rng.uniform(0.0, min(self.max_delay, self.base_delay * 2**attempt))


@dataclass
class _LoopState:
    semaphore: asyncio.Semaphore
    inflight: dict[str, asyncio.Future[Completion]]


@dataclass
class Stats:
    """Running totals of one client (mutable accounting, not a value)."""

    calls: int = 0
    attempts: int = 0
    retries: int = 0
    cache_hits: int = 0
    shared: int = 0
    failures: int = 0
    unusable: int = 0
    """Answers that were not usable (asked again, never cached)."""
    stale_ignored: int = 0
    """Cache entries that were not usable and were ignored."""
    budget_exhausted: int = 0
    """Requests that failed because the retry budget was spent."""
    requests: int = 0
    """Requests that went to the provider (first attempts)."""
    dry_run_calls: int = 0
    batched: int = 0
    estimated_cost: float = 0.0
    usage: Usage = field(default_factory=Usage)

    def to_json(self) -> dict[str, Any]:
        return {
            "calls": self.calls,
            "attempts": self.attempts,
            "retries": self.retries,
            "cache_hits": self.cache_hits,
            "shared": self.shared,
            "failures": self.failures,
            "unusable": self.unusable,
            "stale_ignored": self.stale_ignored,
            "budget_exhausted": self.budget_exhausted,
            "requests": self.requests,
            "dry_run_calls": self.dry_run_calls,
            "batched": self.batched,
            "estimated_cost": self.estimated_cost,
            "usage": self.usage.to_json(),
        }


class ModelClient:
    """A provider with caching, retries, a concurrency limit, timeouts, cost and a spend cap.

    ``cache`` is a :class:`ResponseCache` or a path to one (``None``: no cache).
    ``defer`` collects instead of sending: a request with no cached answer is kept in
    :attr:`pending` (for a batch file) and raises :class:`Deferred`; ``dry_run`` keeps it
    too but answers with an empty placeholder, so a run goes on and can be counted.
    ``spend_cap`` (USD, or a :class:`SpendCap` shared with other clients so that together they
    stay under it) needs a known price for the model: ``prices`` (per token, chat) and
    ``image_prices`` (per image, image edits) add to the built-in tables.
    ``max_requests_per_minute`` paces the start of attempts (retries included). ``sleep`` is
    the function that waits between attempts (tests pass a recorder).
    """

    def __init__(
        self,
        provider: Provider,
        *,
        cache: ResponseCache | str | Path | None = None,
        max_connections: int = 8,
        max_requests_per_minute: float | None = None,
        retry: RetryPolicy | None = None,
        timeout: float = 120.0,
        prices: Mapping[str, Price] | None = None,
        image_prices: Mapping[str, ImagePrice] | None = None,
        spend_cap: float | SpendCap | None = None,
        dry_run: bool = False,
        defer: bool = False,
        sleep: Callable[[float], Awaitable[Any]] = asyncio.sleep,
        seed: int | None = None,
    ):
        if not isinstance(provider, Provider):
            raise ModelConfigError(f"{provider!r} is not a model provider (it needs generate())")
        if max_connections < 1:
            raise ModelConfigError(f"max_connections must be at least 1, got {max_connections}")
        if max_requests_per_minute is not None and max_requests_per_minute <= 0:
            raise ModelConfigError(
                f"max_requests_per_minute must be positive, got {max_requests_per_minute}"
            )
        if timeout <= 0:
            raise ModelConfigError(f"timeout must be positive, got {timeout}")
        self.provider = provider
        self.cache = ResponseCache(cache) if isinstance(cache, (str, Path)) else cache
        self.max_connections = max_connections
        self.retry = retry or RetryPolicy()
        self.timeout = timeout
        self.price = price_for(provider.model, prices)
        self.image_price = image_price_for(provider.model, image_prices)
        if spend_cap is not None and self.price is None and self.image_price is None:
            raise ModelConfigError(self._no_price(provider.model, image=True))
        self.spend = (
            spend_cap
            if isinstance(spend_cap, SpendCap) or spend_cap is None
            else SpendCap(spend_cap)
        )
        self.dry_run = dry_run
        self.defer = defer
        if defer and self.cache is None:
            raise ModelConfigError(
                "collecting requests for a batch needs a cache to keep the answers in"
            )
        self.stats = Stats()
        self.pending: dict[str, Request] = {}
        """Requests a dry run would have sent, by cache key (e.g. to export as a batch file)."""
        self.rejected: dict[str, list[str]] = {}
        """Why the answers batched for a key were unusable, by cache key (see :mod:`.batch`)."""
        self._sleep = sleep
        self._rng = random.Random(seed)
        self.max_requests_per_minute = max_requests_per_minute
        self._next_start = 0.0
        self._loops: weakref.WeakKeyDictionary[asyncio.AbstractEventLoop, _LoopState] = (
            weakref.WeakKeyDictionary()
        )

    @property
    def name(self) -> str:
        """``provider:model``, as a spec is written."""
        return f"{self.provider.provider}:{self.provider.model}"

    def key(self, request: Request) -> str:
        """The cache key of ``request`` for this client's provider, model and base URL."""
        return request_key(
            self.provider.provider, self.provider.model, self.provider.base_url, request
        )

    def estimate_cost(self, request: Request) -> float | None:
        """An upper-side estimate of one call's cost: estimated input plus ``max_tokens`` output."""
        if self.price is None:
            return None
        chars = len(request.system) + sum(len(m.text) for m in request.messages)
        if request.schema is not None:
            chars += len(json.dumps(dict(request.schema)))
        images = sum(1 for m in request.messages for p in m.content if not isinstance(p, str))
        tokens_in = int(chars / CHARS_PER_TOKEN_ESTIMATE) + images * IMAGE_TOKENS_ESTIMATE
        return self.price.cost(Usage(tokens_in, request.settings.max_tokens))

    def estimate_image_cost(self, request: ImageEditRequest) -> float | None:
        """An upper-side estimate of one image edit's cost: the image at the request's quality
        and size (the dearest one when the model chooses), and the estimated input tokens."""
        if self.image_price is None:
            return None
        tokens_in = int(len(request.prompt) / CHARS_PER_TOKEN_ESTIMATE) + IMAGE_TOKENS_ESTIMATE
        return self.image_price.cost(request.quality, request.size, tokens_in)

    @property
    def spent(self) -> float:
        """What this client has paid (USD); a shared cap's ``spend.spent`` is every client's."""
        return self.stats.usage.cost or 0.0

    @property
    def spend_cap(self) -> float | None:
        """The cap in USD (shared with other clients when :attr:`spend` is shared), or None."""
        return None if self.spend is None else self.spend.limit

    def record_usage(self, usage: Usage) -> None:
        """Count what an answer cost, in this client's stats and against its spend cap."""
        self.stats.usage = self.stats.usage + usage
        if self.spend is not None:
            self.spend.charge(usage.cost)

    def _loop_state(self) -> _LoopState:
        # asyncio primitives belong to the loop that uses them; keep one set per live loop.
        loop = asyncio.get_running_loop()
        state = self._loops.get(loop)
        if state is None:
            state = self._loops[loop] = _LoopState(asyncio.Semaphore(self.max_connections), {})
        return state

    def has_usable(self, request: Request, key: str | None = None) -> bool:
        """Whether the cache holds a usable answer to ``request``."""
        if self.cache is None:
            return False
        hit = self.cache.get(key or self.key(request))
        return hit is not None and self.usable(request, hit)[1] is None

    def usable(
        self, request: Request, completion: Completion, check: Check | None = None
    ) -> tuple[Any, str | None]:
        """The answer in ``completion`` and ``None`` when it is usable; else ``None`` and why not.

        The one place the decision is made: what is cached, what is asked again, and what a
        caller gets as ``Response.answer`` / ``parse_error``. ``check`` is the caller's own
        test of a parsed answer (the text, without a schema): ``None`` to accept, or a reason.
        """
        if request.schema is not None:
            answer, problem = parse_answer(completion, request.schema)
        elif completion.stop_reason != "end" or not completion.text.strip():
            answer, problem = None, _stop_problem(completion)
        else:
            answer, problem = completion.text, None
        if problem is None and check is not None:
            problem = check(answer)
        if problem is not None:
            return None, problem
        return (answer if request.schema is not None else None), None

    async def generate(self, request: Request, *, check: Check | None = None) -> Response:
        """Answer ``request``: from the cache, or by calling the provider (with retries).

        Identical requests in flight at once are sent once: the others wait for that answer
        and count as answered without a call (``cached``, ``calls == 0``). ``check`` adds the
        caller's test to what makes an answer usable (see :meth:`usable`).
        """
        key = self.key(request)
        t0 = time.perf_counter()
        if self.cache is not None:
            hit = self.cache.get(key)
            if hit is not None:
                answer, problem = self.usable(request, hit, check)
                if problem is None:
                    self.stats.cache_hits += 1
                    return self._response(
                        hit, (answer, None), key, t0, cached=True, calls=0, attempts=0
                    )
                self.stats.stale_ignored += 1
        if self.defer and len(self.rejected.get(key, ())) > self.retry.unusable_retries:
            # batched often enough with no usable answer: this run takes the fallback,
            # the next asks again
            *earlier, last = self.rejected[key]
            return Response(
                "", "other", Usage(cost=0.0), 0.0, None, last, True, 0, 0, "", key, tuple(earlier)
            )
        if self.defer:
            self.pending.setdefault(key, request)
            raise Deferred(
                f"{self.name}: no cached answer yet; the request is set aside for a batch"
            )
        if self.dry_run:
            self.pending.setdefault(key, request)
            self.stats.dry_run_calls += 1
            self.stats.estimated_cost += self.estimate_cost(request) or 0.0
            return Response(
                "", "dry_run", Usage(cost=0.0), 0.0, None, "dry run: nothing was sent", key=key
            )
        state = self._loop_state()
        pending = state.inflight.get(key)
        if pending is not None:
            try:
                completion = await asyncio.shield(pending)
            except asyncio.CancelledError:
                if not pending.cancelled():
                    raise  # this waiter itself was cancelled
                return await self.generate(
                    request, check=check
                )  # the sender was cancelled: send it ourselves
            self.stats.shared += 1
            return self._response(
                completion,
                self.usable(request, completion, check),
                key,
                t0,
                cached=True,
                calls=0,
                attempts=0,
            )
        future: asyncio.Future[Completion] = asyncio.get_running_loop().create_future()
        state.inflight[key] = future
        try:
            completion, verdict, attempts, rejected = await self._send(request, key, state, check)
        except asyncio.CancelledError:
            future.cancel()
            raise
        except BaseException as exc:
            future.set_exception(exc)
            future.exception()  # marks it retrieved: no "never retrieved" warning without waiters
            raise
        else:
            future.set_result(completion)
        finally:
            del state.inflight[key]
        return self._response(
            completion,
            verdict,
            key,
            t0,
            cached=False,
            calls=1 + len(rejected),
            attempts=attempts,
            rejected=tuple(rejected),
        )

    async def _send(
        self, request: Request, key: str, state: _LoopState, check: Check | None
    ) -> tuple[Completion, tuple[Any, str | None], int, list[str]]:
        """Ask until the answer is usable (at most ``1 + unusable_retries`` times); cache only
        a usable one. The completion returned carries the usage of every answer paid for."""
        rejected: list[str] = []
        attempts = 0
        usage = Usage(cost=0.0)
        while True:
            completion, n = await self._call(request, state)
            attempts += n
            usage = usage + completion.usage
            verdict = self.usable(request, completion, check)
            if verdict[1] is None:
                if self.cache is not None:
                    self.cache.put(key, self.provider.provider, self.provider.model, completion)
                break
            self.stats.unusable += 1
            rejected.append(verdict[1])
            if len(rejected) > self.retry.unusable_retries:
                rejected.pop()  # the last one is the answer returned, not a rejected one
                break
        return (
            Completion(completion.text, completion.stop_reason, usage, completion.model),
            verdict,
            attempts,
            rejected,
        )

    async def _call(self, request: Request, state: _LoopState) -> tuple[Completion, int]:
        """One chat call: sent under the spend cap and the limits, then its cost counted."""
        if self.spend is not None and self.price is None:  # the cap was allowed for images only
            raise ModelConfigError(self._no_price(self.provider.model))
        reserve = self.estimate_cost(request) or 0.0
        completion, attempts = await self._guarded(
            lambda: self.provider.generate(request), reserve, state, "answer"
        )
        completion = Completion(
            completion.text,
            completion.stop_reason,
            with_cost(completion.usage, self.price),
            completion.model,
        )
        self.stats.calls += 1
        self.record_usage(completion.usage)
        return completion, attempts

    async def edit_image(self, request: ImageEditRequest) -> ImageEdit:
        """Edit one image with the provider's image model: the image and what it cost.

        The edit goes through the same spend cap (checked before sending, with the request's
        worst-case cost), concurrency limit, rate limit, attempts and retry budget as
        :meth:`generate`, and its cost is counted in :attr:`stats` and the cap. It is not
        cached: the caller keeps the images it wants. Raises :class:`ModelConfigError` for a
        provider that cannot edit images, and for a dry-run or batch-collecting client.
        """
        editor = self.provider
        if not isinstance(editor, ImageEditor):
            raise ModelConfigError(
                f"{self.name} cannot edit images: the {self.provider.provider!r} provider has no "
                "edit_image method; image edits need an OpenAI image model, e.g. openai:gpt-image-1"
            )
        if self.dry_run or self.defer:
            raise ModelConfigError(
                f"{self.name}: an image edit is sent at once; a dry run or a batch collects chat "
                "requests only"
            )
        if self.spend is not None and self.image_price is None:
            raise ModelConfigError(self._no_price(self.provider.model, chat=False, image=True))
        reserve = self.estimate_image_cost(request) or 0.0
        edit, _ = await self._guarded(
            lambda: editor.edit_image(request), reserve, self._loop_state(), "image"
        )
        usage = with_image_cost(edit.usage, self.image_price, edit.quality, edit.size)
        edit = dataclasses.replace(edit, usage=usage)
        self.stats.calls += 1
        self.record_usage(usage)
        return edit

    @staticmethod
    def _no_price(model: str, *, chat: bool = True, image: bool = False) -> str:
        """Why a spend cap cannot be kept for ``model``, and what to pass for which calls."""
        given = []
        if chat:
            given.append(f"prices={{{model!r}: Price(input, output)}} (USD per million tokens)")
        if image:
            given.append(
                f"image_prices={{{model!r}: ImagePrice({{(quality, size): USD per image}}, "
                "input=USD per million input tokens)} for image edits"
            )
        return f"a spend cap needs the price of {model!r}; pass " + " or ".join(given)

    async def _guarded(
        self, send: Callable[[], Awaitable[T]], reserve: float, state: _LoopState, noun: str
    ) -> tuple[T, int]:
        """``send()`` with ``reserve`` USD held against the spend cap, inside the concurrency
        limit, through the attempts of :meth:`_attempts`; what it returned and the attempts made.

        Every call the client sends goes through here, so each kind of call is capped,
        limited, paced and retried in the same way.
        """
        if self.spend is not None:
            self.spend.reserve(reserve, self.name)
        try:
            async with state.semaphore:
                return await self._attempts(send, noun)
        finally:
            if self.spend is not None:
                self.spend.release(reserve)

    async def _pace(self) -> None:
        """Wait so that attempts start at most ``max_requests_per_minute`` a minute."""
        if self.max_requests_per_minute is None:
            return
        now = time.monotonic()
        start = max(now, self._next_start)
        self._next_start = start + 60.0 / self.max_requests_per_minute
        if start > now:
            await self._sleep(start - now)

    async def _attempts(self, send: Callable[[], Awaitable[T]], noun: str) -> tuple[T, int]:
        """Call ``send()`` until it succeeds, at most ``retry.max_attempts`` times, each under
        ``timeout`` seconds; what it returned and how many attempts it took.

        The one retry loop of the client: the pace, the backoff (or exactly the provider's
        ``retry-after``), ``max_retry_after`` and the retry budget all live here. ``noun``
        names what a timed-out attempt did not get ("no answer within …", "no image within …").
        """
        self.stats.requests += 1
        for attempt in range(self.retry.max_attempts):
            await self._pace()
            self.stats.attempts += 1
            try:
                return await asyncio.wait_for(send(), self.timeout), attempt + 1
            except (TimeoutError, ModelTimeout) as exc:
                error: ProviderError = (
                    exc
                    if isinstance(exc, ModelTimeout)
                    else ModelTimeout(f"{self.name}: no {noun} within {self.timeout:g} s")
                )
            except ProviderError as exc:
                error = exc
            if (
                error.retryable
                and error.retry_after is not None
                and error.retry_after > self.retry.max_retry_after
            ):
                self.stats.failures += 1
                error.args = (
                    (
                        f"{error} (the provider asks to wait {error.retry_after:g} s, more than "
                        f"max_retry_after={self.retry.max_retry_after:g} s; not retried)"
                    ),
                )
                raise error
            if not error.retryable or attempt + 1 == self.retry.max_attempts:
                self.stats.failures += 1
                if error.retryable:
                    error.args = (f"{error} (gave up after {attempt + 1} attempts)",)
                raise error
            if self.stats.retries + 1 > self.retry.budget(self.stats.requests):
                self.stats.failures += 1
                self.stats.budget_exhausted += 1
                error.args = (
                    (
                        f"{error} (not retried: the run's retry budget of "
                        f"{self.retry.budget_floor} + {self.retry.budget_ratio:g} per request "
                        f"is spent, {self.stats.retries} retries so far)"
                    ),
                )
                raise error
            self.stats.retries += 1
            await self._sleep(self.retry.delay(attempt, error.retry_after, self._rng))
        raise AssertionError("unreachable: the loop returns or raises")

    def _response(
        self,
        c: Completion,
        verdict: tuple[Any, str | None],
        key: str,
        t0: float,
        *,
        cached: bool,
        calls: int,
        attempts: int,
        rejected: tuple[str, ...] = (),
    ) -> Response:
        answer, problem = verdict
        usage = c.usage if not cached else Usage(cost=0.0)
        return Response(
            c.text,
            c.stop_reason,
            usage,
            time.perf_counter() - t0,
            answer,
            problem,
            cached,
            calls,
            attempts,
            c.model,
            key,
            rejected,
        )

    def __repr__(self) -> str:
        return f"ModelClient({self.name}, cache={self.cache!r}, dry_run={self.dry_run})"


def _stop_problem(c: Completion) -> str:
    if c.stop_reason == "max_tokens":
        return "the answer was cut off at max_tokens"
    if c.stop_reason == "refusal":
        return "the model refused to answer"
    if not c.text.strip():
        return "the answer is empty"
    return f"the model stopped for another reason ({c.stop_reason})"


def parse_answer(c: Completion, schema: Mapping[str, Any]) -> tuple[Any, str | None]:
    """The JSON answer in ``c`` if it is complete, is JSON and fits ``schema``; else why not.

    Strict on purpose: the whole text must be one JSON value (a Markdown code fence around
    it is allowed); text around it, a truncated or refused answer are all unusable.
    """
    if c.stop_reason != "end" or not c.text.strip():
        return None, _stop_problem(c)
    text = c.text.strip()
    if text.startswith("```"):
        first_newline = text.find("\n")
        if first_newline < 0 or not text.endswith("```"):
            return None, "the answer is an unclosed code block"
        text = text[first_newline + 1 : -3].strip()
    try:
        value = json.loads(text)
    except json.JSONDecodeError as exc:
        return None, f"the answer is not JSON ({exc.msg} at character {exc.pos})"
    except ValueError as exc:  # JSON that Python cannot hold, such as an over-long integer
        return None, f"the answer is not usable JSON ({exc})"
    error = jsonschema.exceptions.best_match(
        jsonschema.Draft202012Validator(dict(schema)).iter_errors(value)
    )
    if error is not None:
        where = "/".join(str(p) for p in error.absolute_path) or "the answer"
        return None, f"{where} does not fit the answer schema: {error.message}"
    return value, None
