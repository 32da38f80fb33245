"""``cors bench figure types``, ``figure case`` and ``view`` take several run directories, as
the report does: planners run apart are drawn and browsed side by side."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from cors.cli import app

pytest.importorskip("matplotlib")

cli = CliRunner()
PROBLEM = "restaurant-v2/s1/p00/base-1"
SHORTEST, REFERENCE = "Shortest path", "CoRS, reference judge (upper bound)"


@pytest.fixture(scope="module")
def two_runs(tmp_path_factory):
    """The shortest path on one pair of the restaurant, and the reference judge's CoRS on
    that pair and one of the hospital, run apart."""
    root = tmp_path_factory.mktemp("apart")
    both = "restaurant-v2/s1/p00/*,hospital-v2/s7/p00/*"
    for name, planner, problems in (
        ("a", "shortest", "restaurant-v2/s1/p00/*"),
        ("b", "reference", both),
    ):
        ran = cli.invoke(
            app,
            [
                "bench",
                "run",
                "--planners",
                planner,
                "--problems",
                problems,
                "-q",
                "--out",
                str(root / name),
            ],
        )
        assert ran.exit_code == 0, ran.output
    return root / "a", root / "b"


def svg_text(args):
    """The SVG a command writes, its texts kept as text."""
    import matplotlib

    with matplotlib.rc_context({"svg.fonttype": "none"}):
        got = cli.invoke(app, args)
    assert got.exit_code == 0, got.output
    return got.stdout


def test_figure_types_draws_the_planners_of_every_run(two_runs, tmp_path):
    a, b = two_runs
    out = tmp_path / "types.svg"
    wrote = svg_text(["bench", "figure", "types", str(a), str(b), "--out", str(out)])
    assert wrote == f"wrote {out}\n"
    svg = out.read_text()
    assert SHORTEST in svg and REFERENCE in svg
    one = tmp_path / "one.svg"
    svg_text(["bench", "figure", "types", str(a), "--out", str(one)])
    assert REFERENCE not in one.read_text()


def test_figure_case_draws_the_routes_of_every_run(two_runs, tmp_path):
    a, b = two_runs
    out = tmp_path / "case.svg"
    svg_text(["bench", "figure", "case", str(a), str(b), "--problem", PROBLEM, "--out", str(out)])
    svg = out.read_text()
    assert SHORTEST in svg and REFERENCE in svg


def test_the_viewer_shows_the_planners_and_problems_of_every_run(two_runs, tmp_path):
    a, b = two_runs
    out = tmp_path / "page.html"
    got = cli.invoke(app, ["bench", "view", str(a), str(b), "--out", str(out)])
    assert got.exit_code == 0, got.output
    # the reference judge on 10 problems, the shortest path once for the restaurant pair
    assert got.stdout.startswith(f"wrote {out} (10 problems, 11 records; ")
    html = out.read_text()
    data = json.loads(
        html.split('<script id="data" type="application/json">', 1)[1]
        .split("</script>", 1)[0]
        .replace("<\\/", "</")
    )
    assert [p["label"] for p in data["planners"]] == [SHORTEST, REFERENCE]
    assert f"CoRS runs {a}, {b}" in html
