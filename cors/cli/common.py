"""What every ``cors`` command shares: exit codes, one-line errors and warnings."""

from __future__ import annotations

from pathlib import Path
from typing import NoReturn

import typer

from cors.errors import MAX_PROBLEMS_SHOWN, clip_text, one_line

EXIT_NO_ROUTE = 1
EXIT_BAD_INPUT = 2


def fail(message: str, code: int = EXIT_BAD_INPUT) -> NoReturn:
    """Print ``error: message`` on stderr and exit with ``code``."""
    typer.echo(f"error: {message}", err=True)
    raise typer.Exit(code)


def warn(message: str) -> None:
    typer.echo(f"warning: {message}", err=True)


def warn_map(map_file: Path, warnings: list[str]) -> None:
    """The map's warnings, at most :data:`~cors.errors.MAX_PROBLEMS_SHOWN` of them, then a count."""
    for w in warnings[:MAX_PROBLEMS_SHOWN]:
        warn(f"{map_file}: {clip_text(w, 500)}")
    if len(warnings) > MAX_PROBLEMS_SHOWN:
        warn(f"{map_file}: … and {len(warnings) - MAX_PROBLEMS_SHOWN} more")


def fail_line(message: str, code: int = EXIT_BAD_INPUT) -> NoReturn:
    """:func:`fail` with the message on one line, even one that lists several problems."""
    fail(one_line(message), code)
