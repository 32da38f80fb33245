"""The model-driven planners under scripted answers that are wrong, inconsistent and adversarial.

Every answer here is scripted by the tests (never a model's). Whatever the answers, every
planner's route must exist on the map and run from the start to the goal whenever any route
does; Absolute scoring's route must be the cheapest by brute force over all simple paths.
"""

from __future__ import annotations

import asyncio
import json
import math
import random
from pathlib import Path
from typing import Any

import networkx as nx
import pytest
from hypothesis import HealthCheck, event, example, given, settings
from hypothesis import strategies as st
from shapely.geometry import box

from cors import load_map, search
from cors.errors import NoRoute
from cors.judges.llm import LLMJudge
from cors.maps.topological import Region, TopologicalMap
from cors.models import Completion, ModelClient, Request
from cors.models.testing import ScriptedProvider
from cors.planners import AbsoluteScoring, CandidateSelection, CoRS, DirectPlanning, Problem
from cors.planners.absolute import scaled_search, score_factor
from cors.planners.candidates import candidate_routes, hausdorff, simple_path
from cors.planners.direct import neutral_names
from tests.strategies import small_maps

CORRIDOR = Path(__file__).resolve().parents[2] / "examples" / "corridor.yaml"


def run(coro):
    return asyncio.run(coro)


# -- random maps ----------------------------------------------------------------------------------------


@st.composite
def maps(draw) -> TopologicalMap:
    w, h = draw(st.integers(2, 3)), draw(st.integers(2, 3))
    places = {f"p{i}{j}": (4.0 * i, 4.0 * j) for i in range(w) for j in range(h)}
    edges = [(f"p{i}{j}", f"p{i + 1}{j}") for i in range(w - 1) for j in range(h)]
    edges += [(f"p{i}{j}", f"p{i}{j + 1}") for i in range(w) for j in range(h - 1)]
    edges += [
        (f"p{i}{j}", f"p{i + 1}{j + 1}")
        for i in range(w - 1)
        for j in range(h - 1)
        if draw(st.booleans())
    ]
    keep = [e for e in edges if draw(st.integers(0, 5)) > 0]  # drop about one edge in six
    regions = []
    for k in range(draw(st.integers(0, 3))):
        x, y = draw(st.floats(-1, 4.0 * w)), draw(st.floats(-1, 4.0 * h))
        dx, dy = draw(st.floats(0.5, 6)), draw(st.floats(0.5, 6))
        regions.append(
            Region(f"r{k}", box(x, y, x + dx, y + dy), f"Situation number {k} on the floor.")
        )
    return TopologicalMap(places, keep, regions)


@st.composite
def problems(draw) -> Problem:
    tmap = draw(maps())
    start = draw(st.sampled_from(tmap.places))
    goal = draw(st.sampled_from(tmap.places))
    return Problem(tmap, start, goal, "Take this basket to the backroom carefully.")


# -- adversarial scripts ------------------------------------------------------------------------------------


def adversarial(rng: random.Random, valid_routes: list[list[str]], n_places: int):
    """A scripted reply function that answers each kind of question with anything at all."""

    def junk() -> Any:
        return rng.choice(
            [
                "",
                "no",
                "```json\n{",
                "null",
                "[]",
                "{}",
                '{"reason": 3}',
                Completion('{"reason": "cut off', "max_tokens"),
                Completion("", "refusal"),
            ]
        )

    def reply(request: Request) -> Any:
        if rng.random() < 0.3:
            return junk()
        kind = request.schema_name
        if kind == "worth_detour":
            answer: Any = rng.choice(["detour", "cross", "none", "DETOUR", 1])
        elif kind == "compare":
            answer = rng.choice(["A", "B", "tie", "a", "both"])
        elif kind == "score":
            answer = rng.choice([1, 2, 3, 4, 5, 0, 6, "5", 2.5, True])
        elif kind == "select_candidate":
            answer = rng.choice([1, 2, 3, 0, 4, -1, "1", 1.0, None])
        elif kind == "direct_plan":
            names = [f"n{i}" for i in range(n_places + 2)] + ["start", "", "N0"]
            choice = rng.random()
            if choice < 0.3 and valid_routes:
                route = list(rng.choice(valid_routes))
            elif choice < 0.5 and valid_routes:
                route = list(rng.choice(valid_routes))[:-1]  # misses the goal
            else:
                route = [rng.choice(names) for _ in range(rng.randint(0, 6))]
            return json.dumps({"reason": "scripted", "route": route})
        else:
            answer = "?"
        return json.dumps({"reason": "scripted", "answer": answer})

    return reply


