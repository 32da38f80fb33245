"""People props: a person in a pose and role colours, with what they hold; an infant.

People are built from ellipsoids, cylinders and rods so that an overhead camera shows a
head, shoulders, arms and legs; staff wear their role's colours, members of the public
vary by their place in the situation's list.
"""

from __future__ import annotations

import math
import random

import numpy as np
from PIL import Image, ImageDraw

from cors.sim.primitives import (
    NY,
    PX,
    PY,
    PZ,
    Box,
    Color,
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
# A customer in the cashier's red was read blind as the cashier: the public's first colour is
# raspberry, not red.
CUSTOMER = ["#c2185b", "#2e86c1", "#27ae60", "#8e44ad", "#d35400", "#16a085", "#f1c40f"]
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
    "cashier": ("#f5f5f5", "#c62828", "#1f2a44", None),
    "office_worker": ("#eef2f7", "#eef2f7", "#2b2f3a", None),
    "traveller": ("#6d7f3a", "#6d7f3a", "#3a3f4a", None),
    # An airline's gate agent: a navy suit over a white shirt, a red neckerchief, a navy cap.
    "gate_agent": ("#1c2f5a", "#1c2f5a", "#1c2f5a", "#1c2f5a"),
    # Security staff: black from head to foot, a white SECURITY band on the back and chest.
    "security": ("#1b1d21", "#101113", "#101113", "#101113"),
}
HOLD_FORWARD = ("tray", "phone", "clipboard", "menu", "laptop")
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
    """A person: legs, body in role colours, shoulders, arms, head with hair, what they hold;
    lying on a row of seats (``on_seat``, :mod:`cors.sim.fitting`), raised onto its pads."""
    if prop.get("pose") == "lying" and prop.get("on_seat"):
        own: Out = []
        _draw_person(prop, f, own, canvas)
        for solid in own:  # raised as a whole (cors.sim.things.lifted does the same)
            solid.lift(prop.get("on_seat"))
        out.extend(own)
        return
    _draw_person(prop, f, out, canvas)


