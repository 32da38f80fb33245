"""Every key of every kind either changes what is drawn (or the scene) or is refused.

The keys a kind takes are those of :func:`cors.kinds.prop_keys` (props) and of
:data:`cors.kinds.FURNITURE_KEYS` plus the kind's own (furniture). For every (kind, key)
pair of the format — the placement keys and ``detail`` of every prop kind, the keys of the
floor-plan schema's furniture items — one test below either draws the kind with and
without the key (and with each listed value: exactly one of them, the default, may draw as
no key does) and finds the pixels or the staged scene objects differ, or finds the key
refused with a message naming the kind and the keys it takes. A key that only matters
in combination (``eyes`` with an occupant, ``across`` off the middle of a passage,
``facing: away`` next to a table) is tried in that combination (:data:`CONTEXT`).
"""

from __future__ import annotations

import copy
import json
import re
from functools import cache
from pathlib import Path

import numpy as np
import pytest

from cors.kinds import COMMON_PROP_KEYS, FURNITURE, FURNITURE_KEYS, PROPS, prop_keys
from cors.sim import Camera, Scene, SceneError, render
from cors.sim.detail import detail_parts
from cors.sim.scene import FLOORPLAN_KEYS

SCHEMA = Path(__file__).parents[2] / "cors" / "schemas" / "floorplan.schema.json"
SCHEMA_FURNITURE_KEYS = tuple(
    json.loads(SCHEMA.read_text("utf-8"))["properties"]["furniture"]["items"]["properties"]
)

# Open floor east of the test shop's shelves, a table added north of it (facing: away).
# Small regions and images: some 700 renders, kept to a fraction of a second each.
SPOT = [13.2, 4.9, 14.8, 5.9]
AISLE = [6.5, 4.4, 9.5, 6.4]  # between the two shelves: a passage for ``across``
CAMERA = Camera("keys", 14.0, 2.6, height=3.0, pitch=42, yaw=90, fov=55, width=96)
ALONG = Camera("aisle", 5.2, 5.4, height=3.0, pitch=40, yaw=0, fov=70, width=96)
FACE = Camera("face", 14.0, 4.6, height=2.6, pitch=50, yaw=90, fov=40, width=96)

SMALL = {  # things smaller than a hand are drawn larger, as in test_render
    "cup": [0.3, 0.3],
    "bowl": [0.45, 0.45],
    "bottle": [0.25, 0.25],
    "canister": [0.4, 0.3],
    "paper_cups": [0.4, 0.4],
    "packet": [0.4, 0.5],
    "napkin": [0.6, 0.6],
    "backpack": [0.5, 0.35],
    "handbag": [0.5, 0.25],
}
FREE = {"color": ("#00c853", "#6a1b9a"), "text": ("HELLO", "GATE B12"), "face": (1,)}
"""Two values of each free key (a colour, a text; ``face``: another prop's index)."""

CONTEXT: dict[tuple[str, str], dict] = {
    # Keys that only matter in combination: what the prop needs around it to show them.
    ("person", "across"): {"region": AISLE, "camera": ALONG, "base": {"at": [0.15, 0.5]}},
    ("cart", "across"): {"region": AISLE, "camera": ALONG, "base": {"at": [0.15, 0.5]}},
    ("wheelchair", "across"): {"region": AISLE, "camera": ALONG, "base": {"at": [0.15, 0.5]}},
    ("chair", "across"): {"region": AISLE, "camera": ALONG, "base": {"at": [0.15, 0.5]}},
    ("cane", "across"): {"region": AISLE, "camera": ALONG, "base": {"rotation": 30}},
    ("puddle", "across"): {"region": AISLE, "camera": ALONG},
    ("spill", "across"): {"region": AISLE, "camera": ALONG},
    ("barrier", "across"): {"region": AISLE, "camera": ALONG, "base": {"rotation": 90}},
    ("person", "face"): {"others": [{"kind": "box", "at": [0.9, 0.5]}]},
    ("bed", "eyes"): {"camera": FACE, "base": {"occupant": "patient", "at": [0.5, 0.3]}},
    ("bowl", "rotation"): {"base": {"spoon": True}},
    ("seat_row", "color"): {},
    ("departures_screen", "text"): {"base": {"rotation": 180}},
    # Hung on the wall behind it: where it hangs (the staged prop), out of this camera's view.
    ("wall_sign", "rotation"): {"base": {"mount": "wall"}, "scene": True},
}


