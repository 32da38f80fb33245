"""The ``cors bench`` commands for the benchmark's content: ``build``, ``regen``, ``info``, ``plot``.

A typer sub-app (:data:`app`); ``cors/cli/root.py`` registers it as ``cors bench``. The commands
are thin: the work is in :mod:`cors.benchmark`. Errors print one ``error: …`` line on
stderr and exit with status 2.
"""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path
from typing import Annotated

import typer

from cors.cli import bench_run
from cors.cli.common import fail_line
from cors.cli.options import BenchmarkOption, DataOption
from cors.errors import CorsError, install_hint

app = typer.Typer(
    help="The commonsense planning benchmark: build, inspect and plot the problem set.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)

EXIT_BAD_INPUT = 2


@app.command()
def build(
    data: DataOption = None,
    benchmark: BenchmarkOption = None,
    out: Annotated[
        Path | None,
        typer.Option(
            "--out",
            help="Where to write the problem set "
            "(default: the data folder's problems-VERSION.json).",
        ),
    ] = None,
    explain: Annotated[
        bool,
        typer.Option(
            "--explain",
            help="First print, per environment and scenario, how many pairs fail each "
            "condition, the ρ histogram of the pairs that meet them against the bands and "
            "caps, and a hint what to change (docs/benchmark.md, 'ρ bands and shares').",
        ),
    ] = False,
) -> None:
    """Build the problem set from the data files, check every condition, and write it."""
    from cors.benchmark import build_problem_set
    from cors.benchmark.explain import explain_build
    from cors.benchmark.problems import find_manifest

    try:
        manifest = find_manifest(benchmark, data)
        if explain:
            report = explain_build(data, manifest.version)
            typer.echo(report.text(), nl=False)
            if report.problem_set is None:
                fail_line(report.error or "the build failed")
            ps = report.problem_set
        else:
            ps = build_problem_set(data, manifest.version)
    except CorsError as exc:
        fail_line(str(exc))
    path = out or manifest.problems
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(path.name + ".tmp")
        tmp.write_text(ps.to_json(), "utf-8")
        tmp.replace(path)  # never leave a half-written problem set behind
    except OSError as exc:
        fail_line(f"cannot write {path}: {exc}")
    per_env = Counter(p.env for p in ps.problems)
    envs = ", ".join(f"{name} {n}" for name, n in per_env.items())
    typer.echo(
        f"built problem set {ps.version}: {len(ps.problems)} problems ({envs}), "
        f"{len(ps.pairs())} scenario-pairs, every condition met; wrote {path}"
    )


@app.command()
def regen(
    env: Annotated[
        str | None,
        typer.Argument(help="Environment whose floor plan to regenerate (default: all)."),
    ] = None,
    data: DataOption = None,
    benchmark: BenchmarkOption = None,
) -> None:
    """Generate the map of each environment's floor plan from its aisles, write it into the
    file and check it (free floor, unique place names)."""
    from cors.benchmark.regen import describe, regenerate_data

    try:
        results = regenerate_data(data, benchmark, env)
    except (CorsError, OSError) as exc:
        fail_line(str(exc))
    for result in results:
        typer.echo(describe(result))
    failing = [r for r in results if r.problems]
    if failing:
        fail_line("; ".join(f"{r.path}: {'; '.join(r.problems)}" for r in failing))


def summary(ps) -> dict:
    """The counts ``info --json`` prints, with ρ's p10 / p50 / p90 per environment and set."""
    from cors.benchmark.problems import rho_summary

    rho = rho_summary(ps)
    envs = {}
    for name, env in ps.environments.items():
        envs[name] = {
            "places": len(env.map.places),
            "edges": env.map.graph.number_of_edges(),
            "scenarios": len(env.scenarios),
            "problems": sum(1 for p in ps.problems if p.env == name),
            "rho": rho[name],
        }
    by_type = Counter(p.scenario.type for p in ps.problems)
    by_level = Counter(p.level for p in ps.problems)
    return {
        "benchmark": ps.version,
        "rules": ps.rules,
        "problems": len(ps.problems),
        "environments": envs,
        "by_type": dict(sorted(by_type.items())),
        "by_level": dict(sorted(by_level.items())),
    }


@app.command()
def info(
    as_json: Annotated[bool, typer.Option("--json", help="Print the counts as JSON.")] = False,
    problems: Annotated[
        Path | None,
        typer.Option("--problems", help="A built problem set (default: the version's own file)."),
    ] = None,
    benchmark: BenchmarkOption = None,
    data: DataOption = None,
) -> None:
    """Counts per environment, problem type and level of abstraction, each map's size and ρ."""
    from cors.benchmark import load_problem_set

    try:
        ps = load_problem_set(problems, version=benchmark, data=data)
    except CorsError as exc:
        fail_line(str(exc))
    data = summary(ps)
    if as_json:
        typer.echo(json.dumps(data, indent=1))
        return
    typer.echo(f"problem set {ps.version} (seed {ps.seed}): {data['problems']} problems")
    for name, env in data["environments"].items():
        typer.echo(
            f"  {name:12s} {ps.environments[name].id:16s} {env['places']} places, {env['edges']} edges, "
            f"{env['scenarios']} scenarios, {env['problems']} problems"
        )
        for which, q in env["rho"].items():
            if q:
                quantiles = "  ".join(f"{k} {v:.2f}" for k, v in q.items())
                typer.echo(f"  {'':12s} ρ {which:16s} {quantiles}")
    typer.echo("  by type:  " + ", ".join(f"{k} {v}" for k, v in data["by_type"].items()))
    typer.echo("  by level: " + ", ".join(f"{k} {v}" for k, v in data["by_level"].items()))


@app.command()
def plot(
    env: Annotated[str | None, typer.Argument(help="Environment to plot (default: all).")] = None,
    out: Annotated[Path, typer.Option("--out", help="Directory for the PNG files.")] = Path(
        "bench-plots"
    ),
    benchmark: BenchmarkOption = None,
    data: DataOption = None,
) -> None:
    """One PNG per scenario: map, furniture, regions, blocked edges, shortest and reference routes."""
    from cors.benchmark import load_problem_set

    try:
        from cors.benchmark.plot import plot_scenario
    except ImportError:
        fail_line(f"plotting needs matplotlib: {install_hint('plot')}")
    try:
        ps = load_problem_set(version=benchmark, data=data)
    except CorsError as exc:
        fail_line(str(exc))
    if env is not None and env not in ps.environments:
        fail_line(f"unknown environment {env!r}; choose one of: {', '.join(ps.environments)}")
    out.mkdir(parents=True, exist_ok=True)
    written = 0
    for name, environment in ps.environments.items():
        if env is not None and name != env:
            continue
        for scn in environment.scenarios:
            path = out / f"{name}-s{scn.number}.png"
            plot_scenario(environment, scn, path)
            written += 1
    typer.echo(f"wrote {written} plots to {out}")


# Running planners and reading runs (cors/cli/bench_run.py)
app.command("run")(bench_run.run)
app.command("report")(bench_run.report)
app.command("view")(bench_run.view)
app.command("batch-import")(bench_run.batch_import)
app.add_typer(bench_run.figure_app, name="figure")
