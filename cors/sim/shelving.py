"""Grocery shelving as pictures: the long faces, the end caps and the top of a gondola.

A face holds levels of products standing front-on in facings (the same product repeated
side by side): cans with rims and a label band, cartons with a front panel, bottles with a
neck and a cap, pillow packets with a crimped top, jars with a lid. Each level rests on a
shelf lip with price-label strips under the facings. Everything comes from the seed, so a
shelf looks the same in every view, and it is one texture per face, not thousands of
solids.
"""

from __future__ import annotations

import random

import numpy as np
from PIL import Image, ImageDraw

from cors.sim.textures import shade

PPM = 80
"""Texture pixels per metre of a shelf face."""

PALETTE = [
    (200, 40, 40),
    (40, 110, 200),
    (240, 200, 40),
    (60, 160, 70),
    (240, 130, 30),
    (150, 60, 160),
    (235, 235, 228),
    (150, 95, 55),
    (30, 170, 170),
    (215, 70, 120),
]
BACK = (214, 216, 218)
LIP = (182, 186, 192)
TAG = (252, 252, 246)
TAG_SALE = (255, 214, 0)


def _can(dr: ImageDraw.ImageDraw, x0, y0, x1, y1, c, rng) -> None:
    rim = max(1, int((x1 - x0) * 0.14))
    dr.rectangle((x0, y0 + rim, x1, y1 - rim), fill=shade(c, 0.95))
    dr.rectangle((x0, y0, x1, y0 + rim), fill=(200, 202, 206))
    dr.rectangle((x0, y1 - rim, x1, y1), fill=(170, 172, 176))
    band = y0 + (y1 - y0) * 0.35
    dr.ellipse(
        (x0 + (x1 - x0) * 0.2, band, x1 - (x1 - x0) * 0.2, band + (x1 - x0) * 0.6),
        fill=(250, 248, 240),
    )
    dr.line((x0, y0 + rim, x0, y1 - rim), fill=shade(c, 0.6))


def _carton(dr: ImageDraw.ImageDraw, x0, y0, x1, y1, c, rng) -> None:
    dr.rectangle((x0, y0, x1, y1), fill=c, outline=shade(c, 0.6))
    m = (x1 - x0) * 0.15
    dr.rectangle((x0 + m, y0 + (y1 - y0) * 0.3, x1 - m, y1 - (y1 - y0) * 0.2), fill=shade(c, 1.45))
    dr.ellipse(
        (x0 + m * 1.6, y0 + (y1 - y0) * 0.38, x1 - m * 1.6, y1 - (y1 - y0) * 0.3),
        fill=rng.choice(PALETTE),
    )
    dr.rectangle((x0, y0, x1, y0 + (y1 - y0) * 0.12), fill=shade(c, 0.75))


def _bottle(dr: ImageDraw.ImageDraw, x0, y0, x1, y1, c, rng) -> None:
    w, h = x1 - x0, y1 - y0
    cx = (x0 + x1) / 2
    neck = w * 0.18
    shoulder = y0 + h * 0.35
    dr.rectangle((cx - neck * 1.1, y0, cx + neck * 1.1, y0 + h * 0.08), fill=rng.choice(PALETTE))
    dr.rectangle((cx - neck, y0 + h * 0.08, cx + neck, shoulder), fill=shade(c, 0.85))
    dr.polygon(
        [
            (cx - neck, shoulder - h * 0.08),
            (cx + neck, shoulder - h * 0.08),
            (x1, shoulder + h * 0.05),
            (x0, shoulder + h * 0.05),
        ],
        fill=shade(c, 0.85),
    )
    dr.rectangle((x0, shoulder + h * 0.05, x1, y1), fill=shade(c, 0.85))
    dr.rectangle((x0, y0 + h * 0.55, x1, y0 + h * 0.85), fill=(248, 244, 232))
    dr.rectangle(
        (x0 + w * 0.25, y0 + h * 0.6, x1 - w * 0.25, y0 + h * 0.8), fill=rng.choice(PALETTE)
    )


