"""Planners: CoRS and the baselines, behind one interface (:class:`Planner`), by name in
one registry (:mod:`cors.planners.registry`)."""

from __future__ import annotations

from cors.planners.absolute import AbsoluteScoring
from cors.planners.base import BasePlanner, Planner, PlanResult, Problem, Status
from cors.planners.candidates import CandidateSelection
from cors.planners.classical import FixedRanking, OracleRanking, ShortestPath, UniformCaution
from cors.planners.cors import CoRS, ReferenceCoRS
from cors.planners.direct import DirectPlanning
from cors.planners.registry import REGISTRY, PlannerSpec, make_planner, planner_names, register

__all__ = [
    "REGISTRY",
    "AbsoluteScoring",
    "BasePlanner",
    "CandidateSelection",
    "CoRS",
    "DirectPlanning",
    "FixedRanking",
    "OracleRanking",
    "PlanResult",
    "Planner",
    "PlannerSpec",
    "Problem",
    "ReferenceCoRS",
    "ShortestPath",
    "Status",
    "UniformCaution",
    "make_planner",
    "planner_names",
    "register",
]
