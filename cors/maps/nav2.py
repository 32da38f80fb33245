"""Nav2 Route Server route graphs (GeoJSON) in and out, and routes as GeoJSON features.

A Nav2 route graph is a GeoJSON ``FeatureCollection`` (see ``nav2_route/graphs/`` in
ros-navigation/navigation2): ``Point`` features are nodes with an integer
``properties.id``; ``MultiLineString`` (or ``LineString``) features are edges with
``properties.id``, ``startid`` and ``endid``, one feature per direction, so an edge is
one-way unless a second feature runs back. CoRS adds ``Polygon`` features with a
``region`` id for its regions.

Every graph Nav2's own loader (``GeoJsonGraphFileLoader``) reads is read here: it takes an
edge from its properties alone and keeps every edge it is given, so a malformed geometry,
a polyline off its nodes, a repeated edge id or a second edge between the same nodes is a
warning here, never an error (a second edge along another line is split at a *virtual
place*, :func:`is_virtual`, that routes and exports do not show). The format and every
choice made here are documented in ``docs/map-format.md`` ("Nav2 route graphs").
"""

from __future__ import annotations

import json
import math
import numbers
import os
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from itertools import pairwise
from pathlib import Path
from typing import Any, TypeGuard

from shapely.geometry import Polygon

from cors.core.cost import QUANTUM
from cors.errors import MapError, clip_text
from cors.maps.geometry import polygon_problem
from cors.maps.images import resolve_image
from cors.maps.topological import MAX_COORD, Place, Region, TopologicalMap, region_id_problem

END_TOLERANCE = 1e-3
"""How far (metres) a polyline's ends may be from its nodes and still be snapped onto them;
ends further away are joined to their nodes by a straight segment."""

DEFAULT_NAME = "graph"
DEFAULT_CRS = {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::3857"}}
"""What the Nav2 sample graphs carry; coordinates are metres in the map frame regardless."""

EDGE_TYPES = ("MultiLineString", "LineString")

VIRTUAL = "nav2_virtual"
"""The place-metadata key of a virtual place: ``{"feature": i, "id": edge id, "inserted": bool}``
(the edge feature it splits, and whether its point was added to the polyline)."""


def is_geojson(data: Any) -> bool:
    """Whether parsed data is a GeoJSON FeatureCollection (and so a Nav2 route graph)."""
    return isinstance(data, Mapping) and data.get("type") == "FeatureCollection"


def is_virtual(tmap: TopologicalMap, place: Place) -> bool:
    """Whether ``place`` is a virtual place: the midpoint at which a second edge between two
    nodes was split so that both stay choosable. Routes and exports never show one."""
    meta = tmap.place_meta(place)
    return isinstance(meta, Mapping) and VIRTUAL in meta


@dataclass
class Nav2Graph:
    """A parsed route graph: the arguments of :class:`TopologicalMap`, and its warnings."""

    places: dict[Place, tuple[float, float]] = field(default_factory=dict)
    names: dict[Place, str] = field(default_factory=dict)
    place_meta: dict[Place, dict[str, Any]] = field(default_factory=dict)
    edges: list[list[Any]] = field(default_factory=list)
    regions: list[Region] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)


def parse_geojson(
    data: Any,
    *,
    source: str | None = None,
    base_dir: str | Path | None = None,
    images_root: str | Path | None = None,
) -> Nav2Graph:
    """Read a Nav2 route graph; raise one :class:`MapError` naming every bad feature.

    A node's place id is the text of its ``id`` (``properties.place`` overrides it);
    ``properties.name`` is its human name; its whole ``properties`` are kept as place
    metadata under ``nav2``. An edge runs from ``startid`` to ``endid`` along its polyline
    (the straight line between its nodes when the geometry has no coordinates or is not a
    polyline) and keeps its ``properties`` as edge metadata. What Nav2 accepts and this
    module mends (a self-loop is dropped) is a warning, one line per kind.
    """
    reader = _GraphReader(base_dir, images_root)
    for i, feature in enumerate(_features(data, source)):
        reader.feature(i, feature)
    reader.edges()
    if reader.problems:
        raise MapError(reader.problems, source)
    reader.finish()
    return reader.out


# -- reading --------------------------------------------------------------------------------

_NOTES = {
    # kind: (what was found, what was done), in the order the warnings are written
    "node id": (
        "a node id used again by a later node",
        "Nav2 takes an id for its last node, so each earlier node is dropped (no edge reaches it)",
    ),
    "height": ("a third coordinate (a height)", "it is ignored: the map is flat"),
    "malformed": (
        "a geometry that is not a polyline",
        "each is taken as the straight line between its nodes",
    ),
    "gap": (
        "a polyline that does not run from its start node to its end node",
        (
            "the nodes' points are added at its ends (and its lines joined), so its length "
            "and region overlaps run node to node"
        ),
    ),
    "edge id": (
        "an edge id used before",
        (
            "each is kept as its own edge, and a route names its edges by feature "
            "(edge_features) as well as by id"
        ),
    ),
    "zero": (
        "an edge between two nodes at one position",
        f"each is given the least length, {QUANTUM:g} m",
    ),
    "same line": (
        "a second edge from one node to another along the same line",
        "each is kept as one edge with the first (an export writes both)",
    ),
    "other line": (
        "a second edge from one node to another along a different line",
        (
            "each stays choosable: it is split at a virtual place at its midpoint, which "
            "routes and exports do not show"
        ),
    ),
}


