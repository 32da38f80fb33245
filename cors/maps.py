"""The topological map: places, undirected edges with lengths, and regions on the floor.

A :class:`TopologicalMap` is the ``G = (V, E)`` of Section III-A of the CoRS paper together
with its regions ``R``. The length of every edge inside every region, ``e_r(u, v)``, is
computed once, exactly (segment ∩ polygon), when the map is built. Maps come from a file (:mod:`cors.mapfile`) or from a
``networkx.Graph`` whose nodes carry positions (:meth:`TopologicalMap.from_graph`).
"""

from __future__ import annotations

import math
import numbers
import re
from collections.abc import Hashable, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import networkx as nx
from shapely.geometry import Polygon

from cors import geometry
from cors.cost import QUANTUM
from cors.errors import MapError, clip

Place = Hashable
"""A place id: any hashable (strings in map files; any node of a ``networkx.Graph``)."""

REGION_ID = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.:\-]*$")
RESERVED = frozenset({"len"})

MAX_COORD = 1e7
"""Metres. Every coordinate (of a place or a region's corner) lies within ±MAX_COORD."""

MAX_LENGTH = 1e8
"""Metres. A set edge length is at most this (more than any distance within ±MAX_COORD)."""

MAX_PLACE_ID = 200
"""Characters. A place id (text) is at most this long."""


@dataclass(frozen=True)
class Region:
    """A region on the floor: its shape, what is seen there, and its observation images."""

    id: str
    shape: Polygon
    text: str | None = None
    images: tuple[str, ...] = ()
    meta: Mapping[str, Any] = field(default_factory=dict)


def region_id_problem(rid: object) -> str | None:
    """Why ``rid`` cannot name a region, or None."""
    if not isinstance(rid, str) or not REGION_ID.match(rid):
        return (
            f"region id {rid!r} must be a string of letters, digits and _ . : - "
            "(it is written in rankings such as 'wet > len')"
        )
    if rid in RESERVED:
        return f"region id {rid!r} is reserved for the route length"
    return None


def place_id_problem(pid: object) -> str | None:
    """Why ``pid`` cannot name a place, or None.

    A text id must be non-empty, at most :data:`MAX_PLACE_ID` characters, and printable
    (no control characters, no line breaks); other hashables (the nodes of a
    ``networkx.Graph``) are taken as they are.
    """
    if not isinstance(pid, str):
        return None
    if not pid:
        return "place id '' is empty; a place id is non-empty printable text"
    if len(pid) > MAX_PLACE_ID:
        return f"place id {clip(pid, 40)} is longer than {MAX_PLACE_ID} characters"
    if not pid.isprintable():
        return f"place id {clip(pid, 40)} has a control or other non-printable character"
    return None


def _out_of_range(x: object, limit: float) -> bool:
    """True for a number (not a bool) that is not within ±limit (inf and nan are not)."""
    if isinstance(x, bool) or not isinstance(x, numbers.Real):
        return False  # not a number at all: the caller's own check reports it
    return not abs(x) <= limit  # written so that nan is out of range


def _numbers(xy: object) -> list[Any]:
    """The items of a position given as any sequence (a list, a tuple, a numpy array), or []."""
    if isinstance(xy, (str, bytes, Mapping)) or not isinstance(xy, Iterable):
        return []
    try:
        return list(xy)  # type: ignore[call-overload]
    except TypeError:
        return []


def bounds_problems(
    places: Mapping[Place, Any], edges: Sequence[Any], regions: Sequence[Region]
) -> list[str]:
    """Every place id that breaks :func:`place_id_problem`, and every coordinate or set length
    out of range (:data:`MAX_COORD`, :data:`MAX_LENGTH`), one line each.

    Checked before anything is computed from the numbers, so that a huge one (``1e308``, an
    integer of 400 digits) is a message instead of an overflow later in a search.
    """
    problems = []
    for pid, xy in places.items():
        bad = place_id_problem(pid)
        if bad:
            problems.append(bad)
        if _numbers(xy) and any(_out_of_range(c, MAX_COORD) for c in _numbers(xy)):
            problems.append(
                f"place {clip(pid, 40)}: coordinates must be within ±{MAX_COORD:g} m, got {clip(xy, 80)}"
            )
    for i, edge in enumerate(edges):
        if isinstance(edge, (list, tuple)) and len(edge) == 3 and _out_of_range(edge[2], MAX_LENGTH):
            problems.append(
                f"edge {i} {clip(edge, 80)}: length must be within {MAX_LENGTH:g} m, got {clip(edge[2], 40)}"
            )
    for region in regions:
        bounds = getattr(region.shape, "bounds", None)
        if bounds and any(_out_of_range(c, MAX_COORD) for c in bounds):
            problems.append(
                f"region {clip(region.id, 40)}: corners must be within ±{MAX_COORD:g} m, got bounds {clip(bounds, 80)}"
            )
    return problems


