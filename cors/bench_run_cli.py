"""``cors bench`` commands that run planners and read runs: run, report, view, figure.

They are registered on the ``cors bench`` app in :mod:`cors.bench_cli`. Each parses its
arguments, calls the library, and prints progress; the work lives in ``cors.benchmark``.
"""

from __future__ import annotations

import asyncio
import functools
import http.server
import json
import threading
from pathlib import Path
from typing import Annotated

import typer

from cors.errors import CorsError

EXIT_BAD_INPUT = 2


def _fail(message: str) -> None:
    typer.echo(f"error: {message}", err=True)
    raise typer.Exit(EXIT_BAD_INPUT)


def _split(value: str | None) -> list[str]:
    return [v.strip() for v in (value or "").split(",") if v.strip()]


def run(
    planners: Annotated[str, typer.Option(help="Comma-separated planner names, e.g. shortest,uniform,oracle,reference.")],
    out: Annotated[Path, typer.Option(help="Run directory: results.jsonl, summary.json, run.json.")],
    envs: Annotated[str | None, typer.Option(help="Comma-separated environments (default: all).")] = None,
    jobs: Annotated[int, typer.Option(min=1, help="Problems planned at once.")] = 4,
    quiet: Annotated[bool, typer.Option("--quiet", "-q", help="No progress bar.")] = False,
) -> None:
    """Run planners on the benchmark; resumable: run again with the same --out to go on."""
    from cors.benchmark import load_problem_set
    from cors.benchmark.runner import run_benchmark
    from cors.planners import make_planner

    names = _split(planners)
    if not names:
        _fail("--planners is empty; e.g. --planners shortest,uniform,oracle,reference")
    try:
        chosen = {name: make_planner(name) for name in names}
    except ValueError as exc:
        _fail(str(exc))
    try:
        problem_set = load_problem_set()
        result = asyncio.run(_run_with_progress(run_benchmark, problem_set, chosen, out, _split(envs) or None, jobs, quiet))
    except CorsError as exc:
        _fail(str(exc))
    typer.echo(f"{out}: {result.done} records written, {result.skipped} already done")
    typer.echo(_summary_lines(result.summary))


async def _run_with_progress(run_benchmark, problem_set, planners, out, envs, jobs, quiet):
    if quiet:
        return await run_benchmark(problem_set, planners, out, envs=envs, jobs=jobs)
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

    stats = {"calls": 0, "cost": 0.0}
    with Progress(
        TextColumn("[bold]bench run"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
        TimeRemainingColumn(), TextColumn("{task.fields[info]}"), transient=False,
    ) as bar:
        task = bar.add_task("run", total=None, info="")

        def progress(done, total, record):
            if record is not None:
                trace = record.get("trace", {})
                stats["calls"] += trace.get("calls", 0)
                cost = (trace.get("usage") or {}).get("cost")
                if cost:
                    stats["cost"] += cost
            info = f"calls {stats['calls']}" + (f" · ${stats['cost']:.4f}" if stats["cost"] else "")
            bar.update(task, total=total, completed=done, info=info)

        return await run_benchmark(problem_set, planners, out, envs=envs, jobs=jobs, progress=progress)


def _summary_lines(summary) -> str:
    from cors.benchmark.report import LABELS, ordered_planners

    lines = []
    for planner in ordered_planners(list(summary["planners"])):
        s = summary["planners"][planner]["all"]
        def fmt(x):
            return "–" if x is None else f"{x:.1f}"
        lines.append(
            f"  {LABELS.get(planner, planner):<40} BM {fmt(s['behavior_match']):>5}  CV {fmt(s['critical_violation']):>5}"
            f"  OC {fmt(s['over_conservatism']):>5}  n={s['n']}"
        )
    return "\n".join(lines)


def report(
    dirs: Annotated[list[Path], typer.Argument(metavar="DIR...", help="Run directories; several give Table II.")],
    fmt: Annotated[str, typer.Option("--format", help="md, latex or csv.")] = "md",
    ci: Annotated[bool, typer.Option("--ci/--no-ci", help="95 % cluster bootstrap intervals.")] = True,
    reps: Annotated[int, typer.Option(min=100, help="Bootstrap resamples.")] = 2000,
) -> None:
    """Print Table I (with intervals), model use, and across runs Table II."""
    from cors.benchmark.report import FORMATS
    from cors.benchmark.report import report as make_report

    if fmt not in FORMATS:
        _fail(f"unknown format {fmt!r}; choose one of {', '.join(FORMATS)}")
    try:
        typer.echo(make_report(dirs, fmt, ci=ci, reps=reps), nl=False)
    except CorsError as exc:
        _fail(str(exc))


def view(
    run_dir: Annotated[Path, typer.Argument(metavar="DIR", help="Run directory.")],
    out: Annotated[Path | None, typer.Option(help="HTML file to write (default DIR/viewer.html).")] = None,
    images: Annotated[Path | None, typer.Option(help="A 'cors render' output directory whose images to show.")] = None,
    serve: Annotated[bool, typer.Option(help="Also serve it on http://127.0.0.1:PORT until Ctrl-C.")] = False,
    port: Annotated[int, typer.Option(help="Port for --serve.")] = 8765,
) -> None:
    """Write one self-contained HTML page to browse every problem, route and judgment."""
    from cors.benchmark import load_problem_set
    from cors.benchmark.runner import load_results
    from cors.benchmark.viewer import build_viewer, viewer_data

    try:
        records = load_results(run_dir)
        data = viewer_data(records, load_problem_set(), images=_render_index(images) if images else None)
    except CorsError as exc:
        _fail(str(exc))
    target = out or run_dir / "viewer.html"
    target.write_text(build_viewer(data, title=f"CoRS run {run_dir}"), "utf-8")
    typer.echo(f"wrote {target} ({len(data['problems'])} problems, {len(records)} records)")
    if serve:
        handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(target.parent))
        with http.server.ThreadingHTTPServer(("127.0.0.1", port), handler) as httpd:
            typer.echo(f"serving on http://127.0.0.1:{port}/{target.name} — Ctrl-C to stop")
            thread = threading.Thread(target=httpd.serve_forever, daemon=True)
            thread.start()
            try:
                thread.join()
            except KeyboardInterrupt:
                httpd.shutdown()


