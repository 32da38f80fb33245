"""Where ``--catalogue`` stages a situation that no scenario uses: a region sized for it.

A situation a scenario uses is staged in that scenario's region. One that no scenario uses
has no region of its own, and its props are placed by fractions of whatever region it is
put in (a queue at ``at: [0.2 .. 0.8, 0.5]`` stands 1.8 m long in a 3 m region, 7.6 m
long in a 12.7 m one). So it gets a region **sized for it**: :data:`MIN_SIDE` × :data:`MIN_SIDE`
metres, a side longer where the situation's largest thing needs it — a prop in metres
(``size``, or its kind's), or a group of props placed by ``offset`` from one another (the
footprint of all of them) — with :data:`MARGIN` around it (at most :data:`MAX_SIDE`). The
props placed by ``at`` spread over that region as fractions of it. The region is centred on
a place of the map, the one where it covers the least wall and blocking furniture, then the
least of the scenarios' regions (first in the map's order on a tie).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

from shapely.geometry import LineString, box
from shapely.ops import unary_union

from cors.sim.errors import SceneError
from cors.sim.scene import Scene, parse_props

Rect = tuple[float, float, float, float]

MIN_SIDE = 3.0
"""Metres: the smallest side of a staging region (a small area that one camera sees whole)."""
MARGIN = 0.5
"""Metres of floor kept around the situation's largest thing."""
MAX_SIDE = 12.0
"""Metres: the largest side of a staging region."""


def staging_size(
    props: Sequence[Mapping[str, Any]], where: str = "situation"
) -> tuple[float, float]:
    """The region (width, depth) in metres a situation is staged in: :data:`MIN_SIDE` a side,
    or more to hold its largest thing with :data:`MARGIN` around it."""
    need_x = need_y = 0.0
    for x0, y0, x1, y1 in _groups(props, where):
        need_x, need_y = max(need_x, x1 - x0), max(need_y, y1 - y0)
    return (
        min(MAX_SIDE, max(MIN_SIDE, round(need_x + 2 * MARGIN, 2))),
        min(MAX_SIDE, max(MIN_SIDE, round(need_y + 2 * MARGIN, 2))),
    )


def _groups(props: Sequence[Mapping[str, Any]], where: str) -> list[Rect]:
    """The footprint, in metres, of each prop placed by ``at`` together with the props placed
    ``near`` it (and near those); a ``span`` prop, sized by its region, counts as a point."""
    placed = parse_props(props, (0.0, 0.0, MIN_SIDE, MIN_SIDE), where)
    root: dict[int, int] = {}
    boxes: dict[int, list[float]] = {}
    for p, spec in zip(placed, props, strict=True):
        root[p.index] = p.index if p.near is None else root[p.near]
        a = math.radians(p.rotation)
        w, d = (0.0, 0.0) if "span" in spec else p.size
        hx = abs(w / 2 * math.cos(a)) + abs(d / 2 * math.sin(a))
        hy = abs(w / 2 * math.sin(a)) + abs(d / 2 * math.cos(a))
        b = boxes.setdefault(root[p.index], [math.inf, math.inf, -math.inf, -math.inf])
        b[:] = [
            min(b[0], p.xy[0] - hx),
            min(b[1], p.xy[1] - hy),
            max(b[2], p.xy[0] + hx),
            max(b[3], p.xy[1] + hy),
        ]
    return [(b[0], b[1], b[2], b[3]) for b in boxes.values()]


def staging_rect(
    scene: Scene,
    props: Sequence[Mapping[str, Any]],
    taken: Sequence[Rect] = (),
    where: str = "situation",
) -> Rect:
    """A region sized for ``props`` (:func:`staging_size`), centred on the map place where it
    covers the least wall and blocking furniture, then the least of the ``taken`` regions."""
    if not scene.places:
        raise SceneError("the floor plan has no map places to stage a situation at")
    w, d = staging_size(props, where)
    solid = [box(*f.rect) for f in scene.blockers()]
    solid += [LineString([wl.start, wl.end]).buffer(wl.thickness / 2) for wl in scene.walls]
    solids = unary_union(solid) if solid else None
    others = unary_union([box(*r) for r in taken]) if taken else None
    best: tuple[float, float, int] | None = None
    rect: Rect = (0.0, 0.0, w, d)
    for i, (x, y) in enumerate(scene.places.values()):
        here = box(x - w / 2, y - d / 2, x + w / 2, y + d / 2)
        score = (
            round(here.intersection(solids).area, 3) if solids is not None else 0.0,
            round(here.intersection(others).area, 3) if others is not None else 0.0,
            i,
        )
        if best is None or score < best:
            best, rect = score, (x - w / 2, y - d / 2, x + w / 2, y + d / 2)
    x0, y0, x1, y1 = rect
    return (round(x0, 3), round(y0, 3), round(x1, 3), round(y1, 3))
