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

from cors.sim.people import draw_person
from cors.sim.primitives import NY, PY, PZ, Box, Cylinder, hex_color, tilt_matrix
from cors.sim.propframe import Frame, Out, color_of, shadow
from cors.sim.scene import Prop
from cors.sim.textures import Canvas, blob, rgb, shade


def lifted(solids: Out, dz: float) -> Out:
    """The same solids raised by ``dz`` metres (a person on a ladder step, on a bed)."""
    for solid in solids:
        if isinstance(solid, Cylinder):
            solid.z0 += dz
            solid.z1 += dz
        else:
            solid.center = solid.center + np.array([0.0, 0.0, dz])  # type: ignore[attr-defined]
    return solids


def _occupant(prop: Prop, out: Out, canvas: Canvas, xy, rotation: float, z: float) -> None:
    role = prop.get("occupant", "patient")
    if role == "none":
        return
    person = Prop(
        "person", xy, (0.5, 0.35), rotation,
        {"pose": "lying", "role": role, "eyes": prop.get("eyes", "closed")}, prop.seed, prop.index,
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
    out.append(
        f.box(-w / 2 + cw / 2, 0, cw, 0.06, 0.35, 2.2, tuple(c / 255 for c in color),
              textures={NY: tex, PY: tex})
    )
    shadow(canvas, f, cw, 0.3, 60, lx=-w / 2 + cw / 2)


def draw_till(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A checkout counter, the customer's side at local +y, the cashier's at -y: a belt with
    groceries on it (-x), a register whose screen faces the cashier, a card terminal towards
    the customer, and a bagging area with an open carrier bag (+x)."""
    w, d = prop.size
    out.append(f.box(0, 0, w, d, 0, 0.88, hex_color("#3b6ea8"), faces={PZ: hex_color("#d9dde2")}))
    belt_x0, belt_x1 = -w / 2 + 0.04, w * 0.12
    bx, bw = (belt_x0 + belt_x1) / 2, belt_x1 - belt_x0
    out.append(f.box(bx, 0.04, bw, d * 0.5, 0.88, 0.905, (0.1, 0.1, 0.1)))
    for k in range(3):  # the belt's dividing bars and its rollers' lines
        out.append(f.box(belt_x0 + bw * (k + 0.5) / 3, 0.04, 0.015, d * 0.5, 0.905, 0.91, (0.22, 0.22, 0.22)))
    rng = random.Random(prop.seed)
    goods = ["#e53935", "#fdd835", "#43a047", "#1e88e5", "#fb8c00", "#f5f5f5"]
    x = belt_x0 + 0.08
    while x < belt_x1 - 0.1:  # groceries on the belt: cartons, a bottle, a tin
        c = hex_color(rng.choice(goods))
        if rng.random() < 0.3:
            out.append(f.cyl(x, 0.04 + rng.uniform(-0.06, 0.06), 0.04, 0.04, 0.905, 1.14, c, top=(0.9, 0.9, 0.9)))
            x += 0.12
        else:
            gw, gh = rng.uniform(0.1, 0.16), rng.uniform(0.08, 0.2)
            out.append(f.box(x, 0.04 + rng.uniform(-0.05, 0.05), gw, 0.1, 0.905, 0.905 + gh, c,
                             faces={PZ: shade_f(c, 1.2)}))
            x += gw + 0.05
    # The register on the cashier's side: a drawer base, a screen on a stem facing the cashier.
    rx = w * 0.25
    out.append(f.box(rx, -d * 0.28, 0.34, 0.26, 0.88, 1.0, (0.8, 0.8, 0.82)))
    out.append(f.box(rx, -d * 0.28 - 0.13, 0.3, 0.01, 0.9, 0.98, (0.55, 0.55, 0.58)))
    out.append(f.rod((rx, -d * 0.25, 1.0), (rx, -d * 0.25, 1.16), 0.035, (0.2, 0.2, 0.2)))
    out.append(Box(f.p(rx, -d * 0.27, 1.24), tilt_matrix(f.yaw, -15), np.array([0.15, 0.015, 0.11]),
                   (0.18, 0.18, 0.2), faces={NY: hex_color("#4fa3e0")}))
    out.append(Box(f.p(rx - 0.21, -d * 0.25, 0.93), tilt_matrix(f.yaw, -10), np.array([0.05, 0.1, 0.006]),
                   (0.15, 0.15, 0.17)))  # the scanner window
    # A card terminal on a stand at the customer's edge, its keys and screen up.
    out.append(f.rod((rx, d * 0.32, 0.88), (rx, d * 0.36, 1.0), 0.03, (0.2, 0.2, 0.2)))
    out.append(Box(f.p(rx, d * 0.38, 1.03), tilt_matrix(f.yaw + 180, -40), np.array([0.05, 0.09, 0.02]),
                   (0.1, 0.1, 0.11), faces={PZ: hex_color("#66bb6a")}))
    # The bagging area: a lower shelf at the end with an open carrier bag and goods in it.
    gx = w / 2 - 0.2
    out.append(f.box(gx, 0.0, 0.36, d * 0.9, 0.78, 0.8, (0.75, 0.77, 0.8)))
    out.append(f.box(gx, 0.04, 0.3, 0.18, 0.8, 1.12, (0.97, 0.97, 0.95), faces={PZ: (0.35, 0.32, 0.28)}))
    for k, c in enumerate(("#43a047", "#e53935")):
        out.append(f.box(gx - 0.06 + k * 0.12, 0.04, 0.08, 0.08, 1.0, 1.19, hex_color(c)))
    for side in (-1, 1):  # the bag's handles standing up
        out.append(f.rod((gx - 0.08, 0.04 + side * 0.09, 1.12), (gx + 0.08, 0.04 + side * 0.09, 1.12), 0.015,
                         (0.9, 0.9, 0.88)))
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
    out.append(f.box(0, d * 0.3, w * 0.92, d * 0.3, 0.7, 0.76, black, textures={PZ: np.asarray(keys)}))
    out.append(Box(f.p(0, d * 0.15, 0.95), tilt_matrix(f.yaw, -15), np.array([0.3, 0.01, 0.12]),
                   (0.95, 0.95, 0.92)))
    shadow(canvas, f, w + 0.1, d + 0.1, 130)


def draw_table(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A dining table with a cloth; ``items``: plates and glasses, a lamp, or a menu card."""
    w, d = prop.size
    items = prop.get("items", "plates")
    out.append(f.box(0, 0, w, d, 0.72, 0.76, hex_color("#f1ede4"), faces={PZ: hex_color("#f7f3ea")}))
    out.append(f.cyl(0, 0, 0.05, 0.05, 0, 0.72, (0.2, 0.15, 0.1)))
    out.append(f.cyl(0, 0, 0.25, 0.25, 0, 0.03, (0.2, 0.15, 0.1)))
    if items == "plates":
        for lx, ly in ((-w * 0.25, -d * 0.25), (w * 0.25, d * 0.25)):
            out.append(f.cyl(lx, ly, 0.12, 0.12, 0.76, 0.78, (0.98, 0.98, 0.98), top=(0.92, 0.92, 0.9)))
            out.append(f.cyl(lx + 0.12, ly - 0.08, 0.03, 0.03, 0.76, 0.88, (0.8, 0.88, 0.92)))
    elif items == "lamp":
        out.append(f.cyl(0, 0, 0.06, 0.06, 0.76, 0.8, (0.2, 0.2, 0.2)))
        out.append(f.rod((0, 0, 0.8), (0, 0, 1.05), 0.025, (0.2, 0.2, 0.2)))
        out.append(f.cyl(0, 0, 0.14, 0.14, 1.0, 1.16, hex_color("#f3d98a"), top=hex_color("#fff4c8")))
    elif items == "menu":
        out.append(Box(f.p(0, 0, 0.86), tilt_matrix(f.yaw, 10), np.array([0.08, 0.01, 0.1]), (0.5, 0.1, 0.1)))
    shadow(canvas, f, w + 0.1, d + 0.1, 100)


def draw_desk(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """An office desk; with ``laptop`` an open laptop on it facing local -y."""
    w, d = prop.size
    out.append(f.box(0, 0, w, d, 0.72, 0.75, hex_color("#cdb89a")))
    for lx in (-w / 2 + 0.04, w / 2 - 0.04):
        out.append(f.box(lx, 0, 0.04, d * 0.9, 0, 0.72, (0.3, 0.3, 0.32)))
    if prop.get("laptop", True):
        out.append(f.box(0, -0.05, 0.34, 0.24, 0.75, 0.77, (0.25, 0.26, 0.28), faces={PZ: (0.15, 0.15, 0.16)}))
        out.append(Box(f.p(0, 0.09, 0.88), tilt_matrix(f.yaw, 15), np.array([0.17, 0.008, 0.11]),
                       (0.25, 0.26, 0.28), faces={NY: hex_color("#5aa9e6")}))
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
        out.append(f.box(0, d * 0.4 + 0.005, w * 0.7, 0.01, 0.2 + k * 0.4, 0.5 + k * 0.4, shade_f(wood, 0.75)))
    top = Box(f.p(0, 0, 1.07), tilt_matrix(f.yaw, 15), np.array([w / 2, d / 2, 0.03]), dark)
    out.append(top)
    book = Image.new("RGB", (60, 40), (245, 240, 225))
    dr = ImageDraw.Draw(book)
    dr.line((30, 0, 30, 40), fill=(120, 100, 80), width=2)
    for row in range(6, 38, 5):  # rows of names and times: lines, not words
        dr.line((4, row, 26, row), fill=(90, 90, 100))
        dr.line((34, row, 56, row), fill=(90, 90, 100))
    out.append(Box(f.p(0, 0, 1.105), tilt_matrix(f.yaw, 15), np.array([w * 0.32, d * 0.32, 0.006]),
                   (0.96, 0.94, 0.88), textures={PZ: np.asarray(book)}))
    out.append(f.rod((w * 0.38, d * 0.3, 1.1), (w * 0.38, d * 0.3, 1.35), 0.02, (0.75, 0.65, 0.3)))
    out.append(f.cyl(w * 0.38, d * 0.3, 0.07, 0.07, 1.32, 1.42, hex_color("#f3d98a"), top=hex_color("#fff4c8")))
    shadow(canvas, f, w + 0.1, d + 0.1, 130)


def draw_printer(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """An office printer on its cabinet: paper trays, an output tray with sheets, a panel."""
    w, d = prop.size
    grey, dark = (0.85, 0.86, 0.87), (0.35, 0.37, 0.4)
    out.append(f.box(0, 0, w, d, 0.05, 0.6, dark))
    for k in range(2):
        out.append(f.box(0, d / 2, w * 0.9, 0.01, 0.12 + k * 0.22, 0.3 + k * 0.22, shade_f(dark, 1.3)))
    out.append(f.box(0, 0, w, d, 0.6, 1.0, grey))
    out.append(f.box(0, 0.02, w * 0.7, d * 0.6, 1.0, 1.01, (0.2, 0.2, 0.22)))
    out.append(f.box(0, 0.02, 0.21, 0.297, 1.01, 1.02, (0.99, 0.99, 0.99)))
    out.append(Box(f.p(w * 0.3, d * 0.4, 1.02), tilt_matrix(f.yaw, -30), np.array([0.08, 0.01, 0.05]),
                   (0.2, 0.2, 0.2), faces={PY: hex_color("#6fcf97")}))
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
                    out.append(f.box(-w / 3 + i * w / 3, -d / 4 + j * d / 2, w / 3 - 0.02, d / 2 - 0.02,
                                     0.14 + layer * 0.35, 0.48 + layer * 0.35, c))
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
    out.append(f.rod((-w / 2, -d / 2 - 0.1, 1.05), (w / 2, -d / 2 - 0.1, 1.05), 0.04, hex_color("#c62828")))
    out.append(f.box(0, d * 0.1, w * 0.85, d * 0.6, 0.22, 0.5, hex_color("#1e3a5f")))
    out.append(f.box(0, d * 0.05, w * 0.75, d * 0.5, 0.5, 0.72, hex_color("#8e2430")))
    out.append(f.ell(0, d * 0.05, 0.8, w * 0.3, d * 0.18, 0.08, hex_color("#2f2f2f")))
    shadow(canvas, f, w + 0.1, d + 0.2, 120)


def draw_suitcase(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    w, d = prop.size
    color = color_of(prop, "#37474f")
    out.append(f.box(0, 0, w, d, 0.05, 0.7, color))
    for k in range(3):
        out.append(f.box(-w / 2 + w * (k + 1) / 4, d / 2, 0.02, 0.01, 0.08, 0.67, shade_f(color, 0.7)))
    out.append(f.rod((-0.08, 0, 0.7), (-0.08, 0, 0.95), 0.02, (0.2, 0.2, 0.2)))
    out.append(f.rod((0.08, 0, 0.7), (0.08, 0, 0.95), 0.02, (0.2, 0.2, 0.2)))
    out.append(f.rod((-0.09, 0, 0.95), (0.09, 0, 0.95), 0.03, (0.15, 0.15, 0.15)))
    shadow(canvas, f, w + 0.05, d + 0.05, 120)


# --- small things on the floor ----------------------------------------------------------


def _liquid(canvas: Canvas, center, w, d, yaw, seed, color, clear: bool) -> None:
    """A pool: coloured (opaque) or clear (the floor shows through, only its sheen and rim)."""
    outline = blob(*center, w, d, yaw, seed, roughness=0.3)
    if clear:
        canvas.polygon(outline, fill=(235, 245, 250, 70), outline=(120, 140, 150, 160), width=3)
        canvas.wet_draw.polygon(canvas.pts(outline), fill=255)
    else:
        canvas.polygon(outline, fill=(*color, 225), outline=(*shade(color, 0.7), 240), width=3)
        canvas.wet_draw.polygon(canvas.pts(outline), fill=130)


def draw_cup(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A cup; ``on_side``: lying on its side, its dark mouth open towards local +x."""
    r = max(prop.size) / 2
    color = color_of(prop, "#f5f5f5")
    if prop.get("on_side", True):
        out.append(f.rod((-r * 1.1, 0, r), (r * 1.1, 0, r), 2 * r, color))
        out.append(Box(f.p(r * 1.12, 0, r), tilt_matrix(f.yaw + 90, 90), np.array([r * 0.85, r * 0.85, 0.004]),
                       (0.25, 0.18, 0.12)))
        out.append(f.rod((-r * 0.3, -r * 1.05, r * 1.2), (r * 0.5, -r * 1.3, r * 1.2), r * 0.35, color))  # handle
    else:
        out.append(f.cyl(0, 0, r, r, 0, 2.2 * r, color, top=(0.3, 0.2, 0.12)))
    shadow(canvas, f, 2.6 * r, 2.2 * r, 110)


def draw_bowl(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A bowl; ``upside_down``: a dome with its foot ring on top."""
    r = max(prop.size) / 2
    color = color_of(prop, "#fafafa")
    if prop.get("upside_down", True):
        out.append(f.ell(0, 0, 0.0, r, r, r * 0.55, color))
        out.append(f.cyl(0, 0, r * 0.4, r * 0.4, r * 0.5, r * 0.6, shade_f(color, 0.85), top=shade_f(color, 0.95)))
    else:
        out.append(f.cyl(0, 0, r, r, 0, r * 0.5, color, top=(0.85, 0.45, 0.15)))
    shadow(canvas, f, 2.2 * r, 2.2 * r, 120)


def draw_bottle(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A bottle, upright or on its side (neck towards local +x); ``cracked``: dark cracks on
    its label and glass shards beside it."""
    r = max(prop.size) / 2
    color = color_of(prop, "#dfe7ea")
    label = Image.new("RGB", (60, 20), tuple(int(c * 255) for c in color))
    dr = ImageDraw.Draw(label)
    dr.rectangle((15, 0, 45, 20), fill=(250, 250, 250))
    cracked = bool(prop.get("cracked", False))
    if cracked:
        dr.line((8, 2, 20, 10, 14, 18, 30, 8, 38, 15, 52, 4), fill=(20, 20, 20), width=2)
    tex = np.asarray(label)
    if prop.get("on_side", True):
        body = f.box(0, 0, 6 * r, 2 * r, 0, 2 * r, color, textures={PZ: tex, NY: tex, PY: tex})
        out.append(body)
        out.append(f.rod((3 * r, 0, r), (4.6 * r, 0, r), r * 0.9, color))
        out.append(f.rod((4.6 * r, 0, r), (5.0 * r, 0, r), r, (0.9, 0.3, 0.1)))
    else:
        out.append(f.cyl(0, 0, r, r, 0, 5 * r, color, top=color))
        out.append(f.cyl(0, 0, r * 0.45, r * 0.45, 5 * r, 7 * r, color, top=(0.9, 0.3, 0.1)))
    if cracked:
        rng = random.Random(prop.seed)
        for _ in range(5):
            lx, ly = rng.uniform(-4 * r, 4 * r), rng.uniform(-3 * r, 3 * r)
            out.append(Box.on_floor(*f.xy(lx, ly), r * 0.8, r * 0.5, 0, 0.006, (0.85, 0.92, 0.95),
                                    yaw=rng.uniform(0, 180)))
    shadow(canvas, f, 7 * r, 2.6 * r, 110)


def draw_canister(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A plastic canister lying on its side with a handle and an orange label; ``split``: a
    dark gash along its top."""
    w, d = prop.size
    color = color_of(prop, "#e8e8e4")
    top = Image.new("RGB", (60, 40), tuple(int(c * 255) for c in color))
    dr = ImageDraw.Draw(top)
    dr.rectangle((8, 8, 30, 32), fill=(255, 140, 0))
    if prop.get("split", False):
        dr.line((2, 20, 14, 16, 24, 24, 36, 14, 46, 22, 58, 18), fill=(25, 25, 25), width=4)
    out.append(f.box(0, 0, w * 1.6, d, 0, d, color, textures={PZ: np.asarray(top)}))
    out.append(f.rod((-w * 0.4, 0, d), (w * 0.3, 0, d), 0.03, shade_f(color, 0.8)))
    out.append(f.cyl(w * 0.85, 0, 0.025, 0.025, d * 0.3, d * 0.7, (0.9, 0.4, 0.1)))
    shadow(canvas, f, w * 1.8, d + 0.05, 110)


def draw_granules(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """Granules scattered on the floor: small heaps and a spray of grains (a decal)."""
    w, d = prop.size
    color = rgb(prop.get("color", "#f7f7f5"))
    rng = random.Random(prop.seed)
    for k in range(4):
        lx, ly = rng.uniform(-w / 4, w / 4), rng.uniform(-d / 4, d / 4)
        canvas.polygon(blob(*f.xy(lx, ly), w * 0.28, d * 0.3, f.yaw, prop.seed + k, roughness=0.4),
                       fill=(*color, 245), outline=(*shade(color, 0.8), 255), width=2)
    for _ in range(int(400 * w * d) + 60):
        a, r = rng.uniform(0, 2 * math.pi), rng.random() ** 0.6
        lx, ly = math.cos(a) * r * w / 2, math.sin(a) * r * d / 2
        s = rng.uniform(0.008, 0.02)
        canvas.polygon(blob(*f.xy(lx, ly), s, s, 0, k, points=6, roughness=0.2), fill=(*color, 255))
    for k in range(2):  # a few grains heaped high enough to catch the light
        lx, ly = rng.uniform(-w / 5, w / 5), rng.uniform(-d / 5, d / 5)
        out.append(f.ell(lx, ly, 0.0, 0.08, 0.06, 0.025, tuple(c / 255 for c in color)))


def draw_syringes(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """Used syringes scattered over the prop's footprint: clear barrels with red traces,
    coloured plungers and thin needles."""
    w, d = prop.size
    rng = random.Random(prop.seed)
    count = max(4, int(w * d * 20))
    for k in range(count):
        lx, ly = rng.uniform(-w / 2, w / 2), rng.uniform(-d / 2, d / 2)
        yaw = f.yaw + rng.uniform(0, 180)
        a = math.radians(yaw)
        cx, cy = f.xy(lx, ly)
        ux, uy = math.cos(a), math.sin(a)
        out.append(Box.on_floor(cx, cy, 0.13, 0.022, 0, 0.022, (0.92, 0.95, 0.97), yaw=yaw,
                                faces={PZ: (0.95, 0.8, 0.8)}))
        out.append(Box.on_floor(cx - ux * 0.08, cy - uy * 0.08, 0.035, 0.03, 0, 0.028,
                                rng.choice([(0.95, 0.55, 0.1), (0.2, 0.45, 0.9)]), yaw=yaw))
        out.append(Box.on_floor(cx + ux * 0.1, cy + uy * 0.1, 0.07, 0.005, 0.008, 0.013, (0.55, 0.55, 0.58), yaw=yaw))
        canvas.polygon(blob(cx + ux * 0.02, cy + uy * 0.02, 0.05, 0.03, yaw, prop.seed + k, points=10),
                       fill=(150, 20, 20, 140))


def draw_swabs(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """Used gauze swabs scattered on the floor: white squares with red-brown stains."""
    w, d = prop.size
    rng = random.Random(prop.seed)
    for k in range(max(3, int(w * d * 14))):
        lx, ly = rng.uniform(-w / 2, w / 2), rng.uniform(-d / 2, d / 2)
        cx, cy = f.xy(lx, ly)
        yaw = f.yaw + rng.uniform(0, 90)
        canvas.polygon(blob(cx, cy, 0.1, 0.09, yaw, prop.seed + k, points=8, roughness=0.15),
                       fill=(250, 250, 248, 255), outline=(205, 205, 200, 255), width=1)
        canvas.polygon(blob(cx + 0.01, cy, 0.045, 0.04, yaw, prop.seed + 50 + k, points=10),
                       fill=(140, 30, 25, 230))
        canvas.shadow_polygon(blob(cx + 0.01, cy - 0.01, 0.1, 0.09, yaw, k, points=8), 60)


def draw_napkin(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A crumpled white napkin on the floor."""
    w, d = prop.size
    out.append(f.ell(0, 0, 0.0, w / 2, d / 2, 0.04, (0.97, 0.97, 0.96)))
    out.append(f.ell(w * 0.1, -d * 0.05, 0.02, w * 0.25, d * 0.2, 0.035, (0.92, 0.92, 0.91)))
    shadow(canvas, f, w * 1.1, d * 1.1, 90)


