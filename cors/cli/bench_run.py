"""``cors bench`` commands that run planners and read runs: run, report, view, figure.

They are registered on the ``cors bench`` app in :mod:`cors.cli.bench`. Each parses its
arguments, calls the library, and prints progress; the work lives in ``cors.benchmark``.
"""

from __future__ import annotations

import asyncio
import functools
import http.server
import tempfile
import threading
from pathlib import Path
from typing import Annotated

import typer

from cors.cli.common import fail_line
from cors.cli.options import BenchmarkOption, DataOption
from cors.errors import CorsError
from cors.planners.registry import help_line

EXIT_BAD_INPUT = 2
EXIT_INCOMPLETE = 3
"""Some problems failed (a model request failed after its retries); run again to retry them."""



def _run_version(records, data) -> str | None:
    """The benchmark version a run's records were made on (``v1`` in ``v1+office`` too), so
    view and figure load the matching problem set; None if the records do not say."""
    labels = {str(r.get("benchmark")) for r in records if r.get("benchmark")}
    if len(labels) != 1:
        return None
    return labels.pop().split("+", 1)[0]


def _check_records_fit(records, problem_set, run_dir) -> None:
    """Refuse to show a run against a problem set it was not made on."""
    other = {str(r.get("benchmark")) for r in records} - {problem_set.version}
    if other:
        raise CorsError(
            f"{run_dir}: a run of benchmark {', '.join(sorted(other))}, not {problem_set.version}; "
            + _which_problem_set(other)
        )


def _which_problem_set(labels: set[str]) -> str:
    """What to give so that a command reads the problem set a run's records were made on."""
    if any("+" in label for label in labels):  # VERSION+NAME: built from a user's data folder
        return "give the data folder it was built from with --data DIR"
    return f"choose it with --benchmark {', '.join(sorted(labels))}"


def _check_runs_label(dirs, benchmark, data) -> None:
    from cors.benchmark.problems import find_manifest
    from cors.benchmark.runner import load_results

    label = find_manifest(benchmark, data).label
    for d in dirs:
        other = {str(r.get("benchmark")) for r in load_results(d)} - {label}
        if other:
            raise CorsError(
                f"{d}: a run of benchmark {', '.join(sorted(other))}, not {label}; "
                + _which_problem_set(other)
            )


def _split(value: str | None) -> list[str]:
    return [v.strip() for v in (value or "").split(",") if v.strip()]


