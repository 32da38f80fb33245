"""The recorded blind passes (docs/blind/passN/) match the shipped catalogues, their counts
add up, every quoted word is the describer's, and docs/simulator.md shows them as recorded."""

from __future__ import annotations

import importlib.util
import json
import re
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "cors" / "benchmark" / "data"
ENVS = ("supermarket", "restaurant", "hospital")


def _tables_module():
    spec = importlib.util.spec_from_file_location(
        "blind_tables", ROOT / "benchmarks" / "blind_tables.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


TABLES = _tables_module()
PASSES = TABLES.passes()
LAST_N, LAST = PASSES[-1]


def _catalogue_facts(env: str) -> dict[str, list[str]]:
    doc = yaml.safe_load((DATA / env / "situations.yaml").read_text(encoding="utf-8"))
    return {sid: [f["fact"] for f in s.get("facts", [])] for sid, s in doc["situations"].items()}


def _descriptions(n: int, env: str) -> dict:
    return json.loads(
        (ROOT / "docs" / "blind" / f"pass{n}" / f"{env}.json").read_text(encoding="utf-8")
    )


@pytest.mark.parametrize("env", ENVS)
def test_the_last_pass_grades_every_fact_of_the_catalogue_in_order(env):
    graded = LAST["environments"][env]
    assert {sid: [f["fact"] for f in s["facts"]] for sid, s in graded.items()} == _catalogue_facts(
        env
    )
    assert all(f["verdict"] in TABLES.VERDICTS for s in graded.values() for f in s["facts"])


@pytest.mark.parametrize("n,verdicts", PASSES, ids=[f"pass{n}" for n, _ in PASSES])
def test_each_pass_totals_add_up(n, verdicts):
    for env, situations in verdicts["environments"].items():
        facts = [f for s in situations.values() for f in s["facts"]]
        counts = {v: sum(f["verdict"] == v for f in facts) for v in TABLES.VERDICTS}
        assert verdicts["totals"][env] == {**counts, "facts": len(facts)}


@pytest.mark.parametrize("env", ENVS)
def test_the_last_pass_quotes_only_its_descriptions(env):
    described = _descriptions(LAST_N, env)["situations"]
    for sid, graded in LAST["environments"][env].items():
        assert graded["region"] == described[sid]["region"]
        text = described[sid]["description"]
        for fact in graded["facts"]:
            for quoted in re.findall(r"(?:^|(?<=[\s(]))'(.+?)'(?=[\s:;,.)]|$)", fact["words"]):
                if quoted == fact["fact"]:
                    continue
                # "..." marks words left out of a quotation: each part is the describer's.
                for part in (p.strip(" .,;") for p in quoted.split("...")):
                    if part and part not in text:
                        pytest.fail(f"{env}/{sid}: {part!r} is not in its description")


def test_the_simulator_docs_show_the_recorded_tables():
    doc = (ROOT / "docs" / "simulator.md").read_text(encoding="utf-8")
    assert TABLES.tables(PASSES) in doc, (
        "run python benchmarks/blind_tables.py and paste its tables"
    )


@pytest.mark.parametrize("env", ENVS)
def test_the_demand_record_covers_every_scenario_region_with_its_reference(env):
    record = json.loads(
        (ROOT / "docs" / "blind" / "demands" / f"{env}.json").read_text(encoding="utf-8")
    )
    scenarios = yaml.safe_load((DATA / env / "scenarios-v2.yaml").read_text(encoding="utf-8"))[
        "scenarios"
    ]
    expected = {}
    for s in scenarios:
        order = [t.strip() for t in s["reference"].split(">")]
        for rid, region in s["regions"].items():
            demand = "go around" if order.index(rid) < order.index("len") else "go through"
            expected[(f"{env}-v2/s{s['number']}", rid)] = (region["situation"], demand)
    got = {
        (a["scenario"], a["region"]): (a["situation"], a["reference"])
        for a in record["areas"].values()
    }
    assert got == expected
    assert {a["answer"]["demands"] for a in record["areas"].values()} <= {
        "go around",
        "go through",
        "cannot tell",
    }


def test_the_simulator_docs_show_the_recorded_demands():
    doc = (ROOT / "docs" / "simulator.md").read_text(encoding="utf-8")
    assert TABLES.demands_table() in doc, (
        "run python benchmarks/blind_tables.py and paste its tables"
    )