@dataclass
class _Note:
    """The features of one kind of warning: the first one's place and words, and a count."""

    where: str
    detail: str
    count: int = 1
    most: float = 0.0  # the largest gap, for "gap"


@dataclass
class _Edge:
    """An edge feature read, before it becomes one edge of the map (or two, split)."""

    feature: int
    eid: int
    u: Place
    v: Place
    props: Mapping[str, Any]
    geometry: Mapping[str, Any]
    path: list[tuple[float, float]] | None  # its polyline, or None for the straight line
    line: list[tuple[float, float]]  # what it runs along: its polyline or the straight line
    length: float | None  # its set length, or None
    zero: bool = False  # between nodes at one position, given the least length
    also: list[_Edge] = field(default_factory=list)  # later edges merged into it
    split: bool = False  # split at a virtual place (a second edge along another line)


class _GraphReader:
    """Reads a route graph's features into a :class:`Nav2Graph`: nodes and regions as they
    come, edges once every node is known; every problem is kept, one line each, and every
    kind of warning is one line."""

    def __init__(self, base_dir: str | Path | None, images_root: str | Path | None):
        self.base_dir, self.images_root = base_dir, images_root
        self.out = Nav2Graph()
        self.problems: list[str] = []
        self.notes: dict[str, _Note] = {}
        self.by_node_id: dict[int, tuple[Place, int]] = {}  # node id -> (place, feature)
        self.seen_places: dict[Place, int] = {}  # place -> feature
        self.reported: set[int] = set()  # node ids of nodes already reported as bad
        self.node_features = 0
        self.edge_features: list[tuple[int, Mapping[str, Any], Mapping[str, Any]]] = []
        self.edge_ids: dict[int, int] = {}  # edge id -> its first feature
        self.arcs: dict[tuple[int, int], list[_Edge]] = {}  # (startid, endid) -> its edges
        self.kept: list[_Edge] = []

    def note(self, kind: str, where: str, detail: str = "", gap: float = 0.0) -> None:
        """Count one feature of a kind of warning (the first one's words are kept)."""
        if kind in self.notes:
            self.notes[kind].count += 1
            self.notes[kind].most = max(self.notes[kind].most, gap)
        else:
            self.notes[kind] = _Note(where, detail, most=gap)

    def feature(self, i: int, feature: Any) -> None:
        """Read feature ``i``: a node or a region now, an edge later (:meth:`edges`)."""
        geometry, props, problem = _parts(feature)
        if problem:
            self.problems.append(f"feature {i}: {problem}")
            return
        kind = geometry.get("type") if geometry is not None else None
        if kind == "Point":
            self.node_features += 1
            self.node(i, geometry, props)
        elif kind in EDGE_TYPES:
            self.edge_features.append((i, geometry, props))
        elif kind == "Polygon":
            region, problem = _region(geometry, props, self.base_dir, self.images_root)
            if problem:
                self.problems.append(f"{_where(i, 'region', props, key='region')}: {problem}")
            else:
                assert region is not None  # _region gives a region or a problem
                self.out.regions.append(region)
        else:
            self.out.warnings.append(
                f"feature {i}: a {kind} geometry is not part of a route graph; ignored"
            )

    def node(self, i: int, geometry: Mapping[str, Any], props: Mapping[str, Any]) -> None:
        """Read a ``Point`` feature: a node, and so a place."""
        where = _where(i, "node", props)
        nid = props.get("id")
        if not _is_id(nid):
            self.problems.append(f"{where}: 'id' must be a non-negative integer, got {nid!r}")
            return
        earlier = self.by_node_id.get(nid)
        self.reported.add(nid)
        pid = props.get("place", str(nid))
        if not isinstance(pid, str) or not pid:
            self.problems.append(f"{where}: 'place' must be a non-empty string, got {pid!r}")
            return
        if pid in self.seen_places and (earlier is None or pid != earlier[0]):
            first = self.seen_places[pid]
            self.problems.append(f"{where}: duplicate place id {pid!r} (first in feature {first})")
            return
        xy, height = _position(geometry.get("coordinates"))
        if xy is None:
            self.problems.append(
                f"{where}: coordinates must be two finite numbers [x, y], "
                f"got {geometry.get('coordinates')!r}"
            )
            return
        if height:
            self.note("height", where)
        if earlier is not None:
            self.drop_node(earlier[0])
            self.note("node id", _where(earlier[1], "node", props), f"used again in feature {i}")
        self.reported.discard(nid)
        self.by_node_id[nid] = (pid, i)
        self.seen_places[pid] = i
        self.out.places[pid] = xy
        if isinstance(props.get("name"), str):
            self.out.names[pid] = props["name"]
        self.out.place_meta[pid] = {"nav2": dict(props)}

    def drop_node(self, pid: Place) -> None:
        """Forget the place of a node whose id a later node takes."""
        for table in (self.out.places, self.out.names, self.out.place_meta, self.seen_places):
            table.pop(pid, None)

    def edges(self) -> None:
        """Read the edge features, now that every node is known (as Nav2, a graph needs both)."""
        if not self.node_features or not self.edge_features:
            missing = [] if self.node_features else ["no node (a Point feature)"]
            if not self.edge_features:
                missing.append("no edge (a LineString or MultiLineString feature)")
            self.problems.append(
                f"the file has {' and '.join(missing)}; a route graph needs nodes and edges"
            )
            return
        for i, geometry, props in self.edge_features:
            self.edge(i, geometry, props)

    def edge(self, i: int, geometry: Mapping[str, Any], props: Mapping[str, Any]) -> None:
        """Read a ``MultiLineString`` or ``LineString`` feature: an edge from startid to endid."""
        where = _where(i, "edge", props)
        eid = props.get("id")
        if not _is_id(eid):
            self.problems.append(f"{where}: 'id' must be a non-negative integer, got {eid!r}")
            return
        if eid in self.edge_ids:
            self.note("edge id", where, f"first used in feature {self.edge_ids[eid]}")
        else:
            self.edge_ids[eid] = i
        ends = self.ends(where, props)
        length, problem = _set_length(props)
        if problem:
            self.problems.append(f"{where}: {problem}")
        if ends is None or problem:
            return
        start, end = ends
        if start == end:
            self.out.warnings.append(
                f"{where}: self-loop at node {start} dropped (a route never returns to a place)"
            )
            return
        u, v = self.by_node_id[start][0], self.by_node_id[end][0]
        p, q = self.out.places[u], self.out.places[v]
        line = _line(geometry, p, q, start, end)
        if line.height:
            self.note("height", where)
        if line.malformed:
            self.note("malformed", where, line.malformed)
        if line.gap:
            self.note("gap", where, line.gap_detail, line.gap)
        edge = _Edge(i, eid, u, v, props, geometry, line.path, line.path or [p, q], length)
        if length is None and _path_length(edge.line) < QUANTUM:
            self.note("zero", where, f"nodes {start} and {end} are both at {list(p)}")
            edge.length, edge.zero = QUANTUM, True
        self.place(edge, where, start, end)

    def ends(self, where: str, props: Mapping[str, Any]) -> tuple[int, int] | None:
        """The node ids an edge joins, or None with its problems added."""
        ends = []
        for key in ("startid", "endid"):
            nid = props.get(key)
            if key not in props:
                self.problems.append(f"{where}: no '{key}'")
            elif not _is_id(nid):
                self.problems.append(
                    f"{where}: '{key}' must be a non-negative integer, got {nid!r}"
                )
            elif nid in self.reported:
                pass  # its node is already reported
            elif nid not in self.by_node_id:
                self.problems.append(f"{where}: {key} {nid} is not the id of a node")
            else:
                ends.append(nid)
        return (ends[0], ends[1]) if len(ends) == 2 else None

    def place(self, edge: _Edge, where: str, start: int, end: int) -> None:
        """Keep an edge; a second one between the same nodes is merged into the first along
        the same line, or split at a virtual place along another (both stay choosable)."""
        earlier = self.arcs.setdefault((start, end), [])
        for other in earlier:
            if _same_edge(other, edge):
                other.also.append(edge)
                ways = f"from node {start} to node {end} as feature {other.feature}"
                self.note("same line", where, ways)
                return
        if earlier:
            first = earlier[0].feature
            self.note("other line", where, f"from node {start} to node {end} as feature {first}")
            edge.split = True
        earlier.append(edge)
        self.kept.append(edge)

    def finish(self) -> None:
        """Make the map's edges (and virtual places) from the edges kept, in the order of their
        features, and write the warnings, one line per kind."""
        for edge in self.kept:
            meta = _edge_meta(edge.geometry, edge.props, edge.feature)
            if edge.zero:
                meta["nav2_zero_length"] = True
            if edge.also:
                meta["nav2_also"] = [_edge_meta(o.geometry, o.props, o.feature) for o in edge.also]
            if edge.split:
                self.split(edge, meta)
                continue
            attrs: dict[str, Any] = {"oneway": True, "id": edge.eid, "meta": meta}
            if edge.path is not None:
                attrs["path"] = edge.path
            if edge.length is not None:
                attrs["length"] = edge.length
            self.out.edges.append([edge.u, edge.v, attrs])
        warnings = [_warning(kind, self.notes[kind]) for kind in _NOTES if kind in self.notes]
        self.out.warnings[:0] = warnings

    def split(self, edge: _Edge, meta: dict[str, Any]) -> None:
        """A second edge between two nodes as two edges through a virtual place at its midpoint."""
        first, second, mid, inserted = _halves(edge.line)
        vid = f"~feature {edge.feature}"
        while vid in self.out.places:
            vid += "~"
        self.out.places[vid] = mid
        mark = {"feature": edge.feature, "id": edge.eid, "inserted": inserted}
        self.out.place_meta[vid] = {VIRTUAL: mark}
        a: dict[str, Any] = {"oneway": True, "id": edge.eid, "meta": meta, "path": first}
        b: dict[str, Any] = {
            "oneway": True,
            "id": edge.eid,
            "meta": {"nav2_feature": edge.feature, "nav2_part": 1},
            "path": second,
        }
        if edge.length is not None:  # a set length, shared in proportion to the halves
            share = _path_length(first) / _path_length(edge.line)
            a["length"] = max(QUANTUM, edge.length * share)
            b["length"] = max(QUANTUM, edge.length - a["length"])
        self.out.edges.append([edge.u, vid, a])
        self.out.edges.append([vid, edge.v, b])