@pytest.fixture(scope="module")
def place(shop_data) -> Scene:
    data = copy.deepcopy(shop_data)
    data["furniture"].append({"id": "table_1", "kind": "table", "rect": [13.2, 6.8, 14.6, 7.6]})
    return Scene.from_floorplan(data)


def _pixels(scene: Scene, region, props, camera) -> np.ndarray:
    return _rendered(scene, json.dumps([region, props], sort_keys=True), camera)


@cache
def _rendered(scene: Scene, staging: str, camera: Camera) -> np.ndarray:
    """The scene with the props staged, seen by the camera (each staging rendered once: the
    drawing without a key is shared by all the keys of a kind)."""
    region, props = json.loads(staging)
    staged = scene.with_situation(region, props)
    return np.asarray(render(staged, camera, supersample=1), dtype=np.int16)


def _differ(a: np.ndarray, b: np.ndarray) -> int:
    return int((np.abs(a - b).max(axis=-1) > 25).sum())


def _values(kind: str, key: str) -> tuple:
    values = PROPS[kind].keys[key]
    return FREE.get(key, ("x",)) if values is None else values


PROP_PAIRS = [(kind, key) for kind in PROPS for key in (*COMMON_PROP_KEYS, *PROPS[kind].keys)]


@pytest.mark.parametrize(("kind", "key"), PROP_PAIRS, ids=[f"{k}.{v}" for k, v in PROP_PAIRS])
def test_every_prop_key_changes_the_drawing_or_is_refused(place, kind, key):
    if key not in prop_keys(kind):
        spec = {"kind": kind, "at": [0.5, 0.5], key: [0.5, 0.5]}
        with pytest.raises(SceneError, match=rf"unknown key '{key}'; a {kind} takes kind, at,"):
            place.with_situation(SPOT, [spec])
        return
    ctx = CONTEXT.get((kind, key), {})
    region, camera = ctx.get("region", SPOT), ctx.get("camera", CAMERA)
    base = {"kind": kind, "at": [0.5, 0.5], **({"size": SMALL[kind]} if kind in SMALL else {})}
    if kind == "person":  # facing the camera: what the hands hold shows in front
        base["rotation"] = 180
    base.update(ctx.get("base", {}))
    others = ctx.get("others", [])
    if ctx.get("scene"):
        a, b = _placement_variants(base, key)
        staged = [place.with_situation(region, [p]).situations[0].props[0] for p in (a, b)]
        assert staged[0].xy != staged[1].xy, f"{kind}: {key} changes nothing in the scene"
        return
    if key in ("near", "offset"):  # placed from another prop: from which, how far
        pa, pb = (_pixels(place, region, props, camera) for props in _near_variants(base, key))
        assert _differ(pa, pb) >= 3, f"{kind}: {key} draws the prop in the same place"
        return
    if key in ("kind", "at", "size", "span", "rotation"):
        a, b = _placement_variants(base, key)
        pa = _pixels(place, region, [a, *others], camera)
        pb = _pixels(place, region, [b, *others], camera)
        assert _differ(pa, pb) >= 3, f"{kind}: {key} {a.get(key)} and {b.get(key)} draw the same"
        return
    if key == "detail":  # it marks what the zoom frames: the staged situation's detail parts
        plain = place.with_situation(region, [base]).situations[0]
        marked = place.with_situation(region, [{**base, "detail": True}]).situations[0]
        point = place.with_situation(region, [{**base, "detail": [0.5, 0.9]}]).situations[0]
        assert detail_parts(plain) == [] and len(detail_parts(marked)) == 1
        whole, part = detail_parts(marked)[0], detail_parts(point)[0]
        assert whole.shape != part.shape or not np.allclose(whole, part)
        return
    absent = _pixels(place, region, [base, *others], camera)
    same = [
        v
        for v in _values(kind, key)
        if _differ(_pixels(place, region, [{**base, key: v}, *others], camera), absent) < 3
    ]
    assert len(same) <= (0 if PROPS[kind].keys[key] is None else 1), (
        f"{kind}: {key} {same} draw(s) as without {key}"
    )


