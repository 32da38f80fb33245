"""The ``cors`` command line: thin wrappers over the library, one sub-command per job.

Exit codes: 0 success; 1 no route; 2 bad input (map, ranking, arguments).
"""

from __future__ import annotations

import asyncio
import json
import sys
from pathlib import Path
from typing import Annotated, Any, NoReturn

import typer

from cors.errors import CorsError
from cors.mapfile import load_map
from cors.planners import PLANNERS, FixedRanking, Planner, PlanResult, Problem, make_planner
from cors.ranking import as_ranking

app = typer.Typer(
    help="CoRS: commonsense-grounded path planning — planner, baselines and benchmark.",
    no_args_is_help=True,
    add_completion=False,
    # Never print local variables in a traceback: they could hold an API key.
    pretty_exceptions_enable=False,
)

EXIT_NO_ROUTE = 1
EXIT_BAD_INPUT = 2


def fail(message: str, code: int = EXIT_BAD_INPUT) -> NoReturn:
    """Print ``error: message`` on stderr and exit with ``code``."""
    typer.echo(f"error: {message}", err=True)
    raise typer.Exit(code)


def warn(message: str) -> None:
    typer.echo(f"warning: {message}", err=True)


@app.command()
def plan(
    map_file: Annotated[Path, typer.Argument(metavar="MAP", help="Map file (YAML or JSON).")],
    start: Annotated[str, typer.Option("--start", "-s", help="Start place id.")],
    goal: Annotated[str, typer.Option("--goal", "-g", help="Goal place id.")],
    ranking: Annotated[
        str | None,
        typer.Option(help="Plan on this ranking, e.g. 'box = ladder > len > sticker'."),
    ] = None,
    planner: Annotated[
        str | None,
        typer.Option(
            help=f"Planner by name: {', '.join(PLANNERS)}; with --model also "
            "cors, absolute, direct, candidates (default: shortest)."
        ),
    ] = None,
    instruction: Annotated[str, typer.Option(help="The instruction, for planners that read it.")] = "",
    model: Annotated[
        str | None, typer.Option(help="Model for cors/absolute/direct/candidates, e.g. anthropic:claude-haiku-4-5.")
    ] = None,
    base_url: Annotated[str | None, typer.Option(help="The model provider's base URL.")] = None,
    cache: Annotated[str | None, typer.Option(help="Model answer cache (default ~/.cache/cors/models.sqlite).")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
) -> None:
    """Plan a route on a map: by a given ranking, or with a named planner.

    The oracle and reference planners take the ranking given with --ranking as the
    problem's reference ranking. CoRS and the other model-based planners read each
    region's text and the --instruction, and ask the --model.
    """
    from cors.lineup import MODEL_PLANNER_NAMES, ModelOptions, build_lineup

    try:
        tmap = load_map(map_file)
        for w in tmap.warnings:
            warn(f"{map_file}: {w}")
        reference = None
        if planner is None:
            if model is not None:
                fail("--model needs a --planner that uses it: cors, absolute, direct or candidates")
            chosen: Planner = FixedRanking(ranking) if ranking is not None else make_planner("shortest")
        elif planner in MODEL_PLANNER_NAMES:
            if ranking is not None:
                fail(f"--ranking and --planner {planner} do not go together; the {planner} planner ranks by itself")
            options = ModelOptions(model=model, base_url=base_url, cache=cache)
            chosen = build_lineup([planner], options).planners[planner]
        else:
            try:
                chosen = make_planner(planner)
            except ValueError as exc:
                fail(f"{exc}, or with --model: {', '.join(MODEL_PLANNER_NAMES)}")
            if chosen.needs_reference:
                if ranking is None:
                    fail(f"the {planner} planner needs the reference ranking: add --ranking SPEC")
                reference = as_ranking(ranking)
                reference.check_regions(tmap.region_ids)
            elif ranking is not None:
                fail(f"--ranking and --planner {planner} do not go together; give one of them")
        problem = Problem(tmap, start, goal, instruction, reference=reference)
        result = asyncio.run(chosen.plan(problem))
    except CorsError as exc:
        fail(str(exc))
    _print_plan(result, getattr(chosen, "label", chosen.name), as_json)
    if result.status == "no_route":
        typer.echo(f"error: no route from {start!r} to {goal!r} on {map_file}", err=True)
        raise typer.Exit(EXIT_NO_ROUTE)


def _print_plan(result: PlanResult, label: str, as_json: bool) -> None:
    route = result.route
    if as_json:
        out: dict[str, Any] = {
            "route": None if route is None else list(route.places),
            "length": None if route is None else round(route.length, 6),
            "inside": {} if route is None else {r: round(m, 6) for r, m in sorted(route.inside.items())},
            "ranking": None if result.ranking is None else result.ranking.to_json(),
            "status": result.status,
            "planner": result.planner,
        }
        if result.upper_bound:
            out["upper_bound"] = True
        if result.judgments:
            out["judgments"] = [j.to_json() for j in result.judgments]
            out["calls"] = result.calls
            out["usage"] = dict(result.usage)
        typer.echo(json.dumps(out))
        return
    if route is None:
        return
    rows = [
        ("planner", label),
        ("route", " → ".join(str(p) for p in route.places)),
        ("length", f"{route.length:.2f} m"),
        (
            "inside",
            ", ".join(f"{r} {m:.2f} m" for r, m in sorted(route.inside.items())) or "no region crossed",
        ),
        ("ranking", str(result.ranking) if result.ranking is not None else "none (length alone)"),
    ]
    if result.judgments:
        cost = (result.usage or {}).get("cost")
        rows.append(
            ("model", f"{result.calls} calls, {result.rounds} rounds" + (f", ${cost:.4f}" if cost else "")
             + (f", {result.fallbacks} fallbacks" if result.fallbacks else ""))
        )
    for key, value in rows:
        typer.echo(f"{key:<8} {value}")
    for j in result.judgments:
        typer.echo(f"  {j.kind:<12} {' vs '.join(j.regions):<24} {j.answer:<7} {j.reason}")


@app.command()
def check(
    map_file: Annotated[Path, typer.Argument(metavar="MAP", help="Map file (YAML or JSON).")],
) -> None:
    """Validate a map file and say what is wrong with it, or summarise it."""
    try:
        tmap = load_map(map_file)
    except CorsError as exc:
        fail(str(exc))
    for w in tmap.warnings:
        warn(f"{map_file}: {w}")
    n_edges = tmap.graph.number_of_edges()
    typer.echo(
        f"{map_file}: ok — {len(tmap.places)} places, {n_edges} edges, {len(tmap.region_ids)} regions"
    )


from cors.bench_cli import app as bench_app  # noqa: E402

app.add_typer(bench_app, name="bench", help="The commonsense planning benchmark: build, info, plot, run, report, view, figure.")

from cors.sim_cli import render as render_command  # noqa: E402

app.command(
    name="render",
    help="Render the overhead camera views of every region (the 2.5D simulator).",
    context_settings={"allow_interspersed_args": True},
)(render_command)


def main() -> None:
    """Entry point of the ``cors`` console script."""
    try:
        app()
    except KeyboardInterrupt:
        typer.echo("interrupted", err=True)
        sys.exit(130)
    except OSError as exc:
        # a file that cannot be read or written: say which, without a traceback
        where = f" ({exc.filename})" if getattr(exc, "filename", None) else ""
        typer.echo(f"error: {exc.strerror or exc}{where}", err=True)
        sys.exit(EXIT_BAD_INPUT)


if __name__ == "__main__":
    main()
