"""The wrapper around every provider: cache, retries, timeout, concurrency, cost, spend cap, dry run.

All replies here come from ScriptedProvider, scripted by the tests (never a model's).
"""

from __future__ import annotations

import asyncio
import sqlite3

import pytest

from cors.errors import ModelError
from cors.models import (
    CacheError,
    Completion,
    Image,
    Message,
    ModelClient,
    ModelConfigError,
    ModelTimeout,
    Price,
    ProviderError,
    QuotaExceeded,
    Request,
    ResponseCache,
    RetryPolicy,
    Settings,
    SpendCap,
    SpendLimitReached,
    Usage,
    parse_answer,
    parse_model_spec,
    request_key,
)
from cors.models.testing import ScriptedProvider

SCHEMA = {
    "type": "object",
    "properties": {"reason": {"type": "string"}, "answer": {"type": "string", "enum": ["x", "y"]}},
    "required": ["reason", "answer"],
    "additionalProperties": False,
}
GOOD = '{"reason": "scripted", "answer": "x"}'


def req(text: str = "q", **kw) -> Request:
    return Request((Message.user(text),), schema=kw.pop("schema", SCHEMA), **kw)


class Sleeps:
    """Records the waits the client asks for, without waiting."""

    def __init__(self) -> None:
        self.waits: list[float] = []

    async def __call__(self, seconds: float) -> None:
        self.waits.append(seconds)


def run(coro):
    return asyncio.run(coro)


# -- cache keys -------------------------------------------------------------------------------


def test_key_changes_with_every_setting_prompt_version_and_image_byte():
    base = req(settings=Settings(max_tokens=100), prompt_version="v1")
    variants = [
        req(settings=Settings(max_tokens=101), prompt_version="v1"),
        req(settings=Settings(max_tokens=100, temperature=0.0), prompt_version="v1"),
        req(settings=Settings(max_tokens=2000, thinking_budget=1024), prompt_version="v1"),
        req(settings=Settings(max_tokens=100), prompt_version="v2"),
        req("other", settings=Settings(max_tokens=100), prompt_version="v1"),
        Request(
            (Message.user("q", Image(b"\x89PNG-a")),),
            schema=SCHEMA,
            settings=Settings(max_tokens=100),
            prompt_version="v1",
        ),
    ]
    with_image_b = Request(
        (Message.user("q", Image(b"\x89PNG-b")),),
        schema=SCHEMA,
        settings=Settings(max_tokens=100),
        prompt_version="v1",
    )
    keys = {request_key("p", "m", None, r) for r in [base, *variants, with_image_b]}
    assert len(keys) == len(variants) + 2
    assert request_key("p", "m", None, base) != request_key("p", "m2", None, base)
    assert request_key("p", "m", None, base) != request_key("p", "m", "http://other", base)
    assert request_key("p", "m", None, base) == request_key(
        "p", "m", None, req(settings=Settings(max_tokens=100), prompt_version="v1")
    )


def test_second_identical_run_is_answered_from_the_cache(tmp_path):
    provider = ScriptedProvider([GOOD])
    client = ModelClient(provider, cache=tmp_path / "c.sqlite")
    first = run(client.generate(req()))
    again = ModelClient(ScriptedProvider([]), cache=tmp_path / "c.sqlite")  # would raise if asked
    second = run(again.generate(req()))
    assert (first.cached, first.calls) == (False, 1)
    assert (second.cached, second.calls, second.answer) == (True, 0, first.answer)
    assert second.usage.cost == 0.0  # nothing paid again


def test_cache_file_uses_wal_and_stores_json(tmp_path):
    path = tmp_path / "c.sqlite"
    run(ModelClient(ScriptedProvider([GOOD]), cache=path).generate(req()))
    db = sqlite3.connect(path)
    assert db.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
    (stored,) = db.execute("SELECT response FROM responses").fetchone()
    assert '"text"' in stored and "scripted" in stored


@pytest.mark.parametrize(
    "reply",
    [
        Completion("", "end"),
        Completion("   ", "end"),
        Completion('{"reason": "cut', "max_tokens"),
        Completion("I can't help with that.", "refusal"),
    ],
    ids=["empty", "blank", "truncated", "refused"],
)
def test_empty_truncated_and_refused_answers_are_not_cached(tmp_path, reply):
    cache = ResponseCache(tmp_path / "c.sqlite")
    provider = ScriptedProvider([reply] * 3)
    response = run(ModelClient(provider, cache=cache).generate(req()))
    assert response.answer is None and response.parse_error
    assert len(provider.requests) == 3 and len(response.rejected) == 2  # asked twice more
    assert len(cache) == 0


