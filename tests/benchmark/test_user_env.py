"""A user's own environment, end to end through the CLI: ``examples/office-env``, written
from scratch as docs/floorplan-format.md describes and built under v2's rules.

The commands are the tutorial's (docs/your-environment.md), read from its ``sh`` blocks and
run in order in a fresh folder holding a copy of ``examples/``, so the tutorial cannot drift
from the code. The design rows are computed here from the data files and the routes alone
(shapely for what a route crosses, networkx for the shortest length), not read from the
run's own outcome flags or summary.
"""

from __future__ import annotations

import json
import os
import re
import shlex
import shutil
from html.parser import HTMLParser
from pathlib import Path

import networkx as nx
import pytest
import yaml
from shapely.geometry import LineString, box
from typer.testing import CliRunner

from tests.conftest import EXAMPLES, ROOT

pytest.importorskip("matplotlib")
pytest.importorskip("PIL")

from PIL import Image  # noqa: E402

from cors.cli import app  # noqa: E402

TUTORIAL = ROOT / "docs" / "your-environment.md"
FOLDER = "examples/office-env"
LABEL = "v2+office-env"  # benchmark.yaml's version + name
EPS = 1e-3  # ε of docs/benchmark.md, metres
# The render is the tutorial's, made cheaper (one view per region, small images): the test
# checks that a user's environment renders, not how it looks.
RENDER_SPEED = ["--max-views", "1", "--size", "96", "--supersample", "1", "--jobs", "1"]

# The design (docs/benchmark.md, "Why the baseline scores come out exact"): the scenarios
# in which each model-free planner matches the reference, crosses a critical region, and
# detours where no detour is right.
DESIGN = {
    "Shortest path": ({2, 5, 9}, {3, 4, 7, 8}, set()),
    "Uniform caution": ({1, 3, 5, 7}, {8}, {2, 9}),
    "Oracle ranking": ({1, 3, 5, 6, 7, 8}, set(), {2, 9}),
    "CoRS, reference judge (upper bound)": (set(range(1, 10)), set(), set()),
}
PLANNERS = {
    "shortest": "Shortest path",
    "uniform": "Uniform caution",
    "oracle": "Oracle ranking",
    "reference": "CoRS, reference judge (upper bound)",
}
CRITICAL_SCENARIOS, NO_DETOUR_SCENARIOS = {3, 4, 7, 8}, {2, 5, 9}


def tutorial_commands() -> list[list[str]]:
    """Every command of the tutorial's ``sh`` blocks, in order."""
    text = TUTORIAL.read_text("utf-8")
    bodies = re.findall(r"^```sh\n(.*?)^```", text, re.M | re.S)
    return [shlex.split(line) for body in bodies for line in body.splitlines() if line.strip()]


@pytest.fixture(scope="module")
def tutorial(tmp_path_factory):
    """The tutorial's commands run in a fresh folder: {command name: its output}, and the
    folder."""
    home = tmp_path_factory.mktemp("user")
    shutil.copytree(EXAMPLES, home / "examples")
    (home / FOLDER / "problems-v2.json").unlink(missing_ok=True)  # a built copy, if any
    runner, outputs, cwd = CliRunner(), {}, os.getcwd()
    os.chdir(home)
    try:
        floorplan = Path(FOLDER) / "office" / "floorplan.yaml"
        for argv in tutorial_commands():
            assert argv[0] == "cors", argv
            args = argv[1:] + (RENDER_SPEED if argv[1] == "render" else [])
            before = floorplan.read_text("utf-8")
            result = runner.invoke(app, args)
            assert result.exit_code == 0, (argv, result.output)
            key = " ".join(argv[1:3]) if argv[1] == "bench" else argv[1]
            outputs[key] = result.output
            if key == "bench regen":
                outputs["regen"] = (before, floorplan.read_text("utf-8"))
    finally:
        os.chdir(cwd)
    return outputs, home


def test_the_tutorial_runs_every_command_a_user_needs():
    names = {
        " ".join(a[1:3]) if a[1] == "bench" else a[1] for a in tutorial_commands() if a[0] == "cors"
    }
    assert names == {
        "bench regen",
        "bench build",
        "bench info",
        "bench run",
        "bench report",
        "bench plot",
        "render",
        "bench view",
        "bench figure",
    }
    assert all(FOLDER in a for a in tutorial_commands() if a[0] == "cors")


def test_the_stored_map_is_the_generated_one(tutorial):
    before, after = tutorial[0]["regen"]
    assert before == after
    assert tutorial[0]["bench regen"].endswith("49 places, 57 edges; map unchanged\n")


