"""The ceiling of Candidate selection: the best behaviour match a perfect chooser reaches.

    python benchmarks/candidate_ceiling.py [--problems FILE] [--m 3]

For every problem, the candidates a candidate-producing planner shows come from the map
alone, so no model is needed: a perfect chooser (one that reads the instruction and always
picks right) matches the reference behaviour exactly when one of the candidates does —
the same regions crossed and the same detour or none as the reference route. Prints that
fraction per environment and pooled, for each candidate-producing planner. It runs on
whatever problem set it is given (default: the shipped one). Figures, not assertions.
"""

from __future__ import annotations

import argparse
import time
from collections import defaultdict

from cors.benchmark import load_problem_set
from cors.benchmark.spec import crossed, is_detour
from cors.errors import NoRoute
from cors.planners import CandidateSelection
from cors.planners.registry import planner_spec


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--problems", help="a problem-set file (default: the shipped one)")
    parser.add_argument(
        "--m",
        type=int,
        nargs="+",
        default=[3],
        help="numbers of candidates (default 3, the paper's)",
    )
    args = parser.parse_args()
    ps = load_problem_set(args.problems)
    print(
        f"problem set {ps.version}: {len(ps.problems)} problems in {len(ps.environments)} environments"
    )
    envs = sorted({p.env for p in ps.problems})
    for m in args.m:
        planner = CandidateSelection(None, m=m)  # type: ignore[arg-type]  # candidates need no judge
        hits: dict[str, int] = defaultdict(int)
        total: dict[str, int] = defaultdict(int)
        shown: dict[str, int] = defaultdict(int)
        t0 = time.perf_counter()
        for group in ps.pairs():
            try:
                routes = planner.candidates(group[0].problem())
            except NoRoute:
                routes = []
            for p in group:  # the candidates depend on the map and endpoints, not the instruction
                want = (
                    crossed(p.reference_route),
                    is_detour(p.reference_route.length, p.shortest_length),
                )
                got = {(crossed(r), is_detour(r.length, p.shortest_length)) for r in routes}
                hits[p.env] += want in got
                total[p.env] += 1
                shown[p.env] += len(routes)
        seconds = time.perf_counter() - t0
        cells = [f"{env} {100 * hits[env] / total[env]:5.1f} %" for env in envs]
        pooled = 100 * sum(hits.values()) / sum(total.values())
        mean = sum(shown.values()) / sum(total.values())
        print(
            f"{planner_spec(planner.name).label} (m = {m}): best behaviour match  "
            + "  ".join(cells)
            + f"  all {pooled:5.1f} %  ({mean:.2f} candidates per problem, {seconds:.1f} s)"
        )


if __name__ == "__main__":
    main()
