"""The runner: one record per planner and problem, resumable after a kill, summary from records."""

from __future__ import annotations

import asyncio
import json

import pytest

from cors.benchmark.record import Reference
from cors.benchmark.runner import (
    RESULTS,
    SUMMARY,
    RunError,
    load_results,
    read_records,
    run_benchmark,
)
from cors.planners import make_planner
from tests.benchmark.fake import FakeProblemSet
from tests.benchmark.records import error_line

PLANNERS = ["shortest", "uniform", "oracle", "reference"]


def run(out, planners=PLANNERS, **kw):
    return asyncio.run(
        run_benchmark(FakeProblemSet(), {n: make_planner(n) for n in planners}, out, **kw)
    )


def test_planners_without_instructions_solve_each_pair_once_the_others_every_problem(tmp_path):
    result = run(tmp_path)
    records = load_results(tmp_path)
    by = {}
    for r in records:
        by.setdefault(r.planner, []).append(r)
    assert len(by["shortest"]) == len(by["uniform"]) == len(by["oracle"]) == 4  # pairs
    assert len(by["reference"]) == 20  # pairs × 5 instructions
    assert {r.level for r in by["reference"]} == {"coarse", "base", "detailed"}
    assert all(r.level is None for r in by["shortest"])
    assert result.done == 32 and result.skipped == 0
    assert json.loads((tmp_path / SUMMARY).read_text())["planners"] == result.summary["planners"]


def test_records_carry_route_metric_inputs_trace_and_timings(tmp_path):
    run(tmp_path, ["reference"])
    rec = next(r for r in load_results(tmp_path) if r.id == "shop-v1/s1/p00/coarse-1")
    assert rec.route == ("entrance", "front_left", "front_mid", "front_right", "backroom")
    assert rec.crossed == ("sticker",) and rec.detour is True
    assert rec.reference == Reference(("sticker",), True, 36.0, "wet > len > sticker")
    assert rec.outcome.behavior_match is True
    assert rec.trace.upper_bound is True and rec.trace.ranking == (("wet",), ("len",), ("sticker",))
    assert rec.trace.judgments
    # the planner's own time: measured (a sort and a search take more than the microsecond
    # it is rounded to) and within the record's wall time, which also holds building the problem
    assert 0 < rec.seconds <= rec.wall_seconds


def test_the_summary_scores_each_planner_per_environment(tmp_path):
    summary = run(tmp_path).summary["planners"]
    # reference reproduces the reference route everywhere
    assert summary["reference"]["all"]["behavior_match"] == 100.0
    # shortest crosses the wet floor on s1's first pair (a detour is right); on s1's second
    # pair no route crosses the wet floor, and in s2 crossing is right
    assert summary["shortest"]["shop"]["behavior_match"] == 66.7
    # in s8 the uniform route crosses the ladder (less inside), a critical violation
    assert summary["uniform"]["ward"]["critical_violation"] == 100.0
    assert summary["oracle"]["ward"]["critical_violation"] == 0.0
    assert summary["shortest"]["shop"]["over_conservatism"] == 0.0
    assert summary["uniform"]["shop"]["over_conservatism"] == 100.0
    assert summary["uniform"]["all"]["pair_agreement"] is None
    assert summary["uniform"]["all"]["n"] == 4


def test_a_second_run_skips_every_finished_record(tmp_path):
    run(tmp_path)
    again = run(tmp_path)
    assert again.done == 0 and again.skipped == 32
    assert len(load_results(tmp_path)) == 32


def test_a_torn_last_line_is_dropped_and_redone(tmp_path):
    run(tmp_path, ["shortest"])
    path = tmp_path / RESULTS
    data = path.read_bytes()
    last_start = data.rstrip(b"\n").rfind(b"\n") + 1
    path.write_bytes(data[: last_start + 25])  # a kill in the middle of the last write
    assert len(read_records(path)) == 3
    assert path.read_bytes() == data[:last_start]
    again = run(tmp_path, ["shortest"])
    assert again.done == 1 and len(load_results(tmp_path)) == 4
    assert sorted(r.id for r in load_results(tmp_path)) == sorted(
        json.loads(line)["id"] for line in data.splitlines()
    )


def test_a_damaged_line_in_the_middle_is_an_error_and_nothing_is_dropped(tmp_path):
    run(tmp_path, ["shortest"])
    path = tmp_path / RESULTS
    lines = path.read_bytes().split(b"\n")
    lines[1] = b"{not json"
    path.write_bytes(b"\n".join(lines))
    before = path.read_bytes()
    with pytest.raises(RunError, match="line 2 is not a whole JSON record"):
        run(tmp_path, ["shortest"])
    assert path.read_bytes() == before