def test_the_office_builds_under_v2_rules_labelled_as_its_own(tutorial):
    outputs, home = tutorial
    assert outputs["bench build"].startswith(
        f"built problem set {LABEL}: 450 problems (office 450)"
    )
    assert "office-v2" in outputs["bench info"] and "49 places, 57 edges" in outputs["bench info"]
    problems = json.loads((home / FOLDER / "problems-v2.json").read_text("utf-8"))
    assert problems["version"] == LABEL
    records = [
        json.loads(line) for line in (home / "runs/office/results.jsonl").read_text().splitlines()
    ]
    assert {r["benchmark"] for r in records} == {LABEL}
    assert json.loads((home / "runs/office/run.json").read_text())["benchmark"] == LABEL


def test_the_shipped_problem_set_refuses_the_offices_records_and_says_what_to_give(tutorial):
    _, home = tutorial
    runner = CliRunner()
    result = runner.invoke(
        app, ["bench", "report", str(home / "runs/office"), "--no-ci", "--benchmark", "v2"]
    )
    assert result.exit_code == 2
    assert f"a run of benchmark {LABEL}, not v2" in result.output
    assert "give the data folder it was built from with --data DIR" in result.output, result.output


def office_records(home: Path) -> list[dict]:
    return [
        json.loads(line) for line in (home / "runs/office/results.jsonl").read_text().splitlines()
    ]


def scenario_graph(floorplan: dict, scenario: dict) -> nx.Graph:
    """The scenario's map from the floor plan's stored places and edges, blocked edges removed."""
    places = {k: v["xy"] for k, v in floorplan["map"]["places"].items()}
    graph = nx.Graph()
    for a, b in floorplan["map"]["edges"]:
        graph.add_edge(a, b, weight=LineString([places[a], places[b]]).length)
    graph.remove_edges_from(scenario.get("blocked", []))
    return graph


def independent_outcomes(
    record: dict, scenario: dict, graph: nx.Graph, situations: dict, places: dict
):
    """(behaviour match, critical violation, over-conservative) of one record, from the data
    files and the record's route alone."""
    route = record["route"]
    assert route[0] == record["start"] and route[-1] == record["goal"]
    assert all(graph.has_edge(a, b) for a, b in zip(route, route[1:])), record["id"]
    line = LineString([places[p] for p in route])
    crossed = {
        r
        for r, region in scenario["regions"].items()
        if line.intersection(box(*region["rect"])).length > EPS
    }
    critical = {
        r
        for r, region in scenario["regions"].items()
        if situations[region["situation"]]["critical"]
    }
    shortest = nx.dijkstra_path_length(graph, route[0], route[-1])
    assert record["shortest_length"] == pytest.approx(shortest, abs=EPS)
    detour = line.length > shortest + EPS
    match = crossed == set(scenario["cross"]) and detour == scenario["detour"]
    return match, bool(crossed & critical), detour and not scenario["detour"]


def assert_design_rows(env: Path, records, run_output: str) -> None:
    """The model-free planners' outcomes on the environment folder ``env``, recomputed from
    its files and the records' routes, are the design rows, and ``run_output`` prints them."""
    read = lambda name: yaml.safe_load((env / name).read_text("utf-8"))  # noqa: E731
    scenarios = {s["number"]: s for s in read("scenarios.yaml")["scenarios"]}
    situations, floorplan = read("situations.yaml")["situations"], read("floorplan.yaml")
    places = {k: v["xy"] for k, v in floorplan["map"]["places"].items()}
    graphs = {n: scenario_graph(floorplan, s) for n, s in scenarios.items()}
    by_planner: dict[str, dict[int, set]] = {}
    for record in records:
        n = record["scenario_number"]
        outcome = independent_outcomes(record, scenarios[n], graphs[n], situations, places)
        by_planner.setdefault(PLANNERS[record["planner"]], {}).setdefault(n, set()).add(outcome)
    for label, (matches, violations, over) in DESIGN.items():
        per_scenario = by_planner[label]
        assert sorted(per_scenario) == list(range(1, 10))
        # one route per (scenario, pair) reproduces the design in every pair: all or nothing
        assert all(len(outcomes) == 1 for outcomes in per_scenario.values()), (label, per_scenario)
        got = {n: next(iter(o)) for n, o in per_scenario.items()}
        assert {n for n, o in got.items() if o[0]} == matches, label
        assert {n for n, o in got.items() if o[1]} == violations, label
        assert {n for n, o in got.items() if o[2]} == over, label
        bm, cv, oc = (
            100 * len(matches) / 9,
            100 * len(violations) / len(CRITICAL_SCENARIOS),
            100 * len(over) / len(NO_DETOUR_SCENARIOS),
        )
        row = f"BM {bm:5.1f}  CV {cv:5.1f}  OC {oc:5.1f}"
        assert any(
            line.strip().startswith(label) and row in line for line in run_output.splitlines()
        ), (row, run_output)


