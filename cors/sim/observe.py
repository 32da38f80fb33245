"""Observation images of regions: stage a situation, find the cameras that see it, render.

This is the simulator's main entry point for the benchmark: for each region of a scenario,
the views of the cameras that see it (one to three, best first), rendered with that
region's situation drawn in. Each region's images show only its own situation, so that a
description of a region never mixes in another region's props.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from PIL import Image

from cors.sim.camera import Camera, CameraRig, place_cameras, region_cameras
from cors.sim.detail import best_detail_camera, too_small
from cors.sim.legibility import best_reading, read, turn_to_read, zoom_to_read
from cors.sim.look import CEILING, Look, bystanders
from cors.sim.props import prop_points, text_faces
from cors.sim.render import SUPERSAMPLE, render
from cors.sim.scene import Rect, Scene
from cors.sim.visibility import MIN_VISIBLE, View, occluders, signs_in_the_way, views_of


@dataclass(frozen=True)
class RegionImage:
    """One observation image of a region, with the view it was taken from."""

    region_id: str
    view: View
    image: Image.Image


def cameras(scene: Scene, rig: CameraRig | None = None) -> dict[str, Camera]:
    """The scene's cameras, one per place of its map, at rest (looking along the aisle)."""
    return place_cameras(scene.places, scene.edges, rig)


def region_views(
    scene: Scene,
    rect: Sequence[float],
    *,
    rig: CameraRig | None = None,
    max_views: int = 3,
    min_visible: float = MIN_VISIBLE,
    region_id: str = "",
    tops: Sequence[tuple[float, float, float]] = (),
    keypoints: np.ndarray | None = None,
) -> list[View]:
    """The views of the cameras that see the region, best first; ``tops`` (the props'
    highest points) make the cameras tilt up to keep tall props in view; views that cut off
    the props' ``keypoints`` (bounding-box corners) rank lower."""
    box: Rect = (float(rect[0]), float(rect[1]), float(rect[2]), float(rect[3]))
    return views_of(
        scene,
        box,
        region_cameras(scene.places, scene.edges, box, rig, tops).values(),
        max_views=max_views,
        min_visible=min_visible,
        region_id=region_id,
        keypoints=keypoints,
    )


def plan_region(
    scene: Scene,
    rect: Sequence[float],
    props: Sequence[Mapping[str, Any]],
    *,
    region_id: str = "",
    rig: CameraRig | None = None,
    max_views: int = 3,
    min_visible: float = MIN_VISIBLE,
) -> tuple[list[View], list[dict[str, Any]]]:
    """The views of a region with ``props`` staged in it, and the props as they will be
    drawn: a sign, sticker or label whose text reads in none of the views is turned until
    it reads in one (:func:`~cors.sim.legibility.turn_to_read`); a text still too small
    gets a zoomed view, and so do the ``detail`` props when they are too small in every
    view (:mod:`cors.sim.detail`)."""
    staged = scene.root.with_situation(rect, props, region_id=region_id)
    tops, keypoints = prop_points(staged.situations[-1])
    views = region_views(
        scene,
        rect,
        rig=rig,
        max_views=max_views,
        min_visible=min_visible,
        region_id=region_id,
        tops=tops,
        keypoints=keypoints,
    )
    drawn = legible_props(scene, rect, props, views, region_id=region_id)
    zoomed = _zoom_for_text(scene, rect, drawn, views, max_views, region_id)
    return _zoom_for_detail(scene, rect, drawn, views, zoomed, max_views, region_id), drawn


def observe_region(
    scene: Scene,
    rect: Sequence[float],
    props: Sequence[Mapping[str, Any]],
    *,
    region_id: str = "",
    rig: CameraRig | None = None,
    max_views: int = 3,
    min_visible: float = MIN_VISIBLE,
    supersample: float = SUPERSAMPLE,
    look: Look = CEILING,
) -> list[RegionImage]:
    """The observation images of a region with its situation's ``props`` drawn in, from the
    views of :func:`plan_region`, as a ceiling camera shows them (``look``: lamp light,
    sensor noise, compression, bystanders outside the region; :data:`~cors.sim.look.PLAIN`
    for plain renders)."""
    views, drawn = plan_region(
        scene,
        rect,
        props,
        region_id=region_id,
        rig=rig,
        max_views=max_views,
        min_visible=min_visible,
    )
    staged = scene.root.with_situation(rect, drawn, region_id=region_id)
    box: Rect = (float(rect[0]), float(rect[1]), float(rect[2]), float(rect[3]))
    for k, (small, people) in enumerate(
        bystanders(scene.root, box, [v.camera for v in views], look)
    ):
        staged = staged.with_situation(
            small, people, region_id=f"{region_id}:bystander", first_index=len(drawn) + k
        )
    _, keypoints = prop_points(staged.situations[0])
    return [
        RegionImage(
            region_id,
            v,
            render(
                staged,
                v.camera,
                supersample=supersample,
                look=look,
                hide_signs=signs_in_the_way(scene.root, v.camera, box, keypoints),
            ),
        )
        for v in views
    ]


