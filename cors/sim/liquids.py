"""Pools of liquid on the floor: their outlines (a pool that runs from wall to wall stops
in a straight line at both walls) and how each liquid looks (oil, soup, water, a plain
splat), painted as floor decals with the wetness that makes them glossy.
"""

from __future__ import annotations

import math
import random

from shapely.geometry import Point, Polygon, box

from cors.sim.primitives import Box, unit_color
from cors.sim.propframe import Frame, Out
from cors.sim.textures import RGB, Canvas, blob, shade

LIQUIDS: dict[str, tuple[int, int, int]] = {
    "oil": (214, 160, 18),
    "water": (150, 185, 205),
    "brown": (122, 82, 48),
    "soup": (204, 84, 30),
}
"""The named liquids that a cup, bottle or canister leaks (``leaking``), as RGB."""

_TUCK = 0.05
"""Metres a wall-to-wall pool runs on under the wall or shelf base, so no gap shows."""


def pool_outline(
    f: Frame, w: float, d: float, seed: int, roughness: float, across: bool
) -> list[tuple[float, float]]:
    """The pool's outline: an irregular blob ``w`` x ``d``; ``across``: grown across its
    region's narrow side and cut straight at both of its edges (the walls or shelf bases
    that bound an aisle or corridor), so the liquid is seen to meet both."""
    if not across or f.region is None:
        return blob(f.x, f.y, w, d, f.yaw, seed, roughness=roughness)
    x0, y0, x1, y1 = f.region
    turned = abs(math.sin(math.radians(f.yaw))) > math.sqrt(0.5)
    along_x_size, along_y_size = (d, w) if turned else (w, d)
    if x1 - x0 <= y1 - y0:  # the region runs north-south: the pool spans x
        reach = 2 * max(f.x - x0, x1 - f.x) * 1.5
        shape = blob(f.x, f.y, reach, along_y_size, 0, seed, roughness=roughness)
        strip = box(x0 - _TUCK, -1e6, x1 + _TUCK, 1e6)
    else:
        reach = 2 * max(f.y - y0, y1 - f.y) * 1.5
        shape = blob(f.x, f.y, along_x_size, reach, 0, seed, roughness=roughness)
        strip = box(-1e6, y0 - _TUCK, 1e6, y1 + _TUCK)
    cut = Polygon(shape).buffer(0).intersection(strip)
    if cut.geom_type != "Polygon":
        cut = max(getattr(cut, "geoms", [Polygon(shape)]), key=lambda g: g.area)
    return [tuple(p) for p in cut.exterior.coords[:-1]]


def wall_mirror(canvas: Canvas, f: Frame, outline, color: RGB = (58, 66, 80)) -> None:
    """Where a wall-to-wall pool meets its walls, the dark mirror image of their bases:
    bands along both cut edges that fade towards the middle (a still pool mirrors what
    stands at its edge; the floor layer cannot follow the camera, so it is the dark foot
    of the wall or shelf that is drawn, which every view along the aisle would see)."""
    if f.region is None:
        return
    x0, y0, x1, y1 = f.region
    pool = Polygon(outline).buffer(0)
    steps = ((0.0, 0.12, 120), (0.12, 0.25, 80), (0.25, 0.4, 40))
    for a, b, alpha in steps:
        lo = a if a else -_TUCK
        if x1 - x0 <= y1 - y0:
            strips = (box(x0 + lo, -1e6, x0 + b, 1e6), box(x1 - b, -1e6, x1 - lo, 1e6))
        else:
            strips = (box(-1e6, y0 + lo, 1e6, y0 + b), box(-1e6, y1 - b, 1e6, y1 - lo))
        for strip in strips:
            part = pool.intersection(strip)
            for g in getattr(part, "geoms", [part]):
                if g.geom_type == "Polygon" and not g.is_empty:
                    canvas.polygon([tuple(p) for p in g.exterior.coords[:-1]], fill=(*color, alpha))


def inset(outline: list[tuple[float, float]], metres: float) -> list[tuple[float, float]]:
    """The outline moved ``metres`` inwards (the light edge of a viscous pool's meniscus)."""
    inner = Polygon(outline).buffer(-metres)
    if inner.is_empty or inner.geom_type != "Polygon":
        return []
    return [tuple(p) for p in inner.exterior.coords[:-1]]


def paint_oil(canvas: Canvas, outline, seed: int, color: RGB = LIQUIDS["oil"]) -> None:
    """Cooking oil: translucent gold through which the floor shows, fully glossy, with the
    thick rounded rim of a viscous liquid (a dark band and a light meniscus inside it)."""
    canvas.polygon(outline, fill=(*color, 150), outline=(*shade(color, 0.62), 235), width=7)
    rim = inset(outline, 0.05)
    if len(rim) > 2:
        canvas.draw.line(
            canvas.pts(rim + rim[:1]), fill=(255, 236, 150, 215), width=3, joint="curve"
        )
    canvas.wet_draw.polygon(canvas.pts(outline), fill=255)
    _glints(canvas, outline, seed)


