"""The values that cross the model interface: messages, settings, requests, responses, usage,
and the request and result of an image edit.

Every value is a frozen dataclass, so a request can be hashed into a cache key and a
response stored as JSON without pickles.
"""

from __future__ import annotations

import base64
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Literal

StopReason = Literal["end", "max_tokens", "refusal", "other", "dry_run"]
"""Why a model stopped: ``end`` (a complete answer), ``max_tokens`` (truncated),
``refusal`` (the model declined), ``other`` (anything else a provider reports) and
``dry_run`` (nothing was sent)."""


@dataclass(frozen=True)
class Image:
    """An image in a message: encoded bytes (PNG by default) and their media type."""

    data: bytes
    media_type: str = "image/png"

    def __post_init__(self) -> None:
        if not isinstance(self.data, bytes) or not self.data:
            raise TypeError("Image.data must be non-empty bytes (e.g. a PNG file's contents)")

    def base64(self) -> str:
        return base64.b64encode(self.data).decode("ascii")

    def __repr__(self) -> str:  # the bytes would flood logs
        return f"Image({self.media_type}, {len(self.data)} bytes)"


Part = str | Image


@dataclass(frozen=True)
class Message:
    """One chat turn: ``role`` (``user`` or ``assistant``) and its parts, text or images."""

    role: Literal["user", "assistant"]
    content: tuple[Part, ...]

    def __post_init__(self) -> None:
        if self.role not in ("user", "assistant"):
            raise ValueError(f"message role must be 'user' or 'assistant', got {self.role!r}")
        content = (self.content,) if isinstance(self.content, (str, Image)) else tuple(self.content)
        for part in content:
            if not isinstance(part, (str, Image)):
                raise TypeError(
                    f"a message part must be text or an Image, got {type(part).__name__}"
                )
        object.__setattr__(self, "content", content)

    @classmethod
    def user(cls, *parts: Part) -> Message:
        return cls("user", parts)

    @property
    def text(self) -> str:
        return "\n".join(p for p in self.content if isinstance(p, str))


@dataclass(frozen=True)
class Settings:
    """Generation settings. Every field is part of the cache key.

    ``temperature`` ``None`` leaves the provider's default (some models accept no other);
    ``thinking_budget`` ``None`` turns extended thinking off.
    """

    max_tokens: int = 1024
    temperature: float | None = None
    thinking_budget: int | None = None

    def __post_init__(self) -> None:
        if (
            isinstance(self.max_tokens, bool)
            or not isinstance(self.max_tokens, int)
            or self.max_tokens < 1
        ):
            raise ValueError(f"max_tokens must be a positive integer, got {self.max_tokens!r}")
        if self.temperature is not None and not (0.0 <= float(self.temperature) <= 2.0):
            raise ValueError(f"temperature must be between 0 and 2, got {self.temperature!r}")
        if self.thinking_budget is not None and (
            not isinstance(self.thinking_budget, int) or self.thinking_budget < 1
        ):
            raise ValueError(
                f"thinking_budget must be a positive integer, got {self.thinking_budget!r}"
            )

    def to_json(self) -> dict[str, Any]:
        return {
            "max_tokens": self.max_tokens,
            # float() so that 0 and 0.0 give the same cache key
            "temperature": None if self.temperature is None else float(self.temperature),
            "thinking_budget": self.thinking_budget,
        }


@dataclass(frozen=True)
class Request:
    """What is asked of a model: a system text, messages, an optional answer schema.

    ``schema`` is the JSON schema of the answer; the model is asked to answer in it
    (structured output) and the reply is parsed and validated against it.
    ``prompt_version`` names the prompt set that wrote the request; it enters the cache
    key so that a changed prompt is never answered from an old cache entry.
    """

    messages: tuple[Message, ...]
    system: str = ""
    schema: Mapping[str, Any] | None = None
    schema_name: str = "answer"
    settings: Settings = field(default_factory=Settings)
    prompt_version: str = ""

    def __post_init__(self) -> None:
        messages = tuple(self.messages)
        if not messages:
            raise ValueError("a request needs at least one message")
        object.__setattr__(self, "messages", messages)

    def to_json(self) -> dict[str, Any]:
        """The whole request as JSON, images included (base64): the input of the cache key."""
        return {
            "system": self.system,
            "messages": [
                {
                    "role": m.role,
                    "content": [
                        {"text": p}
                        if isinstance(p, str)
                        else {"image": p.base64(), "media_type": p.media_type}
                        for p in m.content
                    ],
                }
                for m in self.messages
            ],
            "schema": None if self.schema is None else dict(self.schema),
            "schema_name": self.schema_name,
            "settings": self.settings.to_json(),
            "prompt_version": self.prompt_version,
        }


