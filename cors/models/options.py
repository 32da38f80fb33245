"""The model settings of a run, and the one client they open: what ``--model``, ``--cache``,
``--max-cost`` and the other model options of ``cors bench run`` and ``cors plan`` mean.

API keys are not settings: the SDKs read them from the environment, and they never enter
what :meth:`ModelOptions.provenance` stores.
"""

from __future__ import annotations

import os
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from cors.models.client import ModelClient, RetryPolicy
from cors.models.errors import ModelConfigError
from cors.models.spec import make_model
from cors.models.spend import SpendCap
from cors.models.types import Settings


def default_cache_path() -> Path:
    """Where model answers are cached unless a run says otherwise: shared by every run, so
    that a second run of the same calls costs nothing (``$CORS_CACHE``, else the user cache)."""
    if os.environ.get("CORS_CACHE"):
        return Path(os.environ["CORS_CACHE"])
    base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")
    return base / "cors" / "models.sqlite"


@dataclass(frozen=True)
class ModelOptions:
    """The model settings of a run (everything but secrets)."""

    model: str | None = None
    base_url: str | None = None
    max_tokens_field: str | None = None
    cache: str | None = None
    max_connections: int = 8
    max_requests_per_minute: float | None = None
    max_cost: float | None = None
    timeout: float = 120.0
    max_tokens: int = 1024
    temperature: float | None = None
    thinking: int | None = None
    both_orders: bool = False
    dry_run: bool = False
    defer: bool = False
    seed: int = 0
    retry_delay: float = 1.0

    def provenance(self) -> dict[str, Any]:
        """What a run stores of these settings: all but the run's mode and the cache path."""
        return {k: v for k, v in asdict(self).items() if k not in ("dry_run", "defer", "cache")}

    def settings(self) -> Settings:
        """The sampling settings of every request; :class:`ModelConfigError` naming a bad one."""
        try:
            return Settings(
                max_tokens=self.max_tokens,
                temperature=self.temperature,
                thinking_budget=self.thinking,
            )
        except ValueError as exc:
            raise ModelConfigError(str(exc)) from None

    def spend_cap(self) -> SpendCap | None:
        """``--max-cost`` as one :class:`SpendCap` (``None`` without one); a bad amount is a
        :class:`ModelConfigError` naming it."""
        return None if self.max_cost is None else SpendCap(self.max_cost)

    def open_client(
        self,
        spend: SpendCap | None = None,
        *,
        base_url: str | None = None,
        model: str | None = None,
    ) -> ModelClient:
        """The :class:`ModelClient` of these settings: its cache (created where missing),
        limits, retries and ``spend`` cap. ``model`` and ``base_url`` replace the options'
        own (a describer's)."""
        spec = model or self.model
        if not spec:
            raise ModelConfigError(
                "no model given: add --model, e.g. --model anthropic:claude-haiku-4-5"
            )
        provider_options: dict[str, Any] = {"base_url": base_url or self.base_url}
        if self.max_tokens_field:
            provider_options["max_tokens_field"] = self.max_tokens_field
        cache = self.cache or str(default_cache_path())
        Path(cache).parent.mkdir(parents=True, exist_ok=True)
        return make_model(
            spec,
            provider_options=provider_options,
            cache=cache,
            max_connections=self.max_connections,
            max_requests_per_minute=self.max_requests_per_minute,
            timeout=self.timeout,
            spend_cap=spend,
            dry_run=self.dry_run,
            defer=self.defer,
            retry=RetryPolicy(base_delay=self.retry_delay),
        )


__all__ = ["ModelOptions", "default_cache_path"]
