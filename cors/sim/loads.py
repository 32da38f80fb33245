"""Pictures of what a service trolley carries, as box textures (one solid per shelf load).

Stacked plates seen from above show their rims (a white disc, a grey ring, a white well)
and from the side the edges of the stacked plates; sterile instrument packs are blue wrap
parcels folded envelope-wise with a striped indicator tape, next to peel pouches with an
instrument's outline; a meal trolley's cabinet has doors with latches, vents, and tray
slots seen through its end window.
"""

from __future__ import annotations

import numpy as np
from PIL import Image, ImageDraw

PPM = 200
"""Texture pixels per metre of a load."""

STEEL = (196, 200, 206)
WRAP = (59, 125, 216)
WRAP_DARK = (34, 84, 160)


def _px(m: float) -> int:
    return max(8, int(m * PPM))


def plates_top(w_m: float, d_m: float, cols: int, rows: int) -> np.ndarray:
    """Stacks of round white plates from above on a steel rack, ``cols`` x ``rows``."""
    w, h = _px(w_m), _px(d_m)
    img = Image.new("RGB", (w, h), STEEL)
    dr = ImageDraw.Draw(img)
    for k in range(0, w, max(4, w // 12)):  # the rack's wires
        dr.line((k, 0, k, h), fill=(150, 154, 160), width=2)
    cw, ch = w / cols, h / rows
    for i in range(cols):
        for j in range(rows):
            cx, cy = (i + 0.5) * cw, (j + 0.5) * ch
            r = min(cw, ch) * 0.47
            dr.ellipse(
                (cx - r, cy - r, cx + r, cy + r),
                fill=(250, 250, 250),
                outline=(140, 140, 145),
                width=2,
            )
            rr = r * 0.68
            dr.ellipse(
                (cx - rr, cy - rr, cx + rr, cy + rr),
                outline=(175, 178, 184),
                width=max(2, int(r * 0.08)),
            )
            dr.ellipse(
                (cx - rr * 0.9, cy - rr * 0.9, cx + rr * 0.9, cy + rr * 0.9), fill=(238, 239, 242)
            )
    return np.asarray(img)


def plates_side(w_m: float, h_m: float, cols: int) -> np.ndarray:
    """The side of ``cols`` plate stacks: white bands of plate edges with dark gaps."""
    w, h = _px(w_m), _px(h_m)
    img = Image.new("RGB", (w, h), (70, 72, 76))
    dr = ImageDraw.Draw(img)
    cw = w / cols
    for i in range(cols):
        x0, x1 = i * cw + cw * 0.04, (i + 1) * cw - cw * 0.04
        dr.rectangle((x0, 0, x1, h), fill=(248, 248, 248))
        step = max(3, h // 8)
        for y in range(step, h, step):
            dr.line((x0, y, x1, y), fill=(165, 168, 175), width=1)
    return np.asarray(img)


def _tape(dr: ImageDraw.ImageDraw, x0: float, y0: float, x1: float, y1: float) -> None:
    """Autoclave indicator tape: white with dark diagonal stripes."""
    dr.rectangle((x0, y0, x1, y1), fill=(245, 245, 235))
    step = max(4, int(min(y1 - y0, x1 - x0) * 0.45))
    x = x0 + step / 2
    while x < x1:
        dr.line((x, y1, x + step * 0.6, y0), fill=(40, 40, 40), width=max(1, step // 4))
        x += step


def wrap_pack_top(w_m: float, d_m: float) -> np.ndarray:
    """A sterile wrap parcel from above: the envelope fold's corner flap and seams, and a
    strip of indicator tape across the flap."""
    w, h = _px(w_m), _px(d_m)
    img = Image.new("RGB", (w, h), WRAP)
    dr = ImageDraw.Draw(img)
    c = (w / 2, h / 2)
    for corner in ((0, 0), (w, 0), (0, h), (w, h)):  # the seams of the folded corners
        dr.line((*corner, *c), fill=WRAP_DARK, width=max(2, w // 40))
    dr.polygon([(0, 0), (w, 0), (w / 2, h * 0.62)], fill=(78, 142, 228), outline=WRAP_DARK)
    dr.polygon([(w * 0.44, h * 0.56), (w * 0.56, h * 0.56), (w / 2, h * 0.7)], fill=(100, 160, 235))
    t = max(4, h // 9)
    _tape(dr, w * 0.1, h * 0.62 - t / 2, w * 0.9, h * 0.62 + t / 2)
    dr.rectangle((0, 0, w - 1, h - 1), outline=WRAP_DARK, width=2)
    return np.asarray(img)


def wrap_pack_side(w_m: float, h_m: float) -> np.ndarray:
    w, h = _px(w_m), _px(h_m)
    img = Image.new("RGB", (w, h), WRAP)
    dr = ImageDraw.Draw(img)
    dr.line((0, h * 0.4, w, h * 0.4), fill=WRAP_DARK, width=2)
    _tape(dr, w * 0.35, 0, w * 0.5, h)
    return np.asarray(img)


def peel_pouch(w_m: float, d_m: float, tool: int) -> Image.Image:
    """A peel pouch from above: paper back, clear film with a coloured seal edge and a
    chevron peel end, and a steel instrument inside (scissors, forceps or a scalpel)."""
    w, h = _px(w_m), _px(d_m)
    img = Image.new("RGB", (w, h), (236, 238, 240))
    dr = ImageDraw.Draw(img)
    e = max(3, w // 14)
    dr.rectangle((0, 0, w - 1, h - 1), outline=(70, 140, 200), width=e)
    dr.line(
        (e, h * 0.12, w / 2, h * 0.04, w - e, h * 0.12), fill=(200, 90, 140), width=max(2, e // 2)
    )
    metal, dark = (150, 155, 165), (80, 84, 92)
    cx = w / 2
    lw = max(2, w // 18)
    if tool == 0:  # scissors: two finger rings and crossed blades
        for sx in (-1, 1):
            rx = cx + sx * w * 0.14
            dr.ellipse((rx - w * 0.12, h * 0.66, rx + w * 0.12, h * 0.86), outline=dark, width=lw)
            dr.line((rx, h * 0.66, cx - sx * w * 0.08, h * 0.2), fill=metal, width=lw + 1)
    elif tool == 1:  # forceps: two long arms meeting at the tip
        dr.line((cx - w * 0.18, h * 0.85, cx, h * 0.2), fill=metal, width=lw + 1)
        dr.line((cx + w * 0.18, h * 0.85, cx, h * 0.2), fill=metal, width=lw + 1)
    else:  # a scalpel: a handle and a blade
        dr.line((cx, h * 0.85, cx, h * 0.45), fill=dark, width=lw * 2)
        dr.polygon([(cx - lw, h * 0.45), (cx + lw * 1.5, h * 0.45), (cx, h * 0.22)], fill=metal)
    return img


def cabinet_doors(w_m: float, h_m: float) -> np.ndarray:
    """A meal trolley's long side: two closed stainless doors with latch handles, vents
    along the top, a kick plate."""
    w, h = _px(w_m), _px(h_m)
    img = Image.new("RGB", (w, h), (205, 209, 214))
    dr = ImageDraw.Draw(img)
    for k in range(w // 6):  # brushed steel
        dr.line((k * 6, 0, k * 6, h), fill=(198, 202, 207), width=1)
    m = max(3, w // 40)
    dr.rectangle((0, h * 0.9, w, h), fill=(150, 154, 160))
    for i in range(2):
        x0, x1 = i * w / 2 + m, (i + 1) * w / 2 - m
        dr.rectangle((x0, h * 0.14, x1, h * 0.88), outline=(110, 114, 120), width=m)
        hx = x1 - m * 4 if i == 0 else x0 + m * 4
        dr.rectangle((hx - m, h * 0.4, hx + m, h * 0.62), fill=(60, 62, 66))  # latch handle
        dr.rectangle((hx - m * 2, h * 0.48, hx + m * 2, h * 0.53), fill=(40, 42, 45))
    for k in range(6):  # vents
        y = h * 0.03 + k * h * 0.018
        dr.line((w * 0.15, y, w * 0.85, y), fill=(90, 94, 100), width=max(1, m // 2))
    return np.asarray(img)


def cabinet_end(w_m: float, h_m: float) -> np.ndarray:
    """A meal trolley's end: a window onto the stack of tray slots with trays in them."""
    w, h = _px(w_m), _px(h_m)
    img = Image.new("RGB", (w, h), (205, 209, 214))
    dr = ImageDraw.Draw(img)
    m = max(3, w // 20)
    dr.rectangle((0, h * 0.9, w, h), fill=(150, 154, 160))
    x0, x1, y0, y1 = m * 2, w - m * 2, h * 0.12, h * 0.84
    dr.rectangle((x0, y0, x1, y1), fill=(60, 70, 80), outline=(110, 114, 120), width=m)
    slots = 9
    for k in range(slots):
        y = y0 + m + (y1 - y0 - 2 * m) * (k + 0.5) / slots
        dr.line((x0 + m, y, x1 - m, y), fill=(170, 174, 180), width=2)  # the runner
        dr.rectangle((x0 + m * 2, y - 5, x1 - m * 2, y - 1), fill=(230, 225, 200))  # a tray
    for k in range(5):  # vents
        y = h * 0.03 + k * h * 0.018
        dr.line((w * 0.2, y, w * 0.8, y), fill=(90, 94, 100), width=max(1, m // 3))
    return np.asarray(img)
