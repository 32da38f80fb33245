"""``from cors import ...`` as the documentation writes it: every name it imports is public."""

from __future__ import annotations

import re

import cors
from tests.conftest import EXAMPLES, ROOT

IMPORT = re.compile(r"^from cors import \(?([\w, \n]+?)\)?$", re.M)


def documented_imports() -> dict[str, set[str]]:
    found = {}
    for path in [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]:
        for m in IMPORT.finditer(path.read_text("utf-8")):
            found.setdefault(path.name, set()).update(
                n.strip() for n in m.group(1).split(",") if n.strip()
            )
    return found


def test_every_name_the_docs_import_from_cors_is_exported():
    found = documented_imports()
    assert "README.md" in found  # the pattern finds the README's own example
    missing = {
        doc: sorted(names - set(cors.__all__))
        for doc, names in found.items()
        if names - set(cors.__all__)
    }
    assert missing == {}
    assert all(hasattr(cors, name) for name in cors.__all__)


def test_load_regions_is_public_and_reads_a_maps_regions():
    from cors import load_regions

    regions = load_regions(EXAMPLES / "corridor.yaml")
    assert {r.id for r in regions} == set(cors.load_map(EXAMPLES / "corridor.yaml").regions)
