"""Nav2 Route Server GeoJSON route graphs: reading, one-way planning, exact round trips."""

from __future__ import annotations

import copy
import json
import math

import networkx as nx
import pytest
from hypothesis import given
from hypothesis import strategies as st

from cors import MapError, NoRoute, load_map, search
from cors.maps.files import load_regions
from cors.maps.nav2 import map_from_geojson, map_to_geojson, parse_geojson, route_feature
from tests.conftest import EXAMPLES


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
            0, 0.0, 0.0, name="entrance",
            metadata={"region": {"class_type": "hall"}},
            operations={"stop": {"type": "stop", "trigger": "NODE", "metadata": {"wait_for": 5.0}}},
        ),
        node(1, 10.0, 0.0),
        node(2, 10.0, 10.0),
        node(3, 0.0, 10.0),
        node(4, 20.0, 0.0),
        edge(
            10, 0, 1, (0, 0), (10, 0), cost=10.0, overridable=False,
            metadata={"aisle_number": 14, "speed_limit": 0.85},
            operations={"open_door": {"type": "open_door", "trigger": "ON_ENTER", "metadata": {"door_id": 54}}},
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
        polygon("ramp", [(4, 11), (6, 11), (6, 13), (4, 13), (4, 11)], text="A steep ramp.", level=2),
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
            out[(u, v)] = (round(tmap.length(u, v), 9), {r: round(m, 9) for r, m in tmap.inside(u, v).items()})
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
    assert loops == [f"feature {SELF_LOOP} (edge id 18): self-loop at node 2 dropped (a route never returns to a place)"]


def test_an_edge_without_coordinates_is_straight(tmp_path):
    data = copy.deepcopy(SAMPLE)
    data["features"][6]["geometry"] = {"type": "MultiLineString"}  # edge 11, 1 -> 0
    tmap = load_map(write(tmp_path, data))
    assert tmap.length("1", "0") == 10.0 and tmap.e("wet", "1", "0") == pytest.approx(2.0)
    del data["features"][SELF_LOOP]
    assert map_to_geojson(tmap) == data  # written back without coordinates


def test_a_linestring_edge_is_read_like_a_multilinestring(tmp_path):
    data = copy.deepcopy(SAMPLE)
    data["features"][8]["geometry"] = {"type": "LineString", "coordinates": [[10, 10], [5, 12], [0, 10]]}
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


@st.composite
def directed_graphs(draw):
    n = draw(st.integers(2, 7))
    xy = draw(st.lists(st.tuples(st.integers(0, 20), st.integers(0, 20)), min_size=n, max_size=n, unique=True))
    pairs = [(u, v) for u in range(n) for v in range(n) if u != v]
    chosen = draw(st.lists(st.sampled_from(pairs), unique=True, max_size=len(pairs)))
    bends = draw(st.lists(st.tuples(st.integers(-5, 25), st.integers(-5, 25)), min_size=len(chosen), max_size=len(chosen)))
    features = [node(i, float(x), float(y)) for i, (x, y) in enumerate(xy)]
    for k, ((u, v), bend) in enumerate(zip(chosen, bends)):
        features.append(edge(100 + k, u, v, xy[u], bend, xy[v]))
    return {"type": "FeatureCollection", "features": features}, xy, chosen, bends


@given(directed_graphs(), st.data())
def test_shortest_routes_on_random_nav2_graphs_match_networkx_digraph(graph, data):
    collection, xy, chosen, bends = graph
    tmap = map_from_geojson(collection)
    reference = nx.DiGraph()
    reference.add_nodes_from(str(i) for i in range(len(xy)))
    for (u, v), bend in zip(chosen, bends):
        reference.add_edge(str(u), str(v), weight=math.dist(xy[u], bend) + math.dist(bend, xy[v]))
    start, goal = data.draw(st.sampled_from(list(reference.nodes))), data.draw(st.sampled_from(list(reference.nodes)))
    if not nx.has_path(reference, start, goal):
        with pytest.raises(NoRoute):
            search(tmap, start, goal)
        return
    route = search(tmap, start, goal)
    assert all(reference.has_edge(u, v) for u, v in route.edges)  # never against a direction
    assert route.length == pytest.approx(nx.dijkstra_path_length(reference, start, goal))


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
    assert {r: g.text for r, g in again.regions.items()} == {r: g.text for r, g in tmap.regions.items()}
    assert {r: g.shape.equals(tmap.regions[r].shape) for r, g in again.regions.items()} == {
        r: True for r in tmap.regions
    }


def test_a_set_length_survives_the_round_trip(tmp_path):
    (tmp_path / "m.yaml").write_text("places: {a: [0, 0], b: [3, 4], c: [9, 9]}\nedges: [[a, b, 7.5], [b, c]]\n")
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
    (tmp_path / "r.geojson").write_text(json.dumps({"type": "FeatureCollection", "features": [node(0, 0, 0)]}))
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


def test_a_polyline_whose_end_is_off_its_node_is_named():
    data = broken(7, lambda f: f["geometry"].update(coordinates=[[[10, 0], [10, 9.5]]]))
    [msg] = problems(data)
    assert msg.startswith("feature 7 (edge id 12): the polyline ends at [10.0, 9.5] but node 2 is at [10.0, 10.0]")
    assert "at most 0.001 m" in msg


def test_ends_within_the_tolerance_are_snapped_to_the_nodes():
    data = broken(7, lambda f: f["geometry"].update(coordinates=[[[10, 0.0004], [10, 10]]]))
    graph = parse_geojson(data)
    [path] = [a["path"] for u, v, a in graph.edges if a["id"] == 12]
    assert path[0] == (10.0, 0.0)


def test_non_finite_coordinates_are_named(tmp_path):
    path = tmp_path / "nan.geojson"
    path.write_text(json.dumps(broken(2, lambda f: f["geometry"].update(coordinates=[float("nan"), 0]))))
    with pytest.raises(MapError) as info:
        load_map(path)
    # one line for the node; its edges are not reported again as edges to an unknown node
    assert info.value.problems == ["feature 2 (node id 2): coordinates must be two finite numbers [x, y], got [nan, 0]"]
    data = broken(8, lambda f: f["geometry"].update(coordinates=[[[10, 10], [float("inf"), 12], [0, 10]]]))
    assert problems(data) == ["feature 8 (edge id 13): coordinates must be finite numbers [x, y], got [inf, 12]"]


def test_a_duplicate_node_id_and_a_bad_id_are_named():
    data = copy.deepcopy(SAMPLE)
    data["features"][3]["properties"]["id"] = 2
    data["features"][4]["properties"]["id"] = "four"
    found = problems(data)
    assert "feature 3 (node id 2): duplicate node id 2 (first in feature 2)" in found
    assert "feature 4 (node id 'four'): 'id' must be a non-negative integer, got 'four'" in found


def test_a_file_that_is_not_a_feature_collection_is_named():
    with pytest.raises(MapError, match="FeatureCollection"):
        parse_geojson({"type": "Feature"})


def test_a_second_edge_in_the_same_direction_is_named():
    data = copy.deepcopy(SAMPLE)
    data["features"].insert(10, edge(99, 1, 2, (10, 0), (10, 10)))
    assert problems(data) == ["feature 10 (edge id 99): a second edge from node 1 to node 2 (the first is feature 7)"]


def test_an_edge_between_nodes_at_one_position_is_named():
    data = copy.deepcopy(SAMPLE)
    data["features"].insert(5, node(7, 20.0, 0.0))
    data["features"].append(edge(98, 4, 7, (20, 0), (20, 0)))
    assert problems(data) == ["feature 17 (edge id 98): the edge has zero length (nodes 4 and 7 are at the same position)"]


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
