"""Rewrite the generated ``map`` of floor-plan files: ``python -m cors.benchmark.regen FILE...``.

Run it after editing a floor plan's aisles, landmarks or furniture labels; it prints each
file's size and any problem the loader would report.
"""

from __future__ import annotations

import sys

from cors.benchmark.floorplan import floorplan_problems, regenerate
from cors.errors import CorsError
from cors.maps.files import read_data


def main(argv: list[str]) -> int:
    """Regenerate every file in ``argv``; exit status 1 if any still has a problem.

    A file whose map cannot be generated (or read) gets one ``error:`` line and is left as
    it was."""
    status = 0
    for arg in argv:
        try:
            regenerate(arg)
            data = read_data(arg)
        except (CorsError, OSError) as exc:
            print(f"error: {exc}", file=sys.stderr)
            status = 1
            continue
        problems = floorplan_problems(data)
        places, edges = len(data["map"]["places"]), len(data["map"]["edges"])
        print(
            f"{arg}: {places} places, {edges} edges"
            + (f"; {len(problems)} problems" if problems else "")
        )
        for p in problems:
            print(f"  - {p}")
        status = status or (1 if problems else 0)
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