@pytest.mark.parametrize(
    "bad",
    [
        "not json",
        '{"reason": "r", "answer": "z"}',
        Completion('{"reason": "cut', "max_tokens"),
        Completion("", "refusal"),
    ],
    ids=["not-json", "off-schema", "truncated", "refused"],
)
def test_an_unusable_answer_is_asked_again_and_only_the_usable_one_is_cached(tmp_path, bad):
    path = tmp_path / "c.sqlite"
    client = ModelClient(ScriptedProvider([bad, GOOD]), cache=path)
    response = run(client.generate(req()))
    assert response.answer == {"reason": "scripted", "answer": "x"}
    assert response.calls == 2 and len(response.rejected) == 1 and client.stats.unusable == 1
    again = ModelClient(ScriptedProvider([]), cache=path)
    assert run(again.generate(req())).cached  # the usable answer is what was stored


@pytest.mark.parametrize(
    "bad",
    ["not json", '{"reason": "r", "answer": "z"}', Completion('{"reason": "cut', "max_tokens")],
    ids=["not-json", "off-schema", "truncated"],
)
def test_an_answer_that_stays_unusable_leaves_the_cache_empty(tmp_path, bad):
    # Every ask gets the same unusable answer, so no usable one can overwrite a stored bad
    # entry: the cache must hold nothing at all, not merely answer the next run correctly.
    cache = ResponseCache(tmp_path / "c.sqlite")
    provider = ScriptedProvider([bad] * 3)
    response = run(ModelClient(provider, cache=cache).generate(req()))
    assert response.answer is None and len(provider.requests) == 3
    assert len(cache) == 0


def test_an_answer_the_callers_check_keeps_rejecting_leaves_the_cache_empty(tmp_path):
    cache = ResponseCache(tmp_path / "c.sqlite")
    provider = ScriptedProvider([GOOD] * 3)
    response = run(
        ModelClient(provider, cache=cache).generate(req(), check=lambda _a: "never good enough")
    )
    assert response.answer is None and response.parse_error == "never good enough"
    assert len(provider.requests) == 3 and len(cache) == 0


def test_an_answer_that_stays_unusable_is_a_fallback_for_this_run_only(tmp_path):
    path = tmp_path / "c.sqlite"
    first = run(ModelClient(ScriptedProvider(["nope"] * 3), cache=path).generate(req()))
    assert first.answer is None and "not JSON" in first.parse_error
    provider = ScriptedProvider([GOOD])
    second = run(ModelClient(provider, cache=path).generate(req()))
    assert (
        len(provider.requests) == 1 and second.answer["answer"] == "x"
    )  # the next run asked again


def test_an_unusable_cache_entry_is_ignored(tmp_path):
    path = tmp_path / "c.sqlite"
    cache = ResponseCache(path)
    client = ModelClient(ScriptedProvider([GOOD]), cache=cache)
    # an entry from before answers were checked: complete, but not in the schema
    cache.put(client.key(req()), "scripted", "scripted", Completion('{"answer": "z"}', "end"))
    response = run(client.generate(req()))
    assert not response.cached and response.answer["answer"] == "x"
    assert client.stats.stale_ignored == 1
    assert run(ModelClient(ScriptedProvider([]), cache=cache).generate(req())).cached  # replaced


def test_the_callers_check_decides_too_and_a_rejected_answer_is_not_cached(tmp_path):
    path = tmp_path / "c.sqlite"
    provider = ScriptedProvider(['{"reason": "", "answer": "y"}', GOOD])

    def check(answer):
        return None if answer["reason"] else "the reason is empty"

    response = run(ModelClient(provider, cache=path).generate(req(), check=check))
    assert response.rejected == ("the reason is empty",) and response.answer["answer"] == "x"
    # the same check on a later run accepts the cached answer
    assert run(ModelClient(ScriptedProvider([]), cache=path).generate(req(), check=check)).cached


