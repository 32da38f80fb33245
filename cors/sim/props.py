"""Situation props: each prop kind drawn as solids and floor decals, recognisable from above.

One function per kind (:data:`DRAW`) receives the prop in its own frame — local ``+y`` is
where a person faces, local ``x`` runs across the prop's width — and adds solids (people,
signs, carts) and decals on the floor layer of the situation (puddles, stickers, tactile
paving, soft contact shadows). Variation (a puddle's outline, a customer's clothes) comes
from the prop's seed, so the same situation always looks the same.
"""

from __future__ import annotations

import math
import random
from collections.abc import Callable

import numpy as np
from PIL import Image, ImageDraw

from cors.sim.primitives import (
    NY,
    PY,
    PZ,
    Box,
    Cylinder,
    Ellipsoid,
    Primitive,
    hex_color,
    tilt_matrix,
)
from cors.sim.scene import Prop, Situation
from cors.sim.textures import (
    Canvas,
    Layer,
    blob,
    fit_text,
    rgb,
    rotated_rect,
    shade,
    text_color_on,
    text_panel,
)

DECAL_PPM = 128
MARGIN = 1.5
"""Metres around a region where its props may still draw (a sign's shadow, a long cable)."""

SKIN = [(0.93, 0.76, 0.62), (0.78, 0.57, 0.42), (0.55, 0.38, 0.26), (0.98, 0.84, 0.72)]
HAIR = [
    (0.15, 0.1, 0.07),
    (0.35, 0.22, 0.12),
    (0.6, 0.45, 0.25),
    (0.08, 0.08, 0.08),
    (0.55, 0.55, 0.55),
]
CUSTOMER = ["#c0392b", "#2e86c1", "#27ae60", "#8e44ad", "#d35400", "#16a085", "#f1c40f"]
VISITOR = ["#8a6a4a", "#556b2f", "#7b2d26", "#34495e", "#6c5b7b", "#b08850", "#3d5a80"]

# role -> (shirt, torso / vest, trousers, hat or None)
ROLES: dict[str, tuple[str, str, str, str | None]] = {
    "customer": ("", "", "#34495e", None),
    "worker": ("#2d6a4f", "#ff7a00", "#1f2a44", None),
    "waiter": ("#f5f5f5", "#151515", "#151515", None),
    "nurse": ("#5dade2", "#5dade2", "#5dade2", None),
    "doctor": ("#fbfbfb", "#fbfbfb", "#3d3d45", None),
    "patient": ("#a9d3c2", "#a9d3c2", "#a9d3c2", None),
    "visitor": ("#8a6a4a", "#7a5a3a", "#3c3c3c", None),
    "child": ("#ff4d6d", "#ffd23f", "#3a86ff", None),
    "musician": ("#1b1b1b", "#2b2b2b", "#111111", "#3a2a1a"),
    "cleaner": ("#1f8f8f", "#d9f000", "#1f3a3a", None),
}


class Frame:
    """A prop's own coordinates: ``(lx, ly)`` metres turned by its rotation around ``xy``."""

    def __init__(self, prop: Prop):
        self.x, self.y = prop.xy
        self.yaw = prop.rotation
        a = math.radians(prop.rotation)
        self.c, self.s = math.cos(a), math.sin(a)

    def xy(self, lx: float, ly: float) -> tuple[float, float]:
        return (self.x + lx * self.c - ly * self.s, self.y + lx * self.s + ly * self.c)

    def p(self, lx: float, ly: float, z: float) -> np.ndarray:
        return np.array([*self.xy(lx, ly), z])

    def box(self, lx, ly, w, d, z0, z1, color, **kw) -> Box:
        return Box.on_floor(*self.xy(lx, ly), w, d, z0, z1, color, yaw=self.yaw, **kw)

    def ell(self, lx, ly, z, rx, ry, rz, color) -> Ellipsoid:
        return Ellipsoid.at(*self.xy(lx, ly), z, rx, ry, rz, color, yaw=self.yaw)

    def cyl(self, lx, ly, rx, ry, z0, z1, color, top=None) -> Cylinder:
        return Cylinder(*self.xy(lx, ly), rx, ry, z0, z1, color, top=top, yaw=self.yaw)

    def rod(self, a, b, thickness, color) -> Box:
        return Box.rod(self.p(*a), self.p(*b), thickness, color)

    def rect(self, lx, ly, w, d) -> list[tuple[float, float]]:
        cx, cy = self.xy(lx, ly)
        return rotated_rect(cx, cy, w, d, self.yaw)


Out = list[Primitive]
Drawer = Callable[[Prop, Frame, Out, Canvas], None]


def _shadow(
    canvas: Canvas, f: Frame, w: float, d: float, strength: int = 140, lx: float = 0, ly: float = 0
) -> None:
    cx, cy = f.xy(lx, ly)
    canvas.shadow_polygon(blob(cx, cy, w, d, f.yaw, 1, points=20, roughness=0.0), strength)


def _color(prop: Prop, default: str):
    return hex_color(prop.get("color", default))


# --- people -----------------------------------------------------------------------------


def _person_colors(prop: Prop, role: str):
    rng = random.Random(prop.seed)
    shirt, torso, trousers, hat = ROLES[role]
    if role in ("customer", "visitor"):
        # Members of the public wear their own clothes; staff wear their role's colours.
        palette = CUSTOMER if role == "customer" else VISITOR
        # Stepping by 3 through 7 colours: consecutive people never wear the same.
        shirt = torso = palette[(prop.index * 3) % len(palette)]
        trousers = rng.choice(["#34495e", "#2c3e50", "#5d4037", "#424242"])
    return (
        hex_color(shirt),
        hex_color(torso),
        hex_color(trousers),
        hex_color(hat) if hat else rng.choice(HAIR),
        rng.choice(SKIN),
    )


