"""Props that print words: A-frame and wall signs, floor stickers, labelled fallen boxes.

Every text drawn here is recorded on the canvas (:class:`~cors.sim.textures.TextFace`), so
that :mod:`cors.sim.legibility` can say in which views it reads. Hazard symbols are drawn
as the printed labels show them: a toxic skull-free diamond with "!", the corrosion
pictogram (liquid from two tubes onto a hand and a bar), the biohazard trefoil.
"""

from __future__ import annotations

import math
import random

import numpy as np
from PIL import Image, ImageDraw

from cors.sim.primitives import NY, PY, PZ, Box, Cylinder, hex_color, tilt_matrix
from cors.sim.propframe import Frame, Out, box_text, floor_text, shadow
from cors.sim.scene import Prop
from cors.sim.textures import Canvas, blob, fit_text, rgb, text_color_on, text_panel_glyph

TEX_PPM = 400
"""Texture pixels per metre of a sign face."""


def draw_floor_sign(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    w, d = prop.size
    color = prop.get("color", "#f2c200")
    text = prop.get("text", "CAUTION")
    picture = prop.get("picture", "warning")
    panel_h = max(0.68, w * 1.5)
    lean = math.degrees(math.asin(min(0.9, (d / 2) / panel_h)))
    rows = int(panel_h * TEX_PPM)
    face, glyph = text_panel_glyph(
        text,
        (int(w * TEX_PPM), rows),
        rgb(color),
        border=(20, 20, 20),
        picture="" if picture == "none" else picture,
    )
    zc = math.sqrt(max(0.01, panel_h**2 - (d / 2) ** 2)) / 2
    for side, fid in ((-1, NY), (1, PY)):
        panel = Box(
            f.p(0, side * d / 4, zc),
            tilt_matrix(f.yaw, side * lean),
            np.array([w / 2, 0.012, panel_h / 2]),
            hex_color(color),
            textures={fid: face},
        )
        out.append(panel)
        box_text(canvas, prop, panel, fid, text, glyph, rows)
    out.append(f.box(0, 0, w * 0.5, 0.08, 2 * zc - 0.01, 2 * zc + 0.03, (0.15, 0.15, 0.15)))
    shadow(canvas, f, w + 0.1, d + 0.15, 110)


def draw_wall_sign(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    w, d = prop.size
    color = prop.get("color", "#ffffff")
    text = prop.get("text", "NOTICE")
    ph = max(0.4, w * 0.7)
    rows = int(ph * TEX_PPM)
    face, glyph = text_panel_glyph(text, (int(w * TEX_PPM), rows), rgb(color), border=(30, 60, 130))
    if prop.get("mount", "stand") == "wall":
        # A board on the wall above head height (hung there by cors.sim.fitting), leaning
        # out a little at the top so that an overhead camera reads it.
        board = Box(
            f.p(0, 0, 2.05 if prop.get("on_wall") else 1.55),
            tilt_matrix(f.yaw, 12),
            np.array([w / 2, 0.015, ph / 2]),
            hex_color(color),
            textures={NY: face},
        )
        out.append(board)
        box_text(canvas, prop, board, NY, text, glyph, rows)
        return
    # Leaning back like an easel, so that an overhead camera reads it.
    lean = 30
    zc = 0.75 + ph / 2 * math.cos(math.radians(lean))
    board = Box(
        f.p(0, -0.05, zc),
        tilt_matrix(f.yaw, lean),
        np.array([w / 2, 0.015, ph / 2]),
        hex_color(color),
        textures={NY: face, PY: face},
    )
    out.append(board)
    box_text(canvas, prop, board, NY, text, glyph, rows)
    box_text(canvas, prop, board, PY, text, glyph, rows)
    out.append(f.rod((0, 0.05, 0.0), (0, 0.05, zc), 0.04, (0.25, 0.25, 0.28)))
    out.append(f.box(0, 0.05, 0.45, max(0.3, d), 0, 0.03, (0.2, 0.2, 0.22)))
    shadow(canvas, f, w, max(0.4, d), 100)


def draw_floor_sticker(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A sticker printed on the floor: round (square ``size``) or a rounded rectangle, with
    its text and an ``arrow`` pointing up, left or right in the text's own frame, or
    (``shelf``) at the nearest shelf, whichever way the sticker is turned
    (:mod:`cors.sim.fitting` works out ``arrow_angle``)."""
    w, d = prop.size
    color = rgb(prop.get("color", "#e53935"))
    text = prop.get("text", "SALE")
    arrow = prop.get("arrow", "none")
    ppm = canvas.ppm
    pw, ph = max(8, int(w * ppm)), max(8, int(d * ppm))
    pic = Image.new("RGBA", (pw, ph), (0, 0, 0, 0))
    dr = ImageDraw.Draw(pic)
    fg = (*text_color_on(color), 255)
    border = max(2, pw // 25)
    round_ = abs(w - d) < 0.15 * max(w, d)
    if round_:
        dr.ellipse(
            (0, 0, pw - 1, ph - 1), fill=(*color, 255), outline=(255, 255, 255, 255), width=border
        )
        box = [pw * 0.16, ph * 0.25, pw * 0.84, ph * 0.75]
    else:
        dr.rounded_rectangle(
            (0, 0, pw - 1, ph - 1),
            radius=min(pw, ph) // 6,
            fill=(*color, 255),
            outline=(255, 255, 255, 255),
            width=border,
        )
        box = [border * 2, border * 2, pw - border * 2, ph - border * 2]
    t = max(3, int(min(pw, ph) * 0.07))
    if arrow == "up":  # the arrow above the words, pointing along the text's up
        ax, top = (box[0] + box[2]) / 2, box[1]
        length = (box[3] - box[1]) * 0.42
        dr.line((ax, top + t * 3, ax, top + length), fill=fg, width=t)
        dr.polygon([(ax, top), (ax - t * 2, top + t * 3), (ax + t * 2, top + t * 3)], fill=fg)
        box[1] = top + length + t
    elif arrow == "shelf":  # above the words, at the angle the scene worked out (fitting)
        a = math.radians(float(prop.get("arrow_angle", 0.0)))
        ux, uy = math.cos(a), -math.sin(a)  # picture rows run south
        cx, cy = (box[0] + box[2]) / 2, box[1] + (box[3] - box[1]) * 0.22
        half = (box[2] - box[0]) * 0.3
        tip = (cx + ux * half, cy + uy * half)
        back = (tip[0] - ux * t * 3.5, tip[1] - uy * t * 3.5)
        dr.line((cx - ux * half, cy - uy * half, *back), fill=fg, width=int(t * 1.3))
        dr.polygon(
            [
                tip,
                (back[0] - uy * t * 2.4, back[1] + ux * t * 2.4),
                (back[0] + uy * t * 2.4, back[1] - ux * t * 2.4),
            ],
            fill=fg,
        )
        box[1] = cy + max(abs(uy) * half, t * 2.4) + t
    elif arrow in ("left", "right"):  # the arrow under the words
        ay = box[3] - t * 2
        x0, x1 = box[0] + (box[2] - box[0]) * 0.2, box[2] - (box[2] - box[0]) * 0.2
        tip_x, tail_x = (x1, x0) if arrow == "right" else (x0, x1)
        back_x = tip_x - t * 3 if arrow == "right" else tip_x + t * 3
        dr.line((tail_x, ay, back_x, ay), fill=fg, width=t)
        dr.polygon([(tip_x, ay), (back_x, ay - t * 2), (back_x, ay + t * 2)], fill=fg)
        box[3] = ay - t * 2.5
    glyph = fit_text(
        dr,
        text.replace("\\n", "\n"),
        (int(box[0]), int(box[1]), int(box[2]), int(box[3])),
        fg,
    )
    canvas.paste(pic, (f.x, f.y), f.yaw)
    cx, cy = f.xy(0, (ph / 2 - (box[1] + box[3]) / 2) / ppm)
    floor_text(canvas, prop, (cx, cy), f.yaw, text, glyph / ppm)


# --- hazard labels ---------------------------------------------------------------------


def hazard_symbol(kind: str, size: int) -> Image.Image:
    """A hazard label of ``size`` pixels (RGBA): toxic, corrosion or biohazard."""
    img = Image.new("RGBA", (size, size), (0, 0, 0, 0))
    dr = ImageDraw.Draw(img)
    c, r = size / 2, size * 0.48
    lw = max(2, size // 22)
    dark = (15, 15, 15, 255)
    if kind == "biohazard":
        _biohazard(dr, c, c, r * 0.8, dark)
        return img
    fill = (255, 140, 0, 255)
    diamond = [(c, c - r), (c + r, c), (c, c + r), (c - r, c)]
    dr.polygon(diamond, fill=fill, outline=dark, width=lw)
    if kind == "corrosion":
        # Two tubes pour drops: onto a hand (left) and onto a bar (right).
        for sx in (-1, 1):
            x = c + sx * r * 0.28
            dr.polygon(
                [
                    (x - r * 0.1, c - r * 0.55),
                    (x + r * 0.06, c - r * 0.62),
                    (x + r * 0.12, c - r * 0.3),
                    (x - r * 0.04, c - r * 0.24),
                ],
                fill=dark,
            )
            for k in range(2):
                y = c - r * 0.15 + k * r * 0.14
                dr.ellipse((x - r * 0.04, y, x + r * 0.04, y + r * 0.09), fill=dark)
        dr.rectangle((c - r * 0.5, c + r * 0.18, c - r * 0.1, c + r * 0.3), fill=dark)  # hand
        for k in range(4):
            fx = c - r * 0.48 + k * r * 0.1
            dr.rectangle((fx, c + r * 0.1, fx + r * 0.06, c + r * 0.2), fill=dark)
        dr.rectangle((c + r * 0.1, c + r * 0.18, c + r * 0.5, c + r * 0.3), fill=dark)  # bar
        dr.rectangle((c - r * 0.55, c + r * 0.36, c + r * 0.55, c + r * 0.42), fill=dark)
    else:
        fit_text(
            dr, "!", (int(c - r / 3), int(c - r * 0.7), int(c + r / 3), int(c + r * 0.5)), dark
        )
    return img


def _biohazard(dr: ImageDraw.ImageDraw, cx: float, cy: float, r: float, color) -> None:
    """The biohazard trefoil: three crescents around a ring."""
    bg = (0, 0, 0, 0)
    for k in range(3):
        a = math.radians(90 + 120 * k)
        ox, oy = cx + math.cos(a) * r * 0.45, cy - math.sin(a) * r * 0.45
        rr = r * 0.5
        dr.ellipse((ox - rr, oy - rr, ox + rr, oy + rr), fill=color)
    for k in range(3):
        a = math.radians(90 + 120 * k)
        ox, oy = cx + math.cos(a) * r * 0.6, cy - math.sin(a) * r * 0.6
        rr = r * 0.33
        dr.ellipse((ox - rr, oy - rr, ox + rr, oy + rr), fill=bg)
    dr.ellipse(
        (cx - r * 0.33, cy - r * 0.33, cx + r * 0.33, cy + r * 0.33),
        outline=color,
        width=max(2, int(r * 0.1)),
    )
    dr.ellipse((cx - r * 0.12, cy - r * 0.12, cx + r * 0.12, cy + r * 0.12), fill=bg)


def _label_face(
    symbol: str, text: str, size_m: tuple[float, float], bg: tuple[int, int, int]
) -> tuple[np.ndarray, int, int]:
    """A box face printed with a symbol and words: (texture, glyph px, rows)."""
    w_m, h_m = size_m
    w, h = max(16, int(w_m * TEX_PPM)), max(16, int(h_m * TEX_PPM))
    img = Image.new("RGBA", (w, h), (*bg, 255))
    dr = ImageDraw.Draw(img)
    glyph = 0
    if symbol != "none" and text:
        s = int(min(h * 0.95, w * 0.42))
        sym = hazard_symbol(symbol, s)
        img.alpha_composite(sym, (int(w * 0.03), (h - s) // 2))
        glyph = fit_text(
            dr,
            text,
            (int(w * 0.03) + s, int(h * 0.05), w - int(w * 0.02), int(h * 0.95)),
            text_color_on(bg),
        )
    elif symbol != "none":
        s = int(min(w, h) * 0.95)
        img.alpha_composite(hazard_symbol(symbol, s), ((w - s) // 2, (h - s) // 2))
    elif text:
        glyph = fit_text(
            dr, text, (int(w * 0.05), int(h * 0.1), int(w * 0.95), int(h * 0.9)), text_color_on(bg)
        )
    else:
        dr.rectangle((0, h * 0.45, w, h * 0.55), fill=(205, 180, 140, 255))
    return np.asarray(img.convert("RGB")), glyph, h


def draw_fallen_box(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A box on its side with open flaps. ``symbol`` and ``text`` are printed on its top and
    long sides; ``contents`` spill from its open end (products, or the old green liquid)."""
    w, d = prop.size
    hazard = bool(prop.get("hazard", False))
    symbol = prop.get("symbol", "toxic" if hazard else "none")
    text = prop.get("text", "TOXIC" if hazard and "symbol" not in prop.options else "")
    contents = prop.get("contents", "toxic_liquid" if hazard else "products")
    bg = rgb(prop.get("color", "#b58450"))
    height = min(0.45, max(0.3, d * 0.8))
    top, glyph_top, rows_top = _label_face(symbol, text, (w, d), bg)
    side, glyph_side, rows_side = _label_face(symbol, text, (w, height), bg)
    color = tuple(c / 255 for c in bg)
    body = f.box(0, 0, w, d, 0, height, color, textures={PZ: top, NY: side, PY: side})
    out.append(body)
    if text:
        box_text(canvas, prop, body, PZ, text, glyph_top, rows_top)
        box_text(canvas, prop, body, NY, text, glyph_side, rows_side)
        box_text(canvas, prop, body, PY, text, glyph_side, rows_side)
    flap = tuple(c * 0.82 for c in color)
    out.append(f.box(w / 2 + 0.12, -d * 0.25, 0.24, d * 0.45, 0, 0.015, flap))
    out.append(f.box(w / 2 + 0.1, d * 0.28, 0.2, d * 0.4, 0, 0.015, flap))
    shadow(canvas, f, w + 0.12, d + 0.12, 130)
    rng = random.Random(prop.seed)
    if contents == "toxic_liquid":
        cx, cy = f.xy(w / 2 + 0.55, 0)
        outline = blob(cx, cy, 1.0, 0.8, f.yaw, prop.seed)
        canvas.polygon(outline, fill=(150, 200, 40, 215), outline=(90, 130, 20), width=4)
        canvas.wet_draw.polygon(canvas.pts(outline), fill=200)
        for _ in range(3):
            bx, by = f.xy(w / 2 + rng.uniform(0.2, 0.9), rng.uniform(-0.4, 0.4))
            out.append(
                Cylinder(bx, by, 0.05, 0.05, 0, 0.2, (0.92, 0.92, 0.9), top=(1.0, 0.55, 0.0))
            )
    elif contents == "products":
        for _ in range(9):
            lx, ly = w / 2 + rng.uniform(0.1, 0.9), rng.uniform(-0.5, 0.5)
            c = rng.choice(
                [(0.85, 0.2, 0.2), (0.2, 0.45, 0.85), (0.95, 0.8, 0.2), (0.3, 0.7, 0.35)]
            )
            out.append(
                Box.on_floor(*f.xy(lx, ly), 0.14, 0.09, 0, 0.06, c, yaw=f.yaw + rng.uniform(0, 180))
            )
