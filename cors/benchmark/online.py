"""The online track of the benchmark: a situation that changes while the robot drives.

The paper's benchmark judges every region once, before the robot moves. This track starts a
mission (:class:`cors.online.Mission`) with one situation and changes it on the way, when
the robot first reaches a place from which a camera sees the region (the simulator's
cameras and visibility, :mod:`cors.benchmark.sight`) or the trigger place the track names,
and scores the route the robot drove. Three variants, made from
the scenarios of a problem set (docs/online.md):

* **change** — two scenarios whose regions lie on the same rectangles and whose situations
  differ (v2's scenarios 1 and 2, in both orders): the first one's situation at the start,
  the second's once seen;
* **appears** — each region of a scenario with no closed edge: the scenario without it at
  the start, the whole scenario once seen (``appears-ladder``);
* **clears** — the same regions: the whole scenario at the start, the region gone once seen
  (``clears-ladder``).

The endpoint pairs are the first scenario's; the instructions are its coarse and base
phrasings (the detailed one names the situation of the start). The **trigger** is the first
place of the start's reference route from which a camera sees a changed region (the start
if none does). The **reference** is the start's reference route up to the trigger, then the final
situation's reference route from there (:func:`cors.core.search.search` on the reference
rankings); a robot whose own first route sees the change elsewhere is held to its own route
up to that place, then the final reference route from it (:func:`reference_from`), so that
a tie between equally good first routes never counts against it. Behaviour match, critical
violation and over-conservatism are those of :mod:`cors.benchmark.metrics`, on the driven
route against the reference, with the final situation's regions; a detour is a route longer
than the shortest one.
"""

from __future__ import annotations

import time
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from cors.benchmark.metrics import judge_record, rate
from cors.benchmark.problems import ProblemSet
from cors.benchmark.scenarios import Scenario
from cors.benchmark.sight import Sight
from cors.benchmark.spec import crossed, is_detour
from cors.core.ranking import LEN, Ranking
from cors.core.search import Route, route_on, search
from cors.errors import CorsError
from cors.judges.reference import ReferenceJudge
from cors.maps.geometry import rect
from cors.maps.topological import Place, Region, TopologicalMap
from cors.online.mission import Mission, Seen
from cors.planners.registry import make_planner

VARIANTS = ("change", "appears", "clears")
"""The kinds of change; a problem's variant is ``change``, ``appears-REGION`` or
``clears-REGION``."""

ROWS = {
    "cors-online": "CoRS online (incremental)",
    "cors-scratch": "CoRS re-planned from scratch",
    "cors-offline": "CoRS offline (ignores changes)",
    "shortest": "Shortest path",
    "uniform": "Uniform caution",
}
"""The track's rows: CoRS three ways with one judge, and the model-free planners (which plan
again when the map's regions change)."""


class OnlineTrackError(CorsError):
    """The online track cannot be made from this problem set, or a row is unknown."""


@dataclass(frozen=True)
class RegionSet:
    """The regions on the map at one moment: id → (rectangle, text), and their ranking."""

    regions: Mapping[str, tuple[tuple[float, float, float, float], str]]
    ranking: Ranking | None
    critical: frozenset[str] = frozenset()


@dataclass(frozen=True)
class OnlineProblem:
    """One problem of the track: a mission from ``start`` to ``goal`` whose regions are
    ``initial`` until the robot sees ``changed``, then ``final``."""

    id: str
    env: str
    variant: str
    scenarios: tuple[str, ...]
    pair: int
    start: Place
    goal: Place
    level: str
    phrasing: int
    instruction: str
    base: TopologicalMap
    initial: RegionSet
    final: RegionSet
    initial_map: TopologicalMap
    final_map: TopologicalMap
    changed: frozenset[str]
    seeing: frozenset[Place]
    trigger: Place
    reference_route: Route
    shortest_length: float

    def observation(self) -> dict[str, Any]:
        """What the robot sees at the trigger: ``observe`` keyword arguments."""
        regions = {
            r: Seen(text=text, polygon=_corners(box) if r not in self.initial.regions else None)
            for r, (box, text) in self.final.regions.items()
            if r in self.changed
        }
        cleared = [r for r in self.changed if r not in self.final.regions]
        return {"regions": regions, "cleared": cleared}


