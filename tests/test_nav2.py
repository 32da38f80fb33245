"""Nav2 Route Server GeoJSON route graphs: reading, one-way planning, exact round trips."""

from __future__ import annotations

import copy
import json
import math
from itertools import pairwise
from pathlib import Path

import networkx as nx
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from cors import MapError, NoRoute, load_map, search
from cors.maps.files import load_regions
from cors.maps.nav2 import (
    is_virtual,
    map_from_geojson,
    map_to_geojson,
    nav2_route,
    parse_geojson,
    route_feature,
)
from tests.conftest import EXAMPLES
from tests.strategies import nav2_graphs


def node(nid, x, y, **props):
    return {
        "type": "Feature",
        "geometry": {"type": "Point", "coordinates": [x, y]},
        "properties": {"id": nid, "frame": "map", **props},
    }


def edge(eid, start, end, *points, **props):
    return {
        "type": "Feature",
        "geometry": {"type": "MultiLineString", "coordinates": [[list(p) for p in points]]},
        "properties": {"id": eid, "startid": start, "endid": end, **props},
    }


def polygon(rid, ring, **props):
    return {
        "type": "Feature",
        "geometry": {"type": "Polygon", "coordinates": [[list(p) for p in ring]]},
        "properties": {"region": rid, **props},
    }


# A Nav2 route graph in the Route Server's sample-graph shape (nav2_route/graphs/
# sample_graph.geojson): nodes with frame, metadata and operations; MultiLineString edges
# with cost, overridable, metadata and operations, one feature per direction. A two-way
# corridor 0-1 (edges 10, 11), a one-way lane 1 -> 2 (12) and 3 -> 0 (15), a bent
# two-way passage 2-3 through (5, 12) (13, 14), a dock 4 (16, 17), a self-loop at 2 (18),
# and two regions: water on the corridor and a ramp on the bend.
SAMPLE = {
    "type": "FeatureCollection",
    "name": "graph",
    "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::3857"}},
    "features": [
        node(
            0,
            0.0,
            0.0,
            name="entrance",
            metadata={"region": {"class_type": "hall"}},
            operations={"stop": {"type": "stop", "trigger": "NODE", "metadata": {"wait_for": 5.0}}},
        ),
        node(1, 10.0, 0.0),
        node(2, 10.0, 10.0),
        node(3, 0.0, 10.0),
        node(4, 20.0, 0.0),
        edge(
            10,
            0,
            1,
            (0, 0),
            (10, 0),
            cost=10.0,
            overridable=False,
            metadata={"aisle_number": 14, "speed_limit": 0.85},
            operations={
                "open_door": {
                    "type": "open_door",
                    "trigger": "ON_ENTER",
                    "metadata": {"door_id": 54},
                }
            },
        ),
        edge(11, 1, 0, (10, 0), (0, 0), cost=0.0, overridable=True),
        edge(12, 1, 2, (10, 0), (10, 10), cost=0.0, overridable=True),
        edge(13, 2, 3, (10, 10), (5, 12), (0, 10), cost=0.0, overridable=True),
        edge(14, 3, 2, (0, 10), (5, 12), (10, 10), cost=0.0, overridable=True),
        edge(15, 3, 0, (0, 10), (0, 0), cost=0.0, overridable=True),
        edge(16, 1, 4, (10, 0), (15, 0.5), (20, 0), cost=0.0, overridable=True),
        edge(17, 4, 1, (20, 0), (15, -0.5), (10, 0), cost=0.0, overridable=True),
        edge(18, 2, 2, (10, 10), (11, 11), (10, 10), cost=0.0, overridable=True),
        polygon("wet", [(4, -1), (6, -1), (6, 1), (4, 1), (4, -1)], text="Water covers the tiles."),
        polygon(
            "ramp", [(4, 11), (6, 11), (6, 13), (4, 13), (4, 11)], text="A steep ramp.", level=2
        ),
    ],
}
BEND = 2 * math.hypot(5, 2)  # the polyline 2 -> (5, 12) -> 3
SELF_LOOP = 13  # the index of feature 18, the self-loop


def write(tmp_path, data, name="graph.geojson"):
    path = tmp_path / name
    path.write_text(json.dumps(data))
    return path


@pytest.fixture
def sample(tmp_path):
    return write(tmp_path, SAMPLE)


