"""The cors command line: routes in text and JSON, and one-line errors with exit codes."""

from __future__ import annotations

import json
from pathlib import Path

from typer.testing import CliRunner

from cors.cli import app
from tests.conftest import EXAMPLES

runner = CliRunner()
CORRIDOR = str(EXAMPLES / "corridor.yaml")


def run(*args):
    return runner.invoke(app, list(args))


def test_plan_prints_route_length_inside_and_ranking():
    result = run(
        "plan",
        CORRIDOR,
        "--start",
        "entrance",
        "--goal",
        "backroom",
        "--ranking",
        "wet > len > sticker",
    )
    assert result.exit_code == 0, result.output
    assert "entrance → front_left → front_mid → front_right → backroom" in result.stdout
    assert "36.00 m" in result.stdout and "sticker 1.00 m" in result.stdout
    assert "wet > len > sticker" in result.stdout


def test_plan_json_is_one_object_in_the_documented_shape():
    result = run(
        "plan",
        CORRIDOR,
        "-s",
        "entrance",
        "-g",
        "backroom",
        "--ranking",
        "len > wet = sticker",
        "--json",
    )
    assert result.exit_code == 0
    out = json.loads(result.stdout)
    assert out["route"] == ["entrance", "aisle", "backroom"]
    assert out["length"] == 20.0 and out["inside"] == {"wet": 2.0}
    assert out["ranking"] == [["len"], ["wet", "sticker"]]
    assert out["status"] == "ok"


def test_plan_with_a_named_planner():
    out = json.loads(
        run(
            "plan", CORRIDOR, "-s", "entrance", "-g", "backroom", "--planner", "uniform", "--json"
        ).stdout
    )
    assert out["planner"] == "uniform" and out["ranking"] == [["wet", "sticker"], ["len"]]
    ref = run(
        "plan",
        CORRIDOR,
        "-s",
        "entrance",
        "-g",
        "backroom",
        "--planner",
        "reference",
        "--ranking",
        "wet > len > sticker",
    )
    assert "upper bound" in ref.stdout


def test_without_a_ranking_it_plans_the_shortest_path_and_says_so():
    result = run("plan", CORRIDOR, "-s", "entrance", "-g", "backroom")
    assert "planner  Shortest path" in result.stdout
    assert "none (length alone)" in result.stdout


def one_line_error(result, code, text):
    assert result.exit_code == code, result.output
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and text in lines[0], result.stderr


def test_bad_input_is_one_line_on_stderr_with_exit_2():
    one_line_error(
        run("plan", CORRIDOR, "-s", "nowhere", "-g", "backroom"),
        2,
        "start 'nowhere' is not a place",
    )
    one_line_error(
        run("plan", CORRIDOR, "-s", "entrance", "-g", "backroom", "--ranking", "wet > len"),
        2,
        "leaves out region 'sticker'",
    )
    one_line_error(run("plan", "missing.yaml", "-s", "a", "-g", "b"), 2, "no such file")
    one_line_error(
        run("plan", CORRIDOR, "-s", "a", "-g", "b", "--planner", "magic"),
        2,
        "unknown planner 'magic'",
    )
    one_line_error(
        run("plan", CORRIDOR, "-s", "entrance", "-g", "backroom", "--planner", "oracle"),
        2,
        "needs the reference ranking",
    )


def test_no_route_is_exit_1_with_a_message(tmp_path):
    path = tmp_path / "split.yaml"
    path.write_text(
        "places: {a: [0, 0], b: [1, 0], c: [5, 5], d: [6, 5]}\nedges: [[a, b], [c, d]]\n"
    )
    result = run("plan", str(path), "-s", "a", "-g", "d")
    one_line_error(result, 1, "no route from 'a' to 'd'")
    as_json = run("plan", str(path), "-s", "a", "-g", "d", "--json")
    assert as_json.exit_code == 1 and json.loads(as_json.stdout)["status"] == "no_route"


def test_check_summarises_a_good_map_and_names_what_is_wrong_in_a_bad_one(tmp_path):
    assert "ok — 6 places, 6 edges, 2 regions" in run("check", CORRIDOR).stdout
    bad = tmp_path / "bad.yaml"
    bad.write_text("places: {a: [0, 0]}\nedges: [[a, z]]\n")
    result = run("check", str(bad))
    assert result.exit_code == 2 and "unknown place 'z'" in result.stderr


def test_an_empty_map_file_says_so(tmp_path):
    path = tmp_path / "empty.yaml"
    path.write_text("")
    one_line_error(run("check", str(path)), 2, "the file is empty")


