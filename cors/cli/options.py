"""The ``--benchmark`` and ``--data`` options every ``cors bench`` command takes.

A command passes them to :func:`cors.benchmark.load_problem_set` (or
:func:`~cors.benchmark.build_problem_set`), the one place they are resolved.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

BenchmarkOption = Annotated[
    str | None,
    typer.Option(
        "--benchmark",
        help="Benchmark version: v1 or v2 (default: v2, or the --data folder's benchmark.yaml).",
    ),
]
DataOption = Annotated[
    Path | None,
    typer.Option(
        "--data",
        help="A data folder (benchmark.yaml and one folder per environment) to use instead of "
        "the shipped one; see docs/floorplan-format.md.",
    ),
]

__all__ = ["BenchmarkOption", "DataOption"]