def assert_route_reaches_goal(result, problem: Problem) -> None:
    tmap = problem.map
    if not nx.has_path(tmap.graph, problem.start, problem.goal):
        assert result.status == "no_route" and result.route is None
        return
    assert result.status in ("ok", "fallback_shortest")
    places = result.route.places
    assert places[0] == problem.start and places[-1] == problem.goal
    assert all(tmap.has_edge(u, v) for u, v in zip(places, places[1:]))


def valid_named_routes(problem: Problem) -> list[list[str]]:
    names = neutral_names(problem.map)
    if not nx.has_path(problem.map.graph, problem.start, problem.goal):
        return []
    paths = (
        nx.all_simple_paths(problem.map.graph, problem.start, problem.goal)
        if problem.start != problem.goal
        else iter([[problem.start]])
    )
    return [[names[p] for p in path] for _, path in zip(range(5), paths)]


def planners_for(judge: LLMJudge):
    return [CoRS(judge), AbsoluteScoring(judge), DirectPlanning(judge), CandidateSelection(judge)]


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(problem=problems(), seed=st.integers(0, 2**32 - 1))
def test_every_planner_reaches_the_goal_whatever_the_model_answers(problem, seed):
    rng = random.Random(seed)
    script = adversarial(rng, valid_named_routes(problem), len(problem.map.places))
    judge = LLMJudge(ModelClient(ScriptedProvider(script)))
    for planner in planners_for(judge):
        result = run(planner.plan(problem))
        event(f"{planner.name}: {result.status}")
        assert_route_reaches_goal(result, problem)
        assert result.fallbacks == sum(j.fallback for j in result.judgments)


def clip_to_box(p, q, bounds) -> tuple[float, float] | None:
    """Liang–Barsky: the stretch (fractions of p→q) inside an axis-aligned closed box, or None."""
    (x0, y0), (x1, y1) = p, q
    lo, hi = 0.0, 1.0
    for d, a, b0, b1 in ((x1 - x0, x0, bounds[0], bounds[2]), (y1 - y0, y0, bounds[1], bounds[3])):
        if d == 0:
            if not b0 <= a <= b1:
                return None
            continue
        t0, t1 = sorted(((b0 - a) / d, (b1 - a) / d))
        lo, hi = max(lo, t0), min(hi, t1)
    return (lo, hi) if hi > lo else None


def brute_edge_cost(tmap, u, v, factor) -> float:
    """Independent of the planner: box clipping by hand, each elementary stretch at its largest factor."""
    p, q = tmap.position(u), tmap.position(v)
    spans = {r: clip_to_box(p, q, reg.shape.bounds) for r, reg in tmap.regions.items()}
    cuts = sorted({0.0, 1.0} | {t for s in spans.values() if s for t in s})
    total = 0.0
    for t0, t1 in zip(cuts, cuts[1:]):
        mid = (t0 + t1) / 2
        inside = [factor[r] for r, s in spans.items() if s and s[0] <= mid <= s[1]]
        total += (t1 - t0) * tmap.length(u, v) * (max(inside) if inside else 1.0)
    return total


@st.composite
def overlapping(draw) -> Problem:
    """A problem whose three regions all contain one point of the map, so they overlap."""
    problem = draw(problems())
    xs = [x for x, _ in (problem.map.position(p) for p in problem.map.places)]
    ys = [y for _, y in (problem.map.position(p) for p in problem.map.places)]
    cx, cy = draw(st.floats(min(xs), max(xs))), draw(st.floats(min(ys), max(ys)))
    regions = []
    for k in range(3):
        left, right, down, up = (draw(st.floats(0.2, 5)) for _ in range(4))
        regions.append(
            Region(f"r{k}", box(cx - left, cy - down, cx + right, cy + up), f"Situation {k}.")
        )
    return Problem(
        problem.map.with_regions(regions), problem.start, problem.goal, problem.instruction
    )


@settings(max_examples=60, deadline=None)
@given(
    problem=st.one_of(problems(), overlapping()),
    scores=st.lists(st.integers(1, 5), min_size=3, max_size=3),
)
def test_absolute_scoring_finds_the_cheapest_route_by_brute_force(problem, scores):
    tmap = problem.map
    if problem.start == problem.goal or not nx.has_path(tmap.graph, problem.start, problem.goal):
        return
    factor = {r: score_factor(s) for r, s in zip(tmap.region_ids, scores)}

    def cost(path) -> float:
        return sum(brute_edge_cost(tmap, u, v, factor) for u, v in zip(path, path[1:]))

    best = min(cost(p) for p in nx.all_simple_paths(tmap.graph, problem.start, problem.goal))
    route = scaled_search(tmap, problem.start, problem.goal, factor)
    event(
        "regions overlap"
        if any(
            a.shape.intersection(b.shape).area > 0
            for a in tmap.regions.values()
            for b in tmap.regions.values()
            if a is not b
        )
        else "no overlap"
    )
    assert cost(route.places) == pytest.approx(best, rel=1e-9, abs=1e-9)
    assert route.cost[0] * 1e-6 == pytest.approx(best, abs=1e-5)


