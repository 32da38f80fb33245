"""A zoomed view for the small props a situation is judged by (``detail`` props).

A ceiling camera 3 m up sees a 20 cm bowl as some 20 pixels: too small to say that it lies
upside down. A prop marked ``detail: true`` (or ``detail: [fx, fy]``, a point of the prop's
footprint such as a bed's head end) is one of the small things the situation is judged by;
of a person, ``detail: true`` marks the upper body, head and hands, whatever the pose
(:func:`~cors.sim.props.detail_corners`): what a person holds or does shows there.
When a detail prop of a situation spans less than :data:`DETAIL_FRACTION` of the image
width in every view, one view is added that frames the detail props that are too small,
together: the camera that sees them largest with a clear line of sight, turned towards them and
zoomed in (a narrower field of view, as a pan-tilt-zoom camera does, never below
:data:`MIN_FOV`) until their bounding box, grown about its centre so that it fills
:data:`DETAIL_FILL` of the frame, just fits the image: the props fill about 40 % of the
zoomed image (less when the narrowest zoom is reached) and the pool, box or child around
them shows too.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from cors.sim.camera import Camera
from cors.sim.propframe import Frame
from cors.sim.props import detail_corners, prop_corners
from cors.sim.scene import Situation
from cors.sim.visibility import Occluder, unblocked

DETAIL_FRACTION = 0.15
"""A detail prop is too small when its bounding box in the image is less than this
fraction of the image width across (its wider side) in every view: 77 pixels of
a 512-pixel image, under 3 mm a pixel on a 20 cm bowl, enough to see which way up it lies
(a lying 10 cm bottle at 65 pixels was not seen to be cracked)."""
PERSON_FRACTION = 0.3
"""A person marked ``detail: true`` is framed by the upper body (head, shoulders, hands,
:func:`~cors.sim.props.detail_corners`), which is too small under this fraction of the
image width: twice :data:`DETAIL_FRACTION`, as what a person does (a phone at the ear,
a card in the hands) is a fifth of the upper body, about as small as a bowl in it."""
DETAIL_FILL = 0.4
"""The fraction of the zoomed image across that the detail props are framed to fill."""
MIN_FOV = 12.0
"""The narrowest field of view of a zoom (degrees), as for a zoom that reads a text."""
POINT_SIZE = 0.25
"""A detail given as a point of a prop (``detail: [fx, fy]``) is a cube this wide (metres, a head)
over that point, its top at the prop's top: a bed's pillow and the patient's face on it, a
standing person's head."""


def detail_points(situation: Situation) -> np.ndarray:
    """The corners of the situation's detail props (``(k, 3)``, world), empty without any."""
    parts = detail_parts(situation)
    return np.vstack(parts) if parts else np.zeros((0, 3))


def too_small(cameras: Sequence[Camera], situation: Situation) -> np.ndarray:
    """The corners (``(k, 3)``) of the detail props of the situation that span less than
    :data:`DETAIL_FRACTION` in every one of ``cameras`` (or are cut by the image edge in
    each): those the zoom frames; empty when every detail prop shows large in a view."""
    parts = [
        part for part, enough in _marked(situation) if all(span(c, part) < enough for c in cameras)
    ]
    return np.vstack(parts) if parts else np.zeros((0, 3))


def detail_parts(situation: Situation) -> list[np.ndarray]:
    """The corners of each detail prop of the situation (``(k, 3)`` each, world)."""
    return [part for part, _ in _marked(situation)]


def _marked(situation: Situation) -> list[tuple[np.ndarray, float]]:
    """Each detail prop's corners and the span under which it is too small."""
    out = []
    for prop in situation.props:
        mark = prop.get("detail", False)
        if mark is True and prop.kind == "person":  # the upper body, not the tall whole
            out.append((detail_corners(prop), PERSON_FRACTION))
        elif mark is True:
            out.append((detail_corners(prop), DETAIL_FRACTION))
        elif isinstance(mark, (list, tuple)) and len(mark) == 2:
            w, d = prop.size
            cx, cy = Frame(prop).xy((float(mark[0]) - 0.5) * w, (float(mark[1]) - 0.5) * d)
            top = float(prop_corners(prop)[:, 2].max())
            h = POINT_SIZE / 2
            corners = np.array(
                [
                    (cx + sx * h, cy + sy * h, z)
                    for sx in (-1, 1)
                    for sy in (-1, 1)
                    for z in (max(0.0, top - POINT_SIZE), top)
                ],
                dtype=float,
            )
            out.append((corners, DETAIL_FRACTION))
    return out


def span(camera: Camera, points: np.ndarray) -> float:
    """The wider side of the points' bounding box in the image, as a fraction of the
    image width; 0 when any point is behind the camera or outside the image (a group
    cut by the image edge is not shown)."""
    px, front = camera.project(points)
    if not len(points) or not front.all():
        return 0.0
    cols, rows = px[:, 0], px[:, 1]
    if cols.min() < 0 or rows.min() < 0 or cols.max() > camera.width:
        return 0.0
    if rows.max() > camera.image_height:
        return 0.0
    return float(max(np.ptp(cols), np.ptp(rows)) / camera.width)


def zoom_to_detail(camera: Camera, points: np.ndarray, min_fov: float = MIN_FOV) -> Camera:
    """``camera`` turned towards the points' centre and zoomed until their bounding box,
    grown about its centre to 1 / :data:`DETAIL_FILL` of its size (not below the floor),
    just fits the image."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre = (lo + hi) / 2
    dx, dy = centre[0] - camera.x, centre[1] - camera.y
    yaw = math.degrees(math.atan2(dy, dx)) % 360
    pitch = math.degrees(math.atan2(camera.height - centre[2], math.hypot(dx, dy)))
    aimed = replace(camera, yaw=round(yaw, 6), pitch=round(min(90.0, max(0.0, pitch)), 6))
    frame = centre + (points - centre) / DETAIL_FILL
    frame[:, 2] = np.maximum(frame[:, 2], 0.0)  # not below the floor
    px, front = aimed.project(frame)
    if not front.all():
        return aimed
    off_x = np.abs(px[:, 0] - aimed.width / 2).max() / (aimed.width / 2)
    off_y = np.abs(px[:, 1] - aimed.image_height / 2).max() / (aimed.image_height / 2)
    half = math.tan(math.radians(aimed.fov) / 2) * max(off_x, off_y)
    fov = max(min_fov, min(aimed.fov, math.degrees(2 * math.atan(half))))
    return replace(aimed, fov=round(fov, 4))


def best_detail_camera(
    cameras: Sequence[Camera], points: np.ndarray, boxes: list[Occluder]
) -> Camera | None:
    """Of ``cameras``, zoomed towards the points, the one in which they appear largest,
    among those with the clearest lines of sight (to the middle of their group's top and
    of its foot; walls and blocking furniture hide); None when every line is blocked."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre = (lo + hi) / 2
    targets = np.array([[centre[0], centre[1], lo[2] + 0.02], [centre[0], centre[1], hi[2]]])
    best, best_key = None, (0, 0.0)
    for cam in cameras:
        clear = int(unblocked(cam.position, targets, boxes).sum())
        if not clear:
            continue
        zoomed = zoom_to_detail(cam, points)
        key = (clear, round(span(zoomed, points), 4))
        if key > best_key:
            best, best_key = zoomed, key
    return best
