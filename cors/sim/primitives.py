"""Solid primitives the ray caster draws: oriented boxes, ellipsoids, vertical cylinders.

Each primitive answers two questions for a batch of rays from one origin: at what distance
does each ray enter it (:meth:`Primitive.hit`), and, for the rays that end up nearest,
with which surface normal and colour (:meth:`Primitive.surface`). Colours are float RGB
in 0..1; a box face may carry a texture (``(rows, cols, 3)`` uint8) stretched over it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

Color = tuple[float, float, float]

# Face ids of a box: the local axis and side each one faces.
PX, NX, PY, NY, PZ, NZ = range(6)


def scaled(color: Color, factor: float) -> Color:
    """``color`` with each channel multiplied by ``factor`` (a darker or lighter tone)."""
    return (color[0] * factor, color[1] * factor, color[2] * factor)


def unit_color(color: tuple[int, int, int]) -> Color:
    """An 8-bit RGB colour as float RGB (0..1)."""
    return (color[0] / 255, color[1] / 255, color[2] / 255)


def hex_color(value: str) -> Color:
    """'#rrggbb' as float RGB."""
    value = value.lstrip("#")
    return (int(value[0:2], 16) / 255, int(value[2:4], 16) / 255, int(value[4:6], 16) / 255)


def yaw_matrix(degrees: float) -> np.ndarray:
    """Rotation about z by ``degrees`` (columns are the local axes in world coordinates)."""
    a = math.radians(degrees)
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def tilt_matrix(yaw: float, pitch: float) -> np.ndarray:
    """Rotation about the local x axis by ``pitch`` degrees, then about z by ``yaw``."""
    a = math.radians(pitch)
    c, s = math.cos(a), math.sin(a)
    rx = np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
    return yaw_matrix(yaw) @ rx


def segment_matrix(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """A rotation whose local x axis points from ``p`` to ``q``."""
    x = (q - p) / np.linalg.norm(q - p)
    helper = np.array([0.0, 0.0, 1.0]) if abs(x[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    y = np.cross(helper, x)
    y /= np.linalg.norm(y)
    z = np.cross(x, y)
    return np.stack([x, y, z], axis=1)


class Primitive:
    """A solid that rays can hit."""

    double_sided = False

    def corners(self) -> np.ndarray:
        """The 8 corners of a world box around the primitive, for culling."""
        raise NotImplementedError

    def hit(self, origin: np.ndarray, dirs: np.ndarray) -> np.ndarray:
        """The distance at which each ray ``dirs`` ``(n, 3)`` enters the solid (inf: missed)."""
        raise NotImplementedError

    def surface(
        self, origin: np.ndarray, dirs: np.ndarray, t: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """``(normal, color)`` where rays that hit (at distances ``t``) enter the solid.

        Split from :meth:`hit` because only the rays that end up nearest need shading.
        """
        raise NotImplementedError

    def lift(self, dz: float) -> None:
        """Raise the solid by ``dz`` metres in place (a person on a ladder step, on a bed)."""
        raise NotImplementedError


def _box_corners(center: np.ndarray, rot: np.ndarray, half: np.ndarray) -> np.ndarray:
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], float)
    return center + (signs * half) @ rot.T


@dataclass(eq=False)
class Box(Primitive):
    """An oriented box; ``faces`` overrides the colour of single faces, ``textures`` maps a
    face id to an image stretched over it (u along the face's width, v up it)."""

    center: np.ndarray
    rot: np.ndarray
    half: np.ndarray
    color: Color
    faces: dict[int, Color] = field(default_factory=dict)
    textures: dict[int, np.ndarray] = field(default_factory=dict)

    @classmethod
    def on_floor(
        cls,
        x: float,
        y: float,
        w: float,
        d: float,
        z0: float,
        z1: float,
        color: Color,
        yaw: float = 0.0,
        **kw,
    ) -> Box:
        """A box of footprint ``w`` x ``d`` centred at ``(x, y)`` from ``z0`` up to ``z1``."""
        return cls(
            np.array([x, y, (z0 + z1) / 2]),
            yaw_matrix(yaw),
            np.array([w / 2, d / 2, (z1 - z0) / 2]),
            color,
            **kw,
        )

    @classmethod
    def rod(cls, p, q, thickness: float, color: Color) -> Box:
        """A square rod from point ``p`` to point ``q``."""
        p, q = np.asarray(p, float), np.asarray(q, float)
        half = np.array([np.linalg.norm(q - p) / 2, thickness / 2, thickness / 2])
        return cls((p + q) / 2, segment_matrix(p, q), half, color)

    def corners(self) -> np.ndarray:
        return _box_corners(self.center, self.rot, self.half)

    def lift(self, dz: float) -> None:
        self.center = self.center + np.array([0.0, 0.0, dz])

    def hit(self, origin, dirs):
        rot = self.rot.astype(np.float32)
        o = ((origin - self.center) @ self.rot).astype(np.float32)
        d = dirs @ rot
        tnear = np.full(len(d), -np.inf, np.float32)
        tfar = np.full(len(d), np.inf, np.float32)
        with np.errstate(divide="ignore", invalid="ignore"):
            for k in range(3):
                inv = 1.0 / d[:, k]
                a = (-self.half[k] - o[k]) * inv
                b = (self.half[k] - o[k]) * inv
                # fmax/fmin skip the NaN of a ray lying exactly in a face's plane.
                tnear = np.fmax(tnear, np.fmin(a, b))
                tfar = np.fmin(tfar, np.fmax(a, b))
        return np.where((tnear <= tfar) & (tnear > 0), tnear, np.inf)

    def surface(self, origin, dirs, t):
        o = (origin - self.center) @ self.rot
        p = o + (dirs @ self.rot) * t[:, None]
        # The entry face is the one the entry point lies on: the largest |p| / half.
        axis = np.argmax(np.abs(p) / self.half, axis=1)
        rows = np.arange(len(p))
        sign = np.sign(p[rows, axis])
        face = axis * 2 + (sign < 0)
        normal_local = np.zeros_like(p)
        normal_local[rows, axis] = sign
        normal = normal_local @ self.rot.T
        color = np.empty((len(p), 3), np.float32)
        color[:] = self.color
        for fid, c in self.faces.items():
            color[face == fid] = c
        for fid, tex in self.textures.items():
            sel = face == fid
            if sel.any():
                color[sel] = _sample_face(tex, p[sel], fid, self.half)
        return normal, color


def _sample_face(tex: np.ndarray, p: np.ndarray, fid: int, half: np.ndarray) -> np.ndarray:
    """Texture colours at local points ``p`` on face ``fid``, read from outside the box."""
    hx, hy, hz = half
    if fid == PZ:
        u, v = (p[:, 0] / hx + 1) / 2, (p[:, 1] / hy + 1) / 2
    elif fid == NZ:
        u, v = (p[:, 0] / hx + 1) / 2, (1 - p[:, 1] / hy) / 2
    elif fid == NY:
        u, v = (p[:, 0] / hx + 1) / 2, (p[:, 2] / hz + 1) / 2
    elif fid == PY:
        u, v = (1 - p[:, 0] / hx) / 2, (p[:, 2] / hz + 1) / 2
    elif fid == PX:
        u, v = (p[:, 1] / hy + 1) / 2, (p[:, 2] / hz + 1) / 2
    else:
        u, v = (1 - p[:, 1] / hy) / 2, (p[:, 2] / hz + 1) / 2
    rows, cols = tex.shape[:2]
    j = np.clip((u * cols).astype(np.int64), 0, cols - 1)
    i = np.clip(((1 - v) * rows).astype(np.int64), 0, rows - 1)
    return tex[i, j, :3].astype(np.float32) / 255


@dataclass(eq=False)
class Ellipsoid(Primitive):
    """An ellipsoid with radii ``radii`` along its local axes."""

    center: np.ndarray
    rot: np.ndarray
    radii: np.ndarray
    color: Color

    @classmethod
    def at(cls, x, y, z, rx, ry, rz, color: Color, yaw: float = 0.0) -> Ellipsoid:
        return cls(
            np.array([x, y, z], float), yaw_matrix(yaw), np.array([rx, ry, rz], float), color
        )

    def corners(self) -> np.ndarray:
        return _box_corners(self.center, self.rot, self.radii)

    def lift(self, dz: float) -> None:
        self.center = self.center + np.array([0.0, 0.0, dz])

    def hit(self, origin, dirs):
        o = ((origin - self.center) @ self.rot / self.radii).astype(np.float32)
        d = dirs @ (self.rot / self.radii[None, :]).astype(np.float32)
        a = np.einsum("ij,ij->i", d, d)
        b = 2 * d @ o
        c = o @ o - 1
        disc = b * b - 4 * a * c
        ok = disc >= 0
        t = (-b - np.sqrt(np.where(ok, disc, 0))) / (2 * a)
        return np.where(ok & (t > 0), t, np.inf)

    def surface(self, origin, dirs, t):
        p = (origin - self.center) @ self.rot + (dirs @ self.rot) * t[:, None]
        normal = (p / self.radii**2) @ self.rot.T
        normal /= np.maximum(np.linalg.norm(normal, axis=1, keepdims=True), 1e-9)
        color = np.empty((len(p), 3), np.float32)
        color[:] = self.color
        return normal, color


@dataclass(eq=False)
class Cylinder(Primitive):
    """An upright (elliptic) cylinder with a flat top, standing from ``z0`` to ``z1``."""

    x: float
    y: float
    rx: float
    ry: float
    z0: float
    z1: float
    color: Color
    top: Color | None = None
    yaw: float = 0.0

    def corners(self) -> np.ndarray:
        return _box_corners(
            np.array([self.x, self.y, (self.z0 + self.z1) / 2]),
            yaw_matrix(self.yaw),
            np.array([self.rx, self.ry, (self.z1 - self.z0) / 2]),
        )

    def lift(self, dz: float) -> None:
        self.z0 += dz
        self.z1 += dz

    def _local(self, origin, dirs):
        rot = yaw_matrix(self.yaw)
        o = (origin - np.array([self.x, self.y, 0.0])) @ rot
        return rot, o, dirs @ rot.astype(np.float32)

    def hit(self, origin, dirs):
        _, o, d = self._local(origin, dirs)
        r = np.array([self.rx, self.ry])
        o2, d2 = (o[:2] / r).astype(np.float32), d[:, :2] / r.astype(np.float32)
        a = np.einsum("ij,ij->i", d2, d2)
        b = 2 * d2 @ o2
        c = o2 @ o2 - 1
        disc = b * b - 4 * a * c
        with np.errstate(divide="ignore", invalid="ignore"):
            ts = (-b - np.sqrt(np.where(disc >= 0, disc, 0))) / (2 * a)
            zs = o[2] + ts * d[:, 2]
            side = (disc >= 0) & (ts > 0) & (zs >= self.z0) & (zs <= self.z1)
            tt = (self.z1 - o[2]) / d[:, 2]
        t = np.where(side, ts, np.inf)
        if o[2] > self.z1:  # the top is seen only from above it
            ptop = o2 + d2 * np.where(np.isfinite(tt), tt, 0)[:, None]
            top = np.isfinite(tt) & (tt > 0) & ((ptop**2).sum(axis=1) <= 1)
            t = np.where(top & (tt < t), tt, t)
        return t

    def surface(self, origin, dirs, t):
        rot, o, d = self._local(origin, dirs)
        p = o + d * t[:, None]
        on_top = np.abs(p[:, 2] - self.z1) < 1e-4
        n_local = np.stack([p[:, 0] / self.rx**2, p[:, 1] / self.ry**2, np.zeros(len(p))], axis=1)
        n_local[on_top] = (0.0, 0.0, 1.0)
        normal = n_local @ rot.T
        normal /= np.maximum(np.linalg.norm(normal, axis=1, keepdims=True), 1e-9)
        color = np.empty((len(p), 3), np.float32)
        color[:] = self.color
        if self.top is not None:
            color[on_top] = self.top
        return normal, color