def _zoom_for_text(scene, rect, drawn, views, max_views, region_id) -> list[View]:
    """``views`` with a zoomed view added (in place of the last one at ``max_views``) for
    every prop whose printed text is too small to read in any of them."""
    if not views:
        return views
    faces = text_faces(scene.root.with_situation(rect, drawn, region_id=region_id).situations[-1])
    out = list(views)
    done: set[int] = set()
    for face in faces:
        if face.prop in done or any(
            best_reading(f, [v.camera for v in out]) for f in faces if f.prop == face.prop
        ):
            continue
        for view in sorted(views, key=lambda v: -read(face, v.camera).glyph_px):
            zoomed = zoom_to_read(face, view.camera)
            if zoomed is not None:
                if len(out) >= max_views:
                    out.pop()
                out.append(replace(view, camera=zoomed))
                done.add(face.prop)
                break
    return out


def _zoom_for_detail(scene, rect, drawn, views, out, max_views, region_id) -> list[View]:
    """``out`` (``views`` plus their text zooms) with one zoomed view added that frames the
    situation's detail props too small in every view (:func:`~cors.sim.detail.too_small`). At
    ``max_views`` it takes the place of the last view that is
    neither the best view nor a text zoom; when only text zooms could make room, a zoom
    that frames the detail props and the texts together replaces the last text zoom if
    every text then still reads, else the text zooms stay and no detail view is added."""
    if not out:
        return out
    staged = scene.root.with_situation(rect, drawn, region_id=region_id).situations[-1]
    points = too_small([v.camera for v in out], staged)
    if not len(points):
        return out
    boxes = occluders(scene.root)
    n_text = len(out) - sum(1 for v in out if any(v is w for w in views))
    plain = [v for v in views if any(v is w for w in out)]
    cameras = [v.camera for v in views]
    zoomed = best_detail_camera(cameras, points, boxes)
    if zoomed is None:
        return out
    view = next(v for v in views if v.camera.place == zoomed.place)
    detail = replace(view, camera=zoomed)
    if len(out) < max_views:
        return [*out, detail]
    if len(plain) > 1:  # the last plain view (not the best) makes room
        last = plain[-1]
        return [v for v in out if v is not last] + [detail]
    if not n_text:
        return out
    texts = text_faces(staged)
    corners = [  # a text's ends: about 0.6 of a capital's height per letter
        np.asarray(f.center) + sx * 0.3 * len(f.text) * f.glyph_m * np.asarray(f.right)
        for f in texts
        for sx in (-1, 1)
    ]
    both = best_detail_camera(cameras, np.vstack([points, np.array(corners)]), boxes)
    if both is None:
        return out
    trial = [*out[:-1], replace(out[-1], camera=both)]
    for p in {f.prop for f in texts}:
        mine = [f for f in texts if f.prop == p]
        reads = any(best_reading(f, [v.camera for v in out]) for f in mine)
        if reads and not any(best_reading(f, [v.camera for v in trial]) for f in mine):
            return out  # the text view is needed: it stays
    return trial


def legible_props(
    scene: Scene,
    rect: Sequence[float],
    props: Sequence[Mapping[str, Any]],
    views: Sequence[View],
    *,
    region_id: str = "",
) -> list[dict[str, Any]]:
    """``props`` with every text prop turned, if needed, so that its text reads in a view."""

    def faces_of(prop, i):
        # Only the one prop is drawn; its index is kept, as the faces name it by index (and
        # `face`, which names another prop by index, is left out).
        alone = {k: v for k, v in prop.items() if k != "face"}
        staged = scene.root.with_situation(rect, [alone], region_id=region_id).situations[-1]
        return [replace(f, prop=i) for f in text_faces(staged)]

    return turn_to_read(props, faces_of, [v.camera for v in views])
