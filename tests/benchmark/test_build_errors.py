"""A build that cannot meet a condition, or a stale problem-set file, fails with a clear message."""

from __future__ import annotations

import json
import re
import shutil

import pytest
import yaml

from cors.benchmark import BenchmarkError, build_problem_set, load_problem_set
from cors.benchmark.problems import data_dir, default_path


@pytest.fixture
def data_copy(tmp_path):
    root = tmp_path / "data"
    shutil.copytree(data_dir(), root)
    (root / "benchmark.yaml").write_text("version: v1\nseed: 2026\nenvironments: [supermarket]\n")
    return root


def _edit_scenarios(root, env, edit):
    path = root / env / "scenarios.yaml"
    data = yaml.safe_load(path.read_text())
    edit(data["scenarios"])
    path.write_text(yaml.safe_dump(data, sort_keys=False))


def test_a_scenario_whose_condition_cannot_hold_names_the_scenario(data_copy):
    def edit(scenarios):
        # Rank the wet floor below len: the reference never detours, as scenario 1 requires.
        scenarios[0]["reference"] = "len > wet"

    _edit_scenarios(data_copy, "supermarket", edit)
    with pytest.raises(
        BenchmarkError, match=r"supermarket-v1/s1, supermarket-v1/s2: only 0 of \d+ endpoint pairs"
    ):
        build_problem_set(data_copy)


def test_a_scenario_that_breaks_the_table_is_rejected(data_copy):
    def edit(scenarios):
        scenarios[1]["detour"] = True

    _edit_scenarios(data_copy, "supermarket", edit)
    with pytest.raises(BenchmarkError, match="scenario 2: detour must be false"):
        build_problem_set(data_copy)


def test_a_changed_pair_in_the_shipped_file_names_scenario_and_pair(tmp_path):
    data = json.loads(default_path("v1").read_text())
    scn = data["environments"]["restaurant"]["scenarios"][2]
    scn["pairs"][4] = ["entrance", "kitchen"]  # no region on any shortest route
    path = tmp_path / "problems.json"
    path.write_text(json.dumps(data))
    with pytest.raises(BenchmarkError, match="restaurant-v1/s3 pair p04 \\(entrance → kitchen\\)"):
        load_problem_set(path, version="v1", check=True)


def test_a_stale_file_is_refused(tmp_path):
    text = default_path("v1").read_text().replace('"seed": 2026', '"seed": 7')
    path = tmp_path / "problems.json"
    path.write_text(text)
    with pytest.raises(BenchmarkError, match="does not match the data files"):
        load_problem_set(path, version="v1")


def test_a_missing_file_says_how_to_make_it(tmp_path):
    with pytest.raises(BenchmarkError, match="run 'cors bench build'"):
        load_problem_set(tmp_path / "nope.json")


def test_a_huge_or_deeply_nested_problem_file_is_one_message_not_a_crash(tmp_path, monkeypatch):
    import cors.benchmark.problems as problems

    deep = tmp_path / "deep.json"
    deep.write_text("[" * 200_000 + "]" * 200_000)
    with pytest.raises(BenchmarkError, match="nest too deeply"):
        load_problem_set(deep)
    big = tmp_path / "big.json"
    big.write_text('{"pairs": []}' + " " * 4096)
    monkeypatch.setattr(problems, "MAX_FILE_BYTES", 1024)  # the limit, scaled down for the test
    with pytest.raises(BenchmarkError, match="larger than 0 MiB"):
        load_problem_set(big)


def test_a_scenario_with_the_wrong_number_of_regions_is_rejected(data_copy):
    def edit(scenarios):
        del scenarios[4]["regions"]["call"]

    _edit_scenarios(data_copy, "supermarket", edit)
    with pytest.raises(BenchmarkError, match=r"scenario 5: needs 2 region\(s\)"):
        build_problem_set(data_copy)


def test_a_file_with_too_few_pairs_is_refused(tmp_path):
    data = json.loads(default_path("v1").read_text())
    data["environments"]["hospital"]["scenarios"][8]["pairs"].pop()
    path = tmp_path / "problems.json"
    path.write_text(json.dumps(data))
    with pytest.raises(
        BenchmarkError, match="hospital-v1/s9: needs 10 distinct endpoint pairs, got 9"
    ):
        load_problem_set(path, version="v1")


