"""Fixtures of public places: doors standing in their openings, seat rows, gate podiums,
vending machines, windows.

Each is drawn so that an oblique ceiling camera tells it from a plain box: a door by its
frame and leaf (swung open into the room, or shut, a STAFF ONLY plate on it), seats by
their backs and armrests, a podium by its lit gate sign, a vending machine by its glass
front of products and its keypad, a window by its glazing over a sill. A fixture with a
front (``facing``) is drawn in a frame whose local ``+y`` is that front, as a prop is.
"""

from __future__ import annotations

import numpy as np
from PIL import Image, ImageDraw

from cors.sim.primitives import NX, NY, PX, PY, PZ, Box, Primitive, hex_color, tilt_matrix
from cors.sim.propframe import Frame
from cors.sim.scene import Furniture, Prop
from cors.sim.textures import fit_text

FACING_YAW = {"north": 0.0, "south": 180.0, "east": -90.0, "west": 90.0}
"""The frame's rotation that turns its local ``+y`` (the front) to face that way."""
WALL = hex_color("#ece8e0")
"""The walls' colour (:func:`cors.sim.furniture.wall_solids`): a window's sill is wall."""
METAL = hex_color("#9aa0a6")
DOOR_HEIGHT = 2.1
"""Metres: a door leaf's height when the floor plan gives none."""
SEAT_Z = 0.46
"""Metres: the top of a seat's pad, where a person sits or lies (:mod:`cors.sim.fitting`)."""


def _centre(f: Furniture) -> tuple[float, float, float, float]:
    x0, y0, x1, y1 = f.rect
    return (x0 + x1) / 2, (y0 + y1) / 2, x1 - x0, y1 - y0


def front_frame(f: Furniture, facing: str) -> tuple[Frame, float, float]:
    """A frame at the furniture's centre whose local ``+y`` faces ``facing``, and the
    footprint's width (local ``x``) and depth (local ``y``) in it."""
    cx, cy, w, d = _centre(f)
    lw, ld = (w, d) if facing in ("north", "south") else (d, w)
    return Frame(Prop(f.kind, (cx, cy), (lw, ld), FACING_YAW[facing])), lw, ld


def _along_frame(f: Furniture) -> tuple[Frame, float, float]:
    """A frame whose local ``x`` runs along the furniture's long side (a door or window
    along its wall), and the footprint's length and depth in it."""
    cx, cy, w, d = _centre(f)
    yaw = 0.0 if w >= d else 90.0
    return Frame(Prop(f.kind, (cx, cy), (max(w, d), min(w, d)), yaw)), max(w, d), min(w, d)


# --- doors ------------------------------------------------------------------------------


def _leaf_face(w: float, h: float, color: str, sign: str, staff: bool) -> np.ndarray:
    """A door leaf's face: two sunk panels, a push plate and a handle, a kick plate, and a
    plate with ``sign`` on it at eye height (red with white letters on a staff door)."""
    ppm = 80
    pw, ph = max(16, int(w * ppm)), max(16, int(h * ppm))
    base = hex_color(color)
    img = Image.new("RGB", (pw, ph), tuple(int(c * 255) for c in base))
    dr = ImageDraw.Draw(img)
    dark = tuple(int(c * 255 * 0.72) for c in base)
    for top, bottom in ((0.08, 0.45), (0.52, 0.86)):
        dr.rectangle((pw * 0.14, ph * top, pw * 0.86, ph * bottom), outline=dark, width=3)
    dr.rectangle((pw * 0.04, ph * 0.9, pw * 0.96, ph * 0.98), fill=(170, 172, 176))  # kick plate
    dr.rectangle((pw * 0.82, ph * 0.46, pw * 0.9, ph * 0.54), fill=(200, 202, 206))  # handle
    if sign:
        plate = (255, 255, 255) if not staff else (200, 30, 30)
        ink = (20, 20, 20) if not staff else (255, 255, 255)
        box = (int(pw * 0.12), int(ph * 0.2), int(pw * 0.88), int(ph * 0.36))
        dr.rectangle(box, fill=plate, outline=(40, 40, 40), width=2)
        fit_text(dr, sign, (box[0] + 4, box[1] + 3, box[2] - 4, box[3] - 3), ink)
    return np.asarray(img)