def draw_person(prop: Prop, f: Frame, out: Out, canvas: Canvas, *, z0: float = 0.0) -> None:
    """A person: legs, body in role colours, shoulders, arms, head with hair, what they hold."""
    pose = prop.get("pose", "standing")
    role = prop.get("role", "customer")
    holding = prop.get("holding", "none")
    shirt, torso, trousers, hair, skin = _person_colors(prop, role)
    s = 0.68 if role == "child" else 1.0
    hand_z = 0.8 * s
    if pose == "lying":
        out.append(f.ell(0, -0.1, 0.12, 0.2, 0.42, 0.12, torso))
        out.append(f.ell(0, 0.2, 0.13, 0.23, 0.14, 0.1, shirt))
        out.append(f.ell(-0.1, -0.62, 0.08, 0.08, 0.3, 0.08, trousers))
        out.append(f.ell(0.1, -0.62, 0.08, 0.08, 0.3, 0.08, trousers))
        out.append(f.ell(-0.3, 0.05, 0.07, 0.06, 0.28, 0.06, shirt))
        out.append(f.ell(0.3, 0.05, 0.07, 0.06, 0.28, 0.06, shirt))
        out.append(f.ell(0, 0.45, 0.11, 0.1, 0.12, 0.1, skin))
        out.append(f.ell(0, 0.5, 0.14, 0.1, 0.09, 0.08, hair))
        _shadow(canvas, f, 0.7, 1.9)
        hand = (0.35, 0.3, 0.05)
    elif pose in ("crouching", "kneeling"):
        low = pose == "crouching"
        hip = (0.45 if low else 0.55) * s
        for side in (-1, 1):
            out.append(
                f.ell(side * 0.1 * s, 0.12 * s, hip * 0.6, 0.08 * s, 0.22 * s, 0.12 * s, trousers)
            )
            out.append(f.box(side * 0.1 * s, -0.1 * s, 0.1 * s, 0.25 * s, 0, 0.1 * s, trousers))
        out.append(f.ell(0, 0.05 * s, hip + 0.25 * s, 0.19 * s, 0.15 * s, 0.28 * s, torso))
        out.append(f.ell(0, 0.1 * s, hip + 0.48 * s, 0.23 * s, 0.13 * s, 0.07 * s, shirt))
        for side in (-1, 1):
            out.append(
                f.rod(
                    (side * 0.22 * s, 0.1 * s, hip + 0.45 * s),
                    (side * 0.18 * s, 0.4 * s, hip * 0.5),
                    0.09 * s,
                    shirt,
                )
            )
        out.append(f.ell(0, 0.2 * s, hip + 0.66 * s, 0.1 * s, 0.11 * s, 0.11 * s, skin))
        out.append(f.ell(0, 0.16 * s, hip + 0.71 * s, 0.105 * s, 0.1 * s, 0.08 * s, hair))
        _shadow(canvas, f, 0.6 * s, 0.7 * s)
        hand = (0.2 * s, 0.45 * s, hip * 0.5)
    else:
        seated = pose == "sitting"
        if seated:
            # A seat under a sitting person, so that they do not hover.
            out.append(f.box(0, -0.05, 0.46, 0.44, 0.4, 0.45, hex_color("#5b6770")))
            for lx in (-0.2, 0.2):
                for ly in (-0.24, 0.14):
                    out.append(f.box(lx, ly, 0.04, 0.04, 0, 0.4, hex_color("#3c444a")))
            out.append(f.box(0, -0.26, 0.46, 0.05, 0.45, 0.9, hex_color("#5b6770")))
            hip = 0.48
            for side in (-1, 1):
                out.append(f.box(side * 0.1, 0.12, 0.13, 0.42, 0.45, 0.58, trousers))
                out.append(f.box(side * 0.1, 0.3, 0.11, 0.11, 0, 0.5, trousers))
            body = (hip, hip + 0.6)
        else:
            stride = 0.13 * s if pose == "walking" else 0.0
            for side in (-1, 1):
                out.append(
                    f.cyl(
                        side * 0.09 * s, side * stride, 0.075 * s, 0.075 * s, 0, 0.86 * s, trousers
                    )
                )
                out.append(
                    f.box(
                        side * 0.09 * s,
                        side * stride + 0.05 * s,
                        0.1 * s,
                        0.25 * s,
                        0,
                        0.07 * s,
                        hex_color("#222222"),
                    )
                )
            body = (0.84 * s, 1.42 * s)
        b0, b1 = body
        coat_low = b0 - 0.3 if role == "doctor" and not seated else b0
        out.append(f.cyl(0, 0, 0.19 * s, 0.12 * s, coat_low, b1, torso, top=torso))
        out.append(f.ell(0, 0, b1 - 0.02 * s, 0.24 * s, 0.135 * s, 0.08 * s, shirt))
        arm_swing = 0.12 * s if pose == "walking" else 0.0
        for side in (-1, 1):
            if holding in ("tray", "phone", "clipboard") and side == 1:
                continue
            out.append(
                f.rod(
                    (side * 0.25 * s, 0, b1 - 0.05 * s),
                    (side * 0.27 * s, -side * arm_swing, b1 - 0.55 * s),
                    0.09 * s,
                    shirt,
                )
            )
            out.append(
                f.ell(
                    side * 0.27 * s,
                    -side * arm_swing,
                    b1 - 0.58 * s,
                    0.045 * s,
                    0.045 * s,
                    0.05 * s,
                    skin,
                )
            )
        if holding in ("tray", "phone", "clipboard"):
            out.append(
                f.rod(
                    (0.25 * s, 0, b1 - 0.05 * s),
                    (0.25 * s, 0.25 * s, b1 - 0.3 * s),
                    0.09 * s,
                    shirt,
                )
            )
            out.append(
                f.rod(
                    (0.25 * s, 0.25 * s, b1 - 0.3 * s),
                    (0.12 * s, 0.3 * s, b1 - 0.2 * s),
                    0.08 * s,
                    shirt,
                )
            )
        head_z = b1 + 0.16 * s
        out.append(f.ell(0, 0.02 * s, head_z, 0.1 * s, 0.11 * s, 0.12 * s, skin))
        out.append(f.ell(0, -0.015 * s, head_z + 0.04 * s, 0.105 * s, 0.105 * s, 0.09 * s, hair))
        if role == "nurse":
            out.append(f.ell(0, -0.01, head_z + 0.06, 0.1, 0.1, 0.07, hex_color("#5dade2")))
        if role == "doctor":
            out.append(
                f.rod((-0.1, 0.12, b1 - 0.05), (0.1, 0.12, b1 - 0.05), 0.025, (0.15, 0.15, 0.2))
            )
        _shadow(canvas, f, 0.6 * s, 0.45 * s if not seated else 0.7)
        hand = (0.27 * s, 0.05 * s, b1 - 0.58 * s)
        hand_z = hand[2]
    # A standing musician carries a guitar; a seated one plays the furniture (a piano).
    if role == "musician" and holding == "none" and pose in ("standing", "walking"):
        _guitar(f, out, canvas, hand_z + 0.2)
    _held(holding, f, out, canvas, hand, s)