def arcs(tmap):
    """Every direction an edge can be driven: {(u, v): (length, {region: e_r})}."""
    out = {}
    for u in tmap.places:
        for v in tmap.successors(u):
            out[(u, v)] = (
                round(tmap.length(u, v), 9),
                {r: round(m, 9) for r, m in tmap.inside(u, v).items()},
            )
    return out


def same_map(a, b):
    assert a.places == b.places
    assert [a.position(p) for p in a.places] == [b.position(p) for p in b.places]
    assert [a.name(p) for p in a.places] == [b.name(p) for p in b.places]
    assert arcs(a) == arcs(b)
    assert {r: (g.text, g.images, g.shape.wkt) for r, g in a.regions.items()} == {
        r: (g.text, g.images, g.shape.wkt) for r, g in b.regions.items()
    }


# -- reading ---------------------------------------------------------------------------


def test_node_ids_become_place_ids_and_edges_are_directed_as_written(sample):
    tmap = load_map(sample)
    assert tmap.places == ["0", "1", "2", "3", "4"]
    assert tmap.name("0") == "entrance"
    assert tmap.has_edge("1", "2") and not tmap.has_edge("2", "1")
    assert tmap.has_edge("3", "0") and not tmap.has_edge("0", "3")
    assert tmap.has_edge("0", "1") and tmap.has_edge("1", "0")


def test_edge_length_and_in_region_length_follow_the_polyline(sample):
    tmap = load_map(sample)
    assert tmap.length("2", "3") == pytest.approx(BEND)
    assert tmap.length("1", "4") == pytest.approx(2 * math.hypot(5, 0.5))
    # the chord from 2 to 3 runs along y = 10 and misses the ramp; the polyline crosses it
    assert tmap.e("ramp", "2", "3") == pytest.approx(2 * math.hypot(1, 0.4))
    assert tmap.e("ramp", "3", "2") == pytest.approx(2 * math.hypot(1, 0.4))
    assert tmap.e("wet", "0", "1") == pytest.approx(2.0)


def test_node_and_edge_properties_are_kept_as_metadata(sample):
    tmap = load_map(sample)
    assert tmap.place_meta("0")["nav2"]["operations"]["stop"]["metadata"] == {"wait_for": 5.0}
    attrs = tmap.edge_attrs("0", "1")
    assert attrs["id"] == 10
    assert attrs["meta"]["nav2"]["metadata"] == {"aisle_number": 14, "speed_limit": 0.85}
    assert attrs["meta"]["nav2"]["cost"] == 10.0
    assert tmap.edge_attrs("1", "0")["id"] == 11
    assert tmap.regions["ramp"].meta == {"level": 2}


def test_a_self_loop_is_dropped_with_a_warning_that_names_it(sample):
    tmap = load_map(sample)
    assert not tmap.has_edge("2", "2")
    loops = [w for w in tmap.warnings if "self-loop" in w]
    assert loops == [
        f"feature {SELF_LOOP} (edge id 18): self-loop at node 2 dropped (a route never returns to a place)"
    ]


def test_an_edge_without_coordinates_is_straight(tmp_path):
    data = copy.deepcopy(SAMPLE)
    data["features"][6]["geometry"] = {"type": "MultiLineString"}  # edge 11, 1 -> 0
    tmap = load_map(write(tmp_path, data))
    assert tmap.length("1", "0") == 10.0 and tmap.e("wet", "1", "0") == pytest.approx(2.0)
    del data["features"][SELF_LOOP]
    assert map_to_geojson(tmap) == data  # written back without coordinates


def test_a_linestring_edge_is_read_like_a_multilinestring(tmp_path):
    data = copy.deepcopy(SAMPLE)
    data["features"][8]["geometry"] = {
        "type": "LineString",
        "coordinates": [[10, 10], [5, 12], [0, 10]],
    }
    tmap = load_map(write(tmp_path, data))
    assert tmap.length("2", "3") == pytest.approx(BEND)
    assert map_to_geojson(tmap)["features"][8]["geometry"] == data["features"][8]["geometry"]


def test_a_json_file_holding_a_feature_collection_is_read_as_nav2(tmp_path):
    tmap = load_map(write(tmp_path, SAMPLE, "graph.json"))
    assert tmap.has_edge("1", "2") and not tmap.has_edge("2", "1")


