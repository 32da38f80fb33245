"""The 2.5D scene: a validated floor plan (floor, zones, walls, furniture, signs, places)
and the situation props staged in it.

A :class:`Scene` is built from the parsed ``floorplan.yaml`` (docs/floorplan-format.md) by
:meth:`Scene.from_floorplan`, which reports every problem of the file in one
:class:`~cors.sim.errors.SceneError`. :meth:`Scene.with_situation` returns a new scene with
a situation's props drawn into a region; the scene itself never changes.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Any, TypeGuard

from cors.kinds import (
    FURNITURE,
    PLACEMENT_KEYS,
    PROPS,
    furniture_problems,
    placement_problem,
    prop_keys,
)
from cors.sim.errors import SceneError
from cors.sim.fitting import fit_props

Rect = tuple[float, float, float, float]

_HEX = re.compile(r"^#[0-9a-fA-F]{6}$")


@dataclass(frozen=True)
class Wall:
    """A wall segment extruded to ``height``."""

    start: tuple[float, float]
    end: tuple[float, float]
    height: float = 3.0
    thickness: float = 0.2


@dataclass(frozen=True)
class Zone:
    """A floor area (a room) with its own floor colour."""

    id: str
    rect: Rect
    floor: str
    name: str = ""


@dataclass(frozen=True)
class Furniture:
    """A furniture footprint extruded to ``height``."""

    id: str
    kind: str
    rect: Rect
    height: float
    label: str = ""
    options: tuple[tuple[str, Any], ...] = ()
    """The kind's own keys as given (a door's ``state``, a vending machine's ``facing``)."""

    def get(self, key: str, default: Any = None) -> Any:
        return dict(self.options).get(key, default)


@dataclass(frozen=True)
class Sign:
    """Readable text of the floor plan: a board hung at ``height`` above ``at``."""

    text: str
    at: tuple[float, float]
    height: float = 2.4
    width: float = 2.0
    rotation: float | None = None
    """Degrees about ``z``, counter-clockwise: at 0 the board runs east-west and its faces
    look north and south. None: across the aisle of the nearest furniture."""


@dataclass(frozen=True)
class Prop:
    """One situation prop placed in world coordinates (metres, degrees)."""

    kind: str
    xy: tuple[float, float]
    size: tuple[float, float]
    rotation: float = 0.0
    options: Mapping[str, Any] = field(default_factory=dict)
    seed: int = 0
    """Deterministic per-prop variation (puddle outline, clothes colour)."""
    index: int = 0
    """The prop's place in its situation's list (neighbours get different clothes)."""
    turned: bool = False
    """Whether the situation gave the prop a ``rotation`` (a wall sign then hangs on the
    wall behind it, not on the nearest one)."""
    near: int | None = None
    """The earlier prop (its index in the situation) this one is placed from (``near`` with
    ``offset`` in metres): fitting the situation to the scene moves it with that prop."""

    def get(self, key: str, default: Any = None) -> Any:
        return self.options.get(key, default)


@dataclass(frozen=True)
class Situation:
    """A situation staged in a region: the region's rectangle and its props."""

    rect: Rect
    props: tuple[Prop, ...]
    region_id: str = ""


@dataclass(frozen=True, eq=False)
class Scene:
    """A floor plan ready to render, plus the situations staged in it.

    Compared and hashed by identity: the renderer caches what it computes per scene.
    """

    id: str
    size: tuple[float, float]
    floor_color: str = "#d8d2c4"
    tile: float = 0.6
    walls: tuple[Wall, ...] = ()
    zones: tuple[Zone, ...] = ()
    furniture: tuple[Furniture, ...] = ()
    signs: tuple[Sign, ...] = ()
    places: Mapping[str, tuple[float, float]] = field(default_factory=dict)
    edges: tuple[tuple[str, str], ...] = ()
    """The map's edges, which the cameras look along."""
    situations: tuple[Situation, ...] = ()
    base: Scene | None = None
    """The scene without situations that this one was staged from (None for a base)."""

    @classmethod
    def from_floorplan(cls, data: Any, *, source: str | None = None) -> Scene:
        """Validate a parsed floor plan (docs/floorplan-format.md) and build its scene."""
        return _parse_floorplan(data, source)

    @property
    def root(self) -> Scene:
        """The scene without any situation."""
        return self.base if self.base is not None else self

    def with_situation(
        self,
        rect: Sequence[float],
        props: Sequence[Mapping[str, Any]],
        *,
        region_id: str = "",
        first_index: int = 0,
    ) -> Scene:
        """A new scene with ``props`` (prop dicts, ``at`` region-relative) staged in ``rect``;
        ``first_index`` numbers them on from an earlier list (people then dress apart)."""
        where = f"region {region_id!r}" if region_id else "situation"
        problems: list[str] = []
        box = _rect(rect, f"{where}: rect", problems)
        if box is None:
            raise SceneError(problems)
        placed = fit_props(self.root, parse_props(props, box, where), box)
        if first_index:
            placed = tuple(replace(p, index=p.index + first_index) for p in placed)
        situation = Situation(box, placed, region_id)
        return replace(self, situations=self.situations + (situation,), base=self.root)

    def blockers(self) -> tuple[Furniture, ...]:
        """The furniture that hides what is behind it."""
        return tuple(f for f in self.furniture if FURNITURE[f.kind].blocks and f.height > 0)