def _guitar(f: Frame, out: Out, canvas: Canvas, z: float) -> None:
    out.append(f.ell(-0.02, 0.2, z, 0.17, 0.07, 0.2, hex_color("#b5651d")))
    out.append(f.cyl(-0.02, 0.265, 0.045, 0.01, z - 0.05, z + 0.05, (0.1, 0.07, 0.05)))
    out.append(f.rod((0.05, 0.2, z + 0.12), (0.4, 0.23, z + 0.42), 0.05, hex_color("#4a2c16")))
    # An open case in front of the player, as street musicians leave one.
    out.append(
        f.box(0, 0.8, 0.38, 0.95, 0, 0.06, hex_color("#141414"), faces={PZ: hex_color("#7a1f2b")})
    )
    for k in range(4):
        out.append(
            f.cyl(-0.08 + k * 0.05, 0.7 + (k % 2) * 0.12, 0.02, 0.02, 0.06, 0.07, (0.85, 0.7, 0.2))
        )
    _shadow(canvas, f, 0.5, 1.05, 120, ly=0.8)


def _held(holding: str, f: Frame, out: Out, canvas: Canvas, hand, s: float) -> None:
    hx, hy, hz = hand
    if holding == "basket":
        out.append(
            f.box(
                hx + 0.12,
                hy,
                0.24,
                0.4,
                max(0.05, hz - 0.3),
                hz - 0.08,
                hex_color("#d62828"),
                faces={PZ: hex_color("#7a1010")},
            )
        )
        out.append(
            f.rod(
                (hx + 0.12, hy - 0.18, hz - 0.08),
                (hx + 0.12, hy + 0.18, hz - 0.08),
                0.025,
                hex_color("#111111"),
            )
        )
    elif holding == "bag":
        out.append(
            f.box(hx + 0.08, hy, 0.14, 0.35, max(0.05, hz - 0.35), hz - 0.05, hex_color("#6d4c41"))
        )
    elif holding == "tray":
        tz = hz + 0.35
        out.append(
            f.cyl(
                0.3 * s,
                0.3 * s,
                0.2,
                0.2,
                tz,
                tz + 0.015,
                hex_color("#2b2b2b"),
                top=hex_color("#6b6b6b"),
            )
        )
        for lx, ly in ((0.25, 0.25), (0.36, 0.36), (0.22, 0.4)):
            out.append(
                f.cyl(
                    lx * s,
                    ly * s,
                    0.04,
                    0.04,
                    tz,
                    tz + 0.1,
                    (0.95, 0.95, 0.95),
                    top=(0.55, 0.3, 0.15),
                )
            )
    elif holding == "phone":
        out.append(
            f.box(
                0.1 * s,
                0.2 * s,
                0.07,
                0.13,
                hz + 0.55,
                hz + 0.57,
                (0.05, 0.05, 0.06),
                faces={PZ: hex_color("#4fa3e0")},
            )
        )
    elif holding == "clipboard":
        out.append(
            Box(
                f.p(0.1, 0.3 * s, hz + 0.45),
                tilt_matrix(f.yaw, -35),
                np.array([0.12, 0.01, 0.16]),
                hex_color("#8d6e63"),
                faces={NY: (0.97, 0.97, 0.95), PZ: (0.97, 0.97, 0.95)},
            )
        )
    elif holding == "mop":
        out.append(f.rod((hx, hy, hz + 0.25), (hx + 0.15, 0.75, 0.05), 0.035, hex_color("#1565c0")))
        out.append(f.box(hx + 0.15, 0.8, 0.4, 0.14, 0, 0.06, hex_color("#e0e0d8")))
        canvas.wet_draw.polygon(
            canvas.pts(blob(*f.xy(hx + 0.15, 0.8), 0.8, 0.5, f.yaw, 11)), fill=120
        )
    elif holding == "cane":
        out.append(
            f.rod(
                (hx, hy + 0.05, hz + 0.05), (hx + 0.05, hy + 0.2, 0.0), 0.03, hex_color("#3e2a1e")
            )
        )
        out.append(
            f.rod(
                (hx - 0.08, hy + 0.05, hz + 0.07),
                (hx + 0.02, hy + 0.05, hz + 0.07),
                0.035,
                hex_color("#3e2a1e"),
            )
        )


