"""How long loading the problem set and building Candidate selection's routes take.

Prints the CPU seconds of ``load_problem_set()`` (every command that reads the benchmark
pays it once; the test suite pays it for each command it runs) and of the candidate routes
of every problem of one environment, built per problem and through one
:class:`~cors.planners.CandidateSelection` (which builds each pair's once)::

    python benchmarks/load_speed.py [--env supermarket] [--repeat 3]
"""

from __future__ import annotations

import argparse
import time

from cors.benchmark import load_problem_set
from cors.planners.candidates import CandidateSelection, candidate_routes


def cpu(fn, repeat: int) -> float:
    """The least CPU time of ``repeat`` calls of ``fn``."""
    best = float("inf")
    for _ in range(repeat):
        t0 = time.process_time()
        fn()
        best = min(best, time.process_time() - t0)
    return best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--env", default="supermarket")
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    print(f"load_problem_set(): {cpu(load_problem_set, args.repeat):.2f} s CPU")
    problems = [p.problem() for p in load_problem_set().problems if p.env == args.env]

    def per_problem():
        for p in problems:
            candidate_routes(p.map, p.start, p.goal, 3)

    def one_planner():
        planner = CandidateSelection(judge=None)
        for p in problems:
            planner.candidates(p)

    print(
        f"candidates of {len(problems)} {args.env} problems, per problem: {cpu(per_problem, 1):.2f} s CPU"
    )
    print(f"  through one CandidateSelection: {cpu(one_planner, 1):.2f} s CPU")


if __name__ == "__main__":
    main()
