"""Map files and map validation: every bad input gets a message that names the offending item."""

from __future__ import annotations

import json
import textwrap

import networkx as nx
import pytest

from cors import MapError, TopologicalMap, load_map, map_from_data, map_to_data
from cors.maps.files import schema
from tests.conftest import EXAMPLES


def write(tmp_path, text, name="map.yaml"):
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    return path


GOOD = """
    places:
      a: [0, 0]
      b: {xy: [10, 0], name: "checkout 1"}
      c: [10, 5]
    edges:
      - [a, b]
      - [b, c, 7.5]
    regions:
      wet:
        rect: [4, -1, 6, 1]
        text: "Water on the tiles."
"""


def test_a_good_file_loads_with_lengths_names_and_e_r(tmp_path):
    tmap = load_map(write(tmp_path, GOOD))
    assert tmap.length("a", "b") == 10.0
    assert tmap.length("c", "b") == 7.5
    assert tmap.name("b") == "checkout 1"
    assert tmap.e("wet", "a", "b") == pytest.approx(2.0)
    assert tmap.e("wet", "b", "c") == 0.0
    assert tmap.regions["wet"].text == "Water on the tiles."
    assert tmap.warnings == []


def test_json_files_load_like_yaml(tmp_path):
    data = map_to_data(load_map(write(tmp_path, GOOD)))
    path = tmp_path / "map.json"
    path.write_text(json.dumps(data))
    again = load_map(path)
    assert map_to_data(again) == data


def test_map_to_data_round_trips_through_the_format(tmp_path):
    tmap = load_map(write(tmp_path, GOOD))
    data = map_to_data(tmap)
    again = map_from_data(data)
    assert map_to_data(again) == data
    assert data["edges"] == [["a", "b"], ["b", "c", 7.5]]


def test_the_shipped_examples_are_valid():
    for path in sorted(EXAMPLES.glob("*.yaml")):
        tmap = load_map(path)
        assert tmap.warnings == [], path


def test_the_schema_is_shipped_and_is_json_schema():
    assert schema()["title"] == "CoRS topological map"


def error(tmp_path, text, name="map.yaml") -> str:
    with pytest.raises(MapError) as info:
        load_map(write(tmp_path, text, name))
    return str(info.value)


def test_an_edge_to_an_unknown_place_is_named(tmp_path):
    msg = error(tmp_path, "places: {a: [0, 0]}\nedges: [[a, z]]\n")
    assert "edge 0 ['a', 'z']: unknown place 'z'" in msg
    assert "map.yaml" in msg


def test_a_duplicate_place_id_is_named_with_its_lines(tmp_path):
    msg = error(tmp_path, "places:\n  a: [0, 0]\n  a: [1, 0]\nedges: []\n")
    assert "duplicate key 'a'" in msg and "line 3" in msg and "line 2" in msg


def test_a_duplicate_region_id_is_named(tmp_path):
    msg = error(
        tmp_path,
        "places: {a: [0, 0], b: [1, 0]}\nedges: [[a, b]]\nregions:\n"
        "  r: {rect: [0, 0, 1, 1]}\n  r: {rect: [0, 0, 2, 2]}\n",
    )
    assert "duplicate key 'r'" in msg


def test_a_duplicate_key_in_json_is_named(tmp_path):
    msg = error(tmp_path, '{"places": {"a": [0, 0], "a": [1, 1]}, "edges": []}', "map.json")
    assert "duplicate key 'a'" in msg


def test_a_non_positive_length_is_named(tmp_path):
    msg = error(tmp_path, "places: {a: [0, 0], b: [1, 0]}\nedges: [[a, b, 0]]\n")
    assert "edge 0 ['a', 'b', 0]: length must be positive" in msg
    msg = error(tmp_path, "places: {a: [0, 0], b: [1, 0]}\nedges: [[a, b, -2]]\n")
    assert "length must be positive" in msg


def test_places_at_the_same_position_need_a_set_length(tmp_path):
    msg = error(tmp_path, "places: {a: [0, 0], b: [0, 0]}\nedges: [[a, b]]\n")
    assert "same position" in msg


