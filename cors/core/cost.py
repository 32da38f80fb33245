"""Exact lexicographic costs: every edge's cost in whole quanta, a route's cost their sum.

The vector cost of equation 6 of the CoRS paper has one component per level of a ranking.
Here each edge carries integers: its length and its length inside each region, each
rounded to a whole number of :data:`QUANTUM` metres (half to even) once, when the map is
built. A route's cost is the component-wise *sum* of its edges' integers, and routes are
compared by that sum, exactly. Integer sums are associative and monotone under addition
(if a ≤ b then a + c ≤ b + c, component by component and lexicographically), which is what
a label-setting search needs; float sums rounded afterwards are not: three sub-micrometre
parts can round to one quantum in one route and to none in another and so make a search
keep the wrong partial route.

The price is that the integer cost of a crossing split over several edges is the sum of
its rounded parts, which may differ by up to one quantum per edge from the rounded whole
(rare on maps with coordinates in whole millimetres and regions along the axes, where the
parts are whole micrometres). That difference is part of the definition: the cost is
what the search minimises and what :attr:`cors.core.search.Route.cost` reports, and every
search strategy and the tests' oracle use it.
"""

from __future__ import annotations

import numpy as np

QUANTUM = 1e-6
"""The resolution of cost comparison, in metres: each edge's lengths are whole quanta."""


def quanta(metres: np.ndarray) -> np.ndarray:
    """Lengths in metres as whole quanta (int64, rounded half to even like :func:`round`)."""
    return np.rint(np.asarray(metres, dtype=np.float64) / QUANTUM).astype(np.int64)


def key(cost: tuple[float, ...]) -> tuple[int, ...]:
    """A float cost vector in whole quanta (for reporting; the search sums integers)."""
    return tuple(round(c / QUANTUM) for c in cost)


def add(a: tuple[int, ...], b: tuple[int, ...]) -> tuple[int, ...]:
    """Element-wise sum of two cost vectors (``+`` on tuples would concatenate them)."""
    return tuple(x + y for x, y in zip(a, b, strict=True))