def _warning(kind: str, note: _Note) -> str:
    """One warning line: what was found, in how many features, the first, what was done."""
    what, done = _NOTES[kind]
    noun = {"node id": "node feature", "height": "feature"}.get(kind, "edge feature")
    if note.count == 1:
        count = f"1 {noun}, {note.where}"
    else:
        most = f" (gaps up to {note.most:.3g} m)" if kind == "gap" else ""
        count = f"{note.count} {noun}s{most}, the first {note.where}"
    detail = f": {note.detail}" if note.detail else ""
    return f"{what} in {count}{detail}; {done}"


def _set_length(props: Mapping[str, Any]) -> tuple[float | None, str | None]:
    """The edge's ``length`` property (CoRS's own), None if it has none, or why it is bad."""
    if "length" not in props:
        return None, None
    length = props["length"]
    not_number = isinstance(length, bool) or not isinstance(length, numbers.Real)
    if not_number or not math.isfinite(length):
        return None, f"'length' must be a finite number, got {length!r}"
    if length < QUANTUM:
        return None, f"'length' must be positive (at least {QUANTUM:g} m), got {length!r}"
    return float(length), None


def _same_edge(a: _Edge, b: _Edge) -> bool:
    """Whether two edges between the same nodes are one: the same set length, along the same
    line (point by point within :data:`END_TOLERANCE`, or both too short to split)."""
    if a.length != b.length:
        return False
    if _path_length(a.line) < 2 * QUANTUM or _path_length(b.line) < 2 * QUANTUM:
        return True  # a line too short to be split in two is taken as the same line
    return len(a.line) == len(b.line) and all(
        math.dist(p, q) <= END_TOLERANCE for p, q in zip(a.line, b.line, strict=True)
    )