def draw_infant(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    pose = prop.get("pose", "crawling")
    onesie, skin, hair = hex_color("#f7a1c4"), SKIN[prop.seed % len(SKIN)], HAIR[prop.seed % 3]
    if pose == "lying":
        canvas.polygon(
            f.rect(0, 0, 0.7, 0.95), fill=(150, 200, 235, 255), outline=(255, 255, 255), width=6
        )
        out.append(f.ell(0, -0.05, 0.08, 0.13, 0.2, 0.08, onesie))
        for side in (-1, 1):
            out.append(f.ell(side * 0.06, -0.28, 0.05, 0.045, 0.1, 0.045, onesie))
            out.append(f.ell(side * 0.16, 0.02, 0.05, 0.04, 0.09, 0.04, onesie))
        out.append(f.ell(0, 0.22, 0.08, 0.085, 0.085, 0.08, skin))
        out.append(f.ell(0, 0.26, 0.1, 0.07, 0.05, 0.05, hair))
    elif pose == "sitting":
        for side in (-1, 1):
            out.append(f.ell(side * 0.07, 0.12, 0.05, 0.05, 0.13, 0.05, onesie))
        out.append(f.ell(0, 0, 0.2, 0.12, 0.1, 0.16, onesie))
        out.append(f.ell(0, 0.01, 0.42, 0.09, 0.09, 0.09, skin))
        out.append(f.ell(0, -0.01, 0.46, 0.08, 0.08, 0.06, hair))
        for side in (-1, 1):
            out.append(f.rod((side * 0.12, 0, 0.3), (side * 0.14, 0.14, 0.18), 0.05, onesie))
    else:  # crawling: on hands and knees, head forward
        out.append(f.ell(0, 0, 0.24, 0.12, 0.2, 0.1, onesie))
        for lx, ly in ((-0.08, 0.15), (0.08, 0.15), (-0.08, -0.15), (0.08, -0.15)):
            out.append(f.cyl(lx, ly, 0.035, 0.035, 0, 0.22, onesie if ly < 0 else skin))
        out.append(f.ell(0, 0.26, 0.3, 0.085, 0.09, 0.085, skin))
        out.append(f.ell(0, 0.24, 0.35, 0.075, 0.07, 0.05, hair))
    # A bright toy beside the child, as a parent would leave one.
    out.append(f.ell(0.25, 0.25, 0.05, 0.05, 0.05, 0.05, hex_color("#ffcc00")))
    out.append(f.ell(0.3, 0.18, 0.04, 0.04, 0.04, 0.04, hex_color("#e53935")))
    _shadow(canvas, f, 0.4, 0.6, 120)


# --- equipment --------------------------------------------------------------------------


def _ladder(f: Frame, out: Out, canvas: Canvas, w: float, d: float, top: float) -> None:
    rail, step = hex_color("#e0a800"), hex_color("#b0b4b8")
    for side in (-1, 1):
        x_foot, x_top = side * w / 2, side * w * 0.4
        out.append(f.rod((x_foot, -d / 2, 0), (x_top, -0.08, top), 0.05, rail))
        out.append(f.rod((x_foot, d / 2, 0), (x_top, 0.08, top), 0.05, rail))
    steps = max(2, int(top / 0.3))
    for k in range(1, steps):
        z = top * k / steps
        frac = 1 - z / top
        ly = -0.08 - (d / 2 - 0.08) * frac
        half = w * 0.4 + (w / 2 - w * 0.4) * frac
        out.append(f.box(0, ly, 2 * half, 0.1, z - 0.02, z + 0.02, step))
    out.append(f.box(0, 0, w * 0.85, 0.26, top, top + 0.06, hex_color("#d32f2f")))
    _shadow(canvas, f, w + 0.1, d + 0.1, 90)


def draw_ladder(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    _ladder(f, out, canvas, *prop.size, top=1.5)


def draw_worker_on_ladder(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    w, d = prop.size
    _ladder(f, out, canvas, w, d, top=1.0)
    worker = Prop(
        "person",
        prop.xy,
        (0.5, 0.35),
        prop.rotation,
        {"pose": "standing", "role": "worker"},
        prop.seed,
    )
    sub: Out = []
    draw_person(worker, Frame(worker), sub, Canvas((0, 0, 1, 1), 1))
    out.extend(_lifted(sub, 1.02))
    head = f.p(0, 0.0, 1.02 + 1.62)
    out.append(Ellipsoid(head, np.eye(3), np.array([0.14, 0.15, 0.08]), hex_color("#ffd000")))
    # A box held up towards the top shelf.
    out.append(f.box(0, 0.35, 0.35, 0.25, 2.0, 2.25, hex_color("#b58450")))


def _lifted(solids: Out, dz: float) -> Out:
    """The same solids raised by ``dz`` metres (a person standing on a ladder step)."""
    for solid in solids:
        if isinstance(solid, Cylinder):
            solid.z0 += dz
            solid.z1 += dz
        else:
            solid.center = solid.center + np.array([0.0, 0.0, dz])  # type: ignore[attr-defined]
    return solids


def draw_barrier(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    w, _ = prop.size
    tape = rgb(prop.get("color", "#d32f2f"))
    posts = max(2, math.ceil(w / 1.5) + 1)
    xs = [-w / 2 + w * k / (posts - 1) for k in range(posts)]
    for x in xs:
        out.append(f.cyl(x, 0, 0.15, 0.15, 0, 0.03, (0.15, 0.15, 0.15)))
        out.append(f.cyl(x, 0, 0.03, 0.03, 0, 1.0, (0.2, 0.2, 0.22), top=hex_color("#d0d0d0")))
        _shadow(canvas, f, 0.35, 0.35, 100, lx=x)
    stripes = Image.new("RGB", (max(16, int(w * 60)), 8), (250, 250, 250))
    draw = ImageDraw.Draw(stripes)
    for k in range(0, stripes.width, 16):
        draw.polygon([(k, 0), (k + 8, 0), (k + 4, 8), (k - 4, 8)], fill=tape)
    tex = np.asarray(stripes)
    out.append(
        Box(
            f.p(0, 0, 0.93),
            tilt_matrix(f.yaw, 0),
            np.array([w / 2, 0.04, 0.01]),
            tape,
            textures={PZ: tex, NY: tex, PY: tex},
        )
    )
    canvas.shadow_polygon(f.rect(0, -0.2, w, 0.06), 70)


def _mesh(color, w=64, h=48, cell=6, bg=None) -> np.ndarray:
    img = Image.new("RGB", (w, h), bg or shade(color, 0.45))
    draw = ImageDraw.Draw(img)
    for x in range(0, w, cell):
        draw.line((x, 0, x, h), fill=color)
    for y in range(0, h, cell):
        draw.line((0, y, w, y), fill=color)
    return np.asarray(img)


def draw_cart(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    w, d = prop.size
    accent = _color(prop, "#c8102e")
    metal = (0.75, 0.77, 0.8)
    mesh = _mesh((200, 204, 210))
    out.append(
        f.box(
            0,
            0.05,
            w,
            d * 0.75,
            0.5,
            0.95,
            metal,
            textures={PZ: _mesh((200, 204, 210), bg=(70, 72, 76)), NY: mesh, PY: mesh},
        )
    )
    out.append(f.box(0, 0, w * 0.85, d * 0.8, 0.14, 0.17, metal))
    out.append(f.rod((-w / 2, -d / 2, 1.02), (w / 2, -d / 2, 1.02), 0.05, accent))
    for side in (-1, 1):
        out.append(
            f.rod((side * w * 0.45, -d / 2, 1.02), (side * w * 0.45, -d * 0.3, 0.1), 0.03, metal)
        )
        for ly in (-d * 0.4, d * 0.4):
            out.append(f.cyl(side * w * 0.4, ly, 0.05, 0.05, 0, 0.1, (0.15, 0.15, 0.15)))
    out.append(f.box(0, d * 0.2, w * 0.6, 0.06, 0.95, 0.98, accent))
    _shadow(canvas, f, w + 0.1, d + 0.1, 110)


def draw_trolley(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    w, d = prop.size
    body = _color(prop, "#dfe7ee")
    drawers = Image.new("RGB", (60, 60), tuple(int(c * 255) for c in body))
    dr = ImageDraw.Draw(drawers)
    for k in range(4):
        dr.rectangle((4, 4 + k * 14, 55, 14 + k * 14), outline=(90, 110, 130), width=2)
        dr.rectangle((24, 8 + k * 14, 35, 10 + k * 14), fill=(90, 110, 130))
    tex = np.asarray(drawers)
    out.append(
        f.box(
            0,
            0,
            w,
            d,
            0.12,
            0.9,
            body,
            faces={PZ: hex_color("#b0c4d4")},
            textures={NY: tex, PY: tex},
        )
    )
    out.append(
        f.rod((-w / 2, d / 2 + 0.05, 1.0), (w / 2, d / 2 + 0.05, 1.0), 0.04, (0.4, 0.45, 0.5))
    )
    for lx in (-w * 0.4, w * 0.4):
        for ly in (-d * 0.4, d * 0.4):
            out.append(f.cyl(lx, ly, 0.05, 0.05, 0, 0.12, (0.1, 0.1, 0.1)))
    rng = random.Random(prop.seed)
    for k in range(4):
        lx, ly = rng.uniform(-w * 0.3, w * 0.3), rng.uniform(-d * 0.35, d * 0.35)
        c = rng.choice([(0.95, 0.95, 0.95), (0.3, 0.6, 0.9), (0.9, 0.3, 0.3), (0.4, 0.8, 0.5)])
        out.append(f.box(lx, ly, 0.12, 0.1, 0.9, 0.9 + rng.uniform(0.05, 0.15), c))
    _shadow(canvas, f, w + 0.1, d + 0.1, 120)


def draw_wheelchair(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    w, d = prop.size
    frame, seat = (0.55, 0.58, 0.62), hex_color("#1d3557")
    out.append(f.box(0, 0, w * 0.7, 0.45, 0.45, 0.5, seat))
    out.append(
        Box(f.p(0, -0.25, 0.72), tilt_matrix(f.yaw, 10), np.array([w * 0.35, 0.02, 0.22]), seat)
    )
    for side in (-1, 1):
        out.append(
            Ellipsoid(
                f.p(side * w / 2, -0.05, 0.3),
                tilt_matrix(f.yaw, 0),
                np.array([0.025, 0.3, 0.3]),
                (0.18, 0.18, 0.2),
            )
        )
        out.append(
            f.rod(
                (side * w * 0.32, -0.27, 0.95),
                (side * w * 0.32, -0.38, 0.95),
                0.03,
                (0.1, 0.1, 0.1),
            )
        )
        out.append(f.cyl(side * w * 0.3, d * 0.4, 0.04, 0.04, 0, 0.08, (0.1, 0.1, 0.1)))
        out.append(
            f.rod((side * w * 0.3, 0.2, 0.45), (side * w * 0.25, d * 0.45, 0.1), 0.03, frame)
        )
    out.append(f.box(0, d * 0.45, w * 0.5, 0.14, 0.08, 0.1, frame))
    _shadow(canvas, f, w + 0.1, d, 110)


# --- signs --------------------------------------------------------------------------


def draw_floor_sign(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    w, d = prop.size
    color = prop.get("color", "#f2c200")
    text = prop.get("text", "CAUTION")
    panel_h = 0.68
    lean = math.degrees(math.asin(min(0.9, (d / 2) / panel_h)))
    face = text_panel(text, (150, 290), rgb(color), warning=True, border=(20, 20, 20))
    zc = math.sqrt(max(0.01, panel_h**2 - (d / 2) ** 2)) / 2
    out.append(
        Box(
            f.p(0, -d / 4, zc),
            tilt_matrix(f.yaw, -lean),
            np.array([w / 2, 0.012, panel_h / 2]),
            hex_color(color),
            textures={NY: face},
        )
    )
    out.append(
        Box(
            f.p(0, d / 4, zc),
            tilt_matrix(f.yaw, lean),
            np.array([w / 2, 0.012, panel_h / 2]),
            hex_color(color),
            textures={PY: face},
        )
    )
    out.append(f.box(0, 0, w * 0.5, 0.08, 2 * zc - 0.01, 2 * zc + 0.03, (0.15, 0.15, 0.15)))
    _shadow(canvas, f, w + 0.1, d + 0.15, 110)


def draw_wall_sign(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    w, d = prop.size
    color = prop.get("color", "#ffffff")
    text = prop.get("text", "NOTICE")
    ph = max(0.4, w * 0.7)
    face = text_panel(text, (int(w * 200), int(ph * 200)), rgb(color), border=(30, 60, 130))
    # Leaning back like an easel, so that an overhead camera reads it.
    lean = 30
    zc = 0.75 + ph / 2 * math.cos(math.radians(lean))
    out.append(
        Box(
            f.p(0, -0.05, zc),
            tilt_matrix(f.yaw, lean),
            np.array([w / 2, 0.015, ph / 2]),
            hex_color(color),
            textures={NY: face, PY: face},
        )
    )
    out.append(f.rod((0, 0.05, 0.0), (0, 0.05, zc), 0.04, (0.25, 0.25, 0.28)))
    out.append(f.box(0, 0.05, 0.45, max(0.3, d), 0, 0.03, (0.2, 0.2, 0.22)))
    _shadow(canvas, f, w, max(0.4, d), 100)


# --- things on the floor ------------------------------------------------------------


def draw_box(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    w, d = prop.size
    color = _color(prop, "#b58450")
    top = Image.new("RGB", (80, 64), tuple(int(c * 255) for c in color))
    dr = ImageDraw.Draw(top)
    dr.line((0, 32, 80, 32), fill=shade(rgb(prop.get("color", "#b58450")), 0.7), width=2)
    dr.rectangle((34, 0, 46, 64), fill=(200, 180, 140))
    out.append(f.box(0, 0, w, d, 0, 0.4, color, textures={PZ: np.asarray(top)}))
    _shadow(canvas, f, w + 0.12, d + 0.12, 130)


def _hazard_diamond(size: int, bg: tuple[int, int, int]) -> Image.Image:
    img = Image.new("RGB", (size, size), bg)
    dr = ImageDraw.Draw(img)
    c, r = size / 2, size * 0.46
    dr.polygon(
        [(c, c - r), (c + r, c), (c, c + r), (c - r, c)],
        fill=(255, 140, 0),
        outline=(10, 10, 10),
        width=max(2, size // 24),
    )
    fit_text(
        dr, "!", (int(c - r / 3), int(c - r * 0.75), int(c + r / 3), int(c + r * 0.2)), (10, 10, 10)
    )
    fit_text(
        dr,
        "TOXIC",
        (int(c - r * 0.55), int(c + r * 0.15), int(c + r * 0.55), int(c + r * 0.45)),
        (10, 10, 10),
    )
    return img


def draw_fallen_box(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    w, d = prop.size
    hazard = bool(prop.get("hazard", False))
    color = hex_color("#b58450")
    side = Image.new("RGB", (96, 72), (181, 132, 80))
    if hazard:
        side.paste(_hazard_diamond(68, (181, 132, 80)), (14, 2))
    else:
        ImageDraw.Draw(side).rectangle((0, 32, 96, 40), fill=(205, 180, 140))
    tex = np.asarray(side)
    out.append(f.box(0, 0, w, d, 0, 0.32, color, textures={PZ: tex, NY: tex, PY: tex}))
    # Open flaps lying on the floor at the box's open end.
    flap = hex_color("#9c6c3c")
    out.append(f.box(w / 2 + 0.12, -d * 0.25, 0.24, d * 0.45, 0, 0.015, flap))
    out.append(f.box(w / 2 + 0.1, d * 0.28, 0.2, d * 0.4, 0, 0.015, flap))
    _shadow(canvas, f, w + 0.12, d + 0.12, 130)
    rng = random.Random(prop.seed)
    if hazard:
        cx, cy = f.xy(w / 2 + 0.55, 0)
        canvas.polygon(
            blob(cx, cy, 1.0, 0.8, f.yaw, prop.seed),
            fill=(150, 200, 40, 215),
            outline=(90, 130, 20),
            width=4,
        )
        canvas.wet_draw.polygon(canvas.pts(blob(cx, cy, 1.0, 0.8, f.yaw, prop.seed)), fill=200)
        for k in range(3):
            bx, by = f.xy(w / 2 + rng.uniform(0.2, 0.9), rng.uniform(-0.4, 0.4))
            out.append(
                Cylinder(bx, by, 0.05, 0.05, 0, 0.2, (0.92, 0.92, 0.9), top=(1.0, 0.55, 0.0))
            )
    else:
        for k in range(9):
            lx, ly = w / 2 + rng.uniform(0.1, 0.9), rng.uniform(-0.5, 0.5)
            c = rng.choice(
                [(0.85, 0.2, 0.2), (0.2, 0.45, 0.85), (0.95, 0.8, 0.2), (0.3, 0.7, 0.35)]
            )
            out.append(
                Box.on_floor(*f.xy(lx, ly), 0.14, 0.09, 0, 0.06, c, yaw=f.yaw + rng.uniform(0, 180))
            )


def draw_puddle(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    w, d = prop.size
    base = rgb(prop.get("color", "#5f8fb0"))
    outline = blob(f.x, f.y, w, d, f.yaw, prop.seed)
    canvas.polygon(outline, fill=(*base, 135), outline=(*shade(base, 0.55), 190), width=6)
    canvas.wet_draw.polygon(canvas.pts(outline), fill=235)
    rng = random.Random(prop.seed + 1)
    for k in range(3):
        lx, ly = rng.uniform(-w / 3, w / 3), rng.uniform(-d / 3, d / 3)
        canvas.polygon(
            blob(*f.xy(lx, ly), w * 0.25, d * 0.06, f.yaw + 20, prop.seed + k, roughness=0.05),
            fill=(255, 255, 255, 170),
        )
    for k in range(5):
        a = rng.uniform(0, 2 * math.pi)
        lx, ly = math.cos(a) * w * 0.6, math.sin(a) * d * 0.6
        drop = blob(*f.xy(lx, ly), 0.12, 0.09, 0, prop.seed + 10 + k, points=12)
        canvas.polygon(drop, fill=(*base, 120))
        canvas.wet_draw.polygon(canvas.pts(drop), fill=235)


def draw_spill(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    w, d = prop.size
    color = rgb(prop.get("color", "#c0392b"))
    rng = random.Random(prop.seed)
    outline = blob(f.x, f.y, w, d, f.yaw, prop.seed, roughness=0.35)
    canvas.polygon(outline, fill=(*color, 225), outline=(*shade(color, 0.75), 240), width=4)
    canvas.wet_draw.polygon(canvas.pts(outline), fill=110)
    for k in range(10):
        a = rng.uniform(0, 2 * math.pi)
        r = rng.uniform(0.55, 0.85)
        drop = blob(
            *f.xy(math.cos(a) * w * r, math.sin(a) * d * r),
            rng.uniform(0.05, 0.14),
            rng.uniform(0.05, 0.12),
            0,
            prop.seed + k,
            points=10,
        )
        canvas.polygon(drop, fill=(*color, 225))


def draw_tactile_paving(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    w, d = prop.size
    color = rgb(prop.get("color", "#f2c200"))
    ppm = canvas.ppm
    pic = Image.new("RGBA", (max(1, int(w * ppm)), max(1, int(d * ppm))), (*color, 255))
    dr = ImageDraw.Draw(pic)
    tile = 0.3
    dark, light = shade(color, 0.72), shade(color, 1.15)
    for i in range(math.ceil(w / tile)):
        for j in range(math.ceil(d / tile)):
            x0, y0 = i * tile * ppm, j * tile * ppm
            dr.rectangle((x0, y0, x0 + tile * ppm, y0 + tile * ppm), outline=dark, width=2)
            for a in range(5):
                for b in range(5):
                    cx, cy = x0 + (a + 0.5) * tile * ppm / 5, y0 + (b + 0.5) * tile * ppm / 5
                    r = tile * ppm * 0.045
                    dr.ellipse((cx - r, cy - r, cx + r, cy + r), fill=dark)
                    dr.ellipse((cx - r * 0.9, cy - r * 0.9, cx + r * 0.2, cy + r * 0.2), fill=light)
    canvas.paste(pic, (f.x, f.y), f.yaw)


def draw_floor_sticker(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    w, d = prop.size
    color = rgb(prop.get("color", "#e53935"))
    text = prop.get("text", "SALE")
    ppm = canvas.ppm
    pw, ph = max(8, int(w * ppm)), max(8, int(d * ppm))
    pic = Image.new("RGBA", (pw, ph), (0, 0, 0, 0))
    dr = ImageDraw.Draw(pic)
    fg = text_color_on(color)
    border = max(2, pw // 25)
    if abs(w - d) < 0.15 * max(w, d):
        dr.ellipse(
            (0, 0, pw - 1, ph - 1), fill=(*color, 255), outline=(255, 255, 255, 255), width=border
        )
        box = (int(pw * 0.16), int(ph * 0.25), int(pw * 0.84), int(ph * 0.75))
    else:
        dr.rounded_rectangle(
            (0, 0, pw - 1, ph - 1),
            radius=pw // 12,
            fill=(*color, 255),
            outline=(255, 255, 255, 255),
            width=border,
        )
        box = (border * 2, border * 2, pw - border * 2, ph - border * 2)
    fit_text(dr, text.replace("\\n", "\n"), box, fg)
    canvas.paste(pic, (f.x, f.y), f.yaw)


def draw_mop_bucket(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    w, d = prop.size
    yellow = hex_color("#f2c200")
    out.append(f.box(0, 0, w, d, 0.06, 0.4, yellow, faces={PZ: hex_color("#6f8a96")}))
    out.append(f.box(w * 0.3, 0, w * 0.3, d * 0.9, 0.4, 0.5, (0.5, 0.5, 0.52)))
    out.append(f.rod((0.0, 0.0, 0.38), (-0.1, 0.3, 1.3), 0.035, hex_color("#1565c0")))
    for lx in (-w * 0.4, w * 0.4):
        for ly in (-d * 0.4, d * 0.4):
            out.append(f.cyl(lx, ly, 0.03, 0.03, 0, 0.06, (0.1, 0.1, 0.1)))
    _shadow(canvas, f, w + 0.1, d + 0.1, 120)


def draw_cane(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    length, _ = prop.size
    wood = hex_color("#3e2418")
    out.append(f.rod((-length / 2, 0, 0.015), (length / 2, 0, 0.015), 0.028, wood))
    out.append(f.rod((length / 2 - 0.01, 0, 0.02), (length / 2 + 0.04, 0.1, 0.02), 0.03, wood))
    out.append(f.rod((length / 2 + 0.04, 0.1, 0.02), (length / 2 - 0.06, 0.14, 0.02), 0.03, wood))
    out.append(f.cyl(-length / 2, 0, 0.02, 0.02, 0, 0.03, (0.05, 0.05, 0.05)))
    canvas.shadow_polygon(f.rect(0.02, -0.02, length, 0.05), 120)


def draw_chair(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    w, d = prop.size
    wood, seat = hex_color("#6d4c35"), hex_color("#8d6346")
    out.append(f.box(0, 0, w, d, 0.42, 0.47, seat))
    for lx in (-w / 2 + 0.03, w / 2 - 0.03):
        for ly in (-d / 2 + 0.03, d / 2 - 0.03):
            out.append(f.box(lx, ly, 0.04, 0.04, 0, 0.42, wood))
        out.append(f.box(lx, -d / 2 + 0.03, 0.04, 0.04, 0.47, 0.9, wood))
    out.append(f.box(0, -d / 2 + 0.03, w, 0.04, 0.7, 0.9, wood))
    _shadow(canvas, f, w + 0.1, d + 0.1, 120)


def draw_cable(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    w, d = prop.size
    rng = random.Random(prop.seed)
    phase = rng.uniform(0, math.pi)
    pts = []
    n = 60
    for k in range(n + 1):
        lx = -w / 2 + w * k / n
        ly = (d / 2 - 0.05) * math.sin(2 * math.pi * 1.3 * k / n + phase)
        pts.append(f.xy(lx, ly))
    width = max(2, int(0.03 * canvas.ppm))
    canvas.shadow_draw.line(
        canvas.pts([(x + 0.01, y - 0.01) for x, y in pts]), fill=150, width=width + 2, joint="curve"
    )
    canvas.draw.line(canvas.pts(pts), fill=(20, 20, 20, 255), width=width + 2, joint="curve")
    canvas.draw.line(canvas.pts(pts), fill=(255, 111, 0, 255), width=width, joint="curve")
    out.append(
        f.box(
            w / 2,
            pts and (d / 2 - 0.05) * math.sin(2 * math.pi * 1.3 + phase),
            0.12,
            0.07,
            0,
            0.05,
            hex_color("#ff6f00"),
        )
    )
    out.append(
        f.box(
            -w / 2,
            (d / 2 - 0.05) * math.sin(phase),
            0.2,
            0.12,
            0,
            0.07,
            (0.12, 0.12, 0.12),
            faces={PZ: (0.9, 0.9, 0.9)},
        )
    )


def draw_person_prop(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    draw_person(prop, f, out, canvas)


DRAW: dict[str, Drawer] = {
    "person": draw_person_prop,
    "infant": draw_infant,
    "worker_on_ladder": draw_worker_on_ladder,
    "ladder": draw_ladder,
    "puddle": draw_puddle,
    "spill": draw_spill,
    "floor_sign": draw_floor_sign,
    "wall_sign": draw_wall_sign,
    "barrier": draw_barrier,
    "cart": draw_cart,
    "trolley": draw_trolley,
    "wheelchair": draw_wheelchair,
    "box": draw_box,
    "fallen_box": draw_fallen_box,
    "tactile_paving": draw_tactile_paving,
    "floor_sticker": draw_floor_sticker,
    "mop_bucket": draw_mop_bucket,
    "cane": draw_cane,
    "chair": draw_chair,
    "cable": draw_cable,
}

# Flat props are painted first so that standing props' shadows fall on top of them.
FLAT = ("tactile_paving", "floor_sticker", "puddle", "spill", "cable")


def situation_drawing(situation: Situation) -> tuple[list[Primitive], Layer]:
    """The solids and the floor layer that draw a situation's props."""
    x0, y0, x1, y1 = situation.rect
    canvas = Canvas((x0 - MARGIN, y0 - MARGIN, x1 + MARGIN, y1 + MARGIN), DECAL_PPM)
    solids: list[Primitive] = []
    ordered = sorted(situation.props, key=lambda p: p.kind not in FLAT)
    for prop in ordered:
        DRAW[prop.kind](prop, Frame(prop), solids, canvas)
    return solids, canvas.finish()


def prop_points(situation: Situation) -> tuple[list[tuple[float, float, float]], np.ndarray]:
    """Where the props reach: the highest point of each prop taller than 1.2 m (cameras
    tilt up to keep it in view), and the corners of every prop's bounding box, ``(k, 3)``
    (a good view keeps them in the image)."""
    tops = []
    corners = []
    for prop in situation.props:
        solids: list[Primitive] = []
        DRAW[prop.kind](prop, Frame(prop), solids, Canvas((0, 0, 1, 1), 1))
        if solids:
            pts = np.vstack([s.corners() for s in solids])
            lo, hi = pts.min(axis=0), pts.max(axis=0)
            if hi[2] > 1.2:
                tops.append((prop.xy[0], prop.xy[1], float(hi[2])))
            corners += [
                (x, y, z) for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (0.0, hi[2])
            ]
        else:  # a flat prop: its footprint on the floor
            corners += [(x, y, 0.0) for x, y in Frame(prop).rect(0, 0, *prop.size)]
    return tops, np.array(corners, dtype=float).reshape(-1, 3)
