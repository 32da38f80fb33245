"""CoRS online: model calls per changed region, update overhead and replanning time.

    python benchmarks/online_speed.py [--changes 50] [--places 10000,100000] [--pairs 10] [--seed 0]

Three figures, printed as JSON lines (figures, not assertions: timing belongs here):

1. **Calls.** A mission over 20 regions whose judge answers from one total preorder (a
   scripted judge of this script: each region's text names its class, so the answers are
   consistent; it is no model). For ``--changes`` random changes of one region's class, the
   calls of the incremental update (:class:`cors.online.reranking.IncrementalRanking`) beside
   the calls of a sort from scratch, and the bound ``1 + ceil(log2(g + 1))`` for the ``g`` tie
   groups on the changed region's side of ``len``.
2. **Update overhead** on a grid of the first ``--places`` size (default 10⁴ places, 20
   regions): :meth:`Mission.observe` with one changed region and a new position on an edge,
   the judge answering at once, so the time is the library's own (re-ranking bookkeeping,
   the map's regions, the search of every place's cost to the goal and the route). p50/p99.
3. **Replanning** on every ``--places`` size (:class:`cors.core.replan.GoalSearch`): once per
   map and goal, every place's distance to the goal, and the first route (which builds the
   map's per-edge cost tables, once per map); then, per replan, the route from a random place
   under a 3-level and a 21-level ranking (lexicographic A* guided by that distance, or the
   level search past A*'s budget). Median and worst over ``--pairs`` starts.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import math
import random
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from scale import grid, rankings  # noqa: E402  (the scale benchmark's grid, side by side)

from cors import TopologicalMap  # noqa: E402
from cors.core.replan import GoalSearch  # noqa: E402
from cors.core.sort import commonsense_sort  # noqa: E402
from cors.judges.base import Verdict  # noqa: E402
from cors.online.mission import Mission, Seen  # noqa: E402
from cors.online.reranking import max_calls  # noqa: E402

CLASSES = range(-4, 5)  # below 0: worth a detour; above: crossed (0 is never drawn)


class PreorderJudge:
    """This script's scripted judge (not a model): a text ``"c<k> ..."`` is class ``k``;
    lower classes are avoided more, negative ones are worth a detour."""

    is_reference = False
    name = "scripted preorder (benchmark)"

    def __init__(self) -> None:
        self.calls = 0

    @staticmethod
    def cls(text: str) -> int:
        return int(text.split()[0][1:])

    async def worth_detour(self, instruction: str, text: str) -> Verdict:
        self.calls += 1
        return Verdict("detour" if self.cls(text) < 0 else "cross", "scripted")

    async def compare(self, instruction: str, a: str, b: str) -> Verdict:
        self.calls += 1
        ca, cb = self.cls(a), self.cls(b)
        return Verdict("a" if ca < cb else "b" if cb < ca else "tie", "scripted")


def texts_for(rng: random.Random, n: int) -> dict[str, str]:
    return {f"r{i}": f"c{rng.choice([c for c in CLASSES if c])} situation {i}" for i in range(n)}


def groups_on_side(texts: dict[str, str], region: str, cls: int) -> int:
    side = {
        PreorderJudge.cls(t)
        for r, t in texts.items()
        if r != region and (PreorderJudge.cls(t) < 0) == (cls < 0)
    }
    return len(side)


async def calls_figures(changes: int, seed: int, side: int = 30) -> dict:
    rng = random.Random(seed)
    places, edges, regions = grid(side, seed)
    texts = texts_for(rng, len(regions))
    tmap = TopologicalMap(places, edges, regions)
    judge = PreorderJudge()
    mission = Mission(tmap, 0, side * side - 1, "Carry the tray.", judge=judge, texts=texts)
    await mission.start_plan()
    incremental, scratch, bounds, over = [], [], [], 0
    for k in range(changes):
        region = f"r{rng.randrange(len(regions))}"
        cls = rng.choice([c for c in CLASSES if c])
        bound = max_calls(groups_on_side(texts, region, cls))
        texts[region] = f"c{cls} changed {k}"
        before = judge.calls
        await mission.observe(regions={region: Seen(text=texts[region])})
        used = judge.calls - before
        fresh = PreorderJudge()
        await commonsense_sort("Carry the tray.", texts, fresh, seed=seed)
        incremental.append(used)
        scratch.append(fresh.calls)
        bounds.append(bound)
        over += used > bound
    return {
        "figure": "calls per changed region (20 regions, scripted preorder judge)",
        "changes": changes,
        "incremental_mean": round(statistics.mean(incremental), 2),
        "incremental_max": max(incremental),
        "bound_max": max(bounds),
        "over_bound": over,
        "scratch_mean": round(statistics.mean(scratch), 2),
        "scratch_min": min(scratch),
    }


async def overhead_figures(places: int, changes: int, seed: int) -> dict:
    side = math.isqrt(places)
    rng = random.Random(seed + 1)
    pts, edges, regions = grid(side, seed)
    texts = texts_for(rng, len(regions))
    tmap = TopologicalMap(pts, edges, regions)
    mission = Mission(
        tmap, 0, side * side - 1, "Carry the tray.", judge=PreorderJudge(), texts=texts
    )
    await mission.start_plan()
    times = []
    for k in range(changes):
        region = f"r{rng.randrange(len(regions))}"
        texts[region] = f"c{rng.choice([c for c in CLASSES if c])} changed {k}"
        x, y = rng.uniform(0, side - 1), float(rng.randrange(side))
        t0 = time.perf_counter()
        await mission.observe(at=(x, y), regions={region: Seen(text=texts[region])})
        times.append(time.perf_counter() - t0)
    times.sort()
    return {
        "figure": "update overhead (observe, judge answering at once)",
        "places": side * side,
        "updates": changes,
        "p50_ms": round(1000 * statistics.median(times), 1),
        "p99_ms": round(1000 * times[min(len(times) - 1, math.ceil(0.99 * len(times)) - 1)], 1),
    }


def replan_figures(places: int, seed: int, pairs: int = 10) -> list[dict]:
    side = math.isqrt(places)
    pts, edges, regions = grid(side, seed)
    tmap = TopologicalMap(pts, edges, regions)
    tmap.arrays.arcs  # noqa: B018  (made once per map, as the mission's first plan does)
    rng = random.Random(seed + 2)
    goal = side * side - 1
    t0 = time.perf_counter()
    goal_search = GoalSearch(tmap, goal)
    once = time.perf_counter() - t0
    t0 = time.perf_counter()
    goal_search.route(0, rankings()["3 levels"])  # the first route builds per-edge tables
    first = time.perf_counter() - t0
    out = []
    for name, ranking in rankings().items():
        times = []
        for _ in range(pairs):
            start = rng.randrange(side * side - 1)
            t0 = time.perf_counter()
            goal_search.route(start, ranking)
            times.append(time.perf_counter() - t0)
        out.append(
            {
                "figure": "replanning (GoalSearch)",
                "places": side * side,
                "ranking": name,
                "goal_distances_ms": round(1000 * once, 1),
                "first_route_ms": round(1000 * first, 1),
                "route_p50_ms": round(1000 * statistics.median(times), 1),
                "route_max_ms": round(1000 * max(times), 1),
            }
        )
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--changes", type=int, default=50)
    parser.add_argument("--places", default="10000,100000")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--pairs", type=int, default=10, help="starts per size and ranking")
    args = parser.parse_args()
    sizes = [int(s) for s in args.places.split(",")]
    print(json.dumps(asyncio.run(calls_figures(args.changes, args.seed))), flush=True)
    print(json.dumps(asyncio.run(overhead_figures(sizes[0], args.changes, args.seed))), flush=True)
    for n in sizes:
        for line in replan_figures(n, args.seed, args.pairs):
            print(json.dumps(line), flush=True)


if __name__ == "__main__":
    main()
