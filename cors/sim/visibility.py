"""Which cameras see a region: the view frustum and lines of sight past furniture and walls.

A region is sampled on a grid of floor points. A camera sees a sample when the sample
projects inside its image and the segment from the camera to it passes through no wall and
no blocking furniture box (a slab test per box). A camera sees the region when it sees at
least :data:`MIN_VISIBLE` of the samples that are not inside furniture; views are ranked by
the seen fraction times how large the seen part appears in the image (up to a cap).
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np
from shapely.geometry import MultiPoint

from cors.sim.camera import Camera
from cors.sim.errors import SceneError
from cors.sim.fixtures import closed_leaf
from cors.sim.primitives import yaw_matrix
from cors.sim.scene import Rect, Scene

SIGN_CLEARANCE = 1.5
"""Metres between a camera and a fixture sign's board under which the board, seen from so
close, would fill the view as a bar: such a sign is left out of that camera's views of
regions it does not hang in (:func:`signs_in_the_way`)."""
MIN_VISIBLE = 0.5
"""The fraction of a region's samples a camera must see to count as seeing the region."""
SAMPLES = 7
"""Samples per side of a region's grid."""
SAMPLE_Z = 0.05
AREA_ENOUGH = 0.25
"""The image fraction beyond which a region's apparent size no longer improves a view."""


@dataclass(frozen=True)
class View:
    """One camera's view of a region: how much of it is seen and how large it appears."""

    camera: Camera
    visible: float
    """Fraction of the region's free samples the camera sees."""
    area: float
    """Pixel area of the seen part of the region in the image."""
    framed: float = 1.0
    """Fraction of the props' corners and tops inside the image (a prop cut by the image
    edge makes a worse view)."""

    @property
    def score(self) -> float:
        """How good the view is: the seen fraction times the apparent size, which stops
        counting once the region fills :data:`AREA_ENOUGH` of the image (closer is not
        better then: a close view cuts off tall props), times the fraction of the props
        inside the image."""
        enough = AREA_ENOUGH * self.camera.width * self.camera.image_height
        return self.visible * self.framed * min(self.area, enough) / enough


@dataclass(frozen=True)
class Occluder:
    """A solid box that hides what is behind it: centre, rotation, half extents."""

    center: np.ndarray
    rot: np.ndarray
    half: np.ndarray


def occluders(scene: Scene) -> list[Occluder]:
    """The walls, blocking furniture and shut doors of the scene as boxes."""
    out = []
    shut = [leaf for leaf in map(closed_leaf, scene.furniture) if leaf is not None]
    for (x0, y0, x1, y1), height in shut:
        out.append(
            Occluder(
                np.array([(x0 + x1) / 2, (y0 + y1) / 2, height / 2]),
                np.eye(3),
                np.array([(x1 - x0) / 2, (y1 - y0) / 2, height / 2]),
            )
        )
    for f in scene.blockers():
        x0, y0, x1, y1 = f.rect
        out.append(
            Occluder(
                np.array([(x0 + x1) / 2, (y0 + y1) / 2, f.height / 2]),
                np.eye(3),
                np.array([(x1 - x0) / 2, (y1 - y0) / 2, f.height / 2]),
            )
        )
    for w in scene.walls:
        (ax, ay), (bx, by) = w.start, w.end
        yaw = math.degrees(math.atan2(by - ay, bx - ax))
        length = math.dist(w.start, w.end) + w.thickness
        out.append(
            Occluder(
                np.array([(ax + bx) / 2, (ay + by) / 2, w.height / 2]),
                yaw_matrix(yaw),
                np.array([length / 2, w.thickness / 2, w.height / 2]),
            )
        )
    return out


def sign_occluders(scene: Scene) -> list[list[Occluder]]:
    """Each fixture sign's board and the rod it hangs from, as boxes (order of ``scene.signs``)."""
    from cors.sim.furniture import sign_board_height, sign_yaw  # the drawing's own geometry

    out = []
    for sign in scene.signs:
        board_h = sign_board_height(sign)
        x, y = sign.at
        top = sign.height + board_h / 2
        rod_half = max(0.0, 3.2 - top) / 2
        out.append(
            [
                Occluder(
                    np.array([x, y, sign.height]),
                    yaw_matrix(sign_yaw(scene, sign)),
                    np.array([sign.width / 2, 0.02, board_h / 2]),
                ),
                Occluder(
                    np.array([x, y, top + rod_half]), np.eye(3), np.array([0.015, 0.015, rod_half])
                ),
            ]
        )
    return out


def signs_in_the_way(
    scene: Scene, camera: Camera, rect: Rect, keypoints: np.ndarray | None = None
) -> frozenset[int]:
    """The fixture signs (indices into ``scene.signs``) that a view of the region ``rect``
    leaves out: those hanging outside the region whose board or rod lies on the camera's
    line of sight to the region's floor or to its props' ``keypoints``, or whose board is
    within :data:`SIGN_CLEARANCE` of the camera. A sign above the region is what is seen and
    stays; one elsewhere would only hide the region, or cross the image as a bar."""
    targets = region_samples(rect)
    if keypoints is not None and len(keypoints):
        targets = np.vstack([targets, keypoints])
    origin = camera.position
    x0, y0, x1, y1 = rect
    hidden = set()
    for i, (sign, boxes) in enumerate(zip(scene.signs, sign_occluders(scene), strict=True)):
        if x0 <= sign.at[0] <= x1 and y0 <= sign.at[1] <= y1:
            continue
        board = boxes[0]
        local = (origin - board.center) @ board.rot
        near = float(np.linalg.norm(np.maximum(np.abs(local) - board.half, 0.0)))
        if near < SIGN_CLEARANCE or any(_blocked(b, origin, targets).any() for b in boxes):
            hidden.add(i)
    return frozenset(hidden)


