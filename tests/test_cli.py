"""The cors command line: routes in text and JSON, and one-line errors with exit codes."""

from __future__ import annotations

import json

from typer.testing import CliRunner

from cors.cli import app
from tests.conftest import EXAMPLES

runner = CliRunner()
CORRIDOR = str(EXAMPLES / "corridor.yaml")


def run(*args):
    return runner.invoke(app, list(args))


def test_plan_prints_route_length_inside_and_ranking():
    result = run("plan", CORRIDOR, "--start", "entrance", "--goal", "backroom", "--ranking", "wet > len > sticker")
    assert result.exit_code == 0, result.output
    assert "entrance → front_left → front_mid → front_right → backroom" in result.stdout
    assert "36.00 m" in result.stdout and "sticker 1.00 m" in result.stdout
    assert "wet > len > sticker" in result.stdout


def test_plan_json_is_one_object_in_the_documented_shape():
    result = run("plan", CORRIDOR, "-s", "entrance", "-g", "backroom", "--ranking", "len > wet = sticker", "--json")
    assert result.exit_code == 0
    out = json.loads(result.stdout)
    assert out["route"] == ["entrance", "aisle", "backroom"]
    assert out["length"] == 20.0 and out["inside"] == {"wet": 2.0}
    assert out["ranking"] == [["len"], ["wet", "sticker"]]
    assert out["status"] == "ok"


def test_plan_with_a_named_planner():
    out = json.loads(run("plan", CORRIDOR, "-s", "entrance", "-g", "backroom", "--planner", "uniform", "--json").stdout)
    assert out["planner"] == "uniform" and out["ranking"] == [["wet", "sticker"], ["len"]]
    ref = run("plan", CORRIDOR, "-s", "entrance", "-g", "backroom", "--planner", "reference", "--ranking", "wet > len > sticker")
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
    one_line_error(run("plan", CORRIDOR, "-s", "nowhere", "-g", "backroom"), 2, "start 'nowhere' is not a place")
    one_line_error(
        run("plan", CORRIDOR, "-s", "entrance", "-g", "backroom", "--ranking", "wet > len"),
        2,
        "leaves out region 'sticker'",
    )
    one_line_error(run("plan", "missing.yaml", "-s", "a", "-g", "b"), 2, "no such file")
    one_line_error(run("plan", CORRIDOR, "-s", "a", "-g", "b", "--planner", "magic"), 2, "unknown planner 'magic'")
    one_line_error(
        run("plan", CORRIDOR, "-s", "entrance", "-g", "backroom", "--planner", "oracle"),
        2,
        "needs the reference ranking",
    )


def test_no_route_is_exit_1_with_a_message(tmp_path):
    path = tmp_path / "split.yaml"
    path.write_text("places: {a: [0, 0], b: [1, 0], c: [5, 5], d: [6, 5]}\nedges: [[a, b], [c, d]]\n")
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
        return subprocess.run([sys.executable, "-c", "from cors.cli import main; main()", *args],
                              capture_output=True, text=True)

    run_dir = tmp_path / "run"
    assert cors("bench", "run", "--planners", "shortest", "--envs", "hospital", "-q", "--out", str(run_dir)).returncode == 0
    blocker = tmp_path / "afile"
    blocker.write_text("")
    out = cors("bench", "view", str(run_dir), "--out", str(blocker / "x.html"))
    assert out.returncode == 2 and "Traceback" not in out.stderr
    assert out.stderr.strip() == f"error: Not a directory ({blocker / 'x.html'})"


def test_check_counts_are_pluralised(tmp_path):
    path = tmp_path / "one.yaml"
    path.write_text("places: {a: [0, 0], b: [1, 0]}\nedges: [[a, b]]\nregions:\n  r: {rect: [0, -1, 1, 1]}\n")
    assert "ok — 2 places, 1 edge, 1 region" in run("check", str(path)).stdout


def test_install_hints_give_both_forms_of_the_readme():
    from cors.errors import install_hint

    assert install_hint("plot") == "pip install 'cors-planner[plot]' (from a checkout: pip install '.[plot]')"