def test_unusable_retries_zero_asks_once():
    provider = ScriptedProvider(["nope", GOOD])
    response = run(ModelClient(provider, retry=RetryPolicy(unusable_retries=0)).generate(req()))
    assert response.answer is None and len(provider.requests) == 1


def test_errors_are_not_cached(tmp_path):
    cache = ResponseCache(tmp_path / "c.sqlite")
    client = ModelClient(ScriptedProvider([ProviderError("bad", status=400)]), cache=cache)
    with pytest.raises(ProviderError):
        run(client.generate(req()))
    assert len(cache) == 0


def test_a_corrupt_cache_entry_raises_instead_of_being_ignored(tmp_path):
    path = tmp_path / "c.sqlite"
    client = ModelClient(ScriptedProvider([GOOD]), cache=path)
    run(client.generate(req()))
    db = sqlite3.connect(path)
    db.execute("UPDATE responses SET response = 'not json'")
    db.commit()
    with pytest.raises(CacheError, match="not a valid response"):
        run(ModelClient(ScriptedProvider([GOOD]), cache=path).generate(req()))


def test_an_unopenable_cache_is_a_clear_error(tmp_path):
    (tmp_path / "dir.sqlite").mkdir()
    with pytest.raises(CacheError, match="cannot open the response cache"):
        ModelClient(ScriptedProvider([]), cache=tmp_path / "dir.sqlite")


# -- retries ------------------------------------------------------------------------------------


def test_retryable_errors_are_retried_with_the_providers_retry_after():
    sleeps = Sleeps()
    provider = ScriptedProvider(
        [
            ProviderError("429", status=429, retryable=True, retry_after=7.0),
            ProviderError("529", status=529, retryable=True),
            GOOD,
        ]
    )
    client = ModelClient(
        provider, sleep=sleeps, retry=RetryPolicy(max_attempts=5, base_delay=2.0), seed=1
    )
    response = run(client.generate(req()))
    assert response.answer["answer"] == "x"
    assert response.attempts == 3 and client.stats.retries == 2
    assert sleeps.waits[0] == 7.0  # exactly what the provider asked
    assert 0.0 <= sleeps.waits[1] <= 2.0 * 2  # full jitter on base * 2**1


def test_backoff_grows_exponentially_and_is_capped():
    policy = RetryPolicy(max_attempts=10, base_delay=1.0, max_delay=5.0)
    import random

    rng = random.Random(0)
    for attempt in range(8):
        bound = min(5.0, 2.0**attempt)
        assert all(0.0 <= policy.delay(attempt, None, rng) <= bound for _ in range(50))


def test_non_retryable_errors_are_raised_at_once():
    sleeps = Sleeps()
    for error in (
        ProviderError("400", status=400),
        ProviderError("401", status=401),
        QuotaExceeded("quota"),
    ):
        provider = ScriptedProvider([error, GOOD])
        with pytest.raises(type(error)):
            run(ModelClient(provider, sleep=sleeps).generate(req()))
        assert len(provider.requests) == 1
    assert sleeps.waits == []


def test_the_retry_budget_bounds_retries_and_then_fails_the_request():
    sleeps = Sleeps()
    provider = ScriptedProvider(lambda r: ProviderError("overloaded", status=529, retryable=True))
    policy = RetryPolicy(max_attempts=5, budget_floor=3, budget_ratio=0.0)
    client = ModelClient(provider, sleep=sleeps, retry=policy)
    with pytest.raises(ProviderError, match="retry budget"):
        run(client.generate(req("a")))
    assert (
        len(provider.requests) == 4 and client.stats.retries == 3
    )  # 1 attempt + the 3 retries budgeted
    with pytest.raises(ProviderError, match="retry budget"):
        run(client.generate(req("b")))
    assert len(provider.requests) == 5 and client.stats.budget_exhausted == 2  # no retry left
    assert len(sleeps.waits) == 3


def test_the_retry_budget_grows_with_the_requests_sent():
    policy = RetryPolicy(budget_floor=10, budget_ratio=0.5)
    assert policy.budget(0) == 10 and policy.budget(100) == 60


