"""The ``cors`` app: every command group registered in one place, and the console script's entry point.

Exit codes: 0 success; 1 no route; 2 bad input (map, ranking, arguments); 3 a benchmark run
with failed problems.
"""

from __future__ import annotations

import os
import sys

import typer

from cors.cli import maps
from cors.cli.bench import app as bench_app
from cors.cli.common import EXIT_BAD_INPUT
from cors.cli.render import render as render_command
from cors.cli.serve import serve as serve_command
from cors.errors import CorsError, clip_text

app = typer.Typer(
    help="CoRS: commonsense-grounded path planning — planner, baselines and benchmark.",
    no_args_is_help=True,
    add_completion=False,
    # Never print local variables in a traceback: they could hold an API key.
    pretty_exceptions_enable=False,
)


def _print_version(value: bool) -> None:
    if value:
        from cors import __version__

        typer.echo(f"cors {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: bool = typer.Option(
        False,
        "--version",
        is_eager=True,
        callback=_print_version,
        help="Print the version of cors and exit.",
    ),
) -> None:
    """CoRS: commonsense-grounded path planning — planner, baselines and benchmark."""


app.command()(maps.plan)
app.command()(maps.check)
app.command()(maps.export)
app.add_typer(
    bench_app,
    name="bench",
    help="The commonsense planning benchmark: build, info, plot, run, report, view, figure.",
)
app.command(
    name="render",
    help="Render the overhead camera views of every region (the 2.5D simulator).",
    context_settings={"allow_interspersed_args": True},
)(render_command)
app.command(
    name="serve",
    help="Serve CoRS over HTTP/JSON: routes, missions, observations, events (needs the serve extra).",
)(serve_command)


def main() -> None:
    """Entry point of the ``cors`` console script."""
    try:
        app()
    except KeyboardInterrupt:
        typer.echo("interrupted", err=True)
        sys.exit(130)
    except OSError as exc:
        # a file that cannot be read or written: say which, without a traceback
        where = f" ({clip_text(str(exc.filename))})" if getattr(exc, "filename", None) else ""
        typer.echo(f"error: {clip_text(str(exc.strerror or exc))}{where}", err=True)
        sys.exit(EXIT_BAD_INPUT)
    except CorsError as exc:  # a library error a command did not catch itself
        typer.echo(f"error: {clip_text(str(exc), 4000)}", err=True)
        sys.exit(EXIT_BAD_INPUT)
    except Exception as exc:  # noqa: BLE001 - no input may end in a traceback
        # A bug, not the user's fault; still one line, and never exit 1 (that means "no route").
        if os.environ.get("CORS_DEBUG"):
            raise
        typer.echo(
            f"error: internal error ({type(exc).__name__}: {clip_text(str(exc))}); please report it "
            "with the input that caused it (CORS_DEBUG=1 shows the traceback)",
            err=True,
        )
        sys.exit(EXIT_BAD_INPUT)


if __name__ == "__main__":
    main()