class TopologicalMap:
    """Places with coordinates, undirected edges with lengths ``d(u, v) > 0``, and regions.

    Built once and not changed afterwards; :meth:`without_edges` and :meth:`with_regions`
    return new maps. Construction validates everything and raises one :class:`MapError`
    that lists every offending place, edge and region. Regions that touch no edge are
    allowed but reported in :attr:`warnings`.
    """

    def __init__(
        self,
        places: Mapping[Place, Sequence[float]],
        edges: Iterable[Sequence[Any]],
        regions: Iterable[Region] = (),
        *,
        names: Mapping[Place, str] | None = None,
        source: str | None = None,
    ):
        edges, regions = list(edges), list(regions)
        problems = bounds_problems(places, edges, regions)
        if problems:
            raise MapError(problems, source)
        self.source = source
        self._names = dict(names or {})
        self._pos: dict[Place, tuple[float, float]] = {}
        for pid, xy in places.items():
            pos = _coords(xy)
            if pos is None:
                problems.append(f"place {pid!r}: position must be two finite numbers [x, y], got {xy!r}")
                continue
            self._pos[pid] = pos

        graph = nx.Graph()
        graph.add_nodes_from(self._pos)
        for i, edge in enumerate(edges):
            where = f"edge {i} {_show_edge(edge)}"
            if not isinstance(edge, (list, tuple)) or len(edge) not in (2, 3):
                problems.append(f"{where}: must be [u, v] or [u, v, length]")
                continue
            u, v = edge[0], edge[1]
            missing = [p for p in (u, v) if not _hashable(p) or p not in places]
            if missing:
                problems.append(
                    f"{where}: unknown place " + " and ".join(repr(p) for p in missing)
                )
                continue
            if u == v:
                problems.append(f"{where}: joins place {u!r} to itself")
                continue
            if u not in self._pos or v not in self._pos:
                continue  # its place is already reported
            if graph.has_edge(u, v):
                problems.append(f"{where}: duplicate edge between {u!r} and {v!r}")
                continue
            if len(edge) == 3:
                length = edge[2]
                if (
                    isinstance(length, bool)
                    or not isinstance(length, numbers.Real)
                    or not math.isfinite(length)
                ):
                    problems.append(f"{where}: length must be a finite number, got {length!r}")
                    continue
                length = float(length)
            else:
                length = math.dist(self._pos[u], self._pos[v])
            if length < QUANTUM:
                problems.append(
                    f"{where}: length must be positive (at least {QUANTUM:g} m), got {length:g}"
                    + (" (the two places are at the same position)" if len(edge) == 2 else "")
                )
                continue
            graph.add_edge(u, v, length=length, inside={})

        self._regions: dict[str, Region] = {}
        for region in regions:
            bad = region_id_problem(region.id)
            if bad:
                problems.append(bad)
                continue
            if region.id in self._regions:
                problems.append(f"region {region.id!r}: duplicate region id")
                continue
            shape_problem = geometry.polygon_problem(region.shape)
            if shape_problem:
                problems.append(f"region {region.id!r}: {shape_problem}")
                continue
            self._regions[region.id] = region

        if problems:
            raise MapError(problems, source)

        self.warnings: list[str] = []
        for rid, region in self._regions.items():
            touched = 0
            for u, v, data in graph.edges(data=True):
                inside = geometry.length_inside(self._pos[u], self._pos[v], region.shape, data["length"])
                if inside > 0.0:
                    data["inside"][rid] = inside
                    touched += 1
            if not touched:
                self.warnings.append(f"region {rid!r} touches no edge; no route can cross it")
        self._graph = graph
        self.heuristic_scale = _heuristic_scale(graph, self._pos)

    # -- construction -------------------------------------------------------------------

    @classmethod
    def from_graph(
        cls,
        graph: nx.Graph,
        regions: Iterable[Region] = (),
        *,
        pos: str = "pos",
        length: str | None = "length",
        source: str | None = None,
    ) -> TopologicalMap:
        """A map from an undirected ``networkx.Graph`` whose nodes carry positions.

        ``pos`` names the node attribute holding ``(x, y)`` in metres; ``length`` names the
        edge attribute holding the length (an edge without it takes the distance between
        its places; ``None`` ignores edge attributes).
        """
        if graph.is_directed():
            raise MapError("the graph must be undirected (use graph.to_undirected())", source)
        if graph.is_multigraph():
            raise MapError("the graph must not be a multigraph", source)
        missing = [n for n, d in graph.nodes(data=True) if pos not in d]
        if missing:
            shown = ", ".join(repr(n) for n in missing[:5]) + (" …" if len(missing) > 5 else "")
            raise MapError(f"place {shown}: node has no {pos!r} attribute", source)
        places = {n: d[pos] for n, d in graph.nodes(data=True)}
        names = {n: d["name"] for n, d in graph.nodes(data=True) if isinstance(d.get("name"), str)}
        edges = []
        for u, v, d in graph.edges(data=True):
            if length is not None and length in d:
                edges.append((u, v, d[length]))
            else:
                edges.append((u, v))
        return cls(places, edges, regions, names=names, source=source)

    def without_edges(self, blocked: Iterable[tuple[Place, Place]]) -> TopologicalMap:
        """A copy of this map with the ``blocked`` edges removed (a closed aisle)."""
        blocked = list(blocked)
        unknown = [e for e in blocked if not self._graph.has_edge(*e)]
        if unknown:
            raise MapError(
                [f"blocked edge {_show_edge(e)}: no such edge on the map" for e in unknown],
                self.source,
            )
        drop = {frozenset(e) for e in blocked}
        edges = [
            (u, v, d["length"]) for u, v, d in self._graph.edges(data=True) if frozenset((u, v)) not in drop
        ]
        return TopologicalMap(
            self._pos, edges, self._regions.values(), names=self._names, source=self.source
        )

    def with_regions(self, regions: Iterable[Region]) -> TopologicalMap:
        """A copy of this map whose regions are ``regions`` (and no others)."""
        edges = [(u, v, d["length"]) for u, v, d in self._graph.edges(data=True)]
        return TopologicalMap(self._pos, edges, regions, names=self._names, source=self.source)

    # -- queries --------------------------------------------------------------------------

    @property
    def graph(self) -> nx.Graph:
        """The underlying graph (edge attributes ``length`` and ``inside``). Do not modify."""
        return self._graph

    @property
    def places(self) -> list[Place]:
        return list(self._pos)

    @property
    def regions(self) -> dict[str, Region]:
        return dict(self._regions)

    @property
    def region_ids(self) -> list[str]:
        return list(self._regions)

    def position(self, place: Place) -> tuple[float, float]:
        return self._pos[place]

    def name(self, place: Place) -> str | None:
        """The human name of a place ("checkout 1"), if it has one."""
        return self._names.get(place)

    def has_place(self, place: object) -> bool:
        return _hashable(place) and place in self._pos

    def require_place(self, place: object, role: str = "place") -> None:
        """Raise :class:`MapError` naming ``role`` (start, goal) if ``place`` is not on the map."""
        if not self.has_place(place):
            raise MapError(f"{role} {place!r} is not a place on the map", self.source)

    def has_edge(self, u: Place, v: Place) -> bool:
        return self._graph.has_edge(u, v)

    def edges(self) -> Iterator[tuple[Place, Place, float]]:
        for u, v, d in self._graph.edges(data="length"):
            yield u, v, d

    def length(self, u: Place, v: Place) -> float:
        """``d(u, v)``: the length of the edge between ``u`` and ``v`` in metres."""
        return self._graph.edges[u, v]["length"]

    def inside(self, u: Place, v: Place) -> Mapping[str, float]:
        """``{r: e_r(u, v)}`` for every region the edge passes through (zero ones left out)."""
        return self._graph.edges[u, v]["inside"]

    def e(self, region: str, u: Place, v: Place) -> float:
        """``e_r(u, v)``: the length of edge ``(u, v)`` inside ``region`` in metres."""
        if region not in self._regions:
            raise MapError(f"unknown region {region!r}", self.source)
        return self._graph.edges[u, v]["inside"].get(region, 0.0)

    def edges_in(self, region: str) -> list[tuple[Place, Place]]:
        """The edges that pass through ``region``."""
        return [(u, v) for u, v, d in self._graph.edges(data="inside") if region in d]

    def __repr__(self) -> str:
        return (
            f"TopologicalMap({len(self._pos)} places, {self._graph.number_of_edges()} edges, "
            f"{len(self._regions)} regions)"
        )


