"""Prices per million tokens, by model, and the cost of a call's usage; prices per image.

The tables hold list prices in USD at the time of writing; pass ``prices=`` (chat models) or
``image_prices=`` (image-edit models) to a client to override or extend them (a local server
is free: ``{"my-model": Price(0, 0)}``). A model with no price has cost ``None``: it is
reported as unknown, never as zero.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import TypeVar

from cors.models.types import Usage

_P = TypeVar("_P")


@dataclass(frozen=True)
class Price:
    """USD per million tokens: input, output, cache reads and cache writes."""

    input: float
    output: float
    cache_read: float | None = None
    cache_write: float | None = None

    def cost(self, usage: Usage) -> float:
        read = self.input if self.cache_read is None else self.cache_read
        write = self.input if self.cache_write is None else self.cache_write
        return (
            usage.input_tokens * self.input
            + usage.output_tokens * self.output
            + usage.cache_read_tokens * read
            + usage.cache_write_tokens * write
        ) / 1_000_000


PRICES: Mapping[str, Price] = {
    "claude-haiku-4-5": Price(1.0, 5.0, 0.10, 1.25),
    "claude-sonnet-4-5": Price(3.0, 15.0, 0.30, 3.75),
    "claude-opus-4-5": Price(5.0, 25.0, 0.50, 6.25),
    "gpt-4o": Price(2.5, 10.0, 1.25),
    "gpt-4o-mini": Price(0.15, 0.60, 0.075),
    "gpt-4.1-mini": Price(0.40, 1.60, 0.10),
}
"""List prices by model name (a dated model id such as ``claude-haiku-4-5-20251001`` is
looked up by its longest listed prefix)."""


def price_for(model: str, prices: Mapping[str, Price] | None = None) -> Price | None:
    """The price of ``model``: an exact entry, else the longest listed prefix, else ``None``."""
    return _lookup(model, {**PRICES, **(prices or {})})


def with_cost(usage: Usage, price: Price | None) -> Usage:
    """``usage`` with its cost filled in from ``price`` (``None`` without a price)."""
    return Usage(
        usage.input_tokens,
        usage.output_tokens,
        usage.cache_read_tokens,
        usage.cache_write_tokens,
        None if price is None else price.cost(usage),
    )


@dataclass(frozen=True)
class ImagePrice:
    """USD per edited image by ``(quality, size)``, plus USD per million input tokens.

    Image models are billed per output image, by quality and size, and for the tokens of
    what they are sent (the image and the prompt). A quality or size the list does not name
    — ``None`` or ``"auto"``, where the model chooses — is priced at the most the list
    charges for the other, so an estimate errs high rather than low.
    """

    per_image: Mapping[tuple[str, str], float]
    input: float = 0.0
    """USD per million input tokens (the image-token rate: the prompt's text costs less)."""

    def __post_init__(self) -> None:
        if not self.per_image:
            raise ValueError("an image price needs at least one (quality, size) entry")

    def image(self, quality: str | None, size: str | None) -> float:
        """The price of one output image of ``quality`` and ``size`` (the highest that fits)."""
        qualities = {q for q, _ in self.per_image}
        sizes = {s for _, s in self.per_image}
        return max(
            usd
            for (q, s), usd in self.per_image.items()
            if (quality not in qualities or q == quality) and (size not in sizes or s == size)
        )

    def cost(self, quality: str | None, size: str | None, input_tokens: int) -> float:
        """One edit's cost: its image at ``quality`` and ``size``, and its input tokens."""
        return self.image(quality, size) + input_tokens * self.input / 1_000_000


def _gpt_image(input: float, **by_quality: tuple[float, float]) -> ImagePrice:
    """OpenAI's list shape: by quality, the 1024x1024 price and the 1024x1536 / 1536x1024 one."""
    per_image = {}
    for quality, (square, oblong) in by_quality.items():
        per_image[quality, "1024x1024"] = square
        per_image[quality, "1024x1536"] = per_image[quality, "1536x1024"] = oblong
    return ImagePrice(per_image, input)


IMAGE_PRICES: Mapping[str, ImagePrice] = {
    "gpt-image-1": _gpt_image(10.0, low=(0.011, 0.016), medium=(0.042, 0.063), high=(0.167, 0.25)),
    "gpt-image-1-mini": _gpt_image(
        2.5, low=(0.005, 0.006), medium=(0.011, 0.015), high=(0.036, 0.052)
    ),
}
"""List prices of image-edit models by name (looked up as :data:`PRICES` is): OpenAI's
published per-image prices and image-input token rate at the time of writing. A price
that has changed since is passed to the client as ``image_prices=``."""


def image_price_for(
    model: str, prices: Mapping[str, ImagePrice] | None = None
) -> ImagePrice | None:
    """The image price of ``model``: exact, else the longest listed prefix, else ``None``."""
    return _lookup(model, {**IMAGE_PRICES, **(prices or {})})


def with_image_cost(
    usage: Usage, price: ImagePrice | None, quality: str | None, size: str | None
) -> Usage:
    """``usage`` of one image edit with its cost filled in (``None`` without a price)."""
    cost = None if price is None else price.cost(quality, size, usage.input_tokens)
    return Usage(
        usage.input_tokens,
        usage.output_tokens,
        usage.cache_read_tokens,
        usage.cache_write_tokens,
        cost,
    )


def _lookup(model: str, table: Mapping[str, _P]) -> _P | None:
    # A dated model id (claude-haiku-4-5-20251001) is found by its longest listed prefix.
    if model in table:
        return table[model]
    matches = [name for name in table if model.startswith(name)]
    return table[max(matches, key=len)] if matches else None