def door_solids(
    f: Furniture, floor: tuple[float, float] | None = None, wall_top: float = 3.0
) -> list[Primitive]:
    """A door standing in its opening (``state``): its frame, and one leaf (two in an
    opening wider than 1.3 m) shut in the opening or swung open 90 degrees against its jamb,
    into the side of the opening towards the middle of the ``floor`` (the room, not the
    outside of an outer wall); a staff door is shut, steel grey, with a red STAFF ONLY plate
    (``sign`` changes the words) on both faces. Above the frame the wall closes up to
    ``wall_top``, so that the opening is a door's, not a slot up to the ceiling."""
    state = f.get("state")
    if state is None:
        return []  # a doorway, drawn flat on the floor layer
    fr, length, depth = _along_frame(f)
    h = f.height or DOOR_HEIGHT
    staff = state == "staff_only"
    color = "#7d8a96" if staff else "#9b6b3f"
    sign = f.get("sign", "STAFF ONLY" if staff else "")
    jamb, frame_c = 0.07, hex_color("#e4e1da")
    out: list[Primitive] = [
        fr.box(side * (length / 2 - jamb / 2), 0, jamb, depth + 0.04, 0, h + 0.1, frame_c)
        for side in (-1, 1)
    ]
    out.append(fr.box(0, 0, length, depth + 0.04, h, h + 0.1, frame_c))
    if wall_top > h + 0.1:
        out.append(
            fr.box(0, 0, length, depth, h + 0.1, wall_top, WALL, faces={PZ: hex_color("#5a5a5a")})
        )
    opening = length - 2 * jamb
    leaves = 2 if opening > 1.3 else 1
    lw = opening / leaves
    face = _leaf_face(lw, h, color, sign, staff)
    into = 1.0
    if floor is not None:  # local +y points north (east-west door) or west (north-south)
        cx, cy, w, d = _centre(f)
        into = 1.0 if (floor[1] / 2 - cy if w >= d else cx - floor[0] / 2) >= 0 else -1.0
    for k in range(leaves):
        if state == "open":  # hinged at its jamb, standing out into the room
            side = -1 if k == 0 else 1
            hx = side * (opening / 2 - 0.03)
            out.append(
                fr.box(
                    hx,
                    into * (depth / 2 + lw / 2),
                    0.05,
                    lw,
                    0.01,
                    h,
                    hex_color(color),
                    textures={PX: face, NX: face},
                )
            )
        else:
            lx = -opening / 2 + lw * (k + 0.5)
            out.append(
                fr.box(
                    lx, 0, lw - 0.01, 0.05, 0.01, h, hex_color(color), textures={NY: face, PY: face}
                )
            )
    return out


def closed_leaf(f: Furniture) -> tuple[tuple[float, float, float, float], float] | None:
    """The footprint and height of a shut door's leaves (which hide what is behind them),
    or None for a door that is open or flat."""
    if f.kind != "door" or f.get("state") not in ("closed", "staff_only"):
        return None
    return f.rect, f.height or DOOR_HEIGHT


# --- seats ------------------------------------------------------------------------------


def seat_row(
    fr: Frame, seats: int, w: float, d: float, color, back: float = 0.85
) -> list[Primitive]:
    """A row of ``seats`` seats across ``w`` (local ``x``), facing local ``+y``: pads on a
    beam, backs leaning back along local ``-y`` up to ``back`` metres, an armrest between
    every two seats and at both ends, two legs."""
    out: list[Primitive] = []
    out.append(fr.box(0, -d * 0.1, w, 0.08, 0.25, 0.33, METAL))
    for lx in (-w / 2 + 0.15, w / 2 - 0.15):
        out.append(fr.box(lx, -d * 0.1, 0.06, d * 0.7, 0, 0.3, METAL))
    pitch = w / seats
    for i in range(seats):
        x = -w / 2 + (i + 0.5) * pitch
        out.append(fr.box(x, 0.05, pitch - 0.06, d * 0.62, SEAT_Z - 0.07, SEAT_Z, color))
        top = max(back, SEAT_Z + 0.15)
        half = np.array([pitch / 2 - 0.04, 0.025, (top - SEAT_Z) / 2])
        centre = fr.p(x, -d * 0.3, (top + SEAT_Z) / 2)
        out.append(Box(centre, tilt_matrix(fr.yaw, 10), half, color))
    for k in range(seats + 1):
        x = -w / 2 + k * pitch
        out.append(fr.box(x, 0.02, 0.05, d * 0.55, SEAT_Z + 0.12, SEAT_Z + 0.17, METAL))
        out.append(fr.box(x, 0.15, 0.04, 0.04, 0.33, SEAT_Z + 0.12, METAL))
    return out


