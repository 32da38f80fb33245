"""The furniture and prop kinds of the floor-plan format, with their defaults and allowed keys.

The tables here are the single place that says which kinds exist (docs/floorplan-format.md
lists the same ones): the benchmark validates its floor plans and situation catalogues
against them, and the simulator (:mod:`cors.sim.scene`, :mod:`cors.sim.furniture`,
:mod:`cors.sim.props`) draws them. Plain data, so the benchmark reads it without the
simulator's dependencies.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

FACING = ("south", "north", "east", "west")
"""Which way a piece of furniture's front looks (the first is the default)."""
DOOR_STATES = ("open", "closed", "staff_only")
"""A door drawn standing in its opening: its leaf swung open against the wall, shut, or
shut with a STAFF ONLY plate (``sign`` changes the words). Without a ``state`` a door is
the flat doorway it always was."""


@dataclass(frozen=True)
class FurnitureKind:
    """How a kind of furniture looks by default, whether it blocks the view, its own keys."""

    height: float
    color: str
    top: str
    blocks: bool = True
    keys: dict[str, tuple[str, ...] | None] = field(default_factory=dict)
    """Per-kind keys beside :data:`FURNITURE_KEYS`: a tuple of allowed values, or None for
    free text."""


FURNITURE_KEYS = ("id", "kind", "rect", "height", "label")
"""Every furniture item's keys (``height`` is refused on a flat door, which has none)."""

FURNITURE: dict[str, FurnitureKind] = {
    "shelf": FurnitureKind(1.8, "#8a8f98", "#6d727a"),
    "checkout": FurnitureKind(0.9, "#3b6ea8", "#2a2a2a"),
    "counter": FurnitureKind(1.0, "#8b5a2b", "#c9a06a"),
    "table": FurnitureKind(0.75, "#6b4a2e", "#b07d4f"),
    "chair": FurnitureKind(0.9, "#5a3d26", "#7a5538"),
    "bar": FurnitureKind(1.1, "#3f2516", "#6e3f22"),
    "piano": FurnitureKind(1.0, "#141414", "#1e1e1e"),
    "bed": FurnitureKind(0.6, "#c8ced6", "#f4f4f2"),
    "desk": FurnitureKind(0.75, "#7d6a55", "#cdb89a"),
    "cabinet": FurnitureKind(1.2, "#b9bec4", "#d6dade"),
    "plant": FurnitureKind(1.2, "#6b4226", "#2f7d32"),
    "door": FurnitureKind(
        0.0, "#9b6b3f", "#9b6b3f", blocks=False, keys={"state": DOOR_STATES, "sign": None}
    ),
    "lift": FurnitureKind(2.4, "#a9b0b8", "#7e858c"),
    "bench": FurnitureKind(0.45, "#7b5a3a", "#a37a4e"),
    "fridge": FurnitureKind(2.0, "#e8eef2", "#cfd6dc"),
    "stage": FurnitureKind(0.4, "#3a2a22", "#5b4033"),
    # Offices, warehouses, airport gates.
    "sofa": FurnitureKind(0.85, "#4a5a78", "#5b6d90"),
    "printer": FurnitureKind(1.0, "#d8dadc", "#9ea3a8"),
    "pallet_rack": FurnitureKind(3.0, "#2f5fa8", "#f08a24"),
    "seats": FurnitureKind(0.8, "#30343a", "#4a5058", keys={"facing": (*FACING, "both")}),
    "gate_desk": FurnitureKind(1.05, "#2b3f5c", "#d9dde2"),
    "partition": FurnitureKind(1.5, "#9aa3ad", "#b7bec6"),
    # Public places: airports, stations.
    "gate_podium": FurnitureKind(1.1, "#1f3a5f", "#e3e6ea", keys={"facing": FACING}),
    "vending_machine": FurnitureKind(1.9, "#b71c1c", "#8e1414", keys={"facing": FACING}),
    "window": FurnitureKind(2.4, "#a9cde0", "#7d8f9a"),
}


