"""Map files: reading and writing the YAML/JSON map format, validated by a JSON Schema.

The format is documented in ``docs/map-format.md``; the schema ships in the package as
``cors/schemas/map.schema.json`` (:func:`schema`). Every problem in a file is reported in
one :class:`~cors.errors.MapError` that names the offending item.
"""

from __future__ import annotations

import json
import math
import sys
from collections.abc import Mapping
from functools import cache
from importlib import resources
from pathlib import Path
from typing import Any

import jsonschema
import yaml

from cors import geometry
from cors.errors import MapError, clip, clip_text
from cors.images import resolve_image
from cors.maps import MAX_COORD, Region, TopologicalMap, _hashable, _out_of_range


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


MAX_FILE_BYTES = 32 * 1024 * 1024
"""A map or data file is at most this large (32 MiB); a larger one is refused unread."""

MAX_DEPTH = 64
"""Lists and mappings nest at most this deep in a file (a map needs 4 levels)."""

MAX_ALIAS_VALUES = 100_000
"""YAML aliases (``*name``) may repeat at most this many values in all, so that a few
lines cannot expand into gigabytes (a "billion laughs" file is refused)."""

MAX_INT = 2**63
"""Integers in a file are smaller than this in magnitude (they fit in 64 bits)."""


class _UniqueKeyLoader(yaml.SafeLoader):
    """A safe YAML loader that rejects duplicate keys instead of keeping the last one, and
    bounds how deep values nest and how much aliases expand."""

    def __init__(self, stream: str):
        super().__init__(stream)
        self._depth = 0

    def compose_node(self, parent, index):  # noqa: ANN001 - PyYAML's signature
        if self.check_event(yaml.AliasEvent):
            return super().compose_node(parent, index)
        self._depth += 1
        try:
            if self._depth > MAX_DEPTH:
                line = self.peek_event().start_mark.line + 1
                raise MapError(f"line {line}: values nest deeper than {MAX_DEPTH} levels")
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1

    def get_single_node(self):  # noqa: ANN201 - PyYAML's signature
        node = super().get_single_node()
        if node is not None:
            _check_expansion(node)
        return node


def _check_expansion(root: yaml.Node) -> None:
    """Refuse a document whose aliases repeat more than :data:`MAX_ALIAS_VALUES` values, nest
    it deeper than :data:`MAX_DEPTH`, or make a value contain itself."""
    size: dict[int, int] = {}
    depth: dict[int, int] = {}
    active: set[int] = set()
    stack: list[tuple[yaml.Node, bool]] = [(root, False)]
    while stack:  # iterative post-order walk over the node graph, each node once
        node, done = stack.pop()
        key = id(node)
        children = _children(node)
        if done:
            active.discard(key)
            size[key] = 1 + sum(size[id(c)] for c in children)
            depth[key] = 1 + max((depth[id(c)] for c in children), default=0)
            continue
        if key in size:
            continue
        if key in active:
            raise MapError(f"line {node.start_mark.line + 1}: a YAML alias makes a value contain itself")
        active.add(key)
        stack.append((node, True))
        for child in children:
            if id(child) in active:
                raise MapError(f"line {child.start_mark.line + 1}: a YAML alias makes a value contain itself")
            if id(child) not in size:
                stack.append((child, False))
    repeated = size[id(root)] - len(size)
    if repeated > MAX_ALIAS_VALUES:
        raise MapError(
            f"YAML aliases repeat {repeated} values (at most {MAX_ALIAS_VALUES}); write the values out"
        )
    if depth[id(root)] > MAX_DEPTH:
        raise MapError(f"values nest deeper than {MAX_DEPTH} levels (through YAML aliases)")


def _children(node: yaml.Node) -> list[yaml.Node]:
    if isinstance(node, yaml.SequenceNode):
        return list(node.value)
    if isinstance(node, yaml.MappingNode):
        return [n for pair in node.value for n in pair]
    return []


def _construct_mapping(loader: yaml.SafeLoader, node: yaml.MappingNode, deep: bool = False):
    seen: dict[Any, int] = {}
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=deep)
        line = key_node.start_mark.line + 1
        if _hashable(key) and key in seen:
            raise MapError(f"line {line}: duplicate key {clip(key)} (first at line {seen[key]})")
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
            raise MapError(f"duplicate key {clip(key)}")
        out[key] = value
    return out


