"""The topological map: places, edges (two-way or one-way) with lengths, and regions on the floor.

A :class:`TopologicalMap` is the ``G = (V, E)`` of Section III-A of the CoRS paper together
with its regions ``R``. The length of every edge inside every region, ``e_r(u, v)``, is
computed once, exactly (segment ∩ polygon, or polyline ∩ polygon for an edge with a
``path``), when the map is built. The map is held in arrays: edge endpoints and lengths, a
CSR adjacency of the traversable directions, and a sparse edge × region matrix of in-region
lengths, so maps of a million places build in seconds. Maps come from a file
(:mod:`cors.maps.files`) or from a ``networkx`` graph whose nodes carry positions
(:meth:`TopologicalMap.from_graph`); :attr:`TopologicalMap.graph` gives one back on demand.
"""

from __future__ import annotations

import math
import numbers
import re
from collections.abc import Hashable, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from itertools import pairwise
from types import MappingProxyType
from typing import Any, NamedTuple, cast

import networkx as nx
import numpy as np
import shapely
from shapely.geometry import Point, Polygon

from cors.core.cost import QUANTUM, quanta
from cors.errors import MapError, clip
from cors.maps import geometry
from cors.maps.datafile import is_hashable

Place = Hashable
"""A place id: any hashable (strings in map files; any node of a ``networkx.Graph``)."""

REGION_ID = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.:\-]*$")
RESERVED = frozenset({"len"})
EDGE_KEYS = ("length", "oneway", "path", "id", "meta")
PATH_TOLERANCE = 1e-6
"""How far (metres) a polyline's first and last points may lie from its edge's places."""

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


@dataclass(frozen=True, eq=False)
class MapArrays:
    """The map as read-only arrays, for the search (:mod:`cors.core.search`) and tools that
    need the whole graph at once; :attr:`TopologicalMap.arrays` gives it.

    Indices: place ``i`` is ``places[i]`` (:meth:`TopologicalMap.index_of`); edge ``e`` is the
    ``e``-th of :meth:`TopologicalMap.edges`; region ``r`` is ``region_ids[r]``. An *arc* is
    one direction in which an edge can be driven: a one-way edge has one, a two-way edge two.
    Every array is read-only (``writeable`` is False) and is the map's own, not a copy.
    """

    places: tuple[Place, ...]
    """Place ids by index."""
    xy: np.ndarray
    """``(places, 2)`` float64: each place's position in metres."""
    edge_u: np.ndarray
    """``(edges,)`` int64: each edge's first place, as written."""
    edge_v: np.ndarray
    """``(edges,)`` int64: each edge's second place, as written."""
    length: np.ndarray
    """``(edges,)`` float64: ``d(u, v)`` in metres."""
    chord: np.ndarray
    """``(edges,)`` float64: the straight distance between each edge's places, in metres."""
    oneway: np.ndarray
    """``(edges,)`` bool: traversable from ``edge_u`` to ``edge_v`` only."""
    q_len: np.ndarray
    """``(edges,)`` int64: each edge's length in whole quanta (:mod:`cors.core.cost`)."""
    arc_src: np.ndarray
    """``(arcs,)``: each arc's tail place, sorted (then by edge); int32 unless the map is huge."""
    arc_dst: np.ndarray
    """``(arcs,)``: each arc's head place."""
    arc_eid: np.ndarray
    """``(arcs,)``: each arc's edge."""
    arc_by_dst: np.ndarray
    """``(arcs,)``: the arcs in the order of their heads (a stable sort of ``arc_dst``)."""
    arc_ptr: np.ndarray
    """``(places + 1,)`` int64: place ``i``'s arcs are ``arc_ptr[i]:arc_ptr[i + 1]`` (CSR)."""
    in_ptr: np.ndarray
    """``(edges + 1,)`` int64: edge ``e``'s in-region entries are ``in_ptr[e]:in_ptr[e + 1]``."""
    in_edge: np.ndarray
    """``(entries,)`` int64: the edge of each in-region entry (sorted, then by region)."""
    in_region: np.ndarray
    """``(entries,)`` int64: the region of each entry."""
    in_len: np.ndarray
    """``(entries,)`` float64: ``e_r`` in metres (only entries above zero are kept)."""
    q_in: np.ndarray
    """``(entries,)`` int64: ``e_r`` in whole quanta."""
    region_ids: tuple[str, ...]
    """Region ids by index."""

    def __post_init__(self) -> None:
        for value in vars(self).values():
            if isinstance(value, np.ndarray):
                value.setflags(write=False)

    @cached_property
    def arcs(self) -> tuple[tuple[tuple[int, int], ...], ...]:
        """Per place: its arcs as ``(head, edge)`` in the order the edges were given (made on
        first use: A* on small maps and edge look-ups read it, the level search does not)."""
        dst, eid, ptr = self.arc_dst.tolist(), self.arc_eid.tolist(), self.arc_ptr.tolist()
        rows = range(len(self.places))
        return tuple(
            tuple(zip(dst[ptr[i] : ptr[i + 1]], eid[ptr[i] : ptr[i + 1]], strict=True))
            for i in rows
        )

    @cached_property
    def edge_quanta(self) -> tuple[tuple[tuple[int, int], ...], ...]:
        """Per edge: ``((region, e_r in quanta), ...)`` for the regions it crosses (on first
        use)."""
        ptr, reg, q = self.in_ptr.tolist(), self.in_region.tolist(), self.q_in.tolist()
        rows = range(len(self.edge_u))
        return tuple(
            tuple(zip(reg[ptr[e] : ptr[e + 1]], q[ptr[e] : ptr[e + 1]], strict=True)) for e in rows
        )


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


