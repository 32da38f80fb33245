"""Hypothesis strategies for small random maps and rankings, shared by the property tests."""

from __future__ import annotations

from hypothesis import strategies as st

from cors.core.ranking import LEN, Ranking
from cors.maps.geometry import rect
from cors.maps.topological import Region, TopologicalMap


@st.composite
def maps_and_edges(
    draw, max_places: int = 7, max_regions: int = 3, grid: bool = False, directed: bool = False
):
    """A random map of up to ``max_places`` places with random rectangular regions, and the
    edge list it was built from (for oracles that must not read the map's own structures).

    With ``grid`` the places sit on integer coordinates, so that many routes tie exactly in
    length and in length inside regions (the hard case for exact comparison). With
    ``directed`` edges are one-way at random (both directions may have their own one-way
    edge) and some edges follow a bent polyline ``path``.
    """
    # hundredths of a metre: places are never closer than 1 cm (a length below QUANTUM is invalid)
    coord = st.integers(0, 6) if grid else st.integers(0, 1000).map(lambda i: i / 100)
    points = draw(
        st.lists(
            st.tuples(coord.map(float), coord.map(float)),
            min_size=2,
            max_size=max_places,
            unique=True,
        )
    )
    n = len(points)
    places = {f"p{i}": p for i, p in enumerate(points)}
    pairs = [(i, j) for i in range(n) for j in range(i + 1, n)]
    chosen = draw(st.lists(st.sampled_from(pairs), unique=True, max_size=len(pairs)))
    edges: list[tuple] = []
    for i, j in chosen:
        if directed and draw(st.booleans()):
            i, j = j, i
        attrs: dict = {}
        if directed:
            if draw(st.booleans()):
                attrs["oneway"] = True
            if draw(st.integers(0, 3)) == 0:
                bend = (draw(coord.map(float)), draw(coord.map(float)))
                if bend not in (points[i], points[j]):
                    attrs["path"] = [list(points[i]), list(bend), list(points[j])]
        if draw(st.booleans()) and not grid:
            # a set length at least the distance: a path that bends
            base = ((points[i][0] - points[j][0]) ** 2 + (points[i][1] - points[j][1]) ** 2) ** 0.5
            edge: tuple = (f"p{i}", f"p{j}", base * draw(st.floats(1.0, 2.0)))
        else:
            edge = (f"p{i}", f"p{j}")
        edges.append((*edge, attrs) if attrs else edge)
        if attrs.get("oneway") and draw(st.booleans()):
            edges.append((f"p{j}", f"p{i}", {"oneway": True}))  # its own way back
    k = draw(st.integers(0, max_regions))
    regions = []
    for r in range(k):
        x0, y0 = draw(coord), draw(coord)
        w, h = draw(st.integers(1, 4)), draw(st.integers(1, 4))
        regions.append(Region(f"r{r}", rect(x0, y0, x0 + w, y0 + h)))
    return TopologicalMap(places, edges, regions), edges


def small_maps(**kwargs):
    """Like :func:`maps_and_edges`, the map alone."""
    return maps_and_edges(**kwargs).map(lambda pair: pair[0])


@st.composite
def rankings_for(draw, region_ids):
    """A random ranking (with ties) over ``region_ids`` and ``len``."""
    items = list(region_ids) + [LEN]
    order = draw(st.permutations(items))
    groups: list[list[str]] = []
    for item in order:
        tie = item != LEN and groups and LEN not in groups[-1] and draw(st.booleans())
        if tie:
            groups[-1].append(item)
        else:
            groups.append([item])
    return Ranking(tuple(tuple(g) for g in groups))


# -- Nav2 route graphs, by the rules of Nav2's own loader ------------------------------------

# How an edge feature may write the line it runs along, and whether the loader reads that
# line (True) or takes the straight line between its nodes (False): Nav2 itself reads only an
# edge's properties, so every one of these loads.
NAV2_GEOMETRIES = {
    "none": False,  # no coordinates (as nav2_route/graphs/sample_graph.geojson)
    "line": True,  # a LineString [[x, y], ...]
    "multi": True,  # a MultiLineString [[[x, y], ...]]
    "multi split": True,  # a MultiLineString of two lines that meet
    "multi gap": True,  # a MultiLineString of two lines that do not meet (joined)
    "off start": True,  # a polyline that starts away from its node (joined to it)
    "off end": True,  # ... ends away from its node
    "off both": True,  # ... both
    "height": True,  # a LineString of [x, y, z] points
    "deep": False,  # a LineString nested as a MultiLineString
    "shallow": False,  # a MultiLineString nested as a LineString
    "one point": False,  # a LineString of one point
}