def _corners(box: tuple[float, float, float, float]) -> tuple[tuple[float, float], ...]:
    x0, y0, x1, y1 = box
    return ((x0, y0), (x1, y0), (x1, y1), (x0, y1))


def situation_map(base: TopologicalMap, situation: RegionSet) -> TopologicalMap:
    """``base`` with the situation's regions."""
    return base.with_regions(
        Region(r, rect(*box), text) for r, (box, text) in situation.regions.items()
    )


def _situation(scn: Scenario, rename: Mapping[str, str] | None = None) -> RegionSet:
    rename = rename or {}
    regions = {rename.get(r, r): (reg.rect, scn.texts[r]) for r, reg in scn.regions.items()}
    groups = tuple(tuple(rename.get(r, r) for r in g) for g in scn.reference.groups)
    return RegionSet(regions, Ranking(groups), frozenset(rename.get(r, r) for r in scn.critical))


def _same_rects(a: Scenario, b: Scenario) -> dict[str, str] | None:
    """b's region ids renamed to a's where every region lies on the same rectangle."""
    by_rect = {reg.rect: r for r, reg in a.regions.items()}
    if len(by_rect) != len(a.regions) or {reg.rect for reg in b.regions.values()} != set(by_rect):
        return None
    return {r: by_rect[reg.rect] for r, reg in b.regions.items()}


def _group(scn: Scenario) -> int:
    """Scenarios of one group share their endpoint pairs (``pairs_with``)."""
    return scn.pairs_with or scn.number


def variants_of(scenarios: Sequence[Scenario]) -> list[tuple[str, Scenario, RegionSet, RegionSet]]:
    """Every (variant, first scenario, situation at the start, final situation) of an
    environment's scenarios."""
    out = []
    for a in scenarios:
        for b in scenarios:
            if a is b or a.blocked or b.blocked or _group(a) != _group(b):
                continue
            rename = _same_rects(a, b)
            if rename is None or all(a.texts[rename[r]] == b.texts[r] for r in b.regions):
                continue
            out.append(("change", a, _situation(a), _situation(b, rename)))
    for s in scenarios:
        if s.blocked:
            continue
        whole = _situation(s)
        for r in s.regions:
            out.append((f"appears-{r}", s, _without(whole, r), whole))
            out.append((f"clears-{r}", s, whole, _without(whole, r)))
    return out


def _without(sit: RegionSet, region: str) -> RegionSet:
    """``sit`` with ``region`` gone: out of the map, the ranking and the critical set."""
    assert sit.ranking is not None
    groups = tuple(g for g in (tuple(r for r in g if r != region) for g in sit.ranking.groups) if g)
    regions = {r: v for r, v in sit.regions.items() if r != region}
    ranking = Ranking(groups) if regions else None
    return RegionSet(regions, ranking, sit.critical - {region})


def _route(tmap: TopologicalMap, start: Place, goal: Place, ranking: Ranking | None) -> Route:
    return search(
        tmap, start, goal, ranking if ranking is not None and ranking.groups != ((LEN,),) else None
    )


def changed_regions(initial: RegionSet, final: RegionSet) -> frozenset[str]:
    """The regions whose rectangle or text differs between the two situations."""
    return frozenset(
        r
        for r in set(initial.regions) | set(final.regions)
        if initial.regions.get(r) != final.regions.get(r)
    )


def _changed_boxes(initial: RegionSet, final: RegionSet, changed: Iterable[str]):
    return [(final.regions.get(r) or initial.regions[r])[0] for r in changed]