def out_of_range(x: object, limit: float) -> bool:
    """True for a number (not a bool) that is not within ±limit (inf and nan are not)."""
    if isinstance(x, bool) or not isinstance(x, numbers.Real):
        return False  # not a number at all: the caller's own check reports it
    return not abs(cast(float, x)) <= limit  # written so that nan is out of range; any Real


def _numbers(xy: object) -> list[Any]:
    """The items of a position given as any sequence (a list, a tuple, a numpy array), or []."""
    if isinstance(xy, (str, bytes, Mapping)) or not isinstance(xy, Iterable):
        return []
    try:
        return list(xy)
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
        if _numbers(xy) and any(out_of_range(c, MAX_COORD) for c in _numbers(xy)):
            problems.append(
                f"place {clip(pid, 40)}: coordinates must be within ±{MAX_COORD:g} m, "
                f"got {clip(xy, 80)}"
            )
    for i, edge in enumerate(edges):
        if isinstance(edge, (list, tuple)) and len(edge) == 3 and out_of_range(edge[2], MAX_LENGTH):
            problems.append(
                f"edge {i} {clip(edge, 80)}: length must be within {MAX_LENGTH:g} m, "
                f"got {clip(edge[2], 40)}"
            )
    for region in regions:
        bounds = getattr(region.shape, "bounds", None)
        if bounds and any(out_of_range(c, MAX_COORD) for c in bounds):
            problems.append(
                f"region {clip(region.id, 40)}: corners must be within ±{MAX_COORD:g} m, "
                f"got bounds {clip(bounds, 80)}"
            )
    return problems


