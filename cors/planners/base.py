"""The planner interface shared by CoRS and every baseline: a problem in, a result out.

As in OMPL, one interface serves every planner and the benchmark never special-cases a
planner by name: capabilities are declared (``uses_model``, ``reads_instruction``,
``needs_reference``), and the outcome is an explicit status, not a bool.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field, replace
from enum import StrEnum
from typing import Any, ClassVar, Protocol, runtime_checkable

from cors.core.ranking import Ranking
from cors.core.search import Route
from cors.core.sort import Judgment
from cors.errors import MapError, NoRoute
from cors.maps.topological import Place, TopologicalMap


class Status(StrEnum):
    """How a plan ended. A ``str``, so it compares and serialises as its value (``"ok"``).

    ``ok``: the planner's own route. ``fallback_shortest``: the planner's answer was unusable
    (an invalid model route) and the shortest path was taken instead. ``no_route``: the goal
    cannot be reached on the map. ``error``: the problem failed (a model request failed
    after its retries); only the benchmark runner records it, with no route and no metric.
    """

    OK = "ok"
    FALLBACK_SHORTEST = "fallback_shortest"
    NO_ROUTE = "no_route"
    ERROR = "error"


@dataclass(frozen=True)
class Problem:
    """A problem instance ``(G, R, {o_r}, v_s, v_g, ℓ)``: map with regions, endpoints, instruction.

    ``texts`` gives each region's text (what a describer wrote, or the source text); by
    default the texts stored on the map's regions. ``reference`` is the ground-truth
    ranking where one is known (the benchmark's), used only by planners that declare
    ``needs_reference``.
    """

    map: TopologicalMap
    start: Place
    goal: Place
    instruction: str = ""
    texts: Mapping[str, str] | None = None
    reference: Ranking | None = None
    rationale: Mapping[str, str] | None = None
    id: str = ""
    meta: Mapping[str, Any] = field(default_factory=dict)

    def check(self) -> None:
        """Raise :class:`MapError` if the start or goal is not a place on the map."""
        self.map.require_place(self.start, "start")
        self.map.require_place(self.goal, "goal")

    def region_texts(self) -> dict[str, str]:
        """The text of every region; :class:`MapError` naming any region without one."""
        if self.texts is not None:
            missing = [r for r in self.map.region_ids if r not in self.texts]
            texts = {r: self.texts[r] for r in self.map.region_ids if r in self.texts}
        else:
            missing = [r for r, reg in self.map.regions.items() if not reg.text]
            texts = {r: reg.text for r, reg in self.map.regions.items() if reg.text}
        if missing:
            raise MapError(
                [
                    f"region {r!r} has no text; a planner that reads regions needs one"
                    for r in missing
                ],
                self.map.source,
            )
        return texts


@dataclass(frozen=True)
class PlanResult:
    """What a planner returned: the route, the ranking where there is one, and the trace."""

    planner: str
    status: Status
    route: Route | None = None
    ranking: Ranking | None = None
    judgments: tuple[Judgment, ...] = ()
    rounds: int = 0
    calls: int = 0
    fallbacks: int = 0
    seconds: float = 0.0
    upper_bound: bool = False
    usage: Mapping[str, Any] = field(default_factory=dict)
    notes: Mapping[str, Any] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        route = self.route
        return {
            "planner": self.planner,
            "status": str(self.status),
            "route": None if route is None else list(route.places),
            "length": None if route is None else route.length,
            "inside": {} if route is None else dict(route.inside),
            "ranking": None if self.ranking is None else self.ranking.to_json(),
            "judgments": [j.to_json() for j in self.judgments],
            "rounds": self.rounds,
            "calls": self.calls,
            "fallbacks": self.fallbacks,
            "seconds": self.seconds,
            "upper_bound": self.upper_bound,
            "usage": dict(self.usage),
            **({"notes": dict(self.notes)} if self.notes else {}),
        }


def route_or_no_route(find: Callable[[], Route]) -> tuple[Route | None, Status]:
    """``(route, OK)`` from ``find()``, or ``(None, NO_ROUTE)`` when it raises NoRoute."""
    try:
        return find(), Status.OK
    except NoRoute:
        return None, Status.NO_ROUTE


def total_usage(usages: Iterable[Mapping[str, Any]]) -> dict[str, Any]:
    """Tokens and cost summed over model calls (``cost`` is ``None`` if any price is unknown)."""
    total: dict[str, Any] = {"input_tokens": 0, "output_tokens": 0, "cost": 0.0}
    seen = False
    for usage in usages:
        if not usage:
            continue
        seen = True
        total["input_tokens"] += int(usage.get("input_tokens", 0))
        total["output_tokens"] += int(usage.get("output_tokens", 0))
        cost = usage.get("cost", 0.0)
        total["cost"] = None if total["cost"] is None or cost is None else total["cost"] + cost
    return total if seen else {}


@runtime_checkable
class Planner(Protocol):
    """Every planner: ``await planner.plan(problem)`` returns a :class:`PlanResult`.

    ``plan`` raises :class:`MapError` for a problem whose start or goal is not on the map,
    and otherwise always returns: an unreachable goal is status ``no_route``.
    """

    name: str
    uses_model: ClassVar[bool]
    reads_instruction: ClassVar[bool]
    needs_reference: ClassVar[bool]

    async def plan(self, problem: Problem) -> PlanResult: ...


class BasePlanner:
    """What every shipped planner shares: the problem check, the timing, the result's name.

    A subclass sets its capabilities and implements :meth:`_plan`, which returns the
    :class:`PlanResult` without ``planner`` and ``seconds``; :meth:`plan` checks the
    problem first (:class:`MapError` for a start or goal not on the map) and fills them in.
    ``seconds`` is the planner's own time, the model's waits included.
    """

    name: str = ""
    uses_model: ClassVar[bool] = False
    reads_instruction: ClassVar[bool] = False
    needs_reference: ClassVar[bool] = False

    async def plan(self, problem: Problem) -> PlanResult:
        problem.check()
        t0 = time.perf_counter()
        result = await self._plan(problem)
        return replace(result, planner=self.name, seconds=time.perf_counter() - t0)

    async def _plan(self, problem: Problem) -> PlanResult:
        raise NotImplementedError
