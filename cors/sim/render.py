"""The renderer: a small CPU ray caster over the scene's solids and floor layers, in numpy.

Every pixel's ray is intersected with the floor plane and with each solid whose projected
bounding box covers the pixel; the nearest hit wins (an exact z-buffer, so no painter's
sorting artefacts). The floor colour comes from plan-view layers (tiles, zones, decals of
props), glossy texels add a specular highlight. Rendering at 1.5x and averaging down gives
anti-aliased edges and readable text. Same inputs give byte-identical PNGs.
"""

from __future__ import annotations

import io
from collections.abc import Collection, Iterator
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from PIL import Image

from cors.sim.camera import NEAR, Camera
from cors.sim.furniture import base_solids, floor_layer, sign_boards
from cors.sim.look import Look, light_field, scene_seed, sensor
from cors.sim.primitives import Primitive
from cors.sim.props import situation_drawing
from cors.sim.scene import Scene
from cors.sim.textures import Layer

LIGHT = np.array([-0.35, -0.45, 0.82]) / np.linalg.norm([-0.35, -0.45, 0.82])
AMBIENT, DIFFUSE, FILL = 0.6, 0.45, 0.15
FILL_LIGHT = np.array([0.5, 0.6, 0.3]) / np.linalg.norm([0.5, 0.6, 0.3])
BACKGROUND = (0.16, 0.16, 0.18)
OUTSIDE = (0.30, 0.30, 0.32)
SUPERSAMPLE = 1.5
"""Rays per pixel side: 1.5 gives readable text at half the cost of 2 (docs/simulator.md)."""


@dataclass(frozen=True, eq=False)
class Compiled:
    """What the ray caster draws for one scene: solids and floor layers, bottom layer first."""

    solids: tuple[Primitive, ...]
    """The floor plan's walls and furniture."""
    layers: tuple[Layer, ...]
    size: tuple[float, float]
    signs: tuple[tuple[Primitive, ...], ...] = ()
    """Each fixture sign's solids, in the order of the scene's signs (a view may hide one)."""
    props: tuple[Primitive, ...] = ()
    """The situations' props."""

    def drawn(self, hide_signs: Collection[int] = ()) -> Iterator[Primitive]:
        """The solids to draw, in the order ties are broken: floor plan, signs, props."""
        yield from self.solids
        for i, board in enumerate(self.signs):
            if i not in hide_signs:
                yield from board
        yield from self.props


@lru_cache(maxsize=4)
def _compile_base(scene: Scene) -> Compiled:
    signs = tuple(tuple(board) for board in sign_boards(scene))
    return Compiled(tuple(base_solids(scene)), (floor_layer(scene),), scene.size, signs)


@lru_cache(maxsize=32)
def compile_scene(scene: Scene) -> Compiled:
    """The solids and layers of a scene; its floor plan is compiled once and shared."""

    base = _compile_base(scene.root)
    solids, layers = [], list(base.layers)
    for situation in scene.situations:
        s, layer = situation_drawing(situation)
        solids.extend(s)
        layers.append(layer)
    return Compiled(base.solids, tuple(layers), scene.size, base.signs, tuple(solids))


def render(
    scene: Scene,
    camera: Camera,
    *,
    supersample: float = SUPERSAMPLE,
    look: Look | None = None,
    hide_signs: Collection[int] = (),
) -> Image.Image:
    """The camera's view of the scene as an RGB image; ``look`` adds the light of ceiling
    lamps, sensor noise and compression (:mod:`cors.sim.look`); the fixture signs numbered
    in ``hide_signs`` (indices into ``scene.signs``) are left out."""
    image = Image.fromarray(
        render_array(scene, camera, supersample=supersample, look=look, hide_signs=hide_signs)
    )
    if look is not None:
        image = sensor(image, look, camera, scene_seed(scene.root))
    return image


def render_array(
    scene: Scene,
    camera: Camera,
    *,
    supersample: float = SUPERSAMPLE,
    look: Look | None = None,
    hide_signs: Collection[int] = (),
) -> np.ndarray:
    """The camera's view as a ``(rows, cols, 3)`` uint8 array (lit by ``look``'s lamps),
    without the fixture signs numbered in ``hide_signs``."""
    compiled = compile_scene(scene)
    dirs = camera.rays(supersample)
    rows, cols = dirs.shape[:2]
    origin = camera.position
    flat = dirs.reshape(-1, 3)
    depth = np.full(rows * cols, np.inf)
    color = np.empty((rows * cols, 3), np.float32)
    color[:] = BACKGROUND

    seed = scene_seed(scene.root)
    lit = look is not None and look.light > 0
    _floor(compiled, origin, flat, depth, color, look if lit else None, seed)
    depth2, color2 = depth.reshape(rows, cols), color.reshape(rows, cols, 3)
    for solid in compiled.drawn(hide_signs):
        window = _screen_window(camera, solid.corners(), cols / camera.width, rows, cols)
        if window is None:
            continue
        r0, r1, c0, c1 = window
        sub = dirs[r0:r1, c0:c1].reshape(-1, 3)
        t = solid.hit(origin, sub)
        dsub = depth2[r0:r1, c0:c1]
        closer = t < dsub.reshape(-1)
        if not closer.any():
            continue
        d = sub[closer]
        n, col = solid.surface(origin, d, t[closer])
        # Thin solids are seen from both sides; closed ones only ever from outside.
        facing = np.einsum("ij,ij->i", n, d) > 0
        n[facing] = -n[facing]
        light = AMBIENT + DIFFUSE * np.clip(n @ LIGHT, 0, 1) + FILL * np.clip(n @ FILL_LIGHT, 0, 1)
        # A solid is lit by the lamps above its centre (cheaper than per pixel).
        if lit and look is not None:
            cx, cy = solid.corners()[:, :2].mean(axis=0)
            light = light * float(light_field(np.array([cx]), np.array([cy]), look, seed)[0])
        mask = closer.reshape(dsub.shape)
        dsub[mask] = t[closer]
        color2[r0:r1, c0:c1][mask] = col * light[:, None]
    color = color2
    image = np.clip(color * 255 + 0.5, 0, 255).astype(np.uint8)
    if (rows, cols) != (camera.image_height, camera.width):
        # A box filter: each output pixel is the mean of the rays that fall inside it.
        image = np.asarray(
            Image.fromarray(image).resize((camera.width, camera.image_height), Image.Resampling.BOX)
        )
    return image