def test_a_place_property_names_the_place(tmp_path):
    data = copy.deepcopy(SAMPLE)
    data["features"][4]["properties"]["place"] = "dock"
    tmap = load_map(write(tmp_path, data))
    assert "dock" in tmap.places and tmap.has_edge("1", "dock")


# -- planning respects direction -------------------------------------------------------


def test_a_route_never_takes_a_one_way_edge_against_its_direction(sample):
    tmap = load_map(sample)
    back = search(tmap, "2", "1")
    assert back.places == ("2", "3", "0", "1")  # not the 10 m lane 1 -> 2 driven backwards
    assert back.length == pytest.approx(BEND + 20)
    assert search(tmap, "0", "3").places == ("0", "1", "2", "3")


def test_the_ranking_reads_in_region_lengths_along_polylines(sample):
    tmap = load_map(sample)
    route = search(tmap, "4", "3", "ramp > len > wet")
    # the only way to 3 is over the bend, so the ramp cannot be avoided; wet is cheap
    assert route.places == ("4", "1", "2", "3")
    assert route.inside["ramp"] == pytest.approx(2 * math.hypot(1, 0.4))


def multidigraph(edges):
    """The oracle: Nav2's graph as a networkx MultiDiGraph, every edge feature one edge."""
    graph = nx.MultiDiGraph()
    for start, end, length in edges:
        graph.add_edge(str(start), str(end), weight=length)
    return graph


def feature_ends(collection):
    """{feature index: (startid, endid, id)} of every edge feature."""
    return {
        i: (f["properties"]["startid"], f["properties"]["endid"], f["properties"]["id"])
        for i, f in enumerate(collection["features"])
        if f["geometry"]["type"] in ("LineString", "MultiLineString")
    }


@given(nav2_graphs(), st.data())
def test_routes_on_graphs_made_by_nav2s_rules_are_shortest_and_follow_edge_directions(graph, data):
    collection, edges = graph
    tmap = map_from_geojson(collection)  # every graph Nav2 loads, loads
    reference = multidigraph(edges)
    nodes = sorted(
        {
            str(f["properties"]["id"])
            for f in collection["features"]
            if f["geometry"]["type"] == "Point"
        }
    )
    start, goal = data.draw(st.sampled_from(nodes)), data.draw(st.sampled_from(nodes))
    if start not in reference or goal not in reference or not nx.has_path(reference, start, goal):
        if start != goal:
            with pytest.raises(NoRoute):
                search(tmap, start, goal)
        return
    route = search(tmap, start, goal)
    named = nav2_route(tmap, route.places)
    assert named.places[0] == start and named.places[-1] == goal
    assert all(not is_virtual(tmap, p) for p in named.places)
    ends = feature_ends(collection)
    for (a, b), eid, feature in zip(pairwise(named.nodes), named.edges, named.features):
        assert ends[feature] == (a, b, eid)  # an edge feature from a to b: never against it
    assert route.length == pytest.approx(nx.dijkstra_path_length(reference, start, goal))


@given(nav2_graphs())
def test_graphs_made_by_nav2s_rules_export_every_edge_and_load_back_to_the_same_routes(graph):
    collection, _ = graph
    ends = sorted((a, b, eid) for a, b, eid in feature_ends(collection).values() if a != b)
    assume(ends)  # a graph of self-loops alone exports without edges, which Nav2 refuses
    tmap = map_from_geojson(collection)
    written = map_to_geojson(tmap)
    assert sorted(feature_ends(written).values()) == ends  # every edge feature, ids as read
    again = map_from_geojson(written)
    assert map_to_geojson(again) == written
    nodes = [p for p in tmap.places if not is_virtual(tmap, p)]
    for start in nodes:
        for goal in nodes:
            assert shortest(again, start, goal) == pytest.approx(shortest(tmap, start, goal))


def shortest(tmap, start, goal):
    try:
        return search(tmap, start, goal).length
    except NoRoute:
        return None


# -- what Nav2 reads is read here: one warning line per kind, never an error -------------

PATTERNS = Path(__file__).parent / "data" / "nav2" / "patterns.geojson"
"""A hand-made graph with each pattern of Nav2's own graphs that Nav2 loads: a LineString
nested as a MultiLineString's (feature 8), polylines 2 m off their nodes (11, 12), edge ids
used twice for different nodes (10020, 10021; node 6 lies where node 1 does), and two edges
from 4 to 5 along one line (19, 20) and from 5 to 4 along two (21, 22, the second round a
wet patch)."""


