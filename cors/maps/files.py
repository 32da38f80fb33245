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

from cors.errors import MapError, clip, clip_text
from cors.maps import geometry, nav2
from cors.maps.datafile import read_data
from cors.maps.images import resolve_image
from cors.maps.topological import (
    MAX_COORD,
    Place,
    Region,
    TopologicalMap,
    out_of_range,
    polyline_length,
)

__all__ = [
    "load_map",
    "map_from_data",
    "map_to_data",
    "read_data",
    "resolve_images",
    "schema",
    "schema_problems",
    "shipped_schema",
]


@cache
def shipped_schema(name: str) -> dict[str, Any]:
    """The JSON Schema ``cors/schemas/NAME.schema.json`` shipped in the package."""
    text = resources.files("cors").joinpath(f"schemas/{name}.schema.json").read_text("utf-8")
    return json.loads(text)


def schema(name: str = "map") -> dict[str, Any]:
    """The map file's JSON Schema (``cors/schemas/map.schema.json``). The schemas of an
    environment's data files are the benchmark's (:mod:`cors.benchmark.schemas`)."""
    if name != "map":
        raise ValueError(
            f"no map schema {name!r}: an environment's schemas are cors.benchmark.schemas'"
        )
    return shipped_schema("map")


def load_map(
    path: str | Path, *, regions: str | Path | None = None, images_root: str | Path | None = None
) -> TopologicalMap:
    """Read and validate a map file; image paths are resolved relative to the file and must
    stay inside its folder, or inside ``images_root`` when one is given.

    A GeoJSON FeatureCollection (a Nav2 route graph, :mod:`cors.maps.nav2`) is read as one;
    anything else is a CoRS map file. ``regions`` names a separate regions file
    (:func:`load_regions`) whose regions are added to the map's own.
    """
    path = Path(path)
    data = read_data(path)
    extra = load_regions(regions, images_root=images_root) if regions is not None else []
    if nav2.is_geojson(data):
        return nav2.map_from_geojson(
            data, source=str(path), base_dir=path.parent, regions=extra, images_root=images_root
        )
    tmap = map_from_data(data, source=str(path), base_dir=path.parent, images_root=images_root)
    if not extra:
        return tmap
    twice = [r.id for r in extra if r.id in tmap.regions]
    if twice:
        raise MapError(
            [f"region {clip(rid, 80)} is both in the map and in {regions}" for rid in twice],
            str(path),
        )
    return tmap.with_regions([*tmap.regions.values(), *extra])


def load_regions(path: str | Path, *, images_root: str | Path | None = None) -> list[Region]:
    """The regions of a regions file: a GeoJSON FeatureCollection of ``Polygon`` features
    with a ``region`` id, or a CoRS map file's ``regions:`` part (alone or in a whole map)."""
    path = Path(path)
    source = str(path)
    data = read_data(path)
    if nav2.is_geojson(data):
        return nav2.regions_from_geojson(
            data, source=source, base_dir=path.parent, images_root=images_root
        )
    if not isinstance(data, Mapping) or "regions" not in data:
        raise MapError(
            "a regions file is a GeoJSON FeatureCollection or has a 'regions:' part", source
        )
    # the regions part is validated and built as the regions of a map with one place
    probe = {"places": {"_": [0, 0]}, "edges": [], "regions": data["regions"]}
    return list(
        map_from_data(
            probe, source=source, base_dir=path.parent, images_root=images_root
        ).regions.values()
    )


def schema_problems(data: Any, against: Mapping[str, Any] | None = None) -> list[str]:
    """Every way ``data`` breaks the JSON Schema ``against`` (the map file's by default), one
    line each, named by its path."""
    validator = jsonschema.Draft202012Validator(schema() if against is None else against)
    problems = []
    for err in sorted(validator.iter_errors(data), key=lambda e: [str(p) for p in e.absolute_path]):
        where = ".".join(str(p) for p in err.absolute_path) or "the file"
        problems.append(f"{where}: {_schema_message(err)}")
    return problems


def _schema_message(err: jsonschema.ValidationError) -> str:
    if err.validator == "oneOf" and err.absolute_path and err.absolute_path[0] == "regions":
        return "a region needs exactly one of 'rect: [x0, y0, x1, y1]' or 'polygon: [[x, y], ...]'"
    if err.validator == "oneOf" and err.absolute_path and err.absolute_path[0] == "places":
        return f"a place is [x, y] or {{xy: [x, y], name: ...}}, got {clip(err.instance, 80)}"
    if err.validator == "additionalProperties":
        return err.message.replace("Additional properties are not allowed", "unknown key")
    return err.message