@dataclass(frozen=True)
class Usage:
    """Tokens a call used and what they cost (``cost`` in USD; ``None`` when no price is known)."""

    input_tokens: int = 0
    output_tokens: int = 0
    cache_read_tokens: int = 0
    cache_write_tokens: int = 0
    cost: float | None = 0.0

    def __add__(self, other: Usage) -> Usage:
        cost = None if self.cost is None or other.cost is None else self.cost + other.cost
        return Usage(
            self.input_tokens + other.input_tokens,
            self.output_tokens + other.output_tokens,
            self.cache_read_tokens + other.cache_read_tokens,
            self.cache_write_tokens + other.cache_write_tokens,
            cost,
        )

    def to_json(self) -> dict[str, Any]:
        return {
            "input_tokens": self.input_tokens,
            "output_tokens": self.output_tokens,
            "cache_read_tokens": self.cache_read_tokens,
            "cache_write_tokens": self.cache_write_tokens,
            "cost": self.cost,
        }

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> Usage:
        return cls(
            int(data.get("input_tokens", 0)),
            int(data.get("output_tokens", 0)),
            int(data.get("cache_read_tokens", 0)),
            int(data.get("cache_write_tokens", 0)),
            data.get("cost"),
        )


@dataclass(frozen=True)
class Completion:
    """What a provider returns for one call: the text, why it stopped, the tokens it used."""

    text: str
    stop_reason: StopReason
    usage: Usage = field(default_factory=Usage)
    model: str = ""

    def to_json(self) -> dict[str, Any]:
        return {
            "text": self.text,
            "stop_reason": self.stop_reason,
            "usage": self.usage.to_json(),
            "model": self.model,
        }

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> Completion:
        return cls(
            str(data["text"]),
            data["stop_reason"],
            Usage.from_json(data["usage"]),
            str(data.get("model", "")),
        )


@dataclass(frozen=True)
class Response:
    """A completion as the caller sees it, after caching, retries and accounting.

    ``answer`` is the parsed and validated JSON answer when the request had a schema and
    the text fits it; otherwise ``None`` with ``parse_error`` saying why. ``calls`` is 1
    when a request was sent (0 on a cache hit or a dry run), more when unusable answers
    were asked again; ``attempts`` counts every HTTP attempt, retries included; ``latency``
    is wall seconds including retries. ``rejected`` says why each answer that was asked
    again was not usable (those answers were paid for and never cached).
    """

    text: str
    stop_reason: StopReason
    usage: Usage
    latency: float = 0.0
    answer: Any = None
    parse_error: str | None = None
    cached: bool = False
    calls: int = 0
    attempts: int = 0
    model: str = ""
    key: str = ""
    rejected: tuple[str, ...] = ()

    @property
    def ok(self) -> bool:
        """A complete answer that parsed (or any complete text, without a schema)."""
        return self.stop_reason == "end" and self.parse_error is None and bool(self.text)


@dataclass(frozen=True)
class ImageEditRequest:
    """What is asked of an image-edit model: one PNG image, the instruction, size and quality.

    The model is the client's (``openai:gpt-image-1``), as for a chat :class:`Request`.
    ``size`` is as the image API takes it (``1024x1024``); ``quality`` (``low``, ``medium``,
    ``high``) is sent only when given, else the model picks its default.
    """

    image: bytes
    prompt: str
    size: str = "1024x1024"
    quality: str | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.image, bytes) or not self.image:
            raise TypeError("ImageEditRequest.image must be non-empty bytes (a PNG file)")
        if not isinstance(self.prompt, str) or not self.prompt.strip():
            raise ValueError("an image edit needs a prompt; it is empty")
        if not isinstance(self.size, str) or not self.size:
            raise ValueError(f"an image edit needs a size such as '1024x1024', got {self.size!r}")

    def __repr__(self) -> str:  # the bytes would flood logs, a long prompt nearly so
        prompt = self.prompt if len(self.prompt) <= 40 else self.prompt[:40] + "…"
        return (
            f"ImageEditRequest({len(self.image)} bytes, prompt={prompt!r}, size={self.size!r}, "
            f"quality={self.quality!r})"
        )


@dataclass(frozen=True)
class ImageEdit:
    """What an image edit returns: the image bytes, their usage and cost, and what made them.

    ``image`` is what the server sent (PNG unless it ignores the format: a caller that keeps
    images checks them). ``model``, ``size`` and ``quality`` are as the server reports them,
    else as asked; the cost is priced by the reported size and quality.
    """

    image: bytes
    usage: Usage = field(default_factory=Usage)
    model: str = ""
    size: str | None = None
    quality: str | None = None

    def __repr__(self) -> str:  # the bytes would flood logs
        return (
            f"ImageEdit({len(self.image)} bytes, model={self.model!r}, size={self.size!r}, "
            f"quality={self.quality!r}, usage={self.usage!r})"
        )
