"""Exact lexicographic costs: lengths quantised to integer micrometres.

The vector cost of equation 6 of the CoRS paper is compared component by component.
Compared as floats, two routes whose region components differ only by round-off (a region
crossed along edges whose float lengths were computed in a different order) would be
ordered by that round-off, and the higher component would wrongly decide the route.
Every length is therefore turned into an integer number of :data:`QUANTUM` metres once,
when the map is built; sums of integers are exact, so equal lengths stay equal.
"""

from __future__ import annotations

from typing import NewType

QUANTUM = 1e-6
"""Metres per cost unit. Lengths closer than half a micrometre per edge compare equal."""

Cost = NewType("Cost", tuple)
"""A vector cost: a tuple of non-negative ints, one per level of a ranking."""


def quantise(metres: float) -> int:
    """The length ``metres`` in integer cost units (rounded to the nearest unit)."""
    return round(metres / QUANTUM)


def add(a: tuple[int, ...], b: tuple[int, ...]) -> tuple[int, ...]:
    """Element-wise sum of two cost vectors (``+`` on tuples would concatenate them)."""
    return tuple(x + y for x, y in zip(a, b, strict=True))


def zero(n: int) -> tuple[int, ...]:
    """The zero cost vector with ``n`` components."""
    return (0,) * n