def make_problem(
    env_id: str,
    variant: str,
    first: Scenario,
    initial: RegionSet,
    final: RegionSet,
    maps: tuple[TopologicalMap, TopologicalMap, TopologicalMap],
    pair: int,
    instruction: Any,
    seeing: frozenset[Place],
) -> OnlineProblem:
    """One problem of the track (see the module's docstring for the trigger and reference);
    ``maps`` are the map without regions, with the initial and with the final situation;
    ``seeing`` the places from which a camera sees a changed region."""
    base, initial_map, final_map = maps
    start, goal = first.pairs[pair]
    changed = changed_regions(initial, final)
    before = _route(initial_map, start, goal, initial.ranking)
    trigger = next((p for p in before.places if p in seeing), start)
    i = before.places.index(trigger)
    after = _route(final_map, trigger, goal, final.ranking)
    reference = route_on(final_map, (*before.places[:i], *after.places))
    names = {p: base.name(p) or str(p) for p in base.places}
    return OnlineProblem(
        id=f"{first.env}/online/s{first.number}-{variant}/p{pair:02d}/{instruction.key}",
        env=env_id,
        variant=variant,
        scenarios=(first.id,),
        pair=pair,
        start=start,
        goal=goal,
        level=instruction.level,
        phrasing=instruction.phrasing,
        instruction=instruction.render({**names, "goal": names[goal]}),
        base=base,
        initial=initial,
        final=final,
        initial_map=initial_map,
        final_map=final_map,
        changed=changed,
        seeing=seeing,
        trigger=trigger,
        reference_route=reference,
        shortest_length=search(base, start, goal).length,
    )


def online_problems(
    problem_set: ProblemSet, envs: Sequence[str] | None = None
) -> list[OnlineProblem]:
    """The track's problems for ``problem_set`` (all environments, or ``envs``)."""
    known = {n for name, env in problem_set.environments.items() for n in (name, env.id)}
    unknown = [e for e in envs or () if e not in known]
    if unknown:
        raise OnlineTrackError(
            f"no environment {unknown[0]!r}; environments: "
            + ", ".join(env.id for env in problem_set.environments.values())
        )
    out = []
    for env_name, env in problem_set.environments.items():
        if envs and env_name not in envs and env.id not in envs:
            continue
        base = env.map.with_regions([])
        sight = Sight(env.floorplan, env.id)
        for variant, first, initial, final in variants_of(env.scenarios):
            maps = (base, situation_map(base, initial), situation_map(base, final))
            boxes = _changed_boxes(initial, final, changed_regions(initial, final))
            seeing = frozenset().union(*(sight.places_seeing(b) for b in boxes))
            phrasings = [i for i in first.instructions if i.level != "detailed"]
            for pair in range(len(first.pairs)):
                for instruction in phrasings:
                    out.append(
                        make_problem(
                            env.id, variant, first, initial, final, maps, pair, instruction, seeing
                        )
                    )
    if not out:
        raise OnlineTrackError(
            "no scenario of this problem set makes an online problem "
            "(a change needs two scenarios on the same rectangles)"
        )
    return out


def reference_judge(problem: OnlineProblem) -> ReferenceJudge:
    """The reference judge over both situations' texts (the upper bound). Where one
    situation is the other with a region more (appears, clears), the larger one's ranking;
    where they share no text (a change), one ranking of both, their groups merged on
    ``len``."""
    first, last = problem.initial, problem.final
    items = {(r, t) for r, (_, t) in first.regions.items()}
    later = {(r, t) for r, (_, t) in last.regions.items()}
    if items <= later or later <= items:
        sit = last if items <= later else first
        assert sit.ranking is not None
        return ReferenceJudge(sit.ranking, {r: t for r, (_, t) in sit.regions.items()})
    if {t for _, t in items} & {t for _, t in later}:
        raise OnlineTrackError(f"{problem.id}: the two situations share a text but not a ranking")
    above: list[tuple[str, ...]] = []
    below: list[tuple[str, ...]] = []
    texts = {}
    for when, sit in (("initial", first), ("final", last)):
        assert sit.ranking is not None
        k = sit.ranking.len_level
        above += [tuple(f"{when}:{r}" for r in g) for g in sit.ranking.groups[:k]]
        below += [tuple(f"{when}:{r}" for r in g) for g in sit.ranking.groups[k + 1 :]]
        texts.update({f"{when}:{r}": t for r, (_, t) in sit.regions.items()})
    return ReferenceJudge(Ranking((*above, (LEN,), *below)), texts)


