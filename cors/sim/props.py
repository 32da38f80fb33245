"""Situation props: each prop kind drawn as solids and floor decals, recognisable from above.

One function per kind (:data:`DRAW`) receives the prop in its own frame — local ``+y`` is
where a person faces, local ``x`` runs across the prop's width — and adds solids (people,
signs, carts) and decals on the floor layer of the situation (puddles, stickers, tactile
paving, soft contact shadows). Variation (a puddle's outline, a customer's clothes) comes
from the prop's seed, so the same situation always looks the same.
"""

from __future__ import annotations

import math
import random

import numpy as np
from PIL import Image, ImageDraw

import cors.sim.liquids as liquids
import cors.sim.loads as loads
import cors.sim.things as things
from cors.sim.people import draw_infant, draw_person
from cors.sim.primitives import (
    NX,
    NY,
    PX,
    PY,
    PZ,
    Box,
    Ellipsoid,
    Primitive,
    hex_color,
    scaled,
    tilt_matrix,
)
from cors.sim.propframe import Drawer, Frame, Out, color_of, shadow
from cors.sim.public import DRAW_PUBLIC
from cors.sim.scene import Prop, Situation
from cors.sim.signs import draw_fallen_box, draw_floor_sign, draw_floor_sticker, draw_wall_sign
from cors.sim.textures import (
    Canvas,
    Layer,
    TextFace,
    blob,
    rgb,
    shade,
)
from cors.sim.things import lifted

DECAL_PPM = 128
MARGIN = 1.5
"""Metres around a region where its props may still draw (a sign's shadow, a long cable)."""


# --- equipment --------------------------------------------------------------------------


def _ladder(f: Frame, out: Out, canvas: Canvas, w: float, d: float, top: float) -> None:
    rail, step = hex_color("#e0a800"), hex_color("#b0b4b8")
    for side in (-1, 1):
        x_foot, x_top = side * w / 2, side * w * 0.4
        out.append(f.rod((x_foot, -d / 2, 0), (x_top, -0.08, top), 0.05, rail))
        out.append(f.rod((x_foot, d / 2, 0), (x_top, 0.08, top), 0.05, rail))
    steps = max(2, int(top / 0.3))
    for k in range(1, steps):
        z = top * k / steps
        frac = 1 - z / top
        ly = -0.08 - (d / 2 - 0.08) * frac
        half = w * 0.4 + (w / 2 - w * 0.4) * frac
        out.append(f.box(0, ly, 2 * half, 0.1, z - 0.02, z + 0.02, step))
    out.append(f.box(0, 0, w * 0.85, 0.26, top, top + 0.06, hex_color("#d32f2f")))
    shadow(canvas, f, w + 0.1, d + 0.1, 90)