def _near_variants(base: dict, key: str) -> tuple[list[dict], list[dict]]:
    """Two stagings of the prop placed by ``offset`` from a napkin: ``near`` another napkin,
    or ``offset`` by another distance."""
    dot = {"kind": "napkin", "size": [0.05, 0.05]}
    anchors = [{**dot, "at": [0.1, 0.2]}, {**dot, "at": [0.45, 0.7]}]
    prop = {k: v for k, v in base.items() if k != "at"}
    a = {**prop, "near": 0, "offset": [0.6, 0.3]}
    b = {**a, "near": 1} if key == "near" else {**a, "offset": [0.9, 0.5]}
    return [*anchors, a], [*anchors, b]


def _placement_variants(base: dict, key: str) -> tuple[dict, dict]:
    """Two props that differ in one placement key only."""
    if key == "kind":  # the kind is what is drawn: against an empty spot far away
        return base, {"kind": "napkin", "at": [0.02, 0.02], "size": [0.05, 0.05]}
    if key == "at":
        return {**base, "at": [0.3, 0.4]}, {**base, "at": [0.7, 0.6]}
    if key == "rotation":
        turn = base.get("rotation", 0)
        return {**base, "rotation": turn + 0}, {**base, "rotation": turn + 90}
    if key == "size":
        w, d = base.get("size", PROPS[base["kind"]].size)
        return {**base, "size": [w, d]}, {**base, "size": [w * 1.6, d * 1.4]}
    return {**base, "span": [0.6, 0.6]}, {**base, "span": [0.9, 0.9]}


# --- furniture --------------------------------------------------------------------------

ROOM = {  # a room with an inner wall: a door or a window in it at x 4..5.2
    "id": "room-v1",
    "size": [10, 8],
    "walls": [
        {"from": [0, 0], "to": [10, 0]},
        {"from": [10, 0], "to": [10, 8]},
        {"from": [10, 8], "to": [0, 8]},
        {"from": [0, 8], "to": [0, 0]},
        {"from": [0, 5], "to": [4, 5]},
        {"from": [5.2, 5], "to": [10, 5]},
    ],
    "map": {"places": {"a": [4.6, 1.5], "b": [4.6, 3.5]}, "edges": [["a", "b"]]},
}
IN_WALL = [4.0, 4.9, 5.2, 5.1]
ON_FLOOR = [3.9, 3.2, 5.3, 3.9]
ROOM_CAMERA = Camera("room", 4.6, 0.8, height=3.0, pitch=28, yaw=90, fov=60, width=96)
FURNITURE_VALUES = {"label": ("B12", "THE PASTA"), "sign": ("NO ENTRY", "CREW ONLY")}
ROW_FACINGS = {("seats", "facing"): ("north", "south", "both")}
"""The seats' facings across their east-west row (along it is refused: see
:func:`test_seats_cannot_face_along_their_row`)."""
FURNITURE_CONTEXT = {
    ("door", "height"): {"state": "closed"},
    ("door", "sign"): {"state": "closed"},
}


def _room(item: dict) -> np.ndarray:
    return _room_of(json.dumps(item, sort_keys=True))


@cache
def _room_of(item: str) -> np.ndarray:
    """The room with the item in it, seen from the south (each item rendered once)."""
    scene = Scene.from_floorplan({**ROOM, "furniture": [json.loads(item)]})
    return np.asarray(render(scene, ROOM_CAMERA, supersample=1), dtype=np.int16)


def _item(kind: str) -> dict:
    rect = IN_WALL if kind in ("door", "window") else ON_FLOOR
    return {"id": "thing", "kind": kind, "rect": rect}


FURNITURE_PAIRS = [(kind, key) for kind in FURNITURE for key in SCHEMA_FURNITURE_KEYS]


