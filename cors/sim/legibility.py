"""Whether a printed text can be read in a view, judged in the renderer's own geometry.

A text (a sign's words, a sticker's, a box's label) is a :class:`~cors.sim.textures.TextFace`:
its centre, the directions of its baseline and of its letters' up, and the height of a
capital letter. Projected into a camera's image it is readable when it lies inside the
image, in front of the camera, upright (the baseline turned less than :data:`MAX_TILT` from the
image's x axis), not mirrored (seen from its front: the projected up lies counter-clockwise of the
baseline) and its capital letters are at least :data:`MIN_GLYPH_PX` pixels tall.
:func:`turn_to_read` turns a text prop until its text reads in the best view.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from cors.kinds import PROPS
from cors.sim.camera import Camera
from cors.sim.textures import TextFace

MIN_GLYPH_PX = 10.0
"""Capital letters shorter than this (pixels, at the rendered image size) are not readable."""
MAX_TILT = 45.0
"""Degrees the baseline may turn away from the image's x axis: a text turned further reads
sideways (upside down past 90°)."""


@dataclass(frozen=True)
class Reading:
    """How a text appears in one view."""

    in_view: bool
    upright: bool
    mirrored: bool
    glyph_px: float

    @property
    def readable(self) -> bool:
        return self.reads(MIN_GLYPH_PX)

    def reads(self, min_px: float) -> bool:
        """In view, upright, not mirrored, and capital letters at least ``min_px`` tall."""
        return self.in_view and self.upright and not self.mirrored and self.glyph_px >= min_px


def read(face: TextFace, camera: Camera) -> Reading:
    """How ``face`` appears in ``camera``'s image."""
    c = np.array(face.center, float)
    eps = max(face.glyph_m, 0.01)
    pts = np.array([c, c + np.array(face.right) * eps, c + np.array(face.up) * face.glyph_m])
    px, front = camera.project(pts)
    if not front.all():
        return Reading(False, False, False, 0.0)
    o, r, u = px
    inside = 0 <= o[0] < camera.width and 0 <= o[1] < camera.image_height
    du, dv = r - o, u - o
    angle = np.degrees(np.arctan2(du[1], du[0]))
    # Image rows grow downwards: an upright, unmirrored text has its up vector at negative
    # rows when its baseline runs along +x, so the cross product is negative.
    cross = du[0] * dv[1] - du[1] * dv[0]
    return Reading(
        bool(inside), bool(abs(angle) < MAX_TILT), bool(cross >= 0), float(np.hypot(*dv))
    )


def best_reading(
    face: TextFace, cameras: Sequence[Camera], min_px: float = MIN_GLYPH_PX
) -> Reading | None:
    """The reading with the largest letters among the views where the text reads (letters
    at least ``min_px`` tall), or None."""
    good = [r for r in (read(face, c) for c in cameras) if r.reads(min_px)]
    return max(good, key=lambda r: r.glyph_px) if good else None


def zoom_to_read(face: TextFace, camera: Camera, min_fov: float = 12.0) -> Camera | None:
    """``camera`` turned towards ``face`` and zoomed in (a narrower field of view, as a
    pan-tilt-zoom camera does) until its capital letters are 1.5 x :data:`MIN_GLYPH_PX`
    tall, or None if even ``min_fov`` degrees do not make the text read."""
    cx, cy, cz = face.center
    dx, dy = cx - camera.x, cy - camera.y
    yaw = math.degrees(math.atan2(dy, dx)) % 360
    pitch = min(90.0, max(0.0, math.degrees(math.atan2(camera.height - cz, math.hypot(dx, dy)))))
    aimed = replace(camera, yaw=round(yaw, 6), pitch=round(pitch, 6))
    reading = read(face, aimed)
    if not (reading.in_view and reading.upright and not reading.mirrored) or reading.glyph_px <= 0:
        return None
    half = math.tan(math.radians(camera.fov) / 2) * reading.glyph_px / (1.5 * MIN_GLYPH_PX)
    fov = max(min_fov, min(camera.fov, math.degrees(2 * math.atan(half))))
    zoomed = replace(aimed, fov=round(fov, 4))
    return zoomed if read(face, zoomed).readable else None


def turn_to_read(
    props: Sequence[Mapping[str, Any]],
    faces_of,
    cameras: Sequence[Camera],
) -> list[dict[str, Any]]:
    """``props`` with each text prop whose text reads in none of ``cameras`` turned (in 15°
    steps, smallest turn first) until it reads in one; ``faces_of(prop, i)`` gives the text
    faces of prop ``i`` drawn as ``prop``. A text too small to read in any of them is turned so
    that it is at least upright and unmirrored, with the largest letters (a zoomed view can then
    read it: :func:`zoom_to_read`)."""
    out = [dict(p) for p in props]
    for i, prop in enumerate(out):
        faces = faces_of(prop, i)
        if not faces or any(best_reading(f, cameras) for f in faces):
            continue
        if prop.get("kind") == "wall_sign" and prop.get("mount") == "wall":
            continue  # turned, it would hang on another wall (cors.sim.fitting)
        key = "rotation"
        base = float(prop.get(key, 0.0) or 0.0)
        best: tuple[float, dict[str, Any]] | None = None
        kind = PROPS.get(str(prop.get("kind", "")))
        limit = kind.max_turn if kind else 180.0
        for step in sorted((s for s in range(-165, 181, 15) if abs(s) <= limit), key=abs):
            trial = {**prop, key: base + step}
            readings = [best_reading(f, cameras, 0.0) for f in faces_of(trial, i)]
            px = max((r.glyph_px for r in readings if r), default=0.0)
            if px >= MIN_GLYPH_PX:
                best = (px, trial)
                break
            if px > 0 and (best is None or px > best[0] + 0.5):
                best = (px, trial)
        if best is not None:
            out[i] = best[1]
    return out