async def drive(
    problem: OnlineProblem, row: str, judge: Any = None, seed: int = 0
) -> dict[str, Any]:
    """One row's mission on one problem: the record of the route driven.

    The robot drives its first plan until it reaches the trigger or a place from which it
    sees a changed region; there the mission observes the change and the robot drives the
    new route (CoRS offline drives on, blind to it)."""
    if row not in ROWS:
        raise OnlineTrackError(f"unknown online row {row!r}; choose from {', '.join(ROWS)}")
    tmap = problem.initial_map
    texts = {r: t for r, (_, t) in problem.initial.regions.items()}
    if row.startswith("cors-"):
        judge = judge if judge is not None else reference_judge(problem)
        mission = Mission(
            tmap,
            problem.start,
            problem.goal,
            problem.instruction,
            judge=judge,
            seed=seed,
            texts=texts,
            scratch=row == "cors-scratch",
        )
    else:
        mission = Mission(
            tmap,
            problem.start,
            problem.goal,
            problem.instruction,
            planner=make_planner(row),
            seed=seed,
            texts=texts,
        )
    first = await mission.start_plan()
    if first.route is None:
        return _record(problem, row, judge, first, None, None, None, None)
    places = first.route.places
    seen = next(
        (i for i, p in enumerate(places) if p == problem.trigger or p in problem.seeing), None
    )
    if seen is None or row == "cors-offline":
        return _record(problem, row, judge, first, None, list(places), seen, None)
    t0 = time.perf_counter()
    update = await mission.observe(at=places[seen], **problem.observation())
    seconds = time.perf_counter() - t0
    rest = None if update.route is None else list(places[:seen]) + list(update.route.places)
    return _record(problem, row, judge, first, update, rest, seen, seconds)


def reference_from(problem: OnlineProblem, prefix: Sequence[Place] | None) -> Route:
    """The reference for a robot that saw the change at the end of ``prefix`` (its route so
    far): that prefix, then the final situation's reference route; for a robot that never
    saw it, the problem's own reference (through the trigger)."""
    if not prefix:
        return problem.reference_route
    final_map = problem.final_map
    after = _route(final_map, prefix[-1], problem.goal, problem.final.ranking)
    return route_on(final_map, (*prefix[:-1], *after.places))


def _record(problem, row, judge, first, update, driven, seen, seconds) -> dict[str, Any]:
    final_map = problem.final_map
    prefix = None if seen is None else first.route.places[: seen + 1]
    ref = reference_from(problem, prefix)
    ref_detour = is_detour(ref.length, problem.shortest_length)
    got = None if driven is None else route_on(final_map, driven)
    outcome = judge_record(
        crossed=None if got is None else crossed(got),
        detour=None if got is None else is_detour(got.length, problem.shortest_length),
        ref_crossed=crossed(ref),
        ref_detour=ref_detour,
        critical=problem.final.critical,
        detour_right=ref_detour,
    )
    upper = row.startswith("cors-") and bool(getattr(judge, "is_reference", False))
    return {
        "id": problem.id,
        "env": problem.env,
        "variant": problem.variant,
        "pair": problem.pair,
        "level": problem.level,
        "phrasing": problem.phrasing,
        "row": row,
        "label": ROWS[row] + (", reference judge (upper bound)" if upper else ""),
        "upper_bound": upper,
        "trigger": problem.trigger,
        "sees_at": None if prefix is None else prefix[-1],
        "observed": update is not None,
        "route": None if driven is None else list(driven),
        "reference_route": list(ref.places),
        "outcome": outcome.to_json(),
        "questions_start": len(first.judgments),
        "calls_start": first.calls,
        "questions_update": None if update is None else len(update.judgments),
        "calls_update": None if update is None else update.calls,
        "update_seconds": None if seconds is None else round(seconds, 6),
    }