def test_a_kill_mid_run_loses_nothing_written(tmp_path):
    class Boom(Exception):
        pass

    calls = {"n": 0}

    def progress(done, total, record):
        if record is not None:
            calls["n"] += 1
            if calls["n"] == 5:
                raise Boom

    with pytest.raises(Boom):
        run(tmp_path, ["reference"], jobs=1, progress=progress)
    assert len(load_results(tmp_path)) == 5
    again = run(tmp_path, ["reference"])
    assert again.skipped == 5 and again.done == 15


def test_results_of_another_benchmark_version_are_refused(tmp_path):
    run(tmp_path, ["shortest"])
    path = tmp_path / RESULTS
    path.write_text(path.read_text().replace('"benchmark": "fake-v1"', '"benchmark": "old"'))
    with pytest.raises(RunError, match="holds results of benchmark old"):
        run(tmp_path, ["shortest"])


def test_unknown_environments_are_named(tmp_path):
    with pytest.raises(RunError, match="unknown environment mall"):
        run(tmp_path, envs=["mall"])


def test_envs_restrict_the_run(tmp_path):
    run(tmp_path, ["shortest"], envs=["ward"])
    assert {r.env for r in load_results(tmp_path)} == {"ward"}


def test_report_reads_a_run_in_every_format(tmp_path):
    from cors.benchmark.report import report

    run(tmp_path)
    md = report([tmp_path], "md", reps=200)
    assert "### Table I" in md and "| Shortest path |" in md
    assert "### Behavior match by problem type and level" in md
    assert "CoRS, reference judge (upper bound)" in md
    assert "[" in md  # intervals
    latex = report([tmp_path], "latex", reps=200)
    assert "\\toprule" in latex and "$\\uparrow$" in latex
    # Table I's metric groups span their environment columns, as in the paper
    assert (
        "\\multicolumn{2}{c}{Behavior match $\\uparrow$}" in latex
        and "\\cmidrule(lr){2-3}" in latex
    )
    csv_text = report([tmp_path], "csv", reps=200)
    header = csv_text.splitlines()[0].split(",")
    assert header[:4] == ["table", "planner", "env", "metric"] and "ci_low" in header


def test_report_across_runs_adds_the_ablation_table(tmp_path):
    from cors.benchmark.report import ablation_table, report
    from cors.benchmark.runner import load_results

    a, b = tmp_path / "a", tmp_path / "b"
    run(a, ["reference"])
    run(b, ["reference"])
    table = ablation_table(
        [("a", load_results(a)), ("b", load_results(b))], planner="reference", ci=False
    )
    assert [label for label, _ in table.rows] == ["a", "b"]
    assert table.rows[0][1][0].value == 100.0
    assert "Table I" in report([a, b], reps=100)


def test_an_out_path_that_is_a_file_is_a_clear_error(tmp_path):
    blocker = tmp_path / "afile"
    blocker.write_text("")
    with pytest.raises(RunError, match="cannot use .* as the run directory"):
        run(blocker, ["shortest"])


# -- failures, locking, duplicates ---------------------------------------------------------------


class Flaky:
    """The reference planner, except that ``fails(problem)`` decides per call whether this
    call raises ``error`` instead (a model request that failed after its retries)."""

    uses_model = True
    reads_instruction = True
    label = "flaky"

    def __init__(self, fails, error=None):
        from cors.models.errors import ProviderError

        self.inner = make_planner("reference")
        self.fails = fails
        self.error = error or ProviderError(
            "HTTP 500: overloaded (gave up after 5 attempts)", status=500
        )
        self.asked: list[str] = []

    async def plan(self, problem):
        self.asked.append(problem.id)
        if self.fails(problem):
            raise self.error
        return await self.inner.plan(problem)


def run_flaky(out, planner, **kw):
    return asyncio.run(
        run_benchmark(FakeProblemSet(), {"flaky": planner}, out, retry_pause=0.0, **kw)
    )


def test_a_failed_problem_is_tried_again_at_the_end_and_the_run_finishes(tmp_path):
    seen: dict[str, int] = {}

    def fails(problem):  # the first ask of every other problem fails
        seen[problem.id] = seen.get(problem.id, 0) + 1
        return len(seen) % 2 == 0 and seen[problem.id] == 1

    result = run_flaky(tmp_path, Flaky(fails))
    assert result.recovered > 0 and result.failed == 0
    records = load_results(tmp_path, errors=True)
    assert len(records) == 20 and not any(r.is_error for r in records)
    assert result.summary["failed"] == {}


