"""Figures from a run: files in PNG and vector form, deterministic, and clear errors."""

from __future__ import annotations

import asyncio

import pytest

pytest.importorskip("matplotlib")

from cors.benchmark.figures import FigureError, case_figure, problem_type_figure, type_level_scores  # noqa: E402
from cors.benchmark.runner import load_results, run_benchmark  # noqa: E402
from cors.planners import make_planner  # noqa: E402
from tests.benchmark.fake import FakeProblemSet  # noqa: E402


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    asyncio.run(run_benchmark(FakeProblemSet(), {n: make_planner(n) for n in ("shortest", "uniform", "reference")}, out))
    return out


def test_type_level_scores_pool_and_range_the_base_phrasings(run_dir):
    data = type_level_scores(load_results(run_dir))
    assert data["reference"][("unstated_care", "base")] == {"mean": 100.0, "min": 100.0, "max": 100.0}
    # shortest reads no instruction: the same value at every level
    sp = data["shortest"]
    assert sp[("unstated_care", "coarse")]["mean"] == sp[("unstated_care", "detailed")]["mean"]


def test_the_problem_type_figure_is_written_as_png_and_svg_deterministically(run_dir, tmp_path):
    a = problem_type_figure(load_results(run_dir), tmp_path / "a.png")
    b = problem_type_figure(load_results(run_dir), tmp_path / "b.png")
    assert a.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and a.read_bytes() == b.read_bytes()
    svg = problem_type_figure(load_results(run_dir), tmp_path / "c.svg")
    assert "<svg" in svg.read_text()


def test_the_case_figure_draws_one_problem(run_dir, tmp_path):
    out = case_figure(load_results(run_dir), FakeProblemSet(), "shop-v1/s1/p00/coarse-1", tmp_path / "case.png")
    assert out.stat().st_size > 10_000


def test_unknown_problems_are_named(run_dir, tmp_path):
    with pytest.raises(FigureError, match="no problem 'nope'"):
        case_figure(load_results(run_dir), FakeProblemSet(), "nope", tmp_path / "x.png")
    with pytest.raises(FigureError, match="no records"):
        problem_type_figure([], tmp_path / "x.png")
