"""The OpenAI-compatible backend (``openai:<model>``), through the official ``openai`` SDK.

Any server that speaks ``POST /v1/chat/completions`` works: OpenAI, OpenRouter, vLLM,
Ollama, llama.cpp, LM Studio. An image-edit model (``openai:gpt-image-1``) is reached through
the same provider's second method, :meth:`OpenAIProvider.edit_image` (``POST
/v1/images/edits``). Images go as ``data:`` URIs, an answer schema as
``response_format`` of type ``json_schema``. The name of the max-tokens field differs
between servers: ``max_completion_tokens`` (OpenAI's current name, the default against
OpenAI itself) or ``max_tokens`` (the default against any other base URL). The key comes
from ``api_key=`` or ``OPENAI_API_KEY``; a local server given by ``base_url`` needs none.
"""

from __future__ import annotations

import asyncio
import base64
import binascii
import json
import os
import weakref
from collections.abc import Mapping
from typing import Any, Literal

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
from cors.models.types import (
    Completion,
    Image,
    ImageEdit,
    ImageEditRequest,
    Request,
    StopReason,
    Usage,
)

DEFAULT_BASE_URL = "https://api.openai.com/v1"
SDK_TIMEOUT = 3600.0
INSTALL_HINT = install_hint("openai")
# Sent as the key to a local server that checks none (vLLM and Ollama accept any).
NO_KEY = "no-key"

_STOP: Mapping[str, StopReason] = {
    "stop": "end",
    "length": "max_tokens",
    "content_filter": "refusal",
}


def _sdk() -> Any:
    try:
        import openai
    except ImportError:
        raise ModelConfigError(
            f"the OpenAI-compatible backend needs the openai SDK: {INSTALL_HINT}"
        ) from None
    return openai


