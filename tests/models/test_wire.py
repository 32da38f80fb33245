"""The real SDKs against a loopback server speaking the Anthropic and OpenAI wire formats.

The server's replies are scripted by these tests (never a model's). Nothing is monkeypatched:
each SDK is pointed at the server through its base URL.
"""

from __future__ import annotations

import asyncio
import base64
import json
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import pytest

from cors.judges.llm import LLMJudge
from cors.models import (
    Image,
    Message,
    ModelClient,
    ProviderError,
    QuotaExceeded,
    Request,
    ResponseCache,
    RetryPolicy,
    Settings,
    export_batch,
    parse_model_spec,
)

from .conftest import PLANTED_KEY
from .fake_server import Reply, anthropic_error, anthropic_message, openai_chat, openai_error

PNG = b"\x89PNG\r\n\x1a\n" + bytes(range(64))
GOOD = '{"reason": "scripted by the test", "answer": "detour"}'


@dataclass
class Backend:
    """How one provider looks on the wire, for the parametrised tests."""

    name: str
    path: str
    spec: str
    base: Callable[[str], str]
    ok: Callable[[str], Any]
    truncated: Callable[[str], Any]
    refused: Callable[[], Any]
    error: Callable[[str, str], Any]  # (kind, message)
    quota: Callable[[], Any]


ANTHROPIC = Backend(
    "anthropic",
    "/v1/messages",
    "anthropic:claude-haiku-4-5",
    lambda url: url,
    lambda text: anthropic_message(text),
    lambda text: anthropic_message(text, stop_reason="max_tokens"),
    lambda: anthropic_message("", stop_reason="refusal"),
    lambda kind, msg: anthropic_error(kind, msg),
    # A workspace spend limit comes back as a 429 that waiting does not fix.
    lambda: anthropic_error(
        "rate_limit_error", "You have reached your specified workspace API spend limit."
    ),
)
OPENAI = Backend(
    "openai",
    "/v1/chat/completions",
    "openai:gpt-4o-mini",
    lambda url: url + "/v1",
    lambda text: openai_chat(text),
    lambda text: openai_chat(text, finish_reason="length"),
    lambda: openai_chat(None, refusal="I can't help with that."),
    lambda kind, msg: openai_error(kind, msg),
    lambda: openai_error(
        "insufficient_quota", "You exceeded your current quota.", "insufficient_quota"
    ),
)


@pytest.fixture(params=[ANTHROPIC, OPENAI], ids=lambda b: b.name)
def backend(request) -> Backend:
    return request.param


class Sleeps:
    def __init__(self) -> None:
        self.waits: list[float] = []

    async def __call__(self, seconds: float) -> None:
        self.waits.append(seconds)


def client_for(backend: Backend, server, **kw) -> ModelClient:
    provider = parse_model_spec(
        backend.spec, api_key=PLANTED_KEY, base_url=backend.base(server.url)
    )
    kw.setdefault("sleep", Sleeps())
    return ModelClient(provider, **kw)


def request_with_image(**settings) -> Request:
    return Request(
        (Message.user("What is on the floor?", Image(PNG)),),
        system="a system text",
        schema={
            "type": "object",
            "properties": {"answer": {"type": "string"}},
            "required": ["answer"],
            "additionalProperties": False,
        },
        settings=Settings(max_tokens=321, **settings),
    )


def run(coro):
    return asyncio.run(coro)


# -- request shape ----------------------------------------------------------------------------------


def test_anthropic_request_shape(server):
    server.queue(Reply(200, anthropic_message('{"answer": "a mop"}')))
    response = run(client_for(ANTHROPIC, server).generate(request_with_image(temperature=0.0)))
    assert response.answer == {"answer": "a mop"}
    (seen,) = server.requests
    assert seen.path == "/v1/messages"
    assert PLANTED_KEY in seen.headers.get("x-api-key", "") + seen.headers.get("authorization", "")
    assert seen.headers["anthropic-version"]
    assert seen.headers.get("x-stainless-retry-count") == "0"  # the SDK does not retry on its own
    body = seen.body
    assert (
        body["model"] == "claude-haiku-4-5"
        and body["max_tokens"] == 321
        and body["temperature"] == 0.0
    )
    assert body["system"] == "a system text"
    text, image = body["messages"][0]["content"]
    assert text == {"type": "text", "text": "What is on the floor?"}
    assert image["type"] == "image" and image["source"]["type"] == "base64"
    assert image["source"]["media_type"] == "image/png"
    assert base64.b64decode(image["source"]["data"]) == PNG
    assert body["output_config"]["format"]["type"] == "json_schema"
    assert body["output_config"]["format"]["schema"]["required"] == ["answer"]
    assert "thinking" not in body