def test_an_overlap_is_costed_once_at_the_largest_factor_of_its_regions():
    # A 10 m edge, 6 m of it inside two regions at once.
    tmap = TopologicalMap(
        {"s": (0, 0), "g": (10, 0)},
        [("s", "g")],
        [
            Region("a", box(0, -1, 6, 1), "A mat."),
            Region("b", box(0, -1, 6, 1), "A rug."),
        ],
    )
    one = score_factor(1)  # 1/6
    # both scored 1: 4 m outside + 6 m at 1/6 = 5 m (the old sum gave 10 - 12 + 12/6 = 0)
    assert scaled_search(tmap, "s", "g", {"a": one, "b": one}).cost[0] * 1e-6 == pytest.approx(5.0)
    # one scored 5, one scored 1: the overlap costs at the larger factor, 6
    assert scaled_search(tmap, "s", "g", {"a": 6.0, "b": one}).cost[0] * 1e-6 == pytest.approx(
        4 + 36
    )


def test_partly_overlapping_regions_cost_each_part_at_its_own_largest_factor():
    # a covers 0–6 m, b covers 4–10 m of a 10 m edge: 4 m at a's factor, 2 m at the larger, 4 m at b's.
    tmap = TopologicalMap(
        {"s": (0, 0), "g": (10, 0)},
        [("s", "g")],
        [
            Region("a", box(0, -1, 6, 1), "A mat."),
            Region("b", box(4, -1, 10, 1), "A rug."),
        ],
    )
    got = scaled_search(tmap, "s", "g", {"a": 6.0, "b": 1 / 6}).cost[0] * 1e-6
    assert got == pytest.approx(4 * 6 + 2 * 6 + 4 / 6)
    # an edge whose set length differs from its drawing scales every part alike
    long = TopologicalMap(
        {"s": (0, 0), "g": (10, 0)}, [("s", "g", 20.0)], list(tmap.regions.values())
    )
    assert scaled_search(long, "s", "g", {"a": 6.0, "b": 1 / 6}).cost[0] * 1e-6 == pytest.approx(
        2 * got
    )


@settings(max_examples=30, deadline=None)
@given(problem=problems())
def test_candidates_start_with_a_shortest_route_and_are_distinct(problem):
    tmap = problem.map
    if not nx.has_path(tmap.graph, problem.start, problem.goal):
        return
    cands = candidate_routes(tmap, problem.start, problem.goal, 3)
    shortest = nx.shortest_path_length(tmap.graph, problem.start, problem.goal, weight="length")
    assert cands[0].length == pytest.approx(shortest)
    assert 1 <= len(cands) <= 3 and len({c.places for c in cands}) == len(cands)
    for c in cands:
        assert c.places[0] == problem.start and c.places[-1] == problem.goal
        assert len(set(c.places)) == len(c.places), f"{c.places} visits a place twice"
        assert all(tmap.has_edge(u, v) for u, v in zip(c.places, c.places[1:]))


@settings(max_examples=60, deadline=None)
@given(problem=problems())
def test_no_route_through_a_place_visits_a_place_twice_and_each_is_the_simple_path_of_its_walk(
    problem,
):
    # Brute force: every via-place walk, shortened by hand-checkable rules, against the pool.
    tmap = problem.map
    if not nx.has_path(tmap.graph, problem.start, problem.goal):
        return
    for p in tmap.places:
        if not nx.has_path(tmap.graph, p, problem.goal):
            continue
        walk = nx.shortest_path(tmap.graph, problem.start, p, weight="length")
        walk += nx.shortest_path(tmap.graph, p, problem.goal, weight="length")[1:]
        path = simple_path(walk)
        assert len(set(path)) == len(path) and set(path) <= set(walk)
        assert path[0] == problem.start and path[-1] == problem.goal
        assert all(tmap.has_edge(u, v) for u, v in zip(path, path[1:]))
        if len(set(walk)) == len(walk):
            assert path == tuple(walk)


# -- fixed maps -----------------------------------------------------------------------------------------------


def corridor_problem(instruction: str = "Carry the full tray to the backroom.") -> Problem:
    return Problem(load_map(CORRIDOR), "entrance", "backroom", instruction)


def scripted_judge(script) -> tuple[LLMJudge, ScriptedProvider]:
    provider = ScriptedProvider(script)
    return LLMJudge(ModelClient(provider)), provider


