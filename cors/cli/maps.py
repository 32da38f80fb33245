"""``cors plan``, ``cors check`` and ``cors export``: a route on a map, a map checked, a map written.

Thin wrappers over :mod:`cors.maps` and :mod:`cors.planners`; registered in :mod:`cors.cli.root`.
"""

from __future__ import annotations

import asyncio
import json
from pathlib import Path
from typing import Annotated, Any

import typer

from cors.cli.common import EXIT_NO_ROUTE, fail, warn_map
from cors.core.ranking import as_ranking
from cors.errors import CorsError
from cors.maps.files import load_map
from cors.maps.nav2 import EDGE_TYPES, graph_counts, map_to_geojson, nav2_route, route_feature
from cors.planners import FixedRanking, Planner, PlanResult, Problem
from cors.planners.registry import help_line, planner_names, planner_spec


def plan(
    map_file: Annotated[
        Path, typer.Argument(metavar="MAP", help="Map file (YAML, JSON or Nav2 GeoJSON).")
    ],
    start: Annotated[str, typer.Option("--start", "-s", help="Start place id.")],
    goal: Annotated[str, typer.Option("--goal", "-g", help="Goal place id.")],
    ranking: Annotated[
        str | None,
        typer.Option(help="Plan on this ranking, e.g. 'box = ladder > len > sticker'."),
    ] = None,
    planner: Annotated[
        str | None,
        typer.Option(help=f"Planner by name: {help_line()} (default: shortest)."),
    ] = None,
    instruction: Annotated[
        str, typer.Option(help="The instruction, for planners that read it.")
    ] = "",
    model: Annotated[
        str | None,
        typer.Option(
            help=f"Model for {'/'.join(planner_names(needs_model=True))}, e.g. anthropic:claude-haiku-4-5."
        ),
    ] = None,
    base_url: Annotated[str | None, typer.Option(help="The model provider's base URL.")] = None,
    cache: Annotated[
        str | None, typer.Option(help="Model answer cache (default ~/.cache/cors/models.sqlite).")
    ] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
    as_geojson: Annotated[
        bool,
        typer.Option("--geojson", help="Print the route as one GeoJSON Feature (a LineString)."),
    ] = False,
    regions: Annotated[
        Path | None,
        typer.Option(help="A separate regions file (GeoJSON polygons or a CoRS 'regions:' part)."),
    ] = None,
) -> None:
    """Plan a route on a map: by a given ranking, or with a named planner.

    The oracle and reference planners take the ranking given with --ranking as the
    problem's reference ranking. CoRS and the other model-based planners read each
    region's text and the --instruction, and ask the --model.
    """
    if as_json and as_geojson:
        fail("--json and --geojson do not go together; give one of them")
    model_planners = planner_names(needs_model=True)
    try:
        tmap = load_map(map_file, regions=regions)
        warn_map(map_file, tmap.warnings)
        reference = None
        if planner is None:
            if model is not None:
                fail(f"--model needs a --planner that uses it: {', '.join(model_planners)}")
            chosen: Planner = (
                FixedRanking(ranking) if ranking is not None else planner_spec("shortest").make()
            )
            label = "given ranking" if ranking is not None else planner_spec("shortest").label
        else:
            try:
                spec = planner_spec(planner)
            except ValueError as exc:
                fail(str(exc))
            label = spec.label
            if spec.needs_model:
                if ranking is not None:
                    fail(
                        f"--ranking and --planner {planner} do not go together; the {planner} planner ranks by itself"
                    )
                from cors.judges.lineup import build_lineup
                from cors.models.options import ModelOptions

                lineup = build_lineup(
                    [planner], ModelOptions(model=model, base_url=base_url, cache=cache)
                )
                chosen = lineup.planners[planner]
                label = f"{spec.label} ({lineup.judge.name})"
            else:
                if model is not None:
                    fail(
                        f"the {planner} planner asks no model; --model is for {', '.join(model_planners)}"
                    )
                chosen = spec.make()
                if chosen.needs_reference:
                    if ranking is None:
                        fail(
                            f"the {planner} planner needs the reference ranking: add --ranking SPEC"
                        )
                    reference = as_ranking(ranking)
                    reference.check_regions(tmap.region_ids)
                elif ranking is not None:
                    fail(f"--ranking and --planner {planner} do not go together; give one of them")
        problem = Problem(tmap, start, goal, instruction, reference=reference)
        result = asyncio.run(chosen.plan(problem))
    except CorsError as exc:
        fail(str(exc))
    if as_geojson:
        typer.echo(
            json.dumps(
                route_feature(tmap, result.route and result.route.places, _plan_summary(result))
            )
        )
    else:
        shown = None if result.route is None else nav2_route(tmap, result.route.places).places
        _print_plan(result, shown, label, as_json)
    if result.status == "no_route":
        typer.echo(f"error: no route from {start!r} to {goal!r} on {map_file}", err=True)
        raise typer.Exit(EXIT_NO_ROUTE)


