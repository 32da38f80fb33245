"""Partial runs: problem-id globs, the stratified sample, and a resumed run's selection."""

from __future__ import annotations

import json
from collections import Counter
from math import floor

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from cors.benchmark.selection import Selection, SelectionError, stratified_sample, stratum
from cors.cli import app

runner = CliRunner()


def test_a_tenth_of_the_benchmark_is_135_problems_one_of_each_level_and_three_base_per_scenario(
    shipped,
):
    chosen = Selection(fraction=0.1, seed=1).choose(shipped.problems)
    assert len(chosen) == 135
    per_cell = Counter(stratum(p) for p in chosen)
    assert len({(env, sc) for env, sc, _ in per_cell}) == 27  # every scenario is in the sample
    assert all(n == (3 if level == "base" else 1) for (_, _, level), n in per_cell.items())


def test_the_sample_depends_on_the_seed_and_only_on_it(shipped):
    a = [p.id for p in Selection(fraction=0.1, seed=1).choose(shipped.problems)]
    assert a == [p.id for p in Selection(fraction=0.1, seed=1).choose(shipped.problems)]
    assert a != [p.id for p in Selection(fraction=0.1, seed=2).choose(shipped.problems)]


@settings(max_examples=60, deadline=None)
@given(
    sizes=st.lists(st.integers(1, 12), min_size=1, max_size=8),
    fraction=st.floats(0.01, 1.0),
    seed=st.integers(0, 10),
)
def test_each_stratum_gets_its_share_rounded_and_the_total_is_the_rounded_fraction(
    sizes, fraction, seed
):
    ids = [f"{s}/{i}" for s, n in enumerate(sizes) for i in range(n)]
    strata = [s for s, n in enumerate(sizes) for _ in range(n)]
    got = stratified_sample(ids, strata, fraction, seed)
    assert len(set(got)) == len(got) == round(fraction * len(ids))
    counts = Counter(int(i.split("/")[0]) for i in got)
    for s, n in enumerate(sizes):
        assert floor(fraction * n) <= counts[s] <= floor(fraction * n) + 1


def test_globs_keep_the_matching_problem_ids(shipped):
    chosen = Selection(("supermarket-*/s1/*", "*/coarse-1")).choose(shipped.problems)
    assert {p.id for p in chosen} == {
        p.id
        for p in shipped.problems
        if (p.env == "supermarket" and p.scenario.number == 1) or p.id.endswith("/coarse-1")
    }


def test_a_sample_with_globs_is_drawn_from_the_matching_problems(shipped):
    chosen = Selection(("hospital-*",), 0.2, seed=3).choose(shipped.problems)
    assert len(chosen) == 90 and {p.env for p in chosen} == {"hospital"}
    assert Counter(p.level for p in chosen) == {"coarse": 18, "base": 54, "detailed": 18}


def test_a_glob_that_matches_nothing_and_a_bad_fraction_are_named(shipped):
    with pytest.raises(SelectionError, match="'garden/\\*' matches no problem id"):
        Selection(("garden/*",)).choose(shipped.problems)
    with pytest.raises(SelectionError, match="fraction in \\(0, 1\\]"):
        Selection(fraction=1.5)


def bench_run(out, *args):
    return runner.invoke(
        app, ["bench", "run", "--planners", "shortest,reference", "--out", str(out), "-q", *args]
    )


def test_a_sampled_run_solves_the_sample_records_it_and_the_report_says_it_is_partial(tmp_path):
    out = tmp_path / "run"
    result = bench_run(out, "--sample", "0.1", "--seed", "1")
    assert result.exit_code == 0, result.output
    assert "partial run: 135 of 1350 problems" in result.stdout
    records = [json.loads(x) for x in (out / "results.jsonl").read_text().splitlines()]
    reference = [r for r in records if r["planner"] == "reference"]
    assert len(reference) == 135
    # the planner that reads no instruction solves the endpoint pairs of the sample once each
    pairs = {r["id"].rsplit("/", 1)[0] for r in reference}
    assert {r["id"] for r in records if r["planner"] == "shortest"} == pairs
    selection = json.loads((out / "run.json").read_text())["selection"]
    assert selection == {"sample": 0.1, "seed": 1, "n": 135, "of": 1350}
    assert json.loads((out / "summary.json").read_text())["selection"] == selection
    report = runner.invoke(app, ["bench", "report", str(out), "--reps", "100"])
    assert report.exit_code == 0, report.output
    assert "Partial: 135 of 1350 problems (a stratified 10 % sample, seed 1)" in report.stdout
    assert "(n=45)" in report.stdout  # each cell says how few records it rests on
    csv_text = runner.invoke(
        app, ["bench", "report", str(out), "--reps", "100", "--format", "csv"]
    ).stdout
    assert (
        ",reference," in csv_text and "CoRS, reference judge (upper bound)" in csv_text
    )  # rows carry labels


def test_going_on_with_another_selection_is_refused(tmp_path):
    out = tmp_path / "run"
    assert bench_run(out, "--problems", "hospital-v2/s2/*").exit_code == 0
    again = bench_run(out, "--problems", "hospital-v2/s2/*")
    assert again.exit_code == 0 and "0 records written" in again.stdout
    for other in (["--problems", "hospital-v2/s3/*"], ["--sample", "0.1"], []):
        refused = bench_run(out, *other)
        assert refused.exit_code == 2
        assert (
            refused.stderr.startswith("error: ")
            and "was run on problems hospital-v2/s2/*" in refused.stderr
        )
    full = tmp_path / "full"
    assert bench_run(full, "--envs", "hospital").exit_code == 0
    refused = bench_run(full, "--envs", "hospital", "--sample", "0.5")
    assert refused.exit_code == 2 and "was run on all problems" in refused.stderr
