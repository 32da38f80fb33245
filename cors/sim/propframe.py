"""A prop's own frame of reference and the helpers every prop drawer shares.

Local ``+y`` is where a person faces and where a sign's front faces; local ``x`` runs across
the prop's width. Drawers add solids to ``out`` and paint decals and shadows on ``canvas``.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from cors.sim.primitives import (
    NY,
    PY,
    PZ,
    Box,
    Cylinder,
    Ellipsoid,
    Primitive,
    hex_color,
)
from cors.sim.scene import Prop
from cors.sim.textures import (
    Canvas,
    TextFace,
    blob,
    rotated_rect,
)


class Frame:
    """A prop's own coordinates: ``(lx, ly)`` metres turned by its rotation around ``xy``."""

    def __init__(self, prop: Prop, region: tuple[float, float, float, float] | None = None):
        self.region = region
        """The situation's region ``(x0, y0, x1, y1)`` when drawn in one (a pool that runs
        across it from wall to wall needs its bounds), else None."""
        self.x, self.y = prop.xy
        self.yaw = prop.rotation
        a = math.radians(prop.rotation)
        self.c, self.s = math.cos(a), math.sin(a)

    def xy(self, lx: float, ly: float) -> tuple[float, float]:
        return (self.x + lx * self.c - ly * self.s, self.y + lx * self.s + ly * self.c)

    def p(self, lx: float, ly: float, z: float) -> np.ndarray:
        return np.array([*self.xy(lx, ly), z])

    def box(self, lx, ly, w, d, z0, z1, color, **kw) -> Box:
        return Box.on_floor(*self.xy(lx, ly), w, d, z0, z1, color, yaw=self.yaw, **kw)

    def ell(self, lx, ly, z, rx, ry, rz, color) -> Ellipsoid:
        return Ellipsoid.at(*self.xy(lx, ly), z, rx, ry, rz, color, yaw=self.yaw)

    def cyl(self, lx, ly, rx, ry, z0, z1, color, top=None) -> Cylinder:
        return Cylinder(*self.xy(lx, ly), rx, ry, z0, z1, color, top=top, yaw=self.yaw)

    def rod(self, a, b, thickness, color) -> Box:
        return Box.rod(self.p(*a), self.p(*b), thickness, color)

    def rect(self, lx, ly, w, d) -> list[tuple[float, float]]:
        cx, cy = self.xy(lx, ly)
        return rotated_rect(cx, cy, w, d, self.yaw)


Out = list[Primitive]
"""The solids a drawer adds."""
Drawer = Callable[[Prop, Frame, Out, Canvas], None]
"""Draws one prop kind: ``drawer(prop, frame, out, canvas)``."""


def shadow(
    canvas: Canvas, f: Frame, w: float, d: float, strength: int = 140, lx: float = 0, ly: float = 0
) -> None:
    """A soft elliptic shadow of ``w`` x ``d`` metres under the prop, at ``(lx, ly)``."""
    cx, cy = f.xy(lx, ly)
    canvas.shadow_polygon(blob(cx, cy, w, d, f.yaw, 1, points=20, roughness=0.0), strength)


def color_of(prop: Prop, default: str) -> tuple[float, float, float]:
    """The prop's ``color`` key, or ``default``, as float RGB."""
    return hex_color(prop.get("color", default))


def _point(v: np.ndarray) -> tuple[float, float, float]:
    return (float(v[0]), float(v[1]), float(v[2]))


def box_text(
    canvas: Canvas, prop: Prop, box: Box, face: int, text: str, glyph_px: int, rows: int
) -> None:
    """Record that ``box``'s ``face`` (NY, PY or PZ) shows ``text`` in a texture of ``rows``
    pixels whose capital letters are ``glyph_px`` tall."""
    rot, half, c = box.rot, box.half, box.center
    x, y, z = rot[:, 0], rot[:, 1], rot[:, 2]
    if face == NY:
        center, right, up, extent = c - y * half[1], x, z, 2 * half[2]
    elif face == PY:
        center, right, up, extent = c + y * half[1], -x, z, 2 * half[2]
    elif face == PZ:
        center, right, up, extent = c + z * half[2], x, y, 2 * half[1]
    else:
        raise ValueError(f"box_text: face {face} carries no text")
    canvas.texts.append(
        TextFace(
            text,
            _point(center),
            _point(right),
            _point(up),
            glyph_px * extent / rows,
            prop.index,
        )
    )


def floor_text(
    canvas: Canvas, prop: Prop, center: tuple[float, float], yaw: float, text: str, glyph_m: float
) -> None:
    """Record ``text`` printed flat on the floor at ``center``, its baseline turned ``yaw``."""
    a = math.radians(yaw)
    canvas.texts.append(
        TextFace(
            text,
            (center[0], center[1], 0.0),
            (math.cos(a), math.sin(a), 0.0),
            (-math.sin(a), math.cos(a), 0.0),
            glyph_m,
            prop.index,
        )
    )