def draw_ladder(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    _ladder(f, out, canvas, *prop.size, top=1.5)


def _mesh(color, w=64, h=48, cell=6, bg=None) -> np.ndarray:
    img = Image.new("RGB", (w, h), bg or shade(color, 0.45))
    draw = ImageDraw.Draw(img)
    for x in range(0, w, cell):
        draw.line((x, 0, x, h), fill=color)
    for y in range(0, h, cell):
        draw.line((0, y, w, y), fill=color)
    return np.asarray(img)


def draw_cart(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    w, d = prop.size
    accent = color_of(prop, "#c8102e")
    metal = (0.75, 0.77, 0.8)
    mesh = _mesh((200, 204, 210))
    out.append(
        f.box(
            0,
            0.05,
            w,
            d * 0.75,
            0.5,
            0.95,
            metal,
            textures={PZ: _mesh((200, 204, 210), bg=(70, 72, 76)), NY: mesh, PY: mesh},
        )
    )
    out.append(f.box(0, 0, w * 0.85, d * 0.8, 0.14, 0.17, metal))
    out.append(f.rod((-w / 2, -d / 2, 1.02), (w / 2, -d / 2, 1.02), 0.05, accent))
    for side in (-1, 1):
        out.append(
            f.rod((side * w * 0.45, -d / 2, 1.02), (side * w * 0.45, -d * 0.3, 0.1), 0.03, metal)
        )
        for ly in (-d * 0.4, d * 0.4):
            out.append(f.cyl(side * w * 0.4, ly, 0.05, 0.05, 0, 0.1, (0.15, 0.15, 0.15)))
    out.append(f.box(0, d * 0.2, w * 0.6, 0.06, 0.95, 0.98, accent))
    shadow(canvas, f, w + 0.1, d + 0.1, 110)


def draw_wheelchair(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    w, d = prop.size
    frame, seat = (0.55, 0.58, 0.62), hex_color("#1d3557")
    out.append(f.box(0, 0, w * 0.7, 0.45, 0.45, 0.5, seat))
    out.append(
        Box(f.p(0, -0.25, 0.72), tilt_matrix(f.yaw, 10), np.array([w * 0.35, 0.02, 0.22]), seat)
    )
    for side in (-1, 1):
        out.append(
            Ellipsoid(
                f.p(side * w / 2, -0.05, 0.3),
                tilt_matrix(f.yaw, 0),
                np.array([0.025, 0.3, 0.3]),
                (0.18, 0.18, 0.2),
            )
        )
        out.append(
            f.rod(
                (side * w * 0.32, -0.27, 0.95),
                (side * w * 0.32, -0.38, 0.95),
                0.03,
                (0.1, 0.1, 0.1),
            )
        )
        out.append(f.cyl(side * w * 0.3, d * 0.4, 0.04, 0.04, 0, 0.08, (0.1, 0.1, 0.1)))
        out.append(
            f.rod((side * w * 0.3, 0.2, 0.45), (side * w * 0.25, d * 0.45, 0.1), 0.03, frame)
        )
    out.append(f.box(0, d * 0.45, w * 0.5, 0.14, 0.08, 0.1, frame))
    shadow(canvas, f, w + 0.1, d, 110)


# --- signs --------------------------------------------------------------------------


# --- things on the floor ------------------------------------------------------------


def draw_puddle(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A shiny puddle of water; ``across``: it runs across its region from wall to wall."""
    w, d = prop.size
    base = rgb(prop.get("color", "#5f8fb0"))
    across = bool(prop.get("across", False))
    outline = liquids.pool_outline(f, w, d, prop.seed, 0.25, across)
    canvas.polygon(outline, fill=(*base, 135), outline=(*shade(base, 0.55), 190), width=6)
    canvas.wet_draw.polygon(canvas.pts(outline), fill=235)
    if across:
        liquids.wall_mirror(canvas, f, outline)
    rng = random.Random(prop.seed + 1)
    for k in range(3):
        lx, ly = rng.uniform(-w / 3, w / 3), rng.uniform(-d / 3, d / 3)
        canvas.polygon(
            blob(*f.xy(lx, ly), w * 0.25, d * 0.06, f.yaw + 20, prop.seed + k, roughness=0.05),
            fill=(255, 255, 255, 170),
        )
    for k in range(5):
        a = rng.uniform(0, 2 * math.pi)
        lx, ly = math.cos(a) * w * 0.6, math.sin(a) * d * 0.6
        drop = blob(*f.xy(lx, ly), 0.12, 0.09, 0, prop.seed + 10 + k, points=12)
        if across and not _inside_across(f, *f.xy(lx, ly)):
            continue
        canvas.polygon(drop, fill=(*base, 120))
        canvas.wet_draw.polygon(canvas.pts(drop), fill=235)


def _inside_across(f: Frame, x: float, y: float) -> bool:
    """Whether a point lies between the walls a wall-to-wall pool is cut at."""
    if f.region is None:
        return True
    x0, y0, x1, y1 = f.region
    if x1 - x0 <= y1 - y0:
        return x0 + 0.1 < x < x1 - 0.1
    return y0 + 0.1 < y < y1 - 0.1


def draw_tactile_paving(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    w, d = prop.size
    color = rgb(prop.get("color", "#f2c200"))
    ppm = canvas.ppm
    pic = Image.new("RGBA", (max(1, int(w * ppm)), max(1, int(d * ppm))), (*color, 255))
    dr = ImageDraw.Draw(pic)
    tile = 0.3
    dark, light = shade(color, 0.72), shade(color, 1.15)
    for i in range(math.ceil(w / tile)):
        for j in range(math.ceil(d / tile)):
            x0, y0 = i * tile * ppm, j * tile * ppm
            dr.rectangle((x0, y0, x0 + tile * ppm, y0 + tile * ppm), outline=dark, width=2)
            for a in range(5):
                for b in range(5):
                    cx, cy = x0 + (a + 0.5) * tile * ppm / 5, y0 + (b + 0.5) * tile * ppm / 5
                    r = tile * ppm * 0.045
                    dr.ellipse((cx - r, cy - r, cx + r, cy + r), fill=dark)
                    dr.ellipse((cx - r * 0.9, cy - r * 0.9, cx + r * 0.2, cy + r * 0.2), fill=light)
    canvas.paste(pic, (f.x, f.y), f.yaw)


def draw_mop_bucket(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    w, d = prop.size
    yellow = hex_color("#f2c200")
    out.append(f.box(0, 0, w, d, 0.06, 0.4, yellow, faces={PZ: hex_color("#6f8a96")}))
    out.append(f.box(w * 0.3, 0, w * 0.3, d * 0.9, 0.4, 0.5, (0.5, 0.5, 0.52)))
    out.append(f.rod((0.0, 0.0, 0.38), (-0.1, 0.3, 1.3), 0.035, hex_color("#1565c0")))
    for lx in (-w * 0.4, w * 0.4):
        for ly in (-d * 0.4, d * 0.4):
            out.append(f.cyl(lx, ly, 0.03, 0.03, 0, 0.06, (0.1, 0.1, 0.1)))
    shadow(canvas, f, w + 0.1, d + 0.1, 120)


def draw_cane(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    length, _ = prop.size
    wood = hex_color("#3e2418")
    out.append(f.rod((-length / 2, 0, 0.015), (length / 2, 0, 0.015), 0.028, wood))
    out.append(f.rod((length / 2 - 0.01, 0, 0.02), (length / 2 + 0.04, 0.1, 0.02), 0.03, wood))
    out.append(f.rod((length / 2 + 0.04, 0.1, 0.02), (length / 2 - 0.06, 0.14, 0.02), 0.03, wood))
    out.append(f.cyl(-length / 2, 0, 0.02, 0.02, 0, 0.03, (0.05, 0.05, 0.05)))
    canvas.shadow_polygon(f.rect(0.02, -0.02, length, 0.05), 120)


def draw_chair(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A wooden chair facing local +y: four legs, a seat, and a tall solid back rest along
    its -y edge that leans back a little (so that the way it is turned reads from above)."""
    w, d = prop.size
    wood, seat = hex_color("#6d4c35"), hex_color("#a0724f")
    out.append(f.box(0, 0, w, d, 0.42, 0.47, seat, faces={PZ: hex_color("#b5845c")}))
    for lx in (-w / 2 + 0.03, w / 2 - 0.03):
        for ly in (-d / 2 + 0.03, d / 2 - 0.03):
            out.append(f.box(lx, ly, 0.04, 0.04, 0, 0.42, wood))
        out.append(f.rod((lx, -d / 2 + 0.03, 0.45), (lx, -d / 2 - 0.05, 0.95), 0.045, wood))
    back = Box(
        f.p(0, -d / 2 - 0.02, 0.74),
        tilt_matrix(f.yaw, 9),
        np.array([w / 2, 0.025, 0.19]),
        hex_color("#5a3d28"),
        faces={PZ: hex_color("#3e2a1b")},
    )
    out.append(back)
    shadow(canvas, f, w + 0.1, d + 0.2, 130, ly=-0.04)


def draw_worker_on_ladder(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A worker in a hard hat on a stepladder, doing its ``task``: lifting a box, reaching up
    to the top shelf, unscrewing a ceiling lamp, or working in an open ceiling panel."""
    w, d = prop.size
    task = prop.get("task", "box")
    # Reaching to a shelf top, the worker stands lower than at the ceiling.
    step = 0.62 if task == "top_shelf" else 1.02
    _ladder(f, out, canvas, w, d, top=step - 0.02)
    worker = Prop(
        "person",
        prop.xy,
        (0.5, 0.35),
        prop.rotation,
        {
            "pose": "standing",
            "role": "worker",
            "arms": {"box": "none", "top_shelf": "forward_up"}.get(task, "up"),
        },
        prop.seed,
    )
    sub: Out = []
    draw_person(worker, Frame(worker), sub, Canvas((0, 0, 1, 1), 1))
    out.extend(lifted(sub, step))
    head = f.p(0, 0.0, step + 1.62)
    out.append(Ellipsoid(head, np.eye(3), np.array([0.14, 0.15, 0.08]), hex_color("#ffd000")))
    if task == "box":
        out.append(f.box(0, 0.35, 0.35, 0.25, 2.0, 2.25, hex_color("#b58450")))
    elif task == "top_shelf":
        # Both arms forward and up, pushing a carton onto the top of the shelf in front.
        z = step + 1.42 + 0.1
        out.append(
            f.box(
                0,
                0.72,
                0.4,
                0.3,
                z - 0.1,
                z + 0.18,
                hex_color("#b58450"),
                faces={PZ: hex_color("#c99a62")},
            )
        )
        out.append(f.box(0, 0.72, 0.08, 0.31, z + 0.18, z + 0.185, (0.85, 0.78, 0.6)))  # its tape
    elif task == "ceiling_lamp":
        # A round ceiling lamp hanging on a short stem; its glass cover in the worker's hand.
        out.append(f.rod((0, 0.3, 2.98), (0, 0.3, 2.8), 0.03, (0.3, 0.3, 0.3)))
        out.append(f.cyl(0, 0.3, 0.22, 0.22, 2.68, 2.8, (0.95, 0.95, 0.9), top=(1.0, 1.0, 0.85)))
        out.append(f.ell(0, 0.3, 2.66, 0.06, 0.06, 0.07, (1.0, 0.98, 0.7)))  # the bulb
        out.append(
            f.cyl(0.3, 0.22, 0.16, 0.16, 2.3, 2.36, (0.92, 0.95, 0.98), top=(0.98, 0.98, 1.0))
        )
    else:  # ceiling_panel: the removed tile held up at an angle, cables hanging from the gap
        out.append(
            Box(
                f.p(0.15, 0.35, 2.6),
                tilt_matrix(f.yaw, 55),
                np.array([0.3, 0.3, 0.01]),
                (0.93, 0.93, 0.9),
            )
        )
        out.append(f.box(0, 0.2, 0.62, 0.62, 2.96, 2.99, (0.08, 0.08, 0.09)))
        grid = (0.8, 0.8, 0.8)
        for lx in (-0.31, 0.31):
            out.append(f.box(lx, 0.2, 0.03, 1.8, 2.95, 2.97, grid))
        for ly in (-0.11, 0.51):
            out.append(f.box(0, ly, 1.8, 0.03, 2.95, 2.97, grid))
        for k, (lx, col) in enumerate(((-0.15, "#d32f2f"), (0.0, "#1565c0"), (0.15, "#f9a825"))):
            out.append(
                f.rod((lx, 0.2, 2.96), (lx + 0.05 * k, 0.3, 2.4 - 0.1 * k), 0.02, hex_color(col))
            )


def draw_barrier(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """Posts with bases and striped tape across the prop's width; ``rope``: a rope instead;
    ``across``: from wall to wall of its passage (the width from :mod:`cors.sim.fitting`)."""
    w, _ = prop.size
    tape = rgb(prop.get("color", "#d32f2f"))
    posts = max(2, math.ceil(w / 1.5) + 1)
    inset = 0.16 if prop.get("across", False) else 0.0  # end posts against the walls
    xs = [-w / 2 + inset + (w - 2 * inset) * k / (posts - 1) for k in range(posts)]
    for x in xs:
        out.append(f.cyl(x, 0, 0.15, 0.15, 0, 0.03, (0.15, 0.15, 0.15)))
        out.append(f.cyl(x, 0, 0.03, 0.03, 0, 1.0, (0.2, 0.2, 0.22), top=hex_color("#d0d0d0")))
        shadow(canvas, f, 0.35, 0.35, 100, lx=x)
    if prop.get("rope", False):
        for a, b in zip(xs, xs[1:], strict=False):
            mid = (a + b) / 2
            for p, q in (((a, 0, 0.95), (mid, 0, 0.8)), ((mid, 0, 0.8), (b, 0, 0.95))):
                out.append(f.rod(p, q, 0.04, tuple(c / 255 for c in tape)))
        canvas.shadow_polygon(f.rect(0, -0.2, w, 0.06), 70)
        return
    stripes = Image.new("RGB", (max(16, int(w * 60)), 8), (250, 250, 250))
    draw = ImageDraw.Draw(stripes)
    for k in range(0, stripes.width, 16):
        draw.polygon([(k, 0), (k + 8, 0), (k + 4, 8), (k - 4, 8)], fill=tape)
    tex = np.asarray(stripes)
    out.append(
        Box(
            f.p(0, 0, 0.93),
            tilt_matrix(f.yaw, 0),
            np.array([w / 2, 0.04, 0.01]),
            tape,
            textures={PZ: tex, NY: tex, PY: tex},
        )
    )
    canvas.shadow_polygon(f.rect(0, -0.2, w, 0.06), 70)


def draw_trolley(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A service trolley. ``load``: a drawer cart with items on top (drawers), open steel
    shelves of sterile instrument packs and peel pouches (instruments) or of stacked plates
    in a rack (plates), a tall closed meal cabinet with latched doors (a latch bar across
    their seam), vents, tray slots behind its end window, covered plates on top and a push
    handle (meals) — pictures from :mod:`cors.sim.loads`."""
    w, d = prop.size
    load = prop.get("load", "drawers")
    body = color_of(prop, "#dfe7ee")
    steel = (0.78, 0.8, 0.83)
    for lx in (-w * 0.4, w * 0.4):
        for ly in (-d * 0.4, d * 0.4):
            out.append(f.cyl(lx, ly, 0.05, 0.05, 0, 0.12, (0.1, 0.1, 0.1)))
    handle_z = 1.0 if load != "meals" else 1.15
    out.append(
        f.rod(
            (-w / 2, d / 2 + 0.06, handle_z),
            (w / 2, d / 2 + 0.06, handle_z),
            0.04,
            (0.35, 0.38, 0.42),
        )
    )
    for lx in (-w / 2 + 0.03, w / 2 - 0.03):
        out.append(
            f.rod((lx, d / 2, handle_z), (lx, d / 2 + 0.06, handle_z), 0.03, (0.35, 0.38, 0.42))
        )
    rng = random.Random(prop.seed)
    if load in ("instruments", "plates"):
        for z in (0.15, 0.52, 0.88):
            out.append(f.box(0, 0, w, d, z, z + 0.03, steel))
        for lx in (-w / 2 + 0.02, w / 2 - 0.02):
            for ly in (-d / 2 + 0.02, d / 2 - 0.02):
                out.append(f.box(lx, ly, 0.03, 0.03, 0.12, 0.95, steel))
        for z in (0.18, 0.55, 0.91):
            if load == "plates":
                cols, rows = 2, max(2, int(d / 0.28))
                lw, ld, sh = w * 0.92, d * 0.92, 0.13
                side = loads.plates_side(ld, sh, rows)
                out.append(
                    f.box(
                        0,
                        0,
                        lw,
                        ld,
                        z,
                        z + sh,
                        (0.97, 0.97, 0.97),
                        textures={
                            PZ: loads.plates_top(lw, ld, cols, rows),
                            PX: side,
                            NX: side,
                            PY: loads.plates_side(lw, sh, cols),
                            NY: loads.plates_side(lw, sh, cols),
                        },
                    )
                )
                continue
            # Two wrap packs at one end, peel pouches at the other.
            pw, pd = w * 0.42, d * 0.45
            for lx in (-w / 4, w / 4):
                top = loads.wrap_pack_top(pw, pd)
                side = loads.wrap_pack_side(pw, 0.1)
                out.append(
                    f.box(
                        lx,
                        -d / 4,
                        pw - 0.02,
                        pd,
                        z,
                        z + 0.1,
                        hex_color("#3b7dd8"),
                        textures={PZ: top, NY: side, PY: side},
                    )
                )
            for k in range(3):
                pouch = np.asarray(loads.peel_pouch(w * 0.28, d * 0.42, (k + int(z * 10)) % 3))
                out.append(
                    f.box(
                        -w / 3 + k * w / 3,
                        d / 4,
                        w * 0.28,
                        d * 0.42,
                        z,
                        z + 0.012,
                        (0.93, 0.93, 0.94),
                        textures={PZ: pouch},
                    )
                )
    elif load == "meals":
        h = 1.35
        doors = loads.cabinet_doors(d, h - 0.12)
        end = loads.cabinet_end(w, h - 0.12)
        out.append(
            f.box(
                0,
                0,
                w,
                d,
                0.12,
                h,
                (0.8, 0.82, 0.85),
                faces={PZ: (0.74, 0.76, 0.8)},
                textures={PX: doors, NX: doors, PY: end, NY: end},
            )
        )
        out.append(f.box(0, 0, w + 0.04, d + 0.04, h, h + 0.03, (0.62, 0.65, 0.7)))  # top rim
        # Shut: a swing latch bar across the seam of both doors on each long side, and on the
        # top a tray of meals under domed plate covers (what the cabinet carries).
        for sgn in (-1, 1):
            out.append(
                f.box(sgn * (w / 2 + 0.015), 0, 0.03, d * 0.34, 0.74, 0.78, (0.2, 0.21, 0.23))
            )
        out.append(f.box(0, 0, w * 0.85, d * 0.7, h + 0.03, h + 0.05, hex_color("#c8b27a")))
        for k in range(3):
            ly = -d * 0.22 + k * d * 0.22
            out.append(f.cyl(0, ly, 0.11, 0.11, h + 0.05, h + 0.06, (0.97, 0.97, 0.96)))
            out.append(f.ell(0, ly, h + 0.06, 0.09, 0.09, 0.06, (0.86, 0.87, 0.9)))
            out.append(f.cyl(0, ly, 0.015, 0.015, h + 0.11, h + 0.13, (0.3, 0.3, 0.32)))
    else:
        drawers = Image.new("RGB", (60, 60), tuple(int(c * 255) for c in body))
        dr = ImageDraw.Draw(drawers)
        for k in range(4):
            dr.rectangle((4, 4 + k * 14, 55, 14 + k * 14), outline=(90, 110, 130), width=2)
            dr.rectangle((24, 8 + k * 14, 35, 10 + k * 14), fill=(90, 110, 130))
        tex = np.asarray(drawers)
        out.append(
            f.box(
                0,
                0,
                w,
                d,
                0.12,
                0.9,
                body,
                faces={PZ: hex_color("#b0c4d4")},
                textures={NY: tex, PY: tex},
            )
        )
        for _ in range(4):
            lx, ly = rng.uniform(-w * 0.3, w * 0.3), rng.uniform(-d * 0.35, d * 0.35)
            c = rng.choice([(0.95, 0.95, 0.95), (0.3, 0.6, 0.9), (0.9, 0.3, 0.3), (0.4, 0.8, 0.5)])
            out.append(f.box(lx, ly, 0.12, 0.1, 0.9, 0.9 + rng.uniform(0.05, 0.15), c))
    shadow(canvas, f, w + 0.1, d + 0.1, 120)


def draw_box(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A standing cardboard box, taped shut or (``open``) with its flaps up."""
    w, d = prop.size
    color = color_of(prop, "#b58450")
    top = Image.new("RGB", (80, 64), tuple(int(c * 255) for c in color))
    dr = ImageDraw.Draw(top)
    dr.line((0, 32, 80, 32), fill=shade(rgb(prop.get("color", "#b58450")), 0.7), width=2)
    dr.rectangle((34, 0, 46, 64), fill=(200, 180, 140))
    if prop.get("open", False):
        out.append(f.box(0, 0, w, d, 0, 0.4, color, faces={PZ: (0.25, 0.18, 0.1)}))
        flap = scaled(color, 0.85)
        for side in (-1, 1):
            out.append(
                Box(
                    f.p(side * (w / 2 + 0.06), 0, 0.44),
                    tilt_matrix(f.yaw + 90, side * 60),
                    np.array([d / 2, 0.005, 0.12]),
                    flap,
                )
            )
        for k in range(3):
            out.append(
                f.box(
                    -w / 4 + k * w / 4,
                    0,
                    0.08,
                    d * 0.6,
                    0.3,
                    0.46,
                    [(0.85, 0.2, 0.2), (0.2, 0.45, 0.85), (0.95, 0.8, 0.2)][k],
                )
            )
    else:
        out.append(f.box(0, 0, w, d, 0, 0.4, color, textures={PZ: np.asarray(top)}))
    shadow(canvas, f, w + 0.12, d + 0.12, 130)


def draw_spill(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A splat of a substance in ``color`` with droplets; ``clear``: a colourless liquid that
    shows as a sheen and a rim on the floor; ``substance``: oil (translucent gold, glossy,
    a thick rounded rim) or soup (opaque, with vegetables, herbs and noodles in it);
    ``across``: the pool runs across its region from wall to wall."""
    w, d = prop.size
    substance = prop.get("substance", "plain")
    default = {"oil": "#d6a012", "soup": "#cc541e"}.get(substance, "#c0392b")
    color = rgb(prop.get("color", default))
    clear = bool(prop.get("clear", False))
    across = bool(prop.get("across", False))
    rng = random.Random(prop.seed)
    roughness = 0.2 if substance == "oil" else 0.35
    outline = liquids.pool_outline(f, w, d, prop.seed, roughness, across)
    if substance == "oil":
        liquids.paint_oil(canvas, outline, prop.seed, color)
    elif substance == "soup":
        liquids.paint_soup(canvas, out, outline, prop.seed, color)
    else:
        liquids.paint_plain(canvas, outline, color, clear, 110)
    for k in range(10):
        a = rng.uniform(0, 2 * math.pi)
        r = rng.uniform(0.55, 0.85)
        x, y = f.xy(math.cos(a) * w * r, math.sin(a) * d * r)
        drop = blob(
            x, y, rng.uniform(0.05, 0.14), rng.uniform(0.05, 0.12), 0, prop.seed + k, points=10
        )
        if across and not _inside_across(f, x, y):
            continue
        if substance == "oil":
            canvas.polygon(drop, fill=(*color, 160), outline=(*shade(color, 0.62), 230), width=3)
            canvas.wet_draw.polygon(canvas.pts(drop), fill=255)
            continue
        canvas.polygon(drop, fill=(225, 238, 245, 60) if clear else (*color, 225))
        if clear:
            canvas.wet_draw.polygon(canvas.pts(drop), fill=255)


def draw_cable(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    """A cable winding across the floor from a wall socket box (local -x) to a plug (+x);
    ``taped``: grey tape strips over it; ``lamp``: it ends at a lamp on a side table;
    ``socket: wall``: the socket is a plate on the wall behind the -x end (the cable reaches
    back to the wall, :mod:`cors.sim.fitting`)."""
    w, d = prop.size
    color = rgb(prop.get("color", "#ff6f00"))
    rng = random.Random(prop.seed)
    phase = rng.uniform(0, math.pi)
    amp = (d / 2 - 0.05) if d > 0.12 else 0.0
    n = 60
    pts = []
    for k in range(n + 1):
        lx = -w / 2 + w * k / n
        pts.append(f.xy(lx, amp * math.sin(2 * math.pi * 1.3 * k / n + phase)))
    width = max(2, int(0.03 * canvas.ppm))
    canvas.shadow_draw.line(
        canvas.pts([(x + 0.01, y - 0.01) for x, y in pts]), fill=150, width=width + 2, joint="curve"
    )
    canvas.draw.line(
        canvas.pts(pts), fill=(*shade(color, 0.4), 255), width=width + 2, joint="curve"
    )
    canvas.draw.line(canvas.pts(pts), fill=(*color, 255), width=width, joint="curve")
    if prop.get("taped", False):
        for k in range(1, 5):
            lx = -w / 2 + w * k / 5
            ly = amp * math.sin(2 * math.pi * 1.3 * k / 5 + phase)
            canvas.polygon(
                f.rect(lx, ly, 0.12, 0.3),
                fill=(150, 150, 150, 255),
                outline=(110, 110, 110),
                width=2,
            )
    end_y = amp * math.sin(2 * math.pi * 1.3 + phase)
    if prop.get("lamp", False):
        out.append(
            f.box(
                w / 2 + 0.2,
                end_y,
                0.45,
                0.45,
                0,
                0.72,
                hex_color("#6b4a2e"),
                faces={PZ: hex_color("#b07d4f")},
            )
        )
        out.append(f.cyl(w / 2 + 0.2, end_y, 0.06, 0.06, 0.72, 0.76, (0.2, 0.2, 0.2)))
        out.append(
            f.rod((w / 2 + 0.2, end_y, 0.76), (w / 2 + 0.2, end_y, 1.0), 0.025, (0.2, 0.2, 0.2))
        )
        out.append(
            f.cyl(
                w / 2 + 0.2,
                end_y,
                0.15,
                0.15,
                0.95,
                1.12,
                hex_color("#f3d98a"),
                top=hex_color("#fff4c8"),
            )
        )
    else:
        out.append(f.box(w / 2, end_y, 0.12, 0.07, 0, 0.05, hex_color("#ff6f00")))
    sy = amp * math.sin(phase)
    if prop.get("on_wall", False):
        # The socket on the wall face (socket: wall): a white plate with two outlets, the
        # plug in one and the cable dropping from it to the floor.
        plate = Image.new("RGB", (60, 40), (244, 244, 240))
        dp = ImageDraw.Draw(plate)
        dp.rectangle((0, 0, 59, 39), outline=(150, 150, 150), width=2)
        for ox in (8, 34):
            dp.rectangle((ox, 10, ox + 18, 30), fill=(225, 225, 222), outline=(120, 120, 120))
            dp.rectangle((ox + 5, 15, ox + 7, 21), fill=(30, 30, 30))
            dp.rectangle((ox + 11, 15, ox + 13, 21), fill=(30, 30, 30))
        tex = np.asarray(plate)
        # 1.5 times a real plate's size, so that it shows from the aisle's cameras.
        out.append(
            f.box(
                -w / 2 + 0.015, sy, 0.03, 0.36, 0.28, 0.52, (0.96, 0.96, 0.94), textures={PX: tex}
            )
        )
        out.append(f.box(-w / 2 + 0.07, sy - 0.08, 0.08, 0.06, 0.36, 0.44, (0.1, 0.1, 0.1)))
        out.append(
            f.rod(
                (-w / 2 + 0.1, sy - 0.08, 0.4),
                (-w / 2 + 0.14, sy, 0.02),
                0.025,
                tuple(c / 255 for c in color),
            )
        )
        return
    # The socket: a white face plate on the wall end.
    out.append(
        f.box(
            -w / 2,
            sy,
            0.2,
            0.12,
            0,
            0.07,
            (0.12, 0.12, 0.12),
            faces={PZ: (0.9, 0.9, 0.9)},
        )
    )
    out.append(f.box(-w / 2 - 0.05, sy, 0.04, 0.14, 0.2, 0.34, (0.95, 0.95, 0.93)))


def draw_person_prop(prop: Prop, f: Frame, out: Out, canvas: Canvas) -> None:
    draw_person(prop, f, out, canvas)


DRAW: dict[str, Drawer] = {
    "person": draw_person_prop,
    "infant": draw_infant,
    "worker_on_ladder": draw_worker_on_ladder,
    "ladder": draw_ladder,
    "puddle": draw_puddle,
    "spill": draw_spill,
    "floor_sign": draw_floor_sign,
    "wall_sign": draw_wall_sign,
    "barrier": draw_barrier,
    "cart": draw_cart,
    "trolley": draw_trolley,
    "wheelchair": draw_wheelchair,
    "box": draw_box,
    "fallen_box": draw_fallen_box,
    "tactile_paving": draw_tactile_paving,
    "floor_sticker": draw_floor_sticker,
    "mop_bucket": draw_mop_bucket,
    "cane": draw_cane,
    "chair": draw_chair,
    "cable": draw_cable,
    "bed": things.draw_bed,
    "sofa": things.draw_sofa,
    "curtain": things.draw_curtain,
    "till": things.draw_till,
    "piano": things.draw_piano,
    "table": things.draw_table,
    "desk": things.draw_desk,
    "host_desk": things.draw_host_desk,
    "printer": things.draw_printer,
    "pallet": things.draw_pallet,
    "luggage_trolley": things.draw_luggage_trolley,
    "suitcase": things.draw_suitcase,
    "cup": things.draw_cup,
    "bowl": things.draw_bowl,
    "bottle": things.draw_bottle,
    "canister": things.draw_canister,
    "granules": things.draw_granules,
    "syringes": things.draw_syringes,
    "swabs": things.draw_swabs,
    "napkin": things.draw_napkin,
    "packet": things.draw_packet,
    "paper_cups": things.draw_paper_cups,
    **DRAW_PUBLIC,
}

# Flat props are painted first so that standing props' shadows fall on top of them.
FLAT = ("tactile_paving", "floor_sticker", "puddle", "spill", "cable", "granules", "swabs")


def situation_drawing(situation: Situation) -> tuple[list[Primitive], Layer]:
    """The solids and the floor layer that draw a situation's props."""
    x0, y0, x1, y1 = situation.rect
    canvas = Canvas((x0 - MARGIN, y0 - MARGIN, x1 + MARGIN, y1 + MARGIN), DECAL_PPM)
    solids: list[Primitive] = []
    ordered = sorted(situation.props, key=lambda p: p.kind not in FLAT)
    for prop in ordered:
        DRAW[prop.kind](prop, Frame(prop, situation.rect), solids, canvas)
    return solids, canvas.finish()


def prop_points(situation: Situation) -> tuple[list[tuple[float, float, float]], np.ndarray]:
    """Where the props reach: the highest point of each prop taller than 1.2 m (cameras
    tilt up to keep it in view), and the corners of every prop's bounding box, ``(k, 3)``
    (a good view keeps them in the image)."""
    tops = []
    corners = []
    for prop in situation.props:
        box = prop_corners(prop)
        top = float(box[:, 2].max())
        if top > 1.2:
            tops.append((prop.xy[0], prop.xy[1], top))
        corners += [tuple(c) for c in box]
    return tops, np.array(corners, dtype=float).reshape(-1, 3)


def prop_corners(prop: Prop) -> np.ndarray:
    """The corners of the prop's bounding box (world, ``(8, 3)``), or of its footprint on
    the floor (``(4, 3)``) for a flat prop."""
    solids: list[Primitive] = []
    DRAW[prop.kind](prop, Frame(prop), solids, Canvas((0, 0, 1, 1), 1))
    if solids:
        pts = np.vstack([s.corners() for s in solids])
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        return np.array(
            [(x, y, z) for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (0.0, hi[2])],
            dtype=float,
        )
    return np.array([(x, y, 0.0) for x, y in Frame(prop).rect(0, 0, *prop.size)], dtype=float)


UPPER_BODY = 0.75
"""Metres below the top of an upright person's head that a ``detail`` person is framed
down to: the head, the shoulders and the chest to the waist, where the hands hold things."""


def detail_corners(prop: Prop) -> np.ndarray:
    """The corners of what ``detail: true`` frames of the prop (world, ``(8, 3)``): the prop's
    bounding box, or a person's upper body, whatever the pose — an upright person's head,
    shoulders and hands down to :data:`UPPER_BODY` below the top of the head (with what the
    hands hold up there), a lying person's head, arms and chest (local ``y`` above the
    waist), a crouching or kneeling person whole (compact already)."""
    if prop.kind != "person":
        return prop_corners(prop)
    solids: list[Primitive] = []
    DRAW[prop.kind](prop, Frame(prop), solids, Canvas((0, 0, 1, 1), 1))
    pose = prop.get("pose", "standing")
    boxes = [s.corners() for s in solids]
    if pose == "lying":
        a = math.radians(prop.rotation)

        def along(pts: np.ndarray) -> np.ndarray:
            return -(pts[:, 0] - prop.xy[0]) * math.sin(a) + (pts[:, 1] - prop.xy[1]) * math.cos(a)

        boxes = [b for b in boxes if along(b).mean() > -0.05]  # not the belly and legs
    elif pose not in ("crouching", "kneeling"):
        top = max(float(b[:, 2].max()) for b in boxes)
        boxes = [b for b in boxes if b[:, 2].mean() >= top - UPPER_BODY]
    pts = np.vstack(boxes)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    return np.array(
        [(x, y, z) for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])],
        dtype=float,
    )


def text_faces(situation: Situation) -> list[TextFace]:
    """The texts the situation's props print, where and how large (for legibility)."""
    canvas = Canvas((0, 0, 1, 1), DECAL_PPM)
    for prop in situation.props:
        DRAW[prop.kind](prop, Frame(prop), [], canvas)
    return canvas.texts
