"""Image edits through ModelClient: the real openai SDK against the loopback server.

The client's retry loop, spend cap, cost and secret handling are the ones chat calls use;
these tests drive them through ``POST /v1/images/edits``. Every image the server sends back
is the test's own bytes, never a model's.
"""

from __future__ import annotations

import asyncio
import logging

import pytest

from cors.models import (
    IMAGE_PRICES,
    ImageEditRequest,
    ImagePrice,
    Message,
    ModelClient,
    ModelConfigError,
    ModelTimeout,
    ProviderError,
    Request,
    RetryPolicy,
    SpendCap,
    SpendLimitReached,
    image_price_for,
)
from cors.models.openai_backend import OpenAIProvider
from cors.models.testing import ScriptedProvider

from .conftest import PLANTED_KEY
from .fake_server import FakeServer, Reply, form_fields, openai_error, openai_images

# The client does not decode images (the caller that keeps them does): any bytes will do.
PAINTED = b"\x89PNG\r\n\x1a\nthe test's image"
RENDERED = b"\x89PNG\r\n\x1a\nthe image to edit"
PROMPT = "Put a puddle of water on the floor."


class Sleeps:
    """Records the waits the client asks for, without waiting."""

    def __init__(self) -> None:
        self.waits: list[float] = []

    async def __call__(self, seconds: float) -> None:
        self.waits.append(seconds)


def _client(server: FakeServer, model: str = "gpt-image-1", **options) -> ModelClient:
    options.setdefault("retry", RetryPolicy(max_attempts=3, base_delay=0.0))
    options.setdefault("sleep", Sleeps())
    return ModelClient(OpenAIProvider(model, base_url=server.url + "/v1"), **options)


def _edit(quality: str | None = None, size: str = "1024x1024") -> ImageEditRequest:
    return ImageEditRequest(RENDERED, PROMPT, size=size, quality=quality)


def test_an_edit_sends_model_prompt_size_quality_and_image_and_returns_the_image(server):
    server.queue(Reply(200, openai_images(PAINTED, input_tokens=50, output_tokens=272)))
    client = _client(server)
    edit = asyncio.run(client.edit_image(_edit(quality="low")))
    assert edit.image == PAINTED
    assert (edit.usage.input_tokens, edit.usage.output_tokens) == (50, 272)
    assert (edit.model, edit.size, edit.quality) == ("gpt-image-1", "1024x1024", "low")
    (seen,) = server.requests
    assert (seen.method, seen.path) == ("POST", "/v1/images/edits")
    form = form_fields(seen)
    assert form == {
        "model": b"gpt-image-1",
        "prompt": PROMPT.encode(),
        "size": b"1024x1024",
        "quality": b"low",
        "image": RENDERED,
    }
    assert (client.stats.calls, client.stats.requests, client.stats.attempts) == (1, 1, 1)


def test_without_a_quality_none_is_sent(server):
    server.queue(Reply(200, openai_images(PAINTED)))
    asyncio.run(_client(server).edit_image(_edit()))
    assert "quality" not in form_fields(server.requests[0])


def test_a_429_with_retry_after_is_retried_by_the_clients_loop(server):
    server.queue(
        Reply(429, openai_error("rate_limit_exceeded", "slow down"), headers={"retry-after": "7"}),
        Reply(200, openai_images(PAINTED)),
    )
    sleeps = Sleeps()
    client = _client(server, sleep=sleeps)
    edit = asyncio.run(client.edit_image(_edit()))
    assert edit.image == PAINTED
    assert len(server.requests) == 2
    assert sleeps.waits == [7.0]  # exactly what the server asked for
    stats = client.stats
    assert (stats.requests, stats.attempts, stats.retries, stats.calls) == (1, 2, 1, 1)


def test_a_wait_longer_than_max_retry_after_is_not_waited_for(server):
    server.queue(
        Reply(429, openai_error("rate_limit_exceeded", "daily"), headers={"retry-after": "86400"}),
        Reply(200, openai_images(PAINTED)),
    )
    client = _client(server)
    with pytest.raises(ProviderError, match="more than max_retry_after=600 s; not retried"):
        asyncio.run(client.edit_image(_edit()))
    assert len(server.requests) == 1
    assert client.stats.failures == 1


def test_an_edit_that_takes_too_long_times_out_saying_no_image(server):
    server.queue(Reply(200, openai_images(PAINTED), delay=1.0))
    client = _client(server, retry=RetryPolicy(max_attempts=1), timeout=0.2)
    with pytest.raises(ModelTimeout, match=r"openai:gpt-image-1: no image within 0.2 s"):
        asyncio.run(client.edit_image(_edit()))


def test_a_400_is_not_retried(server):
    server.queue(
        Reply(400, openai_error("invalid_value", "Invalid size '7x7'")),
        Reply(200, openai_images(PAINTED)),
    )
    with pytest.raises(ProviderError, match="HTTP 400: Invalid size") as info:
        asyncio.run(_client(server).edit_image(_edit(size="7x7")))
    assert info.value.retryable is False
    assert len(server.requests) == 1


def test_an_answer_without_an_image_is_an_error_not_retried(server):
    server.queue(Reply(200, {"created": 0, "data": []}), Reply(200, openai_images(PAINTED)))
    with pytest.raises(ProviderError, match=r"holds no base64 image \(data\[0\].b64_json\)"):
        asyncio.run(_client(server).edit_image(_edit()))
    assert len(server.requests) == 1


# -- cost and the spend cap ---------------------------------------------------------------


