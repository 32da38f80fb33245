"""Props of rooms and small things on the floor: beds, sofas, curtains, tills, tables,
desks, printers, pallets, luggage; cups, bowls, bottles, canisters, granules, syringes,
swabs, napkins.

Drawn in the prop's own frame (:mod:`cors.sim.propframe`); a bed or a sofa lays its
``occupant`` (a person of that role) on top, head at the pillow end (local ``+y`` for a
bed, ``-x`` for a sofa).
"""

from __future__ import annotations

import math
import random

import numpy as np
from PIL import Image, ImageDraw

import cors.sim.liquids as liquids
from cors.sim.people import draw_person
from cors.sim.primitives import (
    NY,
    PY,
    PZ,
    Box,
    Ellipsoid,
    hex_color,
    scaled,
    tilt_matrix,
    unit_color,
)
from cors.sim.propframe import Frame, Out, color_of, shadow
from cors.sim.scene import Prop
from cors.sim.textures import RGB, Canvas, blob, byte_color, rgb, rotated_rect, shade


def lifted(solids: Out, dz: float) -> Out:
    """The same solids raised by ``dz`` metres (a person on a ladder step, on a bed)."""
    for solid in solids:
        solid.lift(dz)
    return solids


def _occupant(prop: Prop, out: Out, canvas: Canvas, xy, rotation: float, z: float) -> None:
    role = prop.get("occupant", "patient")
    if role == "none":
        return
    person = Prop(
        "person",
        xy,
        (0.5, 0.35),
        rotation,
        {"pose": "lying", "role": role, "eyes": prop.get("eyes", "closed")},
        prop.seed,
        prop.index,
    )
    sub: Out = []
    draw_person(person, Frame(person), sub, Canvas((0, 0, 1, 1), 1))
    out.extend(lifted(sub, z))