class TopologicalMap:
    """Places with coordinates, edges with lengths ``d(u, v) > 0``, and regions.

    An edge is ``[u, v]``, ``[u, v, length]``, ``[u, v, attrs]`` or ``[u, v, length, attrs]``;
    ``attrs`` may hold ``length``, ``oneway`` (traversable from ``u`` to ``v`` only),
    ``path`` (a polyline ``[[x, y], ...]`` from ``u``'s position to ``v``'s, along which the
    edge's length and in-region lengths are measured), ``id`` and ``meta`` (kept as given).
    ``directed=True`` makes every edge one-way as written.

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
        directed: bool = False,
        place_meta: Mapping[Place, Mapping[str, Any]] | None = None,
    ):
        edges, regions = list(edges), list(regions)
        problems = bounds_problems(places, edges, regions)
        if problems:
            raise MapError(problems, source)
        self.source = source
        self._names = dict(names or {})
        self._place_meta = dict(place_meta or {})
        self._all_oneway = bool(directed)
        place_problems = self._read_places(places)
        self._places: list[Place] = list(self._pos)
        self._index: dict[Place, int] = {p: i for i, p in enumerate(self._places)}
        read = self._read_edges(edges, places)
        self._set_edges(read)
        region_problems = self._read_regions(regions)
        if place_problems or read.problems or region_problems:
            # places, then edges in the order given, then regions (as the input is read)
            edge_msgs = [m for _, m in sorted(read.problems, key=lambda p: p[0])]
            raise MapError(place_problems + edge_msgs + region_problems, source)
        self.directed = bool(self._oneway.any())
        self._build_adjacency()
        self._build_inside()
        self.heuristic_scale = self._heuristic_scale()

    # -- construction helpers ------------------------------------------------------------

    def _read_places(self, places: Mapping[Place, Sequence[float]]) -> list[str]:
        """Set every good place's position (``_pos``); a problem for each bad one."""
        problems = []
        self._pos: dict[Place, tuple[float, float]] = {}
        for pid, xy in places.items():
            if type(xy) is tuple and len(xy) == 2:  # the common case, fast
                x, y = xy
                if type(x) is float and type(y) is float and x - x == 0.0 and y - y == 0.0:
                    self._pos[pid] = xy
                    continue
            pos = _coords(xy)
            if pos is None:
                problems.append(
                    f"place {pid!r}: position must be two finite numbers [x, y], got {xy!r}"
                )
                continue
            self._pos[pid] = pos
        return problems

    def _read_edges(self, edges: list[Any], places: Mapping[Place, Any]) -> _EdgesRead:
        """Every edge kept (its places' indices, its set length and attrs), or its problem."""
        read = _EdgesRead()
        index = self._index
        nums, raws, us, vs = read.nums, read.raws, read.us, read.vs
        for i, edge in enumerate(edges):
            kind = type(edge)
            if (kind is tuple or kind is list) and len(edge) == 2:  # the common case, fast
                u, v = edge
                try:
                    iu, iv = index[u], index[v]
                except (KeyError, TypeError):
                    pass  # an unknown or unhashable place: _read_edge names it
                else:
                    if iu != iv:
                        nums.append(i)
                        raws.append(edge)
                        us.append(iu)
                        vs.append(iv)
                        continue
            self._read_edge(i, edge, places, read)
        return read

    def _read_edge(self, i: int, edge: Any, places: Mapping[Place, Any], read: _EdgesRead) -> None:
        """Read an edge the fast path does not take: keep it in ``read``, or add its problem."""
        parsed = _parse_edge(edge)
        if isinstance(parsed, str):
            read.problems.append((i, f"edge {i} {_show_edge(edge)}: {parsed}"))
            return
        u, v, length, given = parsed
        ends = self._edge_ends(u, v, places)
        if isinstance(ends, str):
            read.problems.append((i, f"edge {i} {_show_edge(edge)}: {ends}"))
            return
        if ends is None:
            return  # its place is already reported
        if given:
            bad = _attrs_problem(given, self._pos[u], self._pos[v], length is not None)
            if bad:
                read.problems.append((i, f"edge {i} {_show_edge(edge)}: {bad}"))
                return
            if length is None and "length" in given:
                length = given["length"]
        length = _set_length(length, given.get("path") if given else None)
        if isinstance(length, str):
            read.problems.append((i, f"edge {i} {_show_edge(edge)}: {length}"))
            return
        read.keep(i, edge, ends, length, given)

    def _edge_ends(
        self, u: Any, v: Any, places: Mapping[Place, Any]
    ) -> tuple[int, int] | str | None:
        """The indices of an edge's places; why they are bad; or None if a place is bad (and
        so already reported)."""
        try:
            iu, iv = self._index.get(u), self._index.get(v)
        except TypeError:
            iu = iv = None
        if iu is None or iv is None:
            missing = [p for p in (u, v) if not is_hashable(p) or p not in places]
            if missing:
                return "unknown place " + " and ".join(repr(p) for p in missing)
        if u == v:
            return f"joins place {u!r} to itself"
        if iu is None or iv is None:
            return None
        return iu, iv

    def _set_edges(self, read: _EdgesRead) -> None:
        """The edge arrays from the edges read; edges of zero length and duplicates are problems."""
        # lengths: the distance between the places unless set (math.dist, exactly as before)
        xy_list = [self._pos[p] for p in self._places]
        us, vs = read.us, read.vs
        chords = list(map(math.dist, map(xy_list.__getitem__, us), map(xy_list.__getitem__, vs)))
        self._chord = np.asarray(chords, dtype=np.float64)
        lengths = self._chord.copy()
        if read.explicit:
            lengths[list(read.explicit)] = list(read.explicit.values())
        short = np.flatnonzero(lengths < QUANTUM)
        if len(short):
            for k in short.tolist():
                i = read.nums[k]
                read.problems.append(
                    (
                        i,
                        f"edge {i} {_show_edge(read.raws[k])}: length must be positive "
                        f"(at least {QUANTUM:g} m), got {lengths[k]:g} (the two places are at the "
                        "same position)",
                    )
                )
            ok = np.ones(len(us), dtype=bool)
            ok[short] = False
            read.keep_only(ok)
            lengths, self._chord = lengths[ok], self._chord[ok]
        self._u = np.asarray(read.us, dtype=np.int64)
        self._v = np.asarray(read.vs, dtype=np.int64)
        self._len = lengths
        self._oneway = np.full(len(read.us), self._all_oneway, dtype=bool)
        self._oneway[read.oneway_at] = True
        self._attrs = read.attrs
        self._duplicates(read.nums, read.raws, read.problems)

    def _read_regions(self, regions: list[Region]) -> list[str]:
        """Keep every good region (``_regions``); a problem for each bad one."""
        problems = []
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
        return problems

    def _duplicates(
        self, nums: list[int], raws: list[Any], edge_problems: list[tuple[int, str]]
    ) -> None:
        """Report duplicate edges: the same direction twice, or a two-way edge and another."""
        if len(self._u) < 2:
            return None
        lo, hi = np.minimum(self._u, self._v), np.maximum(self._u, self._v)
        keys = lo * max(len(self._places), 1) + hi
        order = np.argsort(keys, kind="stable")
        sk = keys[order]
        same = np.flatnonzero(sk[1:] == sk[:-1])
        if not len(same):
            return None
        groups: dict[int, list[int]] = {}
        for j in same:
            groups.setdefault(int(sk[j]), [int(order[j])]).append(int(order[j + 1]))
        for members in groups.values():
            members = sorted(set(members))
            kept: list[int] = []
            for e in members:
                clash = any(
                    not (self._oneway[e] and self._oneway[k] and self._u[e] != self._u[k])
                    for k in kept
                )
                if clash:
                    u, v = self._places[self._u[e]], self._places[self._v[e]]
                    i = nums[e]
                    one = self._oneway[e] and all(self._oneway[k] for k in kept)
                    what = f"from {u!r} to {v!r}" if one else f"between {u!r} and {v!r}"
                    edge_problems.append(
                        (i, f"edge {i} {_show_edge(raws[e])}: duplicate edge {what}")
                    )
                else:
                    kept.append(e)
        return None

    def _build_adjacency(self) -> None:
        """The CSR adjacency of traversable directions, each row in the order edges were given."""
        n, m = len(self._places), len(self._u)
        two = np.flatnonzero(~self._oneway)
        src = np.concatenate([self._u, self._v[two]])
        dst = np.concatenate([self._v, self._u[two]])
        eid = np.concatenate([np.arange(m, dtype=np.int64), two])
        order = np.lexsort((eid, src))
        small = (
            np.int32 if max(n, len(src)) < 2**31 - 1 else np.int64
        )  # SciPy's csgraph is fastest on int32
        self._arc_src = src[order].astype(small)
        self._arc_dst = dst[order].astype(small)
        self._arc_eid = eid[order].astype(small)
        self._arc_by_dst = np.argsort(self._arc_dst, kind="stable").astype(
            small
        )  # the arcs by head
        self._indptr = np.zeros(n + 1, dtype=np.int64)
        np.cumsum(np.bincount(src, minlength=n), out=self._indptr[1:])

    def _build_inside(self) -> None:
        """``e_r`` for every edge near every region: a sparse edge × region matrix (CSR by edge).

        Only the segments whose bounding box meets a region's are intersected with it
        (vectorised, shapely 2); an edge with a ``path`` is measured segment by segment.
        """
        m = len(self._u)
        self._xy = np.array([self._pos[p] for p in self._places], dtype=np.float64).reshape(-1, 2)
        segments = self._segments()
        edges_out, regions_out, values_out = [], [], []
        self.warnings: list[str] = []
        for r, (rid, region) in enumerate(self._regions.items()):
            edges_near, inside = self._inside_region(region, segments)
            hit = inside > 0.0
            if not hit.any():
                self.warnings.append(f"region {rid!r} touches no edge; no route can cross it")
                continue
            edges_out.append(edges_near[hit])
            regions_out.append(np.full(int(hit.sum()), r, dtype=np.int64))
            values_out.append(inside[hit])
        if edges_out:
            e_all = np.concatenate(edges_out)
            r_all = np.concatenate(regions_out)
            v_all = np.concatenate(values_out)
            order = np.lexsort((r_all, e_all))
            e_all, r_all, v_all = e_all[order], r_all[order], v_all[order]
        else:
            e_all = np.zeros(0, dtype=np.int64)
            r_all = np.zeros(0, dtype=np.int64)
            v_all = np.zeros(0)
        self._in_ptr = np.zeros(m + 1, dtype=np.int64)
        np.cumsum(np.bincount(e_all, minlength=m), out=self._in_ptr[1:])
        self._in_region = r_all
        self._in_len = v_all
        self._in_edge = e_all
        self._region_list = list(self._regions)
        # integer costs, in whole quanta per edge (cors.core.cost): a route's cost is their sum
        self._q_len = quanta(self._len)
        self._q_in = quanta(v_all)

    def _segments(self) -> _Segments:
        """One row per straight segment of the edges: a straight edge is one, a polyline several."""
        m, xy = len(self._u), self._xy
        paths = {e: a["path"] for e, a in self._attrs.items() if "path" in a}
        start, end, owner = xy[self._u], xy[self._v], np.arange(m, dtype=np.int64)
        natural = self._chord.copy()
        if paths:
            straight = np.ones(m, dtype=bool)
            straight[list(paths)] = False
            bent = [np.asarray(paths[e], dtype=np.float64) for e in sorted(paths)]
            start = np.concatenate([start[straight]] + [b[:-1] for b in bent])
            end = np.concatenate([end[straight]] + [b[1:] for b in bent])
            owners = [
                np.full(len(b) - 1, e, dtype=np.int64)
                for e, b in zip(sorted(paths), bent, strict=True)
            ]
            owner = np.concatenate([owner[straight], *owners])
            for e, path in paths.items():
                natural[e] = polyline_length(path)
        lo, hi = np.minimum(start, end), np.maximum(start, end)
        return _Segments(start, end, lo, hi, owner, natural, bool(paths))

    def _inside_region(self, region: Region, seg: _Segments) -> tuple[np.ndarray, np.ndarray]:
        """``(edges near the region, e_r of each)``: zero for those that only come near it."""
        x0, y0, x1, y1 = region.shape.bounds
        lo, hi = seg.lo, seg.hi
        meets = (hi[:, 0] >= x0) & (lo[:, 0] <= x1) & (hi[:, 1] >= y0) & (lo[:, 1] <= y1)
        near = np.flatnonzero(meets)
        lines = shapely.linestrings(np.stack([seg.start[near], seg.end[near]], axis=1))
        part = shapely.length(lines)
        # a segment the region covers is its own intersection with it; cut the others
        shapely.prepare(region.shape)
        cut = np.flatnonzero(~shapely.covers(region.shape, lines))
        part[cut] = shapely.length(shapely.intersection(lines[cut], region.shape))
        point = np.flatnonzero(np.all(seg.start[near] == seg.end[near], axis=1))
        for k in point.tolist():  # a segment whose ends coincide
            part[k] = 0.0
        if seg.bent:
            edges_near, inv = np.unique(seg.owner[near], return_inverse=True)
            inside = np.bincount(inv, weights=part, minlength=len(edges_near))
        else:
            edges_near, inside = seg.owner[near], part
        s, length = seg.natural[edges_near], self._len[edges_near]
        inside = np.minimum(inside, s)
        with np.errstate(invalid="ignore", divide="ignore"):
            scaled = np.where(length != s, length * (inside / s), inside)
        inside = np.where(inside > 0.0, scaled, 0.0)
        for k in np.flatnonzero(s == 0.0).tolist():  # an edge whose ends coincide
            e = int(edges_near[k])
            inside[k] = self._len[e] if region.shape.covers(Point(self._xy[self._u[e]])) else 0.0
        return edges_near, inside

    def _heuristic_scale(self) -> float:
        """The factor ``s`` that keeps ``h(u) = s * |u - goal|`` admissible and consistent.

        Consistency needs ``h(u) - h(v) <= d(u, v)`` on every edge; by the triangle
        inequality that holds when ``s * |u - v| <= d(u, v)``. On maps whose lengths are the
        distances between places ``s`` is 1; an edge shorter than the distance between its
        places (a set length) lowers it. The factor ``1 - 1e-9`` leaves room for round-off.
        """
        scale = 1.0
        ok = self._chord > 0.0
        if ok.any():
            scale = min(scale, float(np.min(self._len[ok] / self._chord[ok])))
        return scale * (1.0 - 1e-9)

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
        """A map from a ``networkx.Graph`` (or ``DiGraph``, one-way edges) with node positions.

        ``pos`` names the node attribute holding ``(x, y)`` in metres; ``length`` names the
        edge attribute holding the length (an edge without it takes the distance between
        its places; ``None`` ignores edge attributes).
        """
        if graph.is_multigraph():
            raise MapError("the graph must not be a multigraph", source)
        missing = [n for n, d in graph.nodes(data=True) if pos not in d]
        if missing:
            shown = ", ".join(repr(n) for n in missing[:5]) + (" …" if len(missing) > 5 else "")
            raise MapError(f"place {shown}: node has no {pos!r} attribute", source)
        places = {n: d[pos] for n, d in graph.nodes(data=True)}
        names = {n: d["name"] for n, d in graph.nodes(data=True) if isinstance(d.get("name"), str)}
        edges: list[tuple[Any, ...]] = []
        for u, v, d in graph.edges(data=True):
            if length is not None and length in d:
                edges.append((u, v, d[length]))
            else:
                edges.append((u, v))
        return cls(places, edges, regions, names=names, source=source, directed=graph.is_directed())

    def _edges_as_given(self, drop: np.ndarray | None = None) -> list[tuple[Any, ...]]:
        """The edges as given, for a copy of the map.

        On a map of two-way edges they come in the order networkx lists a graph's edges (by
        their earlier place in map order, then as given), as copies did when the map was a
        ``networkx.Graph``, so a copy's searches break ties between equal routes as before.
        """
        out = []
        if self.directed:
            order = range(len(self._u))
        else:
            order = np.argsort(np.minimum(self._u, self._v), kind="stable").tolist()
        for e in order:
            if drop is not None and drop[e]:
                continue
            given = self._attrs.get(e)
            edge: tuple[Any, ...] = (
                self._places[self._u[e]],
                self._places[self._v[e]],
                float(self._len[e]),
            )
            extra = dict(given) if given else {}
            if self._oneway[e] and not self._all_oneway:
                extra["oneway"] = True
            if extra:
                edge = (*edge, extra)
            out.append(edge)
        return out

    def _copy(self, edges: list[tuple[Any, ...]], regions: Iterable[Region]) -> TopologicalMap:
        return TopologicalMap(
            self._pos,
            edges,
            regions,
            names=self._names,
            source=self.source,
            directed=self._all_oneway,
            place_meta=self._place_meta,
        )

    def without_edges(self, blocked: Iterable[tuple[Place, Place]]) -> TopologicalMap:
        """A copy of this map with the ``blocked`` edges removed (a closed aisle).

        A blocked pair removes every edge between the two places that is traversable from
        the first to the second (on a two-way map, the edge between them).
        """
        blocked = list(blocked)
        unknown = [
            e
            for e in blocked
            if not (
                len(e) == 2 and self.has_place(e[0]) and self.has_place(e[1]) and self.has_edge(*e)
            )
        ]
        if unknown:
            raise MapError(
                [f"blocked edge {_show_edge(e)}: no such edge on the map" for e in unknown],
                self.source,
            )
        drop = np.zeros(len(self._u), dtype=bool)
        for u, v in blocked:
            drop[self._edge_id(u, v)] = True
        return self._copy(self._edges_as_given(drop), self._regions.values())

    def with_regions(self, regions: Iterable[Region]) -> TopologicalMap:
        """A copy of this map whose regions are ``regions`` (and no others)."""
        return self._copy(self._edges_as_given(), regions)

    # -- queries --------------------------------------------------------------------------

    @cached_property
    def graph(self) -> nx.Graph:
        """The map as a networkx graph, made on first use (a ``DiGraph`` when :attr:`directed`).

        Edge attributes ``length`` and ``inside`` (``{region: e_r}``), and ``path``, ``id``,
        ``meta`` where given. Do not modify.
        """
        g: nx.Graph = nx.DiGraph() if self.directed else nx.Graph()
        g.add_nodes_from(self._places)
        places = self._places
        for e in range(len(self._u)):
            u, v = places[self._u[e]], places[self._v[e]]
            data = {"length": float(self._len[e]), "inside": self._inside_of(e)}
            given = self._attrs.get(e)
            if given:
                data.update({k: val for k, val in given.items() if k in ("path", "id", "meta")})
            g.add_edge(u, v, **data)
            if self.directed and not self._oneway[e]:
                g.add_edge(v, u, **data)
        return g

    @property
    def places(self) -> list[Place]:
        return list(self._places)

    @property
    def regions(self) -> dict[str, Region]:
        return dict(self._regions)

    @property
    def region_ids(self) -> list[str]:
        return list(self._regions)

    @property
    def all_oneway(self) -> bool:
        """True when the map was built with ``directed=True`` (every edge one-way as written)."""
        return self._all_oneway

    def position(self, place: Place) -> tuple[float, float]:
        return self._pos[place]

    def name(self, place: Place) -> str | None:
        """The human name of a place ("checkout 1"), if it has one."""
        return self._names.get(place)

    def place_meta(self, place: Place) -> Mapping[str, Any]:
        """What was given about ``place`` beyond its position (``place_meta``), or ``{}``."""
        return self._place_meta.get(place, {})

    def has_place(self, place: object) -> bool:
        return is_hashable(place) and place in self._index

    def require_place(self, place: object, role: str = "place") -> None:
        """Raise :class:`MapError` naming ``role`` (start, goal) if ``place`` is not on the map."""
        if not self.has_place(place):
            raise MapError(f"{role} {place!r} is not a place on the map", self.source)

    def _edge_id(self, u: Place, v: Place) -> int:
        """The edge traversable from ``u`` to ``v``; KeyError if there is none."""
        iv = self._index[v]
        # the first of u's arcs to v, scanned in Python: a place has a handful of arcs, and a
        # NumPy call per look-up cost more than the scan (the benchmark build makes ~10^6)
        for dst, e in self.arrays.arcs[self._index[u]]:
            if dst == iv:
                return e
        raise KeyError((u, v))

    def _edge(self, u: Place, v: Place) -> int:
        try:
            return self._edge_id(u, v)
        except KeyError:
            raise MapError(f"no edge from {u!r} to {v!r} on the map", self.source) from None

    def has_edge(self, u: Place, v: Place) -> bool:
        """True when an edge can be taken from ``u`` to ``v`` (either way if two-way)."""
        if not (self.has_place(u) and self.has_place(v)):
            return False
        try:
            self._edge_id(u, v)
        except KeyError:
            return False
        return True

    def successors(self, u: Place) -> list[Place]:
        """The places reachable from ``u`` along one edge, in the order the edges were given."""
        i = self._index[u]
        return [
            self._places[j] for j in self._arc_dst[self._indptr[i] : self._indptr[i + 1]].tolist()
        ]

    def edges(self) -> Iterator[tuple[Place, Place, float]]:
        """Every edge once, as written: ``(u, v, length)``."""
        places = self._places
        for u, v, d in zip(self._u.tolist(), self._v.tolist(), self._len.tolist(), strict=True):
            yield places[u], places[v], d

    def number_of_edges(self) -> int:
        return len(self._u)

    def is_oneway(self, u: Place, v: Place) -> bool:
        """True when the edge from ``u`` to ``v`` cannot be taken back from ``v`` to ``u``."""
        return bool(self._oneway[self._edge(u, v)])

    def edge_attrs(self, u: Place, v: Place) -> dict[str, Any]:
        """``{oneway, path, id, meta}`` of the edge from ``u`` to ``v``, as given.

        ``path`` runs from the edge's first place to its second as written (not reversed
        for a two-way edge taken backwards); None for a straight edge.
        """
        e = self._edge(u, v)
        given = self._attrs.get(e, {})
        return {
            "oneway": bool(self._oneway[e]),
            "path": [list(p) for p in given["path"]] if "path" in given else None,
            "id": given.get("id"),
            "meta": dict(given.get("meta", {})),
        }

    def edges_given(self) -> Mapping[int, Mapping[str, Any]]:
        """The edges with something given besides their places and length, by index: what
        :meth:`edge_given` returns for each (read-only)."""
        return MappingProxyType(self._attrs)

    def edge_given(self, e: int) -> Mapping[str, Any]:
        """What was given for edge ``e`` (the ``e``-th of :meth:`edges`) besides its places and
        length: ``oneway``, ``path``, ``id``, ``meta``, those that were given. Do not modify."""
        return self._attrs.get(e, {})

    def length(self, u: Place, v: Place) -> float:
        """``d(u, v)``: the length of the edge from ``u`` to ``v`` in metres."""
        return float(self._len[self._edge(u, v)])

    def _inside_of(self, e: int) -> dict[str, float]:
        a, b = self._in_ptr[e], self._in_ptr[e + 1]
        if a == b:
            return {}
        regions = self._region_list
        return {
            regions[r]: m
            for r, m in zip(self._in_region[a:b].tolist(), self._in_len[a:b].tolist(), strict=True)
        }

    def inside(self, u: Place, v: Place) -> Mapping[str, float]:
        """``{r: e_r(u, v)}`` for every region the edge passes through (zero ones left out)."""
        return self._inside_of(self._edge(u, v))

    def e(self, region: str, u: Place, v: Place) -> float:
        """``e_r(u, v)``: the length of edge ``(u, v)`` inside ``region`` in metres."""
        if region not in self._regions:
            raise MapError(f"unknown region {region!r}", self.source)
        return self._inside_of(self._edge(u, v)).get(region, 0.0)

    def edges_in(self, region: str) -> list[tuple[Place, Place]]:
        """The edges that pass through ``region``, as written."""
        if region not in self._regions:
            return []
        r = self._region_list.index(region)
        hit = self._in_edge[self._in_region == r]
        return [(self._places[self._u[e]], self._places[self._v[e]]) for e in hit.tolist()]

    # -- for the search (cors.core.search) ----------------------------------------------------

    def index_of(self, place: Place) -> int:
        """The place's row in the map's arrays (its position in :attr:`places`)."""
        return self._index[place]

    @cached_property
    def arrays(self) -> MapArrays:
        """The map's arrays, read-only (:class:`MapArrays`), made on first use."""
        return MapArrays(
            places=tuple(self._places),
            xy=self._xy,
            edge_u=self._u,
            edge_v=self._v,
            length=self._len,
            chord=self._chord,
            oneway=self._oneway,
            q_len=self._q_len,
            arc_src=self._arc_src,
            arc_dst=self._arc_dst,
            arc_eid=self._arc_eid,
            arc_by_dst=self._arc_by_dst,
            arc_ptr=self._indptr,
            in_ptr=self._in_ptr,
            in_edge=self._in_edge,
            in_region=self._in_region,
            in_len=self._in_len,
            q_in=self._q_in,
            region_ids=tuple(self._region_list),
        )

    @cached_property
    def quantum_heuristic_scale(self) -> float:
        """Quanta per metre ``S`` such that ``floor(S * |u - goal|)`` is a consistent heuristic.

        ``floor(a) - floor(b) <= c`` for integers ``c`` whenever ``a - b <= c``, so
        ``S * |u - v| <= c_len(u, v)`` on every edge suffices (triangle inequality);
        the factor ``1 - 1e-9`` leaves room for float round-off.
        """
        ok = self._chord > 0.0
        if not ok.any():
            return 0.0
        return float(np.min(self._q_len[ok] / self._chord[ok])) * (1.0 - 1e-9)

    def __repr__(self) -> str:
        return (
            f"TopologicalMap({len(self._places)} places, {len(self._u)} edges, "
            f"{len(self._regions)} regions)"
        )