def _nav2_geometry(style: str, line: list[list[float]]) -> dict:
    """The geometry of an edge feature that writes ``line`` (its nodes' points at the ends) in
    the given style (one that needs more points than ``line`` has falls back to "multi")."""
    need = {"multi split": 3, "off start": 3, "off end": 3, "multi gap": 4, "off both": 4}
    if len(line) < need.get(style, 2):
        style = "multi"
    coords = {
        "line": line,
        "multi": [line],
        "multi split": [line[:2], line[1:]],
        "multi gap": [line[:2], line[2:]],
        "off start": [line[1:]],
        "off end": [line[:-1]],
        "off both": [line[1:-1]],
        "height": [[x, y, 0.5] for x, y in line],
        "deep": [line],
        "shallow": line,
        "one point": line[:1],
    }.get(style)
    kind = "LineString" if style in ("line", "height", "deep", "one point") else "MultiLineString"
    return {"type": kind} if coords is None else {"type": kind, "coordinates": coords}


@st.composite
def nav2_graphs(draw, max_nodes: int = 6, max_edges: int = 12):
    """A random Nav2 route graph made by the rules of Nav2's GeoJSON loader, and the edges it
    stands for, ``[(startid, endid, length)]``, for an oracle that must not read the map.

    Nodes have unique ids and positions; edges have any geometry of :data:`NAV2_GEOMETRIES`
    (some bent), ids from a small pool (so ids repeat, and may equal a node's), any start
    and end (so there are parallel edges, edges both ways, one-way edges and self-loops).
    The length of an edge is its line's when the loader reads its geometry, else the
    distance between its nodes. One region may lie anywhere.
    """
    n = draw(st.integers(2, max_nodes))
    ids = draw(st.lists(st.integers(0, 30), min_size=n, max_size=n, unique=True))
    coord = st.integers(0, 12).map(float)
    xy = draw(st.lists(st.tuples(coord, coord), min_size=n, max_size=n, unique=True))
    features: list[dict] = [
        {
            "type": "Feature",
            "geometry": {"type": "Point", "coordinates": list(p)},
            "properties": {"id": nid, "frame": "map"},
        }
        for nid, p in zip(ids, xy)
    ]
    edges = []
    for _ in range(draw(st.integers(1, max_edges))):
        a, b = draw(st.integers(0, n - 1)), draw(st.integers(0, n - 1))
        bends = draw(st.lists(st.tuples(coord, coord).map(list), max_size=3))
        line = [list(xy[a]), *bends, list(xy[b])]
        style = draw(st.sampled_from(sorted(NAV2_GEOMETRIES)))
        geometry = _nav2_geometry(style, line)
        props = {"id": draw(st.integers(0, 40)), "startid": ids[a], "endid": ids[b]}
        if draw(st.booleans()):
            props.update(cost=draw(st.floats(0, 10)), overridable=draw(st.booleans()))
        features.append({"type": "Feature", "geometry": geometry, "properties": props})
        if NAV2_GEOMETRIES[style]:
            length = sum(
                ((p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2) ** 0.5 for p, q in zip(line, line[1:])
            )
        else:
            length = ((xy[a][0] - xy[b][0]) ** 2 + (xy[a][1] - xy[b][1]) ** 2) ** 0.5
        edges.append((ids[a], ids[b], length))
    order = draw(st.permutations(range(len(features))))  # nodes and edges in any order
    features = [features[k] for k in order]
    if draw(st.booleans()):
        x0, y0 = draw(coord), draw(coord)
        ring = [[x0, y0], [x0 + 3, y0], [x0 + 3, y0 + 3], [x0, y0 + 3], [x0, y0]]
        features.append(
            {
                "type": "Feature",
                "geometry": {"type": "Polygon", "coordinates": [ring]},
                "properties": {"region": "r0"},
            }
        )
    return {"type": "FeatureCollection", "features": features}, edges
