"""What makes a render look like a fixed ceiling camera rather than a diagram.

* **Light** that varies across the floor: pools under ceiling lamps on a grid, dimmer
  between them (:func:`light_field`, applied by the renderer to every hit point).
* **Sensor noise and compression** at the camera's resolution (:func:`sensor`): Gaussian
  noise, then a JPEG round trip, as a CCTV stream has.
* **Bystanders** that belong to the place, outside the region (:func:`bystanders`):
  shoppers further down an aisle, diners at tables, visitors and nurses in a corridor —
  chosen by the furniture the floor plan has (:data:`BYSTANDER_ROLES`).

All of it is seeded from the scene and the camera pose, so the same inputs give the same
images. ``Look(bystanders=0, light=0, noise=0, jpeg=0)`` (``cors render --plain``) gives
the plain renders.
"""

from __future__ import annotations

import io
import math
import random
import zlib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from PIL import Image

from cors.sim.camera import Camera
from cors.sim.scene import Rect, Scene


@dataclass(frozen=True)
class Look:
    """How a camera image differs from the plain render."""

    light: float = 0.32
    """How much brighter the floor is under a ceiling lamp than between lamps."""
    lamp_spacing: float = 3.6
    """Metres between ceiling lamps."""
    noise: float = 2.5
    """Sensor noise, standard deviation in grey levels."""
    jpeg: int = 80
    """JPEG quality of the camera stream (0: no compression)."""
    bystanders: int = 3
    """People of the place drawn outside the region, at most."""


CEILING = Look()
"""The default look: the image of a ceiling camera."""

PLAIN = Look(light=0.0, noise=0.0, jpeg=0, bystanders=0)
"""The diagram look: even light, no noise, no bystanders."""

BYSTANDER_ROLES: dict[str, tuple[tuple[str, str, str], ...]] = {
    "bed": (
        ("visitor", "walking", "bag"),
        ("nurse", "walking", "clipboard"),
        ("visitor", "standing", "none"),
    ),
    "table": (
        ("customer", "sitting", "none"),
        ("customer", "sitting", "none"),
        ("waiter", "walking", "tray"),
    ),
    "shelf": (
        ("customer", "standing", "basket"),
        ("customer", "walking", "none"),
        ("customer", "standing", "bag"),
    ),
    "desk": (("office_worker", "sitting", "none"), ("office_worker", "walking", "laptop")),
    "seats": (("traveller", "sitting", "none"), ("traveller", "walking", "suitcase")),
    "pallet_rack": (("worker", "walking", "none"),),
}
"""Who is about, by the furniture kind a floor plan has most of: (role, pose, holding)."""


def scene_seed(scene: Scene, *extra: Any) -> int:
    return zlib.crc32(repr((scene.id, scene.size, *extra)).encode())


def light_field(x: np.ndarray, y: np.ndarray, look: Look, seed: int) -> np.ndarray:
    """Brightness factor at floor points: pools of light under a grid of ceiling lamps."""
    if look.light <= 0:
        return np.ones_like(x, dtype=np.float32)
    rng = random.Random(seed)
    s = np.float32(look.lamp_spacing)
    x, y = x.astype(np.float32, copy=False), y.astype(np.float32, copy=False)
    # rng.uniform(0, s) worked out in float32, as the lamp grids have always been drawn.
    ox, oy = s * np.float32(rng.random()), s * np.float32(rng.random())
    # Distance to the nearest lamp of the grid (lamps at ox + i s, oy + j s).
    dx = np.abs(((x - ox) + s / 2) % s - s / 2)
    dy = np.abs(((y - oy) + s / 2) % s - s / 2)
    pool = np.exp((dx * dx + dy * dy) * np.float32(-1 / (2 * (0.3 * s) ** 2)))
    a, b = np.float32(rng.uniform(0, 6.3)), np.float32(rng.uniform(0, 6.3))
    slow = np.float32(0.04) * np.sin(x * np.float32(0.21) + a) * np.cos(y * np.float32(0.17) + b)
    return np.float32(1.0 - look.light * 0.55) + np.float32(look.light) * pool + slow


def sensor(image: Image.Image, look: Look, camera: Camera, seed: int) -> Image.Image:
    """The image as the camera's stream gives it: seeded noise, then JPEG compression."""
    if look.noise <= 0 and look.jpeg <= 0:
        return image
    out = image
    if look.noise > 0:
        key = zlib.crc32(repr((seed, sorted(camera.pose().items()))).encode())
        rng = np.random.default_rng(key)
        arr = np.asarray(image, dtype=np.float32)
        grain = rng.standard_normal(arr.shape[:2], dtype=np.float32) * np.float32(look.noise)
        out = Image.fromarray(np.clip(arr + grain[..., None] + 0.5, 0, 255).astype(np.uint8))
    if look.jpeg > 0:
        buf = io.BytesIO()
        out.save(buf, format="JPEG", quality=look.jpeg, subsampling=2, optimize=False)
        buf.seek(0)
        with Image.open(buf) as jpg:
            out = jpg.convert("RGB")
    return out