def test_a_problem_that_keeps_failing_is_an_error_record_in_no_metric_and_the_next_run_retries_it(
    tmp_path,
):
    bad = {p.id for p in FakeProblemSet().problems[::9]}
    planner = Flaky(lambda p: p.id in bad)
    result = run_flaky(tmp_path, planner)
    assert len(bad) == 3 and result.failed == 3 and result.done == 17
    errors = [r for r in load_results(tmp_path, errors=True) if r.is_error]
    assert {r.id for r in errors} == bad
    assert all("gave up after 5 attempts" in r.error for r in errors)
    everything = load_results(tmp_path, errors=True)
    assert load_results(tmp_path) == [r for r in everything if not r.is_error]
    assert result.summary["planners"]["flaky"]["all"]["n"] == 17  # the failed ones count nowhere
    assert result.summary["failed"] == {"flaky": 3}
    # twice each (the first pass and the retry at the end), nothing else asked twice
    assert sorted(i for i in planner.asked if i in bad) == sorted([*bad, *bad])
    # the next run asks exactly the failed problems, and their results supersede the errors
    again = Flaky(lambda p: False)
    result = run_flaky(tmp_path, again)
    assert sorted(again.asked) == sorted(bad)
    assert result.failed == 0 and result.summary["failed"] == {}
    assert result.summary["planners"]["flaky"]["all"]["n"] == 20


def test_a_quota_error_stops_the_run(tmp_path):
    from cors.models.errors import QuotaExceeded

    with pytest.raises(QuotaExceeded):
        run_flaky(tmp_path, Flaky(lambda p: True, QuotaExceeded("no credit")))


def test_a_second_run_on_a_locked_directory_stops_at_once_naming_the_holder(tmp_path):
    from cors.benchmark.runner import RunLocked
    from tests.models.conftest import another_process_holding_the_run_lock

    with another_process_holding_the_run_lock(tmp_path) as holder:
        with pytest.raises(RunLocked, match=f"in use by another run \\(process {holder.pid} on "):
            run(tmp_path, ["shortest"])
        assert not (tmp_path / RESULTS).exists()  # it wrote nothing
    assert run(tmp_path, ["shortest"]).done == 4  # the lock went with its process


def test_a_run_killed_with_sigkill_leaves_no_stale_lock(tmp_path):
    from tests.models.conftest import another_process_holding_the_run_lock

    with another_process_holding_the_run_lock(tmp_path) as holder:
        holder.kill()  # SIGKILL: no cleanup runs; the OS releases the lock
        holder.wait(timeout=30)
        assert (tmp_path / "run.lock").exists()
        assert run(tmp_path, ["shortest"]).done == 4


def test_the_lock_is_released_when_a_run_ends_and_is_reentrant_in_a_process(tmp_path):
    from cors.benchmark.runner import run_lock

    with run_lock(tmp_path):
        assert run(tmp_path, ["shortest"]).done == 4  # the same process may run inside its own lock
    with run_lock(tmp_path):
        pass


def test_report_refuses_a_results_file_that_holds_a_record_twice(tmp_path):
    from cors.benchmark.report import report

    run(tmp_path, ["shortest"])
    path = tmp_path / RESULTS
    lines = path.read_text().splitlines(keepends=True)
    path.write_text("".join(lines + lines[:1]))
    with pytest.raises(RunError, match="has two records for .* two runs wrote this file at once"):
        report([tmp_path], reps=100)


def test_report_skips_error_records_and_takes_a_later_result(tmp_path):
    from cors.benchmark.report import results_once

    run(tmp_path, ["shortest"])
    path = tmp_path / RESULTS
    first = json.loads(path.read_text().splitlines()[0])
    path.write_text(json.dumps(error_line(first)) + "\n" + path.read_text())
    assert len(results_once(tmp_path)) == 4


def test_urls_are_stored_without_credentials(tmp_path):
    secret = "sk-planted-0123456789abcdefSECRET"
    settings = {
        "base_url": f"http://user:{secret}@127.0.0.1:9/v1?api_key={secret}&region=eu",
        "model": "openai:m",
    }
    run(tmp_path, ["shortest"], settings=settings)
    stored = (tmp_path / "run.json").read_text()
    assert secret not in stored
    assert (
        json.loads(stored)["settings"]["base_url"] == "http://127.0.0.1:9/v1?api_key=***&region=eu"
    )
