"""The one interface a model backend implements: ``async generate(request) -> Completion``.

A provider sends one request and translates its SDK's errors into
:class:`~cors.models.errors.ProviderError` (with ``retryable`` and ``retry_after`` set). It
does not cache, retry, limit concurrency, time out or count cost: :class:`ModelClient`
does that once, around every provider.

A provider that supports batch files also implements ``batch_line(request, custom_id)``
and ``parse_batch_result(line)`` (see :mod:`cors.models.batch`).
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

from cors.models.types import Completion, Request


@runtime_checkable
class Provider(Protocol):
    """A chat model behind one method. ``provider``/``model``/``base_url`` enter the cache key."""

    provider: str
    model: str
    base_url: str | None

    async def generate(self, request: Request) -> Completion: ...
