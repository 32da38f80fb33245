"""The airport example's recorded blind passes (docs/blind/airport/passN.json) each cover every
situation and every fact of its catalogue, quotes only the describer's words, names each
situation, and its totals add up."""

from __future__ import annotations

import json
import re
from collections import Counter

import pytest
import yaml

from tests.conftest import ROOT

PASSES = sorted((ROOT / "docs" / "blind" / "airport").glob("pass*.json"))
CATALOGUE = ROOT / "examples" / "airport-env" / "airport" / "situations.yaml"


@pytest.mark.parametrize("record_file", PASSES, ids=lambda p: p.stem)
def test_the_blind_pass_names_every_situation_of_the_airport_in_the_describers_words(record_file):
    record = json.loads(record_file.read_text(encoding="utf-8"))
    catalogue = yaml.safe_load(CATALOGUE.read_text(encoding="utf-8"))["situations"]
    assert set(record["situations"]) == set(catalogue)
    regions = [s["region"] for s in record["situations"].values()]
    assert len(set(regions)) == len(regions)  # one neutral name per situation
    totals = Counter()
    for sid, entry in record["situations"].items():
        description = entry["description"]
        assert sid not in description  # the describer never saw a situation's name
        named = entry["named"]
        assert named["verdict"] == "named", sid
        assert named["words"] and all(w in description for w in named["words"]), sid
        assert len(entry["sha256"]) == len(entry["images"]) == len(entry["rendered"])
        assert all(name.startswith(entry["region"] + "_view") for name in entry["images"])
        # every fact of the catalogue graded, in order, each verdict on the describer's words
        facts = [f["fact"] for f in catalogue[sid].get("facts", [])]
        assert [g["fact"] for g in entry["facts"]] == facts, sid
        for g in entry["facts"]:
            assert g["verdict"] in ("recovered", "partly", "missed"), (sid, g)
            totals[g["verdict"]] += 1
            if g["verdict"] != "missed":
                quoted = re.match(r"'(.*?)':", g["words"], re.S)
                assert (quoted.group(1) if quoted else g["words"]) in description, (sid, g)
    kinds = ("recovered", "partly", "missed")
    assert record["totals"] == {**{k: totals[k] for k in kinds}, "facts": sum(totals.values())}


def test_the_latest_pass_is_of_the_current_layout():
    latest = json.loads(PASSES[-1].read_text(encoding="utf-8"))
    assert len(PASSES) >= 2 and "own layout" in latest["about"]
