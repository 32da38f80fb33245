"""Planners: one interface, explicit statuses, and a route on the map whatever the judge says."""

from __future__ import annotations

import asyncio

import networkx as nx
import pytest
from hypothesis import given
from hypothesis import strategies as st

from cors import (
    CoRS,
    MapError,
    OracleRanking,
    Problem,
    Ranking,
    ReferenceCoRS,
    ShortestPath,
    TopologicalMap,
    UniformCaution,
    load_map,
    make_planner,
)
from cors.errors import RankingError
from cors.judges.testing import ScriptedJudge
from cors.planners import Planner, planner_names
from tests.conftest import EXAMPLES
from tests.strategies import rankings_for, small_maps


def plan(planner, problem):
    return asyncio.run(planner.plan(problem))


def corridor_problem(**kw):
    return Problem(
        load_map(EXAMPLES / "corridor.yaml"),
        "entrance",
        "backroom",
        "Take this to the backroom.",
        **kw,
    )


def test_every_named_planner_meets_the_interface():
    judge = ScriptedJudge()
    for name in planner_names():
        planner = make_planner(name, judge)
        assert isinstance(planner, Planner) and planner.name == name
    with pytest.raises(ValueError, match="unknown planner 'nope'; choose one of: shortest"):
        make_planner("nope")
    with pytest.raises(ValueError, match="the cors planner needs a judge"):
        make_planner("cors")


def test_shortest_path_ignores_regions():
    result = plan(ShortestPath(), corridor_problem())
    assert result.status == "ok" and result.ranking is None
    assert result.route.places == ("entrance", "aisle", "backroom")


def test_uniform_caution_avoids_every_region_it_can():
    result = plan(UniformCaution(), corridor_problem())
    assert str(result.ranking) == "wet = sticker > len"
    # the long way crosses 1 m of sticker, the short one 2 m of wet floor
    assert result.route.crossed() == {"sticker"}


def test_oracle_keeps_the_reference_order_but_every_region_above_len():
    result = plan(OracleRanking(), corridor_problem(reference=Ranking.parse("len > wet > sticker")))
    assert str(result.ranking) == "wet > sticker > len"
    assert result.route.crossed() == {"sticker"}
    with pytest.raises(RankingError, match="needs the problem's reference ranking"):
        plan(OracleRanking(), corridor_problem())


def test_cors_with_the_reference_judge_reproduces_the_reference_route_and_is_labelled():
    reference = Ranking.parse("wet > len > sticker")
    problem = corridor_problem(reference=reference)
    result = plan(ReferenceCoRS(), problem)
    assert result.upper_bound and result.status == "ok"
    assert result.ranking == reference
    # by hand: the short way crosses 2 m of wet floor, the 36 m way round only the sticker
    assert result.route.places == ("entrance", "front_left", "front_mid", "front_right", "backroom")
    assert result.route.length == pytest.approx(36.0) and result.route.crossed() == {"sticker"}
    assert result.rounds >= 1 and result.calls == 0
    assert {j.kind for j in result.judgments} <= {"worth_detour", "compare"}


def test_cors_reads_the_region_texts_and_says_which_is_missing():
    tmap = TopologicalMap(
        {"a": (0, 0), "b": (4, 0)},
        [("a", "b")],
        load_map(EXAMPLES / "corridor.yaml").regions.values(),
    )
    problem = Problem(tmap, "a", "b", texts={"wet": "water"})
    with pytest.raises(MapError, match="region 'sticker' has no text"):
        plan(CoRS(ScriptedJudge()), problem)


def test_an_unreachable_goal_is_status_no_route_and_a_bad_start_is_an_error():
    tmap = TopologicalMap({"a": (0, 0), "b": (1, 0), "c": (9, 9)}, [("a", "b")])
    for planner in (ShortestPath(), UniformCaution(), CoRS(ScriptedJudge())):
        result = plan(planner, Problem(tmap, "a", "c"))
        assert result.status == "no_route" and result.route is None
        with pytest.raises(MapError, match="start 'q' is not a place"):
            plan(planner, Problem(tmap, "q", "c"))


def brute_force_best(tmap, start, goal, ranking):
    """The least cost of equation 6 over every simple path, by enumeration: (key, paths at it).

    Components are compared rounded to micrometres, as the search's exact costs are."""

    def key(path):
        comps = [0.0] * len(ranking.groups)
        for u, v in zip(path, path[1:]):
            comps[ranking.len_level] += tmap.length(u, v)
            for r, e in tmap.inside(u, v).items():
                if ranking.level[r] != ranking.len_level:
                    comps[ranking.level[r]] += e
        return tuple(round(c / 1e-6) for c in comps)

    paths = [[start]] if start == goal else list(nx.all_simple_paths(tmap.graph, start, goal))
    keys = {tuple(p): key(p) for p in paths}
    best = min(keys.values())
    return best, {p for p, k in keys.items() if k == best}, key


def near(a, b, slack=2):
    """Two micrometre keys equal to within float summation order (a unit or two)."""
    return all(abs(x - y) <= slack for x, y in zip(a, b))


@given(
    problem=small_maps().flatmap(
        lambda m: st.tuples(st.just(m), st.sampled_from(m.places), st.sampled_from(m.places))
    ),
    data=st.data(),
)
def test_cors_returns_a_valid_route_whenever_one_exists_whatever_the_judge_says(problem, data):
    tmap, start, goal = problem
    judge = ScriptedJudge(
        lambda _i, _t: data.draw(st.sampled_from(["detour", "cross", "none"])),
        lambda _i, _a, _b: data.draw(st.sampled_from(["a", "b", "tie"])),
    )
    texts = {r: f"what is seen in {r}" for r in tmap.region_ids}
    result = plan(CoRS(judge), Problem(tmap, start, goal, "carefully", texts=texts))
    if not nx.has_path(tmap.graph, start, goal):
        assert result.status == "no_route" and result.route is None
        return
    assert result.status == "ok"
    places = result.route.places
    assert places[0] == start and places[-1] == goal
    assert all(tmap.has_edge(u, v) for u, v in zip(places, places[1:]))
    # the route is the cheapest under the ranking the sort returned, by enumeration
    best, _, key = brute_force_best(tmap, start, goal, result.ranking)
    assert near(key(places), best)


@given(
    small_maps(max_regions=3).flatmap(
        lambda m: st.tuples(
            st.just(m),
            rankings_for(m.region_ids),
            st.sampled_from(m.places),
            st.sampled_from(m.places),
        )
    )
)
def test_reference_cors_is_the_cheapest_route_on_the_reference_ranking_by_enumeration(args):
    tmap, reference, start, goal = args
    texts = {r: f"what is seen in {r}" for r in tmap.region_ids}
    result = plan(ReferenceCoRS(), Problem(tmap, start, goal, texts=texts, reference=reference))
    if not nx.has_path(tmap.graph, start, goal):
        assert result.status == "no_route" and result.route is None
        return
    assert result.status == "ok"
    assert [set(g) for g in result.ranking.groups] == [set(g) for g in reference.groups]
    best, _, key = brute_force_best(tmap, start, goal, reference)
    assert near(key(result.route.places), best)
