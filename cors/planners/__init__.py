"""Planners: CoRS and the baselines, behind one interface (:class:`Planner`)."""

from __future__ import annotations

from collections.abc import Callable

from cors.planners.absolute import AbsoluteScoring
from cors.planners.base import Planner, PlanResult, Problem, Status
from cors.planners.candidates import CandidateSelection
from cors.planners.classical import FixedRanking, OracleRanking, ShortestPath, UniformCaution
from cors.planners.cors import CoRS, ReferenceCoRS
from cors.planners.direct import DirectPlanning

PLANNERS: dict[str, tuple[Callable[[], Planner], str]] = {
    "shortest": (ShortestPath, "Shortest path: length alone"),
    "uniform": (UniformCaution, "Uniform caution: every region one level above len, no text read"),
    "oracle": (OracleRanking, "Oracle ranking: the reference order, every region above len"),
    "reference": (ReferenceCoRS, "CoRS with the reference judge (upper bound: ground-truth answers)"),
}
"""Planners that need nothing but the problem, by name. The model-driven ones (CoRS with an
LLM judge, AbsoluteScoring, DirectPlanning, CandidateSelection) take a judge and are built
by the caller."""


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
    "AbsoluteScoring",
    "CandidateSelection",
    "DirectPlanning",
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
