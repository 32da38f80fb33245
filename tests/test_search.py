"""Lexicographic A*: optimal against brute force over all simple paths, exact under round-off."""

from __future__ import annotations

import math
from fractions import Fraction

import networkx as nx
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from cors import (
    LEN,
    MapError,
    NoRoute,
    Ranking,
    RankingError,
    Region,
    TopologicalMap,
    load_map,
    search,
)
from cors.core.search import first_optimal_route, route_on
from cors.maps.geometry import length_inside, rect
from tests.conftest import EXAMPLES
from tests.strategies import maps_and_edges, rankings_for


def q(metres: float) -> int:
    """Metres in whole micrometres, rounded half to even, in exact rational arithmetic."""
    return round(Fraction(metres) * 1_000_000)


def own_length(edge, places) -> float:
    """The length of an edge of the input list, from the input alone."""
    rest = list(edge[2:])
    attrs = rest.pop() if rest and isinstance(rest[-1], dict) else {}
    if rest:
        return rest[0]
    pts = attrs.get("path") or [places[edge[0]], places[edge[1]]]
    return math.fsum(math.dist(a, b) for a, b in zip(pts, pts[1:]))


def own_inside(edge, places, shape, length) -> float:
    """``e_r`` of an input edge: its segments ∩ the region, scaled to the edge's length."""
    attrs = edge[-1] if isinstance(edge[-1], dict) else {}
    pts = attrs.get("path") or [places[edge[0]], places[edge[1]]]
    if len(pts) == 2:
        return length_inside(pts[0], pts[1], shape, length)
    natural = math.fsum(math.dist(a, b) for a, b in zip(pts, pts[1:]))
    inside = math.fsum(length_inside(a, b, shape) for a, b in zip(pts, pts[1:]))
    return length * (inside / natural) if length != natural else inside


def arcs_of(tmap: TopologicalMap, edges) -> dict:
    """``{(u, v): edge}`` for every direction an input edge may be taken in."""
    places = {p: tmap.position(p) for p in tmap.places}
    out = {}
    for edge in edges:
        attrs = edge[-1] if isinstance(edge[-1], dict) else {}
        out[(edge[0], edge[1])] = edge
        if not attrs.get("oneway"):
            out[(edge[1], edge[0])] = edge
    return out, places


def brute_cost(tmap: TopologicalMap, edges, path, ranking: Ranking | None) -> tuple[int, ...]:
    """The vector cost of ``path`` from the input and the geometry alone: per edge its length
    and its length inside each region in whole micrometres (exact arithmetic), summed."""
    arcs, places = arcs_of(tmap, edges)
    n, len_at = (1, 0) if ranking is None else (len(ranking.groups), ranking.len_level)
    cost = [0] * n
    for u, v in zip(path, path[1:]):
        edge = arcs[(u, v)]
        d = own_length(edge, places)
        cost[len_at] += q(d)
        if ranking is not None:
            for rid, region in tmap.regions.items():
                inside = own_inside(edge, places, region.shape, d)
                if inside > 0:
                    cost[ranking.level[rid]] += q(inside)
    return tuple(cost)


def brute_best(tmap, edges, start, goal, ranking):
    """The cheapest cost over every simple path that follows the input edges' directions."""
    arcs, _ = arcs_of(tmap, edges)
    graph = nx.DiGraph(list(arcs))
    graph.add_nodes_from(tmap.places)
    paths = [[start]] if start == goal else list(nx.all_simple_paths(graph, start, goal))
    return min((brute_cost(tmap, edges, p, ranking) for p in paths), default=None)


@st.composite
def problems(draw, grid=False, directed=False):
    tmap, edges = draw(maps_and_edges(grid=grid, directed=directed))
    start, goal = draw(st.sampled_from(tmap.places)), draw(st.sampled_from(tmap.places))
    ranking = draw(st.none() | rankings_for(tmap.region_ids))
    return tmap, edges, start, goal, ranking


def check_optimal(tmap, edges, start, goal, ranking):
    best = brute_best(tmap, edges, start, goal, ranking)
    for method in ("astar", "levels"):
        check_route(tmap, edges, start, goal, ranking, best, method)


