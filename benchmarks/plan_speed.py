"""How fast the planners without a model solve the benchmark, and how many rounds CoRS's sort takes.

    python benchmarks/plan_speed.py [--repeat N]

Prints, per planner, the time per problem (search, and for CoRS with the reference judge
also the sort), and for the sort the rounds and questions per problem. Figures, not
assertions: timing belongs here, never in a test.
"""

from __future__ import annotations

import argparse
import asyncio
import statistics
import time

from cors.benchmark import load_problem_set
from cors.planners import make_planner


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--repeat", type=int, default=3, help="runs per planner; the best is reported"
    )
    args = parser.parse_args()
    t0 = time.perf_counter()
    ps = load_problem_set()
    print(f"load_problem_set: {time.perf_counter() - t0:.2f} s ({len(ps.problems)} problems)")
    for name in ("shortest", "uniform", "oracle", "reference"):
        planner = make_planner(name)
        problems = ps.problems if planner.reads_instruction else [g[0] for g in ps.pairs()]
        best = float("inf")
        results = []
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            results = [asyncio.run(planner.plan(p.problem())) for p in problems]
            best = min(best, time.perf_counter() - t0)
        line = f"{name:<10} {len(problems):>5} problems  {best:6.2f} s  {1000 * best / len(problems):6.2f} ms/problem"
        if results and results[0].judgments:
            rounds = [r.rounds for r in results]
            questions = [len(r.judgments) for r in results]
            line += (
                f"  sort: {statistics.mean(rounds):.2f} rounds (max {max(rounds)}), "
                f"{statistics.mean(questions):.2f} questions per problem (max {max(questions)})"
            )
        print(line)


if __name__ == "__main__":
    main()
