"""Props fitted to the place they stand in: what a prop reaches or points at in the scene.

A situation file says *what* a prop does in words a map does not change: a barrier that
closes its passage (``across: true``), a cable whose socket is on the wall behind it
(``socket: wall``: on the nearest wall), a wall sign hung on the nearest wall face
(``mount: wall``), a floor sticker whose arrow points at the nearest shelf
(``arrow: shelf``), people, chairs and a cane that close their passage from side to side
(``across: true``: a person's, chair's, trolley's or wheelchair's ``at`` is read as
[across, along], fractions of the region's narrow and long sides whichever way the region
runs, the across one taken of the passage's free width there, wall or furniture face to
face; a cane turns to lie across it), a chair turned away from its table
(``facing: away``: its back to the nearest table, the seat facing away), a person turned
squarely to another prop of the situation (``face: N``, the prop's index in the list), a
bed beside the nearest door opening inside its room (``beside: door``), sitting and lying
people on a row of seats, and a prop placed ``near`` one of those moved with it. Where
that is in metres depends on the floor plan, so it is worked out here, once, when a
situation is staged in a scene (:meth:`~cors.sim.scene.Scene.with_situation`), from the
walls and the blocking furniture around the prop.
"""

from __future__ import annotations

import math
from dataclasses import replace

from shapely.geometry import LineString, Point, box
from shapely.ops import nearest_points, unary_union

from cors.kinds import FURNITURE

ACROSS_KINDS = ("person", "chair", "cart", "wheelchair", "cane")
"""The props ``across: true`` places (or, a cane, turns) across their passage."""

REACH = 8.0
"""Metres a prop looks for a wall or furniture face in a direction."""


def _obstacles(scene, kinds: tuple[str, ...] | None = None):
    parts = []
    for f in scene.furniture:
        if not FURNITURE[f.kind].blocks or f.height <= 0:
            continue
        if kinds is not None and f.kind not in kinds:
            continue
        parts.append(box(*f.rect))
    if kinds is None:
        for w in scene.walls:
            parts.append(LineString([w.start, w.end]).buffer(w.thickness / 2, cap_style=2))
        width, depth = scene.size
        parts.append(box(0, 0, width, depth).exterior.buffer(0.01))
    return unary_union(parts) if parts else None


def _walls(scene):
    """The wall faces (and the plan's outline) as one geometry, None without walls."""
    width, depth = scene.size
    parts = [LineString([w.start, w.end]).buffer(w.thickness / 2, cap_style=2) for w in scene.walls]
    parts.append(box(0, 0, width, depth).exterior.buffer(0.01))
    return unary_union(parts).boundary


def _hit(obstacles, p: tuple[float, float], angle_deg: float) -> float | None:
    """The distance from ``p`` to the first obstacle along ``angle_deg``, if within reach."""
    if obstacles is None:
        return None
    a = math.radians(angle_deg)
    ray = LineString([p, (p[0] + REACH * math.cos(a), p[1] + REACH * math.sin(a))])
    cut = ray.intersection(obstacles)
    if cut.is_empty:
        return None
    return Point(p).distance(cut)


def _free_span(obstacles, rect, xy, axis: int) -> tuple[float, float]:
    """The free stretch along ``axis`` (0 = x, 1 = y) through the region's middle line at
    ``xy``: from the first obstacle face on one side to the first on the other; the
    region's own edge on a side where nothing is hit near it (an open hall), or where the
    middle line is blocked."""
    lo_r, hi_r = (rect[0], rect[2]) if axis == 0 else (rect[1], rect[3])
    mid = (lo_r + hi_r) / 2
    p = (mid, xy[1]) if axis == 0 else (xy[0], mid)
    if obstacles is None or obstacles.contains(Point(p)):
        return lo_r, hi_r
    near = (hi_r - lo_r) / 2 + 1.0
    back = _hit(obstacles, p, 180.0 if axis == 0 else 270.0)
    ahead = _hit(obstacles, p, 0.0 if axis == 0 else 90.0)
    lo = mid - back if back is not None and back <= near else lo_r
    hi = mid + ahead if ahead is not None and ahead <= near else hi_r
    return lo, hi


