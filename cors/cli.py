"""The ``cors`` command line: thin wrappers over the library, one sub-command per job.

Exit codes: 0 success; 1 no route; 2 bad input (map, ranking, arguments).
"""

from __future__ import annotations

import asyncio
import json
import os
import sys
from pathlib import Path
from typing import Annotated, Any, NoReturn

import typer

from cors.errors import MAX_PROBLEMS_SHOWN, CorsError, clip_text
from cors.mapfile import load_map
from cors.nav2 import EDGE_TYPES, map_to_geojson, route_feature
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


def warn_map(map_file: Path, warnings: list[str]) -> None:
    """The map's warnings, at most :data:`~cors.errors.MAX_PROBLEMS_SHOWN` of them, then a count."""
    for w in warnings[:MAX_PROBLEMS_SHOWN]:
        warn(f"{map_file}: {clip_text(w, 500)}")
    if len(warnings) > MAX_PROBLEMS_SHOWN:
        warn(f"{map_file}: … and {len(warnings) - MAX_PROBLEMS_SHOWN} more")


@app.command()
def plan(
    map_file: Annotated[Path, typer.Argument(metavar="MAP", help="Map file (YAML, JSON or Nav2 GeoJSON).")],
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
    as_geojson: Annotated[
        bool, typer.Option("--geojson", help="Print the route as one GeoJSON Feature (a LineString).")
    ] = False,
    regions: Annotated[
        Path | None, typer.Option(help="A separate regions file (GeoJSON polygons or a CoRS 'regions:' part).")
    ] = None,
) -> None:
    """Plan a route on a map: by a given ranking, or with a named planner.

    The oracle and reference planners take the ranking given with --ranking as the
    problem's reference ranking. CoRS and the other model-based planners read each
    region's text and the --instruction, and ask the --model.
    """
    from cors.lineup import MODEL_PLANNER_NAMES, ModelOptions, build_lineup

    if as_json and as_geojson:
        fail("--json and --geojson do not go together; give one of them")
    try:
        tmap = load_map(map_file, regions=regions)
        warn_map(map_file, tmap.warnings)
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
    if as_geojson:
        typer.echo(json.dumps(route_feature(tmap, result.route and result.route.places, _plan_summary(result))))
    else:
        _print_plan(result, getattr(chosen, "label", chosen.name), as_json)
    if result.status == "no_route":
        typer.echo(f"error: no route from {start!r} to {goal!r} on {map_file}", err=True)
        raise typer.Exit(EXIT_NO_ROUTE)


def _plan_summary(result: PlanResult) -> dict[str, Any]:
    route = result.route
    return {
        "length": None if route is None else round(route.length, 6),
        "inside": {} if route is None else {r: round(m, 6) for r, m in sorted(route.inside.items())},
        "ranking": None if result.ranking is None else result.ranking.to_json(),
        "status": result.status,
        "planner": result.planner,
    }


def _print_plan(result: PlanResult, label: str, as_json: bool) -> None:
    route = result.route
    if as_json:
        out: dict[str, Any] = {"route": None if route is None else list(route.places), **_plan_summary(result)}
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
    map_file: Annotated[Path, typer.Argument(metavar="MAP", help="Map file (YAML, JSON or Nav2 GeoJSON).")],
    regions: Annotated[
        Path | None, typer.Option(help="A separate regions file (GeoJSON polygons or a CoRS 'regions:' part).")
    ] = None,
) -> None:
    """Validate a map file and say what is wrong with it, or summarise it."""
    try:
        tmap = load_map(map_file, regions=regions)
    except CorsError as exc:
        fail(str(exc))
    warn_map(map_file, tmap.warnings)
    n_edges = tmap.number_of_edges()
    counts = ", ".join(
        _count(n, what)
        for n, what in ((len(tmap.places), "place"), (n_edges, "edge"), (len(tmap.region_ids), "region"))
    )
    typer.echo(f"{map_file}: ok — {counts}")


def _count(n: int, noun: str) -> str:
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"


EXPORT_FORMATS = ("nav2",)


@app.command()
def export(
    fmt: Annotated[str, typer.Argument(metavar="FORMAT", help=f"Output format: {', '.join(EXPORT_FORMATS)}.")],
    map_file: Annotated[Path, typer.Argument(metavar="MAP", help="Map file (YAML, JSON or Nav2 GeoJSON).")],
    out: Annotated[Path, typer.Option("--out", "-o", help="The file to write.")],
    regions: Annotated[
        Path | None, typer.Option(help="A separate regions file (GeoJSON polygons or a CoRS 'regions:' part).")
    ] = None,
) -> None:
    """Write a map in another format: nav2 is a Nav2 Route Server GeoJSON route graph."""
    if fmt not in EXPORT_FORMATS:
        fail(f"no export format {fmt!r}; the formats are {', '.join(EXPORT_FORMATS)}")
    try:
        tmap = load_map(map_file, regions=regions)
    except CorsError as exc:
        fail(str(exc))
    warn_map(map_file, tmap.warnings)
    data = map_to_geojson(tmap, base_dir=out.resolve().parent)
    out.write_text(json.dumps(data, indent=2, allow_nan=False) + "\n", encoding="utf-8")
    n_edges = sum(1 for f in data["features"] if f["geometry"]["type"] in EDGE_TYPES)
    typer.echo(f"{out}: {len(tmap.places)} nodes, {n_edges} edges, {len(tmap.region_ids)} regions")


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
