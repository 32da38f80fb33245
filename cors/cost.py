"""Exact lexicographic comparison of vector costs in the face of float round-off.

The vector cost of equation 6 of the CoRS paper is compared component by component. A
region crossed along three edges of a straight aisle and the same region crossed along one
edge of the same length give float sums that differ in the last bits; compared as floats,
that round-off would order the two routes at the higher level and hide the lower levels
that should decide. Rounding each edge's length to an integer unit does not help either:
the rounded parts of a split crossing need not add up to the rounded whole.

So costs are summed as floats along the route, and compared by :func:`key`: every
component rounded to an integer number of :data:`QUANTUM` metres. Float round-off (about
1e-15 m on benchmark-sized maps) is nine orders of magnitude below the quantum, so two
sums that are equal in exact arithmetic get the same key — except in the vanishing case
where the exact value lies within round-off of a half-quantum boundary. Rounding is
monotone, so a cheaper route never gets a dearer key, which is what the search needs.
"""

from __future__ import annotations

QUANTUM = 1e-6
"""The resolution of cost comparison, in metres: costs closer than this may compare equal."""


def key(cost: tuple[float, ...]) -> tuple[int, ...]:
    """The comparison key of a float cost vector: each component in whole quanta."""
    return tuple(round(c / QUANTUM) for c in cost)


def add(a: tuple[float, ...], b: tuple[float, ...]) -> tuple[float, ...]:
    """Element-wise sum of two cost vectors (``+`` on tuples would concatenate them)."""
    return tuple(x + y for x, y in zip(a, b, strict=True))