def test_anthropic_thinking_budget(server):
    server.queue(
        Reply(
            200,
            {
                **anthropic_message('{"answer": "x"}'),
                "content": [
                    {"type": "thinking", "thinking": "hidden", "signature": "s"},
                    {"type": "text", "text": '{"answer": "x"}'},
                ],
            },
        )
    )
    response = run(
        client_for(ANTHROPIC, server).generate(
            Request(
                (Message.user("q"),),
                schema=request_with_image().schema,
                settings=Settings(max_tokens=4000, thinking_budget=2048),
            )
        )
    )
    body = server.requests[0].body
    assert body["thinking"] == {"type": "enabled", "budget_tokens": 2048}
    assert "temperature" not in body
    assert response.text == '{"answer": "x"}'  # thinking blocks are not the answer


def test_openai_request_shape(server):
    server.queue(Reply(200, openai_chat('{"answer": "a mop"}')))
    response = run(client_for(OPENAI, server).generate(request_with_image()))
    assert response.answer == {"answer": "a mop"}
    (seen,) = server.requests
    assert seen.path == "/v1/chat/completions"
    assert seen.headers["authorization"] == f"Bearer {PLANTED_KEY}"
    assert seen.headers.get("x-stainless-retry-count") == "0"
    body = seen.body
    assert body["model"] == "gpt-4o-mini"
    assert (
        body["max_tokens"] == 321 and "max_completion_tokens" not in body
    )  # a non-OpenAI base URL
    assert "temperature" not in body
    assert body["messages"][0] == {"role": "system", "content": "a system text"}
    text, image = body["messages"][1]["content"]
    assert text == {"type": "text", "text": "What is on the floor?"}
    assert image["image_url"]["url"] == "data:image/png;base64," + base64.b64encode(PNG).decode()
    fmt = body["response_format"]
    assert fmt["type"] == "json_schema" and fmt["json_schema"]["strict"] is True
    assert fmt["json_schema"]["schema"]["required"] == ["answer"]


def test_openai_max_completion_tokens_field(server):
    server.queue(Reply(200, openai_chat('{"answer": "x"}')))
    provider = parse_model_spec(
        "openai:gpt-4o-mini",
        api_key=PLANTED_KEY,
        base_url=server.url + "/v1",
        max_tokens_field="max_completion_tokens",
    )
    run(ModelClient(provider).generate(request_with_image()))
    body = server.requests[0].body
    assert body["max_completion_tokens"] == 321 and "max_tokens" not in body


def test_openai_local_server_needs_no_key(server):
    server.queue(Reply(200, openai_chat('{"answer": "x"}')))
    provider = parse_model_spec("openai:llama3", base_url=server.url + "/v1")
    assert run(ModelClient(provider).generate(request_with_image())).answer == {"answer": "x"}


def test_usage_is_read_from_the_wire(server, backend):
    reply = backend.ok('{"answer": "x"}')
    server.queue(Reply(200, reply))
    response = run(client_for(backend, server).generate(request_with_image()))
    assert (response.usage.input_tokens, response.usage.output_tokens) == (100, 20)
    assert response.usage.cost is not None and response.usage.cost > 0


# -- retries ------------------------------------------------------------------------------------------