def _halves(
    line: list[tuple[float, float]],
) -> tuple[list[tuple[float, float]], list[tuple[float, float]], tuple[float, float], bool]:
    """``(first half, second half, midpoint, whether the midpoint was added)`` of a polyline
    of positive length, split half way along it."""
    run = [0.0]
    for a, b in pairwise(line):
        run.append(run[-1] + math.dist(a, b))
    half = run[-1] / 2
    # the first segment of positive length that reaches half way (the last one always does)
    k = next(k for k in range(len(line) - 1) if run[k + 1] >= half and run[k + 1] > run[k])
    t = (half - run[k]) / (run[k + 1] - run[k])
    if t >= 1.0:  # half way is a point of the polyline
        return line[: k + 2], line[k + 1 :], line[k + 1], False
    (ax, ay), (bx, by) = line[k], line[k + 1]
    mid = (ax + t * (bx - ax), ay + t * (by - ay))
    return [*line[: k + 1], mid], [mid, *line[k + 1 :]], mid, True


@dataclass
class _Line:
    """An edge's polyline as read from its geometry, and what was done to make it one."""

    path: list[tuple[float, float]] | None = None  # None: the straight line between its nodes
    malformed: str | None = None  # why the geometry is not a polyline (path is then None)
    gap: float = 0.0  # the largest gap bridged: an end to its node, or one line to the next
    gap_detail: str = ""  # the first gap, in words
    height: bool = False  # some point had a third coordinate

    def bridge(self, gap: float, detail: str) -> None:
        self.gap_detail = self.gap_detail or detail
        self.gap = max(self.gap, gap)


_SHAPES = {"LineString": "[[x, y], ...]", "MultiLineString": "[[[x, y], ...], ...]"}


def _line(
    geometry: Mapping[str, Any],
    p: tuple[float, float],
    q: tuple[float, float],
    start: int,
    end: int,
) -> _Line:
    """The edge's polyline from node ``start`` at ``p`` to node ``end`` at ``q``.

    Ends within :data:`END_TOLERANCE` of their nodes are snapped onto them, ends further away
    are joined to them (the node's point added), and the lines of a ``MultiLineString`` are
    joined in order. A geometry that is not a polyline (wrong nesting, too few points, not
    numbers) is the straight line, with the reason; so is one without coordinates (allowed
    by Nav2, no reason).
    """
    coords = geometry.get("coordinates")
    if coords is None:
        return _Line()
    kind = geometry["type"]
    parts, problem = _line_parts(kind, coords)
    if problem:
        return _Line(malformed=problem)
    line = _Line()
    path: list[tuple[float, float]] = []
    for k, part in enumerate(parts):
        points = []
        for xy in part:
            pt, height = _position(xy)
            if pt is None:
                need = "coordinates must be finite numbers [x, y]"
                return _Line(malformed=f"{need}, got {_show(xy)}")
            if not (abs(pt[0]) <= MAX_COORD and abs(pt[1]) <= MAX_COORD):
                bounds = f"coordinates must be within ±{MAX_COORD:g} m"
                return _Line(malformed=f"{bounds}, got {_show(xy)}")
            line.height = line.height or height
            points.append(pt)
        if len(points) < 2:
            where = f"line {k}" if kind == "MultiLineString" else "the line"
            return _Line(malformed=f"{where} has fewer than two points")
        if path:
            gap = math.dist(path[-1], points[0])
            if gap <= END_TOLERANCE:
                points = points[1:]
            else:
                line.bridge(gap, f"line {k} starts {gap:.3g} m from where line {k - 1} ends")
        path.extend(points)
    for pos, k, nid, role in ((p, 0, start, "starts"), (q, -1, end, "ends")):
        gap = math.dist(pos, path[k])
        if gap > END_TOLERANCE:
            at = f"it {role} at {list(path[k])} but node {nid} is at {list(pos)}"
            line.bridge(gap, f"{at} ({gap:.3g} m)")
            path.insert(len(path) if k else 0, pos)
        path[k] = pos
    line.path = path
    return line