def _floor(
    compiled: Compiled,
    origin: np.ndarray,
    dirs: np.ndarray,
    depth: np.ndarray,
    color: np.ndarray,
    look: Look | None = None,
    seed: int = 0,
) -> None:
    dz = dirs[:, 2]
    down = dz < -1e-6
    with np.errstate(divide="ignore"):
        t = np.where(down, np.float32(-origin[2]) / np.where(down, dz, -1), np.inf).astype(
            np.float32
        )
    tf = np.where(down, t, 0)
    x = np.float32(origin[0]) + tf * dirs[:, 0]
    y = np.float32(origin[1]) + tf * dirs[:, 1]
    width, length = compiled.size
    on = down & (x >= 0) & (x < width) & (y >= 0) & (y < length)
    floor = compiled.layers[0].sample_all(x, y)
    wet = None
    for layer in compiled.layers[1:]:
        sel = np.nonzero(on & layer.contains(x, y))[0]
        if not len(sel):
            continue
        texel, alpha, w = layer.sample_at(x[sel], y[sel])
        a = alpha[:, None]
        floor[sel] = floor[sel] * (1 - a) + texel * a
        if w is not None:
            if wet is None:
                wet = np.zeros(len(x), np.float32)
            wet[sel] = np.maximum(wet[sel] * (1 - alpha), w)
    floor *= np.float32(AMBIENT + DIFFUSE * LIGHT[2])
    if look is not None:
        sel = np.nonzero(on)[0]
        floor[sel] *= light_field(x[sel], y[sel], look, seed)[:, None]
    if wet is not None:
        glossy = np.nonzero(wet > 0)[0]
        # Blinn-Phong on wet texels: a sheen that moves with the viewpoint, plus a constant
        # gloss, so that liquid looks wet from any camera.
        half = LIGHT[None, :] - dirs[glossy]
        half /= np.linalg.norm(half, axis=1, keepdims=True)
        spec = np.clip(half[:, 2], 0, 1) ** 40
        glint = ((0.75 * spec + 0.12) * wet[glossy])[:, None]
        floor[glossy] = floor[glossy] * (1 - glint) + glint
    floor[~on] = OUTSIDE
    depth[down] = t[down]
    color[down] = floor[down]


_EDGES = [(a, b) for a in range(8) for b in range(a + 1, 8) if (a ^ b).bit_count() == 1]


def _screen_window(camera: Camera, corners: np.ndarray, scale: float, rows: int, cols: int):
    """The pixel rows and columns a solid's bounding box can cover, or None if none.

    A box that crosses the camera's near plane is clipped there first: its visible part
    projects inside the hull of its front corners and of its edges' crossings of the plane.
    """
    _, _, forward = camera.basis()
    zc = (corners - camera.position) @ forward
    front = zc > NEAR
    if not front.any():
        return None
    points = corners[front]
    if not front.all():
        cuts = []
        for a, b in _EDGES:
            if front[a] != front[b]:
                s = (NEAR * 1.0001 - zc[a]) / (zc[b] - zc[a])
                cuts.append(corners[a] + s * (corners[b] - corners[a]))
        points = np.vstack([points, np.array(cuts)])
    px, _ = camera.project(points)
    c0 = max(0, int(np.floor(px[:, 0].min() * scale)) - 1)
    c1 = min(cols, int(np.ceil(px[:, 0].max() * scale)) + 1)
    r0 = max(0, int(np.floor(px[:, 1].min() * scale)) - 1)
    r1 = min(rows, int(np.ceil(px[:, 1].max() * scale)) + 1)
    if c0 >= c1 or r0 >= r1:
        return None
    return r0, r1, c0, c1


def png_bytes(image: Image.Image) -> bytes:
    """PNG bytes with no metadata (no time stamps), so equal images give equal files."""
    buf = io.BytesIO()
    image.save(buf, format="PNG", optimize=False, compress_level=6)
    return buf.getvalue()


def render_png(scene: Scene, camera: Camera, *, supersample: float = SUPERSAMPLE) -> bytes:
    return png_bytes(render(scene, camera, supersample=supersample))