class _Segments(NamedTuple):
    """The straight segments of a map's edges, one row each (see ``_segments``)."""

    start: np.ndarray  # (segments, 2) float64
    end: np.ndarray
    lo: np.ndarray  # the corners of each segment's bounding box
    hi: np.ndarray
    owner: np.ndarray  # (segments,) int64: the edge of each segment
    natural: np.ndarray  # (edges,) float64: each edge's straight or polyline length
    bent: bool  # whether any edge is a polyline (more segments than edges)


@dataclass
class _EdgesRead:
    """The edges kept while a map is read, one item per kept edge in each list, and the
    problems found (``(number in the input, message)``)."""

    nums: list[int] = field(default_factory=list)  # its number in the input
    raws: list[Any] = field(default_factory=list)  # the input item (for messages)
    us: list[int] = field(default_factory=list)
    vs: list[int] = field(default_factory=list)
    explicit: dict[int, float] = field(default_factory=dict)  # its set length (or its path's)
    oneway_at: list[int] = field(default_factory=list)
    attrs: dict[int, dict[str, Any]] = field(default_factory=dict)  # the attrs given (but length)
    problems: list[tuple[int, str]] = field(default_factory=list)

    def keep(
        self,
        i: int,
        edge: Any,
        ends: tuple[int, int],
        length: float | None,
        given: Mapping[str, Any] | None,
    ) -> None:
        """Keep input edge ``i`` between place indices ``ends``."""
        k = len(self.us)
        if length is not None:
            self.explicit[k] = length
        if given:
            kept = {key: val for key, val in given.items() if key != "length"}
            if "path" in kept:
                kept["path"] = tuple(_coords(p) for p in kept["path"])
            if kept:
                self.attrs[k] = kept
            if given.get("oneway", False):
                self.oneway_at.append(k)
        self.nums.append(i)
        self.raws.append(edge)
        self.us.append(ends[0])
        self.vs.append(ends[1])

    def keep_only(self, ok: np.ndarray) -> None:
        """Drop the kept edges where ``ok`` is False, renumbering the rest."""
        keep = np.flatnonzero(ok).tolist()
        self.nums, self.raws = [self.nums[k] for k in keep], [self.raws[k] for k in keep]
        self.us, self.vs = [self.us[k] for k in keep], [self.vs[k] for k in keep]
        renumber = {k: j for j, k in enumerate(keep)}
        self.attrs = {renumber[k]: a for k, a in self.attrs.items() if k in renumber}
        self.oneway_at = [renumber[k] for k in self.oneway_at if k in renumber]
        self.explicit = {renumber[k]: x for k, x in self.explicit.items() if k in renumber}