def test_the_cost_is_the_listed_image_price_of_what_the_server_made_plus_input_tokens(server):
    # Asked with no quality (the model chooses); the server says it made a medium one.
    server.queue(Reply(200, openai_images(PAINTED, input_tokens=400, quality="medium")))
    cap = SpendCap(1.0)
    client = _client(server, spend_cap=cap)
    edit = asyncio.run(client.edit_image(_edit()))
    expected = 0.042 + 400 * 10.0 / 1_000_000
    assert edit.usage.cost == pytest.approx(expected)
    assert client.spent == pytest.approx(expected)
    assert cap.spent == pytest.approx(expected)
    assert cap.reserved == 0.0


def test_the_spend_cap_refuses_an_edit_before_anything_is_sent(server):
    server.queue(Reply(200, openai_images(PAINTED)))
    client = _client(server, spend_cap=0.10)
    # high 1024x1024 lists at $0.167; with no quality the model may choose high: also refused.
    for request in (_edit(quality="high"), _edit()):
        with pytest.raises(SpendLimitReached, match="spend cap \\$0.1000 reached"):
            asyncio.run(client.edit_image(request))
    assert server.requests == []
    assert client.stats.requests == 0
    # A low-quality edit fits under the cap and is sent.
    asyncio.run(client.edit_image(_edit(quality="low")))
    assert len(server.requests) == 1


def test_an_image_model_without_a_price_has_unknown_cost_as_a_chat_model_does(server):
    server.queue(Reply(200, openai_images(PAINTED)))
    client = _client(server, model="local-editor")
    edit = asyncio.run(client.edit_image(_edit()))
    assert edit.usage.cost is None  # unknown, never zero
    assert client.stats.usage.cost is None
    with pytest.raises(ModelConfigError, match="needs the price of 'local-editor'.*image_prices="):
        _client(server, model="local-editor", spend_cap=1.0)
    priced = _client(
        server,
        model="local-editor",
        spend_cap=1.0,
        image_prices={"local-editor": ImagePrice({("standard", "1024x1024"): 0.0})},
    )
    server.queue(Reply(200, openai_images(PAINTED)))
    assert asyncio.run(priced.edit_image(_edit())).usage.cost == 0.0


def test_a_spend_cap_allowed_by_an_image_price_does_not_let_chat_calls_through_unpriced(server):
    client = _client(server, spend_cap=1.0)  # gpt-image-1 has an image price, no token price
    request = Request((Message.user("hello"),))
    with pytest.raises(ModelConfigError, match="needs the price of 'gpt-image-1'; pass prices="):
        asyncio.run(client.generate(request))
    assert server.requests == []


def test_an_unlisted_quality_or_size_is_priced_at_the_most_the_list_charges():
    price = IMAGE_PRICES["gpt-image-1"]
    assert price.image("low", "1024x1024") == 0.011
    assert price.image(None, "1024x1024") == 0.167  # the model chooses: the dearest quality
    assert price.image("low", "auto") == 0.016
    assert price.image("auto", None) == 0.25
    assert image_price_for("gpt-image-1-mini") is IMAGE_PRICES["gpt-image-1-mini"]
    assert image_price_for("gpt-image-1-2025-04-23") is price  # a dated id, by its prefix
    assert image_price_for("gpt-4o-mini") is None


# -- what cannot edit, what is not sent -----------------------------------------------------


def test_a_provider_without_image_edits_is_a_clear_error_naming_it(server):
    from cors.models.anthropic_backend import AnthropicProvider

    for provider, name in [
        (ScriptedProvider([]), "scripted"),
        (AnthropicProvider("claude-haiku-4-5", api_key="x", base_url=server.url), "anthropic"),
    ]:
        with pytest.raises(ModelConfigError, match=f"the '{name}' provider has no edit_image"):
            asyncio.run(ModelClient(provider).edit_image(_edit()))
    assert server.requests == []


def test_a_dry_run_client_sends_no_image_edit(server):
    client = _client(server, dry_run=True)
    with pytest.raises(ModelConfigError, match="a dry run or a batch collects chat requests only"):
        asyncio.run(client.edit_image(_edit()))
    assert server.requests == []


# -- secrets --------------------------------------------------------------------------------


def test_the_key_is_sent_but_appears_in_no_error_log_or_repr(server, monkeypatch, caplog):
    monkeypatch.setenv("OPENAI_API_KEY", PLANTED_KEY)
    caplog.set_level(logging.DEBUG)  # the SDK's and the HTTP library's debug logs too
    server.queue(
        Reply(401, openai_error("invalid_api_key", f"Incorrect API key provided: {PLANTED_KEY}")),
        Reply(200, openai_images(PAINTED)),
    )
    client = _client(server)
    with pytest.raises(ProviderError) as info:
        asyncio.run(client.edit_image(_edit()))
    assert "Incorrect API key provided: ***" in str(info.value)
    edit = asyncio.run(client.edit_image(_edit()))
    assert server.requests[-1].headers["authorization"] == f"Bearer {PLANTED_KEY}"
    assert "images/edits" in caplog.text  # the logs were captured, and they name the call
    for text in (str(info.value), caplog.text, repr(client), repr(client.provider), repr(edit)):
        assert PLANTED_KEY not in text


def test_a_key_in_the_base_url_is_redacted_from_a_connection_error():
    # Nothing listens on port 9: the connection fails, and its message names the server.
    provider = OpenAIProvider(
        "gpt-image-1", base_url=f"http://user:{PLANTED_KEY}@127.0.0.1:9/v1", api_key="k"
    )
    client = ModelClient(provider, retry=RetryPolicy(max_attempts=1))
    with pytest.raises(ProviderError) as info:
        asyncio.run(client.edit_image(_edit()))
    assert "127.0.0.1:9" in str(info.value)
    assert PLANTED_KEY not in str(info.value)