def _line_parts(kind: str, coords: Any) -> tuple[list[Any], str | None]:
    """The lines of an edge's coordinates, or why they are not lines of points."""
    depth, x = 0, coords
    while isinstance(x, list) and x:
        depth, x = depth + 1, x[0]
    if kind == "LineString" and depth == 3:
        return [], "a LineString's coordinates nested one level too deep, as a MultiLineString's"
    if kind == "MultiLineString" and depth == 2:
        return [], "a MultiLineString's coordinates nested one level too shallow, as a LineString's"
    parts = [coords] if kind == "LineString" else coords
    lines = all(isinstance(part, list) for part in parts)
    if depth != (2 if kind == "LineString" else 3) or not lines:
        return [], f"a {kind} needs coordinates {_SHAPES[kind]}, got {_show(coords)}"
    return parts, None


def _show(value: Any) -> str:
    """A coordinate value as written in the file, cut short."""
    try:
        return clip_text(json.dumps(value, allow_nan=True), 80)
    except (TypeError, ValueError):
        return clip_text(repr(value), 80)


def _edge_meta(
    geometry: Mapping[str, Any], props: Mapping[str, Any], feature: int
) -> dict[str, Any]:
    """An edge's metadata: its Nav2 properties, its feature, and its geometry type where an
    export cannot tell it (a LineString, or no coordinates)."""
    meta: dict[str, Any] = {"nav2": dict(props), "nav2_feature": feature}
    written = geometry.get("coordinates") is not None
    if geometry["type"] != "MultiLineString" or not written:
        meta["nav2_geometry"] = geometry["type"] if written else None
    return meta


def map_from_geojson(
    data: Any,
    *,
    source: str | None = None,
    base_dir: str | Path | None = None,
    regions: Iterable[Region] = (),
    images_root: str | Path | None = None,
) -> TopologicalMap:
    """A directed :class:`TopologicalMap` from a Nav2 route graph (and extra ``regions``)."""
    graph = parse_geojson(data, source=source, base_dir=base_dir, images_root=images_root)
    regions = list(regions)
    own = {r.id for r in graph.regions}
    twice = [r.id for r in regions if r.id in own]
    if twice:
        raise MapError(
            [f"region {rid!r} is both in the map and in the regions file" for rid in twice], source
        )
    tmap = TopologicalMap(
        graph.places,
        graph.edges,
        [*graph.regions, *regions],
        names=graph.names,
        source=source,
        directed=True,
        place_meta=graph.place_meta,
    )
    tmap.warnings[:0] = graph.warnings
    return tmap


def regions_from_geojson(
    data: Any,
    *,
    source: str | None = None,
    base_dir: str | Path | None = None,
    images_root: str | Path | None = None,
) -> list[Region]:
    """The regions of a GeoJSON FeatureCollection of ``Polygon`` features (a regions file)."""
    features = _features(data, source)
    problems = []
    regions = []
    for i, feature in enumerate(features):
        geometry, props, problem = _parts(feature)
        if not problem and (geometry is None or geometry.get("type") != "Polygon"):
            problem = "a regions file holds only Polygon features"
        if not problem:
            region, problem = _region(geometry, props, base_dir, images_root)
        if problem:
            problems.append(f"{_where(i, 'region', props or {}, key='region')}: {problem}")
        else:
            assert region is not None  # _region gives a region or a problem
            regions.append(region)
    if problems:
        raise MapError(problems, source)
    return regions


# -- writing --------------------------------------------------------------------------------


def map_to_geojson(tmap: TopologicalMap, *, base_dir: str | Path | None = None) -> dict[str, Any]:
    """The map as a Nav2 route graph; loading it gives the same map back.

    Nodes keep the Nav2 id they were read with; other places take the integer their id
    spells, or the next free one, and carry their place id in ``properties.place``. Every
    direction of an edge is one feature: a two-way edge becomes two, the second along the
    reversed polyline. An edge read from a Nav2 graph keeps its id (repeated or not) and
    properties; a second edge between two nodes is written as read (virtual places are
    not written). An edge whose length is not its polyline's writes ``length``. Regions are
    ``Polygon`` features; image paths are written relative to ``base_dir``.
    """
    node_ids = _node_ids(tmap)
    features = [_node_feature(tmap, p, nid) for p, nid in node_ids.items()]
    edges = nav2_edges(tmap)
    for edge, eid in zip(edges, _edge_ids(edges, node_ids), strict=True):
        props = dict(edge.props)
        props.update({"id": eid, "startid": node_ids[edge.u], "endid": node_ids[edge.v]})
        if edge.length is not None:
            props["length"] = edge.length
        else:
            props.pop("length", None)
        geometry = _edge_geometry(edge.meta, edge.path)
        features.append({"type": "Feature", "geometry": geometry, "properties": props})
    for rid, region in tmap.regions.items():
        features.append(_region_feature(rid, region, base_dir))
    return {
        "type": "FeatureCollection",
        "name": DEFAULT_NAME,
        "crs": DEFAULT_CRS,
        "features": features,
    }


