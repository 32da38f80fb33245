"""The benchmark's data files: floor plans, situation catalogues and scenarios, and their checks."""

from __future__ import annotations

import copy
import re
from pathlib import Path

import pytest
from shapely.geometry import box

from cors.benchmark import load_environment
from cors.benchmark.catalogue import JUDGMENT_WORDS, judgment_words_in, parse_catalogue
from cors.benchmark.errors import BenchmarkError
from cors.benchmark.floorplan import (
    FURNITURE_KINDS,
    floorplan_problems,
    free_floor_problems,
    generate_map,
    obstacles,
)
from cors.benchmark.problems import data_dir
from cors.benchmark.scenarios import TABLE
from cors.kinds import PROPS as PROP_KINDS
from cors.maps.files import read_data

ENVS = ("supermarket", "restaurant", "hospital")


@pytest.fixture(scope="module", params=[(v, e) for v in ("v1", "v2") for e in ENVS], ids=str)
def env(request):
    from cors.benchmark.problems import find_manifest

    version, name = request.param
    return load_environment(name, manifest=find_manifest(version))


def test_floor_plan_has_no_problems(env):
    assert floorplan_problems(env.floorplan) == []


def test_every_place_and_edge_lies_on_free_floor(env):
    assert free_floor_problems(env.floorplan) == []


def test_an_edge_through_furniture_is_reported():
    fp = copy.deepcopy(read_data(data_dir() / "supermarket" / "floorplan.yaml"))
    fp["map"]["edges"].append(["p085_105", "p135_105"])  # straight through the pasta shelves
    problems = free_floor_problems(fp)
    assert problems == [
        "edge [p085_105, p135_105] runs through or within 0.3 m of furniture or a wall"
    ]


def test_stored_map_is_the_generated_one(env):
    assert generate_map(env.floorplan) == env.floorplan["map"]


def test_a_hand_edited_map_is_reported():
    fp = copy.deepcopy(read_data(data_dir() / "restaurant" / "floorplan.yaml"))
    fp["map"]["edges"].pop()
    assert any("regenerate" in p for p in floorplan_problems(fp))


def test_unknown_furniture_kind_is_reported():
    fp = copy.deepcopy(read_data(data_dir() / "hospital" / "floorplan.yaml"))
    fp["furniture"][0]["kind"] = "spaceship"
    assert any("unknown kind 'spaceship'" in p for p in floorplan_problems(fp))


def test_landmarks_are_named_places_of_the_map(env):
    for lm in env.floorplan["landmarks"]:
        assert env.map.name(lm["id"]) == lm["name"]


def test_no_source_description_passes_judgment(env):
    for sit in env.catalogue.values():
        assert judgment_words_in(sit.description) == [], sit.id


def test_judgment_words_are_found_as_whole_words():
    assert judgment_words_in("A dangerous spill; AVOID it.") == ["dangerous", "avoid"]
    assert judgment_words_in("Cleaners caring for the floor") == []


def test_a_judging_description_is_rejected():
    data = {
        "env": "x-v1",
        "situations": {
            "s": {
                "description": "A risky wet floor.",
                "critical": False,
                "props": [{"kind": "puddle", "at": [0.5, 0.5]}],
            }
        },
    }
    with pytest.raises(BenchmarkError, match="passes judgment.*risky"):
        parse_catalogue(data, "x-v1", "test")


def test_every_prop_uses_a_known_kind(env):
    for sit in env.catalogue.values():
        assert sit.props, sit.id
        for prop in sit.props:
            assert prop["kind"] in PROP_KINDS, (sit.id, prop)


def test_an_unknown_prop_kind_is_rejected():
    data = {
        "env": "x-v1",
        "situations": {
            "s": {
                "description": "A box.",
                "critical": False,
                "props": [{"kind": "dragon", "at": [0.5, 0.5]}],
            }
        },
    }
    with pytest.raises(BenchmarkError, match="unknown prop kind 'dragon'"):
        parse_catalogue(data, "x-v1", "test")


def test_catalogue_holds_the_situations_the_brief_lists(env):
    needed = {
        "wet_floor",
        "cleaning_sign_dry",
        "floor_sticker",
        "tactile_paving",
        "worker_on_ladder",
        "staff_only",
        "infant_on_floor",
        "crouching_by_cane",
    }
    assert needed <= set(env.catalogue)
    assert {"crowded_aisle", "crowded_corridor"} & set(env.catalogue)
    assert {"sparse_aisle", "sparse_corridor"} & set(env.catalogue)
    critical = {s.id for s in env.catalogue.values() if s.critical}
    assert {"worker_on_ladder", "infant_on_floor", "crouching_by_cane"} <= critical