def test_a_self_loop_and_a_duplicate_edge_are_named(tmp_path):
    msg = error(tmp_path, "places: {a: [0, 0], b: [1, 0]}\nedges: [[a, a], [a, b], [b, a]]\n")
    assert "edge 0 ['a', 'a']: joins place 'a' to itself" in msg
    assert "edge 2 ['b', 'a']: duplicate edge" in msg
    assert "2 problems" in msg


def test_a_degenerate_polygon_is_named(tmp_path):
    msg = error(
        tmp_path,
        "places: {a: [0, 0], b: [1, 0]}\nedges: [[a, b]]\n"
        "regions:\n  flat: {polygon: [[0, 0], [1, 1], [2, 2]]}\n  thin: {rect: [0, 0, 0, 3]}\n",
    )
    assert "region 'flat': the polygon has zero area" in msg
    assert "region 'thin': the polygon has zero area" in msg


def test_a_region_needs_one_shape(tmp_path):
    msg = error(
        tmp_path,
        "places: {a: [0, 0], b: [1, 0]}\nedges: [[a, b]]\nregions:\n  r: {text: hi}\n",
    )
    assert "regions.r: a region needs exactly one of 'rect" in msg


def test_schema_errors_name_the_path(tmp_path):
    msg = error(
        tmp_path,
        "places: {a: [0, 0], b: [1]}\nedges: [[a, b]]\nregions:\n  r: {rect: [0, 0, 1]}\n",
    )
    assert "places.b:" in msg
    assert "regions.r.rect:" in msg


def test_an_unknown_key_is_named(tmp_path):
    msg = error(tmp_path, "places: {a: [0, 0]}\nedges: []\nregoins: {}\n")
    assert "unknown key" in msg and "regoins" in msg


def test_a_reserved_or_malformed_region_id_is_named(tmp_path):
    msg = error(
        tmp_path,
        "places: {a: [0, 0], b: [1, 0]}\nedges: [[a, b]]\nregions:\n"
        "  len: {rect: [0, 0, 1, 1]}\n  'wet floor': {rect: [0, 0, 1, 1]}\n",
    )
    assert "'len' is reserved" in msg
    assert "'wet floor' must be a string of letters" in msg


def test_a_missing_image_is_named_with_where_it_was_looked_for(tmp_path):
    msg = error(
        tmp_path,
        "places: {a: [0, 0], b: [1, 0]}\nedges: [[a, b]]\nregions:\n"
        "  r: {rect: [0, -1, 1, 1], images: [nope.png]}\n",
    )
    assert "regions.r.images: no image file 'nope.png'" in msg and str(tmp_path) in msg


def test_images_are_resolved_relative_to_the_file(tmp_path):
    (tmp_path / "r.png").write_bytes(b"\x89PNG\r\n\x1a\n" + bytes(16))  # a PNG signature
    path = write(
        tmp_path,
        "places: {a: [0, 0], b: [1, 0]}\nedges: [[a, b]]\nregions:\n"
        "  r: {rect: [0, -1, 1, 1], images: [r.png]}\n",
    )
    assert load_map(path).regions["r"].images == (str(tmp_path / "r.png"),)


def test_a_region_that_touches_no_edge_is_a_warning_not_an_error(tmp_path):
    tmap = load_map(
        write(
            tmp_path,
            "places: {a: [0, 0], b: [1, 0]}\nedges: [[a, b]]\nregions:\n  far: {rect: [5, 5, 6, 6]}\n",
        )
    )
    assert tmap.warnings == ["region 'far' touches no edge; no route can cross it"]


def test_invalid_yaml_and_missing_files_are_messages(tmp_path):
    assert "invalid YAML" in error(tmp_path, "places: [a, b\n")
    with pytest.raises(MapError, match="no such file"):
        load_map(tmp_path / "absent.yaml")
    assert "the file:" in error(tmp_path, "- just a list\n")


def test_numeric_place_ids_are_read_as_text(tmp_path):
    tmap = load_map(write(tmp_path, "places: {1: [0, 0], 2: [3, 4]}\nedges: [[1, 2]]\n"))
    assert tmap.length("1", "2") == 5.0