def region_samples(rect: Rect, n: int = SAMPLES) -> np.ndarray:
    """An ``n`` x ``n`` grid of floor points inside the rectangle, ``(n*n, 3)``."""
    x0, y0, x1, y1 = rect
    xs = x0 + (np.arange(n) + 0.5) / n * (x1 - x0)
    ys = y0 + (np.arange(n) + 0.5) / n * (y1 - y0)
    gx, gy = np.meshgrid(xs, ys)
    return np.stack([gx.ravel(), gy.ravel(), np.full(n * n, SAMPLE_Z)], axis=1)


def _inside(box: Occluder, points: np.ndarray) -> np.ndarray:
    local = (points - box.center) @ box.rot
    return np.all(np.abs(local) <= box.half, axis=1)


def _blocked(box: Occluder, origin: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Whether the segments from ``origin`` to each point pass through the box."""
    o = (origin - box.center) @ box.rot
    d = (points - origin) @ box.rot
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (-box.half - o) / d
        t2 = (box.half - o) / d
    lo = np.where(np.isnan(t1), -np.inf, np.minimum(t1, t2)).max(axis=1)
    hi = np.where(np.isnan(t2), np.inf, np.maximum(t1, t2)).min(axis=1)
    return (lo <= hi) & (hi > 0) & (lo < 1)


def unblocked(origin: np.ndarray, points: np.ndarray, boxes: list[Occluder]) -> np.ndarray:
    """Whether the line of sight from ``origin`` to each point ``(k, 3)`` passes through
    none of the boxes."""
    clear = np.ones(len(points), bool)
    for box in boxes:
        clear &= ~_blocked(box, origin, points)
    return clear


def view_of(
    camera: Camera, rect: Rect, boxes: list[Occluder], keypoints: np.ndarray | None = None
) -> View:
    """How much of the region ``rect`` the camera sees, how large it appears, and which
    fraction of the props' ``keypoints`` ``(k, 3)`` (their corners and tops) is in the image."""
    points = region_samples(rect)
    free = np.ones(len(points), bool)
    for box in boxes:
        free &= ~_inside(box, points)
    if not free.any():
        return View(camera, 0.0, 0.0)
    points = points[free]
    px, front = camera.project(points)
    seen = (
        front
        & (px[:, 0] >= 0)
        & (px[:, 0] < camera.width)
        & (px[:, 1] >= 0)
        & (px[:, 1] < camera.image_height)
    )
    origin = camera.position
    for box in boxes:
        if not seen.any():
            break
        idx = np.nonzero(seen)[0]
        seen[idx[_blocked(box, origin, points[idx])]] = False
    fraction = float(seen.mean())
    area = (
        float(MultiPoint([tuple(p) for p in px[seen]]).convex_hull.area) if seen.sum() >= 3 else 0.0
    )
    framed = 1.0
    if keypoints is not None and len(keypoints):
        kp, kfront = camera.project(keypoints)
        inside = kfront & (kp[:, 0] >= 0) & (kp[:, 0] < camera.width)
        inside &= (kp[:, 1] >= 0) & (kp[:, 1] < camera.image_height)
        framed = float(inside.mean())
    return View(camera, fraction, area, framed)


def views_of(
    scene: Scene,
    rect: Rect,
    cameras: Iterable[Camera],
    *,
    max_views: int = 3,
    min_visible: float = MIN_VISIBLE,
    region_id: str = "",
    keypoints: np.ndarray | None = None,
) -> list[View]:
    """The cameras that see the region, best first (at most ``max_views``); ``keypoints``
    are the corners and tops of the region's props, which a good view keeps in the image.

    Raises :class:`SceneError` naming the region when no camera sees it.
    """
    boxes = occluders(scene.root)
    views = [view_of(c, rect, boxes, keypoints) for c in cameras]
    good = [v for v in views if v.visible >= min_visible and v.area > 0]
    centre = ((rect[0] + rect[2]) / 2, (rect[1] + rect[3]) / 2)
    # Equal scores (the region large enough in both): the farther camera shows more context.
    # Views that show every prop whole come first; then by score.
    good.sort(
        key=lambda v: (
            v.framed < 1.0,
            -round(v.score, 3),
            -math.dist((v.camera.x, v.camera.y), centre),
            v.camera.place,
        )
    )
    if not good:
        name = f"region {region_id!r}" if region_id else "the region"
        best = max(views, key=lambda v: v.visible, default=None)
        hint = (
            f"; the best camera, at place {best.camera.place!r}, sees {best.visible:.0%} of it"
            if best is not None and best.visible > 0
            else ""
        )
        raise SceneError(
            f"{name} {list(rect)}: no camera sees at least {min_visible:.0%} of it{hint} "
            "(move the region into an aisle near a place, or mount the cameras differently)"
        )
    return good[:max_views]
