"""The missions of a service: made, observed, shown, deleted, expired and brought back after a
restart — a thin layer over :class:`cors.online.Mission` that adds owners, the journal, the
event channels and the bounds, and no planning of its own.

Every mission belongs to the token that made it (:mod:`cors.serve.auth`); another token is
told it does not exist. Observations of one mission are applied one after another (a lock
per mission); missions share the event loop and the model client. An observation is applied
in memory, journaled with its key and the mission's new state in one transaction, and only
then answered; if anything fails on the way (a model error, the journal) the mission is put
back as it was before and the request fails alone.
"""

from __future__ import annotations

import asyncio
import base64
import binascii
import hashlib
import json
import logging
import secrets
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

from shapely import ops
from shapely.geometry import LineString

from cors.core.ranking import LEN, Ranking, as_ranking
from cors.core.search import Route
from cors.errors import CorsError, JudgeError, MapError, ModelError, RankingError, clip
from cors.judges.reference import ReferenceJudge
from cors.maps.images import media_type
from cors.maps.nav2 import route_feature
from cors.models.errors import ModelConfigError, SpendLimitReached
from cors.online import Mission, MissionError, Position, Seen, Update
from cors.planners.base import Planner, Problem
from cors.planners.direct import edge_drawings
from cors.planners.registry import planner_spec
from cors.serve.backends import Backends
from cors.serve.events import Channel, EventJudge, regions_by_text
from cors.serve.journal import Journal, JournalError, MissionRow
from cors.serve.limits import Limits
from cors.serve.maps import MapStore, ServedMap
from cors.serve.problems import Problem as HTTPProblem
from cors.serve.problems import safe_detail

log = logging.getLogger("cors.serve")

JUDGED = ("cors", "reference")
"""The planners a mission runs as a judge behind the incremental ranking (the rest plan
again on each change)."""


def problem_of(exc: BaseException, *, uses_model: bool) -> HTTPProblem:
    """The HTTP problem for an exception raised while planning or observing."""
    if isinstance(exc, HTTPProblem):
        return exc
    detail = safe_detail(str(exc))
    if isinstance(exc, SpendLimitReached):
        return HTTPProblem(
            503,
            "spend-cap",
            f"the server's spend cap (--max-cost) is reached: {detail}",
            headers={"Retry-After": "3600"},
        )
    if isinstance(exc, ModelConfigError):
        return HTTPProblem(503, "model-config", f"the server's model is not usable: {detail}")
    if isinstance(exc, ModelError):
        return HTTPProblem(502, "model-failed", f"the model request failed: {detail}")
    if isinstance(exc, JudgeError) and uses_model:
        return HTTPProblem(502, "model-failed", f"the model gave no usable answer: {detail}")
    if isinstance(exc, JournalError):
        return HTTPProblem(
            503,
            "journal",
            "the mission journal cannot be written; nothing was applied",
            headers={"Retry-After": "5"},
        )
    if isinstance(exc, CorsError):
        return HTTPProblem(422, "bad-input", detail)
    raise exc


def restricted(ranking: Ranking, regions: Sequence[str]) -> Ranking:
    """``ranking`` with only ``regions`` (and ``len``): the reference for the map of now."""
    keep = set(regions)
    groups = (tuple(i for i in g if i == LEN or i in keep) for g in ranking.groups)
    return Ranking(tuple(g for g in groups if g))


class WithReference:
    """A planner that reads the problem's reference ranking (``oracle``), given the mission's
    ranking restricted to the regions of the map it plans on."""

    def __init__(self, planner: Planner, ranking: Ranking):
        self.planner = planner
        self.ranking = ranking
        self.name = planner.name
        self.uses_model = planner.uses_model
        self.reads_instruction = planner.reads_instruction
        self.needs_reference = True

    async def plan(self, problem: Problem) -> Any:
        reference = restricted(self.ranking, problem.map.region_ids)
        return await self.planner.plan(replace(problem, reference=reference))


