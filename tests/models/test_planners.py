"""The model-driven planners under scripted answers that are wrong, inconsistent and adversarial.

Every answer here is scripted by the tests (never a model's). Whatever the answers, every
planner's route must exist on the map and run from the start to the goal whenever any route
does; Absolute scoring's route must be the cheapest by brute force over all simple paths.
"""

from __future__ import annotations

import asyncio
import json
import random
from pathlib import Path
from typing import Any

import networkx as nx
import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st
from shapely.geometry import box

from cors import load_map
from cors.llm_judge import LLMJudge
from cors.maps import Region, TopologicalMap
from cors.models import Completion, ModelClient, Request
from cors.models.testing import ScriptedProvider
from cors.planners import AbsoluteScoring, CandidateSelection, CoRS, DirectPlanning, Problem
from cors.planners.absolute import scaled_search, score_factor
from cors.planners.candidates import candidate_routes, hausdorff
from cors.planners.direct import neutral_names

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
    edges += [(f"p{i}{j}", f"p{i + 1}{j + 1}") for i in range(w - 1) for j in range(h - 1) if draw(st.booleans())]
    keep = [e for e in edges if draw(st.integers(0, 5)) > 0]  # drop about one edge in six
    regions = []
    for k in range(draw(st.integers(0, 3))):
        x, y = draw(st.floats(-1, 4.0 * w)), draw(st.floats(-1, 4.0 * h))
        dx, dy = draw(st.floats(0.5, 6)), draw(st.floats(0.5, 6))
        regions.append(Region(f"r{k}", box(x, y, x + dx, y + dy), f"Situation number {k} on the floor."))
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
        return rng.choice([
            "", "no", "```json\n{", "null", "[]", "{}", '{"reason": 3}',
            Completion('{"reason": "cut off', "max_tokens"), Completion("", "refusal"),
        ])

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
    paths = nx.all_simple_paths(problem.map.graph, problem.start, problem.goal) if problem.start != problem.goal else iter([[problem.start]])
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


@settings(max_examples=40, deadline=None)
@given(problem=problems(), scores=st.lists(st.integers(1, 5), min_size=3, max_size=3))
def test_absolute_scoring_finds_the_cheapest_route_by_brute_force(problem, scores):
    tmap = problem.map
    if problem.start == problem.goal or not nx.has_path(tmap.graph, problem.start, problem.goal):
        return
    factor = {r: score_factor(s) for r, s in zip(tmap.region_ids, scores)}

    def cost(path) -> float:
        total = 0.0
        for u, v in zip(path, path[1:]):
            inside = tmap.inside(u, v)
            total += max(0.0, tmap.length(u, v) + sum(e * (factor[r] - 1) for r, e in inside.items()))
        return total

    best = min(cost(p) for p in nx.all_simple_paths(tmap.graph, problem.start, problem.goal))
    route = scaled_search(tmap, problem.start, problem.goal, factor)
    assert cost(route.places) == pytest.approx(best, rel=1e-9, abs=1e-9)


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
            return json.dumps({"reason": "scripted", "answer": "detour" if "Water" in text else "cross"})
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
    wide = tmap.with_regions([Region("wet", box(11, -1.5, 19, 1.5), wet.text), tmap.regions["sticker"]])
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
        assert result.notes["scores"]["wet"] == score and result.calls == 2 == len(provider.requests)


def test_absolute_scoring_counts_unusable_scores_as_neutral():
    judge, _ = scripted_judge(lambda r: "five")
    result = run(AbsoluteScoring(judge).plan(corridor_problem()))
    assert result.notes["scores"] == {"wet": 3, "sticker": 3} and result.fallbacks == 2
    assert result.route.crossed() == {"wet"}  # neutral scores: the plain shortest route


def test_direct_planning_takes_a_valid_route():
    judge, provider = scripted_judge(lambda r: json.dumps({"reason": "scripted", "route": ["n0", "n3", "n4", "n5", "n2"]}))
    result = run(DirectPlanning(judge).plan(corridor_problem()))
    assert result.status == "ok" and result.route.places == ("entrance", "front_left", "front_mid", "front_right", "backroom")
    prompt = provider.requests[0].messages[0].text
    assert "entrance" not in prompt and "backroom" not in prompt.replace("to the backroom", "")  # neutral names only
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
    assert "Route 2: n0 -> n3 -> n4 -> n5 -> n2; length 36.0 m; crosses Region B (1.0 m inside)" in prompt