def _draw_person(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    pose = prop.get("pose", "standing")
    role = prop.get("role", "customer")
    holding = prop.get("holding", "none")
    shirt, torso, trousers, hair, skin = _person_colors(prop, role)
    s = 0.68 if role == "child" else 1.0
    hand_z = 0.8 * s
    if pose == "lying":
        hand = _lying(prop, f, out, canvas, shirt, torso, trousers, hair, skin)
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
        # The head bent forward over the hands, its face towards the floor in front.
        _face(_turned(f, 0, 0.18 * s, 0), out, hip + 0.67 * s, s, skin, hair, "smile")
        shadow(canvas, f, 0.6 * s, 0.7 * s)
        hand = (0.2 * s, 0.45 * s, hip * 0.5)
    else:
        seated = pose == "sitting"
        if seated:
            if not prop.get("on_seat"):  # on a row of seats (cors.sim.fitting) it sits there
                _chair(f, out)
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
        _upper_body(
            prop, f, out, role, holding, pose, seated, b0, b1, s, (shirt, torso, skin, hair)
        )
        shadow(canvas, f, 0.6 * s, 0.45 * s if not seated else 0.7)
        hand = (0.27 * s, 0.05 * s, b1 - 0.58 * s)
        hand_z = hand[2]
        if holding in ("menu", "packing", "phone_call"):
            hand = (0.0, 0.0, b1)  # both hands are drawn with what they hold
    # A standing musician carries a guitar; a seated one plays the furniture (a piano).
    if role == "musician" and holding == "none" and pose in ("standing", "walking"):
        _guitar(f, out, canvas, hand_z + 0.2)
    _held(holding, f, out, canvas, hand, s)


def _lying(
    prop: Prop,
    f: Frame,
    out: Out,
    canvas: Canvas,
    shirt: Color,
    torso: Color,
    trousers: Color,
    hair: Color,
    skin: Color,
) -> tuple[float, float, float]:
    """A person lying on their back; returns where the right hand is."""
    out.append(f.ell(0, -0.1, 0.12, 0.2, 0.42, 0.12, torso))
    out.append(f.ell(0, 0.2, 0.13, 0.23, 0.14, 0.1, shirt))
    out.append(f.ell(-0.1, -0.62, 0.08, 0.08, 0.3, 0.08, trousers))
    out.append(f.ell(0.1, -0.62, 0.08, 0.08, 0.3, 0.08, trousers))
    out.append(f.ell(-0.3, 0.05, 0.07, 0.06, 0.28, 0.06, shirt))
    out.append(f.ell(0.3, 0.05, 0.07, 0.06, 0.28, 0.06, shirt))
    # The head on the pillow, face up, drawn 1.25x so that a ceiling camera reads the eyes:
    # shut, a dark curved lash line with a lid over it; open, a white eye and a dark iris.
    out.append(f.ell(0, 0.47, 0.12, 0.125, 0.15, 0.12, skin))
    out.append(f.ell(0, 0.56, 0.13, 0.15, 0.09, 0.1, hair))
    out.append(f.ell(0, 0.4, 0.235, 0.02, 0.03, 0.02, shade_c(skin, 0.9)))  # the nose
    out.append(f.ell(0, 0.34, 0.225, 0.035, 0.012, 0.008, MOUTH))
    closed = prop.get("eyes", "open") == "closed"
    for side in (-1, 1):
        if closed:
            out.append(f.ell(side * 0.052, 0.47, 0.225, 0.038, 0.02, 0.01, shade_c(skin, 0.85)))
            out.append(f.ell(side * 0.052, 0.462, 0.232, 0.036, 0.007, 0.006, (0.15, 0.08, 0.06)))
        else:
            out.append(f.ell(side * 0.052, 0.47, 0.226, 0.032, 0.02, 0.01, (0.97, 0.97, 0.97)))
            out.append(f.ell(side * 0.052, 0.47, 0.233, 0.015, 0.015, 0.008, (0.1, 0.1, 0.1)))
    shadow(canvas, f, 0.7, 1.9)
    return (0.35, 0.3, 0.05)  # the right hand


def _chair(f: Frame, out: Out) -> None:
    """A seat under a sitting person, so that they do not hover."""
    out.append(f.box(0, -0.05, 0.46, 0.44, 0.4, 0.45, hex_color("#5b6770")))
    for lx in (-0.2, 0.2):
        for ly in (-0.24, 0.14):
            out.append(f.box(lx, ly, 0.04, 0.04, 0, 0.4, hex_color("#3c444a")))
    out.append(f.box(0, -0.26, 0.46, 0.05, 0.45, 0.9, hex_color("#5b6770")))


COATS = ["#3e2723", "#263238", "#4e342e", "#1a237e", "#37474f", "#5d4037", "#212121"]
"""Long coats worn over one's clothes (``coat: true``), dark as winter coats are."""
LOOK = {"ahead": 0.0, "left": 60.0, "right": -60.0}
"""Head yaw relative to the body: a person looking around turns the head, not the feet."""
MOUTH = (0.45, 0.1, 0.1)
EYE = (0.08, 0.06, 0.05)


def _turned(f: Frame, lx: float, ly: float, dyaw: float) -> Frame:
    """A frame at ``(lx, ly)`` of ``f`` turned by ``dyaw`` degrees (a head that looks aside)."""
    return Frame(Prop("person", f.xy(lx, ly), (0.5, 0.35), f.yaw + dyaw))


def _arm(
    f: Frame,
    out: Out,
    shoulder,
    elbow,
    hand: tuple[float, float, float],
    color,
    skin,
    s: float,
    palm: bool = False,
) -> None:
    out.append(f.rod(shoulder, elbow, 0.09 * s, color))
    out.append(f.rod(elbow, hand, 0.08 * s, color))
    if palm:  # an open hand, flat and a little larger than a fist, as a speaker shows it
        out.append(f.ell(*hand, 0.07 * s, 0.035 * s, 0.075 * s, skin))
    else:
        out.append(f.ell(*hand, 0.05 * s, 0.05 * s, 0.055 * s, skin))


def _face(h: Frame, out: Out, z: float, s: float, skin, hair, mouth: str) -> None:
    """Head, hair over the crown and the back, and a face on the front: eyes, nose, mouth
    (``smile`` or ``open`` for laughing). Features are drawn about 1.4x life size so that the
    side a person faces reads at a few pixels a head."""
    out.append(h.ell(0, 0.02 * s, z, 0.1 * s, 0.11 * s, 0.12 * s, skin))
    out.append(h.ell(0, -0.015 * s, z + 0.04 * s, 0.105 * s, 0.105 * s, 0.09 * s, hair))
    out.append(h.ell(0, -0.06 * s, z - 0.02 * s, 0.095 * s, 0.07 * s, 0.09 * s, hair))  # the back
    for side in (-1, 1):
        out.append(
            h.ell(side * 0.04 * s, 0.105 * s, z + 0.02 * s, 0.022 * s, 0.012 * s, 0.02 * s, EYE)
        )
        out.append(
            h.ell(side * 0.045 * s, 0.1 * s, z + 0.055 * s, 0.03 * s, 0.012 * s, 0.008 * s, hair)
        )
    out.append(
        h.ell(0, 0.125 * s, z - 0.01 * s, 0.018 * s, 0.025 * s, 0.028 * s, shade_c(skin, 0.92))
    )
    if mouth == "open":
        out.append(
            h.ell(0, 0.1 * s, z - 0.06 * s, 0.04 * s, 0.014 * s, 0.028 * s, (0.3, 0.05, 0.05))
        )
    else:
        out.append(h.ell(0, 0.102 * s, z - 0.058 * s, 0.042 * s, 0.012 * s, 0.012 * s, MOUTH))


def _upper_body(prop, f: Frame, out: Out, role, holding, pose, seated, b0, b1, s, colors) -> None:
    """Body, arms, head and what both hands hold, for a standing, walking or sitting person."""
    shirt, torso, skin, hair = colors
    sleeve = _clothes(prop, f, out, role, seated, b0, b1, s, shirt, torso, skin)
    _uniform(f, out, role, b1, s)
    gesture = prop.get("gesture", "none")
    look = LOOK[prop.get("look", "ahead")]
    arm_swing = 0.12 * s if pose == "walking" else 0.0
    head_z = b1 + 0.16 * s
    sh = {side: (side * 0.25 * s, 0, b1 - 0.05 * s) for side in (-1, 1)}
    hang = {
        side: (
            (side * 0.27 * s, -side * arm_swing * 0.5, b1 - 0.3 * s),
            (side * 0.27 * s, -side * arm_swing, b1 - 0.58 * s),
        )
        for side in (-1, 1)
    }
    arms: dict[int, tuple] = {}
    palm = {-1: False, 1: False}
    arms_key = prop.get("arms")
    if arms_key == "up":  # both arms raised above the head (reaching up)
        for side in (-1, 1):
            hand_up = (side * 0.18 * s, 0.25 * s, b1 + 0.55 * s)
            arms[side] = ((side * 0.22 * s, 0.12 * s, b1 + 0.25 * s), hand_up)
    elif arms_key == "forward_up":  # both arms forward and up, placing something on a high shelf
        for side in (-1, 1):
            arms[side] = (
                (side * 0.24 * s, 0.26 * s, b1 + 0.1 * s),
                (side * 0.17 * s, 0.6 * s, b1 + 0.3 * s),
            )
    elif holding == "phone_call":
        # A phone at the right ear, the elbow up; the left hand pressed flat over the left ear.
        for side in (-1, 1):
            arms[side] = (
                (side * 0.4 * s, 0.06 * s, b1 + 0.04 * s),
                (side * 0.13 * s, 0.03 * s, head_z),
            )
        arms[-1] = ((-0.42 * s, 0.02 * s, b1 + 0.1 * s), (-0.14 * s, 0.0, head_z - 0.07 * s))
        _phone_call_hands(f, out, s, head_z, skin)
    elif holding == "menu":
        up = b1 + 0.12 * s
        for side in (-1, 1):
            arms[side] = (
                (side * 0.26 * s, 0.18 * s, b1 - 0.32 * s),
                (side * 0.17 * s, 0.36 * s, up - 0.06 * s),
            )
        _menu(f, out, up, s)
    elif holding == "packing":
        for side in (-1, 1):
            arms[side] = (
                (side * 0.27 * s, 0.16 * s, b1 - 0.35 * s),
                (side * 0.09 * s, 0.42 * s, 0.98),
            )
        _grocery(f, out, 0.45 * s, 0.98, prop.seed)
    elif holding == "coat":
        # The right forearm bent across the waist, close to the body, a coat folded over it.
        arms[1] = ((0.25 * s, 0.0, b1 - 0.33 * s), (0.02 * s, 0.19 * s, b1 - 0.36 * s))
    elif holding in HOLD_FORWARD:
        arms[1] = ((0.25 * s, 0.25 * s, b1 - 0.3 * s), (0.12 * s, 0.3 * s, b1 - 0.2 * s))
    elif role == "musician" and seated:  # hands forward on the keys in front of the player
        for side in (-1, 1):
            arms[side] = ((side * 0.26 * s, 0.2 * s, b1 - 0.33 * s), (side * 0.2 * s, 0.5 * s, 0.8))
    if -1 not in arms:
        _gesture_arm(f, out, gesture, arms, palm, b1, s, prop.seed)
    for side in (-1, 1):
        elbow, hand = arms.get(side, hang[side])
        _arm(f, out, sh[side], elbow, hand, sleeve, skin, s, palm[side])
    # The head: turned by ``look``, leaning aside when talking, tipped back when laughing.
    lean = {"talking": 0.03, "laughing": -0.03}.get(gesture, 0.0) * s
    back = -0.03 * s if gesture == "laughing" else 0.0
    h = _turned(f, lean, back, look)
    _face(h, out, head_z, s, skin, hair, "open" if gesture in ("laughing", "talking") else "smile")
    _headwear(f, h, out, role, b1, head_z, s)


def _clothes(
    prop, f: Frame, out: Out, role, seated, b0, b1, s, shirt: Color, torso: Color, skin: Color
) -> Color:
    """The torso's clothes (a long coat when ``coat`` is set); returns the sleeves' colour."""
    if prop.get("coat", False):
        # A long coat over the clothes: below the hips, a collar, the shirt at the neck.
        coat = hex_color(COATS[(prop.index * 3 + prop.seed) % len(COATS)])
        low = b0 - (0.12 if seated else 0.42) * s
        out.append(f.cyl(0, 0, 0.215 * s, 0.145 * s, low, b1, coat, top=coat))
        out.append(f.box(0, 0.14 * s, 0.09 * s, 0.02 * s, b1 - 0.3 * s, b1 - 0.01 * s, shirt))
        for side in (-1, 1):  # the lapels of the collar, standing up at the neck
            out.append(
                f.rod(
                    (side * 0.05 * s, 0.13 * s, b1 - 0.28 * s),
                    (side * 0.11 * s, 0.1 * s, b1 + 0.06 * s),
                    0.05 * s,
                    shade_c(coat, 0.75),
                )
            )
        out.append(f.ell(0, 0, b1 - 0.02 * s, 0.25 * s, 0.145 * s, 0.085 * s, coat))
        return coat
    coat_low = b0 - 0.3 if role == "doctor" and not seated else b0
    out.append(f.cyl(0, 0, 0.19 * s, 0.12 * s, coat_low, b1, torso, top=torso))
    out.append(f.ell(0, 0, b1 - 0.02 * s, 0.24 * s, 0.135 * s, 0.08 * s, shirt))
    # The front of the clothes: a darker placket and the neck, so front and back differ.
    out.append(
        f.box(0, 0.115 * s, 0.035 * s, 0.02 * s, b0 + 0.08 * s, b1 - 0.08 * s, shade_c(torso, 0.7))
    )
    out.append(f.ell(0, 0.06 * s, b1 + 0.03 * s, 0.055 * s, 0.05 * s, 0.04 * s, skin))
    return shirt


def _phone_call_hands(f: Frame, out: Out, s: float, head_z: float, skin: Color) -> None:
    """A phone call's hands: the left palm over the left ear, the phone at the right ear."""
    # The left palm flat against the side of the head, covering the ear, its fingers
    # spread up over the hair: a broad thin hand, not a fist beside the head.
    hx_, hz_ = -0.122 * s, head_z + 0.005 * s
    out.append(f.ell(hx_, 0.01 * s, hz_, 0.02 * s, 0.07 * s, 0.08 * s, skin))
    for k in (-1, 0, 1):  # the fingers spread up over the side of the head
        out.append(
            f.rod(
                (hx_, 0.01 * s + k * 0.035 * s, hz_ + 0.05 * s),
                (hx_ + 0.01 * s, 0.01 * s + k * 0.05 * s, hz_ + 0.12 * s),
                0.022 * s,
                skin,
            )
        )
    # The phone's broad back turned partly to the front, so that it reads as a phone.
    out.append(
        Box(
            f.p(0.13 * s, 0.06 * s, head_z - 0.01 * s),
            tilt_matrix(f.yaw + 35, -20),
            np.array([0.014, 0.045, 0.085]),
            (0.04, 0.04, 0.05),
            faces={PX: (0.25, 0.3, 0.38)},
        )
    )


def _gesture_arm(
    f: Frame,
    out: Out,
    gesture: str,
    arms: dict[int, tuple],
    palm: dict[int, bool],
    b1: float,
    s: float,
    seed: int,
) -> None:
    """The left arm of a ``gesture`` set in ``arms`` and ``palm`` (and a product read)."""
    if gesture == "talking":  # the left hand raised, palm open, towards the listener
        arms[-1] = ((-0.3 * s, 0.16 * s, b1 - 0.32 * s), (-0.2 * s, 0.4 * s, b1 - 0.06 * s))
        palm[-1] = True
    elif gesture == "laughing":  # a hand at the chest
        arms[-1] = ((-0.32 * s, 0.14 * s, b1 - 0.35 * s), (-0.08 * s, 0.2 * s, b1 - 0.18 * s))
        palm[-1] = True
    elif gesture == "reading":  # a product held up in the left hand at reading distance
        arms[-1] = ((-0.27 * s, 0.2 * s, b1 - 0.3 * s), (-0.1 * s, 0.36 * s, b1 - 0.04 * s))
        _product(f, out, -0.08 * s, 0.4 * s, b1 + 0.02 * s, seed)
    elif gesture == "reaching":  # the left arm stretched forward and up, to a shelf
        arms[-1] = ((-0.25 * s, 0.3 * s, b1 + 0.02 * s), (-0.22 * s, 0.6 * s, b1 + 0.2 * s))


def _uniform(f: Frame, out: Out, role: str, b1: float, s: float) -> None:
    """What a role wears on the body over its colours (drawn before the arms)."""
    if role == "cashier":  # a tabard over a white shirt, a white name badge on the chest
        out.append(
            f.box(
                -0.09 * s,
                0.125 * s,
                0.09 * s,
                0.012 * s,
                b1 - 0.22 * s,
                b1 - 0.15 * s,
                (0.98, 0.98, 0.98),
                faces={PY: (0.98, 0.98, 0.98)},
            )
        )
        out.append(
            f.box(
                -0.09 * s,
                0.132 * s,
                0.06 * s,
                0.006 * s,
                b1 - 0.2 * s,
                b1 - 0.185 * s,
                (0.2, 0.2, 0.25),
            )
        )
    elif role == "gate_agent":  # the white shirt at the open collar, a red neckerchief, a badge
        out.append(
            f.box(
                0, 0.118 * s, 0.1 * s, 0.012 * s, b1 - 0.22 * s, b1 - 0.02 * s, (0.96, 0.96, 0.96)
            )
        )
        out.append(
            f.ell(0, 0.1 * s, b1 - 0.06 * s, 0.07 * s, 0.04 * s, 0.05 * s, hex_color("#d32f2f"))
        )
        out.append(
            f.box(
                0.09 * s,
                0.125 * s,
                0.06 * s,
                0.01 * s,
                b1 - 0.2 * s,
                b1 - 0.17 * s,
                hex_color("#d4af37"),
            )
        )
    elif role == "security":  # SECURITY in white across the back and on the chest
        back, chest = _SECURITY
        out.append(
            f.box(
                0,
                -0.122 * s,
                0.3 * s,
                0.01 * s,
                b1 - 0.24 * s,
                b1 - 0.12 * s,
                (0.95, 0.95, 0.95),
                textures={NY: back},
            )
        )
        out.append(
            f.box(
                0.08 * s,
                0.122 * s,
                0.13 * s,
                0.01 * s,
                b1 - 0.2 * s,
                b1 - 0.15 * s,
                (0.95, 0.95, 0.95),
                textures={PY: chest},
            )
        )


def _headwear(f: Frame, h: Frame, out: Out, role: str, b1: float, head_z: float, s: float) -> None:
    """A role's cap or what it wears at the head and neck (drawn after the head)."""
    if role == "nurse":
        out.append(h.ell(0, -0.01, head_z + 0.06, 0.1, 0.1, 0.07, hex_color("#5dade2")))
    if role == "doctor":
        out.append(f.rod((-0.1, 0.12, b1 - 0.05), (0.1, 0.12, b1 - 0.05), 0.025, (0.15, 0.15, 0.2)))
    if role in ("gate_agent", "security"):  # a peaked cap: crown and a peak over the face
        band = hex_color("#d4af37") if role == "gate_agent" else (0.95, 0.95, 0.95)
        cap = hex_color(ROLES[role][3] or "#101113")
        out.append(
            h.cyl(0, 0.0, 0.112 * s, 0.118 * s, head_z + 0.06 * s, head_z + 0.14 * s, cap, top=cap)
        )
        out.append(
            h.cyl(0, 0.0, 0.114 * s, 0.12 * s, head_z + 0.06 * s, head_z + 0.08 * s, band, top=cap)
        )
        out.append(
            h.box(0, 0.12 * s, 0.16 * s, 0.08 * s, head_z + 0.055 * s, head_z + 0.07 * s, cap)
        )


def _lettering(text: str, size: tuple[int, int]) -> np.ndarray:
    img = Image.new("RGB", size, (245, 245, 245))
    dr = ImageDraw.Draw(img)
    dr.text((size[0] / 2, size[1] / 2), text, fill=(15, 15, 15), anchor="mm")
    return np.asarray(img)


_SECURITY = (_lettering("SECURITY", (72, 24)), _lettering("SECURITY", (48, 16)))


def _text_lines(w: int, h: int, paper, ink, title: bool = False) -> np.ndarray:
    """A card's face covered in rows of short dark strokes: text at a distance, no words."""
    img = Image.new("RGB", (w, h), paper)
    dr = ImageDraw.Draw(img)
    y = 6
    if title:
        dr.rectangle((w // 4, 4, 3 * w // 4, 9), fill=ink)
        y = 16
    k = 0
    while y < h - 4:
        x = 4
        while x < w - 6:
            n = 4 + (k * 7) % 9
            dr.rectangle((x, y, min(w - 4, x + n), y + 1), fill=ink)
            x += n + 3
            k += 1
        y += 5
    return np.asarray(img)


def _menu(f: Frame, out: Out, z: float, s: float) -> None:
    """A tall folded menu open in both hands before the face: a dark cover outside, light
    pages with rows of print inside, towards the reader."""
    pages = _text_lines(40, 60, (246, 240, 226), (70, 60, 50), title=True)
    cover = _text_lines(40, 60, (110, 28, 30), (200, 170, 90), title=True)
    for side in (-1, 1):
        out.append(
            Box(
                f.p(side * 0.095 * s, 0.32 * s, z),
                tilt_matrix(f.yaw - side * 28, -12),
                np.array([0.1, 0.006, 0.155]),
                hex_color("#6e1b1e"),
                textures={NY: cover, PY: pages},
            )
        )


def _product(f: Frame, out: Out, lx: float, ly: float, z: float, seed: int) -> None:
    """A packet held up to read, its label (rows of print, no words) towards the reader."""
    color = hex_color(["#e53935", "#1e88e5", "#43a047", "#fb8c00"][seed % 4])
    label = _text_lines(24, 32, (250, 250, 245), (60, 60, 60))
    out.append(
        Box(
            f.p(lx, ly, z),
            tilt_matrix(f.yaw, -15),
            np.array([0.065, 0.035, 0.1]),
            color,
            textures={NY: label, PY: label},
            faces={PZ: shade_c(color, 0.8)},
        )
    )


def _grocery(f: Frame, out: Out, ly: float, z: float, seed: int) -> None:
    """An item lifted off the counter in both hands, on its way into a bag."""
    color = hex_color(["#f9a825", "#e53935", "#43a047", "#1e88e5"][seed % 4])
    out.append(f.box(0, ly, 0.14, 0.1, z - 0.06, z + 0.14, color, faces={PZ: shade_c(color, 1.2)}))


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
        # A coat folded over the forearm bent across the waist: a thick roll along the
        # forearm, the two halves hanging straight down both sides of it against the body
        # to the knee, a sleeve dangling from the outer half, a row of buttons on it.
        coat = hex_color(["#c19a6b", "#263238", "#7b2d26", "#1a237e", "#6d7f3a"][int(hx * 100) % 5])
        z = hz + 0.27 * s  # just above the forearm (the hand is at b1 - 0.36 s)
        a, b = (0.27 * s, 0.02 * s), (0.0, 0.22 * s)
        out.append(f.rod((*a, z), (*b, z), 0.11, shade_c(coat, 1.15)))
        turn = math.degrees(math.atan2(b[1] - a[1], b[0] - a[0]))
        nx, ny = -(b[1] - a[1]), b[0] - a[0]
        norm = math.hypot(nx, ny)
        nx, ny = nx / norm, ny / norm
        mx, my = (a[0] + b[0]) / 2, (a[1] + b[1]) / 2
        for side, k, low in ((1, 1.0, 0.66), (-1, 0.8, 0.6)):
            cx, cy = mx + side * 0.045 * nx, my + side * 0.045 * ny
            out.append(
                Box(
                    f.p(cx, cy, z - low / 2),
                    tilt_matrix(f.yaw + turn - 90, side * 3),
                    np.array([0.17, 0.018, low / 2]),
                    shade_c(coat, k),
                )
            )
        ox, oy = mx + 0.07 * nx, my + 0.07 * ny
        for j in range(3):  # buttons down the outer half's front edge
            out.append(
                f.cyl(
                    ox + 0.1 * (b[0] - a[0]),
                    oy + 0.1 * (b[1] - a[1]),
                    0.016,
                    0.016,
                    z - 0.18 - 0.14 * j,
                    z - 0.165 - 0.14 * j,
                    (0.12, 0.1, 0.08),
                )
            )
        out.append(
            f.rod(
                (a[0] + 0.06 * nx, a[1] + 0.06 * ny, z - 0.05),
                (a[0] + 0.09 * nx, a[1] + 0.09 * ny, z - 0.8),
                0.07,
                shade_c(coat, 0.75),
            )
        )
    elif holding == "laptop":
        out.append(f.box(0.1, 0.3 * s, 0.34, 0.24, hz + 0.3, hz + 0.32, (0.3, 0.31, 0.33)))
    elif holding == "suitcase":
        out.append(f.box(hx + 0.25, hy + 0.1, 0.4, 0.24, 0.05, 0.7, hex_color("#37474f")))
        out.append(
            f.rod((hx + 0.25, hy + 0.1, 0.7), (hx + 0.05, hy + 0.02, hz), 0.025, (0.2, 0.2, 0.2))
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
            out.append(
                f.cyl(
                    0.26,
                    0.2,
                    0.045,
                    0.045,
                    k * 0.09,
                    k * 0.09 + 0.09,
                    (0.97, 0.97, 0.97),
                    top=(0.85, 0.85, 0.85),
                )
            )
        for lx, ly in ((0.12, 0.3), (-0.2, 0.25)):
            out.append(
                f.cyl(lx, ly, 0.045, 0.045, 0, 0.09, (0.97, 0.97, 0.97), top=(0.5, 0.5, 0.5))
            )
    elif toy == "packet" and pose == "sitting":  # a bright packet held low between the legs
        out.append(
            f.box(
                0,
                0.21,
                0.17,
                0.11,
                0.06,
                0.12,
                hex_color("#ff9800"),
                faces={PZ: hex_color("#d32f2f")},
            )
        )
    elif toy == "packet":  # a bright packet in the child's hands
        out.append(
            f.box(
                0.05,
                0.2,
                0.16,
                0.06,
                0.18,
                0.4,
                hex_color("#ff9800"),
                faces={PZ: hex_color("#d32f2f")},
            )
        )
    elif toy == "none":  # what the child plays with is a prop of its own
        pass
    else:  # a bright toy beside the child, as a parent would leave one
        out.append(f.ell(0.25, 0.25, 0.05, 0.05, 0.05, 0.05, hex_color("#ffcc00")))
        out.append(f.ell(0.3, 0.18, 0.04, 0.04, 0.04, 0.04, hex_color("#e53935")))
    shadow(canvas, f, 0.4, 0.6, 120)


def shade_c(color, factor):
    return tuple(min(1.0, c * factor) for c in color)
