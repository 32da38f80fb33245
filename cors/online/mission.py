"""A robot's mission: one map, goal and instruction, a ranking kept up to date, and the route
from wherever the robot is.

:class:`Mission` plans once (:meth:`Mission.start`: every region judged and sorted, as
CoRS does), then takes what the robot sees on the way (:meth:`Mission.observe`): a region
that appears or changes (a text, images for the describer, or a new polygon), a region that
clears, and where the robot is now. With a judge the ranking is updated incrementally
(:mod:`cors.online.reranking`); ``scratch=True`` sorts every region again at each change
instead (to measure what the increments save). With a planner instead of a judge, the
planner plans again on each change. Routes come from :class:`~cors.core.replan.GoalSearch`
(lexicographic A* guided by every place's exact distance to the goal, found once per map), so
a position that is not a place (a point on an edge) plans from both of its edge's ends, and
an update that changes nothing but the position asks nothing.

No web code and no I/O: usable from Python, a ROS node, the service (:mod:`cors.serve`)
or a test. :meth:`Mission.state` is the mission as JSON and :meth:`Mission.restore` takes it
back, so that a mission survives its process.
"""

from __future__ import annotations

import asyncio
import time
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from shapely.geometry import Polygon, mapping, shape

from cors.core.ranking import Ranking
from cors.core.replan import GoalSearch, vector
from cors.core.search import Route
from cors.core.sort import Judgment, commonsense_sort
from cors.errors import CorsError, MapError, NoRoute
from cors.maps import geometry
from cors.maps.topological import Place, Region, TopologicalMap, region_id_problem
from cors.online.position import Position, locate, ways_on
from cors.online.reranking import IncrementalRanking
from cors.planners.base import Planner, Problem, Status


class MissionError(CorsError):
    """An observation or mission that cannot be taken (names what is wrong)."""


@dataclass(frozen=True)
class Seen:
    """What the robot now sees of one region: its text, or images for the describer, and
    for a region not on the map its shape (a polygon, ``[[x, y], ...]``)."""

    text: str | None = None
    images: tuple[bytes, ...] = ()
    polygon: tuple[tuple[float, float], ...] | None = None


@dataclass(frozen=True)
class Update:
    """What an observation (or the first plan) gave: the route from the robot's position,
    the ranking, whether the route changed, and the judgments it asked for."""

    seq: int
    at: Any  # a place id, or a Position
    route: Route | None
    ranking: Ranking | None
    changed: bool
    judgments: tuple[Judgment, ...] = ()
    seconds: float = 0.0
    status: Status = Status.OK
    model_seconds: float = 0.0
    """Of ``seconds``, the time spent waiting for the judge and the describer (the model's
    time, as the mission sees it: its calls, or its cache)."""

    @property
    def calls(self) -> int:
        """Model calls made for this update (0 for answers from a cache or no model)."""
        return sum(j.calls for j in self.judgments)

    def to_json(self) -> dict[str, Any]:
        return {
            "seq": self.seq,
            "at": _at_json(self.at),
            "status": str(self.status),
            "route": None if self.route is None else [_at_json(p) for p in self.route.places],
            "length": None if self.route is None else round(self.route.length, 6),
            "inside": {}
            if self.route is None
            else {r: round(m, 6) for r, m in sorted(self.route.inside.items())},
            "ranking": None if self.ranking is None else self.ranking.to_json(),
            "changed": self.changed,
            "judgments": [j.to_json() for j in self.judgments],
            "calls": self.calls,
            "seconds": round(self.seconds, 6),
            "model_seconds": round(self.model_seconds, 6),
        }


