"""Map files: reading and writing the YAML/JSON map format, validated by a JSON Schema.

The format is documented in ``docs/map-format.md``; the schema ships in the package as
``cors/schemas/map.schema.json`` (:func:`schema`). Every problem in a file is reported in
one :class:`~cors.errors.MapError` that names the offending item.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from functools import cache
from importlib import resources
from pathlib import Path
from typing import Any

import jsonschema
import yaml

from cors import geometry
from cors.errors import MapError
from cors.maps import Region, TopologicalMap, _hashable, _polyline_length


SCHEMAS = ("map", "floorplan", "situations", "scenarios")
"""The JSON Schemas shipped in ``cors/schemas/``: map files, and an environment's files."""


@cache
def schema(name: str = "map") -> dict[str, Any]:
    """A shipped JSON Schema: ``map`` (map files) or ``floorplan``, ``situations``,
    ``scenarios`` (an environment's data files)."""
    if name not in SCHEMAS:
        raise ValueError(f"no schema {name!r}; the schemas are {', '.join(SCHEMAS)}")
    text = resources.files("cors").joinpath(f"schemas/{name}.schema.json").read_text("utf-8")
    return json.loads(text)


class _UniqueKeyLoader(yaml.SafeLoader):
    """A safe YAML loader that rejects duplicate keys instead of keeping the last one."""


def _construct_mapping(loader: yaml.SafeLoader, node: yaml.MappingNode, deep: bool = False):
    seen: dict[Any, int] = {}
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=deep)
        line = key_node.start_mark.line + 1
        if _hashable(key) and key in seen:
            raise MapError(f"line {line}: duplicate key {key!r} (first at line {seen[key]})")
        if _hashable(key):
            seen[key] = line
    return loader.construct_mapping(node, deep=deep)


_UniqueKeyLoader.add_constructor(
    yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping
)


def _json_pairs(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in pairs:
        if key in out:
            raise MapError(f"duplicate key {key!r}")
        out[key] = value
    return out


def read_data(path: str | Path) -> Any:
    """Parse a YAML or JSON file (by its suffix; YAML otherwise), rejecting duplicate keys."""
    path = Path(path)
    source = str(path)
    try:
        text = path.read_text("utf-8")
    except FileNotFoundError:
        raise MapError("no such file", source) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise MapError(f"cannot read the file ({exc})", source) from None
    try:
        if path.suffix.lower() == ".json":
            return json.loads(text, object_pairs_hook=_json_pairs)
        return yaml.load(text, Loader=_UniqueKeyLoader)  # noqa: S506 - a SafeLoader subclass
    except MapError as exc:
        raise MapError(exc.problems, source) from None
    except json.JSONDecodeError as exc:
        raise MapError(f"line {exc.lineno}: invalid JSON ({exc.msg})", source) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}: " if mark else ""
        problem = getattr(exc, "problem", None) or str(exc)
        raise MapError(f"{where}invalid YAML ({problem})", source) from None


def load_map(path: str | Path) -> TopologicalMap:
    """Read and validate a map file; image paths are resolved relative to the file."""
    path = Path(path)
    return map_from_data(read_data(path), source=str(path), base_dir=path.parent)


def schema_problems(data: Any, name: str = "map") -> list[str]:
    """Every way ``data`` breaks the schema ``name``, one line each, named by its path."""
    validator = jsonschema.Draft202012Validator(schema(name))
    problems = []
    for err in sorted(validator.iter_errors(data), key=lambda e: [str(p) for p in e.absolute_path]):
        where = ".".join(str(p) for p in err.absolute_path) or "the file"
        problems.append(f"{where}: {_schema_message(err)}")
    return problems


def _schema_message(err: jsonschema.ValidationError) -> str:
    if err.validator == "oneOf" and err.absolute_path and err.absolute_path[0] == "regions":
        return "a region needs exactly one of 'rect: [x0, y0, x1, y1]' or 'polygon: [[x, y], ...]'"
    if err.validator == "oneOf" and err.absolute_path and err.absolute_path[0] == "places":
        return f"a place is [x, y] or {{xy: [x, y], name: ...}}, got {err.instance!r}"
    if err.validator == "additionalProperties":
        return err.message.replace("Additional properties are not allowed", "unknown key")
    return err.message