def furniture_problems(item: Mapping[str, Any]) -> list[str]:
    """Why a furniture item's keys do not fit its kind (its kind known): a key the kind does
    not take, a value outside its list, a key that a flat door would not show."""
    kind = item["kind"]
    own = FURNITURE[kind].keys
    taken = (*FURNITURE_KEYS, *own)
    problems = [
        f"{kind} takes no {key!r}; a {kind} takes {', '.join(taken)}"
        for key in item
        if key not in taken
    ]
    for key, values in own.items():
        if key in item and values is not None and item[key] not in values:
            problems.append(f"{key} must be one of {', '.join(values)}, got {item[key]!r}")
        elif key in item and values is None and not isinstance(item[key], str):
            problems.append(f"{key} must be a string, got {item[key]!r}")
    rect = item.get("rect")
    facing = item.get("facing")
    if kind == "seats" and facing in FACING and isinstance(rect, list) and len(rect) == 4:
        east_west = rect[2] - rect[0] >= rect[3] - rect[1]
        if (facing in ("east", "west")) == east_west:
            ways = "north, south" if east_west else "east, west"
            problems.append(
                f"seats running {'east-west' if east_west else 'north-south'} face {ways} or "
                f"both (back to back), not {facing}"
            )
    if kind == "door" and "state" not in item:
        flat = [key for key in ("height", "sign") if key in item]
        if flat:
            problems.append(
                f"a door without a state is drawn flat and shows no {' or '.join(flat)}; "
                f"give it a state ({', '.join(DOOR_STATES)}) to draw its leaf"
            )
    return problems


@dataclass(frozen=True)
class PropKind:
    """A situation prop: its default footprint ``[w, d]`` in metres and its own keys."""

    size: tuple[float, float]
    keys: dict[str, tuple[str | bool | int, ...] | None]
    """Per-kind keys: a tuple of allowed values (names, flags or counts), or None for free
    text/colour."""
    sized: bool = True
    """Whether ``size`` and ``span`` change the prop (a person has the size of a person)."""
    max_turn: float = 180.0
    """How far (degrees, either way) the simulator may turn a prop of this kind so that its
    printed text reads in a view (:func:`cors.sim.legibility.turn_to_read`)."""


PERSON_POSES = ("standing", "walking", "crouching", "sitting", "lying", "kneeling")
PERSON_ROLES = (
    "customer",
    "worker",
    "waiter",
    "nurse",
    "doctor",
    "patient",
    "visitor",
    "child",
    "musician",
    "cleaner",
    "cashier",
    "office_worker",
    "traveller",
    "gate_agent",
    "security",
)
PERSON_HOLDING = (
    "none",
    "basket",
    "tray",
    "mop",
    "cane",
    "phone",
    "bag",
    "clipboard",
    "phone_call",
    "coat",
    "menu",
    "suitcase",
    "laptop",
    "packing",
)
"""``phone_call``: a phone at one ear and the other hand pressed over the other ear;
``coat``: a coat folded over the forearm bent across the waist, hanging down against the body;
``menu``: a folded menu card held open in both hands before the face; ``packing``: an item lifted
in both hands at counter height (packing a bag)."""
PERSON_GESTURES = ("none", "talking", "laughing", "reading", "reaching")
"""``talking``: a hand raised palm open towards the listener, the head leaning, mouth open;
``laughing``: a hand at the chest, the head tipped back, mouth open; ``reading``: a
product held up in the free hand at reading distance; ``reaching``: one arm
stretched forward and up (to a shelf)."""
PERSON_LOOK = ("ahead", "left", "right")
"""Where the head is turned, relative to the body (60 degrees to the person's left or right)."""
BOOL = (True, False)
OCCUPANT = ("none", *PERSON_ROLES)
"""Who lies on a bed or a sofa (a role), or nobody."""
FALLEN_BOX_SYMBOLS = ("toxic", "corrosion", "biohazard", "none")
LEAKING = ("none", "oil", "water", "brown", "soup")
"""What runs out of a cup's, bottle's or canister's mouth (or split) onto the floor."""
LADDER_TASKS = ("box", "top_shelf", "ceiling_lamp", "ceiling_panel")
"""What a worker on a ladder does: lifts a box, reaches up to the top shelf, to a ceiling
lamp, or into an open ceiling panel (drawn above the ladder)."""