def test_cors_with_the_llm_judge_goes_around_the_region_judged_worth_a_detour():
    # Scripted: the water is worth a detour and to be avoided more than the sticker.
    def script(request: Request) -> str:
        text = request.messages[0].text
        if request.schema_name == "worth_detour":
            return json.dumps(
                {"reason": "scripted", "answer": "detour" if "Water" in text else "cross"}
            )
        water_first = text.find("Water") < text.find("sticker")
        return json.dumps({"reason": "scripted", "answer": "A" if water_first else "B"})

    judge, provider = scripted_judge(script)
    result = run(CoRS(judge).plan(corridor_problem()))
    assert result.status == "ok" and result.route.crossed() == {"sticker"}
    assert str(result.ranking) == "wet > len > sticker"
    assert result.calls == len(provider.requests) and result.fallbacks == 0


def test_absolute_scoring_scales_the_length_inside_by_the_score():
    # A wider wet region: 8 m of the 20 m route inside it; the way round is 36 m.
    tmap = load_map(CORRIDOR)
    wet = tmap.regions["wet"]
    wide = tmap.with_regions(
        [Region("wet", box(11, -1.5, 19, 1.5), wet.text), tmap.regions["sticker"]]
    )
    problem = Problem(wide, "entrance", "backroom", "Carry the full tray to the backroom.")

    def script(score_for_water: int):
        def reply(request: Request) -> str:
            s = score_for_water if "Water" in request.messages[0].text else 3
            return json.dumps({"reason": "scripted", "answer": s})

        return reply

    # score 5: 12 + 8 * 6 = 60 m > 36 m, go round; score 4: 12 + 8 * 6**0.5 = 31.6 m, cross.
    for score, crossed in [(5, {"sticker"}), (4, {"wet"}), (1, {"wet"})]:
        judge, provider = scripted_judge(script(score))
        result = run(AbsoluteScoring(judge).plan(problem))
        assert result.route.crossed() == crossed, score
        assert result.notes["scores"]["wet"] == score and result.calls == 2 == len(
            provider.requests
        )


def test_absolute_scoring_counts_unusable_scores_as_neutral():
    judge, _ = scripted_judge(lambda r: "five")
    result = run(AbsoluteScoring(judge).plan(corridor_problem()))
    assert result.notes["scores"] == {"wet": 3, "sticker": 3} and result.fallbacks == 2
    assert result.route.crossed() == {"wet"}  # neutral scores: the plain shortest route


def test_direct_planning_takes_a_valid_route():
    judge, provider = scripted_judge(
        lambda r: json.dumps({"reason": "scripted", "route": ["n0", "n3", "n4", "n5", "n2"]})
    )
    result = run(DirectPlanning(judge).plan(corridor_problem()))
    assert result.status == "ok" and result.route.places == (
        "entrance",
        "front_left",
        "front_mid",
        "front_right",
        "backroom",
    )
    prompt = provider.requests[0].messages[0].text
    assert "entrance" not in prompt and "backroom" not in prompt.replace(
        "to the backroom", ""
    )  # neutral names only
    assert "n0: n1 (10.0 m), n3 (8.0 m)" in prompt and "starts at n0 and must reach n2" in prompt


@pytest.mark.parametrize(
    "route, why",
    [
        (["n0", "n2"], "share no edge"),
        (["n0", "n1"], "misses the goal"),
        (["n1", "n2"], "not at the start"),
        (["n0", "n9", "n2"], "not a place on the map"),
        (["n0", "entrance", "n2"], "not a place on the map"),
        ([], "not a non-empty list"),
    ],
)
def test_direct_planning_falls_back_to_the_shortest_path_on_an_invalid_route(route, why):
    judge, _ = scripted_judge(lambda r: json.dumps({"reason": "scripted", "route": route}))
    result = run(DirectPlanning(judge).plan(corridor_problem()))
    assert result.status == "fallback_shortest" and why in result.notes["invalid_route"]
    assert result.route.places == ("entrance", "aisle", "backroom") and result.fallbacks == 1


def v_map(regions, edges_up_first: bool) -> Problem:
    """s to g over a or over b, equally short (2.83 m); the edges listed either way round."""
    places = {"s": (0, 0), "g": (2, 0), "a": (1, 1), "b": (1, -1)}
    up, down = [("s", "a"), ("a", "g")], [("s", "b"), ("b", "g")]
    edges = up + down if edges_up_first else down + up
    return Problem(TopologicalMap(places, edges, regions), "s", "g", "Go.")