def seats_facing(f: Furniture) -> str:
    """Which way a row of ``seats`` faces: its ``facing``, else back to back (``both``) when
    it is at least 1.1 m deep, else south (a row running east-west) or west."""
    _, _, w, d = _centre(f)
    default = "both" if min(w, d) >= 1.1 else ("south" if w >= d else "west")
    return str(f.get("facing", default))


def seat_rows(f: Furniture) -> list[tuple[Frame, float, float]]:
    """The rows of a ``seats`` item: each a frame facing its front, its length and depth
    (two rows back to back for ``facing: both``)."""
    facing = seats_facing(f)
    if facing != "both":
        return [front_frame(f, facing)]
    cx, cy, w, d = _centre(f)
    x0, y0, x1, y1 = f.rect
    halves = (
        [((x0, y0, x1, cy), "south"), ((x0, cy, x1, y1), "north")]
        if w >= d
        else [((x0, y0, cx, y1), "west"), ((cx, y0, x1, y1), "east")]
    )
    return [front_frame(Furniture(f.id, f.kind, rect, f.height), way) for rect, way in halves]


def seats_solids(f: Furniture) -> list[Primitive]:
    """Rows of seats (a seat every 0.6 m or so), facing their ``facing``."""
    color = hex_color("#3f5f8a")
    out: list[Primitive] = []
    for fr, length, depth in seat_rows(f):
        out += seat_row(fr, max(1, round(length / 0.6)), length, depth, color, f.height)
    return out


# --- gate podium, vending machine -------------------------------------------------------


