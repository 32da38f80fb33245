"""A build that cannot meet a condition, or a stale problem-set file, fails with a clear message."""

from __future__ import annotations

import json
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
    data = json.loads(default_path().read_text())
    scn = data["environments"]["restaurant"]["scenarios"][2]
    scn["pairs"][4] = ["entrance", "kitchen"]  # no region on any shortest route
    path = tmp_path / "problems.json"
    path.write_text(json.dumps(data))
    with pytest.raises(BenchmarkError, match="restaurant-v1/s3 pair p04 \\(entrance → kitchen\\)"):
        load_problem_set(path, check=True)


def test_a_stale_file_is_refused(tmp_path):
    text = default_path().read_text().replace('"seed": 2026', '"seed": 7')
    path = tmp_path / "problems.json"
    path.write_text(text)
    with pytest.raises(BenchmarkError, match="does not match the data files"):
        load_problem_set(path)


def test_a_missing_file_says_how_to_make_it(tmp_path):
    with pytest.raises(BenchmarkError, match="run 'cors bench build'"):
        load_problem_set(tmp_path / "nope.json")


def test_a_scenario_with_the_wrong_number_of_regions_is_rejected(data_copy):
    def edit(scenarios):
        del scenarios[4]["regions"]["call"]

    _edit_scenarios(data_copy, "supermarket", edit)
    with pytest.raises(BenchmarkError, match=r"scenario 5: needs 2 region\(s\)"):
        build_problem_set(data_copy)


def test_a_file_with_too_few_pairs_is_refused(tmp_path):
    data = json.loads(default_path().read_text())
    data["environments"]["hospital"]["scenarios"][8]["pairs"].pop()
    path = tmp_path / "problems.json"
    path.write_text(json.dumps(data))
    with pytest.raises(
        BenchmarkError, match="hospital-v1/s9: needs 10 distinct endpoint pairs, got 9"
    ):
        load_problem_set(path)


def test_a_pair_with_an_unknown_place_is_named(tmp_path):
    data = json.loads(default_path().read_text())
    data["environments"]["supermarket"]["scenarios"][0]["pairs"][3] = ["entrance", "the moon"]
    path = tmp_path / "problems.json"
    path.write_text(json.dumps(data))
    with pytest.raises(
        BenchmarkError, match="supermarket-v1/s1 pair p03: 'the moon' is not a place"
    ):
        load_problem_set(path)
