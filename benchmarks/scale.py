"""Planning at building and campus scale: map build and lexicographic search on large grids.

    python benchmarks/scale.py [--places 10000,100000,1000000] [--pairs 3] [--seed 0]

For every size, in a fresh process (so that peak memory is that size's own): a square grid
of places 1 m apart with 4-neighbour two-way edges and 20 random rectangular regions, then
for each of a few random start/goal pairs the lexicographic search under a 3-level ranking
(10 regions tied above ``len``, 10 tied below) and a 21-level one (every region its own
level, 10 above ``len`` and 10 below), and SciPy's compiled scalar Dijkstra on the same
graph (edge lengths, from the start) in the same run. Prints one JSON line per size and
ranking: build time, search time and SciPy's time (each the best of ``--repeat`` runs, then
the median over the pairs), their ratio, and the peak resident memory of the process
(``ru_maxrss``, which includes the grid's input data). Figures, not assertions: timing belongs
here, never in a test.
"""

from __future__ import annotations

import argparse
import json
import random
import resource
import statistics
import subprocess
import sys
import time

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from cors import Ranking, Region, TopologicalMap, search
from cors.core.ranking import LEN
from cors.maps.geometry import rect


def grid(side: int, seed: int) -> tuple[dict, list, list[Region]]:
    """Places, edges and 20 regions of a ``side`` × ``side`` grid (place ids are ints)."""
    places = {i: (float(i % side), float(i // side)) for i in range(side * side)}
    edges = [(i, i + 1) for i in range(side * side) if i % side != side - 1]
    edges += [(i, i + side) for i in range(side * (side - 1))]
    rng = random.Random(seed)
    regions = []
    for r in range(20):
        w, h = rng.uniform(0.03, 0.12) * side, rng.uniform(0.03, 0.12) * side
        x0, y0 = rng.uniform(0, side - 1 - w), rng.uniform(0, side - 1 - h)
        regions.append(Region(f"r{r}", rect(x0, y0, x0 + w, y0 + h)))
    return places, edges, regions


def rankings() -> dict[str, Ranking]:
    above, below = [f"r{r}" for r in range(10)], [f"r{r}" for r in range(10, 20)]
    return {
        "3 levels": Ranking((tuple(above), (LEN,), tuple(below))),
        "21 levels": Ranking(tuple((r,) for r in above) + ((LEN,),) + tuple((r,) for r in below)),
    }


def scalar_graph(tmap: TopologicalMap) -> csr_matrix:
    """The map's two-way edges by length as a SciPy CSR matrix (places by their index)."""
    n = len(tmap.places)
    a = tmap.arrays  # the map's own arrays: the very same graph
    u, v, d = a.edge_u, a.edge_v, a.length
    return csr_matrix(
        (np.concatenate([d, d]), (np.concatenate([u, v]), np.concatenate([v, u]))), shape=(n, n)
    )


def scipy_dijkstra(graph: csr_matrix, tmap: TopologicalMap, start) -> float:
    """Seconds for SciPy's scalar Dijkstra from ``start`` (to every place: SciPy has no target)."""
    t0 = time.perf_counter()
    dijkstra(graph, directed=True, indices=tmap.index_of(start))
    return time.perf_counter() - t0


def one(places_wanted: int, pairs: int, seed: int, repeat: int) -> None:
    side = round(places_wanted**0.5)
    t0 = time.perf_counter()
    places, edges, regions = grid(side, seed)
    data_s = time.perf_counter() - t0
    t0 = time.perf_counter()
    tmap = TopologicalMap(places, edges, regions)
    build_s = time.perf_counter() - t0
    del places, edges
    scalar = scalar_graph(tmap)
    rng = random.Random(seed + 1)
    ends = [(rng.randrange(side * side), rng.randrange(side * side)) for _ in range(pairs)]
    for name, ranking in rankings().items():
        search_s, scipy_s, first = [], [], None
        for start, goal in ends:
            best = float("inf")
            for _ in range(repeat):
                t0 = time.perf_counter()
                route = search(tmap, start, goal, ranking)
                best = min(best, time.perf_counter() - t0)
            search_s.append(best)
            scipy_s.append(min(scipy_dijkstra(scalar, tmap, start) for _ in range(repeat)))
            first = first or route
        s, d = statistics.median(search_s), statistics.median(scipy_s)
        print(
            json.dumps(
                {
                    "places": side * side,
                    "edges": tmap.number_of_edges(),
                    "regions": len(regions),
                    "ranking": name,
                    "pairs": pairs,
                    "repeat": repeat,
                    "data_s": round(data_s, 3),
                    "build_s": round(build_s, 3),
                    "search_s": round(s, 4),
                    "scipy_dijkstra_s": round(d, 4),
                    "ratio": round(s / d, 2),
                    "build_plus_search_s": round(build_s + s, 3),
                    "peak_rss_gb": round(
                        resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 2**20, 3
                    ),
                    "route_places": len(first.places) if first else None,
                }
            ),
            flush=True,
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--places", default="10000,100000,1000000", help="grid sizes, comma-separated"
    )
    parser.add_argument("--pairs", type=int, default=3, help="random start/goal pairs per size")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--repeat", type=int, default=2, help="runs of each timing; the best is kept"
    )
    parser.add_argument("--one", type=int, help=argparse.SUPPRESS)  # run one size in this process
    args = parser.parse_args()
    if args.one:
        one(args.one, args.pairs, args.seed, args.repeat)
        return
    for n in (int(float(x)) for x in args.places.split(",")):
        cmd = [
            sys.executable,
            __file__,
            "--one",
            str(n),
            "--pairs",
            str(args.pairs),
            "--seed",
            str(args.seed),
        ]
        cmd += ["--repeat", str(args.repeat)]
        subprocess.run(cmd, check=True)


if __name__ == "__main__":
    np.seterr(all="raise")
    main()