def test_429_529_500_are_retried_honouring_retry_after(server, backend):
    sleeps = Sleeps()
    server.queue(
        Reply(429, backend.error("rate_limit_error", "slow down"), {"retry-after": "3"}),
        Reply(529, backend.error("overloaded_error", "overloaded")),
        Reply(500, backend.error("api_error", "internal")),
        Reply(503, backend.error("api_error", "unavailable"), {"retry-after-ms": "250"}),
        Reply(200, backend.ok('{"answer": "x"}')),
    )
    client = client_for(
        backend, server, sleep=sleeps, retry=RetryPolicy(max_attempts=6, base_delay=0.5)
    )
    response = run(client.generate(request_with_image()))
    assert response.answer == {"answer": "x"} and response.attempts == 5
    assert len(server.requests) == 5  # no attempt multiplied by SDK retries
    assert all(r.headers.get("x-stainless-retry-count") == "0" for r in server.requests)
    assert sleeps.waits[0] == 3.0 and sleeps.waits[3] == 0.25
    assert 0 <= sleeps.waits[1] <= 1.0 and 0 <= sleeps.waits[2] <= 2.0


@pytest.mark.parametrize(
    "status, kind", [(400, "invalid_request_error"), (401, "authentication_error")]
)
def test_400_and_401_are_not_retried(server, backend, status, kind):
    server.queue(Reply(status, backend.error(kind, "no")), Reply(200, backend.ok(GOOD)))
    client = client_for(backend, server)
    with pytest.raises(ProviderError) as info:
        run(client.generate(request_with_image()))
    assert info.value.status == status and not info.value.retryable
    assert len(server.requests) == 1


def test_a_spend_limit_429_is_not_retried(server, backend):
    server.queue(Reply(429, backend.quota()), Reply(200, backend.ok(GOOD)))
    with pytest.raises(QuotaExceeded, match="not retried"):
        run(client_for(backend, server).generate(request_with_image()))
    assert len(server.requests) == 1


def test_a_slow_answer_times_out_and_is_retried(server, backend):
    server.queue(
        Reply(200, backend.ok('{"answer": "late"}'), delay=2.0),
        Reply(200, backend.ok('{"answer": "x"}')),
    )
    client = client_for(backend, server, timeout=0.3)
    assert run(client.generate(request_with_image())).answer == {"answer": "x"}
    assert len(server.requests) == 2


# -- unusable answers through the judge -------------------------------------------------------------------


@pytest.mark.parametrize("kind", ["malformed", "truncated", "refused", "off_schema"])
def test_unusable_answers_fall_back_and_are_counted(server, backend, kind):
    reply = {
        "malformed": backend.ok("I think it is worth a detour."),
        "truncated": backend.truncated('{"reason": "the floor is'),
        "refused": backend.refused(),
        "off_schema": backend.ok('{"reason": "r", "answer": "maybe"}'),
    }[kind]
    server.queue(*[Reply(200, reply)] * 3)
    judge = LLMJudge(client_for(backend, server))
    verdict = run(judge.worth_detour("Go to the backroom.", "Water on the floor."))
    # asked three times in all (two more after the first unusable answer), then the fallback
    assert (verdict.answer, verdict.fallback, verdict.calls) == ("none", True, 3)
    assert verdict.reason.startswith("unusable answer") and verdict.usage["unusable"] == 3
    assert len(server.requests) == 3


@pytest.mark.parametrize("kind", ["malformed", "truncated", "refused", "off_schema"])
def test_an_unusable_answer_is_asked_again_and_never_cached(server, backend, kind, tmp_path):
    bad = {
        "malformed": backend.ok("I think it is worth a detour."),
        "truncated": backend.truncated('{"reason": "the floor is'),
        "refused": backend.refused(),
        "off_schema": backend.ok('{"reason": "r", "answer": "maybe"}'),
    }[kind]
    server.queue(Reply(200, bad), Reply(200, backend.ok(GOOD)))
    cache = tmp_path / "cache.sqlite"
    verdict = run(
        LLMJudge(client_for(backend, server, cache=cache)).worth_detour(
            "Go.", "Water on the floor."
        )
    )
    assert (verdict.fallback, verdict.calls, verdict.usage["unusable"]) == (False, 2, 1)
    again = run(
        LLMJudge(client_for(backend, server, cache=cache)).worth_detour(
            "Go.", "Water on the floor."
        )
    )
    assert again.calls == 0 and again.answer == verdict.answer and len(server.requests) == 2