def _packet(dr: ImageDraw.ImageDraw, x0, y0, x1, y1, c, rng) -> None:
    w, h = x1 - x0, y1 - y0
    dr.rounded_rectangle((x0, y0 + h * 0.08, x1, y1), radius=max(1, int(w * 0.25)), fill=c)
    for k in range(int(max(2, w // 3))):  # the crimped seal along the top
        xx = x0 + k * 3
        dr.line((xx, y0, xx, y0 + h * 0.1), fill=shade(c, 0.7))
    dr.rectangle((x0, y0, x1, y0 + h * 0.1), outline=shade(c, 0.7))
    dr.ellipse((x0 + w * 0.2, y0 + h * 0.35, x1 - w * 0.2, y0 + h * 0.75), fill=(250, 235, 190))


def _jar(dr: ImageDraw.ImageDraw, x0, y0, x1, y1, c, rng) -> None:
    w, h = x1 - x0, y1 - y0
    dr.rectangle(
        (x0 + w * 0.1, y0, x1 - w * 0.1, y0 + h * 0.18),
        fill=rng.choice([(200, 40, 40), (230, 200, 60), (40, 40, 40)]),
    )
    dr.rounded_rectangle(
        (x0, y0 + h * 0.18, x1, y1), radius=max(1, int(w * 0.2)), fill=shade(c, 0.7)
    )
    dr.rectangle((x0, y0 + h * 0.45, x1, y0 + h * 0.8), fill=(245, 240, 225))


# (drawer, width m, height m range): what a facing of this kind looks like.
KINDS = (
    (_can, 0.08, (0.11, 0.14)),
    (_carton, 0.1, (0.2, 0.3)),
    (_bottle, 0.08, (0.24, 0.32)),
    (_packet, 0.16, (0.2, 0.28)),
    (_jar, 0.09, (0.13, 0.17)),
)


def grocery_face(seed: int, length_m: float, height_m: float) -> np.ndarray:
    """The long face of a gondola: product levels on shelf lips with price-label strips."""
    rng = random.Random(seed)
    w, h = max(8, int(length_m * PPM)), max(8, int(height_m * PPM))
    img = Image.new("RGB", (w, h), BACK)
    dr = ImageDraw.Draw(img)
    levels = max(2, int(height_m / 0.38))
    base = h - 0.12 * PPM  # the plinth
    dr.rectangle((0, base, w, h), fill=(90, 94, 100))
    step = (base - 0.1 * PPM) / levels
    for k in range(levels):
        floor = base - k * step
        lip = 0.05 * PPM
        x = 2.0
        while x < w - 4:
            draw, pw_m, (lo, hi) = rng.choice(KINDS)
            c = rng.choice(PALETTE)
            ph = min(step - lip - 3, rng.uniform(lo, hi) * PPM)
            pw = pw_m * PPM * rng.uniform(0.9, 1.15)
            n = rng.randint(3, 6)
            start = x
            for _ in range(n):
                if x + pw > w - 2:
                    break
                draw(dr, x, floor - lip - ph, x + pw - 2, floor - lip, c, rng)
                x += pw
            if x > start:  # the price tag under the facing
                tag = TAG_SALE if rng.random() < 0.15 else TAG
                tx = start + 2
                dr.rectangle((tx, floor - lip + 2, tx + 0.07 * PPM, floor - 2), fill=tag)
                dr.rectangle(
                    (tx + 2, floor - lip * 0.45, tx + 0.05 * PPM, floor - lip * 0.3),
                    fill=(40, 40, 40),
                )
            x += rng.uniform(0.01, 0.04) * PPM
        dr.rectangle((0, floor - lip, w, floor), outline=LIP, width=2)
        dr.line((0, floor, w, floor), fill=(120, 124, 130), width=2)
    return np.asarray(img)


def end_cap(seed: int, width_m: float, height_m: float) -> np.ndarray:
    """The short end of a gondola: a promotion display of one stacked product under a
    coloured header board."""
    rng = random.Random(seed ^ 0x5A5A)
    w, h = max(8, int(width_m * PPM)), max(8, int(height_m * PPM))
    img = Image.new("RGB", (w, h), BACK)
    dr = ImageDraw.Draw(img)
    header = rng.choice([(200, 30, 30), (240, 170, 0), (30, 110, 190)])
    dr.rectangle((0, 0, w, 0.22 * h), fill=header)
    dr.rectangle((w * 0.1, 0.05 * h, w * 0.9, 0.17 * h), fill=shade(header, 1.4))
    draw, pw_m, (lo, hi) = rng.choice(KINDS)
    c = rng.choice(PALETTE)
    pw, ph = pw_m * PPM, rng.uniform(lo, hi) * PPM
    y = h - 0.12 * PPM
    dr.rectangle((0, y, w, h), fill=(90, 94, 100))
    while y - ph > 0.25 * h:
        x = 2.0
        while x + pw < w - 2:
            draw(dr, x, y - ph, x + pw - 2, y, c, rng)
            x += pw
        y -= ph + 2
    return np.asarray(img)


def shelf_top(seed: int, w_m: float, d_m: float, ppm: int = 48) -> Image.Image:
    """A gondola's top seen from above: overstock along both long sides, the middle bare."""
    rng = random.Random(seed ^ 0x3C3C)
    w, h = max(8, int(w_m * ppm)), max(8, int(d_m * ppm))
    img = Image.new("RGB", (w, h), (120, 125, 132))
    dr = ImageDraw.Draw(img)
    along_x = w >= h
    n, depth = (w, h) if along_x else (h, w)
    for side in (0, 1):
        t = 3.0
        while t < n - 3:
            c = rng.choice(PALETTE)
            size = rng.uniform(0.12, 0.3) * ppm
            if t + size > n - 3:
                break
            dd = depth * rng.uniform(0.25, 0.4)
            a0 = 2 if side == 0 else depth - dd - 2
            rect = (t, a0, t + size, a0 + dd) if along_x else (a0, t, a0 + dd, t + size)
            if rng.random() < 0.4:  # a tray of cans: their lids
                dr.rectangle(rect, fill=(170, 120, 70))
                r = min(size, dd) / 4
                for i in range(int(size // (2 * r))):
                    for j in range(int(dd // (2 * r))):
                        cx = (t + r + 2 * r * i) if along_x else (a0 + r + 2 * r * j)
                        cy = (a0 + r + 2 * r * j) if along_x else (t + r + 2 * r * i)
                        dr.ellipse(
                            (cx - r * 0.9, cy - r * 0.9, cx + r * 0.9, cy + r * 0.9),
                            fill=(205, 207, 212),
                            outline=(130, 130, 135),
                        )
            else:
                dr.rectangle(rect, fill=c, outline=shade(c, 0.6))
            t += size + rng.uniform(0.02, 0.1) * ppm
    return img