def test_a_graph_builds_a_map_and_its_errors_are_named():
    g = nx.Graph()
    g.add_node("a", pos=(0, 0))
    g.add_node("b", pos=(3, 4))
    g.add_edge("a", "b")
    assert TopologicalMap.from_graph(g).length("a", "b") == 5.0
    g.add_node("c")
    with pytest.raises(MapError, match="place 'c': node has no 'pos' attribute"):
        TopologicalMap.from_graph(g)
    with pytest.raises(MapError, match="multigraph"):
        TopologicalMap.from_graph(nx.MultiGraph())


def test_a_digraph_builds_a_map_of_one_way_edges():
    g = nx.DiGraph()
    g.add_node("a", pos=(0, 0))
    g.add_node("b", pos=(3, 4))
    g.add_edge("a", "b")
    g.add_edge("b", "a", length=7.0)
    tmap = TopologicalMap.from_graph(g)
    assert tmap.directed and tmap.length("a", "b") == 5.0 and tmap.length("b", "a") == 7.0
    assert isinstance(tmap.graph, nx.DiGraph) and tmap.graph.edges["b", "a"]["length"] == 7.0


DIRECTED = """
    places:
      a: [0, 0]
      b: [10, 0]
      c: [10, 5]
    edges:
      - [a, b, {oneway: true, id: 7, meta: {lanes: 1}}]
      - [b, a, 12.5, {oneway: true}]
      - [b, c, {path: [[10, 0], [12, 2.5], [10, 5]], id: bc}]
    regions:
      wet:
        rect: [11, 0, 13, 5]
"""


def test_one_way_and_polyline_edges_load_and_round_trip_exactly(tmp_path):
    tmap = load_map(write(tmp_path, DIRECTED))
    assert tmap.directed and not tmap.has_edge("c", "a")
    assert tmap.number_of_edges() == 3  # as written; the DiGraph view has both arcs of b-c
    assert tmap.graph.number_of_edges() == 4
    assert tmap.successors("a") == ["b"] and tmap.successors("c") == ["b"]
    assert tmap.length("a", "b") == 10.0 and tmap.length("b", "a") == 12.5
    bent = 2 * (2**2 + 2.5**2) ** 0.5
    assert tmap.length("b", "c") == pytest.approx(bent)
    # along the polyline (x from 11 to the bend at 12 and back), though the chord x = 10 misses wet
    assert tmap.e("wet", "c", "b") == pytest.approx(bent / 2)
    assert tmap.edge_attrs("a", "b") == {
        "oneway": True,
        "path": None,
        "id": 7,
        "meta": {"lanes": 1},
    }
    assert tmap.edge_attrs("c", "b")["path"] == [[10, 0], [12, 2.5], [10, 5]]
    assert list(tmap.edges())[1] == ("b", "a", 12.5)
    data = map_to_data(tmap)
    assert data["edges"] == [
        ["a", "b", {"oneway": True, "id": 7, "meta": {"lanes": 1}}],
        ["b", "a", 12.5, {"oneway": True}],
        ["b", "c", {"path": [[10, 0], [12, 2.5], [10, 5]], "id": "bc"}],
    ]
    assert map_to_data(map_from_data(data)) == data
    path = tmp_path / "again.json"
    path.write_text(json.dumps(data))
    assert map_to_data(load_map(path)) == data


def test_a_directed_file_makes_every_edge_one_way_and_round_trips(tmp_path):
    text = GOOD.replace("places:", "directed: true\n    places:", 1)
    tmap = load_map(write(tmp_path, text))
    assert tmap.directed and tmap.has_edge("a", "b") and not tmap.has_edge("b", "a")
    data = map_to_data(tmap)
    assert data["directed"] is True and data["edges"] == [["a", "b"], ["b", "c", 7.5]]
    assert map_to_data(map_from_data(data)) == data