def feature(
    served: ServedMap, route: Route | None, properties: Mapping[str, Any]
) -> dict[str, Any]:
    """The route as a Nav2 GeoJSON ``Feature`` (a ``LineString``); a route that starts on an
    edge (a :class:`~cors.online.Position`) starts at the point, along the edge's drawing."""
    tmap = served.map
    if route is None:
        return route_feature(tmap, None, properties)
    places = list(route.places)
    if not isinstance(places[0], Position):
        return route_feature(tmap, places, properties)
    pos: Position = places[0]
    out = route_feature(tmap, places[1:], {**properties, "from": pos.to_json()})
    line = LineString(edge_drawings(tmap)[(pos.u, pos.v)])
    toward_v = places[1] == pos.v
    part = (
        ops.substring(line, pos.offset, line.length)
        if toward_v
        else ops.substring(line, 0.0, pos.offset).reverse()
    )
    head = [list(map(float, xy)) for xy in part.coords] if part.length > 0 else [[pos.x, pos.y]]
    out["geometry"]["coordinates"] = head + out["geometry"]["coordinates"][1:]
    return out


def _at_json(at: Any) -> Any:
    return at.to_json() if isinstance(at, Position) else at


def update_json(served: ServedMap, update: Update) -> dict[str, Any]:
    """An update as the service answers it: :meth:`Update.to_json` and the route as a feature."""
    body = update.to_json()
    body["feature"] = feature(
        served,
        update.route,
        {
            "seq": update.seq,
            "status": body["status"],
            "length": body["length"],
            "ranking": body["ranking"],
        },
    )
    return body


def request_digest(body: Mapping[str, Any]) -> str:
    """What an idempotency key stands for: the observation's canonical JSON."""
    return hashlib.sha256(
        json.dumps(body, sort_keys=True, separators=(",", ":")).encode()
    ).hexdigest()


@dataclass
class Live:
    """A mission that runs: its row data, map, :class:`Mission`, events and lock."""

    id: str
    owner: str
    spec: dict[str, Any]
    served: ServedMap
    mission: Mission
    channel: Channel
    judge: EventJudge | None
    last: dict[str, Any]
    created: float
    touched: float
    lock: asyncio.Lock = field(default_factory=asyncio.Lock)
    lookup: dict[str, list[str]] = field(default_factory=dict)
    journaled_touch: float = 0.0

    def regions_of(self, text: str) -> list[str]:
        found = self.lookup.get(text)
        if found is None:  # a text the mission learnt since (a description, a change)
            self.lookup = regions_by_text(self.mission.region_texts)
            found = self.lookup.get(text, [])
        return found


@dataclass
class Dormant:
    """A journaled mission that cannot run on this server now (its map is not served or has
    changed, or it needs a model the server lacks); ``reason`` says which."""

    row: MissionRow
    reason: str

    @property
    def id(self) -> str:
        return self.row.id

    @property
    def owner(self) -> str:
        return self.row.owner

    @property
    def touched(self) -> float:
        return self.row.touched