PROPS: dict[str, PropKind] = {
    "person": PropKind(
        (0.5, 0.35),
        {
            "pose": PERSON_POSES,
            "role": PERSON_ROLES,
            "holding": PERSON_HOLDING,
            "age": ("adult", "elderly"),
            "gesture": PERSON_GESTURES,
            "look": PERSON_LOOK,
            "coat": BOOL,
            "across": BOOL,
            "face": None,
        },
        sized=False,
    ),
    "infant": PropKind(
        (0.35, 0.6),
        {"pose": ("sitting", "crawling", "lying"), "toy": ("ball", "cups", "packet", "none")},
        sized=False,
    ),
    "worker_on_ladder": PropKind((0.6, 0.8), {"task": LADDER_TASKS}),
    "ladder": PropKind((0.6, 0.8), {}),
    "puddle": PropKind((1.5, 1.0), {"color": None, "across": BOOL}),
    "spill": PropKind(
        (1.0, 0.8),
        {"color": None, "clear": BOOL, "substance": ("plain", "oil", "soup"), "across": BOOL},
    ),
    "floor_sign": PropKind(
        (0.4, 0.5), {"text": None, "color": None, "picture": ("warning", "mop", "none")}
    ),
    "wall_sign": PropKind((0.7, 0.3), {"text": None, "color": None, "mount": ("stand", "wall")}),
    "barrier": PropKind((3.0, 0.3), {"color": None, "rope": BOOL, "across": BOOL}),
    "cart": PropKind((0.55, 0.9), {"color": None, "across": BOOL}),
    "trolley": PropKind(
        (0.6, 1.0), {"color": None, "load": ("drawers", "instruments", "plates", "meals")}
    ),
    "wheelchair": PropKind((0.65, 0.9), {"across": BOOL}),
    "box": PropKind((0.5, 0.4), {"color": None, "open": BOOL}),
    "fallen_box": PropKind(
        (0.6, 0.45),
        {
            "hazard": BOOL,
            "symbol": FALLEN_BOX_SYMBOLS,
            "text": None,
            "color": None,
            "contents": ("products", "toxic_liquid", "none"),
        },
        # Its open end points at what spilled out of it (other props): turned further, the
        # box would lie with its open end away from its own contents.
        max_turn=60.0,
    ),
    "tactile_paving": PropKind((2.0, 0.6), {"color": None}),
    "floor_sticker": PropKind(
        (0.8, 0.8), {"text": None, "color": None, "arrow": ("none", "up", "left", "right", "shelf")}
    ),
    "mop_bucket": PropKind((0.45, 0.35), {}),
    "cane": PropKind((0.9, 0.1), {"across": BOOL}),
    "chair": PropKind((0.45, 0.45), {"across": BOOL, "facing": ("as_set", "away")}),
    "cable": PropKind(
        (3.0, 0.4), {"color": None, "taped": BOOL, "lamp": BOOL, "socket": ("floor", "wall")}
    ),
    # Beds, sofas, curtains, tills, tables, instruments.
    "bed": PropKind(
        (0.95, 2.05), {"occupant": OCCUPANT, "eyes": ("open", "closed"), "beside": ("none", "door")}
    ),
    "sofa": PropKind((1.9, 0.85), {"occupant": OCCUPANT, "color": None}),
    "curtain": PropKind((2.0, 0.08), {"drawn": ("open", "half", "closed"), "color": None}),
    "till": PropKind((1.0, 0.6), {}),
    "piano": PropKind((1.5, 0.6), {}),
    "table": PropKind((0.8, 0.8), {"items": ("none", "plates", "lamp", "menu")}),
    "desk": PropKind((1.4, 0.7), {"laptop": BOOL}),
    "host_desk": PropKind((0.7, 0.5), {}),
    "printer": PropKind((0.6, 0.5), {}),
    "pallet": PropKind((1.2, 0.8), {"load": ("none", "boxes")}),
    "luggage_trolley": PropKind((0.7, 1.1), {}),
    "suitcase": PropKind((0.45, 0.25), {"color": None}),
    # Small things on the floor.
    "cup": PropKind((0.09, 0.09), {"on_side": BOOL, "color": None, "leaking": LEAKING}),
    "bowl": PropKind((0.2, 0.2), {"upside_down": BOOL, "color": None, "spoon": BOOL}),
    "bottle": PropKind(
        (0.08, 0.08),
        {
            "on_side": BOOL,
            "cracked": BOOL,
            "color": None,
            "style": ("plain", "oil"),
            "leaking": LEAKING,
        },
    ),
    "canister": PropKind((0.18, 0.12), {"split": BOOL, "color": None, "leaking": LEAKING}),
    "granules": PropKind((0.8, 0.5), {"color": None}),
    "syringes": PropKind((0.9, 0.5), {}),
    "swabs": PropKind((0.9, 0.5), {}),
    "napkin": PropKind((0.35, 0.35), {"color": None}),
    "packet": PropKind((0.2, 0.28), {"color": None, "held": BOOL}),
    "paper_cups": PropKind((0.16, 0.16), {"count": (1, 2, 3, 4)}),
    # Public places: airports, stations.
    "seat_row": PropKind((2.4, 0.7), {"seats": (2, 3, 4, 5, 6), "color": None}),
    "backpack": PropKind((0.34, 0.24), {"color": None}),
    "handbag": PropKind((0.32, 0.14), {"color": None}),
    "security_arch": PropKind((1.0, 0.6), {}),
    "baggage_scanner": PropKind((0.9, 2.8), {"bags": BOOL}),
    "departures_screen": PropKind((1.3, 0.25), {"text": None}),
}