@pytest.mark.parametrize(
    ("edges", "message"),
    [
        (
            "[[a, b, {oneway: true}], [a, b, {oneway: true}]]",
            "edge 1 ['a', 'b', {'oneway': True}]: duplicate edge from 'a' to 'b'",
        ),
        (
            "[[a, b], [b, a, {oneway: true}]]",
            "edge 1 ['b', 'a', {'oneway': True}]: duplicate edge between 'b' and 'a'",
        ),
        (
            "[[a, b, {oneway: true}], [b, a]]",
            "edge 1 ['b', 'a']: duplicate edge between 'b' and 'a'",
        ),
        (
            "[[a, b, {path: [[0, 0], [5, 5], [10, 1]]}]]",
            "edge 0 ['a', 'b', {'path': [[0, 0], [5, 5], [10, 1]]}]: path must end at",
        ),
        (
            "[[a, b, {path: [[1, 0], [10, 0]]}]]",
            "path must start at the first place's position [0.0, 0.0]",
        ),
        ("[[a, b, 3, {length: 4}]]", "length is given twice"),
        ("[[a, b, {oneway: yes please}]]", "edges.0.2"),
        ("[[a, b, {lanes: 2}]]", "edges.0"),
    ],
)
def test_bad_one_way_and_path_edges_are_named(tmp_path, edges, message):
    text = f"""
    places:
      a: [0, 0]
      b: [10, 0]
    edges: {edges}
    """
    assert message in error(tmp_path, text)


def test_copies_keep_one_way_edges_and_their_attributes(tmp_path):
    tmap = load_map(write(tmp_path, DIRECTED))
    fewer = tmap.without_edges([("b", "a")])
    assert fewer.has_edge("a", "b") and not fewer.has_edge("b", "a")
    assert fewer.edge_attrs("a", "b")["meta"] == {"lanes": 1}
    assert fewer.edge_attrs("b", "c")["path"] == [[10, 0], [12, 2.5], [10, 5]]
    with pytest.raises(MapError, match="blocked edge"):
        tmap.without_edges([("c", "a")])
    assert map_to_data(tmap.with_regions(tmap.regions.values())) == map_to_data(tmap)


def test_an_unknown_start_or_goal_is_named(tmp_path):
    tmap = load_map(write(tmp_path, GOOD))
    with pytest.raises(MapError, match="start 'x' is not a place on the map"):
        tmap.require_place("x", "start")


# -- bounded input: every out-of-range or oversized value is a one-line problem ----------------

PNG = b"\x89PNG\r\n\x1a\n" + bytes(16)


def test_coordinates_and_lengths_out_of_range_are_problems_not_overflows(tmp_path):
    msg = error(
        tmp_path,
        "places: {a: [0, 0], b: [1.0e+308, 0], c: [0, -20000000]}\nedges: [[a, b], [a, c, 1.0e+300]]\n",
    )
    assert "place 'b': coordinates must be within ±1e+07 m" in msg
    assert "place 'c': coordinates must be within ±1e+07 m" in msg
    assert "length must be within 1e+08 m" in msg


def test_huge_integers_from_python_are_range_problems_too():
    with pytest.raises(MapError, match="coordinates must be within"):
        TopologicalMap({"a": (0, 10**400), "b": (1, 0)}, [("a", "b")])
    with pytest.raises(MapError, match="length must be within"):
        TopologicalMap({"a": (0, 0), "b": (1, 0)}, [("a", "b", 10**400)])
    with pytest.raises(MapError, match="regions.r: corners must be within"):
        map_from_data(
            {
                "places": {"a": [0, 0], "b": [1, 0]},
                "edges": [["a", "b"]],
                "regions": {"r": {"rect": [0, 0, 10**400, 1]}},
            }
        )


def test_region_corners_out_of_range_are_a_problem(tmp_path):
    msg = error(
        tmp_path,
        "places: {a: [0, 0], b: [1, 0]}\nedges: [[a, b]]\nregions:\n  r: {polygon: [[0, 0], [1.0e+9, 0], [0, 1]]}\n",
    )
    assert "regions.r: corners must be within ±1e+07 m" in msg


