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
ELDERLY_HAIR = [(0.86, 0.86, 0.84), (0.95, 0.95, 0.94), (0.75, 0.75, 0.74)]
"""Grey to white hair for an ``age: elderly`` person."""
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
    "cashier": ("#c62828", "#c62828", "#1f2a44", None),
    "office_worker": ("#eef2f7", "#eef2f7", "#2b2f3a", None),
    "traveller": ("#6d7f3a", "#6d7f3a", "#3a3f4a", None),
}
HOLD_FORWARD = ("tray", "phone", "clipboard", "menu", "laptop", "coat")
"""What a person holds in front with the right forearm raised."""


def _person_colors(prop: Prop, role: str):
    rng = random.Random(prop.seed)
    shirt, torso, trousers, hat = ROLES[role]
    if role in ("customer", "visitor"):
        # Members of the public wear their own clothes; staff wear their role's colours.
        palette = CUSTOMER if role == "customer" else VISITOR
        # Stepping by 3 through 7 colours: consecutive people never wear the same.
        shirt = torso = palette[(prop.index * 3) % len(palette)]
        trousers = rng.choice(["#34495e", "#2c3e50", "#5d4037", "#424242"])
    hair = hex_color(hat) if hat else rng.choice(HAIR)
    skin = rng.choice(SKIN)
    if prop.get("age") == "elderly" and not hat:
        hair = ELDERLY_HAIR[prop.seed % len(ELDERLY_HAIR)]
    return hex_color(shirt), hex_color(torso), hex_color(trousers), hair, skin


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
        out.append(f.ell(0, 0.52, 0.13, 0.1, 0.07, 0.08, hair))
        closed = prop.get("eyes", "open") == "closed"
        for side in (-1, 1):  # eyes on the upturned face: shut lines, or open dots
            if closed:
                out.append(f.ell(side * 0.04, 0.46, 0.205, 0.028, 0.006, 0.006, (0.2, 0.12, 0.1)))
            else:
                out.append(f.ell(side * 0.04, 0.46, 0.205, 0.018, 0.014, 0.008, (0.1, 0.1, 0.1)))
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
        head_z = b1 + 0.16 * s
        if prop.get("arms") == "up":  # both arms raised above the head (reaching up)
            for side in (-1, 1):
                hand_up = (side * 0.18 * s, 0.25 * s, b1 + 0.55 * s)
                out.append(f.rod((side * 0.25 * s, 0, b1 - 0.05 * s), hand_up, 0.09 * s, shirt))
                out.append(f.ell(*hand_up, 0.05 * s, 0.05 * s, 0.055 * s, skin))
        elif holding == "phone_call":
            # A phone at the right ear; the left hand pressed flat over the left ear.
            for side in (-1, 1):
                ear = (side * 0.12 * s, 0.02 * s, head_z)
                elbow = (side * 0.36 * s, 0.12 * s, b1 - 0.12 * s)
                out.append(f.rod((side * 0.25 * s, 0, b1 - 0.05 * s), elbow, 0.09 * s, shirt))
                out.append(f.rod(elbow, (side * 0.15 * s, 0.03 * s, head_z - 0.04 * s), 0.08 * s, shirt))
                out.append(f.ell(*ear, 0.05 * s, 0.06 * s, 0.07 * s, skin))
            out.append(
                Box.on_floor(*f.xy(0.1 * s, 0.07 * s), 0.025, 0.08, head_z - 0.08, head_z + 0.08,
                             (0.05, 0.05, 0.06), yaw=f.yaw)
            )
        for side in (-1, 1):
            if prop.get("arms") == "up" or holding == "phone_call":
                break
            if holding in HOLD_FORWARD and side == 1:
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
        if holding in HOLD_FORWARD:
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
    elif holding == "coat":
        # A coat folded over the raised forearm, hanging down on both sides of it.
        coat = hex_color(["#3e2723", "#263238", "#5d4037", "#1a237e", "#4e342e"][int(hx * 100) % 5])
        out.append(f.box(0.18 * s, 0.27 * s, 0.2, 0.34, hz - 0.2, hz + 0.33, coat))
        out.append(f.box(0.18 * s, 0.27 * s, 0.22, 0.06, hz + 0.3, hz + 0.36, shade_c(coat, 0.8)))
    elif holding == "menu":
        # An open menu card held up in front of the face, its cover towards the camera.
        for side in (-1, 1):
            out.append(
                Box(
                    f.p(side * 0.1, 0.32 * s, hz + 0.55),
                    tilt_matrix(f.yaw + side * 25, -20),
                    np.array([0.1, 0.006, 0.15]),
                    hex_color("#7b1e1e"),
                    faces={NY: (0.97, 0.95, 0.9)},
                )
            )
    elif holding == "laptop":
        out.append(f.box(0.1, 0.3 * s, 0.34, 0.24, hz + 0.3, hz + 0.32, (0.3, 0.31, 0.33)))
    elif holding == "suitcase":
        out.append(f.box(hx + 0.25, hy + 0.1, 0.4, 0.24, 0.05, 0.7, hex_color("#37474f")))
        out.append(f.rod((hx + 0.25, hy + 0.1, 0.7), (hx + 0.05, hy + 0.02, hz), 0.025, (0.2, 0.2, 0.2)))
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
    elif pose == "sitting":  # bottom on the floor, legs out in a V, low and small
        for side in (-1, 1):
            out.append(f.rod((side * 0.05, 0.0, 0.045), (side * 0.15, 0.3, 0.045), 0.085, onesie))
            out.append(f.ell(side * 0.16, 0.33, 0.045, 0.04, 0.055, 0.045, (0.97, 0.97, 0.97)))
        out.append(f.ell(0, -0.04, 0.06, 0.14, 0.12, 0.06, onesie))
        out.append(f.ell(0, -0.03, 0.17, 0.11, 0.09, 0.12, onesie))
        out.append(f.ell(0, -0.02, 0.35, 0.085, 0.085, 0.085, skin))
        out.append(f.ell(0, -0.04, 0.39, 0.078, 0.075, 0.055, hair))
        for side in (-1, 1):
            out.append(f.rod((side * 0.11, -0.02, 0.24), (side * 0.06, 0.18, 0.1), 0.05, onesie))
    else:  # crawling: on hands and knees, head forward
        out.append(f.ell(0, 0, 0.24, 0.12, 0.2, 0.1, onesie))
        for lx, ly in ((-0.08, 0.15), (0.08, 0.15), (-0.08, -0.15), (0.08, -0.15)):
            out.append(f.cyl(lx, ly, 0.035, 0.035, 0, 0.22, onesie if ly < 0 else skin))
        out.append(f.ell(0, 0.26, 0.3, 0.085, 0.09, 0.085, skin))
        out.append(f.ell(0, 0.24, 0.35, 0.075, 0.07, 0.05, hair))
    toy = prop.get("toy", "ball")
    if toy == "cups":  # paper cups stacked in a tower beside the child, two more at hand
        for k in range(4):
            out.append(f.cyl(0.26, 0.2, 0.045, 0.045, k * 0.09, k * 0.09 + 0.09, (0.97, 0.97, 0.97), top=(0.85, 0.85, 0.85)))
        for lx, ly in ((0.12, 0.3), (-0.2, 0.25)):
            out.append(f.cyl(lx, ly, 0.045, 0.045, 0, 0.09, (0.97, 0.97, 0.97), top=(0.5, 0.5, 0.5)))
    elif toy == "packet" and pose == "sitting":  # a bright packet held low between the legs
        out.append(f.box(0, 0.21, 0.17, 0.11, 0.06, 0.12, hex_color("#ff9800"), faces={PZ: hex_color("#d32f2f")}))
    elif toy == "packet":  # a bright packet in the child's hands
        out.append(f.box(0.05, 0.2, 0.16, 0.06, 0.18, 0.4, hex_color("#ff9800"), faces={PZ: hex_color("#d32f2f")}))
    elif toy == "none":  # what the child plays with is a prop of its own
        pass
    else:  # a bright toy beside the child, as a parent would leave one
        out.append(f.ell(0.25, 0.25, 0.05, 0.05, 0.05, 0.05, hex_color("#ffcc00")))
        out.append(f.ell(0.3, 0.18, 0.04, 0.04, 0.04, 0.04, hex_color("#e53935")))
    shadow(canvas, f, 0.4, 0.6, 120)


def shade_c(color, factor):
    return tuple(min(1.0, c * factor) for c in color)