@pytest.mark.parametrize("kind", ["malformed", "truncated", "off_schema"])
def test_an_answer_that_stays_unusable_over_the_wire_leaves_the_cache_empty(
    server, backend, kind, tmp_path
):
    # Three unusable answers in a row and no good one after them: nothing may be stored,
    # since no later answer would overwrite a bad entry.
    bad = {
        "malformed": backend.ok("I think it is worth a detour."),
        "truncated": backend.truncated('{"reason": "the floor is'),
        "off_schema": backend.ok('{"reason": "r", "answer": "maybe"}'),
    }[kind]
    server.queue(*[Reply(200, bad)] * 3)
    cache = tmp_path / "cache.sqlite"
    verdict = run(
        LLMJudge(client_for(backend, server, cache=cache)).worth_detour(
            "Go.", "Water on the floor."
        )
    )
    assert verdict.fallback and len(server.requests) == 3
    assert len(ResponseCache(cache)) == 0


def _schema_of(body) -> dict:
    if "output_config" in body:
        return body["output_config"]["format"]["schema"]
    return body["response_format"]["json_schema"]["schema"]


def test_a_second_identical_run_sends_nothing(server, backend, tmp_path):
    def answer(seen):  # the first answer the question's schema allows
        choice = _schema_of(seen.body)["properties"]["answer"]["enum"][0]
        return Reply(
            200, backend.ok(json.dumps({"reason": "scripted by the test", "answer": choice}))
        )

    server.handler = answer
    cache = tmp_path / "cache.sqlite"

    async def ask(judge):
        return await asyncio.gather(
            judge.worth_detour("Go.", "Water on the floor."),
            judge.worth_detour("Go.", "A sticker on the floor."),
            judge.compare("Go.", "Water on the floor.", "A sticker on the floor."),
        )

    first = run(ask(LLMJudge(client_for(backend, server, cache=cache))))
    sent = len(server.requests)
    second = run(ask(LLMJudge(client_for(backend, server, cache=cache))))
    assert sent == 3 and len(server.requests) == sent
    assert [v.calls for v in first] == [1, 1, 1] and [v.calls for v in second] == [0, 0, 0]
    assert [v.answer for v in second] == [v.answer for v in first]


# -- secrets ----------------------------------------------------------------------------------------------------


def test_the_api_key_is_written_nowhere(server, backend, tmp_path):
    # The server even echoes the key in an error message; it must not reach our errors either.
    replies = [
        Reply(200, backend.ok(GOOD)),
        Reply(401, backend.error("authentication_error", f"invalid x-api-key {PLANTED_KEY}")),
    ]
    server.queue(*replies)
    cache = tmp_path / "cache.sqlite"
    client = client_for(backend, server, cache=cache)
    judge = LLMJudge(client)
    verdict = run(judge.worth_detour("Go.", "Water on the floor."))
    with pytest.raises(ProviderError) as info:
        run(judge.worth_detour("Go.", "A cart in the aisle."))
    export_batch(client, [request_with_image()], tmp_path / "batch.jsonl")
    (tmp_path / "result.json").write_text(
        json.dumps({"verdict": verdict.__dict__, "stats": client.stats.to_json()}, default=str)
    )
    assert PLANTED_KEY not in str(info.value) and PLANTED_KEY not in repr(info.value)
    assert PLANTED_KEY not in repr(client) + repr(client.provider) + repr(judge)
    files = [p for p in tmp_path.rglob("*") if p.is_file()]
    assert any(p.name == "cache.sqlite" for p in files)
    for path in files:
        assert PLANTED_KEY.encode() not in path.read_bytes(), path


def test_the_base_url_and_key_come_from_the_environment(server, monkeypatch):
    monkeypatch.setenv("ANTHROPIC_BASE_URL", server.url)
    monkeypatch.setenv("ANTHROPIC_API_KEY", PLANTED_KEY)
    monkeypatch.setenv("OPENAI_BASE_URL", server.url + "/v1")
    monkeypatch.setenv("OPENAI_API_KEY", PLANTED_KEY)
    server.handler = lambda seen: Reply(
        200,
        anthropic_message('{"answer": "x"}')
        if seen.path == "/v1/messages"
        else openai_chat('{"answer": "x"}'),
    )
    for spec in ("anthropic:claude-haiku-4-5", "openai:gpt-4o-mini"):
        assert run(ModelClient(parse_model_spec(spec)).generate(request_with_image())).answer == {
            "answer": "x"
        }
    assert [r.path for r in server.requests] == ["/v1/messages", "/v1/chat/completions"]
    assert all(
        PLANTED_KEY in r.headers.get("x-api-key", "") + r.headers.get("authorization", "")
        for r in server.requests
    )


