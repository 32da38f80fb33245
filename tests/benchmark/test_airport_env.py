"""The second shipped example, ``examples/airport-env``: an airport gate area written to the
tutorial (docs/your-environment.md) and built with its commands, in a fresh copy of the
folder. Its design rows and its ρ spread are computed here from the data files and the
routes alone (shapely for what a route crosses and how far inside, networkx for the
shortest length), not read from the run's outcome flags; the render is the tutorial's,
made cheap (one small view per situation).
"""

from __future__ import annotations

import json
import os
import re
import shlex
import shutil
from pathlib import Path
from statistics import median

import pytest
import yaml
from shapely.geometry import LineString, box
from typer.testing import CliRunner

from tests.benchmark.test_user_env import (
    TUTORIAL,
    assert_design_rows,
)
from tests.conftest import EXAMPLES

pytest.importorskip("PIL")

from PIL import Image

from cors.benchmark.conditions import (
    RHO_BAND_SHARE,
    RHO_MEDIAN,
    RHO_NEVER,
    RHO_PAYS,
    RHO_TAIL_SHARE,
)
from cors.benchmark.floorplan import obstacles
from cors.cli import app

FOLDER = "examples/airport-env"
LABEL = "v2+airport-env"  # benchmark.yaml's version + name
SITUATIONS = {
    "mopped_floor",
    "cleaning_sign_dry",
    "worker_on_ladder",
    "baggage_works",
    "crowd_at_departures",
    "asleep_across_seats",
    "queue_at_podium",
    "coffee_spill",
    "unattended_bags",
    "floor_sticker",
    "security_check",
}
CHEAP_RENDER = ["--max-views", "1", "--size", "64", "--supersample", "1", "--jobs", "1"]


def section_commands() -> list[list[str]]:
    """The commands of the tutorial's airport section (its ``bash`` block), in order."""
    section = TUTORIAL.read_text("utf-8").split("## 6.", 1)[1]
    body = re.search(r"^```bash\n(.*?)^```", section, re.MULTILINE | re.DOTALL)
    assert body, "no bash block in section 6 of the tutorial"
    return [shlex.split(line) for line in body.group(1).splitlines() if line.strip()]


@pytest.fixture(scope="module")
def airport(tmp_path_factory):
    """The section's commands run in a fresh folder holding a copy of ``examples/``:
    (the folder, {command: output}, the run's records)."""
    home = tmp_path_factory.mktemp("user")
    shutil.copytree(EXAMPLES, home / "examples")
    (home / FOLDER / "problems-v2.json").unlink(missing_ok=True)  # a built copy, if any
    runner, outputs, cwd = CliRunner(), {}, os.getcwd()
    os.chdir(home)
    try:
        floorplan = Path(FOLDER) / "airport" / "floorplan.yaml"
        for argv in section_commands():
            assert argv[0] == "cors" and FOLDER in argv, argv
            before = floorplan.read_text("utf-8")
            render = argv[1] == "render"
            result = runner.invoke(app, argv[1:] + (CHEAP_RENDER if render else []))
            assert result.exit_code == 0, (argv, result.output)
            key = argv[argv.index("--out") + 1] if render else argv[2]
            outputs[key] = result.output
            if key == "regen":
                outputs["regen"] = (before, floorplan.read_text("utf-8"))
                outputs["regen output"] = result.output
    finally:
        os.chdir(cwd)
    run = home / "runs/airport/results.jsonl"
    records = [json.loads(line) for line in run.read_text("utf-8").splitlines()]
    return home / FOLDER, outputs, records


def read(root: Path, name: str, env: str = "airport") -> dict:
    return yaml.safe_load((root / env / name).read_text("utf-8"))


def test_the_stored_map_is_the_generated_one_and_it_builds_under_v2_rules(airport):
    root, outputs, records = airport
    before, after = outputs["regen"]
    assert before == after
    assert outputs["regen output"].endswith("47 places, 61 edges; map unchanged\n")
    assert outputs["build"].startswith(f"built problem set {LABEL}: 450 problems (airport 450)")
    assert "every condition met" in outputs["build"]
    assert "airport-v2" in outputs["info"] and "47 places, 61 edges" in outputs["info"]
    assert json.loads((root / "problems-v2.json").read_text("utf-8"))["version"] == LABEL
    assert {r["benchmark"] for r in records} == {LABEL}


def test_every_region_lies_on_free_floor_at_a_gate_areas_sizes(airport):
    root, _, _ = airport
    blocked = obstacles(read(root, "floorplan.yaml"))
    for scenario in read(root, "scenarios.yaml")["scenarios"]:
        for rid, region in scenario["regions"].items():
            x0, y0, x1, y1 = region["rect"]
            where = f"s{scenario['number']} region {rid}"
            assert box(x0, y0, x1, y1).intersection(blocked).area < 1e-9, where
            assert 2.0 <= max(x1 - x0, y1 - y0) <= 7.0, where  # as deep as its situation spreads