def test_a_file_that_cannot_be_written_is_one_line_not_a_traceback(tmp_path):
    import subprocess
    import sys

    def cors(*args):
        return subprocess.run(
            [sys.executable, "-c", "from cors.cli import main; main()", *args],
            capture_output=True,
            text=True,
        )

    run_dir = (
        tmp_path / "run"
    )  # made in this process: only the failing write is the console script's
    assert (
        run(
            "bench",
            "run",
            "--planners",
            "shortest",
            "--envs",
            "hospital",
            "-q",
            "--out",
            str(run_dir),
        ).exit_code
        == 0
    )
    blocker = tmp_path / "afile"
    blocker.write_text("")
    out = cors("bench", "view", str(run_dir), "--out", str(blocker / "x.html"))
    assert out.returncode == 2 and "Traceback" not in out.stderr
    assert out.stderr.strip() == f"error: Not a directory ({blocker / 'x.html'})"


def nav2_sample(tmp_path):
    from tests.test_nav2 import SAMPLE

    path = tmp_path / "graph.geojson"
    path.write_text(json.dumps(SAMPLE))
    return path


def test_plan_on_a_nav2_graph_respects_one_way_edges_and_prints_geojson(tmp_path):
    graph = str(nav2_sample(tmp_path))
    result = run("plan", graph, "-s", "2", "-g", "1", "--geojson")
    assert result.exit_code == 0, result.output
    assert "self-loop at node 2 dropped" in result.stderr
    feature = json.loads(result.stdout)
    assert feature["type"] == "Feature" and feature["geometry"]["type"] == "LineString"
    assert feature["properties"]["nodes"] == [2, 3, 0, 1]  # not lane 1 -> 2 backwards
    assert feature["properties"]["edges"] == [13, 15, 10]
    assert feature["geometry"]["coordinates"] == [[10, 10], [5, 12], [0, 10], [0, 0], [10, 0]]
    assert feature["properties"]["status"] == "ok" and feature["properties"]["ranking"] is None


def test_plan_geojson_carries_the_ranking(tmp_path):
    graph = str(nav2_sample(tmp_path))
    feature = json.loads(
        run(
            "plan", graph, "-s", "0", "-g", "4", "--ranking", "wet > len > ramp", "--geojson"
        ).stdout
    )
    assert feature["properties"]["ranking"] == [["wet"], ["len"], ["ramp"]]
    assert feature["properties"]["nodes"] == [0, 1, 4]


def test_plan_geojson_without_a_route_has_a_null_geometry_and_exit_1(tmp_path):
    path = tmp_path / "split.yaml"
    path.write_text(
        "places: {a: [0, 0], b: [1, 0], c: [5, 5], d: [6, 5]}\nedges: [[a, b], [c, d]]\n"
    )
    result = run("plan", str(path), "-s", "a", "-g", "d", "--geojson")
    assert result.exit_code == 1
    feature = json.loads(result.stdout)
    assert feature["geometry"] is None and feature["properties"]["status"] == "no_route"


def test_export_nav2_writes_a_graph_that_plans_like_the_map(tmp_path):
    out = tmp_path / "corridor.geojson"
    result = run("export", "nav2", CORRIDOR, "--out", str(out))
    assert result.exit_code == 0, result.output
    assert "6 nodes, 12 edges, 2 regions" in result.stdout
    plan = run(
        "plan",
        str(out),
        "-s",
        "entrance",
        "-g",
        "backroom",
        "--ranking",
        "wet > len > sticker",
        "--json",
    )
    assert json.loads(plan.stdout)["route"] == [
        "entrance",
        "front_left",
        "front_mid",
        "front_right",
        "backroom",
    ]
    assert (
        run("check", str(out)).stdout.strip().endswith("6 nodes, 12 edges (0 one-way), 2 regions")
    )


def test_export_an_unknown_format_and_a_bad_graph_are_one_line_errors(tmp_path):
    one_line_error(
        run("export", "osm", CORRIDOR, "--out", str(tmp_path / "x")), 2, "no export format 'osm'"
    )
    bad = tmp_path / "bad.geojson"
    bad.write_text(
        json.dumps(
            {
                "type": "FeatureCollection",
                "features": [
                    {
                        "type": "Feature",
                        "geometry": {"type": "Point", "coordinates": [0, 0]},
                        "properties": {"id": 0},
                    },
                    {
                        "type": "Feature",
                        "geometry": {"type": "MultiLineString", "coordinates": [[[0, 0], [1, 0]]]},
                        "properties": {"id": 1, "startid": 0, "endid": 5},
                    },
                ],
            }
        )
    )
    one_line_error(
        run("check", str(bad)), 2, "feature 1 (edge id 1): endid 5 is not the id of a node"
    )


NAV2_PATTERNS = str(Path(__file__).parent / "data" / "nav2" / "patterns.geojson")