def _roles(scene: Scene) -> tuple[tuple[str, str, str], ...]:
    counts: dict[str, int] = {}
    for f in scene.furniture:
        if f.kind in BYSTANDER_ROLES:
            counts[f.kind] = counts.get(f.kind, 0) + 1
    if not counts:
        return (("visitor", "walking", "none"),)
    return BYSTANDER_ROLES[max(counts, key=lambda k: (counts[k], k))]


def _near_segment(p, a, b, r: float) -> bool:
    ax, ay = a
    bx, by = b
    dx, dy = bx - ax, by - ay
    t = max(0.0, min(1.0, ((p[0] - ax) * dx + (p[1] - ay) * dy) / max(dx * dx + dy * dy, 1e-9)))
    return math.dist(p, (ax + t * dx, ay + t * dy)) < r


def bystanders(
    scene: Scene, rect: Rect, cameras: Sequence[Camera], look: Look
) -> list[tuple[Rect, list[Mapping[str, Any]]]]:
    """People of the place outside ``rect``, as ``(small rect, [prop])`` pairs to stage:
    at map places 2.5–9 m from the region, never on a camera's line of sight to it, never in
    furniture; diners sit beside tables, others stand or walk at the places."""
    if look.bystanders <= 0:
        return []
    x0, y0, x1, y1 = rect
    centre = ((x0 + x1) / 2, (y0 + y1) / 2)
    rng = random.Random(scene_seed(scene, rect))
    roles = _roles(scene)
    tables = [f for f in scene.furniture if f.kind == "table"]
    seats: list[tuple[float, float]] = []  # beside tables, for people who sit
    for t in tables:
        tx0, ty0, tx1, ty1 = t.rect
        seats += [(tx0 - 0.35, (ty0 + ty1) / 2), (tx1 + 0.35, (ty0 + ty1) / 2)]
    places = [tuple(p) for p in scene.places.values()]

    def free(p) -> bool:
        gap = math.hypot(max(x0 - p[0], 0, p[0] - x1), max(y0 - p[1], 0, p[1] - y1))
        if not 2.5 <= math.dist(p, centre) <= 9.0 or gap < 1.5:
            return False
        if any(_near_segment(p, (c.x, c.y), centre, 1.2) for c in cameras):
            return False
        for f in scene.furniture:
            fx0, fy0, fx1, fy1 = f.rect
            if (
                f.kind != "door"
                and fx0 - 0.25 < p[0] < fx1 + 0.25
                and fy0 - 0.25 < p[1] < fy1 + 0.25
            ):
                return False
        return 0.3 < p[0] < scene.size[0] - 0.3 and 0.3 < p[1] < scene.size[1] - 0.3

    def pick(spots):
        found = sorted({(round(x, 3), round(y, 3)) for x, y in spots if free((x, y))})
        rng.shuffle(found)
        return found

    free_seats, free_places = pick(seats), pick(places)
    chosen = []
    for k in range(look.bystanders):
        role, pose, holding = roles[k % len(roles)]
        pool = free_seats if pose == "sitting" and free_seats else free_places
        if pool:
            chosen.append(((role, pose, holding), pool.pop()))
    out: list[tuple[Rect, list[Mapping[str, Any]]]] = []
    for (role, pose, holding), (x, y) in chosen:
        if pose == "sitting" and tables:
            near = min(
                tables,
                key=lambda t: math.dist(
                    (x, y), ((t.rect[0] + t.rect[2]) / 2, (t.rect[1] + t.rect[3]) / 2)
                ),
            )
            tx, ty = (near.rect[0] + near.rect[2]) / 2, (near.rect[1] + near.rect[3]) / 2
            facing = math.degrees(math.atan2(ty - y, tx - x)) - 90
        elif pose == "sitting":
            pose, facing = "standing", rng.uniform(0, 360)
        else:
            facing = rng.uniform(0, 360)
        prop: dict[str, Any] = {
            "kind": "person",
            "at": [0.5, 0.5],
            "pose": pose,
            "role": role,
            "holding": holding,
            "rotation": round(facing, 1),
        }
        out.append(((x - 0.5, y - 0.5, x + 0.5, y + 0.5), [prop]))
    return out
