"""The Anthropic Messages backend (``anthropic:<model>``), through the official ``anthropic`` SDK.

Images go as base64 image blocks; an answer schema as structured output
(``output_config.format`` of type ``json_schema``); a thinking budget as extended thinking
(``thinking: {"type": "enabled", "budget_tokens": …}``). A temperature is sent only when
set (current models take none; a server that refuses it answers 400, not retried). The key
comes from ``api_key=`` or ``ANTHROPIC_API_KEY``, the address from ``base_url=`` or
``ANTHROPIC_BASE_URL``. The SDK's own retries are off:
:class:`~cors.models.client.ModelClient` retries.
"""

from __future__ import annotations

import asyncio
import os
import weakref
from collections.abc import Mapping
from typing import Any

from cors.errors import install_hint
from cors.models.errors import (
    ModelConfigError,
    ModelTimeout,
    ProviderError,
    is_quota_error,
    scrub,
    status_error,
)
from cors.models.redact import redact_url
from cors.models.types import Completion, Image, Request, StopReason, Usage

DEFAULT_BASE_URL = "https://api.anthropic.com"
SDK_TIMEOUT = 3600.0
INSTALL_HINT = install_hint("anthropic")

_STOP: Mapping[str, StopReason] = {
    "end_turn": "end",
    "stop_sequence": "end",
    "max_tokens": "max_tokens",
    "model_context_window_exceeded": "max_tokens",
    "refusal": "refusal",
}


def _sdk() -> Any:
    try:
        import anthropic
    except ImportError:
        raise ModelConfigError(
            f"the Anthropic backend needs the anthropic SDK: {INSTALL_HINT}"
        ) from None
    return anthropic


