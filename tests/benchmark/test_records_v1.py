"""Results files written before records had a type (version 1, no ``record_version``) still
report the same tables: tests/benchmark/records_v1/ holds two run directories made by that
code (``make.py`` says how) and the ``cors bench report`` output it gave."""

from __future__ import annotations

import csv
import io
import shutil

import pytest
from typer.testing import CliRunner

from cors.cli import app
from cors.planners import registry
from tests.conftest import ROOT

FIXTURE = ROOT / "tests" / "benchmark" / "records_v1"
runner = CliRunner()


@pytest.fixture
def old_runs(tmp_path, monkeypatch):
    """A copy of the fixture's run directories, as the working directory (the report names
    a run by the path it was given)."""
    for name in ("main", "vlm"):
        shutil.copytree(FIXTURE / name, tmp_path / name)
    monkeypatch.chdir(tmp_path)
    return tmp_path


@pytest.mark.parametrize("fmt", ["md", "csv"])
@pytest.mark.parametrize("name", ["main", "vlm"])
def test_a_version_1_run_reports_the_tables_it_gave(old_runs, name, fmt):
    got = runner.invoke(app, ["bench", "report", name, "--format", fmt])
    assert got.exit_code == 0, got.output
    assert got.stdout == (FIXTURE / f"report-{name}.{fmt}").read_text("utf-8")


def test_two_version_1_runs_report_the_tables_they_gave(old_runs):
    got = runner.invoke(app, ["bench", "report", "main", "vlm"])
    assert got.exit_code == 0, got.output
    assert got.stdout == (FIXTURE / "report-both.md").read_text("utf-8")


def test_two_version_1_runs_report_the_csv_they_gave_with_readable_planner_keys(old_runs):
    got = runner.invoke(app, ["bench", "report", "main", "vlm", "--format", "csv"])
    assert got.exit_code == 0, got.output
    assert got.stdout == (FIXTURE / "report-both.csv").read_text("utf-8")
    rows = list(csv.DictReader(io.StringIO(got.stdout)))
    # the planner column names the planner; two rows of one planner differ by their label
    assert {r["planner"] for r in rows if r["table"] != "ablation"} <= set(registry.REGISTRY)
    shortest = {r["label"] for r in rows if r["planner"] == "shortest"}
    assert shortest == {"Shortest path", "Shortest path (vlm)"}