def check_route(tmap, edges, start, goal, ranking, best, method):
    if best is None:
        with pytest.raises(NoRoute):
            search(tmap, start, goal, ranking, method=method)
        return
    route = search(tmap, start, goal, ranking, method=method)
    assert route.places[0] == start and route.places[-1] == goal
    arcs, _ = arcs_of(tmap, edges)
    assert all((u, v) in arcs for u, v in route.edges), "the route follows edges in their direction"
    assert len(set(route.places)) == len(route.places)
    assert route.cost == brute_cost(tmap, edges, route.places, ranking) == best
    assert route.length == pytest.approx(sum(tmap.length(u, v) for u, v in route.edges))


@given(problems())
def test_the_route_is_lexicographically_optimal_on_random_maps(problem):
    check_optimal(*problem)


@given(problems(grid=True))
def test_the_route_is_optimal_where_many_routes_tie_exactly(problem):
    check_optimal(*problem)


@given(problems(directed=True))
def test_the_route_is_optimal_on_maps_with_one_way_and_polyline_edges(problem):
    check_optimal(*problem)


@given(problems(grid=True, directed=True))
def test_the_route_is_optimal_on_directed_grids(problem):
    check_optimal(*problem)


@given(problems())
def test_the_heuristic_changes_nothing_but_speed(problem):
    tmap, _, start, goal, ranking = problem
    assume(nx.has_path(tmap.graph, start, goal))
    assert (
        search(tmap, start, goal, ranking).cost
        == search(tmap, start, goal, ranking, heuristic=False).cost
    )


@given(problems(grid=True, directed=True))
def test_first_optimal_route_is_the_first_optimal_route_in_place_order_whatever_the_edge_order(
    problem,
):
    tmap, edges, start, goal, ranking = problem
    best = brute_best(tmap, edges, start, goal, ranking)
    maps = [
        TopologicalMap({p: tmap.position(p) for p in tmap.places}, es, list(tmap.regions.values()))
        for es in (edges, edges[::-1])
    ]
    if best is None:
        for m in maps:
            with pytest.raises(NoRoute):
                first_optimal_route(m, start, goal, ranking)
        return
    arcs, _ = arcs_of(tmap, edges)
    graph = nx.DiGraph(list(arcs))
    graph.add_nodes_from(tmap.places)
    paths = [[start]] if start == goal else list(nx.all_simple_paths(graph, start, goal))
    order = {p: i for i, p in enumerate(tmap.places)}
    first = min(
        (p for p in paths if brute_cost(tmap, edges, p, ranking) == best),
        key=lambda path: [order[p] for p in path],
    )
    for m in maps:
        route = first_optimal_route(m, start, goal, ranking)
        assert list(route.places) == first and route.cost == best


def round_off_map(sticker_on_split: bool) -> TopologicalMap:
    """Two routes that cross ``wet`` along parallel diagonals: once in three edges, once in one.

    Both crossings are 4 m long; in floats one part of the split crossing comes out longer in
    the last bit. Every part is a whole number of micrometres, so the integer costs tie and
    a sticker below ``len`` on one route decides.
    """
    places = {
        "s": (-2, -2),
        "g": (5, -2),
        "p0": (0.0, 0.0),
        "p1": (0.8, 0.6),
        "p2": (2.4, 1.8),
        "p3": (3.2, 2.4),
        "q0": (0.0, -5.0),
        "q3": (3.2, -2.6),
    }
    edges = [
        ("s", "p0", 1.0),
        ("p0", "p1"),
        ("p1", "p2"),
        ("p2", "p3"),
        ("p3", "g", 1.0),
        ("s", "q0", 1.0),
        ("q0", "q3"),
        ("q3", "g", 1.0),
    ]
    sticker = rect(1.5, 1.0, 1.7, 1.4) if sticker_on_split else rect(1.5, -4.0, 1.7, -3.6)
    return TopologicalMap(
        places, edges, [Region("wet", rect(0, -5.5, 3.2, 2.5)), Region("sticker", sticker)]
    )


@pytest.mark.parametrize("sticker_on_split", [True, False])
@pytest.mark.parametrize("method", ["astar", "levels"])
def test_routes_equal_but_for_round_off_are_not_ordered_by_it(sticker_on_split, method):
    tmap = round_off_map(sticker_on_split)
    assert tmap.length("p2", "p3") != 1.0  # the round-off is real
    route = search(tmap, "s", "g", "wet > len > sticker", method=method)
    assert "sticker" not in route.inside
    assert route.places[1] == ("q0" if sticker_on_split else "p0")
    assert route.cost[0] == 4_000_000