def test_one_provider_works_across_event_loops(server, backend):
    server.handler = lambda seen: Reply(200, backend.ok('{"answer": "x"}'))
    client = client_for(backend, server)
    for text in ("first", "second"):
        request = Request((Message.user(text),), schema=request_with_image().schema)
        assert run(client.generate(request)).answer == {"answer": "x"}
    assert len(server.requests) == 2


def test_an_anthropic_credit_balance_400_is_a_quota_error(server):
    server.queue(
        Reply(
            400,
            anthropic_error(
                "invalid_request_error",
                "Your credit balance is too low to access the Anthropic API.",
            ),
        )
    )
    with pytest.raises(QuotaExceeded):
        run(client_for(ANTHROPIC, server).generate(request_with_image()))
    assert len(server.requests) == 1


def test_cors_end_to_end_over_the_wire_and_again_from_the_cache(server, backend, tmp_path):
    from pathlib import Path

    from cors import CoRS, load_map
    from cors.planners import Problem

    # Scripted replies keyed on the prompt: the wet floor is worth a detour and is avoided
    # more than the sticker. They stand in for a model; they are the test's.
    def handle(seen):
        body = seen.body
        messages = body["messages"]
        text = json.dumps(messages[-1]["content"])
        if "worth a detour" in text:
            answer = "detour" if "Water" in text else "cross"
        else:
            answer = "A" if text.find("Water") < text.find("sticker") else "B"
        return Reply(
            200, backend.ok(json.dumps({"reason": "scripted by the test", "answer": answer}))
        )

    server.handler = handle
    tmap = load_map(Path(__file__).resolve().parents[2] / "examples" / "corridor.yaml")
    problem = Problem(tmap, "entrance", "backroom", "Carry the full tray to the backroom.")
    cache = tmp_path / "cache.sqlite"
    first = run(CoRS(LLMJudge(client_for(backend, server, cache=cache))).plan(problem))
    sent = len(server.requests)
    second = run(CoRS(LLMJudge(client_for(backend, server, cache=cache))).plan(problem))
    assert str(first.ranking) == str(second.ranking) == "wet > len > sticker"
    assert first.route.crossed() == second.route.crossed() == {"sticker"}
    # two WorthDetour calls; wet and sticker fall on opposite sides of len, so no Compare
    assert first.calls == sent == 2 and second.calls == 0 and len(server.requests) == sent
    assert all(r.path == backend.path for r in server.requests)


@pytest.mark.parametrize(
    ("url", "shown"),
    [
        ("http://user:sk-planted@host:8000/v1", "http://host:8000/v1"),
        ("https://sk-planted@api.example.com", "https://api.example.com"),
        (
            "https://api.example.com/v1?api_key=sk-planted&region=eu",
            "https://api.example.com/v1?api_key=***&region=eu",
        ),
        ("https://api.example.com/v1?x=abcDEF0123456789ghij", "https://api.example.com/v1?x=***"),
        ("http://127.0.0.1:8000/v1", "http://127.0.0.1:8000/v1"),
        ("http://[::1]:8000", "http://[::1]:8000"),
    ],
)
def test_urls_lose_userinfo_and_key_like_query_values(url, shown):
    from cors.models.redact import redact_url, redact_urls

    assert redact_url(url) == shown
    assert redact_urls(f"connection to {url} failed") == f"connection to {shown} failed"


def test_a_key_in_the_base_url_is_in_no_repr_or_error(backend):
    url = f"http://cors:{PLANTED_KEY}@127.0.0.1:9" + ("/v1" if backend.name == "openai" else "")
    client = ModelClient(
        parse_model_spec(backend.spec, api_key="k", base_url=url),
        sleep=Sleeps(),
        retry=RetryPolicy(max_attempts=1),
    )
    assert PLANTED_KEY not in repr(client)
    with pytest.raises(ProviderError) as info:  # nothing listens on port 9
        run(client.generate(request_with_image()))
    assert PLANTED_KEY not in str(info.value)
