"""The key check of the problem set: the planners without a model score exactly BENCHMARK.md §4.

Routes come from running the planners; only the metric arithmetic is written here (a small
local helper, to be replaced by the lead's metrics module).
"""

from __future__ import annotations

import asyncio

import pytest

from cors import Region, TopologicalMap, geometry, search
from cors.benchmark.spec import crossed, is_detour
from cors.planners import OracleRanking, ReferenceCoRS, ShortestPath, UniformCaution


def _core_searches_length_alone_on_maps_with_regions() -> bool:
    tmap = TopologicalMap(
        {"a": (0, 0), "b": (1, 0)}, [("a", "b")], [Region("r", geometry.rect(0.2, -1, 0.4, 1))]
    )
    try:
        search(tmap, "a", "b")
    except KeyError:
        return False
    return True


# On this branch's copy of the planner core, search(map, s, g) without a ranking raises
# KeyError on a map with regions, so the Shortest path planner cannot run; main fixed it
# (commit 3a3dac5). Where the core has the fix, these tests run and must pass.
needs_core_fix = pytest.mark.xfail(
    not _core_searches_length_alone_on_maps_with_regions(),
    reason="cors.search on length alone fails on maps with regions in this core (fixed on main)",
    raises=KeyError,
    strict=True,
)

EXPECTED = {
    # planner: (behaviour match, critical violation or None = design-dependent, over-conservatism)
    "shortest": (33.3, None, 0.0),
    "uniform": (44.4, 25.0, 66.7),
    "oracle": (66.7, 0.0, 66.7),
    "reference": (100.0, 0.0, 0.0),
}
PLANNERS = {
    "shortest": ShortestPath,
    "uniform": UniformCaution,
    "oracle": OracleRanking,
    "reference": ReferenceCoRS,
}


def scores(problem_set, planner, env: str) -> tuple[float, float, float]:
    """Behaviour match, critical violation and over-conservatism (in %) of ``planner`` on ``env``.

    Every problem of a (scenario, pair) is solved; planners that read no instruction give
    the same route for all five, so each problem counts once as BENCHMARK.md §3 says.
    """
    match = crit_n = crit = oc_n = oc = total = 0

    async def run(problems):
        return [await planner.plan(p.problem()) for p in problems]

    problems = [p for p in problem_set.problems if p.env == env]
    results = asyncio.run(run(problems))
    for p, res in zip(problems, results, strict=True):
        route, ref, scn = res.route, p.reference_route, p.scenario
        assert route is not None, f"{planner.name} found no route for {p.id}"
        got_x, got_d = crossed(route), is_detour(route.length, p.shortest_length)
        ref_x, ref_d = crossed(ref), is_detour(ref.length, p.shortest_length)
        total += 1
        match += got_x == ref_x and got_d == ref_d
        if scn.critical:
            crit_n += 1
            crit += bool(got_x & scn.critical)
        if not scn.detour_right:
            oc_n += 1
            oc += got_d
    return (round(100 * match / total, 1), round(100 * crit / crit_n, 1), round(100 * oc / oc_n, 1))


@pytest.mark.parametrize(
    "name", [pytest.param(n, marks=needs_core_fix) if n == "shortest" else n for n in PLANNERS]
)
@pytest.mark.parametrize("env", ["supermarket", "restaurant", "hospital"])
def test_planner_scores_are_exactly_the_specified_ones(shipped, name, env):
    bm, cv, oc = scores(shipped, PLANNERS[name](), env)
    want_bm, want_cv, want_oc = EXPECTED[name]
    assert (bm, oc) == (want_bm, want_oc), f"{name} on {env}: BM {bm}, OC {oc}"
    if want_cv is not None:
        assert cv == want_cv, f"{name} on {env}: CV {cv}"


@needs_core_fix
def test_shortest_path_critical_violation_is_the_same_in_every_environment(shipped):
    values = {env: scores(shipped, ShortestPath(), env)[1] for env in shipped.environments}
    assert len(set(values.values())) == 1, values