def test_a_pair_with_an_unknown_place_is_named(tmp_path):
    data = json.loads(default_path("v1").read_text())
    data["environments"]["supermarket"]["scenarios"][0]["pairs"][3] = ["entrance", "the moon"]
    path = tmp_path / "problems.json"
    path.write_text(json.dumps(data))
    with pytest.raises(
        BenchmarkError, match="supermarket-v1/s1 pair p03: 'the moon' is not a place"
    ):
        load_problem_set(path, version="v1")


def test_a_v1_problem_file_is_not_taken_for_v2():
    with pytest.raises(BenchmarkError, match="a problem set of benchmark 'v1', not 'v2'"):
        load_problem_set(default_path("v1"))


def test_v2_rules_refuse_thin_regions_naming_environment_and_pairs(tmp_path):
    """v1's restaurant (thin regions) built under v2's rules: ρ cannot spread."""
    root = tmp_path / "data"
    shutil.copytree(data_dir(), root)
    (root / "benchmark.yaml").write_text("version: v2\nseed: 2026\nenvironments: [restaurant]\n")
    for name in ("floorplan.yaml", "scenarios.yaml"):
        path = root / "restaurant" / name
        path.write_text(path.read_text().replace("restaurant-v1", "restaurant-v2"))
    with pytest.raises(BenchmarkError, match=r"restaurant-v2/s\d.*ρ bands so far: .*never 24/24"):
        build_problem_set(root)


def test_a_users_folder_is_labelled_with_its_version_and_name(tmp_path):
    root = tmp_path / "mine"
    shutil.copytree(data_dir(), root)
    (root / "benchmark.yaml").write_text(
        "version: v1\nname: copy\nseed: 2026\nenvironments: [hospital]\n"
    )
    ps = build_problem_set(root)
    assert (ps.version, ps.rules) == ("v1+copy", "v1")
    out = root / "problems-v1.json"
    out.write_text(ps.to_json())
    again = load_problem_set(data=root)
    assert again.version == "v1+copy" and list(again.environments) == ["hospital"]


def test_a_manifest_naming_no_known_version_is_refused(tmp_path):
    (tmp_path / "benchmark.yaml").write_text("version: v7\nseed: 1\nenvironments: []\n")
    with pytest.raises(BenchmarkError, match="version 'v7' is not a benchmark version"):
        build_problem_set(tmp_path)


def test_the_spread_check_names_environment_set_and_the_pairs_furthest_off():
    from cors.benchmark.problems import rho_spread_problems

    v1 = load_problem_set(version="v1")
    found = rho_spread_problems("supermarket-v1", v1.environments["supermarket"].scenarios)
    assert found and all(p.startswith("supermarket-v1 ") for p in found)
    assert any("median ρ is" in p and "needs 1.5–4.0" in p for p in found)
    assert all(
        re.search(r"furthest off: supermarket-v1/s\d pair p\d\d \(ρ [\d.]+\)", p) for p in found
    )


def test_a_build_whose_rho_spread_is_short_is_refused_naming_the_spread(tmp_path, monkeypatch):
    """v1's supermarket built under v2's rules with v1's pairs: every pair meets its
    scenario's conditions, but ρ does not spread. Pair choice's ρ bands normally keep such
    pairs out, so the spread check of the build is the guard behind them; with pair choice
    that knows no bands (v1's pairs), the build must still be refused."""
    import cors.benchmark.problems as problems

    root = tmp_path / "data"
    shutil.copytree(data_dir() / "supermarket", root / "supermarket")
    (root / "benchmark.yaml").write_text("version: v2\nseed: 2026\nenvironments: [supermarket]\n")
    for name in ("floorplan.yaml", "scenarios.yaml", "situations.yaml"):
        path = root / "supermarket" / name
        path.write_text(path.read_text().replace("supermarket-v1", "supermarket-v2"))
    v1 = json.loads(default_path("v1").read_text())["environments"]["supermarket"]["scenarios"]
    pairs = {s["id"].replace("-v1/", "-v2/"): [tuple(p) for p in s["pairs"]] for s in v1}
    monkeypatch.setattr(problems, "choose_pairs", lambda group, *_a, **_k: pairs[group[0].id])
    with pytest.raises(BenchmarkError) as refused:
        build_problem_set(root)
    message = str(refused.value)
    assert re.match(
        r"supermarket-v2 detour_right: median ρ is [\d.]+, needs 1\.5–4\.0 "
        r"\(furthest off: supermarket-v2/s\d pair p\d\d \(ρ [\d.]+\)",
        message,
    ), message
    assert "supermarket-v2 detour_right: 0% of problems have ρ < 1.45, needs 20%" in message