def map_from_data(
    data: Any,
    *,
    source: str | None = None,
    base_dir: str | Path | None = None,
    images_root: str | Path | None = None,
) -> TopologicalMap:
    """Validate parsed map data against the schema and build the map.

    Image paths are relative to ``base_dir`` (the current directory if None) and must stay
    inside ``images_root``, which defaults to ``base_dir`` (:func:`resolve_images`)."""
    if data is None:
        raise MapError(
            "the file is empty; a map needs 'places' and 'edges' (see docs/map-format.md)", source
        )
    problems = schema_problems(data)
    if problems:
        raise MapError(problems, source)
    assert isinstance(data, Mapping)  # guaranteed by the schema check above

    places: dict[Place, tuple[float, float]] = {}
    names: dict[Place, str] = {}
    for raw_id, spec in data["places"].items():
        pid = str(raw_id)
        if pid in places:
            problems.append(f"places.{pid}: duplicate place id (written both as text and a number)")
            continue
        if isinstance(spec, Mapping):
            places[pid] = tuple(spec["xy"])
            if "name" in spec:
                names[pid] = spec["name"]
        else:
            places[pid] = tuple(spec)

    edges = [[str(e[0]), str(e[1]), *e[2:]] for e in data["edges"]]
    directed = bool(data.get("directed", False))

    regions = []
    for rid, spec in (data.get("regions") or {}).items():
        rid = str(rid)
        shape = _region_shape(rid, spec, problems)
        images = resolve_images(rid, spec.get("images", []), base_dir, images_root, problems)
        if shape is not None:
            regions.append(Region(rid, shape, spec.get("text"), tuple(images)))
    if problems:
        raise MapError(problems, source)
    return TopologicalMap(places, edges, regions, names=names, source=source, directed=directed)


def resolve_images(
    rid: str,
    images: list[Any],
    base_dir: str | Path | None,
    images_root: str | Path | None,
    problems: list[str],
) -> list[str]:
    """The region's image paths, relative ones joined to ``base_dir``; each must resolve to a
    PNG or JPEG file inside ``images_root`` (default ``base_dir``), else a problem is added."""
    base = Path(base_dir) if base_dir is not None else Path.cwd()
    root = Path(images_root) if images_root is not None else base
    out = []
    for image in images:
        path, problem = resolve_image(image, root, base)
        if path is None:
            problems.append(f"regions.{clip_text(rid, 40)}.images: {problem}")
        else:
            out.append(str(path))
    return out


def _region_shape(rid: str, spec: Mapping[str, Any], problems: list[str]) -> Any:
    """The region's polygon, or None with a problem when a corner is out of range."""
    corners = [spec["rect"][0:2], spec["rect"][2:4]] if "rect" in spec else spec["polygon"]
    if any(out_of_range(c, MAX_COORD) for xy in corners for c in xy):
        problems.append(f"regions.{clip_text(rid, 40)}: corners must be within ±{MAX_COORD:g} m")
        return None
    return geometry.rect(*spec["rect"]) if "rect" in spec else geometry.polygon(spec["polygon"])


def map_to_data(tmap: TopologicalMap) -> dict[str, Any]:
    """The map as data in the file format (rectangles are written as ``rect``)."""
    places: dict[str, Any] = {}
    for p in tmap.places:
        xy = [_num(c) for c in tmap.position(p)]
        name = tmap.name(p)
        places[str(p)] = {"xy": xy, "name": name} if name else xy
    edges = []
    oneway = tmap.arrays.oneway
    for e, (u, v, length) in enumerate(tmap.edges()):
        given = dict(tmap.edge_given(e))
        if "path" in given:
            given["path"] = [[_num(x), _num(y)] for x, y in given["path"]]
            natural = polyline_length(given["path"])
        else:
            natural = math.dist(tmap.position(u), tmap.position(v))
        if oneway[e] and not tmap.all_oneway:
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
            spec["polygon"] = [
                [_num(x), _num(y)] for x, y in list(region.shape.exterior.coords)[:-1]
            ]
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
