"""Flat pictures the scene is painted with: floor layers, readable text, surface patterns.

Text uses Pillow's built-in font (``ImageFont.load_default(size=...)``), never a system
font, so that images are the same on every machine. Floor layers are drawn in plan view
(north up) with Pillow and sampled by the ray caster at the floor point each ray hits.
"""

from __future__ import annotations

import math
import random
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from PIL import Image, ImageDraw, ImageFilter, ImageFont

RGB = tuple[int, int, int]


@lru_cache(maxsize=64)
def font(size: int) -> ImageFont.FreeTypeFont | ImageFont.ImageFont:
    """Pillow's built-in font at ``size`` pixels."""
    return ImageFont.load_default(size=max(6, int(size)))


def rgb(value: str) -> RGB:
    value = value.lstrip("#")
    return (int(value[0:2], 16), int(value[2:4], 16), int(value[4:6], 16))


def byte_color(color: tuple[float, float, float]) -> RGB:
    """A float RGB colour (0..1) as 8-bit RGB, each channel truncated."""
    return (int(color[0] * 255), int(color[1] * 255), int(color[2] * 255))


def shade(color: RGB, factor: float) -> RGB:
    r, g, b = (max(0, min(255, round(c * factor))) for c in color)
    return r, g, b


def text_color_on(bg: RGB) -> RGB:
    """Black on light backgrounds, white on dark ones."""
    return (20, 20, 20) if sum(bg) / 3 > 140 else (250, 250, 250)


def _wrap(words: list[str], lines: int) -> list[str]:
    """Words in ``lines`` lines of roughly equal length (greedy)."""
    target = sum(len(w) for w in words) / lines
    out: list[str] = []
    current = ""
    for word in words:
        if current and len(current) + 1 + len(word) > target * 1.15 and len(out) < lines - 1:
            out.append(current)
            current = word
        else:
            current = f"{current} {word}".strip()
    out.append(current)
    return out


def fit_text(
    draw: ImageDraw.ImageDraw,
    text: str,
    box: tuple[int, int, int, int],
    fill: RGB | tuple[int, int, int, int],
    max_size: int | None = None,
) -> int:
    """Draw ``text`` as large as fits, centred in ``box``; long text is wrapped onto the
    number of lines (up to four) that gives the largest letters. Newlines are kept.

    Returns the height in pixels of a capital letter as drawn (what legibility is judged by).
    """
    x0, y0, x1, y1 = box
    w, h = x1 - x0, y1 - y0
    size, lines = _layout(text, w, h, max_size)
    f = font(size)
    line_h = size * 1.1
    top = y0 + (h - line_h * len(lines)) / 2
    for k, line in enumerate(lines):
        draw.text(
            ((x0 + x1) / 2, top + line_h * k + line_h / 2), line, fill=fill, font=f, anchor="mm"
        )
    return cap_height(size)


@lru_cache(maxsize=1024)
def _layout(text: str, w: int, h: int, max_size: int | None) -> tuple[int, list[str]]:
    """The font size and lines of ``text`` fitted into ``w`` x ``h`` pixels (see fit_text)."""
    if "\n" in text:
        layouts = [text.split("\n")]
    else:
        words = text.split()
        layouts = [_wrap(words, n) for n in range(1, min(4, len(words)) + 1)] or [[text]]
    fitted: list[tuple[int, list[str]]] = []
    for lines in layouts:
        size = min(max_size or h, max(6, int(h / len(lines) / 1.1)))
        # Text width grows about linearly with the size: start from the estimate, then step.
        ref = max(_line_width(line, 100) for line in lines)
        if ref > 0:
            size = max(6, min(size, int(w * 0.92 * 100 / ref) + 1))
        while size > 6 and max(_line_width(line, size) for line in lines) > w * 0.92:
            size -= 1
        fitted.append((size, lines))
    return max(fitted, key=lambda fit: fit[0])  # the first of the largest