def _panel(w: float, h: float, bg, text: str, fg, ppm: int = 120) -> np.ndarray:
    img = Image.new("RGB", (max(8, int(w * ppm)), max(8, int(h * ppm))), bg)
    dr = ImageDraw.Draw(img)
    pad = max(2, img.width // 16)
    fit_text(dr, text, (pad, pad, img.width - pad, img.height - pad), fg)
    return np.asarray(img)


def gate_podium_solids(f: Furniture) -> list[Primitive]:
    """A gate podium: a navy desk whose front (``facing``) carries a white band with the
    gate's name (``label``, else GATE), a pale counter top with a screen turned to the
    staff behind it, and the gate's name again on a lit board on a post at its back."""
    fr, w, d = front_frame(f, str(f.get("facing", "south")))
    h = f.height
    name = f.label or "GATE"
    navy = hex_color("#1f3a5f")
    front = _panel(w, h * 0.9, (31, 58, 95), "", (255, 255, 255))
    band = _panel(w * 0.9, 0.22, (245, 245, 245), name, (31, 58, 95))
    out: list[Primitive] = [
        fr.box(0, 0, w, d, 0, h * 0.92, navy, textures={PY: front}),
        fr.box(0, 0, w + 0.06, d + 0.06, h * 0.92, h, hex_color("#e3e6ea")),
        fr.box(
            0,
            d / 2 + 0.006,
            w * 0.9,
            0.01,
            h * 0.55,
            h * 0.55 + 0.22,
            (0.96, 0.96, 0.96),
            textures={PY: band},
        ),
        fr.box(
            w * 0.15,
            -d * 0.15,
            0.42,
            0.04,
            h,
            h + 0.3,
            (0.08, 0.08, 0.09),
            faces={NY: hex_color("#3f7fbf")},
        ),
    ]
    post = (-w / 2 + 0.08, -d / 2 + 0.08)
    out.append(fr.rod((*post, 0.0), (*post, 2.0), 0.06, METAL))
    board = _panel(0.8, 0.34, (20, 28, 40), name, (255, 208, 0))
    out.append(
        Box(
            fr.p(post[0], post[1], 2.17),
            tilt_matrix(fr.yaw, 0),
            np.array([0.4, 0.03, 0.17]),
            (0.08, 0.1, 0.15),
            textures={PY: board, NY: board},
        )
    )
    return out


def _vending_front(w: float, h: float, seed: int) -> np.ndarray:
    """A vending machine's front: a glass window of products on five shelves with price
    tags, a keypad panel with a small screen and a card reader, the pick-up flap below."""
    ppm = 100
    pw, ph = max(20, int(w * ppm)), max(20, int(h * ppm))
    img = Image.new("RGB", (pw, ph), (183, 28, 28))
    dr = ImageDraw.Draw(img)
    gx1 = int(pw * 0.68)
    dr.rectangle(
        (pw * 0.05, ph * 0.08, gx1, ph * 0.78), fill=(30, 34, 40), outline=(220, 220, 220), width=3
    )
    colors = [
        (240, 200, 40),
        (40, 120, 220),
        (230, 80, 40),
        (60, 170, 80),
        (240, 240, 240),
        (150, 60, 160),
    ]
    rows = 5
    for r in range(rows):
        y0 = ph * 0.1 + r * (ph * 0.66 / rows)
        y1 = y0 + ph * 0.66 / rows
        n = 5
        for k in range(n):
            x0 = pw * 0.07 + k * (gx1 - pw * 0.09) / n
            c = colors[(r * 2 + k + seed) % len(colors)]
            dr.rectangle(
                (
                    x0 + 2,
                    y0 + (y1 - y0) * 0.25,
                    x0 + (gx1 - pw * 0.09) / n - 3,
                    y1 - (y1 - y0) * 0.22,
                ),
                fill=c,
            )
        dr.line((pw * 0.06, y1 - 3, gx1 - 2, y1 - 3), fill=(200, 200, 200), width=2)  # shelf edge
    dr.rectangle((pw * 0.73, ph * 0.12, pw * 0.95, ph * 0.2), fill=(120, 220, 160))  # screen
    for r in range(4):
        for col in range(3):
            x, y = pw * 0.75 + col * pw * 0.07, ph * 0.25 + r * ph * 0.05
            dr.rectangle((x, y, x + pw * 0.05, y + ph * 0.035), fill=(225, 225, 225))
    dr.rectangle((pw * 0.76, ph * 0.5, pw * 0.92, ph * 0.56), fill=(25, 25, 25))  # card reader
    dr.rectangle((pw * 0.1, ph * 0.83, pw * 0.62, ph * 0.93), fill=(15, 15, 15))  # the flap
    return np.asarray(img)


def vending_machine_solids(f: Furniture) -> list[Primitive]:
    """A vending machine: a red cabinet, its front (``facing``) a glass window of products
    on shelves beside a keypad panel, with the pick-up flap below."""
    fr, w, d = front_frame(f, str(f.get("facing", "south")))
    front = _vending_front(w, f.height, sum(map(ord, f.id)))
    return [
        fr.box(
            0,
            0,
            w,
            d,
            0.04,
            f.height,
            hex_color("#b71c1c"),
            faces={PZ: hex_color("#8e1414")},
            textures={PY: front},
        ),
        fr.box(0, 0, w - 0.04, d - 0.04, 0, 0.04, (0.1, 0.1, 0.1)),
    ]


# --- windows ----------------------------------------------------------------------------


def _glazing(length: float, height: float) -> np.ndarray:
    """Glass panes seen from inside: daylight sky, pale reflections running diagonally, a
    grey frame with a mullion every 1.2 m or so and a transom near the top."""
    ppm = 60
    pw, ph = max(16, int(length * ppm)), max(16, int(height * ppm))
    img = Image.new("RGB", (pw, ph))
    dr = ImageDraw.Draw(img)
    for y in range(ph):
        t = y / ph
        dr.line((0, y, pw, y), fill=(int(150 + 60 * t), int(195 + 40 * t), int(230 + 15 * t)))
    for sx in range(-ph, pw, 45):
        dr.line((sx, ph, sx + ph * 0.6, 0), fill=(235, 245, 252), width=6)
    frame = (120, 128, 136)
    dr.rectangle((0, 0, pw - 1, ph - 1), outline=frame, width=6)
    panes = max(1, round(length / 1.2))
    for k in range(1, panes):
        x = k * pw / panes
        dr.line((x, 0, x, ph), fill=frame, width=5)
    dr.line((0, ph * 0.2, pw, ph * 0.2), fill=frame, width=4)
    return np.asarray(img)


def window_solids(f: Furniture) -> list[Primitive]:
    """A window over a wall: the wall below its sill (0.9 m), glazing up to its ``height``
    on both faces, and a frame on top; 1 cm proud of a wall of the footprint's depth."""
    fr, length, depth = _along_frame(f)
    sill = min(0.9, f.height * 0.4)
    glass = _glazing(length, f.height - sill)
    frame = hex_color("#7d8f9a")
    return [
        fr.box(0, 0, length, depth + 0.02, 0, sill, WALL, faces={PZ: frame}),
        fr.box(
            0,
            0,
            length,
            depth + 0.02,
            sill,
            f.height,
            hex_color("#a9cde0"),
            textures={NY: glass, PY: glass},
            faces={PZ: frame},
        ),
        fr.box(0, 0, length, depth + 0.06, sill - 0.04, sill + 0.02, frame),
    ]


FIXTURES = {
    "door": door_solids,
    "seats": seats_solids,
    "gate_podium": gate_podium_solids,
    "vending_machine": vending_machine_solids,
    "window": window_solids,
}
"""The drawers of this module by furniture kind."""