@dataclass(frozen=True)
class Nav2Edge:
    """One edge feature of a map written as a Nav2 route graph (:func:`nav2_edges`)."""

    u: Place
    v: Place
    path: list[list[float]]
    """Its polyline from ``u`` to ``v`` (through a virtual place, if one split it)."""
    meta: Mapping[str, Any]
    """Its edge metadata (``nav2``: the properties it was read with)."""
    id: Any
    """Its ``id`` attribute (None for the way back of a two-way edge)."""
    length: float | None
    """Its length where that is not its polyline's (a set length), else None."""

    @property
    def props(self) -> Mapping[str, Any]:
        """The Nav2 properties it was read with, or ``{}``."""
        props = self.meta.get("nav2")
        return props if isinstance(props, Mapping) else {}

    @property
    def nav2_id(self) -> int | None:
        """The Nav2 id it was read with (kept as it is, even if another edge has it), or None."""
        eid = self.props.get("id")
        return eid if _is_id(eid) and eid == self.id else None


def nav2_edges(tmap: TopologicalMap) -> list[Nav2Edge]:
    """The map's edges as the features of a Nav2 route graph, in the map's order: a two-way
    edge twice (the second reversed), a split edge once (its virtual place left out), and an
    edge read together with a second along the same line twice."""
    out = []
    for u, v, length in tmap.edges():
        if is_virtual(tmap, u):
            continue  # the second half of a split edge: written with its first half
        attrs = tmap.edge_attrs(u, v)
        given = attrs["path"] or (tmap.position(u), tmap.position(v))
        path = [list(map(float, xy)) for xy in given]
        if is_virtual(tmap, v):
            rest = _second_half(tmap, v, path, length)
            if rest is None:
                continue  # its second half is gone (blocked): there is no edge to write
            v, path, length = rest
        meta = attrs["meta"]
        natural = _path_length(path)
        own = None if abs(length - natural) <= 1e-9 or meta.get("nav2_zero_length") else length
        out.append(Nav2Edge(u, v, path, meta, attrs["id"], own))
        for also in meta.get("nav2_also") or ():
            props = also.get("nav2") or {}
            out.append(Nav2Edge(u, v, path, also, props.get("id"), own))
        if not attrs["oneway"]:
            out.append(Nav2Edge(v, u, path[::-1], {}, None, own))
    return out


def _inserted(tmap: TopologicalMap, place: Place) -> bool:
    """Whether ``place`` is a virtual place whose point was added to its edge's polyline."""
    return is_virtual(tmap, place) and bool(tmap.place_meta(place)[VIRTUAL].get("inserted"))


def _second_half(
    tmap: TopologicalMap, mid: Place, path: list[list[float]], length: float
) -> tuple[Place, list[list[float]], float] | None:
    """``(end node, whole polyline, whole length)`` of the edge split at virtual place ``mid``."""
    after = tmap.successors(mid)
    if len(after) != 1:
        return None
    end = after[0]
    rest = tmap.edge_attrs(mid, end)["path"] or (tmap.position(mid), tmap.position(end))
    whole = path + [list(map(float, xy)) for xy in rest[1:]]
    if _inserted(tmap, mid):
        del whole[len(path) - 1]  # the midpoint, added when the edge was split
    return end, whole, length + tmap.length(mid, end)


def _edge_ids(edges: list[Nav2Edge], node_ids: Mapping[Place, int]) -> list[int]:
    """An id per edge feature: the Nav2 id an edge was read with, as it is; for the others
    their own integer id if no node or other edge has it, else the next free integer."""
    kept = [edge.nav2_id for edge in edges]
    taken = set(node_ids.values()) | {eid for eid in kept if eid is not None}
    counts: dict[Any, int] = {}
    for edge, nav2_id in zip(edges, kept, strict=True):
        if nav2_id is None:
            counts[edge.id] = counts.get(edge.id, 0) + 1
    next_id = max(taken, default=-1) + 1
    out = []
    for edge, nav2_id in zip(edges, kept, strict=True):
        eid = edge.id if nav2_id is None else nav2_id
        if nav2_id is None and (not _is_id(eid) or counts[eid] > 1 or eid in taken):
            while next_id in taken or next_id in counts:
                next_id += 1
            eid = next_id
        taken.add(eid)
        out.append(eid)
    return out


def _node_feature(tmap: TopologicalMap, place: Place, nid: int) -> dict[str, Any]:
    """A place as a ``Point`` feature: its Nav2 properties (or ``frame: map``), id and name."""
    own = _nav2_props(tmap, place)
    props: dict[str, Any] = dict(own) if own else {"frame": "map"}
    props["id"] = nid
    if "place" in props or str(nid) != str(place):
        props["place"] = str(place)
    name = tmap.name(place)
    if name is not None:
        props["name"] = name
    elif isinstance(props.get("name"), str):
        del props["name"]
    x, y = tmap.position(place)
    geometry = {"type": "Point", "coordinates": [x, y]}
    return {"type": "Feature", "geometry": geometry, "properties": props}


@dataclass(frozen=True)
class Nav2Counts:
    """What ``cors check`` says of a Nav2 route graph (:func:`graph_counts`)."""

    nodes: int
    edges: int
    oneway: int
    """Edges with no edge back (from their end node to their start node)."""
    regions: int