class Missions:
    """Every mission of the service, by id, with the maps, backends, journal and bounds."""

    def __init__(
        self,
        maps: MapStore,
        backends: Backends,
        journal: Journal,
        limits: Limits,
        metrics: Any = None,
        *,
        clock: Any = time.time,
    ):
        self.maps = maps
        self.backends = backends
        self.journal = journal
        self.limits = limits
        self.metrics = metrics
        self.clock = clock
        self.live: dict[str, Live | Dormant] = {}
        self._owner_locks: dict[str, asyncio.Lock] = {}

    def __len__(self) -> int:
        return len(self.live)

    # -- building a mission from its request -------------------------------------------------

    def _check_spec(self, spec: Mapping[str, Any]) -> tuple[Any, Ranking | None]:
        """The planner's spec and the request's ranking, refused where they do not fit."""
        name = spec["planner"]
        try:
            pspec = planner_spec(name)
        except ValueError as exc:
            raise HTTPProblem(422, "bad-input", str(exc)) from None
        ranking = None if spec.get("ranking") is None else as_ranking(spec["ranking"])
        if name == "reference":
            needs_ranking = True
        elif pspec.needs_model:
            needs_ranking = False
        else:  # a planner without a model that reads the reference (oracle, or one a package adds)
            needs_ranking = bool(pspec.make().needs_reference)
        if needs_ranking and ranking is None:
            raise HTTPProblem(
                422,
                "needs-ranking",
                f"the {name} planner needs the reference ranking: add "
                '"ranking", e.g. "wet > len > sticker"',
            )
        if ranking is not None and not needs_ranking:
            raise HTTPProblem(
                422,
                "bad-input",
                f'"ranking" is for the reference and oracle planners; the {name} '
                "planner ranks by itself",
            )
        if spec.get("mode", "incremental") != "incremental" and name not in JUDGED:
            raise HTTPProblem(
                422, "bad-input", f'"mode" is for the {" and ".join(JUDGED)} planners, not {name}'
            )
        if pspec.needs_model and self.backends.judge is None:
            raise HTTPProblem(
                422,
                "needs-model",
                f"the {name} planner needs a model, and this server has none: "
                "start cors serve with --model, e.g. --model anthropic:claude-haiku-4-5",
            )
        return pspec, ranking

    def _judge_or_planner(
        self,
        live_ref: list[Live],
        spec: Mapping[str, Any],
        pspec: Any,
        ranking: Ranking | None,
        texts: Mapping[str, str],
        channel: Channel,
    ) -> tuple[EventJudge | None, Planner | None]:
        """The mission's judge (wrapped to publish its verdicts) or its planner."""
        name = spec["planner"]

        def regions_of(text: str) -> list[str]:
            return live_ref[0].regions_of(text) if live_ref else []

        def seq() -> int:
            return live_ref[0].mission.seq + 1 if live_ref else 1

        counted = (
            None
            if self.metrics is None
            else (lambda kind: self.metrics.judgments.labels(kind).inc())
        )
        if name == "cors":
            return EventJudge(self.backends.judge, channel, regions_of, seq, counted), None
        if name == "reference":
            assert ranking is not None
            return EventJudge(
                self._reference(ranking, texts), channel, regions_of, seq, counted
            ), None
        if pspec.needs_model:
            wrapped = EventJudge(self.backends.judge, channel, regions_of, seq, counted)
            return None, pspec.make(wrapped, seed=int(spec.get("seed", 0)))
        planner = pspec.make(seed=int(spec.get("seed", 0)))
        if planner.needs_reference:
            assert ranking is not None
            planner = WithReference(planner, ranking)
        return None, planner

    @staticmethod
    def _reference(ranking: Ranking, texts: Mapping[str, str]) -> ReferenceJudge:
        missing = [r for r in texts if r not in ranking.level]
        if missing:
            raise RankingError(
                f"the ranking {clip(str(ranking), 300)} leaves out region "
                + ", ".join(repr(r) for r in missing[:20])
            )
        return ReferenceJudge(restricted(ranking, list(texts)), texts)

    def _map(self, owner: str, ident: str) -> ServedMap:
        served = self.maps.get(owner, ident)
        if served is None:
            raise HTTPProblem(
                404, "no-map", f"there is no map {clip(ident, 80)}; the maps are listed at /v1/maps"
            )
        return served

    def _new(self, owner: str, req: Mapping[str, Any], mission_id: str = "") -> tuple[Live, Any]:
        served = self._map(owner, req["map"])
        pspec, ranking = self._check_spec(req)
        tmap = served.map
        stray = [r for r in req.get("texts") or {} if r not in tmap.regions]
        if stray:
            raise HTTPProblem(
                422,
                "bad-input",
                f'"texts" names region {clip(stray[0], 40)}, which is not on map {served.id}',
            )
        texts = {
            r: (req.get("texts") or {}).get(r) or reg.text or "" for r, reg in tmap.regions.items()
        }
        spec = {
            "map": served.id,
            "map_owner": served.owner,
            "map_digest": served.digest,
            "planner": req["planner"],
            "mode": req.get("mode", "incremental"),
            "ranking": None if ranking is None else ranking.to_json(),
            "instruction": req.get("instruction", ""),
            "seed": int(req.get("seed", 0)),
            "start": req["start"],
            "goal": req["goal"],
            "texts": dict(req.get("texts") or {}),
        }
        channel = Channel()
        ref: list[Live] = []
        judge, planner = self._judge_or_planner(ref, spec, pspec, ranking, texts, channel)
        mission = Mission(
            tmap,
            req["start"],
            req["goal"],
            spec["instruction"],
            judge=judge,
            planner=planner,
            seed=spec["seed"],
            scratch=spec["mode"] == "scratch",
            describer=self.backends.describer,
            texts=spec["texts"],
            id=mission_id,
        )
        now = self.clock()
        live = Live(mission_id, owner, spec, served, mission, channel, judge, {}, now, now)
        live.lookup = regions_by_text(texts)
        ref.append(live)
        return live, pspec

    # -- the endpoints' work -----------------------------------------------------------------

    def _uses_model(self, spec: Mapping[str, Any]) -> bool:
        try:
            return planner_spec(spec["planner"]).needs_model
        except ValueError:
            return False

    async def plan(self, owner: str, req: Mapping[str, Any]) -> dict[str, Any]:
        """``POST /v1/plan``: one route, planned as a mission's first plan, kept nowhere."""
        try:
            live, _ = self._new(owner, req)
            update = await live.mission.start_plan()
        except Exception as exc:  # noqa: BLE001 - every failure is this request's problem
            raise problem_of(exc, uses_model=self._uses_model(req)) from None
        return {
            "map": live.served.id,
            "planner": req["planner"],
            "update": update_json(live.served, update),
        }

    async def create(self, owner: str, req: Mapping[str, Any]) -> dict[str, Any]:
        """``POST /v1/missions``: a mission and its first plan, journaled before it is answered."""
        lock = self._owner_locks.setdefault(owner, asyncio.Lock())
        async with lock:  # the count and the new mission together
            held = sum(1 for m in self.live.values() if m.owner == owner)
            if held >= self.limits.max_missions:
                raise HTTPProblem(
                    429,
                    "too-many-missions",
                    f"this token holds {held} missions, the most it may (--max-missions); delete "
                    "one "
                    "or let one expire",
                    headers={"Retry-After": "60"},
                )
            mission_id = secrets.token_urlsafe(12)
            try:
                live, _ = self._new(owner, req, mission_id)
                update = await live.mission.start_plan()
                body = self._view_created(live, update)
                live.last = body["update"]
                row = MissionRow(
                    mission_id,
                    owner,
                    live.spec,
                    live.mission.state(),
                    live.last,
                    live.created,
                    live.touched,
                )
                await asyncio.to_thread(self.journal.add_mission, row)
            except Exception as exc:  # noqa: BLE001 - every failure is this request's problem
                raise problem_of(exc, uses_model=self._uses_model(req)) from None
            self.live[mission_id] = live
        live.channel.publish("route", live.last)
        log.info(
            "mission started",
            extra={
                "fields": {"mission": mission_id, "planner": req["planner"], "map": live.served.id}
            },
        )
        return body

    def _view_created(self, live: Live, update: Update) -> dict[str, Any]:
        return {"id": live.id, "links": links(live.id), "update": update_json(live.served, update)}

    async def get(self, owner: str, mission_id: str) -> Live:
        """The live mission ``mission_id`` of ``owner``: 404 for anyone else's or none, 409
        for one that cannot run here now."""
        found = self.live.get(mission_id)
        if found is None or found.owner != owner or self._expired(found):
            raise HTTPProblem(404, "no-mission", f"there is no mission {clip(mission_id, 40)}")
        if isinstance(found, Dormant):
            revived = await self._revive(found.row)
            if isinstance(revived, Dormant):
                raise HTTPProblem(
                    409,
                    "mission-dormant",
                    f"mission {mission_id} cannot run on this server now: {revived.reason}",
                )
            found = revived
        self._touch(found)
        return found

    async def observe(
        self, owner: str, mission_id: str, obs: Mapping[str, Any]
    ) -> tuple[dict[str, Any], bool]:
        """``POST /v1/missions/{id}/observations``: ``(answer, replayed)``. A key seen before
        gives the stored answer; the same key for another observation is a conflict."""
        live = await self.get(owner, mission_id)
        digest = request_digest(obs)
        async with live.lock:
            stored = await asyncio.to_thread(self.journal.observation, mission_id, obs["key"])
            if stored is not None:
                if stored.digest != digest:
                    raise HTTPProblem(
                        409,
                        "key-reused",
                        f"the key {clip(obs['key'], 40)} was used for another "
                        "observation of this mission; give each observation its own key",
                    )
                self._count("replayed")
                return {**stored.answer, "replayed": True}, True
            regions, cleared = self._seen(live, obs)
            before = await asyncio.to_thread(live.mission.state)
            applied = False
            try:
                update = await live.mission.observe(
                    at=_at(obs.get("at")), regions=regions, cleared=cleared
                )
                applied = True
                answer = {
                    "id": live.id,
                    "key": obs["key"],
                    "replayed": False,
                    "update": update_json(live.served, update),
                }
                # the state is read in the worker too (the mission's lock keeps it still meanwhile)
                now = self.clock()
                await asyncio.to_thread(
                    lambda: self.journal.add_observation(
                        live.id, obs["key"], digest, update.seq, answer, live.mission.state(), now
                    )
                )
            except Exception as exc:  # noqa: BLE001 - this observation fails alone
                # Mission.observe refuses bad input before it changes anything; past that (a
                # model error half way, the journal) the mission is put back as it was
                if applied or not isinstance(exc, (MissionError, MapError)):
                    await self._roll_back(live, before)
                self._count("failed")
                raise problem_of(exc, uses_model=self._uses_model(live.spec)) from None
            live.last = answer["update"]
            live.touched = live.journaled_touch = now
        self._count("applied")
        live.channel.publish("route", live.last)
        return answer, False

    def _count(self, outcome: str) -> None:
        if self.metrics is not None:
            self.metrics.observations.labels(outcome).inc()

    def _seen(self, live: Live, obs: Mapping[str, Any]) -> tuple[dict[str, Seen], list[str]]:
        """The observation's regions as :class:`Seen`, images decoded and checked; a
        reference mission's judge learns the new texts first."""
        regions: dict[str, Seen] = {}
        for rid, seen in (obs.get("regions") or {}).items():
            images = []
            for k, text in enumerate(seen.get("images") or []):
                try:
                    data = base64.b64decode(text, validate=True)
                except (binascii.Error, ValueError):
                    raise HTTPProblem(
                        422, "bad-image", f"region {clip(rid, 40)} image {k + 1} is not base64"
                    ) from None
                if media_type(data) is None:
                    raise HTTPProblem(
                        415,
                        "image-type",
                        f"region {clip(rid, 40)} image {k + 1} is not a PNG or "
                        "JPEG image (by its first bytes)",
                    )
                images.append(data)
            if images and not seen.get("text") and self.backends.describer is None:
                raise HTTPProblem(
                    422,
                    "needs-describer",
                    f"region {clip(rid, 40)} has images but no text, and this "
                    "server describes no images: start cors serve with --describer, or send the "
                    "text",
                )
            polygon = seen.get("polygon")
            regions[rid] = Seen(
                text=seen.get("text"),
                images=tuple(images),
                polygon=None if polygon is None else tuple(tuple(p) for p in polygon),
            )
        cleared = list(obs.get("cleared") or [])
        if live.spec["planner"] == "reference" or live.spec.get("ranking") is not None:
            self._learn_reference(live, regions, cleared)
        return regions, cleared

    def _learn_reference(
        self, live: Live, regions: Mapping[str, Seen], cleared: Sequence[str]
    ) -> None:
        """A mission with a reference ranking: new regions must be in it, and they are judged
        by their text (no images)."""
        ranking = Ranking.from_json(live.spec["ranking"])
        unknown = [r for r in regions if r not in ranking.level]
        if unknown:
            raise HTTPProblem(
                422,
                "bad-input",
                f"region {clip(unknown[0], 40)} is not in the mission's ranking "
                f"{clip(str(ranking), 200)}; a {live.spec['planner']} mission knows only its "
                "regions",
            )
        if any(s.images and not s.text for s in regions.values()):
            raise HTTPProblem(
                422,
                "bad-input",
                f"a {live.spec['planner']} mission answers from its ranking by "
                "text: send each region's text, not images",
            )
        if live.judge is None:
            return
        texts = {r: t for r, t in live.mission.region_texts.items() if r not in cleared}
        texts.update({r: s.text.strip() for r, s in regions.items() if s.text and s.text.strip()})
        try:
            live.judge.inner = self._reference(ranking, texts)
        except CorsError as exc:
            raise problem_of(exc, uses_model=False) from None

    async def _roll_back(self, live: Live, state: dict[str, Any]) -> None:
        """Put ``live``'s mission back to ``state`` (an observation failed half way); if even
        that fails, the mission waits dormant and is restored from the journal when next used."""
        live.lookup = {}
        try:
            await self._restore(live, state)
        except Exception as exc:  # noqa: BLE001 - the request fails either way; the mission must not run half-changed
            row = MissionRow(
                live.id, live.owner, live.spec, state, live.last, live.created, live.touched
            )
            self.live[live.id] = Dormant(
                row,
                f"it could not be restored after a failed observation "
                f"({type(exc).__name__}); it is tried again when next used",
            )

    async def _restore(self, live: Live, state: dict[str, Any]) -> Mission:
        spec = live.spec
        pspec, ranking = self._check_spec(spec)
        texts = {r: v["text"] for r, v in state["regions"].items()}
        judge, planner = self._judge_or_planner([live], spec, pspec, ranking, texts, live.channel)
        live.judge = judge
        mission = Mission.restore(
            state, live.served.map, judge=judge, planner=planner, describer=self.backends.describer
        )
        old, live.mission = live.mission, mission
        try:
            await mission.resume()
        except BaseException:
            live.mission = old
            raise
        return mission

    async def delete(self, owner: str, mission_id: str) -> None:
        found = self.live.get(mission_id)
        if found is None or found.owner != owner:
            raise HTTPProblem(404, "no-mission", f"there is no mission {clip(mission_id, 40)}")
        await self._drop(found)

    async def _drop(self, found: Live | Dormant) -> None:
        try:
            await asyncio.to_thread(self.journal.delete_mission, found.id)
        except JournalError as exc:
            raise problem_of(exc, uses_model=False) from None
        self.live.pop(found.id, None)
        if isinstance(found, Live):
            found.channel.publish("deleted", {"id": found.id})
            found.channel.close()

    def owned(self, owner: str) -> list[Live | Dormant]:
        return [m for m in self.live.values() if m.owner == owner and not self._expired(m)]

    # -- idleness ---------------------------------------------------------------------------

    def _expired(self, found: Live | Dormant) -> bool:
        busy = isinstance(found, Live) and (found.channel.subscribers or found.lock.locked())
        return not busy and self.clock() - found.touched > self.limits.idle_seconds

    def _touch(self, live: Live) -> None:
        live.touched = self.clock()

    async def expire(self) -> int:
        """Delete every mission idle longer than ``idle_seconds``; how many."""
        gone = [m for m in list(self.live.values()) if self._expired(m)]
        for m in gone:
            try:
                await self._drop(m)
            except HTTPProblem:
                continue  # the journal is busy or failing: next time
            log.info("mission expired", extra={"fields": {"mission": m.id}})
        # the idle clock of missions still in use survives a restart
        for m in self.live.values():
            if isinstance(m, Live) and m.touched - m.journaled_touch > 60:
                m.journaled_touch = m.touched
                try:
                    await asyncio.to_thread(self.journal.touch, m.id, m.touched)
                except JournalError:
                    pass
        return len(gone)

    # -- a restart ----------------------------------------------------------------------------

    async def resume_all(self) -> tuple[int, int]:
        """Every journaled mission, restored with its ranking and history and planned again
        from where the robot was (no question asked); ``(resumed, dormant)``."""
        resumed = dormant = 0
        for row in self.journal.missions():
            found = await self._revive(row)
            if isinstance(found, Dormant):
                dormant += 1
                log.warning(
                    "mission not resumed",
                    extra={"fields": {"mission": row.id, "reason": found.reason}},
                )
            else:
                resumed += 1
        return resumed, dormant

    async def _revive(self, row: MissionRow) -> Live | Dormant:
        spec = row.spec
        served = self.maps.exact(spec["map_owner"], spec["map"])
        reason = None
        if served is None:
            reason = (
                f"its map {spec['map']!r} is not served "
                f"(give it with --map or PUT /v1/maps/{spec['map']})"
            )
        elif served.digest != spec["map_digest"]:
            reason = f"its map {spec['map']!r} has changed since the mission started"
        elif self._uses_model(spec) and self.backends.judge is None:
            reason = f"its {spec['planner']} planner needs a model: start cors serve with --model"
        if reason is None:
            assert served is not None
            live = Live(
                row.id,
                row.owner,
                spec,
                served,
                None,  # type: ignore[arg-type]  # set by _restore
                Channel(),
                None,
                row.last,
                row.created,
                row.touched,
                journaled_touch=row.touched,
            )
            try:
                await self._restore(live, row.state)
            except Exception as exc:  # noqa: BLE001 - a mission that cannot come back waits, the server goes on
                reason = safe_detail(str(problem_of(exc, uses_model=self._uses_model(spec)).detail))
            else:
                self.live[row.id] = live
                return live
        found = Dormant(row, reason)
        self.live[row.id] = found
        return found