@pytest.mark.parametrize(
    ("kind", "key"), FURNITURE_PAIRS, ids=[f"{k}.{v}" for k, v in FURNITURE_PAIRS]
)
def test_every_furniture_key_changes_the_drawing_or_is_refused(kind, key):
    item = {**_item(kind), **FURNITURE_CONTEXT.get((kind, key), {})}
    taken = (*FURNITURE_KEYS, *FURNITURE[kind].keys)
    if key not in taken:
        with pytest.raises(SceneError, match=rf"{kind} takes no '{key}'; a {kind} takes id, kind"):
            Scene.from_floorplan({**ROOM, "furniture": [{**item, key: "south"}]})
        return
    if key in ("id", "kind"):  # what the item is: its id names it (a duplicate is refused)
        scene = Scene.from_floorplan({**ROOM, "furniture": [item]})
        assert [(f.id, f.kind) for f in scene.furniture] == [("thing", kind)]
        with pytest.raises(SceneError, match="duplicate furniture id"):
            Scene.from_floorplan({**ROOM, "furniture": [item, item]})
        return
    if key == "label" and kind not in LABEL_PRINTED:
        assert _place_names(kind, None) != _place_names(kind, "the pasta shelves")
        return
    if key == "rect":
        x0, y0, x1, y1 = item["rect"]
        a, b = item, {**item, "rect": [x0 + 0.4, y0, x1 + 0.4, y1]}
    elif key == "height":
        base = item.get("height", FURNITURE[kind].height) or 2.1
        a, b = {**item, "height": base}, {**item, "height": base * 0.6}
    else:
        values = (
            ROW_FACINGS.get((kind, key)) or FURNITURE_VALUES.get(key) or FURNITURE[kind].keys[key]
        )
        absent = _room(item)
        same = [v for v in values if _differ(_room({**item, key: v}), absent) < 3]
        assert len(same) <= (0 if FURNITURE[kind].keys.get(key) is None else 1), (
            f"{kind}: {key} {same} draw(s) as without {key}"
        )
        return
    assert _differ(_room(a), _room(b)) >= 3, f"{kind}: {key} draws nothing"


LABEL_PRINTED = (
    "shelf",
    "checkout",
    "counter",
    "table",
    "desk",
    "cabinet",
    "bed",
    "fridge",
    "lift",
    "bar",
    "stage",
    "sofa",
    "printer",
    "gate_desk",
    "partition",
    "gate_podium",
)
"""The kinds whose ``label`` shows; on the others it names the places beside them (a pallet
rack prints it on its top, 3 m up, where no ceiling camera sees it)."""


def test_label_is_printed_on_the_kinds_said_to_print_it():
    for kind in LABEL_PRINTED:
        item = _item(kind)
        assert _differ(_room(item), _room({**item, "label": "THE PASTA"})) >= 3, kind


def _place_names(kind: str, label: str | None) -> list[str]:
    """The names the benchmark's map generator gives the places beside the item."""
    from cors.benchmark.floorplan import generate_map

    item = {**_item(kind), **({"label": label} if label else {})}
    data = {
        **ROOM,
        "furniture": [item],
        "zones": [],
        "signs": [],
        "landmarks": [],
        "aisles": [{"name": "the hall", "from": [0.3, 2.5], "to": [9.7, 2.5], "stops": [4.6]}],
    }
    return sorted(p.get("name", "") for p in generate_map(data)["places"].values())


@pytest.mark.parametrize(
    ("item", "message"),
    [
        ({"height": 2.0}, "a door without a state is drawn flat and shows no height"),
        ({"sign": "EXIT"}, "a door without a state is drawn flat and shows no sign"),
        ({"state": "ajar"}, "state must be one of open, closed, staff_only, got 'ajar'"),
    ],
)
def test_a_flat_doors_keys_that_would_show_nothing_are_refused(item, message):
    door = {"id": "d", "kind": "door", "rect": IN_WALL, **item}
    with pytest.raises(SceneError, match=message):
        Scene.from_floorplan({**ROOM, "furniture": [door]})


@pytest.mark.parametrize(
    ("rect", "facing", "message"),
    [
        ([3, 3, 6, 3.7], "east", "seats running east-west face north, south or both"),
        ([3, 2, 3.7, 5], "north", "seats running north-south face east, west or both"),
    ],
)
def test_seats_cannot_face_along_their_row(rect, facing, message):
    seats = {"id": "s", "kind": "seats", "rect": rect, "facing": facing}
    with pytest.raises(SceneError, match=message):
        Scene.from_floorplan({**ROOM, "furniture": [seats]})