def _across(scene, prop, rect, fixed):
    """``prop`` placed (a person, a chair) or turned (a cane) across its passage: its
    ``at`` read as [across, along] fractions of the region's narrow and long sides, the
    across one taken of the free width between the faces that bound the passage."""
    x0, y0, x1, y1 = rect
    axis = 0 if x1 - x0 <= y1 - y0 else 1
    if prop.kind == "cane":
        return replace(prop, rotation=0.0 if axis == 0 else 90.0)
    fx = (prop.xy[0] - x0) / (x1 - x0) if x1 > x0 else 0.5
    fy = (prop.xy[1] - y0) / (y1 - y0) if y1 > y0 else 0.5
    across, along = fx, fy
    if axis == 1:  # the region runs east-west: along is x, across is y
        along_xy = x0 + along * (x1 - x0)
        xy0 = (along_xy, y0 + across * (y1 - y0))
    else:
        xy0 = prop.xy
    lo, hi = _free_span(fixed, rect, xy0, axis)
    margin = min(max(prop.size) / 2, (hi - lo) / 2)
    v = lo + margin + min(max(across, 0.0), 1.0) * (hi - lo - 2 * margin)
    xy = (v, xy0[1]) if axis == 0 else (xy0[0], v)
    return replace(prop, xy=xy)


def _facing_away(scene, prop):
    """A chair turned with its back to the nearest table (its seat facing away from it)."""
    tables = _obstacles(scene, ("table",))
    if tables is None:
        return prop
    q = nearest_points(Point(prop.xy), tables)[1]
    if math.dist((q.x, q.y), prop.xy) < 1e-6:
        return prop
    away = math.degrees(math.atan2(prop.xy[1] - q.y, prop.xy[0] - q.x))
    # local +y (the seat's front) points at rotation + 90 degrees.
    return replace(prop, rotation=away - 90.0)


def _beside_door(scene, prop):
    """A bed moved beside the nearest door opening, inside the room its ``at`` is in: its
    head against the wall just past the door's nearer end, the foot into the room."""
    doors = [f for f in scene.furniture if f.kind == "door"]
    if not doors:
        return prop
    x, y = prop.xy
    door = min(doors, key=lambda f: Point(x, y).distance(box(*f.rect)))
    x0, y0, x1, y1 = door.rect
    w, d = prop.size
    gap = 0.15
    if x1 - x0 >= y1 - y0:  # the door lies in an east-west wall
        wall, side = (y0 + y1) / 2, 1.0 if y >= (y0 + y1) / 2 else -1.0
        bx = x0 - gap - w / 2 if abs(x - x0) <= abs(x - x1) else x1 + gap + w / 2
        xy, rotation = (bx, wall + side * (0.1 + d / 2)), 0.0
    else:  # a north-south wall: the bed turned to run east-west
        wall, side = (x0 + x1) / 2, 1.0 if x >= (x0 + x1) / 2 else -1.0
        by = y0 - gap - w / 2 if abs(y - y0) <= abs(y - y1) else y1 + gap + w / 2
        xy, rotation = (wall + side * (0.1 + d / 2), by), 90.0
    return replace(prop, xy=xy, rotation=rotation)


def _on_wall(scene, prop):
    """A wall sign hung on a wall face, its front turned out into the room: on the wall
    behind it when it has a ``rotation`` (its front faces where a person so turned faces,
    local +y), else on the nearest wall face."""
    wall_faces = _walls(scene)
    if prop.turned:
        front = prop.rotation + 90.0
        back = _hit(wall_faces, prop.xy, front + 180.0)
        if back is not None and back > 1e-6:
            a = math.radians(front + 180.0)
            q = (prop.xy[0] + back * math.cos(a), prop.xy[1] + back * math.sin(a))
            return _hung(prop, q, (math.cos(math.radians(front)), math.sin(math.radians(front))))
    q = nearest_points(Point(prop.xy), wall_faces)[1]
    gap = math.dist((q.x, q.y), prop.xy)
    if not 1e-6 < gap <= REACH:
        return prop
    return _hung(prop, (q.x, q.y), ((prop.xy[0] - q.x) / gap, (prop.xy[1] - q.y) / gap))