@lru_cache(maxsize=4096)
def _line_width(line: str, size: int) -> float:
    return font(size).getbbox(line)[2]


@lru_cache(maxsize=64)
def cap_height(size: int) -> int:
    """The pixel height of a capital letter in the built-in font at ``size``."""
    bbox = font(size).getbbox("H")
    return int(bbox[3] - bbox[1])


def text_panel(
    text: str,
    size_px: tuple[int, int],
    bg: RGB,
    *,
    fg: RGB | None = None,
    border: RGB | None = None,
    warning: bool = False,
    picture: str = "",
) -> np.ndarray:
    """A sign face: ``text`` on ``bg``, optionally under a warning triangle or a mop picture."""
    return text_panel_glyph(
        text, size_px, bg, fg=fg, border=border, warning=warning, picture=picture
    )[0]


def text_panel_glyph(
    text: str,
    size_px: tuple[int, int],
    bg: RGB,
    *,
    fg: RGB | None = None,
    border: RGB | None = None,
    warning: bool = False,
    picture: str = "",
) -> tuple[np.ndarray, int]:
    """:func:`text_panel` and the height of its capital letters in texture pixels."""
    if warning and not picture:
        picture = "warning"
    w, h = size_px
    img = Image.new("RGB", (w, h), bg)
    draw = ImageDraw.Draw(img)
    fg = fg or text_color_on(bg)
    pad = max(2, w // 20)
    if border is not None:
        draw.rectangle((0, 0, w - 1, h - 1), outline=border, width=pad)
    text_top = pad
    if picture == "mop":
        s = min(w, h) * 0.62
        mop_pictogram(draw, (w / 2, pad * 2 + s / 2), s, fg)
        text_top = int(pad * 2 + s * 1.08)
    elif picture == "warning":
        s = min(w, h) * 0.38
        cx, top = w / 2, pad * 2
        draw.polygon(
            [(cx, top), (cx - s / 2, top + s * 0.87), (cx + s / 2, top + s * 0.87)],
            outline=fg,
            width=max(2, pad // 2),
        )
        fit_text(
            draw,
            "!",
            (int(cx - s / 4), int(top + s * 0.25), int(cx + s / 4), int(top + s * 0.85)),
            fg,
        )
        text_top = int(top + s * 0.95)
    glyph = fit_text(
        draw, text.replace("\\n", "\n"), (pad * 2, text_top, w - pad * 2, h - pad * 2), fg
    )
    return np.asarray(img), glyph


def mop_pictogram(
    draw: ImageDraw.ImageDraw, center: tuple[float, float], s: float, fg: RGB
) -> None:
    """The "cleaning in progress" pictogram in an ``s``-pixel square: a person mopping (head,
    leaning body, both hands on the handle), the mop's fringed head on the floor, a bucket
    beside it."""
    cx, cy = center
    r = s / 2
    lw = max(2, int(s / 14))
    floor = cy + r * 0.92
    draw.line((cx - r, floor, cx + r, floor), fill=fg, width=max(1, lw // 2))
    # the person, leaning forward to the right
    hx, hy = cx - r * 0.3, cy - r * 0.62
    hr = r * 0.16
    draw.ellipse((hx - hr, hy - hr, hx + hr, hy + hr), fill=fg)
    neck, hip = (hx + r * 0.02, hy + hr * 1.1), (cx - r * 0.42, cy + r * 0.2)
    draw.line((*neck, *hip), fill=fg, width=lw * 2)
    for foot in ((cx - r * 0.62, floor), (cx - r * 0.22, floor)):  # legs apart
        draw.line((*hip, *foot), fill=fg, width=lw + 2)
    # the mop: the handle from above the hands down to the head on the floor, right
    top, mop = (cx - r * 0.2, cy - r * 0.55), (cx + r * 0.3, floor - r * 0.3)
    draw.line((*top, *mop), fill=fg, width=lw)
    shoulder = (neck[0] - r * 0.02, neck[1] + r * 0.1)
    for t in (0.12, 0.4):  # both hands on the handle
        hand = (top[0] + (mop[0] - top[0]) * t, top[1] + (mop[1] - top[1]) * t)
        draw.line((*shoulder, *hand), fill=fg, width=lw)
    head_w = r * 0.22
    draw.rectangle(
        (mop[0] - head_w / 2, mop[1] - lw, mop[0] + head_w / 2, mop[1] + lw / 2), fill=fg
    )
    for k in range(7):  # the strands, fanning out on the floor
        x = mop[0] - head_w / 2 + head_w * k / 6
        draw.line((x, mop[1], mop[0] + r * 0.09 * (k - 3), floor), fill=fg, width=max(1, lw - 1))
    # the bucket with its wringer, at the right
    bx0, bx1, by0 = cx + r * 0.55, cx + r * 0.95, floor - r * 0.42
    draw.polygon(
        [(bx0, by0), (bx1, by0), (bx1 - r * 0.05, floor), (bx0 + r * 0.05, floor)], fill=fg
    )
    draw.arc(
        (bx0 + r * 0.04, by0 - r * 0.22, bx1 - r * 0.04, by0 + r * 0.16),
        180,
        360,
        fill=fg,
        width=max(1, lw // 2),
    )


@dataclass
class Layer:
    """A plan-view picture of the floor over ``rect``: colour, coverage and wetness."""

    rect: tuple[float, float, float, float]
    ppm: float
    rgba: np.ndarray
    """(rows, cols, 4) uint8, row 0 at the north edge."""
    wet: np.ndarray | None = None
    """(rows, cols) uint8 — how glossy each texel is (puddles, spills)."""
    _rgb_f: np.ndarray | None = None

    def contains(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        x0, y0, x1, y1 = self.rect
        return (x >= x0) & (x < x1) & (y >= y0) & (y < y1)

    def _texels(self, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        x0, _, _, y1 = self.rect
        rows, cols = self.rgba.shape[:2]
        j = np.clip(((x - x0) * self.ppm).astype(np.int32), 0, cols - 1)
        i = np.clip(((y1 - y) * self.ppm).astype(np.int32), 0, rows - 1)
        return i, j

    def sample_all(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Float RGB at every floor point (clamped to the layer's edge outside it)."""
        i, j = self._texels(x, y)
        return self.rgb_f[i, j]

    def sample_at(
        self, x: np.ndarray, y: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
        """``(rgb, alpha, wet or None)`` at floor points inside the layer."""
        i, j = self._texels(x, y)
        texel = self.rgba[i, j].astype(np.float32) * np.float32(1 / 255)
        wet = (
            self.wet[i, j].astype(np.float32) * np.float32(1 / 255)
            if self.wet is not None
            else None
        )
        return texel[:, :3], texel[:, 3], wet

    @property
    def rgb_f(self) -> np.ndarray:
        if self._rgb_f is None:
            self._rgb_f = self.rgba[:, :, :3].astype(np.float32) / 255
        return self._rgb_f


@dataclass(frozen=True)
class TextFace:
    """A printed text in the world: its centre, the unit vectors along its baseline
    (``right``) and up its letters (``up``), and the height of a capital letter (metres)."""

    text: str
    center: tuple[float, float, float]
    right: tuple[float, float, float]
    up: tuple[float, float, float]
    glyph_m: float
    prop: int = -1
    """The index of the prop that prints it, in its situation's list."""


class Canvas:
    """Pillow drawing on a floor layer in world metres (north up)."""

    def __init__(
        self, rect: tuple[float, float, float, float], ppm: float, base: RGB | None = None
    ):
        self.rect = rect
        self.ppm = ppm
        x0, y0, x1, y1 = rect
        self.size = (max(1, math.ceil((x1 - x0) * ppm)), max(1, math.ceil((y1 - y0) * ppm)))
        fill = (*base, 255) if base is not None else (0, 0, 0, 0)
        self.image = Image.new("RGBA", self.size, fill)
        self.draw = ImageDraw.Draw(self.image)
        self.shadow = Image.new("L", self.size, 0)
        self.shadow_draw = ImageDraw.Draw(self.shadow)
        self.wet = Image.new("L", self.size, 0)
        self.wet_draw = ImageDraw.Draw(self.wet)
        self.texts: list[TextFace] = []
        """The printed texts drawn (by prop drawers), for legibility checks."""

    def px(self, x: float, y: float) -> tuple[float, float]:
        return ((x - self.rect[0]) * self.ppm, (self.rect[3] - y) * self.ppm)

    def pts(self, points: Sequence[tuple[float, float]]) -> list[tuple[float, float]]:
        return [self.px(x, y) for x, y in points]

    def polygon(
        self, points, fill: RGB | tuple[int, int, int, int], outline=None, width: int = 1
    ) -> None:
        self.draw.polygon(self.pts(points), fill=fill, outline=outline, width=width)

    def shadow_polygon(self, points, strength: int = 150) -> None:
        self.shadow_draw.polygon(self.pts(points), fill=strength)

    def paste(self, picture: Image.Image, center: tuple[float, float], rotation: float) -> None:
        """Paste an RGBA picture (already at this canvas's scale) rotated about its centre."""
        pic = picture.rotate(rotation, resample=Image.Resampling.BICUBIC, expand=True)
        cx, cy = self.px(*center)
        self.image.alpha_composite(pic, (round(cx - pic.width / 2), round(cy - pic.height / 2)))

    def finish(self, shadow_blur_m: float = 0.06) -> Layer:
        """Composite the blurred shadows under what was drawn and return the layer."""
        shadow = self.shadow.filter(ImageFilter.GaussianBlur(max(1.0, shadow_blur_m * self.ppm)))
        dark = Image.new("RGBA", self.size, (0, 0, 0, 0))
        dark.putalpha(shadow)
        if self.image.getchannel("A").getextrema()[0] == 255:  # an opaque base: shadows darken it
            out = Image.alpha_composite(self.image, dark)
        else:
            out = Image.alpha_composite(dark, self.image)
        wet = np.asarray(self.wet)
        return Layer(self.rect, self.ppm, np.asarray(out).copy(), wet if wet.any() else None)


def rotated_rect(
    cx: float, cy: float, w: float, d: float, rotation: float
) -> list[tuple[float, float]]:
    """Corners of a ``w`` x ``d`` rectangle centred at ``(cx, cy)``, turned ``rotation`` degrees."""
    a = math.radians(rotation)
    c, s = math.cos(a), math.sin(a)
    out = []
    for lx, ly in ((-w / 2, -d / 2), (w / 2, -d / 2), (w / 2, d / 2), (-w / 2, d / 2)):
        out.append((cx + lx * c - ly * s, cy + lx * s + ly * c))
    return out


def blob(
    cx: float,
    cy: float,
    w: float,
    d: float,
    rotation: float,
    seed: int,
    points: int = 28,
    roughness: float = 0.25,
) -> list[tuple[float, float]]:
    """An irregular closed outline roughly ``w`` x ``d`` (puddles, spills)."""
    rng = random.Random(seed)
    a = math.radians(rotation)
    c, s = math.cos(a), math.sin(a)
    harmonics = [
        (k, rng.uniform(-roughness, roughness) / k**0.7, rng.uniform(0, 2 * math.pi))
        for k in range(2, 6)
    ]
    out = []
    for i in range(points):
        t = 2 * math.pi * i / points
        r = 1 + sum(amp * math.sin(k * t + ph) for k, amp, ph in harmonics)
        lx, ly = r * w / 2 * math.cos(t), r * d / 2 * math.sin(t)
        out.append((cx + lx * c - ly * s, cy + lx * s + ly * c))
    return out