@pytest.mark.parametrize("method", ["astar", "levels"])
def test_a_split_crossing_costs_the_sum_of_its_rounded_parts(method):
    # wet spans x in [0, 1.0000012]: crossed in two parts of 0.5000006 m (500001 quanta
    # each) along y = 0, or whole (1.0000012 m, 1000001 quanta) along y = 1
    places = {
        "s": (-1, 0),
        "a": (0, 0),
        "m": (0.5000006, 0),
        "b": (1.0000012, 0),
        "g": (2, 0),
        "c": (0, 1),
        "d": (1.0000012, 1),
    }
    edges = [("s", "a"), ("a", "m"), ("m", "b"), ("b", "g"), ("s", "c"), ("c", "d"), ("d", "g")]
    tmap = TopologicalMap(places, edges, [Region("wet", rect(0, -0.5, 1.0000012, 1.5))])
    around = search(tmap, "s", "g", "wet > len", method=method)
    assert around.places == ("s", "c", "d", "g")  # one quantum less wet
    assert around.cost[0] == 1000001
    split = search(tmap, "s", "g", "len > wet", method=method)
    assert split.places == ("s", "a", "m", "b", "g") and split.cost[1] == 1000002


def worse_label_first_map():
    """A map on which A* reaches ``a`` first along a label one quantum worse at the top level.

    s → p costs nothing at the top level, so p is settled before q (1 m of wet on s → q);
    p → a puts 1.000001 m of spill on the label at a, and only then does q → a bring the
    label that is better by exactly one micrometre there, though 6 m longer.
    """
    places = {"s": (0, 0), "p": (1, 0), "a": (3, 0), "g": (4, 0), "q": (0, -3)}
    edges = [
        ("s", "p"),
        ("p", "a"),
        ("a", "g"),
        ("s", "q"),
        ("q", "a", {"path": [(0, -3), (3, -3), (3, 0)]}),
    ]
    regions = [
        Region("spill", rect(1.5, -0.5, 2.500001, 0.5)),
        Region("wet", rect(-0.5, -2.0, 0.5, -1.0)),
    ]
    return TopologicalMap(places, edges, regions), edges


def test_a_label_better_by_one_quantum_replaces_the_worse_label_that_came_first():
    tmap, edges = worse_label_first_map()
    ranking = Ranking.parse("spill = wet > len")
    assert brute_cost(tmap, edges, ["s", "p", "a", "g"], ranking) == (1_000_001, 4_000_000)
    best = brute_best(tmap, edges, "s", "g", ranking)
    assert best == (1_000_000, 10_000_000)
    astar = search(tmap, "s", "g", ranking, method="astar")
    # exactly the optimum, as the level search and the enumeration have it: costs compare
    # exactly, so no tolerance lets the earlier, worse label stand
    assert astar.cost == search(tmap, "s", "g", ranking, method="levels").cost == best
    assert astar.places == ("s", "q", "a", "g")


@pytest.mark.parametrize("method", ["astar", "levels"])
def test_an_edge_in_two_tied_regions_counts_both(method):
    # s-g lies in a and in b for 1 m each (2 m at their level); s-m-g crosses c for 1.5 m
    # and a and b for about 0.05 m each: it is the cheaper, though it is the longer
    places = {"s": (0, 0), "g": (2, 0), "m": (1, 3)}
    regions = [
        Region("a", rect(0, -0.05, 1, 0.05)),
        Region("b", rect(1, -0.05, 2, 0.05)),
        Region("c", rect(0, 1, 1, 1 + 1.5 * 3 / math.sqrt(10))),
    ]
    tmap = TopologicalMap(places, [("s", "g"), ("s", "m"), ("m", "g")], regions)
    assert tmap.inside("s", "g") == {"a": 1.0, "b": 1.0}
    assert tmap.e("c", "s", "m") == pytest.approx(1.5)
    route = search(tmap, "s", "g", "a = b = c > len", method=method)
    assert route.places == ("s", "m", "g")
    assert 1_500_000 < route.cost[0] < 1_700_000


@pytest.mark.parametrize("method", ["astar", "levels"])
def test_a_shortened_edge_far_from_the_goal_does_not_mislead_the_heuristic(method):
    # s -> m -> g is 2 m long, but m lies 10 m beyond the goal: unscaled, h(m) = 10 m > 2 m
    tmap = TopologicalMap(
        {"s": (0, 0), "g": (10, 0), "m": (20, 0)}, [("s", "g"), ("s", "m", 1), ("m", "g", 1)]
    )
    assert search(tmap, "s", "g", method=method).places == ("s", "m", "g")
    assert search(tmap, "s", "g", heuristic=False, method=method).places == ("s", "m", "g")