def test_place_ids_must_be_non_empty_printable_text():
    for pid, why in [
        ("", "is empty"),
        ("a\0", "non-printable"),
        ("a\nb", "non-printable"),
        ("x" * 201, "longer than 200"),
    ]:
        with pytest.raises(MapError, match=why):
            TopologicalMap({pid: (0, 0), "b": (1, 0)}, [(pid, "b")])


def test_a_number_with_thousands_of_digits_is_a_message(tmp_path):
    assert "a number has more than 4300 digits" in error(
        tmp_path, "places: {a: [0, 1" + "1" * 4400 + "]}\nedges: []\n"
    )
    assert "a number has more than 4300 digits" in error(
        tmp_path, '{"places": {"a": [0, 1' + "1" * 4400 + "]}}", "m.json"
    )


def test_an_integer_beyond_64_bits_is_refused_when_read(tmp_path):
    assert "is too large" in error(tmp_path, "places: {a: [0, 1" + "0" * 30 + "]}\nedges: []\n")


def test_deep_nesting_is_refused_in_yaml_and_json(tmp_path):
    assert "nest deeper than 64 levels" in error(tmp_path, "[" * 50_000)
    assert "nest deeper than 64 levels" in error(tmp_path, "[" * 50_000, "m.json")
    assert "nest deeper than 64 levels" in error(
        tmp_path, '{"a": ' + "[" * 80 + "]" * 80 + "}", "m.json"
    )


def billion_laughs(levels: int = 9) -> str:
    lines = ['  l0: &l0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    lines += [
        f"  l{i}: &l{i} [" + ", ".join([f"*l{i - 1}"] * 9) + "]" for i in range(1, levels + 1)
    ]
    return (
        "places: {a: [0, 0], b: [1, 0]}\nedges: [[a, b]]\nextra:\n"
        + "\n".join(lines)
        + f"\nregions:\n  r: {{rect: [0, -1, 1, 1], text: *l{levels}}}\n"
    )


def test_a_yaml_alias_bomb_is_refused_before_it_expands(tmp_path):
    msg = error(tmp_path, billion_laughs())
    assert "YAML aliases repeat" in msg and len(msg) < 300


def test_a_few_aliases_are_still_fine(tmp_path):
    tmap = load_map(
        write(tmp_path, "places: {a: &o [0, 0], b: [1, 0], c: [0, 1]}\nedges: [[a, b], [a, c]]\n")
    )
    assert tmap.position("a") == (0.0, 0.0)


def test_a_recursive_alias_is_refused(tmp_path):
    assert "contain itself" in error(tmp_path, "places: &p\n  a: [0, 0]\n  c: *p\nedges: []\n")


def test_a_file_over_the_size_limit_is_refused_unread(tmp_path, monkeypatch):
    import cors.maps.datafile

    monkeypatch.setattr(cors.maps.datafile, "MAX_FILE_BYTES", 100)
    assert "larger than" in error(tmp_path, "places: {a: [0, 0]}\n" + "#" * 200 + "\nedges: []\n")


def test_a_huge_value_is_quoted_short_in_the_message(tmp_path):
    msg = error(
        tmp_path,
        "places: {a: [0, 0], b: [1, 0]}\nedges: [[a, b]]\nregions:\n  r: {rect: [0, -1, 1, 1], text: ["
        + "1, " * 5_000
        + "1]}\n",
    )
    assert "regions.r.text" in msg and len(msg) < 1000


def test_many_problems_are_listed_up_to_a_limit(tmp_path):
    edges = ", ".join(f"[a, z{i}]" for i in range(500))
    msg = error(tmp_path, f"places: {{a: [0, 0]}}\nedges: [{edges}]\n")
    assert msg.count("unknown place") == 20 and "… and 480 more" in msg


def test_a_yaml_error_names_the_line_where_the_broken_construct_starts(tmp_path):
    msg = error(tmp_path, "places:\n  a: [0, 0\n  b: [1, 0]\nedges: []\n")
    assert msg.split(": ", 1)[1].startswith("line 2: invalid YAML") and "at line 3" in msg
    msg = error(tmp_path, 'places:\n  a: "x\nedges: []\n')
    assert "line 2: invalid YAML" in msg  # not line 4, past the end of the file


# -- images stay inside the map's folder and are PNG or JPEG by their bytes --------------------


