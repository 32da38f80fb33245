"""The benchmark's shared definitions of crossing and detour (docs/benchmark.md)."""

from __future__ import annotations

from cors.core.search import Route

EPS = 1e-3
"""Metres: a route crosses a region with more than this inside it, and detours when longer
than the shortest by more than this."""
DETOUR_MIN_RATIO = 0.10
DETOUR_MIN_METRES = 2.0


def crossed(route: Route) -> frozenset[str]:
    """The regions with more than :data:`EPS` metres of ``route`` inside them."""
    return frozenset(r for r, m in route.inside.items() if m > EPS)


def is_detour(route_length: float, shortest_length: float) -> bool:
    """Whether a route of ``route_length`` is longer than the shortest by more than EPS."""
    return route_length > shortest_length + EPS
