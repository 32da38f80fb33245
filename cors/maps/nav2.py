"""Nav2 Route Server route graphs (GeoJSON) in and out, and routes as GeoJSON features.

A Nav2 route graph is a GeoJSON ``FeatureCollection`` (see ``nav2_route/graphs/`` in
ros-navigation/navigation2): ``Point`` features are nodes with an integer
``properties.id``; ``MultiLineString`` (or ``LineString``) features are edges with
``properties.id``, ``startid`` and ``endid``, one feature per direction, so an edge is
one-way unless a second feature runs back. CoRS adds ``Polygon`` features with a
``region`` id for its regions. The format and every choice made here are documented in
``docs/map-format.md`` ("Nav2 route graphs").
"""

from __future__ import annotations

import math
import numbers
import os
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from shapely.geometry import Polygon

from cors.core.cost import QUANTUM
from cors.errors import MapError
from cors.maps.geometry import polygon_problem
from cors.maps.images import resolve_image
from cors.maps.topological import Place, Region, TopologicalMap, region_id_problem

END_TOLERANCE = 1e-3
"""How far (metres) a polyline's ends may be from its nodes; within it they are snapped."""

DEFAULT_NAME = "graph"
DEFAULT_CRS = {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::3857"}}
"""What the Nav2 sample graphs carry; coordinates are metres in the map frame regardless."""

EDGE_TYPES = ("MultiLineString", "LineString")


def is_geojson(data: Any) -> bool:
    """Whether parsed data is a GeoJSON FeatureCollection (and so a Nav2 route graph)."""
    return isinstance(data, Mapping) and data.get("type") == "FeatureCollection"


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
    (a straight line when the geometry has no coordinates) and keeps its ``properties``
    as edge metadata. A self-loop is dropped with a warning.
    """
    reader = _GraphReader(base_dir, images_root)
    for i, feature in enumerate(_features(data, source)):
        reader.feature(i, feature)
    reader.edges()
    if reader.problems:
        raise MapError(reader.problems, source)
    return reader.out


class _GraphReader:
    """Reads a route graph's features into a :class:`Nav2Graph`: nodes and regions as they
    come, edges once every node is known; every problem is kept, one line each."""

    def __init__(self, base_dir: str | Path | None, images_root: str | Path | None):
        self.base_dir, self.images_root = base_dir, images_root
        self.out = Nav2Graph()
        self.problems: list[str] = []
        self.by_node_id: dict[int, tuple[Place, int]] = {}  # node id -> (place, feature)
        self.seen_places: dict[Place, int] = {}  # place -> feature
        self.reported: set[int] = set()  # node ids of nodes already reported as bad
        self.edge_features: list[tuple[int, Mapping[str, Any], Mapping[str, Any]]] = []
        self.edge_ids: dict[int, int] = {}  # edge id -> feature
        self.arcs: dict[tuple[int, int], int] = {}  # (startid, endid) -> feature

    def feature(self, i: int, feature: Any) -> None:
        """Read feature ``i``: a node or a region now, an edge later (:meth:`edges`)."""
        geometry, props, problem = _parts(feature)
        if problem:
            self.problems.append(f"feature {i}: {problem}")
            return
        kind = geometry.get("type") if geometry is not None else None
        if kind == "Point":
            self.node(i, geometry, props)
        elif kind in EDGE_TYPES:
            self.edge_features.append((i, geometry, props))
        elif kind == "Polygon":
            region, problem = _region(geometry, props, self.base_dir, self.images_root)
            if problem:
                self.problems.append(f"{_where(i, 'region', props, key='region')}: {problem}")
            else:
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
        if nid in self.by_node_id:
            first = self.by_node_id[nid][1]
            self.problems.append(f"{where}: duplicate node id {nid} (first in feature {first})")
            return
        self.reported.add(nid)
        pid = props.get("place", str(nid))
        if not isinstance(pid, str) or not pid:
            self.problems.append(f"{where}: 'place' must be a non-empty string, got {pid!r}")
            return
        if pid in self.seen_places:
            first = self.seen_places[pid]
            self.problems.append(f"{where}: duplicate place id {pid!r} (first in feature {first})")
            return
        xy = _point(geometry.get("coordinates"))
        if xy is None:
            self.problems.append(
                f"{where}: coordinates must be two finite numbers [x, y], "
                f"got {geometry.get('coordinates')!r}"
            )
            return
        self.reported.discard(nid)
        self.by_node_id[nid] = (pid, i)
        self.seen_places[pid] = i
        self.out.places[pid] = xy
        if isinstance(props.get("name"), str):
            self.out.names[pid] = props["name"]
        self.out.place_meta[pid] = {"nav2": dict(props)}

    def edges(self) -> None:
        """Read the edge features, now that every node is known."""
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
            first = self.edge_ids[eid]
            self.problems.append(f"{where}: duplicate edge id {eid} (first in feature {first})")
            return
        self.edge_ids[eid] = i
        ends = self.ends(where, props)
        if ends is None:
            return
        start, end = ends
        if start == end:
            self.out.warnings.append(
                f"{where}: self-loop at node {start} dropped (a route never returns to a place)"
            )
            return
        u, v = self.by_node_id[start][0], self.by_node_id[end][0]
        path, problem = _polyline(geometry, self.out.places[u], self.out.places[v], start, end)
        if problem:
            self.problems.append(f"{where}: {problem}")
            return
        if (start, end) in self.arcs:
            first = self.arcs[start, end]
            self.problems.append(
                f"{where}: a second edge from node {start} to node {end} "
                f"(the first is feature {first})"
            )
            return
        chord = (self.out.places[u], self.out.places[v])
        if _path_length(path or chord) < QUANTUM and "length" not in props:
            self.problems.append(
                f"{where}: the edge has zero length "
                f"(nodes {start} and {end} are at the same position)"
            )
            return
        self.arcs[start, end] = i
        attrs, problem = _edge_attrs(eid, geometry, props, path)
        if problem:
            self.problems.append(f"{where}: {problem}")
            return
        self.out.edges.append([u, v, attrs])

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


def _edge_attrs(
    eid: int, geometry: Mapping[str, Any], props: Mapping[str, Any], path: list[Any] | None
) -> tuple[dict[str, Any], str | None]:
    """An edge's attrs for :class:`TopologicalMap` (its id, metadata, polyline, set length),
    or why its ``length`` is bad."""
    attrs: dict[str, Any] = {"oneway": True, "id": eid, "meta": _edge_meta(geometry, props)}
    if path is not None:
        attrs["path"] = path
    if "length" in props:
        length = props["length"]
        not_number = isinstance(length, bool) or not isinstance(length, numbers.Real)
        if not_number or not math.isfinite(length):
            return attrs, f"'length' must be a finite number, got {length!r}"
        if length < QUANTUM:
            return attrs, f"'length' must be positive (at least {QUANTUM:g} m), got {length!r}"
        attrs["length"] = float(length)
    return attrs, None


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
        raise MapError([f"region {rid!r} is both in the map and in the regions file" for rid in twice], source)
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
            regions.append(region)
    if problems:
        raise MapError(problems, source)
    return regions


def map_to_geojson(tmap: TopologicalMap, *, base_dir: str | Path | None = None) -> dict[str, Any]:
    """The map as a Nav2 route graph; loading it gives the same map back.

    Nodes keep the Nav2 id they were read with; other places take the integer their id
    spells, or the next free one, and carry their place id in ``properties.place``. Every
    direction of an edge is one feature: a two-way edge becomes two, the second along the
    reversed polyline. An edge whose length is not its polyline's writes ``length``.
    Regions are ``Polygon`` features; image paths are written relative to ``base_dir``.
    """
    node_ids = _node_ids(tmap)
    features: list[dict[str, Any]] = []
    for p in tmap.places:
        own = _nav2_props(tmap, p)
        props = dict(own) if own else {"frame": "map"}
        props["id"] = node_ids[p]
        if "place" in props or str(node_ids[p]) != str(p):
            props["place"] = str(p)
        name = tmap.name(p)
        if name is not None:
            props["name"] = name
        elif isinstance(props.get("name"), str):
            del props["name"]
        x, y = tmap.position(p)
        features.append({"type": "Feature", "geometry": {"type": "Point", "coordinates": [x, y]}, "properties": props})

    edges = []
    for u, v, *_ in tmap.edges():
        attrs = tmap.edge_attrs(u, v)
        path = [list(map(float, xy)) for xy in attrs.get("path") or (tmap.position(u), tmap.position(v))]
        edges.append((u, v, attrs, path))
        if not attrs.get("oneway"):
            edges.append((v, u, {}, path[::-1]))
    taken = set(node_ids.values())
    wanted = [a.get("id") for _, _, a, _ in edges]
    counts: dict[Any, int] = {}
    for eid in wanted:
        counts[eid] = counts.get(eid, 0) + 1
    next_id = max(taken, default=-1) + 1
    for (u, v, attrs, path), eid in zip(edges, wanted):
        if not _is_id(eid) or counts[eid] > 1 or eid in taken:
            while next_id in taken or next_id in counts:
                next_id += 1
            eid = next_id
        taken.add(eid)
        meta = attrs.get("meta") or {}
        props = dict(meta.get("nav2") or {}) if isinstance(meta, Mapping) else {}
        props.update({"id": eid, "startid": node_ids[u], "endid": node_ids[v]})
        length = tmap.length(u, v)
        if abs(length - _path_length(path)) > 1e-9:
            props["length"] = length
        else:
            props.pop("length", None)
        geometry = _edge_geometry(meta, path)
        features.append({"type": "Feature", "geometry": geometry, "properties": props})

    for rid, region in tmap.regions.items():
        features.append(_region_feature(rid, region, base_dir))
    return {"type": "FeatureCollection", "name": DEFAULT_NAME, "crs": DEFAULT_CRS, "features": features}


def route_feature(tmap: TopologicalMap, places: Sequence[Place] | None, properties: Mapping[str, Any]) -> dict[str, Any]:
    """A route as a GeoJSON ``Feature``: a ``LineString`` along its edges' polylines.

    Its properties are ``places`` (CoRS place ids), ``nodes`` (Nav2 node ids, the place
    id where a place has none), ``edges`` (Nav2 edge ids where known), and ``properties``.
    With no route (``places`` None) the geometry is null.
    """
    props: dict[str, Any] = {}
    geometry: dict[str, Any] | None = None
    if places is not None:
        coords: list[list[float]] = [list(tmap.position(places[0]))]
        edge_ids = []
        for u, v in zip(places, places[1:]):
            attrs = tmap.edge_attrs(u, v)
            path = attrs.get("path")
            if path is None:
                path = (tmap.position(u), tmap.position(v))
            elif tuple(path[0]) != tuple(tmap.position(u)):
                path = path[::-1]  # a two-way edge driven against the way it is written
            coords.extend(list(map(float, xy)) for xy in list(path)[1:])
            edge_ids.append(attrs.get("id"))
        geometry = {"type": "LineString", "coordinates": coords if len(coords) > 1 else coords * 2}
        props["places"] = [str(p) for p in places]
        props["nodes"] = [_nav2_props(tmap, p).get("id", str(p)) for p in places]
        props["edges"] = edge_ids
    props.update(properties)
    return {"type": "Feature", "geometry": geometry, "properties": props}


# -- helpers ------------------------------------------------------------------------------


def _features(data: Any, source: str | None) -> list[Any]:
    if not is_geojson(data):
        raise MapError("a Nav2 route graph is a GeoJSON object with \"type\": \"FeatureCollection\"", source)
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


def _is_id(x: object) -> bool:
    return isinstance(x, int) and not isinstance(x, bool) and x >= 0


def _point(xy: object) -> tuple[float, float] | None:
    if not isinstance(xy, (list, tuple)) or len(xy) != 2:
        return None
    if any(isinstance(c, bool) or not isinstance(c, numbers.Real) or not math.isfinite(c) for c in xy):
        return None
    return float(xy[0]), float(xy[1])


def _polyline(
    geometry: Mapping[str, Any],
    p: tuple[float, float],
    q: tuple[float, float],
    start: int,
    end: int,
) -> tuple[list[tuple[float, float]] | None, str | None]:
    """The edge's polyline from ``p`` to ``q`` (ends snapped to them), or why it is bad."""
    coords = geometry.get("coordinates")
    if coords is None:
        return None, None  # Nav2 allows an edge without coordinates: a straight line
    parts = coords if geometry["type"] == "MultiLineString" else [coords]
    if not isinstance(parts, list) or not parts or not all(isinstance(part, list) for part in parts):
        return None, f"a {geometry['type']} needs coordinates [[x, y], ...]" + (
            " inside a list of lines" if geometry["type"] == "MultiLineString" else ""
        )
    path: list[tuple[float, float]] = []
    for k, part in enumerate(parts):
        points = []
        for xy in part:
            pt = _point(xy)
            if pt is None:
                return None, f"coordinates must be finite numbers [x, y], got {xy!r}"
            points.append(pt)
        if len(points) < 2:
            return None, f"line {k} has fewer than two points"
        if path and math.dist(path[-1], points[0]) > END_TOLERANCE:
            return None, f"line {k} does not start where line {k - 1} ends ({list(path[-1])} vs {list(points[0])})"
        path.extend(points[1:] if path else points)
    for pos, at, nid, role in ((p, path[0], start, "starts"), (q, path[-1], end, "ends")):
        if math.dist(pos, at) > END_TOLERANCE:
            return None, (
                f"the polyline {role} at {list(at)} but node {nid} is at {list(pos)} "
                f"({math.dist(pos, at):.3g} m apart; at most {END_TOLERANCE:g} m is allowed)"
            )
    path[0], path[-1] = p, q
    return path, None


def _edge_meta(geometry: Mapping[str, Any], props: Mapping[str, Any]) -> dict[str, Any]:
    meta: dict[str, Any] = {"nav2": dict(props)}
    if geometry["type"] != "MultiLineString" or geometry.get("coordinates") is None:
        meta["nav2_geometry"] = geometry["type"] if geometry.get("coordinates") is not None else None
    return meta


def _edge_geometry(meta: Any, path: list[list[float]]) -> dict[str, Any]:
    kind = meta.get("nav2_geometry", "MultiLineString") if isinstance(meta, Mapping) else "MultiLineString"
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
    root = images_root if images_root is not None else (base_dir if base_dir is not None else Path.cwd())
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
            os.path.relpath(image, base_dir) if base_dir is not None and os.path.isabs(image) else image
            for image in region.images
        ]
    props.update(region.meta)
    return {
        "type": "Feature",
        "geometry": {"type": "Polygon", "coordinates": [[[x, y] for x, y in ring.coords] for ring in rings]},
        "properties": props,
    }


def _nav2_props(tmap: TopologicalMap, place: Place) -> Mapping[str, Any]:
    meta = tmap.place_meta(place) or {}
    props = meta.get("nav2") if isinstance(meta, Mapping) else None
    return props if isinstance(props, Mapping) else {}


def _node_ids(tmap: TopologicalMap) -> dict[Place, int]:
    """A Nav2 node id for every place: its own, the integer its id spells, or a free one."""
    ids: dict[Place, int] = {}
    taken: set[int] = set()
    for p in tmap.places:
        nid = _nav2_props(tmap, p).get("id")
        if _is_id(nid) and nid not in taken:
            ids[p] = nid
            taken.add(nid)
    for p in tmap.places:
        if p not in ids and str(p).isdigit() and str(int(str(p))) == str(p) and int(str(p)) not in taken:
            ids[p] = int(str(p))
            taken.add(ids[p])
    free = 0
    for p in tmap.places:
        if p not in ids:
            while free in taken:
                free += 1
            ids[p] = free
            taken.add(free)
    return {p: ids[p] for p in tmap.places}


def _path_length(path: Sequence[Sequence[float]]) -> float:
    return math.fsum(math.dist(a, b) for a, b in zip(path, path[1:]))