def image_map(tmp_path, image: str) -> str:
    return error(
        tmp_path,
        "places: {a: [0, 0], b: [1, 0]}\nedges: [[a, b]]\nregions:\n"
        f"  r: {{rect: [0, -1, 1, 1], images: [{json.dumps(image)}]}}\n",
    )


def test_an_image_path_outside_the_maps_folder_is_refused(tmp_path):
    (tmp_path / "outside.png").write_bytes(PNG)
    (tmp_path / "maps").mkdir()
    path = tmp_path / "maps" / "map.yaml"
    for image in [
        "/etc/passwd",
        "../../../etc/hostname",
        "../outside.png",
        str(tmp_path / "outside.png"),
    ]:
        path.write_text(
            "places: {a: [0, 0], b: [1, 0]}\nedges: [[a, b]]\nregions:\n"
            f"  r: {{rect: [0, -1, 1, 1], images: [{json.dumps(image)}]}}\n"
        )
        with pytest.raises(MapError, match="leads outside the images folder"):
            load_map(path)


def test_a_symlink_out_of_the_maps_folder_is_refused(tmp_path):
    (tmp_path / "maps").mkdir()
    (tmp_path / "secret.png").write_bytes(PNG)
    (tmp_path / "maps" / "link.png").symlink_to(tmp_path / "secret.png")
    path = tmp_path / "maps" / "map.yaml"
    path.write_text(
        "places: {a: [0, 0], b: [1, 0]}\nedges: [[a, b]]\nregions:\n  r: {rect: [0, -1, 1, 1], images: [link.png]}\n"
    )
    with pytest.raises(MapError, match="leads outside"):
        load_map(path)


def test_an_images_root_given_explicitly_admits_images_under_it(tmp_path):
    (tmp_path / "shared").mkdir()
    (tmp_path / "shared" / "r.jpg").write_bytes(b"\xff\xd8\xff\xe0" + bytes(16))
    (tmp_path / "maps").mkdir()
    path = tmp_path / "maps" / "map.yaml"
    path.write_text(
        "places: {a: [0, 0], b: [1, 0]}\nedges: [[a, b]]\nregions:\n  r: {rect: [0, -1, 1, 1], images: [../shared/r.jpg]}\n"
    )
    with pytest.raises(MapError, match="leads outside"):
        load_map(path)
    assert load_map(path, images_root=tmp_path).regions["r"].images == (
        str(tmp_path / "maps" / "../shared/r.jpg"),
    )


def test_a_file_that_is_not_png_or_jpeg_by_its_bytes_is_refused(tmp_path):
    (tmp_path / "fake.png").write_text("root:x:0:0:root:/root:/bin/bash\n")
    assert "is not a PNG or JPEG file" in image_map(tmp_path, "fake.png")


def test_a_path_inside_the_folder_through_dotdot_is_fine(tmp_path):
    (tmp_path / "img").mkdir()
    (tmp_path / "r.png").write_bytes(PNG)
    path = write(
        tmp_path,
        "places: {a: [0, 0], b: [1, 0]}\nedges: [[a, b]]\nregions:\n  r: {rect: [0, -1, 1, 1], images: [img/../r.png]}\n",
    )
    assert load_map(path).regions["r"].images


def test_positions_from_a_networkx_graph_are_range_checked_too():
    import numpy as np

    graph = nx.Graph()
    graph.add_node("a", pos=np.array([0.0, 0.0]))
    graph.add_node("b", pos=np.array([1e308, 0.0]))
    graph.add_edge("a", "b")
    with pytest.raises(MapError, match="place 'b': coordinates must be within"):
        TopologicalMap.from_graph(graph)


def test_clip_quotes_any_value_short_without_expanding_it():
    from cors.errors import clip

    shared = [1]
    for _ in range(40):  # 2**40 leaves if expanded
        shared = [shared, shared]
    assert len(clip(shared)) < 260
    assert len(clip("x" * 10**6)) < 260
    assert clip(10**5000) == "<an integer of 16610 bits>"
    assert clip("a\0") == "'a\\x00'"