def warnings_of(data):
    return map_from_geojson(data).warnings


def with_edges(*edges):
    """SAMPLE's nodes with these edges alone."""
    nodes = [f for f in SAMPLE["features"] if f["geometry"]["type"] == "Point"]
    return {"type": "FeatureCollection", "features": [*copy.deepcopy(nodes), *edges]}


def test_each_kind_of_pattern_is_one_warning_line_with_its_count_first_feature_and_remedy():
    tmap = load_map(PATTERNS)
    assert tmap.warnings == [
        (
            "a geometry that is not a polyline in 1 edge feature, feature 8 (edge id 10001): a "
            "LineString's coordinates nested one level too deep, as a MultiLineString's; each is "
            "taken as the straight line between its nodes"
        ),
        (
            "a polyline that does not run from its start node to its end node in 2 edge features "
            "(gaps up to 2 m), the first feature 11 (edge id 10004): it starts at [10.0, 12.0] but "
            "node 2 is at [10.0, 10.0] (2 m); the nodes' points are added at its ends (and its lines "
            "joined), so its length and region overlaps run node to node"
        ),
        (
            "an edge id used before in 2 edge features, the first feature 16 (edge id 10020): first "
            "used in feature 15; each is kept as its own edge, and a route names its edges by "
            "feature (edge_features) as well as by id"
        ),
        (
            "a second edge from one node to another along the same line in 1 edge feature, feature "
            "20 (edge id 10031): from node 4 to node 5 as feature 19; each is kept as one edge with "
            "the first (an export writes both)"
        ),
        (
            "a second edge from one node to another along a different line in 1 edge feature, "
            "feature 22 (edge id 10033): from node 5 to node 4 as feature 21; each stays choosable: "
            "it is split at a virtual place at its midpoint, which routes and exports do not show"
        ),
    ]


def test_a_linestring_nested_as_a_multilinestrings_is_the_straight_line_between_its_nodes():
    tmap = load_map(PATTERNS)
    assert tmap.length("1", "0") == 10.0 and tmap.edge_attrs("1", "0")["path"] is None
    assert search(tmap, "1", "0").places == ("1", "0")


@pytest.mark.parametrize(
    "geometry, reason",
    [
        (
            {"type": "MultiLineString", "coordinates": [[10, 0], [10, 10]]},
            "a MultiLineString's coordinates nested one level too shallow, as a LineString's",
        ),
        ({"type": "LineString", "coordinates": [[10, 0]]}, "the line has fewer than two points"),
        (
            {"type": "MultiLineString", "coordinates": [[[10, 0], [10, 5]], [[10, 5]]]},
            "line 1 has fewer than two points",
        ),
        (
            {"type": "MultiLineString", "coordinates": [[[10, 0], [float("inf"), 5], [10, 10]]]},
            "coordinates must be finite numbers [x, y], got [Infinity, 5]",
        ),
        (
            {"type": "LineString", "coordinates": []},
            "a LineString needs coordinates [[x, y], ...], got []",
        ),
        (
            {"type": "LineString", "coordinates": [[10, 0], "up"]},
            'coordinates must be finite numbers [x, y], got "up"',
        ),
    ],
)
def test_a_geometry_that_is_not_a_polyline_is_the_straight_line_with_its_reason(geometry, reason):
    tmap = map_from_geojson(
        with_edges(
            {
                "type": "Feature",
                "geometry": geometry,
                "properties": {"id": 12, "startid": 1, "endid": 2},
            }
        )
    )
    assert tmap.length("1", "2") == 10.0
    [warning] = tmap.warnings
    assert f"feature 5 (edge id 12): {reason}; each is taken as the straight line" in warning


def test_polylines_away_from_their_nodes_are_joined_to_them_in_one_warning():
    # eighteen edges of a ladder, each polyline running 2 m beside its nodes (as in a
    # bringup graph of Nav2's whose polylines end up to 2 m from their nodes)
    nodes = [node(k, 0.0, 10.0 * k) for k in range(10)] + [
        node(10 + k, 10.0, 10.0 * k) for k in range(9)
    ]
    edges = [edge(100 + k, k, k + 1, (2, 10 * k), (2, 10 * k + 10)) for k in range(9)]
    edges += [edge(200 + k, k, 10 + k, (0, 10 * k + 2), (10, 10 * k + 2)) for k in range(9)]
    tmap = map_from_geojson({"type": "FeatureCollection", "features": nodes + edges})
    [warning] = tmap.warnings
    assert warning.startswith(
        "a polyline that does not run from its start node to its end node in "
        "18 edge features (gaps up to 2 m), the first feature 19 (edge id 100): "
        "it starts at [2.0, 0.0] but node 0 is at [0.0, 0.0] (2 m)"
    )
    assert tmap.length("0", "1") == pytest.approx(14.0)  # 2 m out, 10 m along, 2 m back
    assert tmap.edge_attrs("0", "1")["path"] == [[0, 0], [2, 0], [2, 10], [0, 10]]
    assert search(tmap, "0", "9").length == pytest.approx(9 * 14.0)


