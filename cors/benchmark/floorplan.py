"""Floor plans: loading and checking ``floorplan.yaml``, and generating its topological map.

The map of an environment is generated from the floor plan's ``aisles`` (centre lines of
the walkable aisles and corridors): a place at every junction of two aisles, at every
aisle end and at every listed stop ("in front of a landmark"), and an edge between
consecutive places along each aisle, its length the Euclidean distance. The generated map
is stored in the same file (``map``) so readers see it; :func:`check_floorplan` regenerates
it and fails if the stored one differs, and checks that every place and edge lies on free
floor (away from furniture and walls by :data:`CLEARANCE`). Run ``cors bench regen [ENV]
--data DIR`` (:mod:`cors.benchmark.regen`) to rewrite the ``map`` of edited files.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from itertools import pairwise
from pathlib import Path
from typing import Any

import yaml
from shapely import prepare
from shapely.geometry import LineString, Point, box
from shapely.ops import nearest_points, unary_union

from cors.benchmark.errors import BenchmarkError, join_problems
from cors.benchmark.schemas import data_problems
from cors.errors import clip
from cors.kinds import FURNITURE, furniture_problems
from cors.maps.files import read_data
from cors.maps.topological import MAX_COORD

FURNITURE_KINDS = frozenset(FURNITURE)
"""Furniture kinds a floor plan may use (the format's table, :mod:`cors.kinds`)."""

NON_BLOCKING = frozenset(k for k, kind in FURNITURE.items() if not kind.blocks)
"""Kinds drawn flat on the floor; they do not block movement."""

CLEARANCE = 0.3
"""Metres. Every place and edge keeps at least this distance from furniture and walls
(about the radius of a service robot), so no edge runs through or scrapes furniture."""


NAME_RADIUS = 3.5
"""Metres. A place on one aisle is named after the nearest labelled furniture it can see
(:func:`seen_distance`) or room within this distance ("aisle 3 by the pasta shelves")."""


def load_floorplan(path: str | Path) -> dict[str, Any]:
    """Read and check a floor-plan file; :class:`BenchmarkError` lists every problem."""
    path = Path(path)
    data = read_data(path)
    problems = floorplan_problems(data)
    if problems:
        raise BenchmarkError(join_problems(str(path), problems))
    return data


def _is_rect(x: object) -> bool:
    return (
        isinstance(x, list)
        and len(x) == 4
        and all(isinstance(c, (int, float)) and not isinstance(c, bool) for c in x)
        and x[0] < x[2]
        and x[1] < x[3]
    )


def floorplan_problems(data: Any) -> list[str]:
    """Every way ``data`` breaks the floor-plan format, one line each (empty when it is fine)."""
    problems = data_problems(data, "floorplan")  # the shape (cors/schemas/floorplan.schema.json)
    if problems:
        return problems
    # What the schema cannot say: positive sizes, ordered rectangles, known kinds, unique ids.
    if min(data["size"]) <= 0 or max(data["size"]) > MAX_COORD:
        problems.append(
            f"size must be [width, depth] in metres, each at most {MAX_COORD:g}, got {clip(data['size'])}"
        )
    ids: set[str] = set()
    for i, item in enumerate(data["furniture"]):
        where = f"furniture[{i}] ({item['id']})"
        if item["kind"] not in FURNITURE_KINDS:
            problems.append(
                f"{where}: unknown kind {item['kind']!r}; known kinds: {', '.join(sorted(FURNITURE_KINDS))}"
            )
        else:
            problems.extend(f"{where}: {p}" for p in furniture_problems(item))
        if not _is_rect(item["rect"]):
            problems.append(f"{where}: rect must be [x0, y0, x1, y1] with x0 < x1 and y0 < y1")
        if item["kind"] not in NON_BLOCKING and not item.get("height", 0) > 0:
            problems.append(f"{where}: needs a positive height in metres")
        if item["id"] in ids:
            problems.append(f"{where}: needs a unique id")
        ids.add(item["id"])
    for i, zone in enumerate(data["zones"]):
        if not _is_rect(zone["rect"]):
            problems.append(
                f"zones[{i}] ({zone['id']}): rect must be [x0, y0, x1, y1] with x0 < x1 and y0 < y1"
            )
    for i, aisle in enumerate(data["aisles"]):
        (x0, y0), (x1, y1) = aisle["from"], aisle["to"]
        if (x0 != x1) == (y0 != y1):
            problems.append(
                f"aisles[{i}] ({aisle['name']}): must be a horizontal or vertical segment"
            )
    if problems:
        return problems
    try:
        generated = generate_map(data)
    except BenchmarkError as exc:
        return [str(exc)]
    if _canonical(generated) != _canonical(data["map"]):
        problems.append(
            "map differs from the map generated from the aisles; run 'cors bench regen' "
            "(with --data DIR for your own data folder) to regenerate it"
        )
    # on the generated map: the stored one may be malformed (it is reported above if it differs)
    problems += free_floor_problems({**data, "map": generated})
    return problems


# libyaml's emitter where PyYAML has it: the text is only compared with another made the same way
_DUMPER = getattr(yaml, "CSafeDumper", yaml.SafeDumper)


def _canonical(map_data: Any) -> Any:
    return yaml.dump(map_data, Dumper=_DUMPER, sort_keys=True)


def obstacles(data: Mapping[str, Any]):
    """The union of everything that blocks movement: blocking furniture and walls."""
    shapes = []
    for item in data["furniture"]:
        if item["kind"] not in NON_BLOCKING:
            shapes.append(box(*item["rect"]))
    for wall in data["walls"]:
        shapes.append(
            LineString([wall["from"], wall["to"]]).buffer(
                wall.get("thickness", 0.2) / 2, cap_style="flat"
            )
        )
    return unary_union(shapes)


def free_floor_problems(data: Mapping[str, Any]) -> list[str]:
    """Places and edges of the stored map closer than :data:`CLEARANCE` to an obstacle."""
    blocked = obstacles(data)
    width, depth = data["size"]
    floor = box(0, 0, width, depth)
    places = {pid: tuple(spec["xy"]) for pid, spec in data["map"]["places"].items()}
    problems = []
    for pid, xy in places.items():
        if not floor.contains(Point(xy)):
            problems.append(f"place {pid!r} at {list(xy)} lies outside the floor")
        elif blocked.distance(Point(xy)) < CLEARANCE:
            problems.append(
                f"place {pid!r} at {list(xy)} is within {CLEARANCE} m of furniture or a wall"
            )
    for u, v in data["map"]["edges"]:
        seg = LineString([places[u], places[v]])
        if blocked.distance(seg) < CLEARANCE:
            problems.append(
                f"edge [{u}, {v}] runs through or within {CLEARANCE} m of furniture or a wall"
            )
    return problems


def _key(x: float, y: float) -> tuple[int, int]:
    return round(x * 1000), round(y * 1000)


def generate_map(data: Mapping[str, Any]) -> dict[str, Any]:
    """The topological map (map-file data) generated from the floor plan's ``aisles``."""
    aisles = []
    for aisle in data["aisles"]:
        (x0, y0), (x1, y1) = aisle["from"], aisle["to"]
        vertical = x0 == x1
        lo, hi = (min(y0, y1), max(y0, y1)) if vertical else (min(x0, x1), max(x0, x1))
        fixed = x0 if vertical else y0
        aisles.append((aisle["name"], vertical, fixed, lo, hi, list(aisle.get("stops", []))))

    points: dict[tuple[int, int], tuple[float, float]] = {}
    on_aisle: list[list[tuple[float, tuple[int, int]]]] = []
    names_at: dict[tuple[int, int], list[str]] = {}
    for i, (name, vertical, fixed, lo, hi, stops) in enumerate(aisles):
        ts = {lo, hi}
        for t in stops:
            if not lo < t < hi:
                raise BenchmarkError(
                    f"aisle {name!r}: stop {t} is not inside the aisle ({lo}..{hi})"
                )
            ts.add(float(t))
        for j, (oname, overt, ofixed, olo, ohi, _) in enumerate(aisles):
            if j == i:
                continue
            if overt == vertical:
                if ofixed == fixed and min(hi, ohi) > max(lo, olo):
                    raise BenchmarkError(
                        f"aisles {name!r} and {oname!r} overlap along their length"
                    )
                continue
            if olo <= fixed <= ohi and lo <= ofixed <= hi:
                ts.add(float(ofixed))
        row = []
        for t in sorted(ts):
            xy = (fixed, t) if vertical else (t, fixed)
            k = _key(*xy)
            points[k] = (float(xy[0]), float(xy[1]))
            names_at.setdefault(k, [])
            if name not in names_at[k]:
                names_at[k].append(name)
            row.append((t, k))
        on_aisle.append(row)

    landmarks = {}
    for lm in data["landmarks"]:
        k = _key(*lm["at"])
        if k not in points:
            raise BenchmarkError(f"landmark {lm['id']!r} at {lm['at']} is not a place on an aisle")
        if k in landmarks:
            raise BenchmarkError(
                f"landmarks {landmarks[k]['id']!r} and {lm['id']!r} stand at the same place"
            )
        landmarks[k] = lm

    # What a stop on one aisle is named after: the nearest labelled furniture it can see
    # (no wall between), else the nearest room (zone), within NAME_RADIUS; never a zone the
    # stop lies in ("the sales floor" says nothing).
    furniture = [
        (item["label"], box(*item["rect"])) for item in data["furniture"] if item.get("label")
    ]
    walls = sight_walls(data)
    rooms = [(zone["name"], box(*zone["rect"])) for zone in data["zones"] if zone.get("name")]
    ids: dict[tuple[int, int], str] = {}
    places: dict[str, Any] = {}
    for k in sorted(points, key=lambda k: (k[1], k[0])):
        x, y = points[k]
        if k in landmarks:
            pid, name = landmarks[k]["id"], landmarks[k]["name"]
        else:
            pid = f"p{round(x * 10):03d}_{round(y * 10):03d}"
            on = names_at[k]
            here = Point(x, y)
            near = _seen(furniture, here, walls) or _near(rooms, here, inside_ok=False)
            if len(on) >= 2:
                name = f"where {on[0]} meets {on[1]}"
            elif near:
                name = f"{on[0]} by {near[0][1]}"
            else:
                name = f"{on[0]} at ({_num(x)}, {_num(y)})"
        if pid in places:
            raise BenchmarkError(f"two places would have the id {pid!r}")
        ids[k] = pid
        places[pid] = {"xy": [_num(x), _num(y)], "name": name}

    named: dict[str, str] = {}
    for pid, spec in places.items():
        if spec["name"] in named:
            raise BenchmarkError(
                f"places {named[spec['name']]!r} and {pid!r} would both be named {spec['name']!r}; "
                "label the furniture near one of them or make it a landmark"
            )
        named[spec["name"]] = pid

    edges = []
    seen = set()
    for row in on_aisle:
        for (_, a), (_, b) in pairwise(row):
            e = tuple(sorted((ids[a], ids[b])))
            if e not in seen:
                seen.add(e)
                edges.append([e[0], e[1]])
    edges.sort()
    return {"places": places, "edges": edges}


def _near(labelled, here: Point, *, inside_ok: bool) -> list[tuple[float, str]]:
    return sorted(
        (shape.distance(here), label)
        for label, shape in labelled
        if (inside_ok or not shape.contains(here)) and shape.distance(here) <= NAME_RADIUS
    )


SIGHT_STEP = 0.1
"""Metres: when a wall hides the nearest point of a piece of furniture, its outline is
looked at in steps of this length for a point the place can see."""


def sight_walls(data: Mapping[str, Any]) -> Any:
    """The walls' centre lines, prepared for the sight test of :func:`sees` (doorways, the
    gaps between wall segments, let the eye through)."""
    lines = [LineString([wall["from"], wall["to"]]) for wall in data["walls"]]
    walls = unary_union(lines) if lines else LineString()
    prepare(walls)
    return walls


def sees(here: Point, there: Point, walls: Any) -> bool:
    """Whether the straight line from ``here`` to ``there`` crosses no wall."""
    return here.equals(there) or not walls.intersects(LineString([here, there]))


def seen_distance(shape: Any, here: Point, walls: Any) -> float | None:
    """The distance from ``here`` to the nearest point of ``shape`` it can see; None when
    the walls hide all of it (its outline looked at every :data:`SIGHT_STEP` metres)."""
    nearest = nearest_points(here, shape)[1]
    if sees(here, nearest, walls):
        return float(shape.distance(here))
    outline = shape.exterior
    steps = max(1, math.ceil(outline.length / SIGHT_STEP))
    visible = [
        here.distance(point)
        for i in range(steps)
        if sees(here, point := outline.interpolate(i * outline.length / steps), walls)
    ]
    return min(visible, default=None)


def _seen(labelled, here: Point, walls: Any) -> list[tuple[float, str]]:
    """Labelled furniture within :data:`NAME_RADIUS` that ``here`` can see, nearest first."""
    out = []
    for label, shape in labelled:
        if shape.distance(here) > NAME_RADIUS:
            continue
        d = seen_distance(shape, here, walls)
        if d is not None and d <= NAME_RADIUS:
            out.append((d, label))
    return sorted(out)


def _num(x: float) -> float | int:
    return int(x) if float(x).is_integer() else round(float(x), 3)


def regenerate(path: str | Path) -> None:
    """Rewrite the ``map`` of the floor-plan file at ``path`` from its aisles (in place)."""
    path = Path(path)
    text = path.read_text("utf-8")
    data = read_data(path)
    # The shape first (the map may be missing or stale: it is what is being generated).
    stub = {**data, "map": {"places": {}, "edges": []}} if isinstance(data, Mapping) else data
    shape = data_problems(stub, "floorplan")
    if shape:
        raise BenchmarkError(join_problems(str(path), shape))
    try:
        generated = generate_map(data)
    except BenchmarkError as exc:
        raise BenchmarkError(f"{path}: {exc}") from None
    marker = "\nmap:"
    head = text[: text.index(marker)] if marker in text else text.rstrip("\n")
    body = yaml.safe_dump({"map": generated}, sort_keys=False, default_flow_style=None, width=100)
    path.write_text(head.rstrip("\n") + "\n" + body, "utf-8")