@pytest.mark.parametrize("method", ["astar", "levels"])
def test_one_way_edges_are_never_taken_against_their_direction(method):
    places = {"a": (0, 0), "b": (1, 0), "c": (1, 5)}
    tmap = TopologicalMap(places, [("a", "b", {"oneway": True}), ("b", "c"), ("c", "a")])
    assert tmap.directed and tmap.has_edge("a", "b") and not tmap.has_edge("b", "a")
    assert tmap.successors("b") == ["c"]
    assert search(tmap, "a", "b", method=method).places == ("a", "b")
    assert search(tmap, "b", "a", method=method).places == ("b", "c", "a")
    with pytest.raises(MapError, match="no edge from 'b' to 'a'"):
        route_on(tmap, ["b", "a"])
    back = TopologicalMap(places, [("a", "b", {"oneway": True}), ("b", "a", 3.0, {"oneway": True})])
    assert back.length("a", "b") == 1.0 and back.length("b", "a") == 3.0
    with pytest.raises(NoRoute):
        search(TopologicalMap(places, [("a", "b")], directed=True), "b", "a")


@pytest.mark.parametrize("method", ["astar", "levels"])
def test_a_region_above_len_is_avoided_and_below_len_is_crossed(method):
    tmap = load_map(EXAMPLES / "corridor.yaml")
    around = search(tmap, "entrance", "backroom", "wet > len > sticker", method=method)
    through = search(tmap, "entrance", "backroom", "len > wet = sticker", method=method)
    assert "wet" not in around.inside and around.length == pytest.approx(36.0)
    assert through.places == ("entrance", "aisle", "backroom")
    assert through.inside == {"wet": pytest.approx(2.0)}


@pytest.mark.parametrize("method", ["astar", "levels"])
def test_when_every_route_crosses_the_lesser_region_is_crossed(method):
    tmap = load_map(EXAMPLES / "forced.yaml")
    assert search(tmap, "dock", "ward", "ladder > wet > len", method=method).places == (
        "dock",
        "south",
        "ward",
    )
    assert search(tmap, "dock", "ward", "wet > ladder > len", method=method).places == (
        "dock",
        "north",
        "ward",
    )


@pytest.mark.parametrize("method", ["astar", "levels"])
def test_tied_regions_add_up_in_one_component(method):
    tmap = load_map(EXAMPLES / "tie.yaml")
    tied = search(tmap, "a", "d", "box = ladder > len", method=method)
    assert tied.crossed() == {"box"}  # less length inside than the ladder crossing
    assert search(tmap, "a", "d", "box > ladder > len", method=method).crossed() == {"ladder"}


@pytest.mark.parametrize("method", ["astar", "levels"])
def test_no_route_is_its_own_exception_raised_after_checking_input(method):
    tmap = TopologicalMap({"a": (0, 0), "b": (1, 0), "c": (5, 5)}, [("a", "b")])
    with pytest.raises(NoRoute, match="no route from 'a' to 'c'"):
        search(tmap, "a", "c", method=method)
    with pytest.raises(MapError, match="goal 'z' is not a place"):
        search(tmap, "a", "z", method=method)
    with pytest.raises(RankingError, match="names 'wet'"):
        search(tmap, "a", "b", "wet > len", method=method)


class Spot:
    """A place id that cannot be ordered (no __lt__), like networkx's test for astar."""

    def __init__(self, name):
        self.name = name

    def __repr__(self):
        return f"Spot({self.name})"


@pytest.mark.parametrize("method", ["astar", "levels"])
def test_unorderable_place_ids_work(method):
    s, a, b, g = Spot("s"), Spot("a"), Spot("b"), Spot("g")
    graph = nx.Graph()
    for spot, xy in ((s, (0, 0)), (a, (1, 1)), (b, (1, -1)), (g, (2, 0))):
        graph.add_node(spot, pos=xy)
    graph.add_edges_from([(s, a), (a, g), (s, b), (b, g)])
    tmap = TopologicalMap.from_graph(graph, [Region("r", rect(0.8, 0.5, 1.2, 1.5))])
    route = search(tmap, s, g, "r > len", method=method)
    assert route.places == (s, b, g)
    tied = search(
        tmap, s, g, method=method
    )  # both routes have the same length: the tie never compares places
    assert tied.places[0] is s and tied.places[-1] is g