def graph_counts(tmap: TopologicalMap) -> Nav2Counts | None:
    """The nodes, edges (as Nav2 counts them: one per feature), one-way edges and regions of
    a map read from a Nav2 route graph; None for a map read from elsewhere."""
    nodes = [p for p in tmap.places if not is_virtual(tmap, p)]
    if not nodes or not all(_nav2_props(tmap, p) for p in nodes):
        return None
    edges = nav2_edges(tmap)
    pairs = {(e.u, e.v) for e in edges}
    oneway = sum(1 for e in edges if (e.v, e.u) not in pairs)
    return Nav2Counts(len(nodes), len(edges), oneway, len(tmap.region_ids))


# -- routes ---------------------------------------------------------------------------------


@dataclass(frozen=True)
class Nav2Route:
    """A route as Nav2 names it (:func:`nav2_route`): its places without virtual ones, and
    per place its node id, per edge its edge id and the feature it was read from."""

    places: tuple[Place, ...]
    nodes: tuple[Any, ...]
    """Nav2 node ids, in order (the place id for a place that has none)."""
    edges: tuple[Any, ...]
    """Nav2 edge ids, in order (None for an edge that has none); an id two features share
    is told apart by :attr:`features`."""
    features: tuple[int | None, ...]
    """The index in the graph file's ``features`` of each edge, or None."""


def nav2_route(tmap: TopologicalMap, places: Sequence[Place]) -> Nav2Route:
    """The route through ``places`` as Nav2 names it: a virtual place inside the route (where
    a second edge between two nodes was split) is left out, and the two halves of its edge
    are one edge."""
    shown, edges, features = list(places[:1]), [], []
    for k, (u, v) in enumerate(pairwise(places)):
        inside = 0 < k + 1 < len(places) - 1
        if not (inside and is_virtual(tmap, v)):
            shown.append(v)
        if k > 0 and is_virtual(tmap, u):
            continue  # the second half of the edge named at its first half
        attrs = tmap.edge_attrs(u, v)
        edges.append(attrs["id"])
        feature = attrs["meta"].get("nav2_feature")
        features.append(feature if isinstance(feature, int) else None)
    nodes = tuple(_nav2_props(tmap, p).get("id", str(p)) for p in shown)
    return Nav2Route(tuple(shown), nodes, tuple(edges), tuple(features))


def route_feature(
    tmap: TopologicalMap, places: Sequence[Place] | None, properties: Mapping[str, Any]
) -> dict[str, Any]:
    """A route as a GeoJSON ``Feature``: a ``LineString`` along its edges' polylines.

    Its properties are ``places`` (CoRS place ids), ``nodes`` (Nav2 node ids, the place id
    where a place has none), ``edges`` (Nav2 edge ids where known), ``edge_features`` (the
    index of each edge's feature in the graph file, which tells apart edges that share an
    id), all as :func:`nav2_route` names them, and ``properties``. With no route
    (``places`` None) the geometry is null.
    """
    props: dict[str, Any] = {}
    geometry: dict[str, Any] | None = None
    if places is not None:
        coords: list[list[float]] = [list(tmap.position(places[0]))]
        for k, (u, v) in enumerate(pairwise(places)):
            path = tmap.edge_attrs(u, v)["path"]
            if path is None:
                path = [tmap.position(u), tmap.position(v)]
            elif tuple(path[0]) != tuple(tmap.position(u)):
                path = path[::-1]  # a two-way edge driven against the way it is written
            coords.extend(list(map(float, xy)) for xy in list(path)[1:])
            if 0 < k + 1 < len(places) - 1 and _inserted(tmap, v):
                coords.pop()  # a virtual place's point, not one of the polyline's own
        geometry = {"type": "LineString", "coordinates": coords if len(coords) > 1 else coords * 2}
        named = nav2_route(tmap, places)
        props["places"] = [str(p) for p in named.places]
        props["nodes"] = list(named.nodes)
        props["edges"] = list(named.edges)
        props["edge_features"] = list(named.features)
    props.update(properties)
    return {"type": "Feature", "geometry": geometry, "properties": props}


# -- helpers --------------------------------------------------------------------------------


def _features(data: Any, source: str | None) -> list[Any]:
    if not is_geojson(data):
        raise MapError(
            'a Nav2 route graph is a GeoJSON object with "type": "FeatureCollection"', source
        )
    features = data.get("features")
    if not isinstance(features, list):
        raise MapError("'features' must be a list of GeoJSON features", source)
    return features


def _parts(feature: Any) -> tuple[Any, Any, str | None]:
    if not isinstance(feature, Mapping) or feature.get("type") != "Feature":
        return None, None, 'must be a GeoJSON object with "type": "Feature"'
    geometry = feature.get("geometry")
    props = feature.get("properties")
    if props is None:
        props = {}
    if not isinstance(props, Mapping):
        return None, None, f"'properties' must be an object, got {props!r}"
    if geometry is not None and not isinstance(geometry, Mapping):
        return None, props, f"'geometry' must be an object, got {geometry!r}"
    if geometry is None:
        return None, props, "has no geometry"
    return geometry, props, None


def _where(i: int, what: str, props: Mapping[str, Any], key: str = "id") -> str:
    """``feature 7 (edge id 12)``, ``feature 14 (region 'wet')``: index and id."""
    if key not in props:
        return f"feature {i} ({what})"
    return f"feature {i} ({what}{' id' if key == 'id' else ''} {props[key]!r})"


def _is_id(x: object) -> TypeGuard[int]:
    return isinstance(x, int) and not isinstance(x, bool) and x >= 0