def links(mission_id: str) -> dict[str, str]:
    return {
        "self": f"/v1/missions/{mission_id}",
        "observations": f"/v1/missions/{mission_id}/observations",
        "events": f"/v1/missions/{mission_id}/events",
        "page": f"/missions/{mission_id}",
    }


def _at(at: Any) -> Any:
    """A request's position: a place id, or a point as a tuple (a list is no place id)."""
    return tuple(at) if isinstance(at, list) else at


def view(live: Live) -> dict[str, Any]:
    """``GET /v1/missions/{id}``: the mission now."""
    state = live.mission.state()
    route = live.mission.route
    spec = live.spec
    return {
        "id": live.id,
        "map": spec["map"],
        "planner": spec["planner"],
        "mode": spec["mode"],
        "start": spec["start"],
        "goal": spec["goal"],
        "instruction": spec["instruction"],
        "seed": spec["seed"],
        "seq": state["seq"],
        "position": state["position"],
        "ranking": state["ranking"],
        "route": None if route is None else [_at_json(p) for p in route.places],
        "length": None if route is None else round(route.length, 6),
        "feature": feature(live.served, route, {"seq": state["seq"]}),
        "regions": state["regions"],
        "history": state["history"],
        "last": live.last,
        "created": live.created,
        "touched": live.touched,
        "links": links(live.id),
    }


def summary(found: Live | Dormant) -> dict[str, Any]:
    """One line of ``GET /v1/missions``."""
    if isinstance(found, Dormant):
        spec = found.row.spec
        return {
            "id": found.id,
            "map": spec["map"],
            "planner": spec["planner"],
            "seq": found.row.state.get("seq"),
            "running": False,
            "reason": found.reason,
        }
    return {
        "id": found.id,
        "map": found.spec["map"],
        "planner": found.spec["planner"],
        "seq": found.mission.seq,
        "running": True,
        "links": links(found.id),
    }


__all__ = [
    "Dormant",
    "Live",
    "Missions",
    "WithReference",
    "feature",
    "links",
    "problem_of",
    "restricted",
    "summary",
    "update_json",
    "view",
]