def test_backoff_is_jittered_and_its_ceiling_grows():
    import random

    policy = RetryPolicy(max_attempts=10, base_delay=1.0, max_delay=100.0)
    rng = random.Random(3)
    draws = {a: [policy.delay(a, None, rng) for _ in range(200)] for a in range(5)}
    for a, ds in draws.items():
        assert len(set(ds)) == len(ds)  # jittered: no two waits alike
        assert max(ds) > 0.8 * 2**a  # reaches toward its ceiling base * 2**a ...
    assert [max(draws[a]) for a in range(5)] == sorted(
        max(draws[a]) for a in range(5)
    )  # ... which grows
    assert policy.delay(0, 12.5, rng) == 12.5  # retry-after is honoured exactly


def test_gives_up_after_max_attempts_saying_so():
    provider = ScriptedProvider(lambda r: ProviderError("overloaded", status=529, retryable=True))
    client = ModelClient(provider, sleep=Sleeps(), retry=RetryPolicy(max_attempts=3))
    with pytest.raises(ProviderError, match="gave up after 3 attempts"):
        run(client.generate(req()))
    assert len(provider.requests) == 3


class SlowProvider:
    """Takes ``delays[i]`` seconds on its i-th call, then answers."""

    provider, model, base_url = "slow", "slow", None

    def __init__(self, delays):
        self.delays = list(delays)
        self.calls = 0

    async def generate(self, request):
        delay = self.delays[self.calls]
        self.calls += 1
        await asyncio.sleep(delay)
        return Completion(GOOD, "end", Usage(1, 1))


def test_a_slow_attempt_times_out_and_is_retried():
    provider = SlowProvider([5.0, 0.0])
    client = ModelClient(provider, timeout=0.05, sleep=Sleeps())
    assert run(client.generate(req())).answer["answer"] == "x"
    assert provider.calls == 2


def test_timeouts_on_every_attempt_raise_model_timeout():
    client = ModelClient(
        SlowProvider([5.0, 5.0]), timeout=0.05, sleep=Sleeps(), retry=RetryPolicy(max_attempts=2)
    )
    with pytest.raises(ModelTimeout, match="gave up after 2 attempts"):
        run(client.generate(req()))


# -- concurrency, cost, spend cap, dry run -----------------------------------------------------------


class CountingProvider:
    """Records how many calls are in flight at once."""

    provider, model, base_url = "counting", "claude-haiku-4-5", None

    def __init__(self):
        self.inflight = 0
        self.peak = 0

    async def generate(self, request):
        self.inflight += 1
        self.peak = max(self.peak, self.inflight)
        await asyncio.sleep(0.01)
        self.inflight -= 1
        return Completion(GOOD, "end", Usage(1_000_000, 100_000))


def test_concurrency_never_exceeds_max_connections():
    provider = CountingProvider()
    client = ModelClient(provider, max_connections=3)

    async def many():
        await asyncio.gather(*(client.generate(req(f"q{i}")) for i in range(12)))

    run(many())
    assert provider.peak == 3


def test_cost_comes_from_the_price_table_and_can_be_overridden():
    client = ModelClient(CountingProvider())
    response = run(client.generate(req()))
    assert response.usage.cost == pytest.approx(1.0 * 1 + 5.0 * 0.1)  # haiku: $1 in, $5 out per M
    cheap = ModelClient(CountingProvider(), prices={"claude-haiku-4-5": Price(0.0, 0.0)})
    assert run(cheap.generate(req())).usage.cost == 0.0
    unknown = ModelClient(ScriptedProvider([GOOD], model="my-local-model"))
    assert run(unknown.generate(req())).usage.cost is None  # unknown, not zero


def test_the_spend_cap_stops_before_a_call_that_could_pass_it():
    provider = CountingProvider()
    client = ModelClient(provider, spend_cap=2.0)
    run(client.generate(req()))  # costs $1.50
    run(
        client.generate(req("small", settings=Settings(max_tokens=1000)))
    )  # at most ~$0.005 more: sent
    with pytest.raises(SpendLimitReached, match="spend cap") as info:
        # up to 200k output tokens could cost $1 more: refused before sending
        run(client.generate(req("big", settings=Settings(max_tokens=200_000))))
    assert isinstance(info.value, ModelError)
    assert client.stats.calls == 2


