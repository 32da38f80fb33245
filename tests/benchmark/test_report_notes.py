"""What a report says under its tables: intervals that dropped bootstrap resamples, and
problems that failed (error records) and are in no cell."""

from __future__ import annotations

import csv
import dataclasses
import io
import json

from cors.benchmark.record import Outcome
from cors.benchmark.report import render, report, table_one
from cors.benchmark.runner import RESULTS, load_results
from tests.benchmark.records import error_line
from tests.benchmark.records import record as make
from tests.benchmark.test_runner import run


def record(scenario, oc, pair=0):
    return make("uniform", "shop", scenario=scenario, pair=pair, oc=oc)


# over-conservatism applies in s2 only: a resample that draws s1 twice has no rate
RECORDS = [record("s1", None), record("s1", None, 1), record("s2", True), record("s2", False, 1)]


def test_an_interval_that_dropped_resamples_is_marked_and_the_line_under_the_table_says_how_many():
    table = table_one(RECORDS, reps=400)
    cell = dict(zip(table.header[1:], table.rows[0][1]))["Over-conservatism ↓ — shop"]
    assert 0 < cell.dropped < 400
    md = render([table], "md")
    assert f"[{cell.interval[0]:.1f}, {cell.interval[1]:.1f}]†" in md
    assert (
        f"Uniform caution, Over-conservatism ↓ — shop: {cell.dropped} of 400" in md.split("\n† ")[1]
    )
    # behaviour match applies everywhere: nothing dropped, nothing marked
    assert "Behavior match ↑ — shop: " not in md
    latex = render([table], "latex")
    assert "$^\\dagger$" in latex and f"{cell.dropped} of 400" in latex
    rows = list(csv.DictReader(io.StringIO(render([table], "csv"))))
    oc = next(r for r in rows if r["metric"] == "over_conservatism")
    assert (oc["ci_reps"], oc["ci_dropped"]) == ("400", str(cell.dropped))


def test_a_table_whose_intervals_dropped_nothing_has_no_such_line():
    recs = [dataclasses.replace(r, outcome=Outcome(True, None, False)) for r in RECORDS]
    md = render([table_one(recs, reps=400)], "md")
    assert "†" not in md


def test_without_intervals_there_is_no_line_about_resamples():
    assert "†" not in render([table_one(RECORDS, ci=False)], "md", ci=False)


def fail_one(out, planner):
    """Turn one of ``planner``'s results into the error record of a problem that failed."""
    path = out / RESULTS
    lines = path.read_text().splitlines()
    k = next(i for i, x in enumerate(lines) if json.loads(x)["planner"] == planner)
    r = json.loads(lines[k])
    lines[k] = json.dumps(error_line(r))
    path.write_text("\n".join(lines) + "\n")
    return r["id"]


def test_the_report_says_how_many_problems_of_each_planner_failed(tmp_path):
    run(tmp_path, ["shortest", "reference"])
    fail_one(tmp_path, "reference")
    md = report([tmp_path], reps=100)
    assert "Failed problems" in md and "CoRS, reference judge (upper bound) 1 of 20" in md
    assert "Shortest path 0" not in md  # only planners with failures are named
    assert "Records: Shortest path n=4, CoRS, reference judge (upper bound) n=19" in md
    rows = list(csv.DictReader(io.StringIO(report([tmp_path], "csv", reps=100))))
    assert [(r["planner"], r["value"], r["n"]) for r in rows if r["table"] == "failed"] == [
        ("reference", "1", "20")
    ]


def test_a_failure_that_a_later_result_superseded_is_not_counted(tmp_path):
    run(tmp_path, ["shortest"])
    path = tmp_path / RESULTS
    first = json.loads(path.read_text().splitlines()[0])
    path.write_text(json.dumps(error_line(first)) + "\n" + path.read_text())
    assert "Failed problems" not in report([tmp_path], reps=100)


def test_across_runs_the_failures_are_named_by_run(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    run(a, ["shortest"])
    run(b, ["shortest"])
    fail_one(b, "shortest")
    md = report([a, b], reps=100)
    assert f"{b}: Shortest path 1 of 4" in md and f"{a}: " not in md.split("Failed problems")[1]
    assert len(load_results(b)) == 3


def test_the_commands_say_how_many_problems_failed(tmp_path):
    from typer.testing import CliRunner

    from cors.cli import app

    cli = CliRunner()
    out = tmp_path / "run"
    ran = cli.invoke(
        app,
        [
            "bench",
            "run",
            "--planners",
            "shortest,reference",
            "--problems",
            "restaurant-v2/s1/*",
            "-q",
            "--out",
            str(out),
        ],
    )
    assert ran.exit_code == 0, ran.output
    failed = fail_one(out, "reference")
    reported = cli.invoke(app, ["bench", "report", str(out), "--reps", "100"])
    assert (
        reported.exit_code == 0 and "CoRS, reference judge (upper bound) 1 of " in reported.stdout
    )
    viewed = cli.invoke(app, ["bench", "view", str(out)])
    assert viewed.exit_code == 0 and ", 1 failed;" in viewed.stdout, viewed.output
    html = (out / "viewer.html").read_text()
    data = html.split('<script id="data" type="application/json">', 1)[1].split("</script>", 1)[0]
    assert json.loads(data.replace("<\\/", "</"))["failed"] == {"reference": [failed]}
