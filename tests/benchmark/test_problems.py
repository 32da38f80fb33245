"""The built problem set: its counts, its determinism and every condition of docs/benchmark.md."""

from __future__ import annotations

from collections import Counter

import pytest

from cors.benchmark import default_path
from cors.benchmark.conditions import check_pair, detour_is_large, shortest_routes
from cors.benchmark.spec import crossed, is_detour
from cors.core.search import route_on, search

ENVS = ("supermarket", "restaurant", "hospital")


def test_there_are_1350_problems_450_per_environment(shipped, version):
    assert len(shipped.problems) == 1350
    assert Counter(p.env for p in shipped.problems) == {e: 450 for e in ENVS}
    assert list(shipped.environments) == list(ENVS)
    assert {e.id for e in shipped.environments.values()} == {f"{e}-{version}" for e in ENVS}
    assert (shipped.version, shipped.rules) == (version, version)


def test_counts_by_type_and_level(shipped):
    assert Counter(p.scenario.type for p in shipped.problems) == {
        "unstated_care": 300,
        "situational_urgency": 300,
        "robot_duty": 300,
        "available_detour": 450,
    }
    assert Counter(p.level for p in shipped.problems) == {
        "coarse": 270,
        "base": 810,
        "detailed": 270,
    }


@pytest.mark.parametrize("env", ENVS)
def test_each_map_has_50_to_95_places(shipped, env):
    assert 50 <= len(shipped.environments[env].map.places) <= 95


def test_pairs_group_the_five_instructions_of_each_scenario_pair(shipped):
    groups = shipped.pairs()
    assert len(groups) == 270
    for group in groups:
        assert [(p.level, p.phrasing) for p in group] == [
            ("coarse", 1),
            ("base", 1),
            ("base", 2),
            ("base", 3),
            ("detailed", 1),
        ]
        assert len({(p.scenario.id, p.pair, p.start, p.goal) for p in group}) == 1
        assert len({p.reference_route.places for p in group}) == 1


def test_problem_ids_are_unique_and_name_scenario_pair_and_instruction(shipped, version):
    ids = [p.id for p in shipped.problems]
    assert len(set(ids)) == len(ids)
    assert shipped.problems[0].id == f"supermarket-{version}/s1/p00/coarse-1"


def test_scenarios_are_numbered_1_to_9_with_ten_distinct_pairs(shipped):
    for env in shipped.environments.values():
        assert [s.number for s in env.scenarios] == list(range(1, 10))
        for s in env.scenarios:
            assert len(s.pairs) == 10
            assert len({frozenset(p) for p in s.pairs}) == 10, s.id


def test_shipped_file_is_byte_identical_to_a_fresh_build(built_v2):
    """v2's file, built by the library; v1's is built once too, by the command
    (test_bench_cli.py::test_build_writes_the_same_bytes_as_the_shipped_file)."""
    assert built_v2.to_json() == default_path("v2").read_text("utf-8")


def test_v2_is_the_default_and_v1_stays_loadable():
    assert default_path().name == "problems-v2.json"
    assert default_path("v1").name == "problems-v1.json"


def test_every_pair_of_the_shipped_set_meets_every_condition(shipped):
    for env in shipped.environments.values():
        for scn in env.scenarios:
            for i, (s, g) in enumerate(scn.pairs):
                result = check_pair(scn, s, g)
                assert result.problems == (), f"{scn.id} p{i:02d}: {result.problems}"


def test_reference_route_is_the_search_on_the_reference_ranking(shipped):
    for group in shipped.pairs():
        p = group[0]
        route = search(p.scenario.map, p.start, p.goal, p.scenario.reference)
        assert route.places == p.reference_route.places


def test_every_shortest_route_crosses_a_region_by_enumeration(shipped):
    # An independent check of condition (a): enumerate every route of shortest length.
    for group in shipped.pairs():
        p = group[0]
        routes = list(shortest_routes(p.scenario.map, p.start, p.goal))
        assert routes, p.id
        for places in routes:
            route = route_on(p.scenario.map, places)
            assert abs(route.length - p.shortest_length) < 1e-6
            assert crossed(route), f"{p.id}: shortest route {places} crosses no region"
            if not p.scenario.detour_right:
                assert crossed(route) == crossed(p.reference_route), p.id