def draw_bed(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A hospital bed: frame on wheels, mattress, pillow, blanket, head- and footboard."""
    w, d = prop.size
    metal, white = (0.72, 0.75, 0.78), (0.96, 0.96, 0.95)
    out.append(f.box(0, 0, w, d, 0.3, 0.42, metal))
    for lx in (-w * 0.42, w * 0.42):
        for ly in (-d * 0.44, d * 0.44):
            out.append(f.cyl(lx, ly, 0.04, 0.04, 0, 0.3, (0.2, 0.2, 0.22)))
    out.append(f.box(0, 0, w * 0.96, d * 0.97, 0.42, 0.56, white))
    out.append(f.box(0, d / 2 - 0.03, w, 0.05, 0.3, 1.0, hex_color("#8aa1b1")))
    out.append(f.box(0, -d / 2 + 0.03, w, 0.05, 0.3, 0.85, hex_color("#8aa1b1")))
    for side in (-1, 1):  # side rails
        out.append(f.box(side * w / 2, d * 0.1, 0.03, d * 0.45, 0.62, 0.66, metal))
    out.append(f.ell(0, d / 2 - 0.28, 0.62, w * 0.33, 0.17, 0.07, white))
    _occupant(prop, out, canvas, f.xy(0, d / 2 - 0.75), f.yaw, 0.5)
    blanket = hex_color("#7fa7c9")
    out.append(f.box(0, -d * 0.12, w * 0.94, d * 0.68, 0.56, 0.67, blanket))
    out.append(f.box(0, d * 0.22, w * 0.94, 0.08, 0.56, 0.7, shade_f(blanket, 1.15)))
    shadow(canvas, f, w + 0.15, d + 0.15, 120)


def shade_f(color, factor):
    return tuple(min(1.0, c * factor) for c in color)


def draw_sofa(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A sofa: seat, back along local -y, two arms; an occupant lies along it."""
    w, d = prop.size
    color = color_of(prop, "#4a5a78")
    dark = shade_f(color, 0.75)
    out.append(f.box(0, 0.05, w - 0.3, d - 0.2, 0.1, 0.45, color))
    out.append(f.box(0, -d / 2 + 0.1, w, 0.2, 0.1, 0.85, dark))
    for side in (-1, 1):
        out.append(f.box(side * (w / 2 - 0.08), 0.0, 0.16, d, 0.1, 0.62, dark))
    for lx in (-w * 0.4, w * 0.4):
        out.append(f.box(lx, 0, 0.06, d * 0.8, 0, 0.1, (0.15, 0.12, 0.1)))
    out.append(f.ell(-w / 2 + 0.32, 0.05, 0.52, 0.16, 0.2, 0.07, (0.93, 0.9, 0.82)))  # cushion
    _occupant(prop, out, canvas, f.xy(0.05, 0.05), f.yaw - 90, 0.38)
    shadow(canvas, f, w + 0.1, d + 0.1, 120)


def draw_curtain(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A ceiling rail across the prop's width with a pleated curtain hanging from it:
    ``drawn`` open (bunched at one end), half or closed."""
    w, _ = prop.size
    color = rgb(prop.get("color", "#9cc7d8"))
    frac = {"open": 0.15, "half": 0.5, "closed": 1.0}[prop.get("drawn", "half")]
    out.append(f.rod((-w / 2, 0, 2.25), (w / 2, 0, 2.25), 0.04, (0.75, 0.77, 0.8)))
    cw = w * frac
    pleats = Image.new("RGB", (max(8, int(cw * 60)), 40), color)
    dr = ImageDraw.Draw(pleats)
    for k in range(0, pleats.width, 9):
        dr.rectangle((k, 0, k + 3, 40), fill=shade(color, 0.78))
    tex = np.asarray(pleats)
    cloth = unit_color(color)
    if frac >= 1.0:
        out.append(
            f.box(-w / 2 + cw / 2, 0, cw, 0.06, 0.35, 2.2, cloth, textures={NY: tex, PY: tex})
        )
    else:
        # Drawn back: the cloth bunched in deep folds on its part of the rail (panels
        # turned in and out like an accordion), the rail's rest bare with its empty rings.
        n = max(3, int(cw / 0.12))
        pw = cw / n
        for k in range(n):
            cx, cy = f.xy(-w / 2 + pw * (k + 0.5), 0)
            turn = 40 if k % 2 else -40
            tone = cloth if k % 2 else scaled(cloth, 0.8)
            out.append(
                Box.on_floor(
                    cx, cy, pw / math.cos(math.radians(40)), 0.03, 0.35, 2.2, tone, yaw=f.yaw + turn
                )
            )
        for k in range(int((w - cw) / 0.15)):
            out.append(
                f.cyl(-w / 2 + cw + 0.08 + 0.15 * k, 0, 0.02, 0.02, 2.18, 2.24, (0.6, 0.62, 0.66))
            )
    shadow(canvas, f, cw, 0.3, 60, lx=-w / 2 + cw / 2)


def draw_till(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A checkout counter, the customer's side at local +y, the cashier's at -y: a belt with
    groceries on it (-x), a register whose screen faces the cashier, a card terminal towards
    the customer, and a bagging area with two open carrier bags (+x)."""
    w, d = prop.size
    out.append(f.box(0, 0, w, d, 0, 0.88, hex_color("#3b6ea8"), faces={PZ: hex_color("#d9dde2")}))
    belt_x0, belt_x1 = -w / 2 + 0.04, w * 0.12
    bx, bw = (belt_x0 + belt_x1) / 2, belt_x1 - belt_x0
    out.append(f.box(bx, 0.04, bw, d * 0.5, 0.88, 0.905, (0.1, 0.1, 0.1)))
    for k in range(3):  # the belt's dividing bars and its rollers' lines
        out.append(
            f.box(
                belt_x0 + bw * (k + 0.5) / 3, 0.04, 0.015, d * 0.5, 0.905, 0.91, (0.22, 0.22, 0.22)
            )
        )
    rng = random.Random(prop.seed)
    goods = ["#e53935", "#fdd835", "#43a047", "#1e88e5", "#fb8c00", "#f5f5f5"]
    x = belt_x0 + 0.08
    while x < belt_x1 - 0.1:  # groceries on the belt: cartons, a bottle, a tin
        c = hex_color(rng.choice(goods))
        if rng.random() < 0.3:
            out.append(
                f.cyl(
                    x,
                    0.04 + rng.uniform(-0.06, 0.06),
                    0.04,
                    0.04,
                    0.905,
                    1.14,
                    c,
                    top=(0.9, 0.9, 0.9),
                )
            )
            x += 0.12
        else:
            gw, gh = rng.uniform(0.1, 0.16), rng.uniform(0.08, 0.2)
            out.append(
                f.box(
                    x,
                    0.04 + rng.uniform(-0.05, 0.05),
                    gw,
                    0.1,
                    0.905,
                    0.905 + gh,
                    c,
                    faces={PZ: shade_f(c, 1.2)},
                )
            )
            x += gw + 0.05
    # The register on the cashier's side: a drawer base, a screen on a stem facing the cashier.
    rx = w * 0.25
    out.append(f.box(rx, -d * 0.28, 0.34, 0.26, 0.88, 1.0, (0.8, 0.8, 0.82)))
    out.append(f.box(rx, -d * 0.28 - 0.13, 0.3, 0.01, 0.9, 0.98, (0.55, 0.55, 0.58)))
    out.append(f.rod((rx, -d * 0.25, 1.0), (rx, -d * 0.25, 1.16), 0.035, (0.2, 0.2, 0.2)))
    out.append(
        Box(
            f.p(rx, -d * 0.27, 1.24),
            tilt_matrix(f.yaw, -15),
            np.array([0.15, 0.015, 0.11]),
            (0.18, 0.18, 0.2),
            faces={NY: hex_color("#4fa3e0")},
        )
    )
    out.append(
        Box(
            f.p(rx - 0.21, -d * 0.25, 0.93),
            tilt_matrix(f.yaw, -10),
            np.array([0.05, 0.1, 0.006]),
            (0.15, 0.15, 0.17),
        )
    )  # the scanner window
    # A card terminal on a stand at the customer's edge, its keys and screen up.
    out.append(f.rod((rx, d * 0.32, 0.88), (rx, d * 0.36, 1.0), 0.03, (0.2, 0.2, 0.2)))
    out.append(
        Box(
            f.p(rx, d * 0.38, 1.03),
            tilt_matrix(f.yaw + 180, -40),
            np.array([0.05, 0.09, 0.02]),
            (0.1, 0.1, 0.11),
            faces={PZ: hex_color("#66bb6a")},
        )
    )
    # The bagging area: a lower shelf at the end with two open carrier bags on it, goods
    # standing up out of their open mouths, their handle loops up.
    gx = w / 2 - 0.2
    out.append(f.box(gx, 0.0, 0.36, d * 0.9, 0.78, 0.8, (0.75, 0.77, 0.8)))
    white = (0.97, 0.97, 0.95)
    for j, (by, bagged) in enumerate(
        ((-d * 0.2, ("#43a047", "#e53935")), (d * 0.2, ("#fdd835", "#1e88e5")))
    ):
        out.append(f.box(gx, by, 0.26, 0.17, 0.8, 1.1, white, faces={PZ: (0.3, 0.27, 0.24)}))
        out.append(
            f.box(gx, by, 0.28, 0.19, 1.08, 1.1, (0.88, 0.88, 0.86), faces={PZ: (0.3, 0.27, 0.24)})
        )
        for k, good in enumerate(bagged):
            out.append(
                f.box(gx - 0.06 + k * 0.12, by, 0.08, 0.08, 1.0, 1.19 - 0.04 * j, hex_color(good))
            )
        for side in (-1, 1):  # a handle loop on each long rim, up from both ends
            y = by + side * 0.08
            out.append(f.rod((gx - 0.1, y, 1.1), (gx, y, 1.24), 0.014, (0.9, 0.9, 0.88)))
            out.append(f.rod((gx + 0.1, y, 1.1), (gx, y, 1.24), 0.014, (0.9, 0.9, 0.88)))
    shadow(canvas, f, w + 0.1, d + 0.1, 120)


def draw_piano(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """An upright piano: its keyboard faces local +y, a music stand above the keys."""
    w, d = prop.size
    black = (0.07, 0.07, 0.08)
    out.append(f.box(0, -d * 0.15, w, d * 0.7, 0, 1.25, black))
    keys = Image.new("RGB", (104, 12), (245, 245, 240))
    dr = ImageDraw.Draw(keys)
    for k in range(52):
        dr.line((k * 2, 0, k * 2, 12), fill=(120, 120, 120))
        if k % 7 not in (2, 6):
            dr.rectangle((k * 2 + 1, 0, k * 2 + 2, 7), fill=(10, 10, 10))
    out.append(
        f.box(0, d * 0.3, w * 0.92, d * 0.3, 0.7, 0.76, black, textures={PZ: np.asarray(keys)})
    )
    out.append(
        Box(
            f.p(0, d * 0.15, 0.95),
            tilt_matrix(f.yaw, -15),
            np.array([0.3, 0.01, 0.12]),
            (0.95, 0.95, 0.92),
        )
    )
    shadow(canvas, f, w + 0.1, d + 0.1, 130)


def draw_table(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A dining table with a cloth; ``items``: plates and glasses, a lamp, or a menu card."""
    w, d = prop.size
    items = prop.get("items", "plates")
    out.append(
        f.box(0, 0, w, d, 0.72, 0.76, hex_color("#f1ede4"), faces={PZ: hex_color("#f7f3ea")})
    )
    out.append(f.cyl(0, 0, 0.05, 0.05, 0, 0.72, (0.2, 0.15, 0.1)))
    out.append(f.cyl(0, 0, 0.25, 0.25, 0, 0.03, (0.2, 0.15, 0.1)))
    if items == "plates":
        for lx, ly in ((-w * 0.25, -d * 0.25), (w * 0.25, d * 0.25)):
            out.append(
                f.cyl(lx, ly, 0.12, 0.12, 0.76, 0.78, (0.98, 0.98, 0.98), top=(0.92, 0.92, 0.9))
            )
            out.append(f.cyl(lx + 0.12, ly - 0.08, 0.03, 0.03, 0.76, 0.88, (0.8, 0.88, 0.92)))
    elif items == "lamp":
        out.append(f.cyl(0, 0, 0.06, 0.06, 0.76, 0.8, (0.2, 0.2, 0.2)))
        out.append(f.rod((0, 0, 0.8), (0, 0, 1.05), 0.025, (0.2, 0.2, 0.2)))
        out.append(
            f.cyl(0, 0, 0.14, 0.14, 1.0, 1.16, hex_color("#f3d98a"), top=hex_color("#fff4c8"))
        )
    elif items == "menu":
        out.append(
            Box(
                f.p(0, 0, 0.86),
                tilt_matrix(f.yaw, 10),
                np.array([0.08, 0.01, 0.1]),
                (0.5, 0.1, 0.1),
            )
        )
    shadow(canvas, f, w + 0.1, d + 0.1, 100)


def draw_desk(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """An office desk; with ``laptop`` an open laptop on it facing local -y."""
    w, d = prop.size
    out.append(f.box(0, 0, w, d, 0.72, 0.75, hex_color("#cdb89a")))
    for lx in (-w / 2 + 0.04, w / 2 - 0.04):
        out.append(f.box(lx, 0, 0.04, d * 0.9, 0, 0.72, (0.3, 0.3, 0.32)))
    if prop.get("laptop", True):
        out.append(
            f.box(
                0, -0.05, 0.34, 0.24, 0.75, 0.77, (0.25, 0.26, 0.28), faces={PZ: (0.15, 0.15, 0.16)}
            )
        )
        out.append(
            Box(
                f.p(0, 0.09, 0.88),
                tilt_matrix(f.yaw, 15),
                np.array([0.17, 0.008, 0.11]),
                (0.25, 0.26, 0.28),
                faces={NY: hex_color("#5aa9e6")},
            )
        )
    shadow(canvas, f, w + 0.1, d + 0.1, 100)


def draw_host_desk(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A restaurant's host stand: a tall dark-wood podium, its slanted top towards local -y
    (where the host stands), an open reservation book and a small lamp on it; guests queue
    on its +y side."""
    w, d = prop.size
    wood, dark = hex_color("#5d3a1f"), hex_color("#3b2412")
    out.append(f.box(0, 0, w, d, 0, 0.08, dark))
    out.append(f.box(0, 0, w * 0.9, d * 0.8, 0.08, 1.0, wood, faces={PY: shade_f(wood, 1.15)}))
    for k in range(2):  # panels on the guests' face
        out.append(
            f.box(
                0, d * 0.4 + 0.005, w * 0.7, 0.01, 0.2 + k * 0.4, 0.5 + k * 0.4, shade_f(wood, 0.75)
            )
        )
    top = Box(f.p(0, 0, 1.07), tilt_matrix(f.yaw, 15), np.array([w / 2, d / 2, 0.03]), dark)
    out.append(top)
    book = Image.new("RGB", (60, 40), (245, 240, 225))
    dr = ImageDraw.Draw(book)
    dr.line((30, 0, 30, 40), fill=(120, 100, 80), width=2)
    for row in range(6, 38, 5):  # rows of names and times: lines, not words
        dr.line((4, row, 26, row), fill=(90, 90, 100))
        dr.line((34, row, 56, row), fill=(90, 90, 100))
    out.append(
        Box(
            f.p(0, 0, 1.105),
            tilt_matrix(f.yaw, 15),
            np.array([w * 0.32, d * 0.32, 0.006]),
            (0.96, 0.94, 0.88),
            textures={PZ: np.asarray(book)},
        )
    )
    out.append(f.rod((w * 0.38, d * 0.3, 1.1), (w * 0.38, d * 0.3, 1.35), 0.02, (0.75, 0.65, 0.3)))
    out.append(
        f.cyl(
            w * 0.38,
            d * 0.3,
            0.07,
            0.07,
            1.32,
            1.42,
            hex_color("#f3d98a"),
            top=hex_color("#fff4c8"),
        )
    )
    shadow(canvas, f, w + 0.1, d + 0.1, 130)


def draw_printer(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """An office printer on its cabinet: paper trays, an output tray with sheets, a panel."""
    w, d = prop.size
    grey, dark = (0.85, 0.86, 0.87), (0.35, 0.37, 0.4)
    out.append(f.box(0, 0, w, d, 0.05, 0.6, dark))
    for k in range(2):
        out.append(
            f.box(0, d / 2, w * 0.9, 0.01, 0.12 + k * 0.22, 0.3 + k * 0.22, shade_f(dark, 1.3))
        )
    out.append(f.box(0, 0, w, d, 0.6, 1.0, grey))
    out.append(f.box(0, 0.02, w * 0.7, d * 0.6, 1.0, 1.01, (0.2, 0.2, 0.22)))
    out.append(f.box(0, 0.02, 0.21, 0.297, 1.01, 1.02, (0.99, 0.99, 0.99)))
    out.append(
        Box(
            f.p(w * 0.3, d * 0.4, 1.02),
            tilt_matrix(f.yaw, -30),
            np.array([0.08, 0.01, 0.05]),
            (0.2, 0.2, 0.2),
            faces={PY: hex_color("#6fcf97")},
        )
    )
    shadow(canvas, f, w + 0.1, d + 0.1, 120)


def draw_pallet(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A wooden pallet of slats; with ``load: boxes`` stacked cartons wrapped in film."""
    w, d = prop.size
    wood = hex_color("#c19a6b")
    for k in range(3):
        out.append(f.box(-w / 2 + 0.05 + k * (w - 0.1) / 2, 0, 0.1, d, 0, 0.1, shade_f(wood, 0.8)))
    for k in range(7):
        out.append(f.box(0, -d / 2 + 0.05 + k * (d - 0.1) / 6, w, 0.09, 0.1, 0.14, wood))
    if prop.get("load", "boxes") == "boxes":
        rng = random.Random(prop.seed)
        for layer in range(3):
            for i in range(3):
                for j in range(2):
                    c = shade_f(hex_color("#b58450"), rng.uniform(0.85, 1.05))
                    out.append(
                        f.box(
                            -w / 3 + i * w / 3,
                            -d / 4 + j * d / 2,
                            w / 3 - 0.02,
                            d / 2 - 0.02,
                            0.14 + layer * 0.35,
                            0.48 + layer * 0.35,
                            c,
                        )
                    )
    shadow(canvas, f, w + 0.1, d + 0.1, 130)


def draw_luggage_trolley(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """An airport luggage trolley: a frame on wheels, a handle, two suitcases and a bag."""
    w, d = prop.size
    metal = (0.7, 0.72, 0.75)
    out.append(f.box(0, 0, w, d, 0.18, 0.22, metal))
    for lx in (-w * 0.4, w * 0.4):
        for ly in (-d * 0.4, d * 0.4):
            out.append(f.cyl(lx, ly, 0.06, 0.06, 0, 0.18, (0.1, 0.1, 0.1)))
        out.append(f.rod((lx, -d / 2, 0.2), (lx, -d / 2 - 0.1, 1.05), 0.035, metal))
    out.append(
        f.rod((-w / 2, -d / 2 - 0.1, 1.05), (w / 2, -d / 2 - 0.1, 1.05), 0.04, hex_color("#c62828"))
    )
    out.append(f.box(0, d * 0.1, w * 0.85, d * 0.6, 0.22, 0.5, hex_color("#1e3a5f")))
    out.append(f.box(0, d * 0.05, w * 0.75, d * 0.5, 0.5, 0.72, hex_color("#8e2430")))
    out.append(f.ell(0, d * 0.05, 0.8, w * 0.3, d * 0.18, 0.08, hex_color("#2f2f2f")))
    shadow(canvas, f, w + 0.1, d + 0.2, 120)


def draw_suitcase(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    w, d = prop.size
    color = color_of(prop, "#37474f")
    out.append(f.box(0, 0, w, d, 0.05, 0.7, color))
    for k in range(3):
        out.append(
            f.box(-w / 2 + w * (k + 1) / 4, d / 2, 0.02, 0.01, 0.08, 0.67, shade_f(color, 0.7))
        )
    out.append(f.rod((-0.08, 0, 0.7), (-0.08, 0, 0.95), 0.02, (0.2, 0.2, 0.2)))
    out.append(f.rod((0.08, 0, 0.7), (0.08, 0, 0.95), 0.02, (0.2, 0.2, 0.2)))
    out.append(f.rod((-0.09, 0, 0.95), (0.09, 0, 0.95), 0.03, (0.15, 0.15, 0.15)))
    shadow(canvas, f, w + 0.05, d + 0.05, 120)


# --- small things on the floor ----------------------------------------------------------


def _liquid(
    canvas: Canvas, center: tuple[float, float], w, d, yaw, seed, color: RGB, clear: bool
) -> None:
    """A pool: coloured (opaque) or clear (the floor shows through, only its sheen and rim)."""
    outline = blob(*center, w, d, yaw, seed, roughness=0.3)
    if clear:
        canvas.polygon(outline, fill=(235, 245, 250, 70), outline=(120, 140, 150, 160), width=3)
        canvas.wet_draw.polygon(canvas.pts(outline), fill=255)
    else:
        canvas.polygon(outline, fill=(*color, 225), outline=(*shade(color, 0.7), 240), width=3)
        canvas.wet_draw.polygon(canvas.pts(outline), fill=130)


def _leak(
    prop: Prop, f: Frame, canvas: Canvas, mouth_lx: float, length: float, width: float
) -> None:
    """With ``leaking``: the named liquid runs out of the mouth (local ``+x``) onto the floor."""
    name = prop.get("leaking", "none")
    if name == "none":
        return
    liquids.stream(
        canvas,
        f.xy(mouth_lx, 0),
        f.xy(mouth_lx + length, 0),
        width,
        liquids.LIQUIDS[name],
        prop.seed,
    )


def draw_cup(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A cup; ``on_side``: lying on its side, its open mouth (a white rim round a dark
    inside) towards local +x; ``leaking``: liquid trails from the mouth."""
    r = max(prop.size) / 2
    color = color_of(prop, "#f5f5f5")
    if prop.get("on_side", True):
        _leak(prop, f, canvas, r * 1.1, 0.35, 2.2 * r)
        out.append(f.rod((-r * 1.1, 0, r), (r * 1.05, 0, r), 1.7 * r, color))
        out.append(
            Ellipsoid(f.p(0, 0, r), tilt_matrix(f.yaw, 0), np.array([r * 1.12, r, r]), color)
        )
        out.append(
            f.rod((-r * 1.15, 0, r), (-r * 1.05, 0, r), 1.6 * r, shade_f(color, 0.85))
        )  # base
        out.append(
            Box(
                f.p(r * 1.07, 0, r),
                tilt_matrix(f.yaw + 90, 90),
                np.array([r * 1.0, r * 1.0, 0.004]),
                shade_f(color, 0.97),
            )
        )  # the rim
        out.append(
            Box(
                f.p(r * 1.09, 0, r),
                tilt_matrix(f.yaw + 90, 90),
                np.array([r * 0.8, r * 0.8, 0.004]),
                (0.3, 0.2, 0.12),
            )
        )  # the dark inside
        out.append(
            f.rod((-r * 0.5, r * 1.0, r * 1.3), (r * 0.5, r * 1.0, r * 1.3), r * 0.3, color)
        )  # handle
        out.append(
            f.rod((-r * 0.5, r * 0.7, r * 1.3), (-r * 0.5, r * 1.0, r * 1.3), r * 0.3, color)
        )
        out.append(f.rod((r * 0.5, r * 0.7, r * 1.3), (r * 0.5, r * 1.0, r * 1.3), r * 0.3, color))
    else:
        out.append(f.cyl(0, 0, r, r, 0, 2.2 * r, color, top=(0.3, 0.2, 0.12)))
    shadow(canvas, f, 2.6 * r, 2.2 * r, 110)


def draw_bowl(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A bowl; ``upside_down``: a wide dome on its rim, the foot ring on top, a dark gap
    under the rim's edge; ``spoon``: a spoon lies beside it."""
    r = max(prop.size) / 2
    color = color_of(prop, "#fafafa")
    if prop.get("upside_down", True):
        canvas.polygon(
            blob(f.x, f.y, 2.1 * r, 2.1 * r, 0, 1, points=24, roughness=0.0), fill=(70, 60, 50, 200)
        )  # the shade right under the rim
        out.append(f.cyl(0, 0, r, r, 0.0, r * 0.12, shade_f(color, 0.9), top=color))  # rim
        out.append(f.ell(0, 0, r * 0.1, r * 0.97, r * 0.97, r * 0.5, color))
        out.append(
            f.cyl(
                0,
                0,
                r * 0.42,
                r * 0.42,
                r * 0.45,
                r * 0.62,
                shade_f(color, 0.8),
                top=shade_f(color, 0.93),
            )
        )  # foot ring
        out.append(
            f.cyl(
                0,
                0,
                r * 0.33,
                r * 0.33,
                r * 0.45,
                r * 0.625,
                shade_f(color, 0.88),
                top=shade_f(color, 0.84),
            )
        )  # inside the ring
    else:
        out.append(f.cyl(0, 0, r, r, 0, r * 0.5, color, top=(0.85, 0.45, 0.15)))
    if prop.get("spoon", False):  # a soup spoon dropped beside it (local +x)
        steel = (0.78, 0.8, 0.84)
        out.append(f.ell(r * 1.55, -r * 0.2, 0.0, r * 0.32, r * 0.22, 0.012, steel))
        out.append(f.rod((r * 1.85, -r * 0.25, 0.008), (r * 3.0, -r * 0.5, 0.012), 0.016, steel))
        canvas.shadow_polygon(f.rect(r * 2.2, -r * 0.4, r * 1.6, r * 0.3), 90)
    shadow(canvas, f, 2.4 * r, 2.4 * r, 150)


def draw_bottle(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A bottle, upright or on its side (neck towards local +x). ``style``: plain (a small
    bottle with a coloured cap) or oil (a tall clear yellow bottle with a green label and a
    sunflower on it). ``cracked``: a jagged black crack, a piece broken out of its side
    lying beside it, liquid leaking from the crack. ``leaking``: liquid runs from its mouth."""
    r = max(prop.size) / 2
    style = prop.get("style", "plain")
    oil = style == "oil"
    color = color_of(prop, "#e7c43c" if oil else "#dfe7ea")
    cap = (0.95, 0.85, 0.2) if oil else (0.9, 0.3, 0.1)
    label = _oil_label() if oil else _plain_label(color)
    cracked = bool(prop.get("cracked", False))
    if cracked:
        dr = ImageDraw.Draw(label)
        dr.line((2, 10, 12, 4, 18, 14, 28, 5, 36, 15, 46, 6, 58, 12), fill=(10, 10, 10), width=3)
        dr.polygon([(24, 0), (34, 0), (30, 7)], fill=(40, 40, 40))  # where the piece broke out
    tex = np.asarray(label)
    length = 7 * r if oil else 6 * r
    if prop.get("on_side", True):
        _leak(prop, f, canvas, length / 2 + 2.2 * r, 0.4, 2.4 * r)
        if cracked:  # liquid from the crack, a broken-off piece beside it
            liquids.stream(
                canvas,
                f.xy(0, r),
                f.xy(0.05, r + 0.25),
                2.6 * r,
                liquids.LIQUIDS["water"] if not oil else liquids.LIQUIDS["oil"],
                prop.seed,
            )
            out.append(
                Box.on_floor(
                    *f.xy(r * 1.5, r * 3.2),
                    r * 1.4,
                    r * 0.9,
                    0,
                    0.008,
                    color,
                    yaw=f.yaw + 35,
                    faces={PZ: shade_f(color, 1.05)},
                )
            )
        body = f.box(0, 0, length, 2 * r, 0, 2 * r, color, textures={PZ: tex, NY: tex, PY: tex})
        out.append(body)
        out.append(f.ell(length / 2, 0, r, r * 1.2, r, r, color))  # the shoulder
        out.append(f.rod((length / 2 + r, 0, r), (length / 2 + 1.9 * r, 0, r), r * 0.8, color))
        out.append(f.rod((length / 2 + 1.8 * r, 0, r), (length / 2 + 2.3 * r, 0, r), r * 0.95, cap))
    else:
        out.append(f.cyl(0, 0, r, r, 0, length * 0.8, color, top=color))
        out.append(f.cyl(0, 0, r * 0.45, r * 0.45, length * 0.8, length, color, top=cap))
    shadow(canvas, f, length + 2 * r, 2.6 * r, 110)


def _plain_label(color) -> Image.Image:
    label = Image.new("RGB", (60, 20), tuple(int(c * 255) for c in color))
    ImageDraw.Draw(label).rectangle((15, 0, 45, 20), fill=(250, 250, 250))
    return label


def _oil_label() -> Image.Image:
    """A cooking-oil label: a green band with a sunflower (no words)."""
    label = Image.new("RGB", (60, 20), (231, 196, 60))
    dr = ImageDraw.Draw(label)
    dr.rectangle((14, 0, 46, 20), fill=(40, 120, 50))
    for k in range(8):  # petals round a brown heart
        a = 2 * math.pi * k / 8
        cx, cy = 30 + 5 * math.cos(a), 10 + 5 * math.sin(a)
        dr.ellipse((cx - 3, cy - 3, cx + 3, cy + 3), fill=(250, 205, 20))
    dr.ellipse((26, 6, 34, 14), fill=(110, 70, 20))
    return label


def draw_canister(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A plastic canister lying on its side with a handle, a cap and an orange label;
    ``split``: torn open along its top seam — a black gash, the torn edges bent up — and
    the liquid inside running out of the split (``leaking``, clear unless named); whole
    and ``leaking``, the liquid runs from its cap."""
    w, d = prop.size
    color = color_of(prop, "#e8e8e4")
    split = bool(prop.get("split", False))
    top = Image.new("RGB", (60, 40), tuple(int(c * 255) for c in color))
    dr = ImageDraw.Draw(top)
    dr.rectangle((6, 6, 24, 34), fill=(255, 140, 0))
    dr.rectangle((9, 12, 21, 16), fill=(20, 20, 20))
    if split:
        gash = [
            (2, 20),
            (12, 14),
            (20, 24),
            (30, 13),
            (40, 25),
            (50, 15),
            (58, 21),
            (50, 27),
            (40, 31),
            (30, 20),
            (20, 30),
            (12, 22),
        ]
        dr.polygon(gash, fill=(15, 15, 15))
        name = prop.get("leaking", "none")
        liquid = liquids.LIQUIDS[name if name != "none" else "water"]
        liquids.stream(canvas, f.xy(0, d / 2), f.xy(0.05, d / 2 + 0.4), w * 1.2, liquid, prop.seed)
    else:  # whole: a named liquid runs from the cap (local +x)
        _leak(prop, f, canvas, w * 0.9, 0.4, d * 1.2)
    out.append(f.box(0, 0, w * 1.6, d, 0, d, color, textures={PZ: np.asarray(top)}))
    if split:  # the torn edges, bent up and out along the gash
        for side, lean in ((-1, 0.9), (1, 0.85)):
            for k in range(3):
                lx = -w * 0.6 + k * w * 0.6
                out.append(
                    Box(
                        f.p(lx, side * d * 0.12, d + 0.012),
                        tilt_matrix(f.yaw, side * 40),
                        np.array([w * 0.28, 0.022, 0.004]),
                        shade_f(color, lean),
                    )
                )
    out.append(
        f.rod(
            (-w * 0.4, -d * 0.3, d + 0.02), (w * 0.3, -d * 0.3, d + 0.02), 0.03, shade_f(color, 0.8)
        )
    )
    out.append(f.cyl(w * 0.85, 0, 0.03, 0.03, d * 0.3, d * 0.7, (0.9, 0.4, 0.1)))
    shadow(canvas, f, w * 1.8, d + 0.05, 110)


def draw_granules(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """Granules poured out on the floor from local ``-x`` (a box's mouth): a shaded heap
    there and a fan of round pellets that thins out towards ``+x``, each pellet with its
    shadow and a highlight so it reads as a grain, not a speck of paint."""
    w, d = prop.size
    color = rgb(prop.get("color", "#f7f7f5"))
    fc = tuple(c / 255 for c in color)
    rng = random.Random(prop.seed)
    ox = -w / 2 + 0.08
    for k, (rx, ry, rz) in enumerate(((0.16, 0.14, 0.05), (0.11, 0.1, 0.08), (0.06, 0.06, 0.1))):
        out.append(f.ell(ox + 0.05 * k, 0.0, 0.0, rx, ry, rz, shade_f(fc, 1.0 - 0.03 * k)))
    canvas.polygon(
        blob(*f.xy(ox + 0.06, 0), 0.45, 0.36, f.yaw, prop.seed, roughness=0.3),
        fill=(*color, 255),
        outline=(*shade(color, 0.78), 255),
        width=2,
    )
    for _ in range(int(260 * w * d) + 80):
        t = rng.random() ** 0.8  # distance along the fan, denser near the mouth
        lx = ox + t * (w - 0.12)
        ly = rng.uniform(-1, 1) * (0.1 + t * d / 2)
        x, y = f.xy(lx, ly)
        s = rng.uniform(0.016, 0.026)
        canvas.shadow_polygon(
            blob(x + s * 0.4, y - s * 0.4, s * 1.2, s * 1.2, 0, 1, points=8, roughness=0.0), 150
        )
        canvas.polygon(
            blob(x, y, s, s, 0, 2, points=8, roughness=0.0), fill=(*shade(color, 0.82), 255)
        )
        canvas.polygon(
            blob(x - s * 0.12, y + s * 0.12, s * 0.6, s * 0.6, 0, 3, points=8, roughness=0.0),
            fill=(*color, 255),
        )
    for _ in range(6):  # the biggest pellets stand proud of the floor
        lx = ox + rng.uniform(0.15, w * 0.7)
        ly = rng.uniform(-d / 4, d / 4)
        out.append(f.ell(lx, ly, 0.0, 0.018, 0.018, 0.016, fc))


def draw_syringes(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """Used syringes scattered over the prop's footprint, drawn a little larger than life
    so that each reads as one: a clear graduated barrel with a red trace, a plunger rod
    ending in a thumb press, a finger flange, a needle, an orange cap on some."""
    w, d = prop.size
    rng = random.Random(prop.seed)
    count = max(4, int(w * d * 12))
    scale = 1.4
    barrel = Image.new("RGB", (40, 8), (232, 240, 245))
    dr = ImageDraw.Draw(barrel)
    for k in range(4, 36, 4):
        dr.line((k, 0, k, 3), fill=(60, 60, 70))
    dr.rectangle((24, 3, 36, 7), fill=(190, 30, 30))
    tex = np.asarray(barrel)
    for k in range(count):
        lx, ly = rng.uniform(-w / 2, w / 2), rng.uniform(-d / 2, d / 2)
        yaw = f.yaw + rng.uniform(0, 180)
        a = math.radians(yaw)
        cx, cy = f.xy(lx, ly)
        ux, uy = math.cos(a), math.sin(a)

        def at(
            t: float, cx: float = cx, cy: float = cy, ux: float = ux, uy: float = uy
        ) -> tuple[float, float]:
            return cx + ux * t * scale, cy + uy * t * scale

        out.append(
            Box.on_floor(
                *at(0),
                0.1 * scale,
                0.022 * scale,
                0,
                0.022 * scale,
                (0.92, 0.95, 0.97),
                yaw=yaw,
                textures={PZ: tex},
            )
        )
        out.append(
            Box.on_floor(
                *at(-0.052), 0.008 * scale, 0.05 * scale, 0, 0.01, (0.95, 0.95, 0.95), yaw=yaw
            )
        )
        out.append(
            Box.on_floor(
                *at(-0.08), 0.06 * scale, 0.008 * scale, 0.006, 0.014, (0.85, 0.86, 0.88), yaw=yaw
            )
        )
        out.append(
            Box.on_floor(
                *at(-0.112), 0.008 * scale, 0.03 * scale, 0, 0.024, (0.2, 0.45, 0.9), yaw=yaw
            )
        )
        capped = k % 3 == 0
        out.append(
            Box.on_floor(
                *at(0.055), 0.01 * scale, 0.012 * scale, 0.004, 0.016, (0.9, 0.9, 0.9), yaw=yaw
            )
        )
        if capped:
            out.append(
                Box.on_floor(
                    *at(0.09), 0.06 * scale, 0.014 * scale, 0.003, 0.017, (1.0, 0.5, 0.0), yaw=yaw
                )
            )
        else:
            out.append(
                Box.on_floor(
                    *at(0.085), 0.055 * scale, 0.004, 0.008, 0.011, (0.45, 0.45, 0.5), yaw=yaw
                )
            )
        canvas.shadow_polygon(rotated_rect(*at(0.0), 0.2 * scale, 0.03 * scale, yaw), 110)
        canvas.polygon(
            blob(*at(0.03), 0.05, 0.03, yaw, prop.seed + k, points=10), fill=(150, 20, 20, 140)
        )


def draw_swabs(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """Used gauze swabs scattered on the floor: white squares with red-brown stains."""
    w, d = prop.size
    rng = random.Random(prop.seed)
    for k in range(max(3, int(w * d * 14))):
        lx, ly = rng.uniform(-w / 2, w / 2), rng.uniform(-d / 2, d / 2)
        cx, cy = f.xy(lx, ly)
        yaw = f.yaw + rng.uniform(0, 90)
        pad = blob(cx, cy, 0.12, 0.11, yaw, prop.seed + k, points=8, roughness=0.15)
        canvas.polygon(pad, fill=(250, 250, 248, 255), outline=(190, 190, 185, 255), width=2)
        for j in (-1, 0, 1):  # the gauze's folds
            a = math.radians(yaw)
            ox, oy = -math.sin(a) * j * 0.03, math.cos(a) * j * 0.03
            canvas.draw.line(
                canvas.pts(
                    [
                        (cx + ox - math.cos(a) * 0.045, cy + oy - math.sin(a) * 0.045),
                        (cx + ox + math.cos(a) * 0.045, cy + oy + math.sin(a) * 0.045),
                    ]
                ),
                fill=(215, 215, 210, 255),
                width=2,
            )
        canvas.polygon(
            blob(cx + 0.01, cy, 0.045, 0.04, yaw, prop.seed + 50 + k, points=10),
            fill=(140, 30, 25, 230),
        )
        canvas.shadow_polygon(blob(cx + 0.01, cy - 0.01, 0.1, 0.09, yaw, k, points=8), 60)


def draw_napkin(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A fallen cloth napkin: a square of cloth lying crumpled — soft folds heaped in the
    middle, one corner lying out flat (local ``+x``), a thin hem line along its edges."""
    w, d = prop.size
    cloth = color_of(prop, "#fbfbf8")
    c255 = byte_color(cloth)
    rng = random.Random(prop.seed)
    # the flat cloth around the folds: an irregular square turned 45 degrees, one corner out
    corner = [
        f.xy(w * 0.55, 0.0),
        f.xy(0.05, d * 0.42),
        f.xy(-w * 0.4, d * 0.05),
        f.xy(0.0, -d * 0.45),
    ]
    canvas.polygon(corner, fill=(*c255, 255), outline=(*shade(c255, 0.7), 255), width=3)
    canvas.shadow_polygon(blob(f.x + 0.02, f.y - 0.02, w * 0.9, d * 0.8, f.yaw, prop.seed), 90)
    # soft folds heaped on it: overlapping rolls of cloth with shaded valleys between them
    for k in range(5):
        a = rng.uniform(-60, 60)
        lx, ly = rng.uniform(-w * 0.18, w * 0.05), rng.uniform(-d * 0.18, d * 0.18)
        out.append(
            Ellipsoid.at(
                *f.xy(lx, ly),
                0.0,
                w * rng.uniform(0.18, 0.26),
                d * 0.08,
                0.05 + 0.015 * (k % 3),
                shade_f(cloth, 0.88 + 0.04 * (k % 3)),
                yaw=f.yaw + a,
            )
        )
    shadow(canvas, f, w * 0.8, d * 0.7, 90)


def draw_packet(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A crinkled snack packet: a pillow-shaped foil bag printed in ``color`` with a
    picture of crisps on its face, crimped seals at both ends (local ``±y``)."""
    w, d = prop.size
    color = color_of(prop, "#e53935")
    face = Image.new("RGB", (40, 60), tuple(int(c * 255) for c in color))
    dr = ImageDraw.Draw(face)
    dr.rectangle((0, 8, 40, 14), fill=(255, 210, 40))
    dr.ellipse((6, 22, 34, 50), fill=(250, 245, 235))  # a bowl of crisps
    rng = random.Random(prop.seed)
    for _ in range(9):
        cx, cy = rng.uniform(12, 28), rng.uniform(26, 42)
        dr.ellipse((cx - 4, cy - 3, cx + 4, cy + 3), fill=(235, 175, 50), outline=(190, 120, 30))
    for k in range(0, 60, 7):  # the foil's crinkles
        dr.line((0, k, 40, k + 3), fill=shade(byte_color(color), 0.8), width=1)
    tex = np.asarray(face)
    if prop.get("held", False):  # held up in a child's hands: raised, its face tilted up
        out.append(
            Box(
                f.p(0, 0, 0.22),
                tilt_matrix(f.yaw, -55),
                np.array([w / 2, 0.025, d * 0.42]),
                color,
                textures={PY: np.asarray(face.transpose(Image.Transpose.FLIP_TOP_BOTTOM)), NY: tex},
            )
        )
        shadow(canvas, f, w + 0.04, d * 0.6, 110)
        return
    z = 0.0
    out.append(f.box(0, 0, w, d * 0.84, z, z + 0.05, color, textures={PZ: tex}))
    out.append(f.ell(0, 0, z + 0.045, w * 0.42, d * 0.36, 0.025, shade_f(color, 1.1)))
    seal = Image.new("RGB", (40, 6), (200, 200, 205))
    sd = ImageDraw.Draw(seal)
    for k in range(0, 40, 4):
        sd.line((k, 0, k + 2, 6), fill=(120, 120, 125))
    for side in (-1, 1):
        out.append(
            f.box(
                0,
                side * d * 0.46,
                w * 1.02,
                d * 0.08,
                z,
                z + 0.012,
                (0.8, 0.8, 0.82),
                textures={PZ: np.asarray(seal)},
            )
        )
    shadow(canvas, f, w + 0.04, d + 0.04, 120)


def draw_paper_cups(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """Paper cups a child plays with: a tower of ``count`` cups stacked upside down at the
    prop's centre and one more lifted at local ``-x`` (in the hand of a child beside it),
    each a white cup with a rolled rim and a blue band, a little larger than life."""
    count = int(prop.get("count", 3))
    k_size = max(prop.size) / 0.16  # the default size draws cups of 0.1 m across
    r, h = 0.05 * k_size, 0.1 * k_size
    white, band = (0.97, 0.97, 0.96), hex_color("#1e88e5")

    def cup(lx, ly, z0, upside_down):
        rim_z = z0 if upside_down else z0 + h - 0.012
        out.append(
            f.cyl(
                lx,
                ly,
                r * 0.9,
                r * 0.9,
                z0,
                z0 + h,
                white,
                top=white if upside_down else (0.78, 0.74, 0.68),
            )
        )
        out.append(
            f.cyl(lx, ly, r, r, rim_z, rim_z + 0.012, (0.9, 0.9, 0.9), top=(0.93, 0.93, 0.92))
        )
        out.append(f.cyl(lx, ly, r * 0.92, r * 0.92, z0 + h * 0.4, z0 + h * 0.6, band, top=band))
        if upside_down:  # the small base on top
            out.append(f.cyl(lx, ly, r * 0.7, r * 0.7, z0 + h, z0 + h + 0.004, (0.9, 0.9, 0.88)))

    for k in range(count):
        cup(0, 0, k * h, True)
    cup(-1.7 * 2 * r, r, 1.6 * h, False)
    shadow(canvas, f, 3.2 * r, 3.2 * r, 130)