@pytest.mark.parametrize(
    "regions, expected",
    [
        # a mat on the way over a: the route least inside regions goes over b
        ([Region("mat", box(0.8, 0.5, 1.2, 1.5), "A mat.")], ("s", "b", "g")),
        # as much inside a region either way: the first in the map's order of places (a before b)
        (
            [
                Region("mat", box(0.8, 0.5, 1.2, 1.5), "A mat."),
                Region("rug", box(0.8, -1.5, 1.2, -0.5), "A rug."),
            ],
            ("s", "a", "g"),
        ),
    ],
    ids=["least-inside", "place-order"],
)
def test_direct_planning_falls_back_to_one_route_however_the_edges_are_listed(regions, expected):
    # docs/models.md: among equally short routes the one least inside regions, then the first
    # in the map's order of places. A search by length alone takes whichever edge comes first.
    problems = [v_map(regions, up_first) for up_first in (True, False)]
    assert (
        len({search(p.map, "s", "g").places for p in problems}) == 2
    )  # the order alone decides there
    for problem in problems:
        judge, _ = scripted_judge(
            lambda r: json.dumps({"reason": "scripted", "route": ["n0", "n1"]})
        )
        result = run(DirectPlanning(judge).plan(problem))
        assert result.status == "fallback_shortest" and result.route.places == expected


def test_direct_planning_counts_an_unparseable_answer_as_invalid():
    judge, provider = scripted_judge(lambda r: "entrance, aisle, backroom")
    result = run(DirectPlanning(judge).plan(corridor_problem()))
    # the unparseable answer is asked twice more before the fallback; every call is counted
    assert result.status == "fallback_shortest" and result.fallbacks == 1
    assert result.calls == 3 == len(provider.requests)


def test_candidate_selection_shows_the_candidates_and_takes_the_choice():
    judge, provider = scripted_judge(lambda r: json.dumps({"reason": "scripted", "answer": 2}))
    result = run(CandidateSelection(judge).plan(corridor_problem()))
    assert result.status == "ok" and result.route.crossed() == {"sticker"}
    prompt = provider.requests[0].messages[0].text
    assert "Route 1: n0 -> n1 -> n2; length 20.0 m; crosses Region A (2.0 m inside)" in prompt
    assert (
        "Route 2: n0 -> n3 -> n4 -> n5 -> n2; length 36.0 m; crosses Region B (1.0 m inside)"
        in prompt
    )


@pytest.mark.parametrize("answer", [0, 3, "2", None])
def test_candidate_selection_falls_back_on_a_number_that_names_no_candidate(answer):
    judge, _ = scripted_judge(lambda r: json.dumps({"reason": "scripted", "answer": answer}))
    result = run(CandidateSelection(judge).plan(corridor_problem()))
    assert (
        result.status == "fallback_shortest"
        and result.route.crossed() == {"wet"}
        and result.fallbacks == 1
    )


def test_candidates_are_chosen_farthest_apart():
    # Three parallel lanes from s to g at y = 0, 1 and 10: the far lane is chosen before the near one.
    places = {"s": (0, 0), "g": (10, 0), "a": (5, 0), "b": (5, 1), "c": (5, 10)}
    edges = [("s", "a"), ("a", "g"), ("s", "b"), ("b", "g"), ("s", "c"), ("c", "g")]
    tmap = TopologicalMap(places, edges)
    cands = candidate_routes(tmap, "s", "g", 2)
    assert [c.places for c in cands] == [("s", "a", "g"), ("s", "c", "g")]
    assert hausdorff(tmap, ("s", "a", "g"), ("s", "c", "g")) == pytest.approx(10.0)
    assert [c.places for c in candidate_routes(tmap, "s", "g", 3)][2] == ("s", "b", "g")


def test_among_candidates_equally_far_apart_the_shorter_is_chosen():
    # Via b (listed first) and via a both peak exactly 2 m from the shortest route s -> g, so
    # their Hausdorff distances tie; the route via a is the shorter (5.66 m against 5.84 m).
    places = {"s": (0, 0), "g": (4, 0), "b": (1, -2), "a": (2, 2)}
    edges = [("s", "g"), ("s", "b"), ("b", "g"), ("s", "a"), ("a", "g")]
    tmap = TopologicalMap(places, edges)
    via_a, via_b = ("s", "a", "g"), ("s", "b", "g")
    assert hausdorff(tmap, via_a, ("s", "g")) == hausdorff(tmap, via_b, ("s", "g")) == 2.0
    assert tmap.length("s", "a") + tmap.length("a", "g") < tmap.length("s", "b") + tmap.length(
        "b", "g"
    )
    assert [c.places for c in candidate_routes(tmap, "s", "g", 2)] == [("s", "g"), via_a]
    assert [c.places for c in candidate_routes(tmap, "s", "g", 3)] == [("s", "g"), via_a, via_b]


def test_a_single_candidate_is_taken_without_a_call():
    tmap = TopologicalMap(
        {"s": (0, 0), "g": (1, 0)}, [("s", "g")], [Region("r", box(0.2, -1, 0.4, 1), "A mat.")]
    )
    judge, provider = scripted_judge([])
    result = run(CandidateSelection(judge).plan(Problem(tmap, "s", "g", "Go.")))
    assert result.status == "ok" and result.calls == 0 and provider.requests == []