def run(
    planners: Annotated[str, typer.Option(help=f"Comma-separated planners: {help_line()}.")],
    out: Annotated[Path, typer.Option(help="Run directory: results.jsonl, summary.json, run.json.")],
    envs: Annotated[str | None, typer.Option(help="Comma-separated environments (default: all).")] = None,
    problems: Annotated[str | None, typer.Option(help="Only problems whose ids match these comma-separated globs, e.g. 'supermarket-v2/s1/*'.")] = None,
    sample: Annotated[float | None, typer.Option(help="Only this fraction of the problems, stratified by environment, scenario and level (seeded by --seed), e.g. 0.1.")] = None,
    model: Annotated[str | None, typer.Option(help="Judging model, e.g. anthropic:claude-haiku-4-5 or openai:MODEL.")] = None,
    base_url: Annotated[str | None, typer.Option(help="Provider base URL (else ANTHROPIC_BASE_URL / OPENAI_BASE_URL).")] = None,
    max_tokens_field: Annotated[str | None, typer.Option(help="openai: max_tokens or max_completion_tokens.")] = None,
    describer: Annotated[str, typer.Option(help="'source' (the catalogue's texts) or a VLM spec that describes the rendered images.")] = "source",
    describer_base_url: Annotated[str | None, typer.Option(help="Base URL for the describer's provider (default: --base-url).")] = None,
    images: Annotated[Path | None, typer.Option(help="Describe the images of this 'cors render' directory instead of rendering them.")] = None,
    cache: Annotated[str | None, typer.Option(help="Model answer cache (SQLite; default $CORS_CACHE or ~/.cache/cors/models.sqlite).")] = None,
    max_connections: Annotated[int, typer.Option(min=1, help="Model requests in flight at once.")] = 8,
    max_rpm: Annotated[float | None, typer.Option(help="At most this many requests a minute.")] = None,
    max_cost: Annotated[float | None, typer.Option(help="Stop cleanly before spending more than this (USD), the judge and a VLM describer together.")] = None,
    timeout: Annotated[float, typer.Option(help="Seconds per model request attempt.")] = 120.0,
    max_tokens: Annotated[int, typer.Option(min=1, help="Max output tokens per answer.")] = 1024,
    temperature: Annotated[float | None, typer.Option(help="Sampling temperature (default: the provider's).")] = None,
    thinking: Annotated[int | None, typer.Option(help="Extended thinking budget in tokens (default: off).")] = None,
    both_orders: Annotated[bool, typer.Option(help="Ask every Compare in both orders; disagreement is a tie.")] = False,
    dry_run: Annotated[bool, typer.Option(help="Send nothing: print how many calls the run would make and their cost.")] = False,
    batch_export: Annotated[Path | None, typer.Option(help="Write the calls the run still needs as batch files in DIR (a VLM describer's first) and stop.")] = None,
    batch: Annotated[bool, typer.Option(help="Submit the calls to the provider's batch API (half price) and poll, round by round.")] = False,
    poll_interval: Annotated[float, typer.Option(min=0, help="Seconds between polls of a submitted batch.")] = 60.0,
    seed: Annotated[int, typer.Option(help="Seed of CoRS's sort and of --sample.")] = 0,
    jobs: Annotated[int, typer.Option(min=1, help="Problems planned at once.")] = 8,
    retry_delay: Annotated[float, typer.Option(min=0, help="Base seconds of the jittered exponential backoff between attempts (a provider's retry-after wins).")] = 1.0,
    retry_pause: Annotated[float, typer.Option(min=0, help="Seconds to wait before trying the failed problems once more at the end.")] = 30.0,
    quiet: Annotated[bool, typer.Option("--quiet", "-q", help="No progress bar.")] = False,
    benchmark: BenchmarkOption = None,
    data: DataOption = None,
    track: Annotated[str, typer.Option(help="'paper' (the benchmark's problems) or 'online' (situations that change on the way; --planners are the track's rows: cors-online, cors-scratch, cors-offline, shortest, uniform; see docs/online.md).")] = "paper",
) -> None:
    """Run planners on the benchmark; resumable: run again with the same --out to go on.

    A problem whose model request fails after its retries is recorded as an error and the
    run goes on; the exit status is 3 while any problem is still failed, and the next run
    on the same --out retries exactly those."""
    from cors.benchmark import load_problem_set
    from cors.benchmark.runner import run_benchmark, run_lock
    from cors.benchmark.selection import Selection
    from cors.judges.lineup import build_lineup
    from cors.models.options import ModelOptions

    names = _split(planners)
    if not names:
        fail_line("--planners is empty; e.g. --planners shortest,uniform,oracle,reference")
    if track not in ("paper", "online"):
        fail_line(f"--track must be 'paper' or 'online', got {track!r}")
    if sum(bool(x) for x in (dry_run, batch_export, batch)) > 1:
        fail_line("--dry-run, --batch-export and --batch do not go together; choose one")
    options = ModelOptions(
        model=model, base_url=base_url, max_tokens_field=max_tokens_field, cache=cache,
        max_connections=max_connections, max_requests_per_minute=max_rpm, max_cost=max_cost,
        timeout=timeout, max_tokens=max_tokens, temperature=temperature, thinking=thinking,
        both_orders=both_orders, dry_run=dry_run, defer=bool(batch_export or batch), seed=seed,
        retry_delay=retry_delay,
    )
    if track == "online":
        if dry_run or batch_export or batch or problems or images:
            fail_line("--track online takes no --dry-run, --batch, --batch-export, --problems or --images")
        from cors.cli.bench_online import run_online_track

        run_online_track(rows=names, out=out, envs=_split(envs) if envs else None, sample=sample,
                         options=options, quiet=quiet, benchmark=benchmark, data=data)
        return
    # a dry run's answers are placeholders: its records go to a directory that is deleted
    scratch = tempfile.TemporaryDirectory(prefix="cors-dry-run-") if dry_run else None
    target = Path(scratch.name) if scratch else out
    try:
        # one writer per run directory, taken first (a second run stops before any work) and
        # held across every batch round
        with run_lock(target):
            lineup = build_lineup(names, options)
            problem_set = load_problem_set(version=benchmark, data=data)
            selection = Selection(tuple(_split(problems)), sample, seed)
            partial = _partial_line(problem_set, _split(envs) or None, selection)
            settings = {**lineup.settings, "describer": describer, **({"images": str(images.resolve())} if images else {})}
            # the images a VLM describer renders are kept in the run (not a dry run's) for the viewer
            keep = None if dry_run or images is not None else out / "images"
            # one --max-cost for the whole run: the describer draws on the lineup's spend cap
            describe = _describer(describer, options, problem_set, images, describer_base_url, keep, lineup.spend)
            # the describer's requests come first: the planners read what it writes
            clients = [c for c in (describe.client if describe else None, lineup.client) if c is not None]
            if (dry_run or batch_export or batch) and not clients:
                fail_line("--dry-run, --batch-export and --batch are for planners with a model or a VLM --describer")
            rounds = 0
            while True:
                result = asyncio.run(
                    _run_with_progress(run_benchmark, problem_set, lineup.planners, target, _split(envs) or None,
                                       jobs, quiet, settings, describe, retry_pause, selection)
                )
                waiting = [c for c in clients if c.pending]
                if not batch or not waiting:
                    break
                rounds += 1
                for c in waiting:
                    what = "describe" if describe is not None and c is describe.client else "judge"
                    typer.echo(f"batch round {rounds}: submitting {len(c.pending)} {what} requests to {c.name} and waiting")
                    asyncio.run(_submit_batch(c, poll_interval))
    except CorsError as exc:
        fail_line(str(exc))
    finally:
        if scratch is not None:
            scratch.cleanup()
    client = lineup.client
    vlm = describe.client if describe is not None else None
    if dry_run:
        lines = [partial + "dry run: nothing was sent and no result was kept."]
        for c, what in ((vlm, "describe requests (the planners read the source texts in their place)"),
                        (client, "model calls")):
            if c is None:
                continue
            estimate = sum(c.estimate_cost(r) or 0.0 for r in c.pending.values())
            lines.append(
                f"{c.name}: {len(c.pending)} {what} would be sent ({c.stats.cache_hits} answered by the cache), "
                f"estimated cost ${estimate:.4f} at most (every answer as long as --max-tokens)."
            )
        if client is not None:
            lines.append("CoRS's later rounds are counted as if the model agreed with the reference ranking.")
        typer.echo("\n".join(lines))
        return
    if batch_export:
        from cors.models import export_batch

        batch_export.mkdir(parents=True, exist_ok=True)
        lines = [partial + f"{result.done} records written; {result.deferred} problems wait on batched requests:"]
        for c, spec, what, stem in ((vlm, describer, "describe requests (images inline)", "batch-describe"),
                                    (client, model, "judge requests", "batch")):
            if c is None:
                continue
            # written even when empty, so a file of an earlier round is never submitted again
            path = batch_export / f"{stem}-{c.provider.provider}.jsonl"
            n = export_batch(c, c.pending.values(), path)
            lines.append(
                f"  {n} {what} written to {path}"
                + (f"; submit it to the {c.provider.provider} batch API, then: cors bench batch-import RESULTS "
                   f"--model {spec}{' --cache ' + cache if cache else ''}" if n else "")
            )
        lines.append("Run this command again after importing the results.")
        typer.echo("\n".join(lines))
        return
    typer.echo(partial + f"{out}: {result.done} records written, {result.skipped} already done")
    for c, what in ((vlm, "describer"), (client, "model")):
        if c is not None:
            st = c.stats
            typer.echo(
                f"{what}: {st.calls} calls sent, {st.cache_hits} answered by the cache, cost ${c.spent:.4f}; "
                f"{st.retries} retries, {st.unusable} unusable answers asked again"
            )
    typer.echo(_summary_lines(result.summary))
    failed = sum(result.summary.get("failed", {}).values())
    if result.recovered:
        typer.echo(f"{result.recovered} problems failed at first and succeeded when tried again")
    if failed:
        typer.echo(
            f"{failed} problems still failed (status \"error\" in {out / 'results.jsonl'}, counted in no metric); "
            f"run the same command again to retry exactly those",
            err=True,
        )
        raise typer.Exit(EXIT_INCOMPLETE)