def _set_length(length: Any, path: Sequence[Any] | None) -> float | None | str:
    """An edge's set length (or its path's length), None for neither, or why it is bad."""
    if length is not None:
        not_number = isinstance(length, bool) or not isinstance(length, numbers.Real)
        if not_number or not math.isfinite(length):
            return f"length must be a finite number, got {length!r}"
        length = float(length)
        if length < QUANTUM:
            return f"length must be positive (at least {QUANTUM:g} m), got {length:g}"
        return length
    if path is not None:
        length = polyline_length(path)
        if length < QUANTUM:
            return f"length must be positive (at least {QUANTUM:g} m), got {length:g}"
        return length
    return None


def _parse_edge(edge: object) -> tuple[Any, Any, Any, Mapping[str, Any] | None] | str:
    """``(u, v, length or None, attrs or None)``, or why ``edge`` is malformed."""
    shape = "must be [u, v] or [u, v, length], optionally followed by an attrs mapping"
    if not isinstance(edge, (list, tuple)) or not 2 <= len(edge) <= 4:
        return shape
    rest = list(edge[2:])
    given = None
    if rest and isinstance(rest[-1], Mapping):
        given = rest.pop()
    if len(rest) > 1 or any(isinstance(x, Mapping) for x in rest):
        return shape
    return edge[0], edge[1], (rest[0] if rest else None), given