@dataclass
class Mission:
    """One robot's mission on ``map`` from ``start`` to ``goal`` under ``instruction``.

    Give a ``judge`` (CoRS: incremental ranking; ``scratch=True`` re-sorts at each change)
    or a ``planner`` (any :class:`~cors.planners.Planner`, asked again on each change; it
    plans from a place, so a position on an edge plans from the edge's end ahead).
    ``texts`` gives region texts where the map's are missing or stale; ``describer`` (with
    ``async describe(images)``, e.g. an :class:`~cors.judges.llm.LLMJudge`) turns images
    into texts.
    """

    map: TopologicalMap
    start: Place
    goal: Place
    instruction: str = ""
    judge: Any = None
    planner: Planner | None = None
    seed: int = 0
    scratch: bool = False
    describer: Any = None
    texts: Mapping[str, str] | None = None
    id: str = ""
    # state
    position: Any = None
    ranking: Ranking | None = None
    route: Route | None = None
    history: list[dict[str, Any]] = field(default_factory=list)
    seq: int = 0
    _shapes: dict[str, Polygon] = field(default_factory=dict)
    _texts: dict[str, str] = field(default_factory=dict)
    _current: TopologicalMap | None = None
    _incremental: IncrementalRanking | None = None
    _search: GoalSearch | None = None

    def __post_init__(self) -> None:
        if (self.judge is None) == (self.planner is None):
            raise MissionError("a mission needs a judge or a planner (one of them)")
        self.map.require_place(self.start, "start")
        self.map.require_place(self.goal, "goal")
        if self.position is None:
            self.position = self.start
        if not self._shapes:
            self._shapes = {r: reg.shape for r, reg in self.map.regions.items()}
            given = dict(self.texts or {})
            self._texts = {r: given.get(r) or reg.text or "" for r, reg in self.map.regions.items()}

    # -- the map and ranking of now ------------------------------------------------------

    @property
    def region_texts(self) -> dict[str, str]:
        """Each region's text as last observed (what the judge reads), by region id."""
        return {r: self._texts.get(r, "") for r in self._shapes}

    @property
    def current_map(self) -> TopologicalMap:
        """The map with the regions as last observed (new ones added, cleared ones gone)."""
        if self._current is None:
            self._current = self._build_map()
        return self._current

    def _build_map(self) -> TopologicalMap:
        base = self.map.regions
        if set(base) == set(self._shapes) and all(
            base[r].shape is s for r, s in self._shapes.items()
        ):
            return self.map
        regions = [
            Region(
                r,
                s,
                self._texts.get(r) or None,
                base[r].images if r in base else (),
                base[r].meta if r in base else {},
            )
            for r, s in self._shapes.items()
        ]
        return self.map.with_regions(regions)

    # -- planning --------------------------------------------------------------------------

    async def start_plan(self) -> Update:
        """The first plan: every region judged and sorted (or the planner's plan)."""
        t0 = time.perf_counter()
        missing = [r for r, t in self._texts.items() if not t]
        if missing:
            raise MissionError(
                f"region {missing[0]!r} has no text; give texts= or a text on the map"
            )
        judgments: tuple[Judgment, ...] = ()
        waited = 0.0
        if self.judge is not None:
            result = await commonsense_sort(
                self.instruction, self._texts, self.judge, seed=self.seed
            )
            waited = time.perf_counter() - t0
            self._incremental = IncrementalRanking.from_sort(
                result, self._texts, self.instruction, self.judge, seed=self.seed
            )
            self.ranking, judgments = result.ranking, result.judgments
        update = await self._replan(judgments, t0, first=True, model_seconds=waited)
        return update

    async def observe(
        self,
        at: object = None,
        regions: Mapping[str, str | Seen] | None = None,
        cleared: Iterable[str] = (),
    ) -> Update:
        """Take what the robot sees now and plan again from ``at`` (default: where it was).

        ``regions`` maps a region id to its new text or a :class:`Seen`; an id that is not
        on the map is a new region and needs its ``polygon``. ``cleared`` are regions whose
        situation is gone: they leave the ranking and the map, with no question asked.
        Raises :class:`MissionError` (or :class:`~cors.errors.MapError`) naming what is wrong,
        before anything changes.
        """
        if self.seq == 0:
            raise MissionError("the mission has not planned yet: call start_plan() first")
        t0 = time.perf_counter()
        regions = dict(regions or {})
        cleared = list(dict.fromkeys(cleared))
        where = self.position if at is None else locate(self.current_map, at)
        plan = self._check(regions, cleared)
        t_model = time.perf_counter()
        texts = await self._texts_of(plan)
        waited = time.perf_counter() - t_model
        # nothing above may fail after this point has changed state
        self.position = where
        shapes_changed = bool(cleared) or any(p is not None for _, p in plan.values())
        for r in cleared:
            self._shapes.pop(r)
            self._texts.pop(r)
        for r, (_, polygon) in plan.items():
            if polygon is not None:
                self._shapes[r] = polygon
        self._texts.update(texts)
        if shapes_changed:
            self._current = None
        judgments: tuple[Judgment, ...] = ()
        if self.judge is not None:
            t_model = time.perf_counter()
            judgments = await self._rerank(texts, cleared)
            waited += time.perf_counter() - t_model
        changed_any = bool(texts) or shapes_changed
        return await self._replan(
            judgments, t0, first=False, changed_any=changed_any, model_seconds=waited
        )

    def _check(
        self, regions: Mapping[str, str | Seen], cleared: Sequence[str]
    ) -> dict[str, tuple[Seen, Polygon | None]]:
        problems = []
        for r in cleared:
            if r not in self._shapes:
                problems.append(f"cleared region {r!r} is not on the map")
            if r in regions:
                problems.append(f"region {r!r} is both seen and cleared")
        plan: dict[str, tuple[Seen, Polygon | None]] = {}
        for r, seen in regions.items():
            bad = region_id_problem(r)
            if bad:
                problems.append(bad)
                continue
            seen = Seen(text=seen) if isinstance(seen, str) else seen
            if not isinstance(seen, Seen):
                problems.append(
                    f"region {r!r}: expected a text or a Seen, got {type(seen).__name__}"
                )
                continue
            poly = None
            if seen.polygon is not None:
                try:
                    poly = geometry.polygon(seen.polygon)
                except (TypeError, ValueError) as exc:
                    problems.append(f"region {r!r}: polygon must be points [[x, y], ...] ({exc})")
                    continue
                why = geometry.polygon_problem(poly)
                if why:
                    problems.append(f"region {r!r}: {why}")
                    continue
            elif r not in self._shapes:
                problems.append(f"region {r!r} is new: give its polygon")
            if not (seen.text and seen.text.strip()) and not seen.images:
                problems.append(f"region {r!r}: give its text or its images")
            elif seen.images and not seen.text and self.describer is None:
                problems.append(f"region {r!r}: images need a describer (none is set)")
            plan[r] = (seen, poly)
        if problems:
            raise MissionError("; ".join(problems))
        return plan

    async def _texts_of(self, plan: Mapping[str, tuple[Seen, Polygon | None]]) -> dict[str, str]:
        texts = {r: s.text.strip() for r, (s, _) in plan.items() if s.text and s.text.strip()}
        described = [r for r, (s, _) in plan.items() if r not in texts]
        answers = await asyncio.gather(
            *(self.describer.describe(list(plan[r][0].images)) for r in described)
        )
        texts.update({r: str(a.value) for r, a in zip(described, answers, strict=True)})
        return texts

    async def _rerank(
        self, texts: Mapping[str, str], cleared: Sequence[str]
    ) -> tuple[Judgment, ...]:
        assert self._incremental is not None
        if self.scratch:
            if not texts and not cleared:
                return ()
            result = await commonsense_sort(
                self.instruction, self._texts, self.judge, seed=self.seed
            )
            self._incremental = IncrementalRanking.from_sort(
                result, self._texts, self.instruction, self.judge, seed=self.seed
            )
            self.ranking = result.ranking
            return result.judgments
        for r in cleared:
            self._incremental.remove(r)
        judgments = await self._incremental.update(texts)
        self.ranking = self._incremental.ranking
        return judgments

    async def _replan(
        self,
        judgments: tuple[Judgment, ...],
        t0: float,
        *,
        first: bool,
        changed_any: bool = True,
        model_seconds: float = 0.0,
    ) -> Update:
        before = self._remaining()
        if self.planner is not None:
            route, status = await self._plan_with_planner(changed_any or first)
        else:
            tmap = self.current_map
            if self._search is None or self._search.map is not tmap:
                self._search = await asyncio.to_thread(GoalSearch, tmap, self.goal)
            route, status = await asyncio.to_thread(self._route_from, self.position)
        self.route = route
        self.seq += 1
        changed = not first and _places_after(route) != before
        update = Update(
            self.seq,
            self.position,
            route,
            self.ranking,
            changed,
            judgments,
            time.perf_counter() - t0,
            status,
            model_seconds,
        )
        self.history.append(
            {
                "seq": self.seq,
                "at": _at_json(self.position),
                "changed": changed,
                "route": None if route is None else [_at_json(p) for p in route.places],
            }
        )
        return update

    def _route_from(self, at: Any) -> tuple[Route | None, Status]:
        goal_search = self._search
        assert goal_search is not None
        tmap = goal_search.map
        try:
            if isinstance(at, Position):
                ways = ways_on(tmap, at)
                entries = [(w.place, vector(tmap, self.ranking, w.length, w.inside)) for w in ways]
                k, rest = goal_search.route_from(entries, self.ranking)
                way = ways[k]
                inside = dict(rest.inside)
                for r, m in way.inside.items():
                    inside[r] = inside.get(r, 0.0) + m
                return Route(
                    (at, *rest.places), way.length + rest.length, inside, rest.cost
                ), Status.OK
            return goal_search.route(at, self.ranking), Status.OK
        except NoRoute:
            return None, Status.NO_ROUTE

    async def _plan_with_planner(self, again: bool) -> tuple[Route | None, Status]:
        assert self.planner is not None
        at = self.position
        if isinstance(at, Position):
            at = at.v  # a planner plans from a place: the edge's end ahead
        if not again and self.route is not None and at in self.route.places:
            i = self.route.places.index(at)
            from cors.core.search import route_on

            return route_on(self.current_map, self.route.places[i:]), Status.OK
        problem = Problem(
            self.current_map, at, self.goal, self.instruction, texts=dict(self._texts)
        )
        result = await self.planner.plan(problem)
        self.ranking = result.ranking
        return result.route, result.status

    def _remaining(self) -> tuple[Any, ...] | None:
        """The old route's places after the robot's position (None before the first plan)."""
        if self.route is None:
            return None
        places = self.route.places
        at = self.position
        if at in places:
            return tuple(places[places.index(at) + 1 :])
        if isinstance(at, Position):
            for key in (at.v, at.u):
                if key in places:
                    return tuple(places[places.index(key) :])
        return tuple(places[1:])

    # -- persistence -----------------------------------------------------------------------

    def state(self) -> dict[str, Any]:
        """The mission as JSON (no judge, planner or map): what :meth:`restore` needs with them."""
        return {
            "id": self.id,
            "start": self.start,
            "goal": self.goal,
            "instruction": self.instruction,
            "seed": self.seed,
            "scratch": self.scratch,
            "seq": self.seq,
            "position": _at_json(self.position),
            "regions": {
                r: {"text": self._texts.get(r, ""), "polygon": mapping(s)["coordinates"][0]}
                for r, s in self._shapes.items()
            },
            "ranking": None if self.ranking is None else self.ranking.to_json(),
            "incremental": None if self._incremental is None else self._incremental.state(),
            "history": list(self.history),
        }

    @classmethod
    def restore(
        cls,
        state: Mapping[str, Any],
        tmap: TopologicalMap,
        *,
        judge: Any = None,
        planner: Planner | None = None,
        describer: Any = None,
    ) -> Mission:
        """The mission :meth:`state` wrote, on the same map, with its judge or planner."""
        m = cls(
            tmap,
            state["start"],
            state["goal"],
            state["instruction"],
            judge=judge,
            planner=planner,
            seed=int(state["seed"]),
            scratch=bool(state.get("scratch")),
            describer=describer,
            id=str(state.get("id", "")),
        )
        m._shapes = {
            r: shape({"type": "Polygon", "coordinates": [v["polygon"]]})
            for r, v in state["regions"].items()
        }
        m._texts = {r: v["text"] for r, v in state["regions"].items()}
        m.seq = int(state["seq"])
        m.history = list(state.get("history", []))
        m.ranking = None if state.get("ranking") is None else Ranking.from_json(state["ranking"])
        if state.get("incremental") is not None and judge is not None:
            m._incremental = IncrementalRanking.from_state(state["incremental"], judge)
        m.position = _at_from_json(m.current_map, state["position"])
        return m

    async def resume(self) -> Route | None:
        """After :meth:`restore`: the route from where the robot was, planned again with no
        question asked (the ranking is the one restored)."""
        if self.judge is not None:
            self._search = await asyncio.to_thread(GoalSearch, self.current_map, self.goal)
            self.route, _ = await asyncio.to_thread(self._route_from, self.position)
        elif self.seq:
            self.route, _ = await self._plan_with_planner(True)
        return self.route


def _places_after(route: Route | None) -> tuple[Any, ...] | None:
    return None if route is None else tuple(route.places[1:])


def _at_json(at: Any) -> Any:
    return at.to_json() if isinstance(at, Position) else at


def _at_from_json(tmap: TopologicalMap, data: Any) -> Any:
    if isinstance(data, Mapping) and "x" in data:
        return locate(tmap, (data["x"], data["y"]))
    if not tmap.has_place(data):
        raise MapError(f"the restored position {data!r} is not a place on the map", tmap.source)
    return data


__all__ = ["Mission", "MissionError", "Seen", "Update"]
