"""The ``cors bench`` sub-commands: build, info and plot."""

from __future__ import annotations

import json
import shutil

import pytest
from typer.testing import CliRunner

from cors.benchmark import default_path
from cors.benchmark.problems import data_dir
from cors.cli.bench import app

runner = CliRunner()


# v1 through the command; v2 (the default) is built fresh and compared with its shipped
# file by test_problems.py's fixture, which the rest of the suite shares — building it a
# second time here would double the slowest step of the suite.
def test_build_writes_the_same_bytes_as_the_shipped_file(tmp_path):
    out = tmp_path / "problems.json"
    result = runner.invoke(app, ["build", "--out", str(out), "--benchmark", "v1"])
    assert result.exit_code == 0, result.output
    assert "built problem set v1: 1350 problems" in result.output
    assert out.read_bytes() == default_path("v1").read_bytes()


def test_build_without_benchmark_builds_v2_into_its_shipped_file():
    from cors.benchmark.problems import find_manifest

    manifest = find_manifest(None, None)  # what `cors bench build` builds with no option
    assert manifest.version == "v2" and manifest.problems == default_path()


def test_an_unknown_benchmark_version_is_one_error_line():
    result = runner.invoke(app, ["info", "--benchmark", "v9"])
    assert result.exit_code == 2
    assert result.output.startswith("error: unknown benchmark version 'v9'; choose one of v1, v2")


def test_info_json_gives_exactly_the_counts(shipped, version):
    result = runner.invoke(app, ["info", "--json", "--benchmark", version])
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert set(data) == {"benchmark", "rules", "problems", "environments", "by_type", "by_level"}
    assert (data["benchmark"], data["rules"]) == (version, version)
    assert data["problems"] == 1350
    assert list(data["environments"]) == ["supermarket", "restaurant", "hospital"]
    for name, env in data["environments"].items():
        assert set(env) == {"places", "edges", "scenarios", "problems", "rho"}
        assert set(env["rho"]) == {"detour_right", "no_detour_right"}
        for q in env["rho"].values():
            assert list(q) == ["p10", "p50", "p90"] and q["p10"] <= q["p50"] <= q["p90"]
            if version == "v2":
                assert 1.5 <= q["p50"] <= 4.0, (name, q)
        assert env["places"] == len(shipped.environments[name].map.places)
        assert env["edges"] == shipped.environments[name].map.graph.number_of_edges()
        assert (env["scenarios"], env["problems"]) == (9, 450)
    assert data["by_type"] == {
        "available_detour": 450,
        "robot_duty": 300,
        "situational_urgency": 300,
        "unstated_care": 300,
    }
    assert data["by_level"] == {"base": 810, "coarse": 270, "detailed": 270}


def test_info_prints_one_line_per_environment():
    result = runner.invoke(app, ["info"])
    assert result.exit_code == 0
    assert (
        sum(
            line.strip().startswith(("supermarket", "restaurant", "hospital"))
            for line in result.output.splitlines()
        )
        == 3
    )


def test_an_unreadable_problem_set_is_one_error_line_and_exit_2(tmp_path):
    result = runner.invoke(app, ["info", "--problems", str(tmp_path / "missing.json")])
    assert result.exit_code == 2
    lines = [line for line in result.output.splitlines() if line]
    assert len(lines) == 1 and lines[0].startswith("error: ")


def test_plot_an_unknown_environment_is_an_error(tmp_path):
    pytest.importorskip("matplotlib")
    result = runner.invoke(app, ["plot", "garden", "--out", str(tmp_path)])
    assert result.exit_code == 2
    assert "error: unknown environment 'garden'" in result.output


def test_plot_writes_one_png_per_scenario(tmp_path):
    pytest.importorskip("matplotlib")
    result = runner.invoke(app, ["plot", "hospital", "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    files = sorted(p.name for p in tmp_path.iterdir())
    assert files == [f"hospital-s{n}.png" for n in range(1, 10)]
    assert all((tmp_path / f).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for f in files)


def test_build_checks_a_users_data_directory_and_names_what_is_wrong(tmp_path):
    root = tmp_path / "data"
    shutil.copytree(data_dir(), root)
    (root / "benchmark.yaml").write_text("version: v1\nseed: 2026\nenvironments: [restaurant]\n")
    situations = root / "restaurant" / "situations.yaml"
    situations.write_text(
        situations.read_text().replace("A baby crawls", "A dangerous baby crawls")
    )
    result = runner.invoke(app, ["build", "--data", str(root), "--out", str(tmp_path / "p.json")])
    assert result.exit_code == 2
    lines = [line for line in result.output.splitlines() if line]
    assert len(lines) == 1
    assert "situation 'infant_on_floor': the description passes judgment (dangerous)" in lines[0]
