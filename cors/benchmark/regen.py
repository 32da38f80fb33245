"""Generate the ``map`` of floor plans from their aisles: ``cors bench regen [ENV] --data DIR``.

Run it after editing a floor plan's aisles, landmarks or furniture labels. The command
(:mod:`cors.cli.bench`) calls :func:`regenerate_data`, which rewrites the map of each (or the
named) environment of a data folder and checks the result as loading will (free floor, unique
names). ``python -m cors.benchmark.regen FILE...`` does the same for floor-plan files named
by path, and stays as an alias.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass, field
from pathlib import Path

from cors.benchmark.errors import BenchmarkError
from cors.benchmark.floorplan import floorplan_problems, regenerate
from cors.errors import CorsError
from cors.maps.files import read_data


@dataclass(frozen=True)
class Regenerated:
    """One floor plan after :func:`regenerate_file`: its map's size, whether the text changed,
    and the problems loading would still report (empty: it loads)."""

    path: Path
    places: int
    edges: int
    changed: bool
    problems: list[str] = field(default_factory=list)


def regenerate_file(path: str | Path) -> Regenerated:
    """Rewrite the ``map`` of the floor-plan file at ``path`` and check it.

    Raises :class:`~cors.errors.CorsError` (the file left as it was) when no map can be
    generated, e.g. two places would get the same name."""
    path = Path(path)
    before = path.read_text("utf-8")
    regenerate(path)
    data = read_data(path)
    return Regenerated(
        path,
        len(data["map"]["places"]),
        len(data["map"]["edges"]),
        path.read_text("utf-8") != before,
        floorplan_problems(data),
    )


def regenerate_data(
    data: str | Path | None = None, version: str | None = None, env: str | None = None
) -> list[Regenerated]:
    """Regenerate the floor plan of every environment of a data folder's manifest (default:
    the shipped data), or of the one named ``env``; in the manifest's order."""
    from cors.benchmark.problems import find_manifest

    manifest = find_manifest(version, data)
    names = manifest.environments
    if env is not None:
        if env not in names:
            raise BenchmarkError(
                f"{manifest.path}: no environment {env!r}; environments: {', '.join(names)}"
            )
        names = [env]
    out = []
    for name in names:
        path = manifest.root / name / manifest.floorplan
        if not path.is_file():
            raise BenchmarkError(f"{manifest.path}: environment {name!r} has no floor plan {path}")
        out.append(regenerate_file(path))
    return out


def describe(result: Regenerated) -> str:
    """What one regeneration did, as the command prints it: ``FILE: 49 places, 57 edges …``."""
    what = "map rewritten" if result.changed else "map unchanged"
    text = f"{result.path}: {result.places} places, {result.edges} edges; {what}"
    return text + (f"; {len(result.problems)} problems" if result.problems else "")


def main(argv: list[str]) -> int:
    """Regenerate every file in ``argv``; exit status 1 if any still has a problem.

    A file whose map cannot be generated (or read) gets one ``error:`` line and is left as
    it was."""
    status = 0
    for arg in argv:
        try:
            result = regenerate_file(arg)
        except (CorsError, OSError) as exc:
            print(f"error: {exc}", file=sys.stderr)
            status = 1
            continue
        print(
            f"{arg}: {result.places} places, {result.edges} edges"
            + (f"; {len(result.problems)} problems" if result.problems else "")
        )
        for p in result.problems:
            print(f"  - {p}")
        status = status or (1 if result.problems else 0)
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