def test_clients_sharing_a_spend_cap_stop_when_their_sum_could_pass_it():
    cap = SpendCap(2.0)
    judge, describer = (
        ModelClient(CountingProvider(), spend_cap=cap),
        ModelClient(CountingProvider(), spend_cap=cap),
    )
    run(judge.generate(req()))  # $1.50 of the $2.00
    big = Settings(max_tokens=200_000)  # worst case $1: alone within $2.00, but $0.50 are left
    with pytest.raises(SpendLimitReached, match="by every client sharing this cap"):
        run(describer.generate(req("big", settings=big)))
    assert describer.stats.calls == 0
    assert cap.spent == pytest.approx(1.5) and cap.reserved == 0.0
    run(
        describer.generate(req("small", settings=Settings(max_tokens=1000)))
    )  # its worst case fits: sent
    assert cap.spent == pytest.approx(judge.spent + describer.spent)


def test_calls_in_flight_on_one_client_hold_back_the_other():
    cap = SpendCap(1.5)
    a, b = (
        ModelClient(CountingProvider(), spend_cap=cap),
        ModelClient(CountingProvider(), spend_cap=cap),
    )
    big = Settings(max_tokens=200_000)  # worst case $1 each: one fits the $1.50, two do not

    async def both():
        return await asyncio.gather(
            a.generate(req("a", settings=big)),
            b.generate(req("b", settings=big)),
            return_exceptions=True,
        )

    first, second = run(both())
    assert first.calls == 1  # reserved its worst case before the other was checked
    assert isinstance(second, SpendLimitReached)
    assert cap.reserved == 0.0


def test_a_spend_cap_needs_a_price():
    with pytest.raises(ModelConfigError, match="needs the price"):
        ModelClient(ScriptedProvider([], model="unknown-model"), spend_cap=1.0)


def test_dry_run_counts_calls_and_estimated_cost_without_sending(tmp_path):
    provider = CountingProvider()
    client = ModelClient(provider, dry_run=True, cache=tmp_path / "c.sqlite")
    response = run(client.generate(req(settings=Settings(max_tokens=1000))))
    assert provider.peak == 0  # nothing sent
    assert response.stop_reason == "dry_run" and response.calls == 0 and response.answer is None
    assert client.stats.dry_run_calls == 1
    assert client.stats.estimated_cost >= 1000 * 5.0 / 1e6  # at least max_tokens of output
    assert len(client.cache) == 0


def test_dry_run_still_answers_cached_requests_free(tmp_path):
    path = tmp_path / "c.sqlite"
    run(ModelClient(ScriptedProvider([GOOD]), cache=path).generate(req()))
    dry = ModelClient(ScriptedProvider([]), cache=path, dry_run=True)
    assert run(dry.generate(req())).answer["answer"] == "x"
    assert dry.stats.dry_run_calls == 0


# -- parsing ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "text, ok",
    [
        (GOOD, True),
        ("```json\n" + GOOD + "\n```", True),
        ("Sure! " + GOOD, False),
        ('{"reason": "r", "answer": "z"}', False),
        ('{"answer": "x"}', False),
        ('{"reason": "r", "answer": "x", "extra": 1}', False),
        ("[1, 2]", False),
        ("```json\n" + GOOD, False),
    ],
)
def test_parsing_is_strict(text, ok):
    answer, problem = parse_answer(Completion(text, "end"), SCHEMA)
    assert (answer is not None, problem is None) == (ok, ok)


def test_json_python_cannot_hold_is_an_unusable_answer_not_a_crash():
    # json.loads raises a plain ValueError (no msg or pos) for an integer past Python's limit
    answer, problem = parse_answer(Completion('{"reason": ' + "1" * 5000 + "}", "end"), SCHEMA)
    assert answer is None and problem.startswith("the answer is not usable JSON")


# -- specs -------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "spec, message",
    [
        ("claude-haiku-4-5", "must be 'backend:model'"),
        ("gemini:flash", "unknown model backend 'gemini'"),
        ("anthropic:", "names no model"),
        ("openai:  ", "names no model"),
    ],
)
def test_bad_specs_are_clear_errors(spec, message):
    with pytest.raises(ModelConfigError, match=message):
        parse_model_spec(spec)


def test_spec_options_are_checked():
    with pytest.raises(ModelConfigError, match="takes no option max_tokens_field"):
        parse_model_spec("anthropic:claude-haiku-4-5", max_tokens_field="max_tokens")


