"""Pinhole cameras mounted over the places of the map, and projection of world points.

World axes are the floor plan's: ``x`` east, ``y`` north, ``z`` up, metres. A camera's
``yaw`` is the compass heading it looks along (0 = east, 90 = north, degrees) and its
``pitch`` how far below the horizon it looks (90 = straight down). Image rows grow
downwards, so a straight-down camera with ``yaw = 90`` shows north at the top, as a plan.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from cors.sim.errors import SceneError

NEAR = 0.05
"""Points closer than this in front of the camera (metres) are not projected."""


@dataclass(frozen=True)
class Camera:
    """A pinhole camera: where it hangs, where it looks, and its image size."""

    place: str
    x: float
    y: float
    height: float = 3.0
    pitch: float = 90.0
    yaw: float = 90.0
    fov: float = 100.0
    """Field of view across the image width, degrees (the image is square by default)."""
    width: int = 512
    aspect: float = 1.0
    """Image height / width."""

    def __post_init__(self) -> None:
        if not 0 < self.fov < 170:
            raise SceneError(
                f"camera {self.place!r}: fov must be between 0 and 170 degrees, got {self.fov}"
            )
        if not 0 <= self.pitch <= 90:
            raise SceneError(
                f"camera {self.place!r}: pitch must be 0..90 degrees below the horizon, "
                f"got {self.pitch}"
            )
        if self.height <= 0 or self.width < 8:
            raise SceneError(f"camera {self.place!r}: needs height > 0 and width >= 8 pixels")

    @property
    def image_height(self) -> int:
        return max(1, round(self.width * self.aspect))

    @property
    def position(self) -> np.ndarray:
        return np.array([self.x, self.y, self.height])

    def basis(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Unit vectors ``(right, up, forward)`` of the camera in world coordinates."""
        right, up, forward = _basis(self.pitch, self.yaw)
        return right.copy(), up.copy(), forward.copy()

    @property
    def focal(self) -> float:
        """Focal length in pixels."""
        return (self.width / 2) / math.tan(math.radians(self.fov) / 2)

    def project(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pixel coordinates ``(col, row)`` of world points ``(..., 3)`` and a mask of those
        in front of the camera; pixel ``(0, 0)``'s top-left corner is ``(0, 0)``."""
        right, up, forward = self.basis()
        d = np.asarray(points, dtype=float) - self.position
        zc = d @ forward
        front = zc > NEAR
        safe = np.where(front, zc, 1.0)
        col = self.width / 2 + self.focal * (d @ right) / safe
        row = self.image_height / 2 - self.focal * (d @ up) / safe
        return np.stack([col, row], axis=-1), front

    def project_point(self, point: tuple[float, float, float]) -> tuple[float, float] | None:
        """The pixel ``(col, row)`` a world point lands on, or None behind the camera."""
        px, front = self.project(np.array([point], dtype=float))
        if not front[0]:
            return None
        return float(px[0, 0]), float(px[0, 1])

    def rays(self, scale: float = 1) -> np.ndarray:
        """Unit ray directions through every pixel centre of the image rendered ``scale``
        times larger, shape ``(rows, cols, 3)``."""
        return _rays(self, scale)

    def _rays(self, scale: float) -> np.ndarray:
        w, h = round(self.width * scale), round(self.image_height * scale)
        f = self.focal * w / self.width
        right, up, forward = self.basis()
        cols = (np.arange(w) + 0.5 - w / 2) / f
        rows = (h / 2 - (np.arange(h) + 0.5)) / f
        d = (
            forward[None, None, :]
            + cols[None, :, None] * right[None, None, :]
            + rows[:, None, None] * up[None, None, :]
        )
        d = (d / np.linalg.norm(d, axis=-1, keepdims=True)).astype(np.float32)
        d.setflags(write=False)
        return d

    def pose(self) -> dict[str, float | str | int]:
        """The camera as plain data (for index files)."""
        return {
            "place": self.place,
            "x": self.x,
            "y": self.y,
            "height": self.height,
            "pitch": self.pitch,
            "yaw": self.yaw,
            "fov": self.fov,
            "width": self.width,
            "height_px": self.image_height,
        }


@lru_cache(maxsize=8)
def _rays(camera: Camera, scale: float) -> np.ndarray:
    # Cameras are frozen values: the rays of the last few are kept, not recomputed per image.
    return camera._rays(scale)


AIMS = ("region", "aisle")
MIN_TILT = 10.0
"""Cameras never look flatter than this, whatever they tilt up to keep in view."""


@dataclass(frozen=True)
class CameraRig:
    """How every place's camera is mounted and where it looks (one rig for the whole scene).

    ``aim="region"`` (the default): each place's camera is a pan-tilt camera that turns
    towards the region being observed — panned to face the region's centre, tilted down at
    least ``pitch`` and at most ``max_pitch`` so that a nearby region is not cut off at the
    bottom of the image. Places farther than ``reach`` metres from the region are not asked.
    ``aim="aisle"``: fixed cameras, each looking along the longest map edge at its place
    (``yaw`` fixes one heading for all, ``yaws`` overrides single places).
    ``pitch=90`` with either aim gives straight-down cameras.
    """

    height: float = 3.0
    pitch: float = 40.0
    fov: float = 60.0
    width: int = 512
    aim: str = "region"
    max_pitch: float = 60.0
    reach: float = 10.0
    aim_height: float = 1.0
    """Cameras tilt towards this height above the region's centre — mid-height of people —
    so that standing props are not cut off at the top of a close view."""
    yaw: float | None = None
    yaws: Mapping[str, float] | None = None

    def __post_init__(self) -> None:
        if self.aim not in AIMS:
            raise SceneError(f"camera aim must be one of {', '.join(AIMS)}, got {self.aim!r}")

    def at(
        self, place: str, xy: tuple[float, float], yaw: float = 90.0, pitch: float | None = None
    ) -> Camera:
        if self.yaws and place in self.yaws:
            yaw = self.yaws[place]
        elif self.yaw is not None:
            yaw = self.yaw
        return Camera(
            place,
            xy[0],
            xy[1],
            self.height,
            self.pitch if pitch is None else pitch,
            yaw,
            self.fov,
            self.width,
        )

    def aimed(
        self,
        place: str,
        xy: tuple[float, float],
        rect,
        fallback_yaw: float,
        tops: Sequence[tuple[float, float, float]] = (),
    ) -> Camera | None:
        """The place's camera turned towards the region ``rect``, or None beyond reach.

        ``tops`` are the highest points of the props in the region: the camera tilts up,
        below ``pitch`` if need be, until they are inside the image.
        """
        x0, y0, x1, y1 = rect
        gap = math.hypot(max(x0 - xy[0], 0, xy[0] - x1), max(y0 - xy[1], 0, xy[1] - y1))
        if gap > self.reach:
            return None
        cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
        dist = math.dist(xy, (cx, cy))
        yaw = math.degrees(math.atan2(cy - xy[1], cx - xy[0])) % 360 if dist > 0.3 else fallback_yaw
        pitch = self.pitch
        if self.pitch < self.max_pitch:
            # Tilt down towards the region's centre, within [pitch, max_pitch].
            drop = max(0.1, self.height - self.aim_height)
            pitch = min(
                self.max_pitch, max(self.pitch, math.degrees(math.atan2(drop, max(dist, 1e-6))))
            )
            half_v = self.fov / 2  # the images are square
            for tx, ty, tz in tops:
                # Keep 3 degrees between the top of a prop and the top edge of the image.
                d = max(math.dist(xy, (tx, ty)), 0.3)
                limit = math.degrees(math.atan2(self.height - tz, d)) + half_v - 3.0
                pitch = max(MIN_TILT, min(pitch, limit))
        return Camera(
            place, xy[0], xy[1], self.height, round(pitch, 6), round(yaw, 6), self.fov, self.width
        )


def aisle_yaw(place: str, places: Mapping[str, tuple[float, float]], edges) -> float:
    """The heading (degrees) of the longest map edge at ``place`` (north if it has none)."""
    best: tuple[float, float] | None = None
    x, y = places[place]
    for u, v in edges:
        if place not in (u, v):
            continue
        other = places[v if u == place else u]
        length = math.dist((x, y), other)
        heading = math.degrees(math.atan2(other[1] - y, other[0] - x)) % 360
        # Longest first; among equal lengths the smallest heading, so the choice is stable.
        key = (-round(length, 6), round(heading, 6))
        if best is None or key < best:
            best = key
    return 90.0 if best is None else best[1]


def place_cameras(
    places: Mapping[str, tuple[float, float]], edges=(), rig: CameraRig | None = None
) -> dict[str, Camera]:
    """One fixed camera per place, all mounted the same way, each looking along its aisle."""
    rig = rig or CameraRig()
    return {pid: rig.at(pid, xy, aisle_yaw(pid, places, edges)) for pid, xy in places.items()}


def region_cameras(
    places: Mapping[str, tuple[float, float]],
    edges,
    rect,
    rig: CameraRig | None = None,
    tops: Sequence[tuple[float, float, float]] = (),
) -> dict[str, Camera]:
    """Each place's camera as it looks when observing the region ``rect`` (whose props'
    highest points are ``tops``)."""
    rig = rig or CameraRig()
    if rig.aim == "aisle":
        return place_cameras(places, edges, rig)
    out = {}
    for pid, xy in places.items():
        cam = rig.aimed(pid, xy, rect, aisle_yaw(pid, places, edges), tops)
        if cam is not None:
            out[pid] = cam
    return out


@lru_cache(maxsize=256)
def _basis(pitch: float, yaw: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    # Cached: the renderer asks for it once per solid of every view (np.cross is slow).
    p, w = math.radians(pitch), math.radians(yaw)
    forward = np.array([math.cos(p) * math.cos(w), math.cos(p) * math.sin(w), -math.sin(p)])
    right = np.array([math.sin(w), -math.cos(w), 0.0])
    up = np.cross(right, forward)
    return right, up, forward