class OpenAIProvider:
    """A chat model on an OpenAI-compatible server, or an image-edit model (:meth:`edit_image`)."""

    provider = "openai"

    def __init__(
        self,
        model: str,
        *,
        api_key: str | None = None,
        base_url: str | None = None,
        max_tokens_field: Literal["max_tokens", "max_completion_tokens"] | None = None,
        http_client: Any = None,
    ):
        if not model:
            raise ModelConfigError("the OpenAI backend needs a model name, e.g. openai:gpt-4o-mini")
        given = base_url or os.environ.get("OPENAI_BASE_URL")
        self.model = model
        self.base_url = (given or DEFAULT_BASE_URL).rstrip("/")
        self._local = given is not None and self.base_url != DEFAULT_BASE_URL
        if max_tokens_field is None:
            max_tokens_field = "max_tokens" if self._local else "max_completion_tokens"
        if max_tokens_field not in ("max_tokens", "max_completion_tokens"):
            raise ModelConfigError(
                "max_tokens_field must be 'max_tokens' or 'max_completion_tokens', "
                f"got {max_tokens_field!r}"
            )
        self.max_tokens_field = max_tokens_field
        self._api_key = api_key
        self._http_client = http_client
        self._client_loop: weakref.ref[asyncio.AbstractEventLoop] | None = None
        self._client_obj: Any = None
        _sdk()

    def __repr__(self) -> str:  # never shows the key
        return f"OpenAIProvider({self.model!r}, base_url={redact_url(self.base_url)!r})"

    def check_key(self) -> None:
        """Raise :class:`ModelConfigError`, saying what to set, if a call would have no key.

        For a caller that wants to fail before slow work (rendering), not at the first call.
        """
        self._key()

    def _key(self) -> str:
        key = self._api_key or os.environ.get("OPENAI_API_KEY")
        if key:
            return key
        if self._local:
            return NO_KEY
        raise ModelConfigError(
            "no OpenAI API key: set OPENAI_API_KEY (or pass api_key=); "
            "for a local server set OPENAI_BASE_URL or base_url="
        )

    def _client(self) -> Any:
        loop = asyncio.get_running_loop()
        client = (
            self._client_obj
            if self._client_loop is not None and self._client_loop() is loop
            else None
        )
        if client is None:
            client = _sdk().AsyncOpenAI(
                api_key=self._key(),
                base_url=self.base_url,
                max_retries=0,
                timeout=SDK_TIMEOUT,  # the per-attempt timeout is ModelClient's
                http_client=self._http_client,
            )
            self._client_loop, self._client_obj = weakref.ref(loop), client
        return client

    def body(self, request: Request) -> dict[str, Any]:
        """The chat-completions parameters for ``request`` (also a batch line's ``body``)."""
        s = request.settings
        if s.thinking_budget is not None:
            raise ModelConfigError(
                "the OpenAI-compatible backend takes no thinking budget; "
                "leave thinking_budget unset"
            )
        messages: list[dict[str, Any]] = []
        if request.system:
            messages.append({"role": "system", "content": request.system})
        for m in request.messages:
            messages.append({"role": m.role, "content": [_part(p) for p in m.content]})
        body: dict[str, Any] = {
            "model": self.model,
            "messages": messages,
            self.max_tokens_field: s.max_tokens,
        }
        if s.temperature is not None:
            body["temperature"] = s.temperature
        if request.schema is not None:
            body["response_format"] = {
                "type": "json_schema",
                "json_schema": {
                    "name": request.schema_name,
                    "schema": dict(request.schema),
                    "strict": True,
                },
            }
        return body

    async def generate(self, request: Request) -> Completion:
        body = self.body(request)
        sdk = _sdk()
        client = self._client()
        try:
            response = await client.chat.completions.create(**body)
        except sdk.APIStatusError as exc:
            raise self._status_error(exc) from None
        except sdk.APITimeoutError:
            raise ModelTimeout(f"openai:{self.model}: the request timed out") from None
        except sdk.APIConnectionError as exc:
            raise ProviderError(
                scrub(
                    f"openai:{self.model}: connection to {self.base_url} failed ({exc})",
                    *self._secrets(),
                ),
                retryable=True,
            ) from None
        return completion_from_chat(response.model_dump())

    def _secrets(self) -> tuple[str | None, ...]:
        return self._api_key, os.environ.get("OPENAI_API_KEY")

    def _status_error(self, exc: Any) -> ProviderError:
        status = exc.status_code
        body = exc.body if isinstance(exc.body, Mapping) else {}
        inner = body.get("error")
        error: Mapping[str, Any] = inner if isinstance(inner, Mapping) else body
        detail = error.get("message") or getattr(exc, "code", None) or str(exc)
        message = scrub(f"openai:{self.model}: HTTP {status}: {detail}", *self._secrets())
        quota = status in (402, 429) and is_quota_error(
            getattr(exc, "code", None),
            getattr(exc, "type", None),
            error.get("code"),
            error.get("type"),
        )
        return status_error(message, status, exc.response.headers, quota=quota)

    def batch_line(self, request: Request, custom_id: str) -> dict[str, Any]:
        """One line of an OpenAI Batch API input file."""
        return {
            "custom_id": custom_id,
            "method": "POST",
            "url": "/v1/chat/completions",
            "body": self.body(request),
        }

    def parse_batch_result(self, line: Mapping[str, Any]) -> Completion | None:
        """The completion in one line of a batch output file (``None`` unless it succeeded)."""
        response = line.get("response") or {}
        if line.get("error") or response.get("status_code") != 200:
            return None
        return completion_from_chat(response["body"])

    async def edit_image(self, request: ImageEditRequest) -> ImageEdit:
        """One image edit (``POST /v1/images/edits``): the image the server sent back, decoded.

        ``quality`` is sent only when the request has one. Errors are those of
        :meth:`generate` (scrubbed, ``retryable`` and ``retry_after`` set); an answer without a
        base64 image is a :class:`ProviderError` that is not retried.
        """
        name = f"openai:{self.model}"
        options: dict[str, Any] = {
            "model": self.model,
            "prompt": request.prompt,
            "size": request.size,
        }
        if request.quality is not None:
            options["quality"] = request.quality
        sdk = _sdk()
        client = self._client()
        try:
            # A file tuple with a name and type: servers check the upload's media type.
            response = await self._call(
                f"the image edit of {self.model} at {self.base_url}",
                client.images.edit,
                image=("view.png", request.image, "image/png"),
                **options,
            )
        except sdk.APIError as exc:  # e.g. a body that is not the JSON of an images response
            raise ProviderError(
                scrub(f"{name}: unusable answer from {self.base_url} ({exc})", *self._secrets())
            ) from None
        data = response.data or []
        b64 = data[0].b64_json if data else None
        if not b64:
            raise ProviderError(f"{name}: the answer holds no base64 image (data[0].b64_json)")
        try:
            image = base64.b64decode(b64, validate=True)
        except (binascii.Error, ValueError):
            raise ProviderError(
                f"{name}: the answer's data[0].b64_json is not valid base64"
            ) from None
        # getattr: an older server (or SDK) may leave out usage, model, size and quality.
        usage = getattr(response, "usage", None)
        return ImageEdit(
            image,
            Usage(_tokens(usage, "input_tokens"), _tokens(usage, "output_tokens")),
            getattr(response, "model", None) or self.model,
            getattr(response, "size", None) or request.size,
            getattr(response, "quality", None) or request.quality,
        )

    async def _call(self, what: str, fn: Any, *args: Any, **kwargs: Any) -> Any:
        sdk = _sdk()
        try:
            return await fn(*args, **kwargs)
        except sdk.APIStatusError as exc:
            raise self._status_error(exc) from None
        except sdk.APIConnectionError as exc:
            raise ProviderError(
                scrub(f"openai: {what} failed ({exc})", *self._secrets()), retryable=True
            ) from None

    async def submit_batch(self, lines: list[dict[str, Any]]) -> str:
        """Upload the batch lines as a file and create a batch on it; the batch's id."""
        client = self._client()
        data = "".join(json.dumps(line, ensure_ascii=False) + "\n" for line in lines).encode(
            "utf-8"
        )
        file = await self._call(
            "uploading a batch file",
            client.files.create,
            file=("cors-batch.jsonl", data),
            purpose="batch",
        )
        batch = await self._call(
            "creating a batch",
            client.batches.create,
            input_file_id=file.id,
            endpoint="/v1/chat/completions",
            completion_window="24h",
        )
        return batch.id

    async def poll_batch(self, batch_id: str) -> tuple[bool, str]:
        """Whether the batch has ended (completed, failed, expired or cancelled), and its status."""
        batch = await self._call("polling a batch", self._client().batches.retrieve, batch_id)
        return batch.status in ("completed", "failed", "expired", "cancelled"), batch.status

    async def batch_results(self, batch_id: str) -> list[dict[str, Any]]:
        """The output lines of an ended batch (none when it produced no output file)."""
        client = self._client()
        batch = await self._call("polling a batch", client.batches.retrieve, batch_id)
        if not batch.output_file_id:
            return []
        content = await self._call(
            "downloading batch results", client.files.content, batch.output_file_id
        )
        return [json.loads(line) for line in content.text.splitlines() if line.strip()]


def _tokens(usage: Any, name: str) -> int:
    value = getattr(usage, name, None)
    return value if isinstance(value, int) else 0


def _part(part: str | Image) -> dict[str, Any]:
    if isinstance(part, str):
        return {"type": "text", "text": part}
    return {
        "type": "image_url",
        "image_url": {"url": f"data:{part.media_type};base64,{part.base64()}"},
    }


def completion_from_chat(body: Mapping[str, Any]) -> Completion:
    """A :class:`Completion` from a chat-completions response body."""
    choices = body.get("choices") or []
    choice = choices[0] if choices else {}
    message = choice.get("message") or {}
    text = message.get("content") or ""
    stop: StopReason = (
        "refusal"
        if message.get("refusal")
        else _STOP.get(choice.get("finish_reason") or "", "other")
    )
    usage = body.get("usage") or {}
    details = usage.get("prompt_tokens_details") or {}
    cached = int(details.get("cached_tokens") or 0)
    return Completion(
        text,
        stop,
        Usage(
            int(usage.get("prompt_tokens") or 0) - cached,
            int(usage.get("completion_tokens") or 0),
            cached,
            0,
        ),
        str(body.get("model") or ""),
    )