def test_the_lines_of_a_multilinestring_that_do_not_meet_are_joined_in_order():
    geometry = {"type": "MultiLineString", "coordinates": [[[10, 0], [10, 4]], [[10, 6], [10, 10]]]}
    tmap = map_from_geojson(
        with_edges(
            {
                "type": "Feature",
                "geometry": geometry,
                "properties": {"id": 12, "startid": 1, "endid": 2},
            }
        )
    )
    assert tmap.edge_attrs("1", "2")["path"] == [[10, 0], [10, 4], [10, 6], [10, 10]]
    assert "line 1 starts 2 m from where line 0 ends" in tmap.warnings[0]


def test_edges_that_share_an_id_are_distinct_edges_and_routes_name_them_by_feature():
    tmap = load_map(PATTERNS)
    assert tmap.edge_attrs("4", "1")["id"] == tmap.edge_attrs("4", "6")["id"] == 10021
    one, other = nav2_route(tmap, ("4", "1")), nav2_route(tmap, ("4", "6"))
    assert one.edges == other.edges == (10021,)
    assert one.features == (17,) and other.features == (18,)


def test_a_second_edge_along_the_same_line_is_one_edge_and_an_export_writes_both():
    tmap = load_map(PATTERNS)
    assert tmap.successors("4").count("5") == 1
    assert nav2_route(tmap, ("4", "5")).edges == (10030,)  # the first feature names the edge
    written = [
        f["properties"]["id"]
        for f in map_to_geojson(tmap)["features"]
        if f["properties"].get("startid") == 4 and f["properties"].get("endid") == 5
    ]
    assert written == [10030, 10031]


def test_a_second_edge_along_another_line_stays_choosable():
    tmap = load_map(PATTERNS)
    straight, detour = search(tmap, "5", "4"), search(tmap, "5", "4", "wet > len")
    assert straight.places == ("5", "4") and straight.inside == {"wet": pytest.approx(2.0)}
    assert detour.length == pytest.approx(2 * math.hypot(5, 5)) and detour.inside == {}
    named = nav2_route(tmap, detour.places)
    assert named.places == ("5", "4") and named.nodes == (5, 4)
    assert named.edges == (10033,) and named.features == (22,)


def test_a_virtual_place_is_the_midpoint_of_the_split_polyline_and_marked_so():
    tmap = load_map(PATTERNS)
    [virtual] = [p for p in tmap.places if is_virtual(tmap, p)]
    assert tmap.position(virtual) == (25.0, 5.0)  # half way along (20, 10) - (25, 5) - (20, 0)
    assert tmap.place_meta(virtual)["nav2_virtual"] == {
        "feature": 22,
        "id": 10033,
        "inserted": False,
    }


def test_a_route_feature_through_a_split_edge_shows_neither_its_place_nor_its_point():
    data = with_edges(
        edge(20, 1, 2, (10, 0), (10, 10)),
        edge(21, 1, 2, (10, 0), (14, 0), (14, 10), (10, 10)),
        polygon("wet", [(9, 4), (11, 4), (11, 6), (9, 6), (9, 4)]),
    )
    tmap = map_from_geojson(data)
    route = search(tmap, "1", "2", "wet > len")
    assert len(route.places) == 3  # through the virtual place at (14, 5), added to the polyline
    feature = route_feature(tmap, route.places, {})
    assert feature["geometry"]["coordinates"] == [[10, 0], [14, 0], [14, 10], [10, 10]]
    assert feature["properties"]["places"] == ["1", "2"] and feature["properties"]["edges"] == [21]