def test_a_goal_that_cannot_be_reached_is_no_route_for_every_planner():
    tmap = TopologicalMap(
        {"s": (0, 0), "t": (1, 0), "g": (5, 0)},
        [("s", "t")],
        [Region("r", box(0.2, -1, 0.4, 1), "A mat.")],
    )
    judge, _ = scripted_judge(
        lambda r: json.dumps({"reason": "scripted", "answer": 3, "route": ["n0"]})
    )
    for planner in planners_for(judge):
        result = run(planner.plan(Problem(tmap, "s", "g", "Go.")))
        assert result.status == "no_route" and result.route is None


def test_cors_survives_a_judge_with_position_bias_and_cycles():
    # Scripted to be inconsistent: Compare always prefers whichever region is shown first
    # (so a > b and b > a), and WorthDetour flips with every question.
    flips = iter(range(1000))

    def script(request: Request) -> str:
        if request.schema_name == "worth_detour":
            return json.dumps(
                {"reason": "scripted", "answer": ["detour", "cross"][next(flips) % 2]}
            )
        return json.dumps({"reason": "scripted", "answer": "A"})

    tmap = TopologicalMap(
        {f"p{i}": (4.0 * i, 0.0) for i in range(6)} | {f"q{i}": (4.0 * i, 4.0) for i in range(6)},
        [(f"p{i}", f"p{i + 1}") for i in range(5)]
        + [(f"q{i}", f"q{i + 1}") for i in range(5)]
        + [(f"p{i}", f"q{i}") for i in range(6)],
        [
            Region(f"r{k}", box(4.0 * k + 1, -1, 4.0 * k + 2, 5), f"Situation {k}.")
            for k in range(5)
        ],
    )
    judge, provider = scripted_judge(script)
    result = run(CoRS(judge, seed=3).plan(Problem(tmap, "p0", "q5", "Go.")))
    assert sorted(result.ranking.regions) == [f"r{k}" for k in range(5)]
    assert (
        result.status == "ok" and result.route.places[0] == "p0" and result.route.places[-1] == "q5"
    )
    assert result.calls == len(provider.requests)


def test_an_out_and_back_walk_is_shortened_to_the_simple_path_it_contains():
    walk = ("s", "p285_150", "p340_150", "freezers", "p340_150", "p285_150", "g")
    assert simple_path(walk) == ("s", "p285_150", "g")
    # from a, on from its last visit: s a (b a) c b g → s a c b g
    assert simple_path(("s", "a", "b", "a", "c", "b", "g")) == ("s", "a", "c", "b", "g")
    assert simple_path(("s",)) == ("s",)


def test_a_via_place_route_out_to_a_dead_end_and_back_is_never_a_candidate():
    # s - a - g straight, with a spur a - far: the route through far is s a far a g.
    places = {"s": (0, 0), "a": (5, 0), "g": (10, 0), "far": (5, 20), "b": (5, -3)}
    edges = [("s", "a"), ("a", "g"), ("a", "far"), ("s", "b"), ("b", "g")]
    tmap = TopologicalMap(places, edges)
    cands = [c.places for c in candidate_routes(tmap, "s", "g", 3)]
    assert cands == [("s", "a", "g"), ("s", "b", "g")]


def test_the_hausdorff_distance_is_between_the_routes_as_drawn():
    places = {"s": (0, 0), "m": (5, 0), "g": (10, 0), "top": (5, 5)}
    tmap = TopologicalMap(places, [("s", "m"), ("m", "g"), ("s", "g"), ("s", "top"), ("top", "g")])
    # the same line, one with a place halfway: 0 apart (their place sets are 5 m apart)
    assert hausdorff(tmap, ("s", "m", "g"), ("s", "g")) == 0.0
    # the apex of the roof is 5 m from the floor line; the floor's farthest point from the
    # roof, its middle, is 5 / sqrt(2) from it, so the distance is 5
    assert hausdorff(tmap, ("s", "g"), ("s", "top", "g")) == pytest.approx(5.0)


