"""Model specs: ``"anthropic:claude-haiku-4-5"`` or ``"openai:gpt-4o-mini"`` into a provider or
client."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from cors.models.base import Provider
from cors.models.client import ModelClient
from cors.models.errors import ModelConfigError


def _anthropic(model: str, **options: Any) -> Provider:
    from cors.models.anthropic_backend import AnthropicProvider

    return AnthropicProvider(model, **options)


def _openai(model: str, **options: Any) -> Provider:
    from cors.models.openai_backend import OpenAIProvider

    return OpenAIProvider(model, **options)


BACKENDS: dict[str, Callable[..., Provider]] = {"anthropic": _anthropic, "openai": _openai}
"""Backends by the prefix of a spec. Each imports its SDK only when used."""

_OPTIONS = {
    "anthropic": {"api_key", "base_url", "http_client"},
    "openai": {"api_key", "base_url", "max_tokens_field", "http_client"},
}


def parse_model_spec(spec: str, **options: Any) -> Provider:
    """The provider a spec ``backend:model`` names, e.g. ``anthropic:claude-haiku-4-5``.

    ``options`` go to the backend (``api_key``, ``base_url``; for ``openai`` also
    ``max_tokens_field``). Raises :class:`ModelConfigError` naming what is wrong.
    """
    if not isinstance(spec, str) or ":" not in spec:
        raise ModelConfigError(
            f"model spec {spec!r} must be 'backend:model', e.g. 'anthropic:claude-haiku-4-5' "
            f"(backends: {', '.join(BACKENDS)})"
        )
    backend, _, model = spec.partition(":")
    backend, model = backend.strip().lower(), model.strip()
    if backend not in BACKENDS:
        raise ModelConfigError(
            f"unknown model backend {backend!r} in {spec!r}; choose one of: {', '.join(BACKENDS)}"
        )
    if not model:
        raise ModelConfigError(f"model spec {spec!r} names no model after '{backend}:'")
    unknown = sorted(set(options) - _OPTIONS[backend])
    if unknown:
        raise ModelConfigError(
            f"the {backend} backend takes no option {', '.join(unknown)}; "
            f"it takes {', '.join(sorted(_OPTIONS[backend]))}"
        )
    return BACKENDS[backend](model, **{k: v for k, v in options.items() if v is not None})


def make_model(
    spec: str, *, provider_options: dict[str, Any] | None = None, **client_options: Any
) -> ModelClient:
    """A :class:`ModelClient` around the provider of ``spec`` (cache, retries, cost: see it)."""
    return ModelClient(parse_model_spec(spec, **(provider_options or {})), **client_options)