def test_the_export_of_a_graph_with_a_split_edge_writes_it_as_read():
    data = with_edges(
        edge(20, 1, 2, (10, 0), (10, 10)), edge(21, 1, 2, (10, 0), (14, 0), (14, 10), (10, 10))
    )
    tmap = map_from_geojson(data)
    written = map_to_geojson(tmap)
    assert [f for f in written["features"] if f["geometry"]["type"] == "MultiLineString"] == data[
        "features"
    ][5:]
    assert (
        sum(f["geometry"]["type"] == "Point" for f in written["features"]) == 5
    )  # no virtual node


def test_an_edge_between_nodes_at_one_position_takes_the_least_length():
    data = copy.deepcopy(SAMPLE)
    data["features"].insert(5, node(7, 20.0, 0.0))
    data["features"].append(edge(98, 4, 7, (20, 0), (20, 0)))
    tmap = map_from_geojson(data)
    assert tmap.length("4", "7") == 1e-6
    assert (
        "an edge between two nodes at one position in 1 edge feature, feature 17 (edge id 98): "
        "nodes 4 and 7 are both at [20.0, 0.0]; each is given the least length, 1e-06 m"
    ) in tmap.warnings
    assert "length" not in map_to_geojson(tmap)["features"][-3]["properties"]


def test_a_node_id_used_again_is_the_last_node_with_it_as_in_nav2():
    data = copy.deepcopy(SAMPLE)
    data["features"].insert(5, node(4, 20.0, 5.0))  # a second node 4, 5 m from the first
    tmap = map_from_geojson(data)
    assert tmap.position("4") == (20.0, 5.0) and len(tmap.places) == 5
    assert tmap.warnings[0] == (
        "a node id used again by a later node in 1 node feature, feature 4 (node id 4): used again "
        "in feature 5; Nav2 takes an id for its last node, so each earlier node is dropped (no edge "
        "reaches it)"
    )


def test_a_third_coordinate_is_ignored_with_a_warning():
    data = broken(1, lambda f: f["geometry"].update(coordinates=[10.0, 0.0, 0.3]))
    tmap = map_from_geojson(data)
    assert tmap.position("1") == (10.0, 0.0)
    assert tmap.warnings[0].startswith(
        "a third coordinate (a height) in 1 feature, feature 1 (node id 1)"
    )


def test_export_keeps_every_nodes_and_edges_properties_as_read():
    source = json.loads(PATTERNS.read_text())
    written = map_to_geojson(load_map(PATTERNS))

    def props(data):
        return sorted(json.dumps(f["properties"], sort_keys=True) for f in data["features"])

    assert props(written) == props(source)  # metadata, operations, cost, overridable, frame, ids
    again = map_from_geojson(written)
    assert map_to_geojson(again) == written


# -- writing and round trips -----------------------------------------------------------


def test_export_of_a_nav2_graph_gives_the_file_back_without_the_self_loop(sample):
    written = map_to_geojson(load_map(sample))
    expected = copy.deepcopy(SAMPLE)
    del expected["features"][SELF_LOOP]
    assert written == expected


def test_loading_the_export_of_a_nav2_graph_gives_the_same_map(sample, tmp_path):
    tmap = load_map(sample)
    again = load_map(write(tmp_path, map_to_geojson(tmap), "again.geojson"))
    same_map(tmap, again)
    assert [again.edge_attrs(u, v)["id"] for u, v, *_ in again.edges()] == [
        tmap.edge_attrs(u, v)["id"] for u, v, *_ in tmap.edges()
    ]
    assert map_to_geojson(again) == map_to_geojson(tmap)


def test_a_cors_map_exports_two_way_edges_as_two_features_and_loads_back_the_same(tmp_path):
    tmap = load_map(EXAMPLES / "corridor.yaml")
    data = map_to_geojson(tmap)
    lines = [f for f in data["features"] if f["geometry"]["type"] == "MultiLineString"]
    assert len(lines) == 2 * len(list(tmap.edges()))
    ids = [f["properties"]["id"] for f in data["features"] if "id" in f["properties"]]
    assert len(ids) == len(set(ids))  # node and edge ids are all distinct, as in Nav2's samples
    again = load_map(write(tmp_path, data))
    assert again.places == [str(p) for p in tmap.places]
    for u, v, *_ in tmap.edges():
        for a, b in ((u, v), (v, u)):
            assert again.has_edge(a, b)
            assert again.length(a, b) == pytest.approx(tmap.length(u, v))
            assert again.inside(a, b) == pytest.approx(dict(tmap.inside(u, v)))
    assert {r: g.text for r, g in again.regions.items()} == {
        r: g.text for r, g in tmap.regions.items()
    }
    assert {r: g.shape.equals(tmap.regions[r].shape) for r, g in again.regions.items()} == {
        r: True for r in tmap.regions
    }