def _render_index(images_dir: Path) -> dict[tuple[str, str], list[str]]:
    """(scenario id, region id) → image paths, from a ``cors render`` index.json."""
    index_path = images_dir / "index.json"
    try:
        index = json.loads(index_path.read_text("utf-8"))
    except (OSError, ValueError) as exc:
        raise CorsError(f"{index_path}: cannot read the render index ({exc})") from None
    out: dict[tuple[str, str], list[str]] = {}
    for scenario_id, regions in (index.get("scenarios") or {}).items():
        for region_id, entry in regions.items():
            files = entry.get("images", entry) if isinstance(entry, dict) else entry
            out[(scenario_id, region_id)] = [str(images_dir / f) for f in files]
    return out


figure_app = typer.Typer(help="The paper's figures from a run.", no_args_is_help=True)


@figure_app.command("types")
def figure_types(
    run_dir: Annotated[Path, typer.Argument(metavar="DIR")],
    out: Annotated[Path, typer.Option(help="Output file: .png, .svg or .pdf.")] = Path("problem_types.png"),
) -> None:
    """Behaviour match by problem type and abstraction level (the paper's Fig. 4)."""
    from cors.benchmark.figures import problem_type_figure
    from cors.benchmark.runner import load_results

    try:
        typer.echo(f"wrote {problem_type_figure(load_results(run_dir), out)}")
    except CorsError as exc:
        _fail(str(exc))


@figure_app.command("case")
def figure_case(
    run_dir: Annotated[Path, typer.Argument(metavar="DIR")],
    problem: Annotated[str, typer.Option(help="Problem id, e.g. hospital-v1/s7/p00/coarse-0.")],
    out: Annotated[Path | None, typer.Option(help="Output file: .png, .svg or .pdf.")] = None,
    images: Annotated[Path | None, typer.Option(help="A 'cors render' output directory.")] = None,
) -> None:
    """A case study in the style of the paper's Fig. 5: routes, ranking and region images."""
    from cors.benchmark import load_problem_set
    from cors.benchmark.figures import case_figure
    from cors.benchmark.runner import load_results

    target = out or Path(problem.replace("/", "_") + ".png")
    try:
        index = _render_index(images) if images else {}
        scenario_id = problem.rsplit("/", 2)[0]
        region_images = {rid: paths for (sid, rid), paths in index.items() if sid == scenario_id}
        typer.echo(f"wrote {case_figure(load_results(run_dir), load_problem_set(), problem, target, images=region_images)}")
    except CorsError as exc:
        _fail(str(exc))