@settings(max_examples=40, deadline=None)
@given(
    st.lists(
        st.tuples(st.integers(-8, 8), st.integers(-8, 8)), min_size=2, max_size=5, unique=True
    ),
    st.lists(
        st.tuples(st.integers(-8, 8), st.integers(-8, 8)), min_size=2, max_size=5, unique=True
    ),
)
@example([(0, 0), (-1, 6), (8, 0)], [(-6, 2), (-4, -5), (1, -4)])
def test_hausdorff_agrees_with_a_dense_brute_force_within_its_sampling_bound(xs, ys):
    pts = {f"a{i}": p for i, p in enumerate(xs)} | {f"b{i}": p for i, p in enumerate(ys)}
    a, b = [f"a{i}" for i in range(len(xs))], [f"b{i}" for i in range(len(ys))]
    tmap = TopologicalMap(pts, list(zip(a, a[1:])) + list(zip(b, b[1:])))

    def dense(ps, k=400):
        out = []
        for (x0, y0), (x1, y1) in zip(ps, ps[1:]):
            out += [(x0 + (x1 - x0) * t / k, y0 + (y1 - y0) * t / k) for t in range(k + 1)]
        return out

    da, db = dense(xs), dense(ys)

    # distance from each dense point to the other polyline, by point-to-segment formula
    def to_polyline(p, ps):
        best = math.inf
        for (x0, y0), (x1, y1) in zip(ps, ps[1:]):
            dx, dy = x1 - x0, y1 - y0
            t = max(0.0, min(1.0, ((p[0] - x0) * dx + (p[1] - y0) * dy) / (dx * dx + dy * dy)))
            best = min(best, math.dist(p, (x0 + t * dx, y0 + t * dy)))
        return best

    brute = max(max(to_polyline(p, ys) for p in da), max(to_polyline(p, xs) for p in db))
    # the dense samples are themselves up to half their spacing below the exact distance
    # (the @example: 8.1355 from GEOS, 8.1307 from the samples)
    spacing = max(math.dist(p, q) for ps in (xs, ys) for p, q in zip(ps, ps[1:])) / 400
    got = hausdorff(tmap, a, b)
    assert got <= brute + spacing / 2 + 1e-9
    assert got >= brute - 0.125 - 1e-9  # below by at most step / 2


# -- one-way edges ----------------------------------------------------------------------------------------------


def one_way_ring(**extra) -> TopologicalMap:
    """s and g joined both ways; round the top only from s to g, round the bottom only from g to s."""
    places = {"s": (0, 0), "g": (10, 0), "t": (5, 5), "u": (5, -5)}
    edges = [
        ("s", "g"),
        ("s", "t", {"oneway": True}),
        ("t", "g", {"oneway": True}),
        ("g", "u", {"oneway": True}),
        ("u", "s", {"oneway": True}),
    ]
    return TopologicalMap(places, edges, **extra)


def test_candidates_follow_one_way_edges():
    tmap = one_way_ring()
    assert [c.places for c in candidate_routes(tmap, "s", "g", 3)] == [("s", "g"), ("s", "t", "g")]
    assert [c.places for c in candidate_routes(tmap, "g", "s", 3)] == [("g", "s"), ("g", "u", "s")]
    # the same map with every edge two-way offers both sides both ways
    both = TopologicalMap(
        {"s": (0, 0), "g": (10, 0), "t": (5, 5), "u": (5, -5)},
        [("s", "g"), ("s", "t"), ("t", "g"), ("g", "u"), ("u", "s")],
    )
    assert {c.places for c in candidate_routes(both, "s", "g", 3)} == {
        ("s", "g"),
        ("s", "t", "g"),
        ("s", "u", "g"),
    }


@settings(max_examples=60, deadline=None)
@given(
    small_maps(directed=True).flatmap(
        lambda m: st.tuples(st.just(m), st.sampled_from(m.places), st.sampled_from(m.places))
    )
)
def test_on_maps_with_one_way_edges_every_candidate_is_a_simple_route_along_them(args):
    tmap, start, goal = args
    if not nx.has_path(tmap.graph, start, goal):
        with pytest.raises(NoRoute):
            candidate_routes(tmap, start, goal, 3)
        return
    cands = candidate_routes(tmap, start, goal, 3)
    best = nx.shortest_path_length(tmap.graph, start, goal, weight="length")
    assert cands[0].length == pytest.approx(best)
    for c in cands:
        assert c.places[0] == start and c.places[-1] == goal
        assert len(set(c.places)) == len(c.places)
        assert all(tmap.has_edge(u, v) for u, v in zip(c.places, c.places[1:])), c.places


def test_the_hausdorff_distance_follows_an_edge_drawn_as_a_polyline():
    # s–g drawn straight, and a second way s–h–g where h–g bends out to (8, 4)
    places = {"s": (0, 0), "g": (10, 0), "h": (5, 0)}
    tmap = TopologicalMap(
        places, [("s", "g"), ("s", "h"), ("h", "g", {"path": [[5, 0], [8, 4], [10, 0]]})]
    )
    assert hausdorff(tmap, ("s", "g"), ("s", "h", "g")) == pytest.approx(4.0)