def test_the_benchmark_refuses_the_same_keys_naming_the_kind_and_its_keys():
    from cors.benchmark.catalogue import prop_problems
    from cors.kinds import furniture_problems

    (problem,) = prop_problems("props[0]", {"kind": "person", "at": [0.5, 0.5], "size": [1, 1]})
    assert problem.startswith("props[0] (person): unknown key(s) size; a person takes kind, at,")
    (problem,) = furniture_problems(
        {"id": "v", "kind": "vending_machine", "rect": [0, 0, 1, 1], "state": "open"}
    )
    assert problem == (
        "vending_machine takes no 'state'; a vending_machine takes id, kind, rect, height, "
        "label, facing"
    )


# --- the rest of the floor plan: floor, walls, zones, signs, landmarks, aisles -------------

SIGN = {"text": "GATE", "at": [4.6, 3.2], "height": 2.2, "width": 1.2}
ZONE = {"id": "hall", "name": "the hall", "rect": [1, 1, 9, 4.9], "floor": "#3f6fa0"}
PLAN_VARIANTS: dict[tuple[str, str], tuple[dict, dict]] = {
    # Two floor plans that differ in one key only (ROOM plus these sections).
    ("floor", "color"): ({"floor": {"color": "#d8d2c4"}}, {"floor": {"color": "#5a3e2b"}}),
    ("floor", "tile"): ({"floor": {"tile": 0.6}}, {"floor": {"tile": 0}}),
    ("walls", "from"): ({}, {"walls": {4: {"from": [2, 5]}}}),
    ("walls", "to"): ({}, {"walls": {4: {"to": [3, 5]}}}),
    ("walls", "height"): ({}, {"walls": {4: {"height": 1.2}, 5: {"height": 1.2}}}),
    ("walls", "thickness"): ({}, {"walls": {4: {"thickness": 0.8}, 5: {"thickness": 0.8}}}),
    ("zones", "rect"): ({"zones": [ZONE]}, {"zones": [{**ZONE, "rect": [1, 1, 5, 4.9]}]}),
    ("zones", "floor"): ({"zones": [ZONE]}, {"zones": [{**ZONE, "floor": "#a03f3f"}]}),
    ("signs", "text"): ({"signs": [SIGN]}, {"signs": [{**SIGN, "text": "EXIT"}]}),
    ("signs", "at"): ({"signs": [SIGN]}, {"signs": [{**SIGN, "at": [6.0, 3.2]}]}),
    ("signs", "height"): ({"signs": [SIGN]}, {"signs": [{**SIGN, "height": 1.5}]}),
    ("signs", "width"): ({"signs": [SIGN]}, {"signs": [{**SIGN, "width": 2.2}]}),
    ("signs", "rotation"): ({"signs": [SIGN]}, {"signs": [{**SIGN, "rotation": 60}]}),
}
ROOM_NORTH = {"id": "north", "name": "the office", "rect": [4, 5.1, 5.2, 8]}
LANDMARK = {"id": "gate_b12", "name": "gate B12", "at": [4.6, 2.5]}
AISLE_OF_ROOM = {"name": "the hall", "from": [0.3, 2.5], "to": [9.7, 2.5], "stops": [4.6]}
MAP_VARIANTS: dict[tuple[str, str], tuple[dict, dict]] = {
    # Keys that name or place the generated map's places (the benchmark's, cors bench regen).
    ("zones", "name"): ({"zones": [ROOM_NORTH]}, {"zones": [{**ROOM_NORTH, "name": "the lounge"}]}),
    ("landmarks", "id"): ({"landmarks": [LANDMARK]}, {"landmarks": [{**LANDMARK, "id": "b12"}]}),
    ("landmarks", "name"): (
        {"landmarks": [LANDMARK]},
        {"landmarks": [{**LANDMARK, "name": "the B12 gate"}]},
    ),
    ("landmarks", "at"): (
        {"landmarks": [LANDMARK]},
        {"landmarks": [{**LANDMARK, "at": [9.7, 2.5]}]},
    ),
    ("aisles", "name"): ({}, {"aisles": [{**AISLE_OF_ROOM, "name": "the concourse"}]}),
    ("aisles", "from"): ({}, {"aisles": [{**AISLE_OF_ROOM, "from": [2, 2.5]}]}),
    ("aisles", "to"): ({}, {"aisles": [{**AISLE_OF_ROOM, "to": [8, 2.5]}]}),
    ("aisles", "stops"): ({}, {"aisles": [{**AISLE_OF_ROOM, "stops": [3.3, 6]}]}),
}
PLAN_PAIRS = [
    (section, key)
    for section, keys in FLOORPLAN_KEYS.items()
    if section != "floor plan"
    for key in keys
]