def test_a_missing_sdk_gives_the_install_hint(monkeypatch):
    import sys

    monkeypatch.setitem(sys.modules, "anthropic", None)  # makes `import anthropic` fail
    with pytest.raises(ModelConfigError, match=r"pip install 'cors-planner\[anthropic\]'"):
        parse_model_spec("anthropic:claude-haiku-4-5")


def test_a_missing_key_is_a_clear_error_when_a_call_is_made():
    client = ModelClient(parse_model_spec("anthropic:claude-haiku-4-5"))
    with pytest.raises(ModelConfigError, match="set ANTHROPIC_API_KEY"):
        run(client.generate(req()))
    client = ModelClient(parse_model_spec("openai:gpt-4o-mini"))
    with pytest.raises(ModelConfigError, match="set OPENAI_API_KEY"):
        run(client.generate(req()))


def test_the_openai_max_tokens_field_defaults_by_server():
    assert parse_model_spec("openai:gpt-4o-mini").max_tokens_field == "max_completion_tokens"
    assert (
        parse_model_spec("openai:llama", base_url="http://127.0.0.1:8000/v1").max_tokens_field
        == "max_tokens"
    )
    with pytest.raises(ModelConfigError, match="max_tokens_field"):
        parse_model_spec("openai:x", max_tokens_field="max_output")


def test_identical_requests_in_flight_together_are_sent_once():
    provider = CountingProvider()
    client = ModelClient(provider)

    async def same():
        return await asyncio.gather(*(client.generate(req("same")) for _ in range(5)))

    responses = run(same())
    assert client.stats.calls == 1 and client.stats.shared == 4
    assert sorted(r.calls for r in responses) == [0, 0, 0, 0, 1]
    assert len({r.text for r in responses}) == 1


def test_a_failure_reaches_every_waiter_of_a_shared_request():
    client = ModelClient(SlowFailing())

    async def same():
        return await asyncio.gather(
            *(client.generate(req("same")) for _ in range(3)), return_exceptions=True
        )

    results = run(same())
    assert all(isinstance(r, ProviderError) for r in results)
    assert client.stats.attempts == 1


class SlowFailing:
    provider, model, base_url = "failing", "failing", None

    async def generate(self, request):
        await asyncio.sleep(0.01)
        raise ProviderError("bad request", status=400)


def test_the_rate_limit_spaces_attempt_starts():
    sleeps = Sleeps()
    client = ModelClient(ScriptedProvider([GOOD] * 3), max_requests_per_minute=60, sleep=sleeps)

    async def three():
        for i in range(3):
            await client.generate(req(f"q{i}"))

    run(three())
    # The recorder does not wait, so the second and third starts are asked to wait ~1 s and ~2 s.
    assert len(sleeps.waits) == 2
    assert sleeps.waits[0] == pytest.approx(1.0, abs=0.5) and sleeps.waits[1] == pytest.approx(
        2.0, abs=0.5
    )


def test_one_client_serves_several_event_loops():
    client = ModelClient(
        ScriptedProvider([GOOD, '{"reason": "r", "answer": "y"}']), max_connections=1
    )
    assert run(client.generate(req("a"))).answer["answer"] == "x"
    assert run(client.generate(req("b"))).answer["answer"] == "y"


def test_a_wait_longer_than_max_retry_after_is_not_waited_for():
    sleeps = Sleeps()
    provider = ScriptedProvider(
        [ProviderError("429", status=429, retryable=True, retry_after=86400.0), GOOD]
    )
    client = ModelClient(provider, sleep=sleeps, retry=RetryPolicy(max_retry_after=600.0))
    with pytest.raises(ProviderError, match="asks to wait 86400 s"):
        run(client.generate(req()))
    assert sleeps.waits == [] and len(provider.requests) == 1


@pytest.mark.parametrize(
    "texts, quota",
    [
        (("insufficient_quota",), True),
        (("You have reached your specified workspace API usage limits.",), True),
        (("Your credit balance is too low to access the Anthropic API.",), True),
        (("Rate limit reached for gpt-4o on tokens per min (TPM)", "rate_limit_exceeded"), False),
        (("Quota exceeded for quota metric 'requests per minute'",), False),
        (("This request would exceed the rate limit for your organization",), False),
    ],
)
def test_spend_limits_are_told_apart_from_rate_limits(texts, quota):
    from cors.models.errors import is_quota_error

    assert is_quota_error(*texts) is quota