@pytest.mark.parametrize("method", ["astar", "levels"])
def test_start_equal_to_goal_is_the_empty_route(method):
    tmap = load_map(EXAMPLES / "corridor.yaml")
    route = search(tmap, "aisle", "aisle", "wet > len > sticker", method=method)
    assert route.places == ("aisle",) and route.length == 0.0


def test_an_edge_shorter_than_its_places_distance_keeps_the_search_exact():
    # the heuristic is scaled down so it stays admissible
    tmap = TopologicalMap(
        {"s": (0, 0), "m": (5, 5), "g": (10, 0)}, [("s", "g"), ("s", "m", 1), ("m", "g", 1)]
    )
    assert tmap.heuristic_scale < 1
    assert search(tmap, "s", "g").places == ("s", "m", "g")


@pytest.mark.parametrize("method", ["astar", "levels"])
def test_len_first_ranking_lets_regions_break_exact_length_ties_only(method):
    tmap = load_map(EXAMPLES / "tie.yaml")
    route = search(tmap, "a", "d", Ranking(((LEN,), ("box", "ladder"))))
    assert route.crossed() == {"box"}


def test_the_level_search_returns_an_optimal_route_with_the_fewest_edges():
    # two routes of exactly 2 m: one edge of a set length, or two straight edges
    tmap = TopologicalMap(
        {"s": (0, 0), "m": (1, 0), "g": (2, 0)}, [("s", "m"), ("m", "g"), ("s", "g", 2.0)]
    )
    assert search(tmap, "s", "g", method="levels").places == ("s", "g")
    with pytest.raises(ValueError, match="method must be"):
        search(tmap, "s", "g", method="fast")


def test_large_maps_are_searched_by_levels_with_the_same_costs_as_astar():
    side = 50  # 2500 places: method="auto" takes the level search
    places = {(i, j): (float(i), float(j)) for i in range(side) for j in range(side)}
    edges = [((i, j), (i + 1, j)) for i in range(side - 1) for j in range(side)]
    edges += [
        ((i, j), (i, j + 1), {"oneway": (i + j) % 3 == 0})
        for i in range(side)
        for j in range(side - 1)
    ]
    regions = [Region(f"r{k}", rect(3 + 9 * k, 2 + 4 * k, 9 + 9 * k, 30 - 2 * k)) for k in range(5)]
    tmap = TopologicalMap(places, edges, regions)
    ranking = "r0 > r1 = r2 > len > r3 > r4"
    for start, goal in [((0, 0), (49, 49)), ((49, 0), (0, 49)), ((10, 40), (45, 3))]:
        auto = search(tmap, start, goal, ranking)
        astar = search(tmap, start, goal, ranking, method="astar")
        assert auto.cost == astar.cost
        assert all(tmap.has_edge(u, v) for u, v in auto.edges)


# -- the map's arrays, as the search reads them ----------------------------------------------


def test_the_maps_arrays_are_read_only():
    tmap = load_map(EXAMPLES / "corridor.yaml")
    arrays = tmap.arrays
    names = ("xy", "edge_u", "length", "q_len", "arc_src", "arc_ptr", "in_ptr", "in_len", "q_in")
    for name in names:
        with pytest.raises(ValueError, match="read-only"):
            getattr(arrays, name)[0] = 0
    with pytest.raises(AttributeError):
        arrays.length = arrays.length * 2  # type: ignore[misc]


@given(maps_and_edges(directed=True))
def test_the_maps_arrays_describe_the_same_graph_as_its_methods(problem):
    tmap, _ = problem
    a = tmap.arrays
    assert list(a.places) == tmap.places and list(a.region_ids) == tmap.region_ids
    edges = zip(a.edge_u.tolist(), a.edge_v.tolist(), a.length.tolist())
    assert [(a.places[u], a.places[v], d) for u, v, d in edges] == list(tmap.edges())
    for i, u in enumerate(a.places):
        assert [a.places[v] for v, _ in a.arcs[i]] == tmap.successors(u)
        for v, e in a.arcs[i]:
            assert a.length[e] == tmap.length(u, a.places[v])
            entries = range(a.in_ptr[e], a.in_ptr[e + 1])
            inside = {a.region_ids[a.in_region[k]]: a.in_len[k] for k in entries}
            assert inside == dict(tmap.inside(u, a.places[v]))
