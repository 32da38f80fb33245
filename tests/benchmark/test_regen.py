"""``cors bench regen [ENV] --data DIR``: the floor plan's map generated and checked by a command.

The folders are copies of the tutorial's office (``examples/office-env``), edited as a user
edits a floor plan: a map gone stale, an environment named wrongly, a place on furniture.
"""

from __future__ import annotations

import shutil

import yaml
from typer.testing import CliRunner

from cors.benchmark.floorplan import floorplan_problems
from cors.cli import app
from cors.maps.files import read_data
from tests.conftest import EXAMPLES


def office(tmp_path):
    root = tmp_path / "office-env"
    shutil.copytree(EXAMPLES / "office-env", root)
    return root, root / "office" / "floorplan.yaml"


def regen(*args):
    return CliRunner().invoke(app, ["bench", "regen", *args])


def test_regen_writes_a_missing_map_and_a_second_run_changes_nothing(tmp_path):
    root, path = office(tmp_path)
    shipped = path.read_text("utf-8")
    path.write_text(shipped[: shipped.index("\nmap:")] + "\n", "utf-8")  # the map deleted
    assert floorplan_problems(read_data(path))  # loading refuses it

    result = regen("office", "--data", str(root))
    assert result.exit_code == 0, result.output
    assert result.output == f"{path}: 49 places, 57 edges; map rewritten\n"
    assert path.read_text("utf-8") == shipped
    assert floorplan_problems(read_data(path)) == []

    again = regen("--data", str(root))  # every environment of the folder
    assert again.exit_code == 0 and again.output == f"{path}: 49 places, 57 edges; map unchanged\n"


def test_regen_names_the_environments_when_one_is_unknown(tmp_path):
    root, _ = office(tmp_path)
    result = regen("kitchen", "--data", str(root))
    assert result.exit_code == 2
    assert result.output == (
        f"error: {root / 'benchmark.yaml'}: no environment 'kitchen'; environments: office\n"
    )


def test_regen_fails_naming_a_place_that_is_not_on_free_floor(tmp_path):
    # A printer pushed onto the middle walkway's stop at x = 7: the regenerated map is
    # written, but a place now stands on furniture, so the command fails naming it as
    # loading would.
    root, path = office(tmp_path)
    data = yaml.safe_load(path.read_text("utf-8"))
    printer = {"id": "printer_2", "kind": "printer", "height": 1.1, "rect": [6.6, 10.1, 7.4, 10.9]}
    data["furniture"].append(printer)
    path.write_text(yaml.safe_dump(data, sort_keys=False, allow_unicode=True), "utf-8")
    result = regen("--data", str(root))
    assert result.exit_code == 2
    lines = result.output.splitlines()
    assert lines[0].startswith(f"{path}: ") and lines[0].endswith("problems")
    expected = "; ".join(floorplan_problems(read_data(path)))
    assert "p070_105" in expected, expected
    assert lines[1:] == [f"error: {path}: {expected}"]
