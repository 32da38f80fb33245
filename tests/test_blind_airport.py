"""The airport example's recorded blind pass (docs/blind/airport/pass1.json) covers every
situation of its catalogue, quotes only the describer's words, and names each situation."""

from __future__ import annotations

import json

import yaml

from tests.conftest import ROOT

RECORD = ROOT / "docs" / "blind" / "airport" / "pass1.json"
CATALOGUE = ROOT / "examples" / "airport-env" / "airport" / "situations.yaml"


def test_the_blind_pass_names_every_situation_of_the_airport_in_the_describers_words():
    record = json.loads(RECORD.read_text(encoding="utf-8"))
    catalogue = yaml.safe_load(CATALOGUE.read_text(encoding="utf-8"))["situations"]
    assert set(record["situations"]) == set(catalogue)
    regions = [s["region"] for s in record["situations"].values()]
    assert len(set(regions)) == len(regions)  # one neutral name per situation
    for sid, entry in record["situations"].items():
        assert sid not in entry["description"]  # the describer never saw a situation's name
        assert entry["verdict"] == "named", sid
        assert entry["words"] and all(w in entry["description"] for w in entry["words"]), sid
        assert len(entry["sha256"]) == len(entry["images"]) == len(entry["rendered"])
        assert all(name.startswith(entry["region"] + "_view") for name in entry["images"])
