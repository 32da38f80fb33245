"""Props of public places: seat rows, backpacks and handbags, security scanners, a
departures screen.

Each drawer follows :mod:`cors.sim.props`: the prop in its own frame (local ``+y`` its
front), solids into ``out``, decals and shadows on ``canvas``; the departures screen
records its printed text (:mod:`cors.sim.legibility` turns and zooms to read it).
"""

from __future__ import annotations

import numpy as np
from PIL import Image, ImageDraw

from cors.sim.fixtures import seat_row
from cors.sim.primitives import NY, PY, PZ, Box, hex_color, tilt_matrix
from cors.sim.propframe import Frame, Out, box_text, color_of, shadow
from cors.sim.scene import Prop
from cors.sim.textures import Canvas, cap_height, font

DEPARTURES = (
    "DEPARTURES\n"
    "BA117  NEW YORK   14:05  BOARDING\n"
    "LH903  FRANKFURT  14:20  GATE B12\n"
    "AF1681 PARIS      14:35  DELAYED\n"
    "KL1008 AMSTERDAM  14:50  ON TIME"
)
"""A departures screen's text when the situation gives none: a title and four flights."""


def draw_seat_row(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A row of ``seats`` airport seats across the prop's width, facing local ``+y``; a
    sitting or lying person placed on it is drawn on its seats (:mod:`cors.sim.fitting`)."""
    w, d = prop.size
    seats = int(prop.get("seats", max(2, min(6, round(w / 0.6)))))
    out.extend(seat_row(f, seats, w, d, color_of(prop, "#3f5f8a")))
    shadow(canvas, f, w + 0.1, d + 0.1, 110)


def draw_backpack(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A backpack standing on the floor: a rounded body, a front pocket with a zip, a top
    handle, and two shoulder straps down its back (local ``-y``)."""
    w, d = prop.size
    color = color_of(prop, "#2e5e4e")
    dark = tuple(c * 0.65 for c in color)
    h = max(0.3, w * 1.35)
    out.append(f.box(0, 0, w, d * 0.8, 0, h * 0.8, color))
    out.append(f.ell(0, 0, h * 0.8, w / 2, d * 0.4, h * 0.2, color))
    out.append(f.box(0, d * 0.45, w * 0.75, d * 0.22, 0.04, h * 0.45, dark))
    out.append(f.box(0, d * 0.57, w * 0.6, 0.006, h * 0.4, h * 0.42, (0.85, 0.85, 0.85)))
    for side in (-1, 1):
        out.append(
            f.rod(
                (side * w * 0.25, -d * 0.42, h * 0.85),
                (side * w * 0.3, -d * 0.45, 0.06),
                0.05,
                (0.12, 0.12, 0.12),
            )
        )
    out.append(
        f.rod((-0.05, -d * 0.1, h + 0.01), (0.05, -d * 0.1, h + 0.01), 0.03, (0.12, 0.12, 0.12))
    )
    shadow(canvas, f, w + 0.08, d + 0.1, 120)


def draw_handbag(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A handbag on the floor: a leather body narrowing to its top, a flap with a gold
    clasp, two arched handles over it."""
    w, d = prop.size
    color = color_of(prop, "#8b4a2b")
    h = max(0.16, w * 0.7)
    out.append(f.box(0, 0, w, d, 0, h * 0.6, color))
    out.append(f.box(0, 0, w * 0.85, d * 0.85, h * 0.6, h, color))
    out.append(f.box(0, d * 0.44, w * 0.8, 0.01, h * 0.55, h, tuple(c * 0.8 for c in color)))
    out.append(f.box(0, d * 0.46, 0.04, 0.01, h * 0.6, h * 0.68, hex_color("#d4af37")))
    for side in (-1, 1):
        x = side * w * 0.22
        top = h + 0.12
        out.append(
            f.rod((x - 0.06, 0, h), (x - 0.02, 0, top), 0.018, tuple(c * 0.6 for c in color))
        )
        out.append(
            f.rod((x - 0.02, 0, top), (x + 0.06, 0, h), 0.018, tuple(c * 0.6 for c in color))
        )
    shadow(canvas, f, w + 0.06, d + 0.08, 120)


def draw_security_arch(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A walk-through metal detector: two grey side panels, a head beam across the top
    with a green light, a mat on the floor between the panels (walked through along
    local ``y``)."""
    w, d = prop.size
    panel, beam = hex_color("#c9ccd1"), hex_color("#4a4f57")
    inner = w - 0.2
    for side in (-1, 1):
        out.append(f.box(side * (w / 2 - 0.06), 0, 0.12, d, 0, 2.05, panel, faces={PZ: beam}))
        out.append(
            f.box(side * (inner / 2 - 0.004), 0, 0.008, d * 0.8, 0.3, 1.8, shade_f(panel, 0.85))
        )
    out.append(f.box(0, 0, w, d + 0.04, 2.05, 2.3, beam))
    out.append(f.box(0, d / 2 + 0.025, 0.12, 0.01, 2.12, 2.22, hex_color("#2ecc40")))
    out.append(f.box(0, -d / 2 - 0.025, 0.12, 0.01, 2.12, 2.22, hex_color("#2ecc40")))
    canvas.polygon(f.rect(0, 0, inner, d + 0.6), fill=(60, 62, 66, 255))
    shadow(canvas, f, w + 0.1, d + 0.1, 90)


def draw_baggage_scanner(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """An X-ray baggage scanner along local ``y``: a black belt on rollers running in at
    ``-y`` and out at ``+y`` through a grey tunnel hung with dark lead curtains, its screen
    on a stand beside it; ``bags``: grey trays with a bag on them on the belt."""
    w, d = prop.size
    grey, belt = hex_color("#b7bcc3"), (0.08, 0.08, 0.09)
    tunnel = min(1.3, d * 0.45)
    out.append(f.box(0, 0, w * 0.6, d, 0.7, 0.76, belt))
    for ly in (-d / 2 + 0.1, d / 2 - 0.1):
        for side in (-1, 1):
            out.append(f.box(side * w * 0.28, ly, 0.05, 0.05, 0, 0.7, (0.5, 0.52, 0.55)))
    out.append(f.box(0, 0, w, tunnel, 0.05, 1.45, grey, faces={PZ: hex_color("#8a9099")}))
    for side in (-1, 1):
        for k in range(5):
            lx = -w * 0.27 + k * w * 0.135
            out.append(
                f.box(
                    lx, side * (tunnel / 2 + 0.005), w * 0.12, 0.01, 0.77, 1.2, (0.12, 0.13, 0.14)
                )
            )
        out.append(
            f.box(0, side * (tunnel / 2 + 0.004), w * 0.7, 0.008, 1.25, 1.35, hex_color("#f5a623"))
        )
    out.append(f.rod((w / 2 + 0.25, 0, 0), (w / 2 + 0.25, 0, 1.1), 0.05, (0.3, 0.3, 0.32)))
    out.append(
        Box(
            f.p(w / 2 + 0.25, -0.05, 1.3),
            tilt_matrix(f.yaw + 90, 15),
            np.array([0.22, 0.02, 0.16]),
            (0.05, 0.05, 0.06),
            faces={NY: hex_color("#3d6b8f")},
        )
    )
    if prop.get("bags", True):
        for k, ly in enumerate((-d / 2 + 0.35, d / 2 - 0.35)):
            out.append(f.box(0, ly, w * 0.55, 0.45, 0.76, 0.84, (0.55, 0.57, 0.6)))
            bag = hex_color(["#1d3557", "#8b4a2b"][k % 2])
            out.append(f.box(0, ly, w * 0.38, 0.3, 0.84, 1.02, bag))
    shadow(canvas, f, w + 0.15, d + 0.1, 110)


def _departures_face(text: str, size_px: tuple[int, int]) -> tuple[np.ndarray, int]:
    """A flight-information screen: a blue title bar with the first line, the flights in
    amber on black, left-aligned rows, each letter as large as every row allows; and the
    height of its capitals in pixels."""
    w, h = size_px
    lines = text.replace("\\n", "\n").split("\n")
    img = Image.new("RGB", (w, h), (8, 10, 18))
    dr = ImageDraw.Draw(img)
    pad = max(3, w // 40)
    rows = max(1, len(lines))
    size = max(6, int((h - 2 * pad) / rows / 1.25))
    while size > 6 and max(dr.textlength(line, font=font(size)) for line in lines) > w - 2 * pad:
        size -= 1
    step = (h - 2 * pad) / rows
    for k, line in enumerate(lines):
        y = pad + k * step
        if k == 0:
            dr.rectangle((0, y - pad / 2, w, y + step - pad / 4), fill=(20, 60, 140))
        ink = (255, 255, 255) if k == 0 else (255, 190, 40)
        dr.text((pad, y + step / 2), line, fill=ink, font=font(size), anchor="lm")
    return np.asarray(img), cap_height(size)


def draw_departures_screen(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A departures screen on a pedestal: a wide black-framed screen from 1.4 m up, its front
    (local ``+y``) tilted back a little so that ceiling cameras read it, listing flights
    (``text``, one flight a line; the first line is the title); the post stands behind it."""
    w, d = prop.size
    text = str(prop.get("text", DEPARTURES))
    sh = max(0.45, w * 0.5)
    ppm = 400
    face, glyph = _departures_face(text, (int(w * ppm), int(sh * ppm)))
    z = 1.4 + sh / 2
    screen = Box(
        f.p(0, 0, z),
        tilt_matrix(f.yaw, 12),
        np.array([w / 2, 0.04, sh / 2]),
        (0.06, 0.06, 0.07),
        textures={PY: face},
    )
    out.append(screen)
    box_text(canvas, prop, screen, PY, text, glyph, face.shape[0])
    out.append(f.rod((0, -0.14, 0), (0, -0.14, z), 0.1, (0.35, 0.36, 0.38)))
    out.append(f.box(0, -0.14, 0.5, max(0.3, d), 0, 0.04, (0.25, 0.26, 0.28)))
    shadow(canvas, f, 0.6, max(0.35, d), 100)


def shade_f(color, factor: float):
    return tuple(min(1.0, c * factor) for c in color)


DRAW_PUBLIC = {
    "seat_row": draw_seat_row,
    "backpack": draw_backpack,
    "handbag": draw_handbag,
    "security_arch": draw_security_arch,
    "baggage_scanner": draw_baggage_scanner,
    "departures_screen": draw_departures_screen,
}
"""The drawers of this module by prop kind."""
