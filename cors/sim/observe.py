"""Observation images of regions: stage a situation, find the cameras that see it, render.

This is the simulator's main entry point for the benchmark: for each region of a scenario,
the views of the cameras that see it (one to three, best first), rendered with that
region's situation drawn in. Each region's images show only its own situation, so that a
description of a region never mixes in another region's props.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from PIL import Image

from cors.sim.camera import Camera, CameraRig, place_cameras, region_cameras
from cors.sim.props import prop_points
from cors.sim.render import SUPERSAMPLE, render
from cors.sim.scene import Rect, Scene
from cors.sim.visibility import MIN_VISIBLE, View, views_of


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
    box: Rect = tuple(float(v) for v in rect)  # type: ignore[assignment]
    return views_of(
        scene,
        box,
        region_cameras(scene.places, scene.edges, box, rig, tops).values(),
        max_views=max_views,
        min_visible=min_visible,
        region_id=region_id,
        keypoints=keypoints,
    )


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
) -> list[RegionImage]:
    """The observation images of a region with its situation's ``props`` drawn in."""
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
    return [
        RegionImage(region_id, v, render(staged, v.camera, supersample=supersample)) for v in views
    ]
