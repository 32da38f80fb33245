"""People props: a person in a pose and role colours, with what they hold; an infant.

People are built from ellipsoids, cylinders and rods so that an overhead camera shows a
head, shoulders, arms and legs; staff wear their role's colours, members of the public
vary by their place in the situation's list.
"""

from __future__ import annotations

import random

import numpy as np

from cors.sim.primitives import (
    NY,
    PZ,
    Box,
    hex_color,
    tilt_matrix,
)
from cors.sim.propframe import Frame, Out, shadow
from cors.sim.scene import Prop
from cors.sim.textures import (
    Canvas,
    blob,
)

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


def draw_person(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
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
        shadow(canvas, f, 0.7, 1.9)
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
        shadow(canvas, f, 0.6 * s, 0.7 * s)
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
        shadow(canvas, f, 0.6 * s, 0.45 * s if not seated else 0.7)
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
    shadow(canvas, f, 0.5, 1.05, 120, ly=0.8)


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
    shadow(canvas, f, 0.4, 0.6, 120)