def _plan(extra: dict) -> dict:
    plan = copy.deepcopy(ROOM)
    for section, value in extra.items():
        if section == "walls":  # changes to the room's own walls, by index
            for i, change in value.items():
                plan["walls"][i].update(change)
        else:
            plan[section] = value
    return plan


def test_the_scene_takes_the_keys_the_schema_lists():
    schema = json.loads(SCHEMA.read_text("utf-8"))
    assert FLOORPLAN_KEYS["floor plan"] == tuple(schema["properties"])
    assert FLOORPLAN_KEYS["floor"] == tuple(schema["properties"]["floor"]["properties"])
    for section in ("walls", "zones", "signs", "landmarks", "aisles"):
        props = schema["properties"][section]["items"]["properties"]
        assert FLOORPLAN_KEYS[section] == tuple(props), section


@pytest.mark.parametrize(("section", "key"), PLAN_PAIRS, ids=[f"{s}.{k}" for s, k in PLAN_PAIRS])
def test_every_floorplan_key_changes_the_drawing_or_the_map(section, key):
    if (section, key) == ("zones", "id"):  # it names the zone where a problem is reported
        with pytest.raises(SceneError, match=re.escape("zones[0] (hall).floor must be")):
            Scene.from_floorplan({**ROOM, "zones": [{**ZONE, "floor": "blue"}]})
        return
    if (section, key) in MAP_VARIANTS:
        a, b = MAP_VARIANTS[section, key]
        assert _map_places(a) != _map_places(b), f"{section}.{key} changes nothing in the map"
        return
    a, b = PLAN_VARIANTS[section, key]
    pa = render(Scene.from_floorplan(_plan(a)), ROOM_CAMERA, supersample=1)
    pb = render(Scene.from_floorplan(_plan(b)), ROOM_CAMERA, supersample=1)
    diff = _differ(np.asarray(pa, dtype=np.int16), np.asarray(pb, dtype=np.int16))
    assert diff >= 3, f"{section}.{key} draws nothing"


def _map_places(extra: dict) -> dict:
    from cors.benchmark.floorplan import generate_map

    data = {"furniture": [], "zones": [], "signs": [], "landmarks": [], **_plan(extra)}
    data.setdefault("aisles", [AISLE_OF_ROOM])
    return generate_map(data)["places"]


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        ({"colour": "#ffffff"}, "floor plan: unknown key 'colour'; a floor plan takes id, name,"),
        (
            {"floor": {"pattern": "tiles"}},
            "floor: unknown key 'pattern'; the floor takes color, tile",
        ),
        (
            {"signs": [{**SIGN, "facing": "north"}]},
            "signs[0]: unknown key 'facing'; a sign takes text, at, height, width, rotation",
        ),
        (
            {"zones": [{**ZONE, "tile": 1}]},
            "zones[0]: unknown key 'tile'; a zone takes id, name, rect, floor",
        ),
        (
            {"landmarks": [{**LANDMARK, "rect": [0, 0, 1, 1]}]},
            "landmarks[0]: unknown key 'rect'; a landmark takes id, name, at",
        ),
        (
            {"aisles": [{**AISLE_OF_ROOM, "width": 2}]},
            "aisles[0]: unknown key 'width'; an aisle takes name, from, to, stops",
        ),
    ],
)
def test_an_unknown_floorplan_key_is_refused_naming_what_takes_which(extra, message):
    with pytest.raises(SceneError, match=re.escape(message)):
        Scene.from_floorplan({**ROOM, **extra})


def test_an_unknown_wall_key_is_refused():
    plan = copy.deepcopy(ROOM)
    plan["walls"][0]["color"] = "#ffffff"
    with pytest.raises(
        SceneError,
        match=re.escape("walls[0]: unknown key 'color'; a wall takes from, to, height, thickness"),
    ):
        Scene.from_floorplan(plan)