def _attrs_problem(
    given: Mapping[str, Any], pu: tuple[float, float], pv: tuple[float, float], positional: bool
) -> str | None:
    unknown = [k for k in given if k not in EDGE_KEYS]
    if unknown:
        return f"unknown edge attribute {unknown[0]!r} (known: {', '.join(EDGE_KEYS)})"
    if positional and "length" in given:
        return "length is given twice (as the third item and in attrs)"
    if "oneway" in given and not isinstance(given["oneway"], bool):
        return f"oneway must be true or false, got {given['oneway']!r}"
    if "id" in given and not (
        given["id"] is None or isinstance(given["id"], (str, int, float, bool))
    ):
        return f"id must be a string, number, boolean or null, got {given['id']!r}"
    if "meta" in given and not isinstance(given["meta"], Mapping):
        return f"meta must be a mapping, got {given['meta']!r}"
    if "path" in given:
        path = given["path"]
        if isinstance(path, (str, bytes)) or not isinstance(path, Sequence) or len(path) < 2:
            return "path must be a list of at least two points [[x, y], ...]"
        points = [_coords(p) for p in path]
        bad = [k for k, p in enumerate(points) if p is None]
        if bad:
            return f"path point {bad[0]} must be two finite numbers [x, y], got {path[bad[0]]!r}"
        first, last = points[0], points[-1]
        assert first is not None and last is not None  # no point is bad
        if math.dist(first, pu) > PATH_TOLERANCE:
            return (
                f"path must start at the first place's position {list(pu)}, starts at {list(first)}"
            )
        if math.dist(last, pv) > PATH_TOLERANCE:
            return f"path must end at the second place's position {list(pv)}, ends at {list(last)}"
    return None


