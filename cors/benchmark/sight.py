"""Which places of an environment see a region: the simulator's cameras, as it renders them.

The online track (:mod:`cors.benchmark.online`) changes a situation when the robot first
reaches a place from which a camera sees the region. That is the simulator's own test: a
place sees a rectangle when its camera, aimed at the rectangle as for the region's
observation images (:func:`cors.sim.camera.region_cameras`), sees at least
:data:`cors.sim.visibility.MIN_VISIBLE` of its floor past walls and furniture
(:func:`cors.sim.visibility.view_of`). Needs the simulator's extra (``.[sim]``).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from cors.errors import CorsError, install_hint
from cors.maps.topological import Place

Rect = tuple[float, float, float, float]


class SightError(CorsError):
    """The simulator is not installed, or the floor plan cannot be staged."""


class Sight:
    """The places of one floor plan that see a rectangle (each rectangle computed once)."""

    def __init__(self, floorplan: Mapping[str, Any], source: str = ""):
        try:
            from cors.sim.camera import CameraRig, region_cameras
            from cors.sim.errors import SceneError
            from cors.sim.scene import Scene
            from cors.sim.visibility import MIN_VISIBLE, occluders, view_of
        except ImportError as exc:
            raise SightError(
                f"the online track asks the simulator's cameras what they see ({exc}); "
                f"install it: {install_hint('sim')}"
            ) from None
        try:
            self._scene = Scene.from_floorplan(dict(floorplan), source=source)
        except SceneError as exc:
            raise SightError(str(exc)) from None
        self._boxes = occluders(self._scene.root)
        self._rig = CameraRig()
        self._cameras, self._view_of, self._min = region_cameras, view_of, MIN_VISIBLE
        self._seen: dict[Rect, frozenset[Place]] = {}

    def places_seeing(self, rect: Rect) -> frozenset[Place]:
        """The places whose camera sees at least the simulator's minimum share of ``rect``."""
        x0, y0, x1, y1 = rect
        rect = (float(x0), float(y0), float(x1), float(y1))
        seen = self._seen.get(rect)
        if seen is None:
            scene = self._scene
            cams = self._cameras(scene.places, scene.edges, rect, self._rig)
            views = [self._view_of(c, rect, self._boxes, None) for c in cams.values()]
            seen = frozenset(v.camera.place for v in views if v.visible >= self._min and v.area > 0)
            self._seen[rect] = seen
        return seen


__all__ = ["Rect", "Sight", "SightError"]