def _hung(prop, q: tuple[float, float], out: tuple[float, float]):
    """``prop`` hung 3 cm off the wall point ``q``, its printed face (local -y) turned along
    the unit vector ``out`` (into the room)."""
    ox, oy = out
    return replace(
        prop,
        xy=(q[0] + 0.03 * ox, q[1] + 0.03 * oy),
        rotation=math.degrees(math.atan2(oy, ox)) + 90.0,
        options={**prop.options, "on_wall": True},
    )


def _rows(scene, props) -> list:
    """Every row of seats a person may sit or lie on: the situation's ``seat_row`` props
    and the floor plan's ``seats``, each as a frame facing its front, its length, depth
    and number of seats."""
    # Imported here: the drawing modules import the scene, which imports this module.
    from cors.sim.fixtures import seat_rows
    from cors.sim.propframe import Frame

    rows = []
    for p in props:
        if p.kind == "seat_row":
            n = int(p.get("seats", max(2, min(6, round(p.size[0] / 0.6)))))
            rows.append((Frame(p), p.size[0], p.size[1], n))
    for f in scene.furniture:
        if f.kind == "seats":
            rows += [(fr, w, d, max(1, round(w / 0.6))) for fr, w, d in seat_rows(f)]
    return rows


def _local(fr, xy: tuple[float, float]) -> tuple[float, float]:
    dx, dy = xy[0] - fr.x, xy[1] - fr.y
    return dx * fr.c + dy * fr.s, -dx * fr.s + dy * fr.c


def _seated(scene, props: list) -> list:
    """Sitting and lying people whose ``at`` falls on a row of seats, put on it: a sitting
    one on the nearest seat, facing the row's front (on its seat, not a chair of its own);
    a lying one along the row on its seats, the head towards the row's local ``+x``."""
    people = [p for p in props if p.kind == "person" and p.get("pose") in ("sitting", "lying")]
    if not people:
        return props
    rows = _rows(scene, props)
    out = []
    for prop in props:
        if prop in people:
            for fr, w, d, n in rows:
                lx, ly = _local(fr, prop.xy)
                if abs(lx) <= w / 2 and abs(ly) <= d / 2 + 0.15:
                    prop = _on_row(prop, fr, w, n, lx)
                    break
        out.append(prop)
    return out


