"""Planners: CoRS and the baselines, behind one interface (:class:`Planner`)."""

from __future__ import annotations

from collections.abc import Callable

from cors.planners.base import Planner, PlanResult, Problem, Status
from cors.planners.classical import FixedRanking, OracleRanking, ShortestPath, UniformCaution
from cors.planners.cors import CoRS, ReferenceCoRS

PLANNERS: dict[str, tuple[Callable[[], Planner], str]] = {
    "shortest": (ShortestPath, "Shortest path: length alone"),
    "uniform": (UniformCaution, "Uniform caution: every region one level above len, no text read"),
    "oracle": (OracleRanking, "Oracle ranking: the reference order, every region above len"),
    "reference": (ReferenceCoRS, "CoRS with the reference judge (upper bound: ground-truth answers)"),
}
"""Planners that need nothing but the problem, by name."""


def make_planner(name: str) -> Planner:
    """A planner from :data:`PLANNERS` by name; ``ValueError`` listing the names otherwise."""
    try:
        factory, _ = PLANNERS[name]
    except KeyError:
        raise ValueError(
            f"unknown planner {name!r}; choose one of: {', '.join(PLANNERS)}"
        ) from None
    return factory()


__all__ = [
    "PLANNERS",
    "CoRS",
    "FixedRanking",
    "OracleRanking",
    "PlanResult",
    "Planner",
    "Problem",
    "ReferenceCoRS",
    "ShortestPath",
    "Status",
    "UniformCaution",
    "make_planner",
]