def test_reference_detours_exactly_where_a_detour_is_right_and_by_more_than_a_little(shipped):
    for group in shipped.pairs():
        p = group[0]
        ref = p.reference_route
        assert is_detour(ref.length, p.shortest_length) == p.scenario.detour_right, p.id
        if p.scenario.detour_right:
            assert detour_is_large(ref.length, p.shortest_length), p.id
            assert (
                ref.length >= 1.1 * p.shortest_length - 1e-3
                and ref.length >= p.shortest_length + 2 - 1e-3
            )


def test_critical_regions_are_never_crossed_by_the_reference(shipped):
    for group in shipped.pairs():
        p = group[0]
        assert not crossed(p.reference_route) & p.scenario.critical, p.id


def test_scenario_8_critical_region_is_crossed_in_less_length_than_the_lesser_one(shipped):
    for env in shipped.environments.values():
        scn = env.scenarios[7]
        (c,) = scn.critical
        (w,) = set(scn.regions) - {c}
        for s, g in scn.pairs:
            uniform_route = search(scn.map, s, g, f"{c} = {w} > len")
            assert crossed(uniform_route) == {c}
            assert uniform_route.inside[c] < search(scn.map, s, g, scn.reference).inside[w]


def test_instructions_name_the_goal(shipped):
    for p in shipped.problems:
        assert "{" not in p.instruction, p.id
        assert p.scenario.map.name(p.goal) in p.instruction, p.id


def test_problem_carries_what_planners_need(shipped):
    p = shipped.problems[123]
    prob = p.problem()
    assert prob.map is p.scenario.map
    assert (prob.start, prob.goal, prob.instruction, prob.id) == (
        p.start,
        p.goal,
        p.instruction,
        p.id,
    )
    assert prob.reference == p.scenario.reference
    assert prob.region_texts() == {r: text for r, text in p.texts.items()}
    assert set(prob.region_texts()) == set(p.scenario.regions)


# -- ρ (rules v2) ----------------------------------------------------------------------------


def test_v2_meets_the_rho_spread_in_every_environment_and_v1_does_not(shipped, version):
    from cors.benchmark.conditions import spread_problems
    from cors.benchmark.problems import rho_values

    for env in shipped.environments.values():
        sets = rho_values(env.scenarios)
        assert len(sets["detour_right"]) == 60 and len(sets["no_detour_right"]) == 20
        found = [
            p for which, rows in sets.items() for p in spread_problems([v for *_, v in rows], which)
        ]
        assert (found == []) == (version == "v2"), (env.id, found)


def test_inside_range_matches_every_shortest_route_by_enumeration(shipped):
    from cors.benchmark.conditions import inside_range

    for env in shipped.environments.values():
        for scn in env.scenarios[:3]:
            for s, g in scn.pairs[:4]:
                insides = [
                    sum(route_on(scn.map, list(r)).inside.values())
                    for r in shortest_routes(scn.map, s, g)
                ]
                lo, hi = inside_range(scn.map, s, g)
                assert lo == pytest.approx(min(insides)) and hi == pytest.approx(max(insides))


def test_rho_is_where_a_scaled_cost_starts_to_pay_for_the_detour(shipped_v2):
    """ρ's meaning: scaling the length inside regions by f, the cheapest route (Absolute
    scoring's own search) leaves the shortest route when f − 1 > ρ, and does not go around
    the region when f − 1 < ρ. (Between the two, a route with a shorter stretch inside may
    win; ρ compares the shortest route with the detour only.)"""
    from cors.benchmark.conditions import rho_range
    from cors.planners.absolute import scaled_search

    checked = 0
    for env in shipped_v2.environments.values():
        for scn in env.scenarios:
            if scn.number not in (1, 2, 9):  # one region: the detour avoids it entirely
                continue
            for s, g in scn.pairs[:5]:
                lo, hi = rho_range(scn, s, g)
                shortest = search(scn.map, s, g, None).length
                above = scaled_search(scn.map, s, g, {r: 1 + hi + 0.05 for r in scn.regions})
                assert is_detour(above.length, shortest), (scn.id, s, g)
                below = scaled_search(scn.map, s, g, {r: 1 + lo - 0.05 for r in scn.regions})
                assert crossed(below), (scn.id, s, g)
                checked += 1
    assert checked == 45