@pytest.mark.parametrize("answer", [0, 3, "2", None])
def test_candidate_selection_falls_back_on_a_number_that_names_no_candidate(answer):
    judge, _ = scripted_judge(lambda r: json.dumps({"reason": "scripted", "answer": answer}))
    result = run(CandidateSelection(judge).plan(corridor_problem()))
    assert result.status == "fallback_shortest" and result.route.crossed() == {"wet"} and result.fallbacks == 1


def test_candidates_are_chosen_farthest_apart():
    # Three parallel lanes from s to g at y = 0, 1 and 10: the far lane is chosen before the near one.
    places = {"s": (0, 0), "g": (10, 0), "a": (5, 0), "b": (5, 1), "c": (5, 10)}
    edges = [("s", "a"), ("a", "g"), ("s", "b"), ("b", "g"), ("s", "c"), ("c", "g")]
    tmap = TopologicalMap(places, edges)
    cands = candidate_routes(tmap, "s", "g", 2)
    assert [c.places for c in cands] == [("s", "a", "g"), ("s", "c", "g")]
    assert hausdorff(tmap, ("s", "a", "g"), ("s", "c", "g")) == pytest.approx(10.0)
    assert [c.places for c in candidate_routes(tmap, "s", "g", 3)][2] == ("s", "b", "g")


def test_a_single_candidate_is_taken_without_a_call():
    tmap = TopologicalMap({"s": (0, 0), "g": (1, 0)}, [("s", "g")], [Region("r", box(0.2, -1, 0.4, 1), "A mat.")])
    judge, provider = scripted_judge([])
    result = run(CandidateSelection(judge).plan(Problem(tmap, "s", "g", "Go.")))
    assert result.status == "ok" and result.calls == 0 and provider.requests == []


def test_a_goal_that_cannot_be_reached_is_no_route_for_every_planner():
    tmap = TopologicalMap({"s": (0, 0), "t": (1, 0), "g": (5, 0)}, [("s", "t")], [Region("r", box(0.2, -1, 0.4, 1), "A mat.")])
    judge, _ = scripted_judge(lambda r: json.dumps({"reason": "scripted", "answer": 3, "route": ["n0"]}))
    for planner in planners_for(judge):
        result = run(planner.plan(Problem(tmap, "s", "g", "Go.")))
        assert result.status == "no_route" and result.route is None


def test_cors_survives_a_judge_with_position_bias_and_cycles():
    # Scripted to be inconsistent: Compare always prefers whichever region is shown first
    # (so a > b and b > a), and WorthDetour flips with every question.
    flips = iter(range(1000))

    def script(request: Request) -> str:
        if request.schema_name == "worth_detour":
            return json.dumps({"reason": "scripted", "answer": ["detour", "cross"][next(flips) % 2]})
        return json.dumps({"reason": "scripted", "answer": "A"})

    tmap = TopologicalMap(
        {f"p{i}": (4.0 * i, 0.0) for i in range(6)} | {f"q{i}": (4.0 * i, 4.0) for i in range(6)},
        [(f"p{i}", f"p{i + 1}") for i in range(5)] + [(f"q{i}", f"q{i + 1}") for i in range(5)]
        + [(f"p{i}", f"q{i}") for i in range(6)],
        [Region(f"r{k}", box(4.0 * k + 1, -1, 4.0 * k + 2, 5), f"Situation {k}.") for k in range(5)],
    )
    judge, provider = scripted_judge(script)
    result = run(CoRS(judge, seed=3).plan(Problem(tmap, "p0", "q5", "Go.")))
    assert sorted(result.ranking.regions) == [f"r{k}" for k in range(5)]
    assert result.status == "ok" and result.route.places[0] == "p0" and result.route.places[-1] == "q5"
    assert result.calls == len(provider.requests)