def _heuristic_scale(graph: nx.Graph, pos: Mapping[Place, tuple[float, float]]) -> float:
    """The factor ``s`` that keeps ``h(u) = s * |u - goal|`` admissible and consistent.

    Consistency needs ``h(u) - h(v) <= d(u, v)`` on every edge; by the triangle inequality
    that holds when ``s * |u - v| <= d(u, v)``. On maps whose lengths are the distances
    between places ``s`` is 1; an edge shorter than the distance between its places (a set
    length) lowers it. The factor ``1 - 1e-9`` leaves room for float round-off.
    """
    scale = 1.0
    for u, v, d in graph.edges(data="length"):
        dist = math.dist(pos[u], pos[v])
        if dist > 0.0:
            scale = min(scale, d / dist)
    return scale * (1.0 - 1e-9)


def _coords(xy: object) -> tuple[float, float] | None:
    if isinstance(xy, (str, bytes)) or not isinstance(xy, Sequence | Iterable):
        return None
    try:
        values = list(xy)  # type: ignore[arg-type]
    except TypeError:
        return None
    if len(values) != 2:
        return None
    out = []
    for c in values:
        if isinstance(c, bool) or not isinstance(c, numbers.Real) or not math.isfinite(c):
            return None
        out.append(float(c))
    return out[0], out[1]


def _hashable(x: object) -> bool:
    try:
        hash(x)
    except TypeError:
        return False
    return True


def _show_edge(edge: object) -> str:
    if isinstance(edge, (list, tuple)):
        return "[" + ", ".join(repr(x) for x in edge) + "]"
    return repr(edge)