def parse_props(
    props: Sequence[Mapping[str, Any]], rect: Rect, where: str = "situation"
) -> tuple[Prop, ...]:
    """Validate prop dicts and place them in world coordinates inside ``rect``."""
    if isinstance(props, (str, bytes)) or not isinstance(props, Sequence):
        raise SceneError(f"{where}: props must be a list of prop dicts, got {props!r}")
    if not props:
        raise SceneError(f"{where}: a situation needs at least one prop")
    problems: list[str] = []
    out: list[Prop] = []
    placed: dict[int, tuple[float, float]] = {}
    for i, spec in enumerate(props):
        at_where = f"{where}: prop {i}"
        if not isinstance(spec, Mapping):
            problems.append(f"{at_where}: must be a mapping with a 'kind', got {spec!r}")
            continue
        kind = spec.get("kind")
        if kind not in PROPS:
            problems.append(
                f"{at_where}: unknown prop kind {kind!r}; known kinds: {', '.join(sorted(PROPS))}"
            )
            continue
        at_where = f"{where}: prop {i} ({kind})"
        _option_problems(spec, kind, i, len(props), at_where, problems)
        size = _prop_size(spec, kind, rect, at_where, problems)
        rotation = spec.get("rotation", 0.0)
        if not _finite(rotation):
            problems.append(f"{at_where}: rotation must be degrees, got {rotation!r}")
            rotation = 0.0
        xy = _prop_xy(spec, i, placed, rect, at_where, problems)
        if xy is None:
            continue
        placed[i] = xy
        options = {k: v for k, v in spec.items() if k not in PLACEMENT_KEYS}
        seed = (i * 7919 + int(xy[0] * 1000) * 31 + int(xy[1] * 1000)) & 0x7FFFFFFF
        turned = "rotation" in spec
        near = spec.get("near")
        out.append(Prop(kind, xy, size, float(rotation), options, seed, i, turned, near))
    if problems:
        raise SceneError(problems)
    return tuple(out)


def _option_problems(
    spec: Mapping[str, Any], kind: str, i: int, n: int, at_where: str, problems: list[str]
) -> None:
    """Unknown keys, and the values of the kind's own keys and of ``detail``."""
    allowed = prop_keys(kind)
    for key in spec:
        if key not in allowed:
            problems.append(f"{at_where}: unknown key {key!r}; a {kind} takes {', '.join(allowed)}")
    for key, values in PROPS[kind].keys.items():
        if key not in spec:
            continue
        value = spec[key]
        if values is not None and value not in values:
            problems.append(
                f"{at_where}: {key} must be one of {', '.join(map(str, values))}, got {value!r}"
            )
        elif key == "color" and not (isinstance(value, str) and _HEX.match(value)):
            problems.append(f"{at_where}: color must be '#rrggbb', got {value!r}")
        elif key == "face" and not (_index(value) and 0 <= value < n and value != i):
            problems.append(
                f"{at_where}: face must be the index of another prop of the situation "
                f"(0..{n - 1}), got {value!r}"
            )
        elif key == "text" and not isinstance(value, str):
            problems.append(f"{at_where}: text must be a string, got {value!r}")
    detail = spec.get("detail", False)
    if not (
        isinstance(detail, bool)
        or (
            isinstance(detail, (list, tuple))
            and len(detail) == 2
            and all(_finite(v) and 0 <= v <= 1 for v in detail)
        )
    ):
        problems.append(
            f"{at_where}: detail must be true, false or a point [fx, fy] of the prop "
            f"(fractions 0..1 of its width and depth), got {detail!r}"
        )


