"""Options that several commands take, declared once.

* ``--benchmark`` and ``--data``, which every ``cors bench`` command takes: a command passes
  them to :func:`cors.benchmark.load_problem_set` (or
  :func:`~cors.benchmark.build_problem_set`), the one place they are resolved;
* the model options that ``cors bench run`` and ``cors serve`` share (they become a
  :class:`cors.models.options.ModelOptions`).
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

BaseUrlOption = Annotated[
    str | None,
    typer.Option(help="Provider base URL (else ANTHROPIC_BASE_URL / OPENAI_BASE_URL)."),
]
MaxTokensFieldOption = Annotated[
    str | None, typer.Option(help="openai: max_tokens or max_completion_tokens.")
]
DescriberBaseUrlOption = Annotated[
    str | None,
    typer.Option(help="Base URL for the describer's provider (default: --base-url)."),
]
CacheOption = Annotated[
    str | None,
    typer.Option(
        help="Model answer cache (SQLite; default $CORS_CACHE or ~/.cache/cors/models.sqlite)."
    ),
]
TimeoutOption = Annotated[float, typer.Option(help="Seconds per model request attempt.")]
MaxTokensOption = Annotated[int, typer.Option(min=1, help="Max output tokens per answer.")]
TemperatureOption = Annotated[
    float | None, typer.Option(help="Sampling temperature (default: the provider's).")
]
ThinkingOption = Annotated[
    int | None, typer.Option(help="Extended thinking budget in tokens (default: off).")
]
BothOrdersOption = Annotated[
    bool, typer.Option(help="Ask every Compare in both orders; disagreement is a tie.")
]

__all__ = [
    "BaseUrlOption",
    "BenchmarkOption",
    "BothOrdersOption",
    "CacheOption",
    "DataOption",
    "DescriberBaseUrlOption",
    "MaxTokensFieldOption",
    "MaxTokensOption",
    "TemperatureOption",
    "ThinkingOption",
    "TimeoutOption",
]