def read_data(path: str | Path) -> Any:
    """Parse a YAML or JSON file (by its suffix; YAML otherwise), rejecting duplicate keys.

    Every way a file can be bad is a :class:`MapError`: larger than :data:`MAX_FILE_BYTES`,
    nested deeper than :data:`MAX_DEPTH`, YAML aliases repeating more than
    :data:`MAX_ALIAS_VALUES` values, an integer of :data:`MAX_INT` or more.
    """
    path = Path(path)
    source = str(path)
    try:
        with path.open("rb") as f:
            raw = f.read(MAX_FILE_BYTES + 1)
        if len(raw) > MAX_FILE_BYTES:
            raise MapError(f"the file is larger than {MAX_FILE_BYTES // 2**20} MiB", source)
        text = raw.decode("utf-8")
    except FileNotFoundError:
        raise MapError("no such file", source) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise MapError(f"cannot read the file ({clip_text(str(exc))})", source) from None
    try:
        if path.suffix.lower() == ".json":
            data = json.loads(text, object_pairs_hook=_json_pairs)
        else:
            data = yaml.load(text, Loader=_UniqueKeyLoader)  # noqa: S506 - a SafeLoader subclass
        problem = _value_problem(data)
    except MapError as exc:
        raise MapError(exc.problems, source) from None
    except json.JSONDecodeError as exc:
        raise MapError(f"line {exc.lineno}: invalid JSON ({exc.msg})", source) from None
    except yaml.YAMLError as exc:
        raise MapError(_yaml_problem(exc, text), source) from None
    except RecursionError:
        raise MapError(f"values nest deeper than {MAX_DEPTH} levels", source) from None
    except ValueError:  # an integer longer than Python reads (sys.int_max_str_digits)
        raise MapError(
            f"a number has more than {sys.get_int_max_str_digits()} digits", source
        ) from None
    if problem:
        raise MapError(problem, source)
    return data


def _yaml_problem(exc: yaml.YAMLError, text: str) -> str:
    """The message for a YAML syntax error, at the line where the broken construct starts.

    PyYAML notices many mistakes (an unclosed bracket or quote) only on a later line, or at
    the end of the file; its ``context_mark`` is where the construct it was reading began.
    """
    problem = getattr(exc, "problem", None) or str(exc)
    mark = getattr(exc, "problem_mark", None)
    context = getattr(exc, "context", None)
    context_mark = getattr(exc, "context_mark", None)
    last_line = max(1, text.count("\n") + (0 if text.endswith("\n") else 1))
    if mark is None:
        return f"invalid YAML ({clip_text(problem)})"
    line = min(mark.line + 1, last_line)
    if context and context_mark is not None:
        start = min(context_mark.line + 1, last_line)
        at = "" if start == line else f" at line {line}"
        return f"line {start}: invalid YAML ({context}: {clip_text(problem)}{at})"
    return f"line {line}: invalid YAML ({clip_text(problem)})"


def _value_problem(data: Any) -> str | None:
    """Why parsed ``data`` is out of bounds (too deep, an integer too large), or None."""
    stack: list[tuple[Any, int]] = [(data, 1)]
    seen: set[int] = set()
    while stack:
        value, level = stack.pop()
        if isinstance(value, bool):
            continue
        if isinstance(value, int) and abs(value) >= MAX_INT:
            return f"the integer {clip(value, 40)} is too large (at most 2**63 - 1 in magnitude)"
        if isinstance(value, (list, dict)):
            if level > MAX_DEPTH:
                return f"values nest deeper than {MAX_DEPTH} levels"
            if id(value) in seen:  # shared by YAML aliases: already checked
                continue
            seen.add(id(value))
            items = value.items() if isinstance(value, dict) else enumerate(value)
            for k, v in items:
                stack.append((v, level + 1))
                if isinstance(value, dict):
                    stack.append((k, level + 1))
    return None


def load_map(path: str | Path, *, images_root: str | Path | None = None) -> TopologicalMap:
    """Read and validate a map file; image paths are resolved relative to the file and must
    stay inside its folder, or inside ``images_root`` when one is given."""
    path = Path(path)
    return map_from_data(
        read_data(path), source=str(path), base_dir=path.parent, images_root=images_root
    )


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

    regions = []
    for rid, spec in (data.get("regions") or {}).items():
        rid = str(rid)
        shape = _region_shape(rid, spec, problems)
        images = resolve_images(rid, spec.get("images", []), base_dir, images_root, problems)
        if shape is not None:
            regions.append(Region(rid, shape, spec.get("text"), tuple(images)))
    if problems:
        raise MapError(problems, source)
    return TopologicalMap(places, edges, regions, names=names, source=source)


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
    if any(_out_of_range(c, MAX_COORD) for xy in corners for c in xy):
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
    for u, v, length in tmap.edges():
        if abs(length - math.dist(tmap.position(u), tmap.position(v))) <= 1e-9:
            edges.append([str(u), str(v)])
        else:
            edges.append([str(u), str(v), _num(length)])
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
    if regions:
        out["regions"] = regions
    return out


def _num(x: float) -> float | int:
    return int(x) if float(x).is_integer() else round(float(x), 6)

