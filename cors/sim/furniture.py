"""The fixed part of a scene as solids and a floor layer: walls, furniture, fixture signs.

Each furniture kind is drawn by one small function below, from boxes with its own colours
and face pictures (products on shelves, keys on a piano, sheets on a bed), so that a viewer
tells the kinds apart from overhead.
"""

from __future__ import annotations

import math
import zlib

import numpy as np
from PIL import Image, ImageDraw

from cors.kinds import FURNITURE
from cors.sim.fixtures import FIXTURES, door_solids
from cors.sim.primitives import (
    NX,
    NY,
    PX,
    PY,
    PZ,
    Box,
    Cylinder,
    Ellipsoid,
    Primitive,
    hex_color,
    yaw_matrix,
)
from cors.sim.scene import Furniture, Scene, Sign
from cors.sim.shelving import end_cap, grocery_face, shelf_top
from cors.sim.textures import Canvas, Layer, fit_text, rgb, shade, text_panel

FLOOR_PPM = 64
"""Floor texels per metre: finer than a pixel of a 3 m high camera at 512 px."""


def _seed(text: str) -> int:
    return zlib.crc32(text.encode())


def _top_texture(
    f: Furniture, base: str, ppm: int = 48, under: Image.Image | None = None
) -> np.ndarray | None:
    """The furniture's top face with its label printed on it, if it has one (on ``under``,
    a picture of the bare top, if given)."""
    if not f.label:
        return None if under is None else np.asarray(under)
    x0, y0, x1, y1 = f.rect
    w, h = max(8, int((x1 - x0) * ppm)), max(8, int((y1 - y0) * ppm))
    bg = rgb(base)
    img = under.resize((w, h)) if under is not None else Image.new("RGB", (w, h), bg)
    draw = ImageDraw.Draw(img)
    vertical = h > 2 * w
    if vertical:
        img = img.rotate(90, expand=True)
        draw = ImageDraw.Draw(img)
    iw, ih = img.size
    # A placard of at most 1.6 m along the top, so that the label reads without hiding the top.
    pw = int(min(iw * 0.9, 1.6 * ppm))
    ph = int(min(ih * 0.8, pw * 0.3))
    box = ((iw - pw) // 2, (ih - ph) // 2, (iw + pw) // 2, (ih + ph) // 2)
    draw.rectangle(box, fill=(250, 250, 245), outline=(30, 30, 30), width=max(1, ph // 12))
    fit_text(draw, f.label, box, (20, 20, 20))
    if vertical:
        img = img.rotate(-90, expand=True)
    return np.asarray(img)


class _Shape:
    """A furniture item's footprint, height and colours, as its drawer needs them."""

    def __init__(self, f: Furniture):
        style = FURNITURE[f.kind]
        self.x0, self.y0, self.x1, self.y1 = f.rect
        self.cx, self.cy = (self.x0 + self.x1) / 2, (self.y0 + self.y1) / 2
        self.w, self.d, self.h = self.x1 - self.x0, self.y1 - self.y0, f.height
        self.side, self.top = hex_color(style.color), hex_color(style.top)
        label = _top_texture(f, style.top)
        self.textures = {PZ: label} if label is not None else {}
        self.long_x = self.w >= self.d


def _shelf(f: Furniture, g: _Shape) -> list[Primitive]:
    cx, cy, w, d, h, side, long_x = g.cx, g.cy, g.w, g.d, g.h, g.side, g.long_x
    # Grocery gondola: products front-on on both long faces, promotion end caps,
    # overstock on top (cors.sim.shelving).
    seed = _seed(f.id)
    a, b = grocery_face(seed, max(w, d), h), grocery_face(seed + 1, max(w, d), h)
    ends = end_cap(seed, min(w, d), h), end_cap(seed + 1, min(w, d), h)
    faces = (
        {PY: a, NY: b, PX: ends[0], NX: ends[1]}
        if long_x
        else {PX: a, NX: b, PY: ends[0], NY: ends[1]}
    )
    top_tex = _top_texture(f, FURNITURE[f.kind].top, under=shelf_top(seed, w, d))
    return [Box.on_floor(cx, cy, w, d, 0, h, side, textures={**faces, PZ: top_tex})]


def _checkout(f: Furniture, g: _Shape) -> list[Primitive]:
    x1, y1, cx, cy, w, d, h, side, top = g.x1, g.y1, g.cx, g.cy, g.w, g.d, g.h, g.side, g.top
    long_x = g.long_x
    textures = g.textures
    belt = 0.45
    out: list[Primitive] = [
        Box.on_floor(cx, cy, w, d, 0, h, side, faces={PZ: hex_color("#c9ccd1")}, textures=textures)
    ]
    if long_x:
        out.append(Box.on_floor(cx - w * 0.1, cy, w * 0.7, min(belt, d * 0.6), h, h + 0.02, top))
        out.append(
            Box.on_floor(
                x1 - 0.3,
                cy,
                0.35,
                0.3,
                h,
                h + 0.3,
                hex_color("#1e1e1e"),
                faces={PZ: hex_color("#3a6ec0")},
            )
        )
    else:
        out.append(Box.on_floor(cx, cy - d * 0.1, min(belt, w * 0.6), d * 0.7, h, h + 0.02, top))
        out.append(
            Box.on_floor(
                cx,
                y1 - 0.3,
                0.3,
                0.35,
                h,
                h + 0.3,
                hex_color("#1e1e1e"),
                faces={PZ: hex_color("#3a6ec0")},
            )
        )
    return out


def _table_desk(f: Furniture, g: _Shape) -> list[Primitive]:
    x0, y0, x1, y1, cx, cy, w, d, h = g.x0, g.y0, g.x1, g.y1, g.cx, g.cy, g.w, g.d, g.h
    side, top, long_x, k = g.side, g.top, g.long_x, f.kind
    textures = g.textures
    out: list[Primitive] = [Box.on_floor(cx, cy, w, d, h - 0.05, h, top, textures=textures)]
    for lx in (x0 + 0.06, x1 - 0.06):
        for ly in (y0 + 0.06, y1 - 0.06):
            out.append(Box.on_floor(lx, ly, 0.06, 0.06, 0, h - 0.05, side))
    if k == "desk":
        mx, my = (cx, y1 - 0.15) if long_x else (x1 - 0.15, cy)
        out.append(
            Box.on_floor(
                mx,
                my,
                0.5 if long_x else 0.05,
                0.05 if long_x else 0.5,
                h,
                h + 0.35,
                hex_color("#202428"),
            )
        )
    else:
        out.extend(_table_chairs(f))
        r = min(w, d) * 0.18
        for px_, py_ in (
            ((cx - w / 4, cy), (cx + w / 4, cy)) if long_x else ((cx, cy - d / 4), (cx, cy + d / 4))
        ):
            out.append(
                Cylinder(
                    px_, py_, r, r, h, h + 0.015, hex_color("#f7f7f4"), top=hex_color("#fbfbf8")
                )
            )
    return out


def _chair(f: Furniture, g: _Shape) -> list[Primitive]:
    x1, y1, cx, cy, w, d, h, side, top = g.x1, g.y1, g.cx, g.cy, g.w, g.d, g.h, g.side, g.top
    long_x = g.long_x
    seat = min(h, 0.45)
    out: list[Primitive] = [Box.on_floor(cx, cy, w, d, seat - 0.05, seat, top)]
    out.append(
        Box.on_floor(cx, y1 - 0.03, w, 0.06, seat, h, side)
        if not long_x or w == d
        else Box.on_floor(x1 - 0.03, cy, 0.06, d, seat, h, side)
    )
    return out


def _bench(f: Furniture, g: _Shape) -> list[Primitive]:
    x0, y0, x1, y1, cx, cy, w, d, h = g.x0, g.y0, g.x1, g.y1, g.cx, g.cy, g.w, g.d, g.h
    side, top, long_x = g.side, g.top, g.long_x
    out: list[Primitive] = [Box.on_floor(cx, cy, w, d, h - 0.05, h, top)]
    n = max(2, int((w if long_x else d) / 0.12))
    for i in range(1, n):
        if long_x:
            out.append(Box.on_floor(cx, y0 + d * i / n, w, 0.015, h, h + 0.005, shade_c(top, 0.7)))
        else:
            out.append(Box.on_floor(x0 + w * i / n, cy, 0.015, d, h, h + 0.005, shade_c(top, 0.7)))
    for lx in (x0 + 0.1, x1 - 0.1) if long_x else (cx,):
        for ly in (cy,) if long_x else (y0 + 0.1, y1 - 0.1):
            out.append(
                Box.on_floor(
                    lx,
                    ly,
                    0.08 if long_x else w * 0.9,
                    d * 0.9 if long_x else 0.08,
                    0,
                    h - 0.05,
                    side,
                )
            )
    return out


def _piano(f: Furniture, g: _Shape) -> list[Primitive]:
    x0, y0, cx, cy, w, d, h, side, top = g.x0, g.y0, g.cx, g.cy, g.w, g.d, g.h, g.side, g.top
    long_x = g.long_x
    # An upright piano: the keyboard runs along the south (or west) side of the body.
    keys = _piano_keys(w if long_x else d)
    if long_x:
        body = Box.on_floor(cx, cy + 0.12, w, d - 0.25, 0, h, side, faces={PZ: top})
        keyboard = Box.on_floor(
            cx, y0 + 0.12, w * 0.92, 0.24, 0.72, 0.74, (1, 1, 1), textures={PZ: keys}
        )
    else:
        body = Box.on_floor(cx + 0.12, cy, w - 0.25, d, 0, h, side, faces={PZ: top})
        keyboard = Box.on_floor(
            x0 + 0.12,
            cy,
            0.24,
            d * 0.92,
            0.72,
            0.74,
            (1, 1, 1),
            textures={PZ: np.rot90(keys, -1).copy()},
        )
    return [body, keyboard, Box.on_floor(cx, cy, w, d, 0, 0.7, side)]


def _bed(f: Furniture, g: _Shape) -> list[Primitive]:
    x1, y1, cx, cy, w, d, h, top, long_x = g.x1, g.y1, g.cx, g.cy, g.w, g.d, g.h, g.top, g.long_x
    textures = g.textures
    out: list[Primitive] = [
        Box.on_floor(cx, cy, w, d, 0, h, hex_color("#9aa4ae"), faces={PZ: top}, textures=textures)
    ]
    if long_x:
        out.append(Box.on_floor(x1 - 0.25, cy, 0.35, d * 0.7, h, h + 0.1, (1, 1, 1)))
        out.append(
            Box.on_floor(cx - 0.25, cy, w * 0.6, d * 0.98, h, h + 0.06, hex_color("#7fa7d6"))
        )
    else:
        out.append(Box.on_floor(cx, y1 - 0.25, w * 0.7, 0.35, h, h + 0.1, (1, 1, 1)))
        out.append(
            Box.on_floor(cx, cy - 0.25, w * 0.98, d * 0.6, h, h + 0.06, hex_color("#7fa7d6"))
        )
    return out


def _plant(f: Furniture, g: _Shape) -> list[Primitive]:
    cx, cy, w, d, h, side, top = g.cx, g.cy, g.w, g.d, g.h, g.side, g.top
    r = min(w, d) / 2
    return [
        Cylinder(cx, cy, r * 0.55, r * 0.55, 0, 0.4, side, top=hex_color("#3a2a1a")),
        Ellipsoid.at(cx, cy, max(0.6, h * 0.65), r, r, max(0.3, h * 0.35), top),
        Ellipsoid.at(
            cx + r * 0.35,
            cy - r * 0.3,
            max(0.6, h * 0.7),
            r * 0.6,
            r * 0.6,
            max(0.25, h * 0.3),
            shade_c(top, 1.25),
        ),
    ]


def _fridge(f: Furniture, g: _Shape) -> list[Primitive]:
    cx, cy, w, d, h, side, top, textures = g.cx, g.cy, g.w, g.d, g.h, g.side, g.top, g.textures
    long_x = g.long_x
    glass = _fridge_glass(max(w, d), h)
    faces = {PY: glass, NY: glass} if long_x else {PX: glass, NX: glass}
    return [Box.on_floor(cx, cy, w, d, 0, h, side, faces={PZ: top}, textures={**faces, **textures})]


def _lift(f: Furniture, g: _Shape) -> list[Primitive]:
    cx, cy, w, d, h, side, top, textures = g.cx, g.cy, g.w, g.d, g.h, g.side, g.top, g.textures
    long_x = g.long_x
    doors = _lift_doors(max(w, d), h)
    faces = {PY: doors, NY: doors} if long_x else {PX: doors, NX: doors}
    return [Box.on_floor(cx, cy, w, d, 0, h, side, faces={PZ: top}, textures={**faces, **textures})]


def _bar(f: Furniture, g: _Shape) -> list[Primitive]:
    x0, y0, cx, cy, w, d, h, side, top = g.x0, g.y0, g.cx, g.cy, g.w, g.d, g.h, g.side, g.top
    long_x = g.long_x
    textures = g.textures
    out: list[Primitive] = [
        Box.on_floor(cx, cy, w, d, 0, h, side, faces={PZ: top}, textures=textures)
    ]
    n = max(2, int(max(w, d) / 0.5))
    for i in range(n):
        t = (i + 0.5) / n
        bx, by = (x0 + w * t, cy) if long_x else (cx, y0 + d * t)
        out.append(
            Cylinder(
                bx,
                by,
                0.04,
                0.04,
                h,
                h + 0.3,
                hex_color(["#2f6b2f", "#7a2020", "#c8a040"][i % 3]),
                top=hex_color("#d0d0d0"),
            )
        )
    return out


def _plain(f: Furniture, g: _Shape) -> list[Primitive]:
    """Counters, cabinets, stages and the other plain kinds: a box in the kind's colours."""
    return [
        Box.on_floor(g.cx, g.cy, g.w, g.d, 0, g.h, g.side, faces={PZ: g.top}, textures=g.textures)
    ]


def _fixture(f: Furniture, g: _Shape) -> list[Primitive]:
    return FIXTURES[f.kind](f)


_FURNITURE_DRAW = {
    "shelf": _shelf,
    "checkout": _checkout,
    "table": _table_desk,
    "desk": _table_desk,
    "chair": _chair,
    "bench": _bench,
    "piano": _piano,
    "bed": _bed,
    "plant": _plant,
    "fridge": _fridge,
    "lift": _lift,
    "bar": _bar,
    **{kind: _fixture for kind in FIXTURES},
}
"""One drawer per kind (doors, seats and the fixtures of public places:
:mod:`cors.sim.fixtures`); any other kind is a plain box in its colours."""


def furniture_solids(f: Furniture) -> list[Primitive]:
    """The solids that draw one piece of furniture."""
    return _FURNITURE_DRAW.get(f.kind, _plain)(f, _Shape(f))


def _table_chairs(f: Furniture) -> list[Primitive]:
    """Chairs tucked in along a table's two long sides (north and south of a square one),
    facing it: a dining table reads as one, and a loose chair in the aisle stands out."""
    x0, y0, x1, y1 = f.rect
    w, d = x1 - x0, y1 - y0
    long_x = w >= d
    span = w if long_x else d
    n = max(1, int(span / 0.7))
    wood, seat = hex_color("#5a3d26"), hex_color("#8d6346")
    out: list[Primitive] = []
    for side in (-1, 1):
        for i in range(n):
            t = (i + 0.5) / n
            # The chair's centre 0.12 m outside the edge; ``ax``/``ay``: from it to the table.
            if long_x:
                cx, cy = x0 + w * t, (y1 + 0.12) if side > 0 else (y0 - 0.12)
                ax, ay = 0.0, float(-side)
            else:
                cx, cy = (x1 + 0.12) if side > 0 else (x0 - 0.12), y0 + d * t
                ax, ay = float(-side), 0.0
            yaw = math.degrees(math.atan2(ay, ax)) - 90  # local +y towards the table
            c, s_ = math.cos(math.radians(yaw)), math.sin(math.radians(yaw))

            def at(
                lx: float, ly: float, cx: float = cx, cy: float = cy, c: float = c, s_: float = s_
            ) -> tuple[float, float]:
                return cx + lx * c - ly * s_, cy + lx * s_ + ly * c

            out.append(Box.on_floor(cx, cy, 0.44, 0.42, 0.42, 0.47, seat, yaw=yaw))
            for lx in (-0.19, 0.19):
                for ly in (-0.18, 0.18):
                    out.append(Box.on_floor(*at(lx, ly), 0.04, 0.04, 0, 0.42, wood, yaw=yaw))
            out.append(Box.on_floor(*at(0, -0.2), 0.44, 0.04, 0.47, 0.92, wood, yaw=yaw))
    return out


def shade_c(c, factor: float):
    return tuple(min(1.0, v * factor) for v in c)


def _piano_keys(length: float) -> np.ndarray:
    w = max(52, int(length * 200))
    img = Image.new("RGB", (w, 40), (250, 250, 248))
    draw = ImageDraw.Draw(img)
    n = 52
    for i in range(n + 1):
        draw.line((i * w / n, 0, i * w / n, 40), fill=(60, 60, 60))
    for i in range(n):
        if i % 7 in (0, 1, 3, 4, 5):
            x = (i + 0.7) * w / n
            draw.rectangle((x, 0, x + w / n * 0.6, 24), fill=(15, 15, 15))
    return np.asarray(img)


def _fridge_glass(length: float, height: float) -> np.ndarray:
    w, h = max(8, int(length * 40)), max(8, int(height * 40))
    img = Image.new("RGB", (w, h), (200, 205, 210))
    draw = ImageDraw.Draw(img)
    doors = max(1, int(length / 0.7))
    for i in range(doors):
        dx0 = i * w / doors + 3
        draw.rectangle(
            (dx0, 6, (i + 1) * w / doors - 3, h - 10),
            fill=(150, 195, 225),
            outline=(90, 90, 95),
            width=2,
        )
        for k in range(1, 5):
            draw.line(
                (dx0, 6 + k * (h - 16) / 5, (i + 1) * w / doors - 3, 6 + k * (h - 16) / 5),
                fill=(235, 235, 240),
                width=2,
            )
    return np.asarray(img)


def _lift_doors(length: float, height: float) -> np.ndarray:
    w, h = max(8, int(length * 40)), max(8, int(height * 40))
    img = Image.new("RGB", (w, h), (170, 176, 184))
    draw = ImageDraw.Draw(img)
    dw = min(w * 0.8, 1.1 * 40)
    draw.rectangle(
        (w / 2 - dw / 2, h * 0.12, w / 2 + dw / 2, h - 1),
        fill=(205, 210, 216),
        outline=(80, 80, 85),
        width=2,
    )
    draw.line((w / 2, h * 0.12, w / 2, h), fill=(80, 80, 85), width=2)
    fit_text(
        draw, "LIFT", (int(w / 2 - dw / 2), 0, int(w / 2 + dw / 2), int(h * 0.11)), (20, 20, 20)
    )
    return np.asarray(img)


def wall_solids(scene: Scene) -> list[Primitive]:
    out: list[Primitive] = []
    for wall in scene.walls:
        (ax, ay), (bx, by) = wall.start, wall.end
        length = math.dist(wall.start, wall.end)
        yaw = math.degrees(math.atan2(by - ay, bx - ax))
        out.append(
            Box.on_floor(
                (ax + bx) / 2,
                (ay + by) / 2,
                length + wall.thickness,
                wall.thickness,
                0,
                wall.height,
                hex_color("#ece8e0"),
                yaw=yaw,
                faces={PZ: hex_color("#5a5a5a")},
            )
        )
    return out


def sign_solids(scene: Scene) -> list[Primitive]:
    """Fixture signs as upright double-sided boards hung at their height (every sign's
    solids, :func:`sign_boards` keeps them apart)."""
    return [solid for board in sign_boards(scene) for solid in board]


def sign_boards(scene: Scene) -> list[list[Primitive]]:
    """Each fixture sign's solids (its board and the rod it hangs from), in the order of
    ``scene.signs``: a view may leave out a sign that hangs in its way
    (:func:`cors.sim.visibility.signs_in_the_way`).

    A board turned by its ``rotation`` (0: running east-west, its faces north and south);
    without one it hangs across the aisle that its nearest shelf (or other furniture) runs
    along, so that cameras looking along the aisle read it, and with no furniture nearby
    it faces north and south.
    """
    out: list[list[Primitive]] = []
    for sign in scene.signs:
        board_h = sign_board_height(sign)
        panel = text_panel(
            sign.text,
            (int(sign.width * 120), int(board_h * 120)),
            (24, 70, 140),
            border=(250, 250, 250),
        )
        yaw = sign_yaw(scene, sign)
        board = Box(
            np.array([sign.at[0], sign.at[1], sign.height]),
            yaw_matrix(yaw),
            np.array([sign.width / 2, 0.02, board_h / 2]),
            (0.1, 0.27, 0.55),
            textures={NY: panel, PY: panel},
        )
        rod = Box.rod(
            (sign.at[0], sign.at[1], sign.height + board_h / 2),
            (sign.at[0], sign.at[1], 3.2),
            0.03,
            (0.3, 0.3, 0.3),
        )
        out.append([board, rod])
    return out


def sign_board_height(sign: Sign) -> float:
    """How tall a fixture sign's board is (metres): a quarter of its width, 0.3 to 0.5."""
    return max(0.3, min(0.5, sign.width * 0.25))


def sign_yaw(scene: Scene, sign: Sign) -> float:
    """The yaw of a fixture sign's board: its ``rotation``, else across the nearest aisle."""
    if sign.rotation is not None:
        return sign.rotation
    return 90.0 if _aisle_runs_east_west(scene, sign.at) else 0.0


def _aisle_runs_east_west(scene: Scene, at: tuple[float, float]) -> bool:
    best, east_west = 3.0, False
    for f in scene.furniture:
        x0, y0, x1, y1 = f.rect
        if f.kind == "door" or (x1 - x0) == (y1 - y0):
            continue
        gap = math.hypot(max(x0 - at[0], 0, at[0] - x1), max(y0 - at[1], 0, at[1] - y1))
        if gap < best:
            best, east_west = gap, (x1 - x0) > (y1 - y0)
    return east_west


def floor_layer(scene: Scene) -> Layer:
    """The floor in plan view: tiles, zone floors, flat doors, and soft contact shadows."""
    width, depth = scene.size
    canvas = Canvas((0.0, 0.0, width, depth), FLOOR_PPM, base=rgb(scene.floor_color))
    grout = shade(rgb(scene.floor_color), 0.86)
    _tiles(canvas, (0.0, 0.0, width, depth), scene.tile, grout)
    for zone in scene.zones:
        x0, y0, x1, y1 = zone.rect
        canvas.polygon([(x0, y0), (x1, y0), (x1, y1), (x0, y1)], fill=rgb(zone.floor))
        _tiles(canvas, zone.rect, scene.tile, shade(rgb(zone.floor), 0.86))
    for f in scene.furniture:
        x0, y0, x1, y1 = f.rect
        if f.kind == "door":
            canvas.polygon(
                [(x0, y0), (x1, y0), (x1, y1), (x0, y1)],
                fill=rgb(FURNITURE["door"].color),
                outline=(60, 40, 25),
                width=3,
            )
            continue
        pad = 0.08
        canvas.shadow_polygon(
            [
                (x0 - pad, y0 - pad),
                (x1 + pad, y0 - pad),
                (x1 + pad, y1 + pad),
                (x0 - pad, y1 + pad),
            ],
            110,
        )
    for wall in scene.walls:
        (ax, ay), (bx, by) = wall.start, wall.end
        canvas.shadow_draw.line(
            [canvas.px(ax, ay), canvas.px(bx, by)],
            fill=110,
            width=int((wall.thickness + 0.16) * FLOOR_PPM),
        )
    return canvas.finish(shadow_blur_m=0.12)


def _tiles(canvas: Canvas, rect, tile: float, color) -> None:
    if tile <= 0:
        return
    x0, y0, x1, y1 = rect
    lw = max(1, int(0.012 * canvas.ppm))
    x = math.ceil(x0 / tile) * tile
    while x < x1:
        canvas.draw.line([canvas.px(x, y0), canvas.px(x, y1)], fill=color, width=lw)
        x += tile
    y = math.ceil(y0 / tile) * tile
    while y < y1:
        canvas.draw.line([canvas.px(x0, y), canvas.px(x1, y)], fill=color, width=lw)
        y += tile


def base_solids(scene: Scene) -> list[Primitive]:
    """Every solid of the floor plan but its fixture signs (:func:`sign_boards`)."""
    out = wall_solids(scene)
    wall_top = max((w.height for w in scene.walls), default=3.0)
    for f in scene.furniture:
        if f.kind == "door":  # with a state, it stands in its opening
            out.extend(door_solids(f, scene.size, wall_top))
        elif FURNITURE[f.kind].blocks:
            out.extend(furniture_solids(f))
    return out
