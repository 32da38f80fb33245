"""CostToGo: every place's cost to the goal is the single search's, and its route has it."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from cors import NoRoute, load_map, search
from cors.core.cost_to_go import CostToGo
from cors.core.search import route_on
from tests.conftest import EXAMPLES
from tests.strategies import rankings_for, small_maps


@st.composite
def maps_with_rankings(draw):
    tmap = draw(small_maps(directed=draw(st.booleans()), grid=draw(st.booleans())))
    ranking = draw(st.one_of(st.none(), rankings_for(tmap.region_ids)))
    return tmap, ranking


@given(maps_with_rankings(), st.data())
def test_every_place_costs_what_the_search_from_it_costs(case, data):
    tmap, ranking = case
    goal = data.draw(st.sampled_from(tmap.places))
    ctg = CostToGo(tmap, goal, ranking)
    for start in tmap.places:
        try:
            expected = search(tmap, start, goal, ranking, method="astar")
        except NoRoute:
            assert not ctg.reaches(start)
            with pytest.raises(NoRoute):
                ctg.route_from(start)
            continue
        route = ctg.route_from(start)
        assert route.cost == expected.cost == search(tmap, start, goal, ranking, method="levels").cost
        # a real route on the map, edge directions followed, ending at the goal
        assert route.places[0] == start and route.places[-1] == goal
        assert route_on(tmap, route.places).length == pytest.approx(route.length)


def test_best_entry_takes_the_cheapest_total_and_the_first_of_equals():
    tmap = load_map(EXAMPLES / "corridor.yaml")
    ctg = CostToGo(tmap, "backroom", "wet > len > sticker")
    far, near = ctg.cost("entrance"), ctg.cost("aisle")
    zero = tuple(0 for _ in far)
    assert ctg.best_entry([("entrance", zero), ("aisle", zero)])[0] == min(
        ("entrance", "aisle"), key=lambda p: ctg.cost(p)
    )
    assert ctg.best_entry([("aisle", zero), ("aisle", zero)]) == ("aisle", near)
