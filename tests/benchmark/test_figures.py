"""Figures from a run: files in PNG and vector form, deterministic, and clear errors."""

from __future__ import annotations

import asyncio
import zlib

import pytest

pytest.importorskip("matplotlib")

from cors.benchmark.figures import FigureError, case_figure, problem_type_figure  # noqa: E402
from cors.benchmark.metrics import TYPES, type_level_scores  # noqa: E402
from cors.benchmark.record import Record  # noqa: E402
from cors.benchmark.runner import load_results, run_benchmark  # noqa: E402
from cors.judges import Verdict  # noqa: E402
from cors.planners import make_planner  # noqa: E402
from tests.benchmark.fake import FakeProblemSet  # noqa: E402
from tests.benchmark.records import record  # noqa: E402


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    asyncio.run(
        run_benchmark(
            FakeProblemSet(),
            {n: make_planner(n) for n in ("shortest", "uniform", "reference")},
            out,
        )
    )
    return out


def test_type_level_scores_pool_and_range_the_base_phrasings(run_dir):
    data = type_level_scores(load_results(run_dir))
    assert data["reference"][("unstated_care", "base")] == {
        "mean": 100.0,
        "min": 100.0,
        "max": 100.0,
    }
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
    out = case_figure(
        load_results(run_dir), FakeProblemSet(), "shop-v1/s1/p00/coarse-1", tmp_path / "case.png"
    )
    assert out.stat().st_size > 10_000


def test_unknown_problems_are_named(run_dir, tmp_path):
    with pytest.raises(FigureError, match="no problem 'nope'"):
        case_figure(load_results(run_dir), FakeProblemSet(), "nope", tmp_path / "x.png")
    with pytest.raises(FigureError, match="no records"):
        problem_type_figure([], tmp_path / "x.png")


def test_the_case_figure_names_its_regions_and_keeps_the_legend_with_start_and_goal_off_the_map(
    run_dir,
):
    from cors.benchmark.figures import draw_case
    from cors.benchmark.markers import GOAL, START

    fig = draw_case(load_results(run_dir), FakeProblemSet(), "shop-v1/s1/p00/coarse-1")
    fig.canvas.draw()
    ax = fig.axes[0]
    assert {t.get_text() for t in ax.texts} == {
        "1 wet",
        "2 sticker",
    }  # numbered and named on the map
    (legend,) = fig.legends
    labels = [t.get_text() for t in legend.get_texts()]
    assert "Shortest path" in labels and "start entrance" in labels and "goal backroom" in labels
    handles = dict(zip(labels, legend.legend_handles))
    assert handles["start entrance"].get_marker() == START["marker"] == "^"
    assert handles["goal backroom"].get_marker() == GOAL["marker"] == "*"
    assert [line.get_marker() for line in ax.lines if line.get_marker() in ("^", "*")] == ["^", "*"]
    renderer = fig.canvas.get_renderer()
    assert not legend.get_window_extent(renderer).overlaps(ax.get_window_extent(renderer))
    key = [t.get_text() for t in fig.texts]
    assert key and key[0].startswith("Regions: 1 wet") and "2 sticker" in key[0]


def test_scenario_plots_mark_start_and_goal_as_the_figures_do(tmp_path):
    import matplotlib

    from cors.benchmark import load_problem_set
    from cors.benchmark.plot import plot_scenario

    env = load_problem_set().environments["hospital"]
    with matplotlib.rc_context({"svg.fonttype": "none"}):  # text stays text in the SVG
        plot_scenario(env, env.scenarios[0], tmp_path / "s1.svg")
    svg = (tmp_path / "s1.svg").read_text()
    assert ">start<" in svg and ">goal<" in svg and "o start" not in svg


def test_the_problem_type_figure_of_a_partial_run_says_so(run_dir, tmp_path):
    import matplotlib

    with matplotlib.rc_context({"svg.fonttype": "none"}):
        svg = problem_type_figure(
            load_results(run_dir), tmp_path / "p.svg", note="partial: 5 of 20 problems"
        )
    assert "partial: 5 of 20 problems" in svg.read_text()


PNG = b"\x89PNG\r\n\x1a\n"
LEVELS_SHOWN = (("coarse", 1), ("base", 1), ("base", 2), ("base", 3), ("detailed", 1))


