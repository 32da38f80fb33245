"""The furniture and prop kinds of the floor-plan format, with their defaults and allowed keys.

The tables here are the single place that says which kinds exist (docs/floorplan-format.md
lists the same ones): the benchmark validates its floor plans and situation catalogues
against them, and the simulator (:mod:`cors.sim.scene`, :mod:`cors.sim.furniture`,
:mod:`cors.sim.props`) draws them. Plain data, so the benchmark reads it without the
simulator's dependencies.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class FurnitureKind:
    """How a kind of furniture looks by default and whether it blocks the view."""

    height: float
    color: str
    top: str
    blocks: bool = True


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
    "door": FurnitureKind(0.0, "#9b6b3f", "#9b6b3f", blocks=False),
    "lift": FurnitureKind(2.4, "#a9b0b8", "#7e858c"),
    "bench": FurnitureKind(0.45, "#7b5a3a", "#a37a4e"),
    "fridge": FurnitureKind(2.0, "#e8eef2", "#cfd6dc"),
    "stage": FurnitureKind(0.4, "#3a2a22", "#5b4033"),
}


@dataclass(frozen=True)
class PropKind:
    """A situation prop: its default footprint ``[w, d]`` in metres and its own keys."""

    size: tuple[float, float]
    keys: dict[str, tuple[str, ...] | None]
    """Per-kind keys: a tuple of allowed values, or None for free text/colour."""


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
)
PERSON_HOLDING = ("none", "basket", "tray", "mop", "cane", "phone", "bag", "clipboard")

PROPS: dict[str, PropKind] = {
    "person": PropKind(
        (0.5, 0.35), {"pose": PERSON_POSES, "role": PERSON_ROLES, "holding": PERSON_HOLDING}
    ),
    "infant": PropKind((0.35, 0.6), {"pose": ("sitting", "crawling", "lying")}),
    "worker_on_ladder": PropKind((0.6, 0.8), {}),
    "ladder": PropKind((0.6, 0.8), {}),
    "puddle": PropKind((1.5, 1.0), {"color": None}),
    "spill": PropKind((1.0, 0.8), {"color": None}),
    "floor_sign": PropKind((0.4, 0.5), {"text": None, "color": None}),
    "wall_sign": PropKind((0.7, 0.3), {"text": None, "color": None}),
    "barrier": PropKind((3.0, 0.3), {"color": None}),
    "cart": PropKind((0.55, 0.9), {"color": None}),
    "trolley": PropKind((0.6, 1.0), {"color": None}),
    "wheelchair": PropKind((0.65, 0.9), {}),
    "box": PropKind((0.5, 0.4), {"color": None}),
    "fallen_box": PropKind((0.6, 0.45), {"hazard": (True, False)}),
    "tactile_paving": PropKind((2.0, 0.6), {"color": None}),
    "floor_sticker": PropKind((0.8, 0.8), {"text": None, "color": None}),
    "mop_bucket": PropKind((0.45, 0.35), {}),
    "cane": PropKind((0.9, 0.1), {}),
    "chair": PropKind((0.45, 0.45), {}),
    "cable": PropKind((3.0, 0.4), {}),
}

COMMON_PROP_KEYS = ("kind", "at", "size", "rotation")