async def run_track(
    problems: Sequence[OnlineProblem],
    rows: Sequence[str] = tuple(ROWS),
    *,
    judge: Any = None,
    seed: int = 0,
    progress: Any = None,
) -> list[dict[str, Any]]:
    """Every row on every problem, one record each, in order (``judge``: the CoRS rows'
    judge, the reference judge of each problem by default; ``progress(done, total)``)."""
    unknown = [r for r in rows if r not in ROWS]
    if unknown:
        raise OnlineTrackError(f"unknown online row {unknown[0]!r}; choose from {', '.join(ROWS)}")
    out = []
    total = len(problems) * len(rows)
    for problem in problems:
        for row in rows:
            out.append(await drive(problem, row, judge, seed))
            if progress is not None:
                progress(len(out), total)
    return out


def table(records: Sequence[Mapping[str, Any]]) -> list[dict[str, Any]]:
    """Table I of the track: per row, BM, CV, OC (in %), questions and calls per update, and
    the median update time."""
    rows = []
    for row in ROWS:
        mine = [r for r in records if r["row"] == row]
        if not mine:
            continue
        updates = [r for r in mine if r["questions_update"] is not None]

        def pct(key: str, mine: list[Mapping[str, Any]] = mine) -> float | None:
            x = rate(r["outcome"][key] for r in mine)
            return None if x is None else round(100 * x, 1)

        secs = sorted(r["update_seconds"] for r in updates)
        rows.append(
            {
                "row": row,
                "label": mine[0]["label"],
                "problems": len(mine),
                "behavior_match": pct("behavior_match"),
                "critical_violation": pct("critical_violation"),
                "over_conservatism": pct("over_conservatism"),
                "updates": len(updates),
                "questions_per_update": round(
                    sum(r["questions_update"] for r in updates) / len(updates), 2
                )
                if updates
                else None,
                "calls_per_update": round(sum(r["calls_update"] for r in updates) / len(updates), 2)
                if updates
                else None,
                "update_ms_p50": round(1000 * secs[len(secs) // 2], 2) if secs else None,
            }
        )
    return rows


def table_markdown(rows: Sequence[Mapping[str, Any]]) -> str:
    """The track's Table I as Markdown."""

    def cell(x: Any) -> str:
        return "–" if x is None else str(x)

    head = (
        "| planner | problems | BM ↑ | CV ↓ | OC ↓ | questions / update | calls / update "
        "| update ms (p50) |\n|---|---|---|---|---|---|---|---|\n"
    )
    return head + "".join(
        f"| {r['label']} | {r['problems']} | {cell(r['behavior_match'])} | "
        f"{cell(r['critical_violation'])} | {cell(r['over_conservatism'])} | "
        f"{cell(r['questions_per_update'])} | {cell(r['calls_per_update'])} | "
        f"{cell(r['update_ms_p50'])} |\n"
        for r in rows
    )


__all__ = [
    "ROWS",
    "VARIANTS",
    "OnlineProblem",
    "OnlineTrackError",
    "RegionSet",
    "drive",
    "make_problem",
    "online_problems",
    "reference_from",
    "reference_judge",
    "run_track",
    "changed_regions",
    "situation_map",
    "table",
    "table_markdown",
    "variants_of",
]