def _point(xy: object) -> tuple[float, float] | None:
    """Two finite numbers ``[x, y]`` (a region's corner), or None."""
    if not isinstance(xy, (list, tuple)) or len(xy) != 2:
        return None
    if any(
        isinstance(c, bool) or not isinstance(c, numbers.Real) or not math.isfinite(c) for c in xy
    ):
        return None
    return float(xy[0]), float(xy[1])


def _position(xy: object) -> tuple[tuple[float, float] | None, bool]:
    """A node's or polyline's point ``[x, y]`` or ``[x, y, height]`` (Nav2 reads x and y
    alone), and whether it had a height; ``(None, False)`` if it is not one."""
    if isinstance(xy, (list, tuple)) and len(xy) == 3:
        pt = _point(xy[:2])
        height = xy[2]
        if pt is None or isinstance(height, bool) or not isinstance(height, numbers.Real):
            return None, False
        return (pt, True) if math.isfinite(height) else (None, False)
    return _point(xy), False


def _edge_geometry(meta: Any, path: list[list[float]]) -> dict[str, Any]:
    """The geometry of an edge feature: its type as read, its polyline (none if read without)."""
    kind = (
        meta.get("nav2_geometry", "MultiLineString")
        if isinstance(meta, Mapping)
        else "MultiLineString"
    )
    if kind is None and len(path) == 2:
        return {"type": "MultiLineString"}
    if kind == "LineString":
        return {"type": "LineString", "coordinates": path}
    return {"type": "MultiLineString", "coordinates": [path]}


def _region(
    geometry: Mapping[str, Any],
    props: Mapping[str, Any],
    base_dir: str | Path | None,
    images_root: str | Path | None = None,
) -> tuple[Region | None, str | None]:
    rid = props.get("region")
    if rid is None:
        return None, "a Polygon needs a 'region' id in its properties"
    bad = region_id_problem(rid)
    if bad:
        return None, bad
    rings = geometry.get("coordinates")
    if not isinstance(rings, list) or not rings or not all(isinstance(r, list) for r in rings):
        return None, "a Polygon needs coordinates [[[x, y], ...], ...] (its rings)"
    points = []
    for ring in rings:
        pts = []
        for xy in ring:
            pt = _point(xy)
            if pt is None:
                return None, f"coordinates must be finite numbers [x, y], got {xy!r}"
            pts.append(pt)
        if len(pts) < 4 or pts[0] != pts[-1]:
            return None, "a Polygon ring needs at least four points, the last equal to the first"
        points.append(pts)
    text = props.get("text")
    if text is not None and not isinstance(text, str):
        return None, f"'text' must be a string, got {text!r}"
    images = props.get("images", [])
    if not isinstance(images, list) or not all(isinstance(x, str) for x in images):
        return None, f"'images' must be a list of paths, got {images!r}"
    resolved = []
    # images stay inside the graph file's folder (or images_root) and are PNG/JPEG by bytes
    root = (
        images_root
        if images_root is not None
        else (base_dir if base_dir is not None else Path.cwd())
    )
    for image in images:
        image_path, bad = resolve_image(image, root, base_dir)
        if bad:
            return None, bad
        resolved.append(str(image_path))
    meta = {k: v for k, v in props.items() if k not in ("region", "text", "images")}
    shape = Polygon(points[0], points[1:])
    bad = polygon_problem(shape)
    if bad:
        return None, bad
    return Region(rid, shape, text, tuple(resolved), meta), None


def _region_feature(rid: str, region: Region, base_dir: str | Path | None) -> dict[str, Any]:
    shape = region.shape
    rings = [shape.exterior, *shape.interiors]
    props: dict[str, Any] = {"region": rid}
    if region.text is not None:
        props["text"] = region.text
    if region.images:
        props["images"] = [
            os.path.relpath(image, base_dir)
            if base_dir is not None and os.path.isabs(image)
            else image
            for image in region.images
        ]
    props.update(region.meta)
    return {
        "type": "Feature",
        "geometry": {
            "type": "Polygon",
            "coordinates": [[[x, y] for x, y in ring.coords] for ring in rings],
        },
        "properties": props,
    }


def _nav2_props(tmap: TopologicalMap, place: Place) -> Mapping[str, Any]:
    meta = tmap.place_meta(place) or {}
    props = meta.get("nav2") if isinstance(meta, Mapping) else None
    return props if isinstance(props, Mapping) else {}


def _node_ids(tmap: TopologicalMap) -> dict[Place, int]:
    """A Nav2 node id for every place but the virtual ones: its own, the integer its id
    spells, or a free one."""
    places = [p for p in tmap.places if not is_virtual(tmap, p)]
    ids: dict[Place, int] = {}
    taken: set[int] = set()
    for p in places:
        nid = _nav2_props(tmap, p).get("id")
        if _is_id(nid) and nid not in taken:
            ids[p] = nid
            taken.add(nid)
    for p in places:
        if (
            p not in ids
            and str(p).isdigit()
            and str(int(str(p))) == str(p)
            and int(str(p)) not in taken
        ):
            ids[p] = int(str(p))
            taken.add(ids[p])
    free = 0
    for p in places:
        if p not in ids:
            while free in taken:
                free += 1
            ids[p] = free
            taken.add(free)
    return {p: ids[p] for p in places}


def _path_length(path: Sequence[Sequence[float]]) -> float:
    return math.fsum(math.dist(a, b) for a, b in pairwise(path))
