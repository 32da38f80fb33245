"""The JSON Schemas of an environment's data files and the checks against them: the floor
plan (``floorplan``), the situation catalogue (``situations``) and the scenarios
(``scenarios``), shipped in ``cors/schemas/`` (docs/floorplan-format.md). The map file's
schema is the map package's (:func:`cors.maps.files.schema`)."""

from __future__ import annotations

from typing import Any

from cors.maps.files import schema_problems, shipped_schema

SCHEMAS = ("floorplan", "situations", "scenarios")
"""The schemas of an environment's data files."""


def schema(name: str) -> dict[str, Any]:
    """The JSON Schema of one kind of data file (one of :data:`SCHEMAS`)."""
    if name not in SCHEMAS:
        raise ValueError(f"no schema {name!r}; the schemas are {', '.join(SCHEMAS)}")
    return shipped_schema(name)


def data_problems(data: Any, name: str) -> list[str]:
    """Every way ``data`` breaks the schema ``name``, one line each, named by its path."""
    return schema_problems(data, schema(name))


__all__ = ["SCHEMAS", "data_problems", "schema"]