def map_from_data(
    data: Any, *, source: str | None = None, base_dir: str | Path | None = None
) -> TopologicalMap:
    """Validate parsed map data against the schema and build the map."""
    if data is None:
        raise MapError("the file is empty; a map needs 'places' and 'edges' (see docs/map-format.md)", source)
    problems = schema_problems(data)
    if problems:
        raise MapError(problems, source)
    assert isinstance(data, Mapping)  # guaranteed by the schema check above

    places: dict[str, tuple[float, float]] = {}
    names: dict[str, str] = {}
    for raw_id, spec in data["places"].items():
        pid = str(raw_id)
        if pid in places:
            problems.append(f"places.{pid}: duplicate place id (written both as text and a number)")
            continue
        if isinstance(spec, Mapping):
            places[pid] = tuple(spec["xy"])  # type: ignore[assignment]
            if "name" in spec:
                names[pid] = spec["name"]
        else:
            places[pid] = tuple(spec)  # type: ignore[assignment]

    edges = [[str(e[0]), str(e[1]), *e[2:]] for e in data["edges"]]
    directed = bool(data.get("directed", False))

    regions = []
    for rid, spec in (data.get("regions") or {}).items():
        rid = str(rid)
        shape = geometry.rect(*spec["rect"]) if "rect" in spec else geometry.polygon(spec["polygon"])
        images = []
        for image in spec.get("images", []):
            image_path = Path(image)
            if base_dir is not None and not image_path.is_absolute():
                image_path = Path(base_dir) / image_path
            if not image_path.is_file():
                problems.append(f"regions.{rid}.images: no image file {image!r} (looked for {image_path})")
            images.append(str(image_path))
        regions.append(Region(rid, shape, spec.get("text"), tuple(images)))
    if problems:
        raise MapError(problems, source)
    return TopologicalMap(places, edges, regions, names=names, source=source, directed=directed)


def map_to_data(tmap: TopologicalMap) -> dict[str, Any]:
    """The map as data in the file format (rectangles are written as ``rect``)."""
    places: dict[str, Any] = {}
    for p in tmap.places:
        xy = [_num(c) for c in tmap.position(p)]
        name = tmap.name(p)
        places[str(p)] = {"xy": xy, "name": name} if name else xy
    edges = []
    for e, (u, v, length) in enumerate(tmap.edges()):
        given = dict(tmap._given_attrs(e))
        if "path" in given:
            given["path"] = [[_num(x), _num(y)] for x, y in given["path"]]
            natural = _polyline_length(given["path"])
        else:
            natural = math.dist(tmap.position(u), tmap.position(v))
        if tmap._oneway[e] and not tmap.all_oneway:
            given["oneway"] = True
        edge: list[Any] = [str(u), str(v)]
        if abs(length - natural) > 1e-9:
            edge.append(_num(length))
        if given:
            edge.append({k: given[k] for k in ("oneway", "path", "id", "meta") if k in given})
        edges.append(edge)
    regions: dict[str, Any] = {}
    for rid, region in tmap.regions.items():
        spec: dict[str, Any] = {}
        x0, y0, x1, y1 = region.shape.bounds
        if region.shape.equals(geometry.rect(x0, y0, x1, y1)):
            spec["rect"] = [_num(x0), _num(y0), _num(x1), _num(y1)]
        else:
            spec["polygon"] = [[_num(x), _num(y)] for x, y in list(region.shape.exterior.coords)[:-1]]
        if region.text is not None:
            spec["text"] = region.text
        if region.images:
            spec["images"] = list(region.images)
        regions[rid] = spec
    out: dict[str, Any] = {"places": places, "edges": edges}
    if tmap.all_oneway:
        out["directed"] = True
    if regions:
        out["regions"] = regions
    return out


def _num(x: float) -> float | int:
    return int(x) if float(x).is_integer() else round(float(x), 6)