def test_a_set_length_survives_the_round_trip(tmp_path):
    (tmp_path / "m.yaml").write_text(
        "places: {a: [0, 0], b: [3, 4], c: [9, 9]}\nedges: [[a, b, 7.5], [b, c]]\n"
    )
    tmap = load_map(tmp_path / "m.yaml")
    data = map_to_geojson(tmap)
    again = load_map(write(tmp_path, data))
    assert again.length("a", "b") == 7.5 and again.length("b", "a") == 7.5
    assert again.length("b", "c") == pytest.approx(math.dist((3, 4), (9, 9)))
    assert again.places == ["a", "b", "c"]
    assert [f["properties"].get("place") for f in data["features"][:3]] == ["a", "b", "c"]


def test_region_images_are_written_relative_to_the_output(tmp_path):
    (tmp_path / "img").mkdir()
    (tmp_path / "img" / "wet.png").write_bytes(b"\x89PNG\r\n\x1a\n" + bytes(16))
    data = copy.deepcopy(SAMPLE)
    data["features"][-2]["properties"]["images"] = ["img/wet.png"]
    tmap = load_map(write(tmp_path, data))
    assert tmap.regions["wet"].images == (str(tmp_path / "img" / "wet.png"),)
    out = map_to_geojson(tmap, base_dir=tmp_path)
    assert out["features"][-2]["properties"]["images"] == ["img/wet.png"]


def test_a_route_feature_follows_the_polylines_with_node_and_edge_ids(sample):
    tmap = load_map(sample)
    route = search(tmap, "1", "3")
    feature = route_feature(tmap, route.places, {"ranking": [["len"]]})
    assert feature["type"] == "Feature" and feature["geometry"]["type"] == "LineString"
    assert feature["geometry"]["coordinates"] == [[10, 0], [10, 10], [5, 12], [0, 10]]
    assert feature["properties"]["nodes"] == [1, 2, 3]
    assert feature["properties"]["edges"] == [12, 13]
    assert feature["properties"]["ranking"] == [["len"]]


# -- a separate regions file -----------------------------------------------------------


def test_regions_come_from_a_geojson_regions_file(tmp_path):
    data = copy.deepcopy(SAMPLE)
    regions = {"type": "FeatureCollection", "features": data["features"][-2:]}
    del data["features"][-2:]
    tmap = load_map(write(tmp_path, data), regions=write(tmp_path, regions, "regions.geojson"))
    assert tmap.region_ids == ["wet", "ramp"]
    assert tmap.e("ramp", "2", "3") == pytest.approx(2 * math.hypot(1, 0.4))


def test_regions_come_from_the_regions_part_of_a_cors_file(tmp_path):
    data = copy.deepcopy(SAMPLE)
    del data["features"][-2:]
    (tmp_path / "regions.yaml").write_text("regions:\n  wet: {rect: [4, -1, 6, 1], text: Water.}\n")
    tmap = load_map(write(tmp_path, data), regions=tmp_path / "regions.yaml")
    assert tmap.regions["wet"].text == "Water." and tmap.e("wet", "1", "0") == pytest.approx(2.0)


def test_a_region_in_both_the_map_and_the_regions_file_is_an_error(tmp_path, sample):
    (tmp_path / "regions.yaml").write_text("regions:\n  wet: {rect: [4, -1, 6, 1]}\n")
    with pytest.raises(MapError, match="region 'wet' is both in the map and in"):
        load_map(sample, regions=tmp_path / "regions.yaml")


def test_a_bad_regions_file_is_named(tmp_path):
    (tmp_path / "r.geojson").write_text(
        json.dumps({"type": "FeatureCollection", "features": [node(0, 0, 0)]})
    )
    with pytest.raises(MapError, match="r.geojson: feature 0 .*only Polygon features"):
        load_regions(tmp_path / "r.geojson")


# -- bad files: one line each, naming the feature --------------------------------------


def problems(data):
    with pytest.raises(MapError) as info:
        parse_geojson(data)
    return info.value.problems


def broken(index, change):
    data = copy.deepcopy(SAMPLE)
    change(data["features"][index])
    return data


