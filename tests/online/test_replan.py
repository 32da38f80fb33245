"""GoalSearch: from every place, and from several entries at once, the cost of the single
search; past its budget, the level search gives the same cost."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from cors import NoRoute, load_map, search
from cors.core.replan import GoalSearch
from cors.core.search import levels_of, route_on
from tests.conftest import EXAMPLES
from tests.strategies import rankings_for, small_maps


@st.composite
def maps_with_rankings(draw):
    tmap = draw(small_maps(directed=draw(st.booleans()), grid=draw(st.booleans())))
    ranking = draw(st.one_of(st.none(), rankings_for(tmap.region_ids)))
    return tmap, ranking


@given(maps_with_rankings(), st.data(), st.sampled_from([0, 3, 10_000]))
def test_every_place_costs_what_the_search_from_it_costs(case, data, budget):
    tmap, ranking = case
    goal = data.draw(st.sampled_from(tmap.places))
    goal_search = GoalSearch(tmap, goal, budget=budget)
    for start in tmap.places:
        try:
            expected = search(tmap, start, goal, ranking, method="astar")
        except NoRoute:
            assert not goal_search.reaches(start)
            with pytest.raises(NoRoute):
                goal_search.route(start, ranking)
            continue
        route = goal_search.route(start, ranking)
        assert (
            route.cost == expected.cost == search(tmap, start, goal, ranking, method="levels").cost
        )
        # a real route on the map, edge directions followed, from the start to the goal
        assert route.places[0] == start and route.places[-1] == goal
        again = route_on(tmap, route.places)
        assert again.length == pytest.approx(route.length) and again.inside == pytest.approx(
            route.inside
        )


@given(maps_with_rankings(), st.data(), st.sampled_from([0, 10_000]))
def test_several_entries_take_the_least_total_and_the_first_of_equal_totals(case, data, budget):
    tmap, ranking = case
    goal = data.draw(st.sampled_from(tmap.places))
    n = levels_of(tmap, ranking)[0]
    entry_costs = st.tuples(*[st.integers(0, 3)] * n)
    entries = data.draw(
        st.lists(st.tuples(st.sampled_from(tmap.places), entry_costs), min_size=1, max_size=3)
    )
    totals = []
    for place, g0 in entries:
        try:
            rest = search(tmap, place, goal, ranking).cost
        except NoRoute:
            totals.append(None)
            continue
        totals.append(tuple(a + b for a, b in zip(g0, rest, strict=True)))
    goal_search = GoalSearch(tmap, goal, budget=budget)
    if all(t is None for t in totals):
        with pytest.raises(NoRoute):
            goal_search.route_from(entries, ranking)
        return
    k, route = goal_search.route_from(entries, ranking)
    least = min(t for t in totals if t is not None)
    assert route.cost == least == totals[k]
    assert route.places[0] == entries[k][0] and route.places[-1] == goal
    if budget == 0:  # the level search goes entry by entry: the first of equal totals
        assert k == totals.index(least)


def test_route_goes_round_the_wet_floor_and_bad_entries_are_refused():
    tmap = load_map(EXAMPLES / "corridor.yaml")
    goal_search = GoalSearch(tmap, "backroom")
    route = goal_search.route("entrance", "wet > len > sticker")
    assert route.cost == search(tmap, "entrance", "backroom", "wet > len > sticker").cost
    assert "wet" not in route.inside
    with pytest.raises(ValueError, match="a cost of 1 levels, the ranking has 3"):
        goal_search.route_from([("entrance", (0,))], "wet > len > sticker")
    with pytest.raises(ValueError, match="at least one entry"):
        goal_search.route_from([], None)


def test_a_route_that_nears_the_goal_early_does_not_win_over_a_shorter_one():
    from cors import TopologicalMap

    # s -> b runs 9.5 m to within 1 m of the goal; s -> a is 1 m, then 9 m to the goal:
    # an overestimating guide (any more than the exact distance) takes the 10.5 m route
    tmap = TopologicalMap(
        {"s": (0.0, 0.0), "a": (1.0, 0.0), "b": (0.0, 9.5), "t": (10.0, 0.0)},
        [("s", "a", 1.0), ("a", "t", 9.0), ("s", "b", 9.5), ("b", "t", 1.0)],
    )
    route = GoalSearch(tmap, "t").route("s")
    assert route.places == ("s", "a", "t") and route.length == pytest.approx(10.0)