async def _submit_batch(client, poll_interval: float) -> None:
    from cors.models.batch import run_batch

    pending = list(client.pending.values())
    client.pending.clear()
    client.defer = False
    try:
        report = await run_batch(client, pending, poll_interval=poll_interval)
    finally:
        client.defer = True
    typer.echo(f"  stored {report.stored} answers ({report.failed} failed)")


def _describer(describer: str, options, problem_set, images: Path | None, base_url: str | None,
               save_dir: Path | None = None, spend=None):
    """The describe hook for the runner: None for the source texts."""
    if describer == "source":
        if images is not None:
            raise CorsError("--images is for a VLM describer; with --describer source the texts are the catalogue's")
        return None
    from cors.benchmark.describe import make_describer

    return make_describer(describer, options, problem_set, images_dir=images, base_url=base_url, save_dir=save_dir,
                          spend=spend)


def _partial_line(problem_set, envs, selection) -> str:
    """``partial run: 135 of 1350 problems (…)``, or ``""`` for the whole benchmark."""
    if not selection.partial:
        return ""
    from cors.benchmark.runner import selected_problems

    n, of = len(selected_problems(problem_set, envs, selection)), len(selected_problems(problem_set, envs))
    return f"partial run: {n} of {of} problems ({selection.describe()}); fewer records per cell, wider intervals\n"