def test_a_missing_startid_is_named():
    data = broken(7, lambda f: f["properties"].pop("startid"))
    assert problems(data) == ["feature 7 (edge id 12): no 'startid'"]


def test_an_unknown_node_is_named():
    data = broken(7, lambda f: f["properties"].update(endid=99))
    assert problems(data) == ["feature 7 (edge id 12): endid 99 is not the id of a node"]


def test_ends_within_the_tolerance_are_snapped_to_the_nodes():
    data = broken(7, lambda f: f["geometry"].update(coordinates=[[[10, 0.0004], [10, 10]]]))
    graph = parse_geojson(data)
    [path] = [a["path"] for u, v, a in graph.edges if a["id"] == 12]
    assert path[0] == (10.0, 0.0)


def test_non_finite_node_coordinates_are_named(tmp_path):
    path = tmp_path / "nan.geojson"
    path.write_text(
        json.dumps(broken(2, lambda f: f["geometry"].update(coordinates=[float("nan"), 0])))
    )
    with pytest.raises(MapError) as info:
        load_map(path)
    # one line for the node; its edges are not reported again as edges to an unknown node
    assert info.value.problems == [
        "feature 2 (node id 2): coordinates must be two finite numbers [x, y], got [nan, 0]"
    ]


def test_a_bad_node_id_is_named():
    data = broken(4, lambda f: f["properties"].update(id="four"))
    assert (
        "feature 4 (node id 'four'): 'id' must be a non-negative integer, got 'four'"
        in problems(data)
    )


def test_an_edge_id_that_is_not_an_integer_is_named():
    data = broken(7, lambda f: f["properties"].update(id="twelve"))
    assert problems(data) == [
        "feature 7 (edge id 'twelve'): 'id' must be a non-negative integer, got 'twelve'"
    ]


def test_a_file_that_is_not_a_feature_collection_is_named():
    with pytest.raises(MapError, match="FeatureCollection"):
        parse_geojson({"type": "Feature"})


def test_a_file_without_nodes_or_without_edges_is_one_line():
    points = [f for f in SAMPLE["features"] if f["geometry"]["type"] == "Point"]
    lines = [f for f in SAMPLE["features"] if f["geometry"]["type"] == "MultiLineString"]
    no_edges = {"type": "FeatureCollection", "features": points}
    assert problems(no_edges) == [
        "the file has no edge (a LineString or MultiLineString feature); a route graph needs nodes and edges"
    ]
    no_nodes = {"type": "FeatureCollection", "features": lines}
    assert problems(no_nodes) == [
        "the file has no node (a Point feature); a route graph needs nodes and edges"
    ]


def test_a_bad_region_is_named_by_its_feature():
    data = copy.deepcopy(SAMPLE)
    data["features"][-1]["properties"]["region"] = "len"
    data["features"][-2]["geometry"]["coordinates"] = [[[0, 0], [1, 1], [2, 2], [0, 0]]]
    assert problems(data) == [
        "feature 14 (region 'wet'): the polygon has zero area (its corners lie on one line or coincide)",
        "feature 15 (region 'len'): region id 'len' is reserved for the route length",
    ]


def test_a_cors_map_takes_regions_from_a_geojson_regions_file(tmp_path):
    ramp = polygon("ramp", [(9, -1), (11, -1), (11, 1), (9, 1), (9, -1)], text="A ramp.")
    regions = write(tmp_path, {"type": "FeatureCollection", "features": [ramp]}, "regions.geojson")
    tmap = load_map(EXAMPLES / "corridor.yaml", regions=regions)
    assert tmap.region_ids == ["wet", "sticker", "ramp"]
    assert tmap.regions["ramp"].text == "A ramp." and tmap.edges_in("ramp")


def test_region_images_outside_the_graphs_folder_or_not_images_are_refused(tmp_path):
    (tmp_path / "g").mkdir()
    (tmp_path / "secret.png").write_bytes(b"\x89PNG\r\n\x1a\n" + bytes(16))
    (tmp_path / "g" / "notes.png").write_text("not an image")
    for name, says in (("../secret.png", "leads outside"), ("notes.png", "not a PNG or JPEG")):
        data = copy.deepcopy(SAMPLE)
        data["features"][-2]["properties"]["images"] = [name]
        with pytest.raises(MapError, match=says):
            load_map(write(tmp_path / "g", data))