def _plan_summary(result: PlanResult) -> dict[str, Any]:
    route = result.route
    return {
        "length": None if route is None else round(route.length, 6),
        "inside": {}
        if route is None
        else {r: round(m, 6) for r, m in sorted(route.inside.items())},
        "ranking": None if result.ranking is None else result.ranking.to_json(),
        "status": str(result.status),
        "planner": result.planner,
    }


def _print_plan(
    result: PlanResult, shown: tuple[Any, ...] | None, label: str, as_json: bool
) -> None:
    """Print a plan: ``shown`` are the route's places as a user sees them (no virtual places)."""
    route = result.route
    if as_json:
        out: dict[str, Any] = {"route": None if shown is None else list(shown)}
        out.update(_plan_summary(result))
        if result.upper_bound:
            out["upper_bound"] = True
        if result.judgments:
            out["judgments"] = [j.to_json() for j in result.judgments]
            out["calls"] = result.calls
            out["usage"] = dict(result.usage)
        typer.echo(json.dumps(out))
        return
    if route is None or shown is None:
        return
    rows = [
        ("planner", label),
        ("route", " → ".join(str(p) for p in shown)),
        ("length", f"{route.length:.2f} m"),
        (
            "inside",
            ", ".join(f"{r} {m:.2f} m" for r, m in sorted(route.inside.items()))
            or "no region crossed",
        ),
        ("ranking", str(result.ranking) if result.ranking is not None else "none (length alone)"),
    ]
    if result.judgments:
        cost = (result.usage or {}).get("cost")
        rows.append(
            (
                "model",
                f"{result.calls} calls, {result.rounds} rounds"
                + (f", ${cost:.4f}" if cost else "")
                + (f", {result.fallbacks} fallbacks" if result.fallbacks else ""),
            )
        )
    for key, value in rows:
        typer.echo(f"{key:<8} {value}")
    for j in result.judgments:
        typer.echo(f"  {j.kind:<12} {' vs '.join(j.regions):<24} {j.answer:<7} {j.reason}")


def check(
    map_file: Annotated[
        Path, typer.Argument(metavar="MAP", help="Map file (YAML, JSON or Nav2 GeoJSON).")
    ],
    regions: Annotated[
        Path | None,
        typer.Option(help="A separate regions file (GeoJSON polygons or a CoRS 'regions:' part)."),
    ] = None,
) -> None:
    """Validate a map file and say what is wrong with it, or summarise it."""
    try:
        tmap = load_map(map_file, regions=regions)
    except CorsError as exc:
        fail(str(exc))
    warn_map(map_file, tmap.warnings)
    nav2 = graph_counts(tmap)
    if nav2 is not None:  # counted as Nav2 counts them, virtual places left out
        counts = ", ".join(
            (
                _count(nav2.nodes, "node"),
                f"{_count(nav2.edges, 'edge')} ({nav2.oneway} one-way)",
                _count(nav2.regions, "region"),
            )
        )
        typer.echo(f"{map_file}: ok — a Nav2 route graph: {counts}")
        return
    n_edges = tmap.number_of_edges()
    counts = ", ".join(
        _count(n, what)
        for n, what in (
            (len(tmap.places), "place"),
            (n_edges, "edge"),
            (len(tmap.region_ids), "region"),
        )
    )
    typer.echo(f"{map_file}: ok — {counts}")


def _count(n: int, noun: str) -> str:
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"


EXPORT_FORMATS = ("nav2",)


def export(
    fmt: Annotated[
        str, typer.Argument(metavar="FORMAT", help=f"Output format: {', '.join(EXPORT_FORMATS)}.")
    ],
    map_file: Annotated[
        Path, typer.Argument(metavar="MAP", help="Map file (YAML, JSON or Nav2 GeoJSON).")
    ],
    out: Annotated[Path, typer.Option("--out", "-o", help="The file to write.")],
    regions: Annotated[
        Path | None,
        typer.Option(help="A separate regions file (GeoJSON polygons or a CoRS 'regions:' part)."),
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
    kinds = [f["geometry"]["type"] for f in data["features"]]
    n_nodes, n_edges = kinds.count("Point"), sum(kinds.count(kind) for kind in EDGE_TYPES)
    n_regions = len(tmap.region_ids)
    counts = (_count(n_nodes, "node"), _count(n_edges, "edge"), _count(n_regions, "region"))
    typer.echo(f"{out}: {', '.join(counts)}")