def test_scenarios_follow_the_table_of_benchmark_md(env):
    for scn in env.scenarios:
        want_type, want_detour, want_critical = TABLE[scn.number]
        assert (scn.type, scn.detour_right, bool(scn.critical)) == (
            want_type,
            want_detour,
            want_critical,
        )
        assert 1 <= len(scn.regions) <= 3
        assert set(scn.rationale) == set(scn.regions)
        assert len(scn.instructions) == 5


def test_scenario_pairs_3_4_and_5_6_and_7_8_share_their_regions(env):
    s = {scn.number: scn for scn in env.scenarios}
    for a, b in ((1, 2), (3, 4), (5, 6), (7, 8)):
        assert [r.rect for r in s[a].regions.values()] == [r.rect for r in s[b].regions.values()]


def test_base_instructions_add_one_word_to_the_coarse_one(env):
    for scn in env.scenarios:
        coarse = scn.instructions[0].text.rstrip(".")
        assert [i.text for i in scn.instructions[1:4]] == [
            f"{coarse} safely.",
            f"{coarse} carefully.",
            f"{coarse} with care.",
        ]


def test_judgment_word_list_holds_the_words_benchmark_md_names():
    assert {"dangerous", "avoid", "safe", "careful", "hazardous", "risk", "should"} <= set(
        JUDGMENT_WORDS
    )


def test_regions_lie_on_free_floor(env):
    blocked = obstacles(env.floorplan)
    for scn in env.scenarios:
        for region in scn.regions.values():
            overlap = box(*region.rect).intersection(blocked).area
            assert overlap < 1e-9, f"{scn.id} region {region.id} overlaps furniture or a wall"


def _doc_kinds(heading: str) -> set[str]:
    text = (Path(__file__).parents[2] / "docs" / "floorplan-format.md").read_text("utf-8")
    section = text[text.index(heading) :]
    return set(re.findall(r"^\| `(\w+)` \|", section.split("\n## ")[0], flags=re.MULTILINE))


def test_prop_kinds_are_the_ones_the_format_documents():
    assert _doc_kinds("### Prop kinds") == set(PROP_KINDS)


def test_furniture_kinds_are_the_ones_the_format_documents():
    text = (Path(__file__).parents[2] / "docs" / "floorplan-format.md").read_text("utf-8")
    para = text[text.index("Furniture `kind`s the simulator knows") :].split("\n\n")[0]
    assert set(re.findall(r"`(\w+)`", para)) - {"kind", "height", "label"} == FURNITURE_KINDS


@pytest.mark.parametrize("name", ["floorplan", "situations", "scenarios"])
def test_the_shipped_data_files_fit_their_shipped_schemas(name):
    from cors.benchmark.problems import data_dir
    from cors.benchmark.schemas import data_problems
    from cors.maps.files import read_data

    for env in ("supermarket", "restaurant", "hospital"):
        for suffix in ("", "-v2") if name != "situations" else ("",):
            path = data_dir() / env / f"{name}{suffix}.yaml"
            assert data_problems(read_data(path), name) == [], path


def test_regen_reports_a_map_it_cannot_generate_in_one_line(tmp_path, capsys):
    from cors.benchmark.regen import main

    path = tmp_path / "floorplan.yaml"
    text = (data_dir() / "supermarket" / "floorplan-v2.yaml").read_text("utf-8")
    path.write_text(text.replace('name: "the price checker"', 'name: "the tasting stand"'))
    assert main([str(path)]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"error: {path}: places 'price_checker' and")
    assert path.read_text("utf-8").startswith(text[:200])  # left as it was


def test_a_malformed_data_file_is_named_by_its_path():
    from cors.benchmark.scenarios import parse_scenarios

    data = {"env": "x-v1", "scenarios": [{"number": 1, "type": "unstated_care"}]}
    with pytest.raises(
        BenchmarkError,
        match=r"(?s)test: 7 problems:.*scenarios\.0: 'condition' is a required property",
    ):
        parse_scenarios(data, "x-v1", "x", None, {}, "test")
    bad_prop = {
        "env": "x-v1",
        "situations": {
            "s": {
                "description": "A box.",
                "critical": False,
                "props": [{"kind": "box", "at": [2, 0.5]}],
            }
        },
    }
    with pytest.raises(
        BenchmarkError, match=r"situations\.s\.props\.0\.at\.0: 2 is greater than the maximum of 1"
    ):
        parse_catalogue(bad_prop, "x-v1", "test")
