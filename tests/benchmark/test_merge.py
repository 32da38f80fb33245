"""Reports merge runs of one configuration: the same planner, model and describer run apart
over disjoint problems (one run per environment, say) make one row of Table I and Table II;
another model, or problems that overlap, make a row of their own."""

from __future__ import annotations

import asyncio

import pytest
from typer.testing import CliRunner

from cors.benchmark.report import Run, merge, render, table_one
from cors.benchmark.runner import load_results, run_benchmark
from cors.cli import app
from cors.judges.testing import ScriptedJudge
from cors.planners import CoRS, make_planner
from tests.benchmark.fake import FakeProblemSet

cli = CliRunner()


def judge_run(out, envs, model, worth="detour", shortest=True):
    """CoRS with a scripted judge (a test's script, stored as model ``model``), and the
    shortest path, on the fake problem set's ``envs``."""
    planners = {"cors": CoRS(ScriptedJudge(lambda _i, _t: worth))}
    if shortest:
        planners["shortest"] = make_planner("shortest")
    settings = {"model": model, "describer": "source"}
    asyncio.run(run_benchmark(FakeProblemSet(), planners, out, envs=envs, settings=settings))
    return out


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    root = tmp_path_factory.mktemp("merge")
    return {
        "shop": judge_run(root / "shop", ["shop"], "test:script"),
        "ward": judge_run(root / "ward", ["ward"], "test:script"),
        # another model's run on the shop: a row of its own, and a second row of Table II
        "other": judge_run(root / "other", ["shop"], "test:other", worth="cross", shortest=False),
    }


def table_rows(text, title):
    part = text.split(f"### {title}")[1].split("###")[0]
    lines = [line for line in part.splitlines() if line.startswith("| ")]
    return [line.split(" | ")[0].lstrip("| ") for line in lines][1:]


def test_two_runs_of_one_configuration_over_disjoint_problems_are_one_row(runs):
    got = cli.invoke(app, ["bench", "report", str(runs["shop"]), str(runs["ward"]), "--no-ci"])
    assert got.exit_code == 0, got.output
    assert table_rows(got.stdout, "Table I") == ["Shortest path", "CoRS (test:script)"]
    assert "Table II" not in got.stdout  # one configuration: nothing to compare
    # the merged row is the two runs' records as one: both environments, every record
    both = load_results(runs["shop"]) + load_results(runs["ward"])
    assert got.stdout.split("### Table I")[1].split("\n\n")[0] in render(
        [table_one(both, {"cors": "CoRS (test:script)"}, ci=False)], "md", ci=False
    )
    # 3 shop pairs and 1 ward pair, 5 instructions each
    assert "CoRS (test:script) n=20" in got.stdout


def test_a_run_of_another_model_is_a_row_of_table_one_and_of_table_two(runs):
    dirs = [str(runs[k]) for k in ("shop", "ward", "other")]
    got = cli.invoke(app, ["bench", "report", *dirs, "--no-ci"])
    assert got.exit_code == 0, got.output
    assert table_rows(got.stdout, "Table I") == [
        "Shortest path",
        "CoRS (test:script)",
        "CoRS (test:other)",
    ]
    # Table II: one row per configuration, the shop and ward runs together
    assert table_rows(got.stdout, "Table II") == ["test:script, source", "test:other, source"]
    merged = merge([Run.read(d) for d in dirs])
    assert [len(row.runs) for row in merged.rows if row.planner == "cors"] == [2, 1]


def test_runs_of_one_configuration_on_overlapping_problems_stay_apart(runs, tmp_path):
    again = judge_run(tmp_path / "again", ["shop", "ward"], "test:script")
    got = cli.invoke(app, ["bench", "report", str(runs["shop"]), str(again), "--no-ci"])
    assert got.exit_code == 0, got.output
    # the shortest path on the shop's problems adds nothing; CoRS's second run is its own row
    assert table_rows(got.stdout, "Table I") == [
        "Shortest path",
        "Shortest path (again)",
        "CoRS (test:script)",
        "CoRS (test:script) (again)",
    ]
    assert table_rows(got.stdout, "Table II") == [
        "test:script, source (shop)",
        "test:script, source (again)",
    ]
