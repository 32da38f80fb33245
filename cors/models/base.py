"""The one interface a model backend implements: ``async generate(request) -> Completion``.

A provider sends one request and translates its SDK's errors into
:class:`~cors.models.errors.ProviderError` (with ``retryable`` and ``retry_after`` set). It
does not cache, retry, limit concurrency, time out or count cost: :class:`ModelClient`
does that once, around every provider.

A provider that supports batch files also implements ``batch_line(request, custom_id)``
and ``parse_batch_result(line)`` (see :mod:`cors.models.batch`). A provider that can edit
images also implements :class:`ImageEditor` (``async edit_image(request) -> ImageEdit``);
:meth:`ModelClient.edit_image <cors.models.client.ModelClient.edit_image>` wraps it with
the same retries, limits, spend cap and cost as ``generate``.
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

from cors.models.types import Completion, ImageEdit, ImageEditRequest, Request


@runtime_checkable
class Provider(Protocol):
    """A chat model behind one method. ``provider``/``model``/``base_url`` enter the cache key."""

    provider: str
    model: str

    @property
    def base_url(self) -> str | None:
        """Where requests go; read-only here, so a backend that always has one may say ``str``."""
        ...

    async def generate(self, request: Request) -> Completion: ...


@runtime_checkable
class ImageEditor(Protocol):
    """An optional second capability of a provider: one image edit behind one method.

    Like ``generate``, ``edit_image`` sends one request and raises
    :class:`~cors.models.errors.ProviderError` (``retryable``, ``retry_after`` set, secrets
    scrubbed); it does not retry, limit, time out or price: the client does.
    """

    provider: str
    model: str

    @property
    def base_url(self) -> str | None:
        """Where requests go; read-only here, so a backend that always has one may say ``str``."""
        ...

    async def edit_image(self, request: ImageEditRequest) -> ImageEdit: ...
