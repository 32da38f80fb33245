"""Lexicographic A*: optimal against brute force over all simple paths, exact under round-off."""

from __future__ import annotations

import math

import networkx as nx
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from cors import LEN, MapError, NoRoute, Ranking, RankingError, Region, TopologicalMap, load_map, search
from cors.cost import QUANTUM, key
from cors.geometry import length_inside, rect
from tests.conftest import EXAMPLES
from tests.strategies import rankings_for, small_maps


def brute_cost(tmap: TopologicalMap, path, ranking: Ranking | None) -> tuple[int, ...]:
    """The comparison key of ``path``'s vector cost, from the geometry itself (equation 6)."""
    if ranking is None:
        return key((math.fsum(tmap.length(u, v) for u, v in zip(path, path[1:])),))
    cost: list[list[float]] = [[] for _ in ranking.groups]
    for u, v in zip(path, path[1:]):
        d = tmap.length(u, v)
        cost[ranking.len_level].append(d)
        for rid, region in tmap.regions.items():
            inside = length_inside(tmap.position(u), tmap.position(v), region.shape, d)
            if inside > 0:
                cost[ranking.level[rid]].append(inside)
    return key(tuple(math.fsum(c) for c in cost))


def brute_best(tmap, start, goal, ranking):
    paths = list(nx.all_simple_paths(tmap.graph, start, goal))
    if start == goal:
        paths = [[start]]
    return min((brute_cost(tmap, p, ranking) for p in paths), default=None)


@st.composite
def problems(draw, grid=False):
    tmap = draw(small_maps(grid=grid))
    start, goal = draw(st.sampled_from(tmap.places)), draw(st.sampled_from(tmap.places))
    ranking = draw(st.none() | rankings_for(tmap.region_ids))
    return tmap, start, goal, ranking


def check_optimal(tmap, start, goal, ranking):
    best = brute_best(tmap, start, goal, ranking)
    if best is None:
        with pytest.raises(NoRoute):
            search(tmap, start, goal, ranking)
        return
    route = search(tmap, start, goal, ranking)
    assert route.places[0] == start and route.places[-1] == goal
    assert all(tmap.has_edge(u, v) for u, v in route.edges), "the route is a walk on the map"
    assert len(set(route.places)) == len(route.places)
    assert route.cost == brute_cost(tmap, route.places, ranking) == best
    assert route.length == pytest.approx(sum(tmap.length(u, v) for u, v in route.edges))


@given(problems())
def test_the_route_is_lexicographically_optimal_on_random_maps(problem):
    check_optimal(*problem)


@given(problems(grid=True))
def test_the_route_is_optimal_where_many_routes_tie_exactly(problem):
    check_optimal(*problem)


@given(problems())
def test_the_heuristic_changes_nothing_but_speed(problem):
    tmap, start, goal, ranking = problem
    assume(nx.has_path(tmap.graph, start, goal))
    assert search(tmap, start, goal, ranking).cost == search(tmap, start, goal, ranking, heuristic=False).cost


def round_off_map(sticker_on_split: bool) -> TopologicalMap:
    """Two routes that cross ``wet`` along the same diagonal: once in three edges, once in one.

    In exact arithmetic both crossings are equally long, and so are both routes; in floats
    the split crossing comes out longer in the last bit. A sticker below ``len`` lies on one.
    """
    k = 0.37
    places = {
        "s": (-2, -2), "g": (5, -2),
        "p0": (0.0, 0.0), "p1": (0.3, 0.3 * k), "p2": (1.7, 1.7 * k), "p3": (3.0, 3 * k),
        "q0": (0.0, -5.0), "q3": (3.0, -5 + 3 * k),
    }
    edges = [
        ("s", "p0", 1.0), ("p0", "p1"), ("p1", "p2"), ("p2", "p3"), ("p3", "g", 1.0),
        ("s", "q0", 1.0), ("q0", "q3"), ("q3", "g", 1.0),
    ]
    sticker = rect(1.4, 0.3, 1.6, 0.9) if sticker_on_split else rect(1.4, -4.9, 1.6, -4.3)
    return TopologicalMap(places, edges, [Region("wet", rect(0, -5.5, 3, 1.5)), Region("sticker", sticker)])


