"""The 2.5D simulator: floor-plan scenes, situation props, overhead cameras and a CPU renderer.

Typical use::

    scene = Scene.from_floorplan(yaml.safe_load(open("floorplan.yaml")))
    for shot in observe_region(scene, [4, 5, 6, 7], props, region_id="wet"):
        shot.image.save(f"wet_{shot.view.camera.place}.png")

Pillow is needed (``pip install 'cors-planner[sim]'``). Nothing here imports the benchmark.
"""

from __future__ import annotations

from cors.kinds import FURNITURE, PROPS
from cors.sim.camera import Camera, CameraRig, place_cameras
from cors.sim.errors import SceneError
from cors.sim.observe import RegionImage, cameras, observe_region, region_views
from cors.sim.render import png_bytes, render, render_png
from cors.sim.scene import Prop, Scene, Situation
from cors.sim.visibility import View

__all__ = [
    "FURNITURE",
    "PROPS",
    "Camera",
    "CameraRig",
    "Prop",
    "RegionImage",
    "Scene",
    "SceneError",
    "Situation",
    "View",
    "cameras",
    "observe_region",
    "place_cameras",
    "png_bytes",
    "region_views",
    "render",
    "render_png",
]