def equal_phrasings(matches: int, of: int) -> list[Record]:
    """Records where each base phrasing (and coarse and detailed) has ``matches`` of ``of``."""
    return [
        record(
            "candidates",
            level=level,
            phrasing=phrasing,
            bm=k < matches,
            id=f"shop-v1/s1/p{k:02d}/{level}-{phrasing}",
        )
        for level, phrasing in LEVELS_SHOWN
        for k in range(of)
    ]


def test_the_mean_of_equal_phrasings_is_their_value_and_the_figure_draws_it(tmp_path):
    # 5 of 9 is 55.55…%: three equal such rates sum and divide to one ulp above each of them,
    # which gave a negative error bar and "'yerr' must not contain negative values".
    cell = type_level_scores(equal_phrasings(5, 9))["candidates"][("unstated_care", "base")]
    assert cell["min"] <= cell["mean"] <= cell["max"]
    assert cell["mean"] == cell["min"] == cell["max"] == 100 * 5 / 9
    out = problem_type_figure(equal_phrasings(5, 9), tmp_path / "equal.png")
    assert out.read_bytes()[:8] == PNG


class UnevenJudge:
    """A test's script, never a model: WorthDetour from a hash of the instruction and the
    region's text, so outcomes differ between phrasings and scenarios and rates are not
    round; Compare always a tie."""

    is_reference = False
    name = "uneven script of the test"

    async def worth_detour(self, instruction, text):
        answer = ("detour", "cross", "none")[zlib.crc32(f"{instruction}|{text}".encode()) % 3]
        return Verdict(answer, "scripted by the test")

    async def compare(self, instruction, a, b):
        return Verdict("tie", "scripted by the test")


# every problem type: two scenarios on three pairs, three scenarios on one pair
UNEVEN_PROBLEMS = ("*/s1/p0[0-2]/*", "*/s2/p0[0-2]/*", "*/s3/p00/*", "*/s5/p00/*", "*/s7/p00/*")


@pytest.fixture(scope="module")
def uneven_run(tmp_path_factory, shipped_v2):
    from cors.benchmark.selection import Selection
    from cors.planners import CoRS

    out = tmp_path_factory.mktemp("uneven")
    planners = {
        "scripted": CoRS(UnevenJudge(), name="scripted"),
        "reference": make_planner("reference"),
        "shortest": make_planner("shortest"),
    }
    selection = Selection(globs=UNEVEN_PROBLEMS)
    asyncio.run(run_benchmark(shipped_v2, planners, out, selection=selection))
    return out


def test_every_figure_and_page_is_drawn_from_records_with_real_valued_rates(
    uneven_run, shipped_v2, tmp_path
):
    from typer.testing import CliRunner

    from cors.benchmark.report import Run
    from cors.benchmark.viewer import build_viewer, viewer_data
    from cors.cli import app

    records = load_results(uneven_run)
    cells = type_level_scores(records)["scripted"]
    # the premise: rates that are not round, phrasings that differ, in every problem type
    # (with this script, unstated care's phrasings are also equal at 10 of 18: the crash's case)
    assert {t for t, _ in cells} == set(TYPES)
    assert any(c["mean"] % 1 for c in cells.values())
    assert any(c["min"] < c["max"] for c in cells.values())
    assert all(c["min"] <= c["mean"] <= c["max"] for c in cells.values())
    # the figure as the command draws it (it crashed on real records), and the tables
    cli = CliRunner()
    types = ["bench", "figure", "types", str(uneven_run), "--out", str(tmp_path / "types.png")]
    for args in (types, ["bench", "report", str(uneven_run), "--reps", "200"]):
        result = cli.invoke(app, args)
        assert result.exit_code == 0, (args, result.output)
        assert "internal error" not in result.output
    assert (tmp_path / "types.png").read_bytes()[:8] == PNG
    # the case figure and the viewer on the problem set already loaded (the commands would
    # only load it again)
    case = case_figure(
        records,
        shipped_v2,
        "hospital-v2/s1/p01/base-2",
        tmp_path / "case.png",
        labels=Run.read(uneven_run).labels(),
    )
    assert case.read_bytes()[:8] == PNG
    html = build_viewer(viewer_data(records, shipped_v2, partial="partial"), title="uneven")
    assert "hospital-v2/s1/p01/base-2" in html
