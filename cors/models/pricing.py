"""Prices per million tokens, by model, and the cost of a call's usage.

The table holds list prices in USD at the time of writing; pass ``prices=`` to a client to
override or extend it (a local server is free: ``{"my-model": Price(0, 0)}``). A model with
no price has cost ``None``: it is reported as unknown, never as zero.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from cors.models.types import Usage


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
    table = {**PRICES, **(prices or {})}
    if model in table:
        return table[model]
    matches = [name for name in table if model.startswith(name)]
    return table[max(matches, key=len)] if matches else None


def with_cost(usage: Usage, price: Price | None) -> Usage:
    """``usage`` with its cost filled in from ``price`` (``None`` without a price)."""
    return Usage(
        usage.input_tokens,
        usage.output_tokens,
        usage.cache_read_tokens,
        usage.cache_write_tokens,
        None if price is None else price.cost(usage),
    )