async def _run_with_progress(run_benchmark, problem_set, planners, out, envs, jobs, quiet, settings=None, describe=None,
                             retry_pause=30.0, selection=None):
    kw = {"envs": envs, "jobs": jobs, "settings": settings, "describe": describe, "retry_pause": retry_pause,
          "selection": selection}
    if quiet:
        return await run_benchmark(problem_set, planners, out, **kw)
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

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

        return await run_benchmark(problem_set, planners, out, progress=progress, **kw)


def _summary_lines(summary) -> str:
    from cors.benchmark.report import ordered_planners
    from cors.planners.registry import labels

    names = labels()
    lines = []
    for planner in ordered_planners(list(summary["planners"])):
        s = summary["planners"][planner]["all"]
        def fmt(x):
            return "–" if x is None else f"{x:.1f}"
        lines.append(
            f"  {names.get(planner, planner):<40} BM {fmt(s['behavior_match']):>5}  CV {fmt(s['critical_violation']):>5}"
            f"  OC {fmt(s['over_conservatism']):>5}  n={s['n']}"
        )
    return "\n".join(lines)


def report(
    dirs: Annotated[list[Path], typer.Argument(metavar="DIR...", help="Run directories; several give one Table I with every planner of every run, and Table II.")],
    fmt: Annotated[str, typer.Option("--format", help="md, latex or csv.")] = "md",
    ci: Annotated[bool, typer.Option("--ci/--no-ci", help="95 % cluster bootstrap intervals.")] = True,
    reps: Annotated[int, typer.Option(min=100, help="Bootstrap resamples.")] = 2000,
    benchmark: BenchmarkOption = None,
    data: DataOption = None,
) -> None:
    """Print Table I (with intervals; every planner of every run), model use, and across runs Table II.

    With --benchmark / --data, every run must have been made on that problem set."""
    from cors.benchmark.report import FORMATS
    from cors.benchmark.report import report as make_report

    if fmt not in FORMATS:
        fail_line(f"unknown format {fmt!r}; choose one of {', '.join(FORMATS)}")
    try:
        if benchmark is not None or data is not None:
            _check_runs_label(dirs, benchmark, data)
        typer.echo(make_report(dirs, fmt, ci=ci, reps=reps), nl=False)
    except CorsError as exc:
        fail_line(str(exc))


def view(
    run_dir: Annotated[Path, typer.Argument(metavar="DIR", help="Run directory.")],
    out: Annotated[Path | None, typer.Option(help="HTML file to write (default DIR/viewer.html).")] = None,
    images: Annotated[Path | None, typer.Option(help="A 'cors render' output directory whose images to show.")] = None,
    serve: Annotated[bool, typer.Option(help="Also serve it on http://127.0.0.1:PORT until Ctrl-C.")] = False,
    port: Annotated[int, typer.Option(help="Port for --serve.")] = 8765,
    benchmark: BenchmarkOption = None,
    data: DataOption = None,
) -> None:
    """Write one self-contained HTML page to browse every problem, route and judgment."""
    from cors.benchmark import load_problem_set
    from cors.benchmark.report import Run
    from cors.benchmark.viewer import build_viewer, render_index, run_images, viewer_data

    try:
        run_ = Run.read(run_dir)
        records = run_.records
        problem_set = load_problem_set(version=benchmark or _run_version(records, data), data=data)
        _check_records_fit(records, problem_set, run_dir)
        source = images or run_images(run_dir)
        data = viewer_data(records, problem_set, labels=run_.labels(),
                           images=render_index(source) if source else None, partial=run_.partial,
                           failed=run_.failed)
    except CorsError as exc:
        fail_line(str(exc))
    target = out or run_dir / "viewer.html"
    target.write_text(build_viewer(data, title=f"CoRS run {run_dir}"), "utf-8")
    failed = sum(len(ids) for ids in run_.failed.values())
    typer.echo(f"wrote {target} ({len(data['problems'])} problems, {len(records)} records"
               + (f", {failed} failed" if failed else "")
               + (f"; {data['partial']}" if data["partial"] else "") + ")")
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


