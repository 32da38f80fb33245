"""The key check of the problem set: the planners without a model score exactly docs/benchmark.md
in every environment, through the same runner and metrics as ``cors bench run``.

Routes come from running the planners on every problem; nothing here is a stored result.
"""

from __future__ import annotations

import asyncio

import pytest

from cors.benchmark.runner import load_results, run_benchmark
from cors.planners import make_planner

EXPECTED = {
    # planner: (behaviour match, critical violation or None = design-dependent, over-conservatism)
    "shortest": (33.3, None, 0.0),
    "uniform": (44.4, 25.0, 66.7),
    "oracle": (66.7, 0.0, 66.7),
    "reference": (100.0, 0.0, 0.0),
}
ENVS = ("supermarket", "restaurant", "hospital")


@pytest.fixture(scope="module")
def run(shipped, tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    result = asyncio.run(run_benchmark(shipped, {n: make_planner(n) for n in EXPECTED}, out))
    return result, load_results(out)


@pytest.mark.parametrize("name", list(EXPECTED))
@pytest.mark.parametrize("env", ENVS)
def test_planner_scores_are_exactly_the_specified_ones(run, name, env):
    got = run[0].summary["planners"][name][env]
    want_bm, want_cv, want_oc = EXPECTED[name]
    assert (got["behavior_match"], got["over_conservatism"]) == (want_bm, want_oc), got
    if want_cv is not None:
        assert got["critical_violation"] == want_cv, got


def test_every_problem_is_solved_once_per_planner_that_reads_it(run):
    summary = run[0].summary["planners"]
    assert summary["reference"]["all"]["n"] == 1350
    assert all(summary[p]["all"]["n"] == 270 for p in ("shortest", "uniform", "oracle"))
    assert all(summary[p][env]["no_route"] == 0 for p in EXPECTED for env in ENVS)


def test_shortest_path_critical_violation_is_the_same_in_every_environment(run):
    values = {
        env: run[0].summary["planners"]["shortest"][env]["critical_violation"] for env in ENVS
    }
    assert len(set(values.values())) == 1, values


def test_rho_from_the_run_records_meets_the_v2_spread(run, version):
    from cors.benchmark.conditions import rho_from_records, spread_problems

    sets = rho_from_records(run[1])
    assert set(sets) == set(ENVS)
    for env, per in sets.items():
        assert (len(per["detour_right"]), len(per["no_detour_right"])) == (60, 20)
        found = [p for which, values in per.items() for p in spread_problems(values, which)]
        assert (found == []) == (version == "v2"), (env, found)


def test_the_reference_judge_reproduces_every_reference_route(run, shipped):
    by_id = {p.id: p for p in shipped.problems}
    for record in run[1]:
        if record.planner == "reference":
            ref = by_id[record.id].reference_route
            assert record.length == pytest.approx(ref.length)
            assert record.crossed == record.reference.crossed