class AnthropicProvider:
    """Claude through the Messages API (``POST /v1/messages``)."""

    provider = "anthropic"

    def __init__(
        self,
        model: str,
        *,
        api_key: str | None = None,
        base_url: str | None = None,
        http_client: Any = None,
    ):
        if not model:
            raise ModelConfigError(
                "the Anthropic backend needs a model name, e.g. anthropic:claude-haiku-4-5"
            )
        self.model = model
        self.base_url = (
            base_url or os.environ.get("ANTHROPIC_BASE_URL") or DEFAULT_BASE_URL
        ).rstrip("/")
        self._api_key = api_key
        self._http_client = http_client
        self._client_loop: weakref.ref[asyncio.AbstractEventLoop] | None = None
        self._client_obj: Any = None
        _sdk()  # fail at construction, with the install hint, when the SDK is missing

    def __repr__(self) -> str:  # never shows the key
        return f"AnthropicProvider({self.model!r}, base_url={redact_url(self.base_url)!r})"

    def _key(self) -> str:
        key = self._api_key or os.environ.get("ANTHROPIC_API_KEY")
        if not key:
            raise ModelConfigError("no Anthropic API key: set ANTHROPIC_API_KEY (or pass api_key=)")
        return key

    def _client(self) -> Any:
        # One SDK client per event loop: its connection pool belongs to the loop that opened it.
        loop = asyncio.get_running_loop()
        client = (
            self._client_obj
            if self._client_loop is not None and self._client_loop() is loop
            else None
        )
        if client is None:
            sdk = _sdk()
            client = sdk.AsyncAnthropic(
                api_key=self._key(),
                base_url=self.base_url,
                max_retries=0,
                # The per-attempt timeout is ModelClient's; a long SDK timeout also keeps the SDK
                # from refusing large max_tokens without streaming.
                timeout=SDK_TIMEOUT,
                http_client=self._http_client,
            )
            self._client_loop, self._client_obj = weakref.ref(loop), client
        return client

    def body(self, request: Request) -> dict[str, Any]:
        """The Messages API parameters for ``request`` (also a batch line's ``params``)."""
        s = request.settings
        body: dict[str, Any] = {
            "model": self.model,
            "max_tokens": s.max_tokens,
            "messages": [
                {"role": m.role, "content": [_block(p) for p in m.content]}
                for m in request.messages
            ],
        }
        if request.system:
            body["system"] = request.system
        if s.thinking_budget is not None:
            if s.temperature is not None:
                raise ModelConfigError(
                    "Anthropic extended thinking takes no temperature; leave it unset"
                )
            if not 1024 <= s.thinking_budget < s.max_tokens:
                raise ModelConfigError(
                    f"Anthropic thinking_budget must be at least 1024 and below max_tokens "
                    f"({s.max_tokens}), got {s.thinking_budget}"
                )
            body["thinking"] = {"type": "enabled", "budget_tokens": s.thinking_budget}
        elif s.temperature is not None:
            body["temperature"] = s.temperature
        if request.schema is not None:
            body["output_config"] = {
                "format": {"type": "json_schema", "schema": dict(request.schema)}
            }
        return body

    async def generate(self, request: Request) -> Completion:
        body = self.body(request)
        sdk = _sdk()
        client = self._client()
        # The SDK no longer lists ``temperature`` as a parameter (current models fix it), so a
        # temperature the caller did set goes on the wire as an extra body field.
        extra = {"temperature": body.pop("temperature")} if "temperature" in body else None
        try:
            message = await client.messages.create(**body, extra_body=extra)
        except sdk.APIStatusError as exc:
            raise self._status_error(exc) from None
        except sdk.APITimeoutError:
            raise ModelTimeout(f"anthropic:{self.model}: the request timed out") from None
        except sdk.APIConnectionError as exc:
            raise ProviderError(
                scrub(
                    f"anthropic:{self.model}: connection failed ({exc})",
                    self._api_key,
                    os.environ.get("ANTHROPIC_API_KEY"),
                ),
                retryable=True,
            ) from None
        return completion_from_message(message.model_dump())

    def _status_error(self, exc: Any) -> ProviderError:
        status = exc.status_code
        detail = getattr(exc, "api_message", None) or getattr(exc, "type", None) or str(exc)
        message = scrub(
            f"anthropic:{self.model}: HTTP {status}: {detail}",
            self._api_key,
            os.environ.get("ANTHROPIC_API_KEY"),
        )
        kinds = (
            getattr(exc, "type", None),
            getattr(exc, "error_code", None),
            getattr(exc, "api_message", None),
        )
        quota = (
            status in (402, 429)
            and is_quota_error(*kinds)
            or status == 400
            and is_quota_error(kinds[2])
        )
        return status_error(message, status, exc.response.headers, quota=quota)

    def batch_line(self, request: Request, custom_id: str) -> dict[str, Any]:
        """One line of a Message Batches file."""
        return {"custom_id": custom_id, "params": self.body(request)}

    def parse_batch_result(self, line: Mapping[str, Any]) -> Completion | None:
        """The completion in one line of a batch results file (``None`` unless it succeeded)."""
        result = line.get("result") or {}
        if result.get("type") != "succeeded":
            return None
        return completion_from_message(result["message"])

    async def _call(self, what: str, fn: Any, *args: Any, **kwargs: Any) -> Any:
        sdk = _sdk()
        try:
            return await fn(*args, **kwargs)
        except sdk.APIStatusError as exc:
            raise self._status_error(exc) from None
        except sdk.APIConnectionError as exc:
            raise ProviderError(
                scrub(
                    f"anthropic: {what} failed ({exc})",
                    self._api_key,
                    os.environ.get("ANTHROPIC_API_KEY"),
                ),
                retryable=True,
            ) from None

    async def submit_batch(self, lines: list[dict[str, Any]]) -> str:
        """Create a Message Batch from batch lines; its id."""
        batches = self._client().messages.batches
        batch = await self._call("creating a batch", batches.create, requests=lines)
        return batch.id

    async def poll_batch(self, batch_id: str) -> tuple[bool, str]:
        """Whether the batch has ended, and its processing status."""
        batches = self._client().messages.batches
        batch = await self._call("polling a batch", batches.retrieve, batch_id)
        return batch.processing_status == "ended", batch.processing_status

    async def batch_results(self, batch_id: str) -> list[dict[str, Any]]:
        """The result lines of an ended batch."""
        batches = self._client().messages.batches
        decoder = await self._call("downloading batch results", batches.results, batch_id)
        return [item.model_dump() async for item in decoder]


def _block(part: str | Image) -> dict[str, Any]:
    if isinstance(part, str):
        return {"type": "text", "text": part}
    return {
        "type": "image",
        "source": {"type": "base64", "media_type": part.media_type, "data": part.base64()},
    }


def completion_from_message(message: Mapping[str, Any]) -> Completion:
    """A :class:`Completion` from a Messages API response body (thinking blocks left out)."""
    text = "".join(
        b.get("text", "") for b in message.get("content") or [] if b.get("type") == "text"
    )
    usage = message.get("usage") or {}
    return Completion(
        text,
        _STOP.get(message.get("stop_reason") or "", "other"),
        Usage(
            int(usage.get("input_tokens") or 0),
            int(usage.get("output_tokens") or 0),
            int(usage.get("cache_read_input_tokens") or 0),
            int(usage.get("cache_creation_input_tokens") or 0),
        ),
        str(message.get("model") or ""),
    )