def batch_import(
    results: Annotated[Path, typer.Argument(metavar="FILE", help="The provider's batch results file (JSONL).")],
    model: Annotated[str, typer.Option(help="The model the batch was for, e.g. anthropic:claude-haiku-4-5.")],
    cache: Annotated[str | None, typer.Option(help="The cache the run uses (default as for 'bench run').")] = None,
    base_url: Annotated[str | None, typer.Option(help="Provider base URL, as for the run.")] = None,
) -> None:
    """Load a provider's batch results into the model cache; then run 'cors bench run' again."""
    from cors.models import import_batch_results, make_model
    from cors.models.options import default_cache_path

    try:
        client = make_model(model, provider_options={"base_url": base_url}, cache=cache or str(default_cache_path()))
        got = import_batch_results(client, results)
    except CorsError as exc:
        fail_line(str(exc))
    typer.echo(
        f"{results}: {got.stored} answers stored in the cache, {got.failed} failed or unusable"
        + (f", {got.unknown} not asked for" if got.unknown else "")
    )


figure_app = typer.Typer(help="The paper's figures from a run.", no_args_is_help=True)


@figure_app.command("types")
def figure_types(
    run_dir: Annotated[Path, typer.Argument(metavar="DIR")],
    out: Annotated[Path, typer.Option(help="Output file: .png, .svg or .pdf.")] = Path("problem_types.png"),
    benchmark: BenchmarkOption = None,
    data: DataOption = None,
) -> None:
    """Behaviour match by problem type and abstraction level (the paper's Fig. 4).

    With --benchmark / --data, the run must have been made on that problem set."""
    from cors.benchmark.figures import problem_type_figure
    from cors.benchmark.report import Run

    try:
        if benchmark is not None or data is not None:
            _check_runs_label([run_dir], benchmark, data)
        run_ = Run.read(run_dir)
        typer.echo(f"wrote {problem_type_figure(run_.records, out, run_.labels(), note=run_.partial)}")
    except CorsError as exc:
        fail_line(str(exc))


@figure_app.command("case")
def figure_case(
    run_dir: Annotated[Path, typer.Argument(metavar="DIR")],
    problem: Annotated[str, typer.Option(help="Problem id, e.g. hospital-v1/s7/p00/coarse-1.")],
    out: Annotated[Path | None, typer.Option(help="Output file: .png, .svg or .pdf.")] = None,
    images: Annotated[Path | None, typer.Option(help="A 'cors render' output directory.")] = None,
    benchmark: BenchmarkOption = None,
    data: DataOption = None,
) -> None:
    """A case study in the style of the paper's Fig. 5: routes, ranking and region images."""
    from cors.benchmark import load_problem_set
    from cors.benchmark.figures import case_figure
    from cors.benchmark.runner import load_results
    from cors.benchmark.viewer import render_index, run_images

    target = out or Path(problem.replace("/", "_") + ".png")
    try:
        source = images or run_images(run_dir)
        index = render_index(source) if source else {}
        scenario_id = problem.rsplit("/", 2)[0]
        region_images = {rid: paths for (sid, rid), paths in index.items() if sid == scenario_id}
        records = load_results(run_dir)
        problem_set = load_problem_set(version=benchmark or _run_version(records, data), data=data)
        _check_records_fit(records, problem_set, run_dir)
        written = case_figure(records, problem_set, problem, target, images=region_images)
        typer.echo(f"wrote {written}")
    except CorsError as exc:
        fail_line(str(exc))
