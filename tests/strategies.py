"""Hypothesis strategies for small random maps and rankings, shared by the property tests."""

from __future__ import annotations

from hypothesis import strategies as st

from cors.core.ranking import LEN, Ranking
from cors.maps.geometry import rect
from cors.maps.topological import Region, TopologicalMap


@st.composite
def maps_and_edges(draw, max_places: int = 7, max_regions: int = 3, grid: bool = False, directed: bool = False):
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
            st.tuples(coord.map(float), coord.map(float)), min_size=2, max_size=max_places, unique=True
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