def _index(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _prop_size(
    spec: Mapping[str, Any], kind: str, rect: Rect, at_where: str, problems: list[str]
) -> tuple[float, float]:
    """A prop's footprint: its kind's, its ``size`` in metres, or its ``span`` of the region."""
    x0, y0, x1, y1 = rect
    size = PROPS[kind].size
    if "size" in spec:
        size = _pair(spec["size"], f"{at_where}: size", problems) or size
        if min(size) <= 0:
            problems.append(
                f"{at_where}: size must be positive metres [w, d], got {spec['size']!r}"
            )
    if "span" in spec:
        span = _pair(spec["span"], f"{at_where}: span", problems)
        if span is not None and not all(0 < v <= 1.5 for v in span):
            problems.append(
                f"{at_where}: span is [fx, fy], fractions of the region (0..1.5], "
                f"got {spec['span']!r}"
            )
        elif span is not None:
            size = (span[0] * (x1 - x0), span[1] * (y1 - y0))
    return (float(size[0]), float(size[1]))


def _prop_xy(
    spec: Mapping[str, Any],
    i: int,
    placed: Mapping[int, tuple[float, float]],
    rect: Rect,
    at_where: str,
    problems: list[str],
) -> tuple[float, float] | None:
    """Where a prop stands: ``at`` (fractions of the region), or ``offset`` metres east and
    north of an earlier prop ``near``; None (a problem reported) where neither is right."""
    x0, y0, x1, y1 = rect
    if "at" in spec and "near" not in spec and "offset" not in spec:
        at = _pair(spec.get("at"), f"{at_where}: at", problems)
        if at is not None and not all(-0.5 <= c <= 1.5 for c in at):
            problems.append(
                f"{at_where}: at {list(at)} is region-relative ([0, 0]..[1, 1]) and lies "
                "far outside"
            )
        return None if at is None else (x0 + at[0] * (x1 - x0), y0 + at[1] * (y1 - y0))
    problem = placement_problem(spec, i)
    if problem is not None:
        problems.append(f"{at_where}: {problem}")
        return None
    near, d = spec["near"], spec["offset"]
    if near not in placed:  # its own problem is reported
        return None
    xy = (placed[near][0] + d[0], placed[near][1] + d[1])
    fx, fy = (xy[0] - x0) / (x1 - x0), (xy[1] - y0) / (y1 - y0)
    if not (-0.5 <= fx <= 1.5 and -0.5 <= fy <= 1.5):
        problems.append(
            f"{at_where}: offset {list(d)} from prop {near} puts it at "
            f"({xy[0]:.2f}, {xy[1]:.2f}), far outside the region {list(rect)}"
        )
        return None
    return xy


FLOORPLAN_KEYS: dict[str, tuple[str, ...]] = {
    "floor plan": (
        "id",
        "name",
        "size",
        "floor",
        "walls",
        "zones",
        "furniture",
        "signs",
        "landmarks",
        "aisles",
        "map",
    ),
    "floor": ("color", "tile"),
    "walls": ("from", "to", "height", "thickness"),
    "zones": ("id", "name", "rect", "floor"),
    "signs": ("text", "at", "height", "width", "rotation"),
    "landmarks": ("id", "name", "at"),
    "aisles": ("name", "from", "to", "stops"),
}
"""The keys each part of a floor plan takes (furniture's are :mod:`cors.kinds`'); any other is
refused. ``landmarks`` and ``aisles`` name the places of a generated map (the benchmark's)."""

_ONE = {
    "walls": "wall",
    "zones": "zone",
    "signs": "sign",
    "landmarks": "landmark",
    "aisles": "an aisle",
}


def _unknown_keys(data: Mapping[str, Any], problems: list[str]) -> None:
    """An unknown key anywhere but the furniture and the map: one problem per key, naming
    where it is and the keys that part takes."""

    def check(item: Any, where: str, section: str, what: str) -> None:
        if not isinstance(item, Mapping):
            return
        allowed = FLOORPLAN_KEYS[section]
        for key in item:
            if key not in allowed:
                problems.append(f"{where}: unknown key {key!r}; {what} takes {', '.join(allowed)}")

    check(data, "floor plan", "floor plan", "a floor plan")
    check(data.get("floor"), "floor", "floor", "the floor")
    for section, one in _ONE.items():
        items = data.get(section)
        for i, item in enumerate(items if isinstance(items, list) else []):
            check(item, f"{section}[{i}]", section, one if one.startswith("an ") else f"a {one}")


def _parse_floorplan(data: Any, source: str | None) -> Scene:
    if not isinstance(data, Mapping):
        raise SceneError(f"a floor plan must be a mapping, got {type(data).__name__}", source)
    problems: list[str] = []
    _unknown_keys(data, problems)
    size = _pair(data.get("size"), "size", problems)
    if size is not None and min(size) <= 0:
        problems.append(f"size must be positive [width, depth] in metres, got {list(size)}")
    floor_color, tile = _parse_floor(data, problems)
    walls = _parse_walls(data, problems)
    zones = _parse_zones(data, floor_color, problems)
    furniture = _parse_furniture(data, size, problems)
    signs = _parse_signs(data, problems)
    places, edges = _parse_map(data, problems)
    if problems:
        raise SceneError(problems, source)
    assert size is not None  # a None size was reported above
    return Scene(
        id=str(data.get("id", "floorplan")),
        size=size,
        floor_color=floor_color,
        tile=float(tile),
        walls=tuple(walls),
        zones=tuple(zones),
        furniture=tuple(furniture),
        signs=tuple(signs),
        places=places,
        edges=tuple(edges),
    )


def _parse_floor(data: Mapping[str, Any], problems: list[str]) -> tuple[str, float]:
    """The floor's colour and tile edge (0 = plain), defaults where they are wrong."""
    floor = data.get("floor") or {}
    floor_color = floor.get("color", "#d8d2c4") if isinstance(floor, Mapping) else None
    tile = floor.get("tile", 0.6) if isinstance(floor, Mapping) else None
    if not isinstance(floor_color, str) or not _HEX.match(floor_color):
        problems.append(f"floor.color must be '#rrggbb', got {floor_color!r}")
        floor_color = "#d8d2c4"
    if not _finite(tile) or tile < 0:
        problems.append(f"floor.tile must be a tile edge in metres (0 = plain), got {tile!r}")
        tile = 0.0
    return floor_color, tile


def _parse_walls(data: Mapping[str, Any], problems: list[str]) -> list[Wall]:
    """The wall segments; a wall of zero length or size is reported."""
    walls = []
    for i, w in enumerate(_list(data, "walls", problems)):
        where = f"walls[{i}]"
        if not isinstance(w, Mapping):
            problems.append(f"{where}: must be {{from: [x, y], to: [x, y], height, thickness}}")
            continue
        a = _pair(w.get("from"), f"{where}.from", problems)
        b = _pair(w.get("to"), f"{where}.to", problems)
        height = _positive(w.get("height", 3.0), f"{where}.height", problems)
        thick = _positive(w.get("thickness", 0.2), f"{where}.thickness", problems)
        if a and b and math.dist(a, b) == 0:
            problems.append(f"{where}: from and to are the same point {list(a)}")
        elif a and b and height and thick:
            walls.append(Wall(a, b, height, thick))
    return walls


def _parse_zones(data: Mapping[str, Any], floor_color: str, problems: list[str]) -> list[Zone]:
    """The zones (rooms), each with its floor colour (the floor's by default)."""
    zones = []
    for i, z in enumerate(_list(data, "zones", problems)):
        where = f"zones[{i}]" + (f" ({z.get('id')})" if isinstance(z, Mapping) else "")
        if not isinstance(z, Mapping):
            problems.append(f"{where}: must be {{id, name, rect, floor}}")
            continue
        rect = _rect(z.get("rect"), f"{where}.rect", problems)
        color = z.get("floor", floor_color)
        if not isinstance(color, str) or not _HEX.match(color):
            problems.append(f"{where}.floor must be '#rrggbb', got {color!r}")
            continue
        if rect:
            zones.append(Zone(str(z.get("id", i)), rect, color, str(z.get("name", ""))))
    return zones


def _parse_furniture(
    data: Mapping[str, Any], size: tuple[float, float] | None, problems: list[str]
) -> list[Furniture]:
    """The furniture of known kinds, with unique ids, inside the floor of ``size``."""
    furniture = []
    seen: set[str] = set()
    for i, f in enumerate(_list(data, "furniture", problems)):
        if not isinstance(f, Mapping):
            problems.append(f"furniture[{i}]: must be {{id, kind, rect, height}}")
            continue
        fid = str(f.get("id", f"furniture_{i}"))
        where = f"furniture {fid!r}"
        if fid in seen:
            problems.append(f"{where}: duplicate furniture id")
        seen.add(fid)
        kind = f.get("kind")
        if kind not in FURNITURE:
            problems.append(
                f"{where}: unknown furniture kind {kind!r}; known kinds: {', '.join(FURNITURE)}"
            )
            continue
        problems.extend(f"{where}: {p}" for p in furniture_problems(f))
        rect = _rect(f.get("rect"), f"{where}: rect", problems)
        default_height = FURNITURE[kind].height
        height = f.get("height", default_height)
        if not _finite(height) or height < 0 or (FURNITURE[kind].blocks and height == 0):
            problems.append(f"{where}: height must be positive metres, got {height!r}")
            continue
        if (
            rect
            and size
            and (rect[2] <= 0 or rect[3] <= 0 or rect[0] >= size[0] or rect[1] >= size[1])
        ):
            problems.append(
                f"{where}: rect {list(rect)} lies outside the floor 0..{size[0]} x 0..{size[1]}"
            )
            continue
        if rect:
            own = tuple((k, f[k]) for k in FURNITURE[kind].keys if k in f)
            label = str(f.get("label", ""))
            furniture.append(Furniture(fid, kind, rect, float(height), label, own))
    return furniture


def _parse_signs(data: Mapping[str, Any], problems: list[str]) -> list[Sign]:
    """The fixture signs: text boards hung at their height."""
    signs = []
    for i, s in enumerate(_list(data, "signs", problems)):
        where = f"signs[{i}]"
        if not isinstance(s, Mapping) or not isinstance(s.get("text"), str) or not s.get("text"):
            problems.append(
                f"{where}: must be {{text: '...', at: [x, y], height, width, rotation}}"
            )
            continue
        at = _pair(s.get("at"), f"{where}.at", problems)
        height = _positive(s.get("height", 2.4), f"{where}.height", problems)
        width = _positive(s.get("width", 2.0), f"{where}.width", problems)
        rotation = s.get("rotation")
        if rotation is not None and not _finite(rotation):
            problems.append(f"{where}.rotation: must be degrees, got {rotation!r}")
            continue
        if at and height and width:
            turn = None if rotation is None else float(rotation)
            signs.append(Sign(s["text"], at, height, width, turn))
    return signs


def _parse_map(
    data: Mapping[str, Any], problems: list[str]
) -> tuple[dict[str, tuple[float, float]], list[tuple[str, str]]]:
    """The map's places (one camera each) and its edges (which the cameras look along)."""
    places: dict[str, tuple[float, float]] = {}
    tmap = data.get("map")
    raw_places = tmap.get("places") if isinstance(tmap, Mapping) else None
    if not isinstance(raw_places, Mapping) or not raw_places:
        problems.append("map.places: the floor plan needs its map's places (one camera each)")
    else:
        for pid, spec in raw_places.items():
            xy = spec.get("xy") if isinstance(spec, Mapping) else spec
            pos = _pair(xy, f"map.places.{pid}", problems)
            if pos is not None:
                places[str(pid)] = pos
    edges: list[tuple[str, str]] = []
    raw_edges = tmap.get("edges") if isinstance(tmap, Mapping) else None
    for i, e in enumerate(raw_edges or []):
        if not isinstance(e, (list, tuple)) or len(e) not in (2, 3):
            problems.append(f"map.edges[{i}]: must be [u, v] or [u, v, length], got {e!r}")
            continue
        u, v = str(e[0]), str(e[1])
        missing = [p for p in (u, v) if p not in places]
        if missing and places:
            problems.append(f"map.edges[{i}]: unknown place {' and '.join(map(repr, missing))}")
        elif u != v:
            edges.append((u, v))
    return places, edges


def _list(data: Mapping[str, Any], key: str, problems: list[str]) -> list[Any]:
    value = data.get(key) or []
    if not isinstance(value, list):
        problems.append(f"{key}: must be a list, got {type(value).__name__}")
        return []
    return value


def _finite(x: Any) -> TypeGuard[float]:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def _pair(value: Any, where: str, problems: list[str]) -> tuple[float, float] | None:
    if isinstance(value, (list, tuple)) and len(value) == 2 and all(_finite(v) for v in value):
        return (float(value[0]), float(value[1]))
    problems.append(f"{where}: must be two finite numbers [a, b], got {value!r}")
    return None


def _positive(value: Any, where: str, problems: list[str]) -> float | None:
    if _finite(value) and value > 0:
        return float(value)
    problems.append(f"{where}: must be a positive number of metres, got {value!r}")
    return None


def _rect(value: Any, where: str, problems: list[str]) -> Rect | None:
    if not (
        isinstance(value, (list, tuple)) and len(value) == 4 and all(_finite(v) for v in value)
    ):
        problems.append(f"{where}: must be [x0, y0, x1, y1] (four finite numbers), got {value!r}")
        return None
    x0, y0, x1, y1 = (float(v) for v in value)
    if not (x0 < x1 and y0 < y1):
        problems.append(f"{where}: {list(value)} needs x0 < x1 and y0 < y1")
        return None
    return (x0, y0, x1, y1)