def _on_row(prop, fr, w: float, seats: int, lx: float):
    from cors.sim.fixtures import SEAT_Z

    options = {**prop.options, "on_seat": SEAT_Z}
    if prop.get("pose") == "sitting":
        pitch = w / seats
        k = min(seats - 1, max(0, int((lx + w / 2) // pitch)))
        # The person's own frame has its seat 5 cm behind its origin: over the pad's middle.
        xy = fr.xy(-w / 2 + (k + 0.5) * pitch, 0.1)
        return replace(prop, xy=xy, rotation=fr.yaw, options=options)
    half = max(0.0, w / 2 - 0.95)  # a lying person is 1.9 m long: kept on the row
    xy = fr.xy(max(-half, min(half, lx)), 0.05)
    return replace(prop, xy=xy, rotation=fr.yaw - 90.0, options=options)


def _follow(prop, moved: dict[int, tuple[float, float]]):
    """A prop placed ``near`` another moved as far as fitting moved that one (a group placed
    by offsets keeps its shape when its first prop goes to a wall or across a passage)."""
    if prop.near is None or prop.near not in moved:
        return prop
    dx, dy = moved[prop.near]
    return replace(prop, xy=(prop.xy[0] + dx, prop.xy[1] + dy)) if dx or dy else prop


def _carried(before: list, after: list) -> list:
    """``after`` (the props seated) with the props placed ``near`` a seated one moved along
    with it (a bag beside a sleeper stays beside the sleeper laid on the seats)."""
    moved: dict[int, tuple[float, float]] = {}
    out = []
    for b, a in zip(before, after, strict=True):
        if a is b:
            a = _follow(a, moved)
        moved[a.index] = (a.xy[0] - b.xy[0], a.xy[1] - b.xy[1])
        out.append(a)
    return out


def fit_props(scene, props: tuple, rect: tuple | None = None) -> tuple:
    """``props`` with the scene-dependent keys worked out (see the module docstring);
    ``rect`` is the situation's region (needed by ``across`` on people, chairs and canes)."""
    out = []
    walls = None
    moved: dict[int, tuple[float, float]] = {}
    for prop in props:
        start, prop = prop.xy, _follow(prop, moved)
        if prop.kind in ACROSS_KINDS and prop.get("across", False) and rect:
            walls = walls if walls is not None else _obstacles(scene)
            prop = _across(scene, prop, rect, walls)
        if prop.kind == "chair" and prop.get("facing") == "away":
            prop = _facing_away(scene, prop)
        if prop.kind == "bed" and prop.get("beside") == "door":
            prop = _beside_door(scene, prop)
        if prop.kind == "barrier" and prop.get("across", False):
            walls = walls if walls is not None else _obstacles(scene)
            left = _hit(walls, prop.xy, prop.rotation + 180)
            right = _hit(walls, prop.xy, prop.rotation)
            if left is not None and right is not None:
                a = math.radians(prop.rotation)
                shift = (right - left) / 2
                xy = (prop.xy[0] + shift * math.cos(a), prop.xy[1] + shift * math.sin(a))
                prop = replace(prop, xy=xy, size=(left + right, prop.size[1]))
        elif prop.kind == "cable" and prop.get("socket") == "wall":
            # The socket end moves to the nearest wall face; the cable runs from there to
            # its other end (the plug or the lamp), which stays where the file put it.
            wall_faces = _walls(scene)
            a = math.radians(prop.rotation)
            w = prop.size[0]
            end = (prop.xy[0] + w / 2 * math.cos(a), prop.xy[1] + w / 2 * math.sin(a))
            if wall_faces is not None:
                q = nearest_points(Point(prop.xy), wall_faces)[1]
                length = math.dist((q.x, q.y), end)
                if 0.3 < length <= REACH:
                    prop = replace(
                        prop,
                        xy=((q.x + end[0]) / 2, (q.y + end[1]) / 2),
                        size=(length, prop.size[1]),
                        rotation=math.degrees(math.atan2(end[1] - q.y, end[0] - q.x)),
                        options={**prop.options, "on_wall": True},
                    )
        elif prop.kind == "wall_sign" and prop.get("mount") == "wall":
            prop = _on_wall(scene, prop)
        elif prop.kind == "floor_sticker" and prop.get("arrow") == "shelf":
            target = _obstacles(scene, ("shelf",))
            if target is None:
                target = _obstacles(scene, tuple(FURNITURE))
            angle = None
            if target is not None:
                q = nearest_points(Point(prop.xy), target)[1]
                angle = math.degrees(math.atan2(q.y - prop.xy[1], q.x - prop.xy[0]))
            # The arrow's direction in the sticker's own frame (0 = its +x, the text's right).
            turn = 0.0 if angle is None else angle - prop.rotation
            options = {**prop.options, "arrow_angle": turn}
            prop = replace(prop, options=options)
        moved[prop.index] = (prop.xy[0] - start[0], prop.xy[1] - start[1])
        out.append(prop)
    out = _carried(out, _seated(scene, out))
    # Last, once every prop stands where it will be drawn: people turned to face another.
    for i, prop in enumerate(out):
        target = prop.get("face") if prop.kind == "person" else None
        if isinstance(target, int) and not isinstance(target, bool) and 0 <= target < len(out):
            tx, ty = out[target].xy
            if math.dist((tx, ty), prop.xy) > 1e-6:
                angle = math.degrees(math.atan2(ty - prop.xy[1], tx - prop.xy[0]))
                out[i] = replace(prop, rotation=angle - 90.0)  # local +y is where one faces
    return tuple(out)