def polyline_length(path: Sequence[Sequence[float]]) -> float:
    """The length of a polyline ``[[x, y], ...]`` in metres (a correctly rounded sum); its
    points were checked (``_attrs_problem``)."""
    pts = [_point(p) for p in path]
    return math.fsum(math.dist(a, b) for a, b in pairwise(pts))


def _point(xy: object) -> tuple[float, float]:
    """A checked point as two floats; a TypeError (as math.dist gave) if it is none."""
    point = _coords(xy)
    if point is None:
        raise TypeError(f"a path point must be two finite numbers [x, y], got {xy!r}")
    return point


def _coords(xy: object) -> tuple[float, float] | None:
    if isinstance(xy, (tuple, list)) and len(xy) == 2:  # the common case, fast
        x, y = xy
        kx, ky = type(x), type(y)
        if (
            (kx is float or kx is int)
            and (ky is float or ky is int)
            and math.isfinite(x)
            and math.isfinite(y)
        ):
            return float(x), float(y)
    if isinstance(xy, (str, bytes)) or not isinstance(xy, Sequence | Iterable):
        return None
    try:
        values = list(xy)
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


def _show_edge(edge: object) -> str:
    if isinstance(edge, (list, tuple)):
        return "[" + ", ".join(repr(x) for x in edge) + "]"
    return repr(edge)