def test_check_summarises_a_nav2_graph_and_warns_once_per_pattern():
    result = run("check", NAV2_PATTERNS)
    assert result.exit_code == 0, result.output
    assert result.stdout.strip() == (
        f"{NAV2_PATTERNS}: ok — a Nav2 route graph: 7 nodes, 19 edges (1 one-way), 1 region"
    )
    warnings = result.stderr.strip().splitlines()
    assert len(warnings) == 5 and all(w.startswith(f"warning: {NAV2_PATTERNS}: ") for w in warnings)


def test_plan_through_a_split_parallel_edge_shows_nav2_nodes_and_edges_only():
    args = ("plan", NAV2_PATTERNS, "-s", "5", "-g", "4", "--ranking", "wet > len")
    text = run(*args)
    assert text.exit_code == 0, text.output
    assert "route    5 → 4\n" in text.stdout
    assert json.loads(run(*args, "--json").stdout)["route"] == ["5", "4"]
    feature = json.loads(run(*args, "--geojson").stdout)
    assert feature["geometry"]["coordinates"] == [[20, 10], [25, 5], [20, 0]]
    props = feature["properties"]
    assert (props["places"], props["nodes"], props["edges"], props["edge_features"]) == (
        ["5", "4"],
        [5, 4],
        [10033],
        [22],
    )


def test_a_nav2_graph_naming_a_missing_node_is_one_error_line(tmp_path):
    data = json.loads(Path(NAV2_PATTERNS).read_text())
    data["features"][9]["properties"]["endid"] = 77
    path = tmp_path / "missing.geojson"
    path.write_text(json.dumps(data))
    one_line_error(
        run("plan", str(path), "-s", "0", "-g", "2"),
        2,
        "feature 9 (edge id 10002): endid 77 is not the id of a node",
    )


def test_export_nav2_of_a_nav2_graph_writes_no_virtual_node(tmp_path):
    out = tmp_path / "again.geojson"
    result = run("export", "nav2", NAV2_PATTERNS, "--out", str(out))
    assert result.exit_code == 0, result.output
    assert "7 nodes, 19 edges, 1 region" in result.stdout  # every feature, 10030 and 10031 too
    assert run("check", str(out)).stdout.strip().endswith("7 nodes, 19 edges (1 one-way), 1 region")


def test_plan_takes_regions_from_a_separate_file(tmp_path):
    from tests.test_nav2 import SAMPLE

    data = dict(SAMPLE, features=SAMPLE["features"][:-2])
    graph = tmp_path / "graph.geojson"
    graph.write_text(json.dumps(data))
    regions = tmp_path / "regions.yaml"
    regions.write_text("regions:\n  wet: {rect: [4, -1, 6, 1], text: Water.}\n")
    out = json.loads(
        run("plan", str(graph), "-s", "0", "-g", "4", "--regions", str(regions), "--json").stdout
    )
    assert out["inside"] == {"wet": 2.0}
    assert "1 region" in run("check", str(graph), "--regions", str(regions)).stdout


def test_check_counts_are_pluralised(tmp_path):
    path = tmp_path / "one.yaml"
    path.write_text(
        "places: {a: [0, 0], b: [1, 0]}\nedges: [[a, b]]\nregions:\n  r: {rect: [0, -1, 1, 1]}\n"
    )
    assert "ok — 2 places, 1 edge, 1 region" in run("check", str(path)).stdout


def test_install_hints_give_both_forms_of_the_readme():
    from cors.errors import install_hint

    assert (
        install_hint("plot")
        == "pip install 'cors-planner[plot]' (from a checkout: pip install '.[plot]')"
    )


def test_version_prints_the_package_version():
    import tomllib

    from tests.conftest import ROOT

    version = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]
    out = run("--version")
    assert out.exit_code == 0 and out.stdout == f"cors {version}\n"


def test_bench_run_help_gives_problem_ids_of_the_default_benchmark():
    import re

    from cors.benchmark.problems import find_manifest

    # wide enough that no example is broken across lines
    text = runner.invoke(app, ["bench", "run", "--help"], env={"COLUMNS": "250"}).stdout
    examples = re.findall(r"'(\w+-v\d+)/", text)
    assert examples and set(examples) == {f"supermarket-{find_manifest(None, None).label}"}


def test_one_line_drops_list_bullets_but_keeps_an_options_dashes():
    from cors.errors import one_line

    assert one_line("--sample must be in (0, 1], got 3.0") == "--sample must be in (0, 1], got 3.0"
    assert one_line("2 problems:\n  - a: bad\n  - b: worse") == "2 problems: a: bad; b: worse"
    out = run(
        "bench",
        "run",
        "--track",
        "online",
        "--planners",
        "cors-online",
        "--sample",
        "3",
        "--out",
        "unused",
    )
    assert out.exit_code == 2 and "error: --sample must be in (0, 1], got 3.0" in out.output