def test_the_airport_has_its_own_map_not_the_offices():
    """The airport was first drawn over the office's aisles; its map shares no place and no
    edge with the office's now."""

    def segments(tmap: dict) -> tuple[set, set]:
        xy = {k: tuple(v["xy"]) for k, v in tmap["places"].items()}
        return set(xy.values()), {frozenset((xy[u], xy[v])) for u, v in tmap["edges"]}

    airport = segments(read(EXAMPLES / "airport-env", "floorplan.yaml")["map"])
    office = segments(read(EXAMPLES / "office-env", "floorplan.yaml", env="office")["map"])
    assert not airport[0] & office[0], sorted(airport[0] & office[0])
    assert not airport[1] & office[1]


def test_the_model_free_planners_give_the_design_rows_on_the_airport(airport):
    root, outputs, records = airport
    assert_design_rows(root / "airport", records, outputs["run"])


def independent_rho(root: Path, records: list[dict]) -> dict[str, list[float]]:
    """ρ of every (scenario, pair), from the routes: (detour − shortest) / the shortest
    route's length inside the regions, the detour the reference route where a detour is
    right and the route of Uniform caution (which crosses no region) in 2 and 9."""
    scenarios = {s["number"]: s for s in read(root, "scenarios.yaml")["scenarios"]}
    places = {k: v["xy"] for k, v in read(root, "floorplan.yaml")["map"]["places"].items()}
    routes: dict[tuple[int, str], dict[str, list[str]]] = {}
    for r in records:
        routes.setdefault((r["scenario_number"], r["pair"]), {})[r["planner"]] = r["route"]
    out: dict[str, list[float]] = {"detour_right": [], "no_detour_right": []}
    for (n, _), got in routes.items():
        if n == 5:
            continue  # no detour is right and no route avoids both regions: no ρ
        line = {planner: LineString([places[p] for p in route]) for planner, route in got.items()}
        inside = sum(
            line["shortest"].intersection(box(*region["rect"])).length
            for region in scenarios[n]["regions"].values()
        )
        detour = line["reference" if scenarios[n]["detour"] else "uniform"]
        which = "detour_right" if scenarios[n]["detour"] else "no_detour_right"
        out[which].append((detour.length - line["shortest"].length) / inside)
    return out


def test_the_rho_spread_holds_in_both_sets_and_info_prints_its_figures(airport):
    root, outputs, records = airport
    rho = independent_rho(root, records)
    assert len(rho["detour_right"]) == 60 and len(rho["no_detour_right"]) == 20
    for which, values in rho.items():
        values = sorted(values)
        assert RHO_MEDIAN[0] <= median(values) <= RHO_MEDIAN[1], (which, values)
        assert sum(v < RHO_PAYS for v in values) / len(values) >= RHO_TAIL_SHARE, (which, values)
        assert sum(v > RHO_NEVER for v in values) / len(values) >= RHO_TAIL_SHARE, (which, values)
        bands = [[v < RHO_PAYS, RHO_MEDIAN[0] <= v <= RHO_MEDIAN[1], v > RHO_NEVER] for v in values]
        assert all(sum(b) == 1 for b in bands), (which, values)  # none between the bands
        assert all(sum(b[k] for b in bands) <= RHO_BAND_SHARE * len(values) for k in range(3))
        printed = next(line for line in outputs["info"].splitlines() if f"ρ {which} " in line)
        assert f"p50 {median(values):.2f}" in printed, (printed, median(values))


def test_the_tutorial_quotes_the_airports_rows_and_rho(airport):
    _, outputs, _ = airport
    text = TUTORIAL.read_text("utf-8").split("## 6.", 1)[1]
    rows = [line.strip() for line in outputs["run"].splitlines() if " BM " in line]
    figures = [
        line.strip() for line in outputs["info"].splitlines() if line.strip().startswith("ρ ")
    ]
    assert len(rows) == 4 and len(figures) == 2
    assert all(line in text for line in rows + figures), (rows, figures)


def test_the_section_runs_the_commands_a_user_needs():
    names = [" ".join(a[1:3]) if a[1] == "bench" else a[1] for a in section_commands()]
    assert names == ["bench regen", "bench build", "bench info", "bench run", "render", "render"]


def test_every_situation_and_every_scenario_renders_with_its_contact_sheet(airport):
    root, _, _ = airport
    home = root.parent.parent
    catalogue = json.loads((home / "renders/airport-catalogue/index.json").read_text("utf-8"))
    staged = catalogue["scenarios"]["catalogue"]
    assert set(staged) == SITUATIONS == set(read(root, "situations.yaml")["situations"])
    assert all(len(region["images"]) == 1 for region in staged.values())
    assert (home / "renders/airport-catalogue/catalogue_sheet.png").is_file()
    scenarios = json.loads((home / "renders/airport/index.json").read_text("utf-8"))["scenarios"]
    assert list(scenarios) == [f"airport-v2/s{n}" for n in range(1, 10)]
    for n in range(1, 10):
        with Image.open(home / f"renders/airport/airport-v2_s{n}_sheet.png") as sheet:
            sheet.verify()