def paint_soup(canvas: Canvas, out: Out, outline, seed: int, color: RGB) -> None:
    """Soup: opaque orange-red with what was in it — carrot and potato cubes, green herbs,
    pale noodles — a few cubes standing proud of the surface."""
    canvas.polygon(outline, fill=(*color, 240), outline=(*shade(color, 0.7), 250), width=6)
    canvas.wet_draw.polygon(canvas.pts(outline), fill=150)
    pool = Polygon(outline)
    x0, y0, x1, y1 = pool.bounds
    rng = random.Random(seed)
    count = min(160, int(45 * pool.area) + 12)
    placed, inner = 0, pool.buffer(-0.06)
    for _ in range(count * 4):
        if placed >= count:
            break
        x, y = rng.uniform(x0, x1), rng.uniform(y0, y1)
        if not inner.contains(Point(x, y)):
            continue
        placed += 1
        pick = rng.random()
        yaw = rng.uniform(0, 180)
        if pick < 0.45:  # carrot and potato cubes
            s = rng.uniform(0.03, 0.045)
            c = rng.choice([(240, 130, 30), (245, 225, 175)])
            canvas.polygon(
                _square(x, y, s, yaw), fill=(*c, 255), outline=(*shade(c, 0.6), 255), width=2
            )
            if placed % 4 == 0:
                out.append(Box.on_floor(x, y, s, s, 0, 0.018, unit_color(c), yaw=yaw))
        elif pick < 0.75:  # herbs
            s = rng.uniform(0.015, 0.03)
            canvas.polygon(
                blob(x, y, s, s * 0.6, yaw, rng.randrange(1 << 20), points=7),
                fill=(60, 135, 45, 255),
            )
        else:  # noodles: pale curving strands
            a, n = math.radians(yaw), 8
            length, bend = rng.uniform(0.12, 0.2), rng.uniform(-2.5, 2.5)
            pts = []
            for k in range(n + 1):
                t = (k / n - 0.5) * length
                ang = a + bend * k / n
                pts.append((x + t * math.cos(ang), y + t * math.sin(ang)))
            canvas.draw.line(canvas.pts(pts), fill=(196, 160, 80, 255), width=6, joint="curve")
            canvas.draw.line(canvas.pts(pts), fill=(246, 226, 150, 255), width=4, joint="curve")


def paint_plain(canvas: Canvas, outline, color: RGB, clear: bool, wet: int) -> None:
    """A splat of one colour, or (``clear``) a colourless liquid seen only as its sheen
    and rim."""
    if clear:
        canvas.polygon(outline, fill=(225, 238, 245, 60), outline=(110, 130, 140, 170), width=4)
        canvas.wet_draw.polygon(canvas.pts(outline), fill=255)
    else:
        canvas.polygon(outline, fill=(*color, 225), outline=(*shade(color, 0.75), 240), width=4)
        canvas.wet_draw.polygon(canvas.pts(outline), fill=wet)


def stream(canvas: Canvas, start, end, width: float, color: RGB, seed: int) -> None:
    """A tongue of liquid from a container's mouth (``start``) to where it pools (``end``):
    a band that widens as it runs, so the pool is seen to come out of the container."""
    (sx, sy), (ex, ey) = start, end
    length = math.hypot(ex - sx, ey - sy) or 1e-6
    ux, uy = (ex - sx) / length, (ey - sy) / length
    rng = random.Random(seed)
    left, right = [], []
    n = 10
    for k in range(n + 1):
        t = k / n
        half = width * (0.35 + 0.9 * t) / 2 * (1 + rng.uniform(-0.15, 0.15))
        cx, cy = sx + ux * length * t, sy + uy * length * t
        left.append((cx - uy * half, cy + ux * half))
        right.append((cx + uy * half, cy - ux * half))
    band = left + right[::-1]
    end = blob(ex, ey, width * 1.5, width * 1.5, 0, seed, points=14, roughness=0.15)
    clear = color == LIQUIDS["water"]
    fill = (*color, 150 if color == LIQUIDS["oil"] else 90 if clear else 235)
    edge = (110, 130, 140, 170) if clear else (*shade(color, 0.62), 220)
    for shape in (end, band):  # a rounded tongue where it spreads, the band into it
        canvas.polygon(shape, fill=fill, outline=edge, width=3)
        canvas.wet_draw.polygon(canvas.pts(shape), fill=255)


def _glints(canvas: Canvas, outline, seed: int) -> None:
    pool = Polygon(outline)
    x0, y0, x1, y1 = pool.bounds
    rng = random.Random(seed + 3)
    inner = pool.buffer(-0.1)
    for k in range(6):
        x, y = rng.uniform(x0, x1), rng.uniform(y0, y1)
        if inner.contains(Point(x, y)):
            w = rng.uniform(0.12, 0.3)
            canvas.polygon(
                blob(x, y, w, w * 0.22, 25, seed + k, roughness=0.05), fill=(255, 250, 225, 190)
            )


def _square(x: float, y: float, s: float, yaw: float) -> list[tuple[float, float]]:
    a = math.radians(yaw)
    c, sn = math.cos(a), math.sin(a)
    return [
        (x + (px * c - py * sn) * s / 2, y + (px * sn + py * c) * s / 2)
        for px, py in ((-1, -1), (1, -1), (1, 1), (-1, 1))
    ]