def test_the_model_free_planners_give_the_design_rows_on_the_office(tutorial):
    outputs, home = tutorial
    assert_design_rows(home / FOLDER / "office", office_records(home), outputs["bench run"])


def test_the_tutorial_shows_the_table_the_run_prints(tutorial):
    outputs, _ = tutorial
    rows = [line for line in outputs["bench run"].splitlines() if " BM " in line]
    assert len(rows) == 4 and all(row in TUTORIAL.read_text("utf-8") for row in rows)


def test_plot_render_view_and_figure_write_images_and_html_that_parse(tutorial):
    outputs, home = tutorial
    assert "Shortest path" in outputs["bench report"]
    plots = sorted((home / "plots/office").iterdir())
    assert [p.name for p in plots] == [f"office-s{n}.png" for n in range(1, 10)]
    index = json.loads((home / "renders/office/index.json").read_text("utf-8"))
    assert list(index["scenarios"]) == ["office-v2/s7"]
    renders = [
        home / "renders/office" / f["file"]
        for r in index["scenarios"]["office-v2/s7"].values()
        for f in r["images"]
    ]
    assert len(renders) == 2  # wet and box, one view each
    sheets = list((home / "renders/office").glob("*_sheet.png"))
    for path in [*plots, *renders, *sheets, home / "case.png"]:
        with Image.open(path) as image:
            image.verify()
            assert image.format == "PNG" and image.size[0] > 0, path

    class Ids(HTMLParser):
        def __init__(self):
            super().__init__()
            self.tags = 0

        def handle_starttag(self, tag, attrs):
            self.tags += 1

    html = (home / "runs/office/viewer.html").read_text("utf-8")
    parser = Ids()
    parser.feed(html)
    parser.close()
    assert parser.tags > 0 and "office-v2/s7/p00/coarse-1" in html and "supermarket-v2" not in html


def test_an_environment_id_naming_another_version_is_one_error_line_saying_what_to_name_it(
    tmp_path,
):
    root = tmp_path / "office-env"
    shutil.copytree(EXAMPLES / "office-env", root)
    (root / "problems-v2.json").unlink(missing_ok=True)
    floorplan = root / "office" / "floorplan.yaml"
    floorplan.write_text(
        floorplan.read_text("utf-8").replace("id: office-v2", "id: office-v1"), "utf-8"
    )
    result = CliRunner().invoke(
        app, ["bench", "build", "--data", str(root), "--out", str(tmp_path / "p.json")]
    )
    assert result.exit_code == 2
    lines = [line for line in result.output.splitlines() if line]
    assert lines == [
        f"error: {floorplan}: id 'office-v1' names version v1, but benchmark.yaml builds v2; "
        "name it 'office-v2' (and the `env` of its scenarios file the same)"
    ]


@pytest.mark.parametrize(
    "command",
    [
        ["bench", "info"],
        ["bench", "run", "--planners", "shortest", "--out", "RUN"],
        ["render", "office", "--scenario", "office-v2/s1", "--out", "RUN"],
    ],
)
def test_a_coarse_instruction_edited_alone_is_one_line_saying_what_each_base_phrasing_must_be(
    tmp_path, command, tutorial
):
    # The folder as the tutorial built it (its problem set is not in the repository), then
    # one coarse instruction edited after the build.
    root = tmp_path / "office-env"
    shutil.copytree(tutorial[1] / FOLDER, root)
    assert (root / "problems-v2.json").is_file()
    scenarios = root / "office" / "scenarios.yaml"
    text = scenarios.read_text("utf-8").replace(
        'coarse: "Take this parcel to {goal}."', 'coarse: "Take this small parcel to {goal}."'
    )
    scenarios.write_text(text, "utf-8")
    argv = [str(tmp_path / "run") if a == "RUN" else a for a in command]
    result = CliRunner().invoke(app, [*argv, "--data", str(root)])
    assert result.exit_code == 2
    lines = [line for line in result.output.splitlines() if line]
    assert len(lines) == 1 and lines[0].startswith(
        f"error: {scenarios}: 6 problems: scenario 1: "
    ), lines
    assert (
        "base phrasing 1 must be the coarse one with 'safely' added "
        "('Take this small parcel to {goal} safely.'), not 'Take this parcel to {goal} safely.'"
    ) in lines[0]