@pytest.mark.parametrize("sticker_on_split", [True, False])
def test_routes_equal_but_for_round_off_are_not_ordered_by_it(sticker_on_split):
    tmap = round_off_map(sticker_on_split)
    split = math.fsum(tmap.e("wet", u, v) for u, v in [("p0", "p1"), ("p1", "p2"), ("p2", "p3")])
    whole = tmap.e("wet", "q0", "q3")
    assert split != whole and abs(split - whole) < 1e-12  # the round-off is real
    # wet and len tie in exact arithmetic, so the sticker below len must decide
    route = search(tmap, "s", "g", "wet > len > sticker")
    assert "sticker" not in route.inside
    assert route.places[1] == ("q0" if sticker_on_split else "p0")
    assert route.cost[0] == round(whole / QUANTUM)


def test_a_region_above_len_is_avoided_and_below_len_is_crossed():
    tmap = load_map(EXAMPLES / "corridor.yaml")
    around = search(tmap, "entrance", "backroom", "wet > len > sticker")
    through = search(tmap, "entrance", "backroom", "len > wet = sticker")
    assert "wet" not in around.inside and around.length == pytest.approx(36.0)
    assert through.places == ("entrance", "aisle", "backroom")
    assert through.inside == {"wet": pytest.approx(2.0)}


def test_when_every_route_crosses_the_lesser_region_is_crossed():
    tmap = load_map(EXAMPLES / "forced.yaml")
    assert search(tmap, "dock", "ward", "ladder > wet > len").places == ("dock", "south", "ward")
    assert search(tmap, "dock", "ward", "wet > ladder > len").places == ("dock", "north", "ward")


def test_tied_regions_add_up_in_one_component():
    tmap = load_map(EXAMPLES / "tie.yaml")
    tied = search(tmap, "a", "d", "box = ladder > len")
    assert tied.crossed() == {"box"}  # less length inside than the ladder crossing
    assert search(tmap, "a", "d", "box > ladder > len").crossed() == {"ladder"}


def test_no_route_is_its_own_exception_raised_after_checking_input():
    tmap = TopologicalMap({"a": (0, 0), "b": (1, 0), "c": (5, 5)}, [("a", "b")])
    with pytest.raises(NoRoute, match="no route from 'a' to 'c'"):
        search(tmap, "a", "c")
    with pytest.raises(MapError, match="goal 'z' is not a place"):
        search(tmap, "a", "z")
    with pytest.raises(RankingError, match="names 'wet'"):
        search(tmap, "a", "b", "wet > len")


class Spot:
    """A place id that cannot be ordered (no __lt__), like networkx's test for astar."""

    def __init__(self, name):
        self.name = name

    def __repr__(self):
        return f"Spot({self.name})"


def test_unorderable_place_ids_work():
    s, a, b, g = Spot("s"), Spot("a"), Spot("b"), Spot("g")
    graph = nx.Graph()
    for spot, xy in ((s, (0, 0)), (a, (1, 1)), (b, (1, -1)), (g, (2, 0))):
        graph.add_node(spot, pos=xy)
    graph.add_edges_from([(s, a), (a, g), (s, b), (b, g)])
    tmap = TopologicalMap.from_graph(graph, [Region("r", rect(0.8, 0.5, 1.2, 1.5))])
    route = search(tmap, s, g, "r > len")
    assert route.places == (s, b, g)
    tied = search(tmap, s, g)  # both routes have the same length: the tie never compares places
    assert tied.places[0] is s and tied.places[-1] is g


def test_start_equal_to_goal_is_the_empty_route():
    tmap = load_map(EXAMPLES / "corridor.yaml")
    route = search(tmap, "aisle", "aisle", "wet > len > sticker")
    assert route.places == ("aisle",) and route.length == 0.0


def test_an_edge_shorter_than_its_places_distance_keeps_the_search_exact():
    # the heuristic is scaled down so it stays admissible
    tmap = TopologicalMap({"s": (0, 0), "m": (5, 5), "g": (10, 0)}, [("s", "g"), ("s", "m", 1), ("m", "g", 1)])
    assert tmap.heuristic_scale < 1
    assert search(tmap, "s", "g").places == ("s", "m", "g")


def test_len_first_ranking_lets_regions_break_exact_length_ties_only():
    tmap = load_map(EXAMPLES / "tie.yaml")
    route = search(tmap, "a", "d", Ranking(((LEN,), ("box", "ladder"))))
    assert route.crossed() == {"box"}