PLACEMENT_KEYS = ("kind", "at", "near", "offset", "size", "span", "rotation")
"""The keys that place a prop; ``span: [fx, fy]`` sizes a prop as fractions of its
region's width and depth (a pool that fills a long region), instead of ``size`` in metres;
``near: N`` with ``offset: [dx, dy]`` places it ``dx`` metres east and ``dy`` north of the
centre of an earlier prop N, instead of ``at`` (a group keeps its shape in any region)."""
COMMON_PROP_KEYS = (*PLACEMENT_KEYS, "detail")
"""Every prop's keys: its placement, and ``detail`` (``true``, or a point ``[fx, fy]`` of
its footprint, fractions of its width and depth in its own frame: ``[0.5, 0.86]`` is a
bed's pillow), which marks a small thing the situation is judged by; when the detail
props are too small in every view, a zoomed view frames them (:mod:`cors.sim.detail`)."""


def placement_problem(prop: Mapping[str, Any], i: int) -> str | None:
    """Why the ``at`` / ``near`` / ``offset`` of prop ``i`` of a situation do not place it
    (None when they do): one of ``at`` or ``near`` with ``offset``, ``near`` an earlier prop."""
    by_at, by_near = "at" in prop, "near" in prop or "offset" in prop
    if by_at and by_near:
        return "at and near/offset both place the prop; give one"
    if not by_at and not by_near:
        return "needs at: [fx, fy] (fractions of the region) or near: N with offset: [dx, dy]"
    if not by_near:
        return None
    near, offset = prop.get("near"), prop.get("offset")
    if not (isinstance(near, int) and not isinstance(near, bool) and 0 <= near < i):
        earlier = f"0..{i - 1}" if i else "none: the first prop needs 'at'"
        return f"near must be the index of an earlier prop ({earlier}), got {near!r}"
    if not (
        isinstance(offset, (list, tuple))
        and len(offset) == 2
        and all(
            isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
            for v in offset
        )
    ):
        return f"offset must be [dx, dy], metres east and north of prop {near}, got {offset!r}"
    return None


def prop_keys(kind: str) -> tuple[str, ...]:
    """The keys a prop of ``kind`` takes: its placement (without ``size`` and ``span`` for a
    kind of a fixed size), ``detail`` and its own keys."""
    pk = PROPS[kind]
    common = [k for k in COMMON_PROP_KEYS if pk.sized or k not in ("size", "span")]
    return (*common, *pk.keys)