def test_direct_planning_lists_only_the_ways_the_robot_can_go_and_rejects_a_one_way_edge_taken_back():
    tmap = one_way_ring(regions=[Region("r", box(4, 4, 6, 6), "A mat.")])
    problem = Problem(tmap, "g", "s", "Go.")  # n1 to n0; the top (n2) only runs from n0 to n1
    judge, provider = scripted_judge(
        lambda r: json.dumps({"reason": "scripted", "route": ["n1", "n2", "n0"]})
    )
    result = run(DirectPlanning(judge).plan(problem))
    assert result.status == "fallback_shortest"
    assert "the edge between n1 and n2 is one-way, from n2 to n1" in result.notes["invalid_route"]
    prompt = provider.requests[0].messages[0].text
    assert (
        "n0: n1 (10.0 m), n2 (7.1 m)\nn1: n0 (10.0 m), n3 (7.1 m)\nn2: n1 (7.1 m)\nn3: n0 (7.1 m)"
        in prompt
    )
    assert "Some edges are one-way" in prompt and "covers: n0-n2 (1.4 m), n2-n1 (1.4 m)" in prompt
    judge, _ = scripted_judge(
        lambda r: json.dumps({"reason": "scripted", "route": ["n1", "n3", "n0"]})
    )
    result = run(DirectPlanning(judge).plan(problem))
    assert result.status == "ok" and result.route.places == ("g", "u", "s")


def test_direct_planning_shows_an_undirected_map_as_before():
    judge, provider = scripted_judge(
        lambda r: json.dumps({"reason": "scripted", "route": ["n0", "n1", "n2"]})
    )
    run(DirectPlanning(judge).plan(corridor_problem()))
    prompt = provider.requests[0].messages[0].text
    assert (
        "Some edges are one-way" not in prompt
        and "consecutive places must be neighbours on the map" in prompt
    )


def drawn_edge_cost(tmap, u, v, factor) -> float:
    """Like brute_edge_cost, along each straight stretch of the edge's drawing."""
    path = tmap.edge_attrs(u, v)["path"] or [tmap.position(u), tmap.position(v)]
    drawn = sum(math.dist(p, q) for p, q in zip(path, path[1:]))
    total = 0.0
    for p, q in zip(path, path[1:]):
        spans = {r: clip_to_box(p, q, reg.shape.bounds) for r, reg in tmap.regions.items()}
        cuts = sorted({0.0, 1.0} | {t for s in spans.values() if s for t in s})
        for t0, t1 in zip(cuts, cuts[1:]):
            mid = (t0 + t1) / 2
            inside = [factor[r] for r, s in spans.items() if s and s[0] <= mid <= s[1]]
            total += (t1 - t0) * math.dist(p, q) * (max(inside) if inside else 1.0)
    return total * tmap.length(u, v) / drawn


@settings(max_examples=60, deadline=None)
@given(
    small_maps(directed=True).flatmap(
        lambda m: st.tuples(st.just(m), st.sampled_from(m.places), st.sampled_from(m.places))
    ),
    st.lists(st.integers(1, 5), min_size=3, max_size=3),
)
def test_absolute_scoring_on_one_way_and_polyline_edges_finds_the_cheapest_route_by_brute_force(
    args, scores
):
    tmap, start, goal = args
    if start == goal or not nx.has_path(tmap.graph, start, goal):
        return
    factor = {r: score_factor(s) for r, s in zip(tmap.region_ids, scores)}

    def cost(path) -> float:
        return sum(drawn_edge_cost(tmap, u, v, factor) for u, v in zip(path, path[1:]))

    best = min(cost(p) for p in nx.all_simple_paths(tmap.graph, start, goal))
    route = scaled_search(tmap, start, goal, factor)
    assert all(tmap.has_edge(u, v) for u, v in zip(route.places, route.places[1:]))
    assert cost(route.places) == pytest.approx(best, rel=1e-9, abs=1e-9)
    assert route.cost[0] * 1e-6 == pytest.approx(best, abs=1e-5)  # its own cost, along the drawings


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    small_maps(directed=True).flatmap(
        lambda m: st.tuples(st.just(m), st.sampled_from(m.places), st.sampled_from(m.places))
    ),
    st.integers(0, 2**32 - 1),
)
def test_every_planner_follows_one_way_edges_whatever_the_model_answers(args, seed):
    tmap, start, goal = args
    texts = {r: f"Situation in {r}." for r in tmap.region_ids}
    problem = Problem(tmap, start, goal, "Go carefully.", texts=texts)
    rng = random.Random(seed)
    script = adversarial(rng, valid_named_routes(problem), len(tmap.places))
    judge = LLMJudge(ModelClient(ScriptedProvider(script)))
    for planner in planners_for(judge):
        result = run(planner.plan(problem))
        event(f"{planner.name}: {result.status}")
        assert_route_reaches_goal(result, problem)
