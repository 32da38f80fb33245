"""``cors bench`` commands that run planners and read runs: run, report, view, figure.

They are registered on the ``cors bench`` app in :mod:`cors.cli.bench`. Each parses its
arguments, calls the library, and prints progress; the work lives in ``cors.benchmark``.
"""

from __future__ import annotations

import functools
import http.server
import tempfile
import threading
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from cors.cli.common import fail_line
from cors.cli.options import (
    BaseUrlOption,
    BenchmarkOption,
    BothOrdersOption,
    CacheOption,
    DataOption,
    DescriberBaseUrlOption,
    MaxTokensFieldOption,
    MaxTokensOption,
    TemperatureOption,
    ThinkingOption,
    TimeoutOption,
)
from cors.errors import CorsError
from cors.planners.registry import help_line

if TYPE_CHECKING:
    from rich.progress import Progress, TaskID

    from cors.benchmark.record import Record
    from cors.benchmark.report import Merged
    from cors.benchmark.session import BatchEvent

EXIT_BAD_INPUT = 2
EXIT_INCOMPLETE = 3
"""Some problems failed (a model request failed after its retries); run again to retry them."""

RENDERS = "a 'cors render' output directory, or of a folder of them (one per environment)"
RUN_DIRS = "Run directories; several (runs of one configuration merged, as in the report) make"


def _run_version(records, data) -> str | None:
    """The benchmark version a run's records were made on (``v1`` in ``v1+office`` too), so
    view and figure load the matching problem set; None if the records do not say."""
    labels = {str(r.benchmark) for r in records if r.benchmark}
    if len(labels) != 1:
        return None
    return labels.pop().split("+", 1)[0]


def _check_records_fit(records, problem_set, run_dir) -> None:
    """Refuse to show a run against a problem set it was not made on."""
    other = {str(r.benchmark) for r in records} - {problem_set.version}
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
        other = {str(r.benchmark) for r in load_results(d)} - {label}
        if other:
            raise CorsError(
                f"{d}: a run of benchmark {', '.join(sorted(other))}, not {label}; "
                + _which_problem_set(other)
            )


def _split(value: str | None) -> list[str]:
    return [v.strip() for v in (value or "").split(",") if v.strip()]


def run(
    planners: Annotated[str, typer.Option(help=f"Comma-separated planners: {help_line()}.")],
    out: Annotated[
        Path, typer.Option(help="Run directory: results.jsonl, summary.json, run.json.")
    ],
    envs: Annotated[
        str | None, typer.Option(help="Comma-separated environments (default: all).")
    ] = None,
    problems: Annotated[
        str | None,
        typer.Option(
            help=(
                "Only problems whose ids match these comma-separated globs, e.g. "
                "'supermarket-v2/s1/*'."
            )
        ),
    ] = None,
    sample: Annotated[
        float | None,
        typer.Option(
            help=(
                "Only this fraction of the problems, stratified by environment, scenario and "
                "level (seeded by --seed), e.g. 0.1."
            )
        ),
    ] = None,
    model: Annotated[
        str | None,
        typer.Option(help="Judging model, e.g. anthropic:claude-haiku-4-5 or openai:MODEL."),
    ] = None,
    base_url: BaseUrlOption = None,
    max_tokens_field: MaxTokensFieldOption = None,
    describer: Annotated[
        str,
        typer.Option(
            help=(
                "'source' (the catalogue's texts) or a VLM spec that describes the rendered images."
            )
        ),
    ] = "source",
    describer_base_url: DescriberBaseUrlOption = None,
    images: Annotated[
        Path | None,
        typer.Option(help=f"Describe the images of {RENDERS}, instead of rendering them."),
    ] = None,
    cache: CacheOption = None,
    max_connections: Annotated[
        int, typer.Option(min=1, help="Model requests in flight at once.")
    ] = 8,
    max_rpm: Annotated[
        float | None, typer.Option(help="At most this many requests a minute.")
    ] = None,
    max_cost: Annotated[
        float | None,
        typer.Option(
            help=(
                "Stop cleanly before spending more than this (USD), the judge and a VLM "
                "describer together."
            )
        ),
    ] = None,
    timeout: TimeoutOption = 120.0,
    max_tokens: MaxTokensOption = 1024,
    temperature: TemperatureOption = None,
    thinking: ThinkingOption = None,
    both_orders: BothOrdersOption = False,
    dry_run: Annotated[
        bool,
        typer.Option(help="Send nothing: print how many calls the run would make and their cost."),
    ] = False,
    batch_export: Annotated[
        Path | None,
        typer.Option(
            help=(
                "Write the calls the run still needs as batch files in DIR (a VLM describer's "
                "first) and stop."
            )
        ),
    ] = None,
    batch: Annotated[
        bool,
        typer.Option(
            help=(
                "Submit the calls to the provider's batch API (half price) and poll, round by "
                "round."
            )
        ),
    ] = False,
    poll_interval: Annotated[
        float, typer.Option(min=0, help="Seconds between polls of a submitted batch.")
    ] = 60.0,
    seed: Annotated[int, typer.Option(help="Seed of CoRS's sort and of --sample.")] = 0,
    jobs: Annotated[int, typer.Option(min=1, help="Problems planned at once.")] = 8,
    retry_delay: Annotated[
        float,
        typer.Option(
            min=0,
            help=(
                "Base seconds of the jittered exponential backoff between attempts (a "
                "provider's retry-after wins)."
            ),
        ),
    ] = 1.0,
    retry_pause: Annotated[
        float,
        typer.Option(
            min=0, help="Seconds to wait before trying the failed problems once more at the end."
        ),
    ] = 30.0,
    quiet: Annotated[bool, typer.Option("--quiet", "-q", help="No progress bar.")] = False,
    benchmark: BenchmarkOption = None,
    data: DataOption = None,
    track: Annotated[
        str,
        typer.Option(
            help=(
                "'paper' (the benchmark's problems) or 'online' (situations that change on the "
                "way; --planners are the track's rows: cors-online, cors-scratch, cors-offline, "
                "shortest, uniform; see docs/online.md)."
            )
        ),
    ] = "paper",
) -> None:
    """Run planners on the benchmark; resumable: run again with the same --out to go on.

    A problem whose model request fails after its retries is recorded as an error and the
    run goes on; the exit status is 3 while any problem is still failed, and the next run
    on the same --out retries exactly those."""
    from cors.benchmark import load_problem_set
    from cors.benchmark.runner import run_lock
    from cors.benchmark.selection import Selection
    from cors.benchmark.session import run_session, session_clients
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
        model=model,
        base_url=base_url,
        max_tokens_field=max_tokens_field,
        cache=cache,
        max_connections=max_connections,
        max_requests_per_minute=max_rpm,
        max_cost=max_cost,
        timeout=timeout,
        max_tokens=max_tokens,
        temperature=temperature,
        thinking=thinking,
        both_orders=both_orders,
        dry_run=dry_run,
        defer=bool(batch_export or batch),
        seed=seed,
        retry_delay=retry_delay,
    )
    if track == "online":
        if dry_run or batch_export or batch or problems or images:
            fail_line(
                "--track online takes no --dry-run, --batch, --batch-export, --problems or --images"
            )
        from cors.cli.bench_online import run_online_track

        run_online_track(
            rows=names,
            out=out,
            envs=_split(envs) if envs else None,
            sample=sample,
            options=options,
            quiet=quiet,
            benchmark=benchmark,
            data=data,
        )
        return
    # a dry run's answers are placeholders: its records go to a directory that is deleted
    scratch = tempfile.TemporaryDirectory(prefix="cors-dry-run-") if dry_run else None
    target = Path(scratch.name) if scratch else out
    bar = _ProgressBar()
    try:
        # one writer per run directory, taken first (a second run stops before any work) and
        # held across every batch round
        with run_lock(target):
            lineup = build_lineup(names, options)
            problem_set = load_problem_set(version=benchmark, data=data)
            selection = Selection(tuple(_split(problems)), sample, seed)
            partial = _partial_line(problem_set, _split(envs) or None, selection)
            settings = {
                "describer": describer,
                **({"images": str(images.resolve())} if images else {}),
            }
            # the images a VLM describer renders are kept in the run (not a dry run's) for the
            # viewer
            keep = None if dry_run or images is not None else out / "images"
            # one --max-cost for the whole run: the describer draws on the lineup's spend cap
            describe = _describer(
                describer, options, problem_set, images, describer_base_url, keep, lineup.spend
            )
            if (dry_run or batch_export or batch) and not session_clients(lineup, describe):
                fail_line(
                    "--dry-run, --batch-export and --batch are for planners with a model or a VLM "
                    "--describer"
                )
            session = run_session(
                problem_set,
                lineup,
                target,
                describe=describe,
                envs=_split(envs) or None,
                jobs=jobs,
                settings=settings,
                retry_pause=retry_pause,
                selection=selection,
                batch=batch,
                poll_interval=poll_interval,
                progress=None if quiet else bar,
                on_batch=bar.batch_event,
            )
    except CorsError as exc:
        bar.close()  # the error goes beneath the bar, as it ended
        fail_line(str(exc))
    finally:
        bar.close()
        if scratch is not None:
            scratch.cleanup()
    vlm = describe.client if describe is not None else None
    if dry_run:
        typer.echo(_dry_run_report(partial, vlm, lineup.client))
        return
    if batch_export:
        from cors.benchmark.session import export_batches

        try:
            files = export_batches(lineup, describe, batch_export)
        except CorsError as exc:
            fail_line(str(exc))
        specs = {"describe": describer, "judge": model or ""}
        typer.echo(_export_report(partial, session.run, files, specs, cache))
        return
    _finish_run(partial, out, session.run, vlm, lineup.client)


def _dry_run_report(partial: str, vlm, client) -> str:
    """What a dry run prints: the calls each client would send and their cost at most."""
    from cors.benchmark.session import pending

    lines = [partial + "dry run: nothing was sent and no result was kept."]
    for c, what in (
        (vlm, "describe requests (the planners read the source texts in their place)"),
        (client, "model calls"),
    ):
        if c is None:
            continue
        p = pending(c)
        lines.append(
            f"{p.client}: {p.requests} {what} would be sent "
            f"({p.cache_hits} answered by the cache), "
            f"estimated cost ${p.estimate:.4f} at most (every answer as long as --max-tokens)."
        )
    if client is not None:
        lines.append(
            "CoRS's later rounds are counted as if the model agreed with the reference ranking."
        )
    return "\n".join(lines)


def _export_report(partial: str, result, files, specs: dict[str, str], cache: str | None) -> str:
    """What ``--batch-export`` prints: the batch files written (the describer's, then the
    judge's) and what to do next."""
    lines = [
        partial + f"{result.done} records written; "
        f"{result.deferred} problems wait on batched requests:"
    ]
    for f in files:
        what = "describe requests (images inline)" if f.what == "describe" else "judge requests"
        cache_option = f" --cache {cache}" if cache else ""
        lines.append(
            f"  {f.requests} {what} written to {f.path}"
            + (
                f"; submit it to the {f.provider} batch API, then: cors bench batch-import RESULTS "
                f"--model {specs[f.what]}{cache_option}"
                if f.requests
                else ""
            )
        )
    lines.append("Run this command again after importing the results.")
    return "\n".join(lines)


def _finish_run(partial: str, out: Path, result, vlm, client) -> None:
    """Print what a run did, its calls and scores; exit 3 while problems are still failed."""
    typer.echo(partial + f"{out}: {result.done} records written, {result.skipped} already done")
    for c, what in ((vlm, "describer"), (client, "model")):
        if c is not None:
            st = c.stats
            typer.echo(
                f"{what}: {st.calls} calls sent, {st.cache_hits} answered by the cache, cost "
                f"${c.spent:.4f}; "
                f"{st.retries} retries, {st.unusable} unusable answers asked again"
            )
    typer.echo(_summary_lines(result.summary))
    failed = sum(result.summary.get("failed", {}).values())
    if result.recovered:
        typer.echo(f"{result.recovered} problems failed at first and succeeded when tried again")
    if failed:
        typer.echo(
            f'{failed} problems still failed (status "error" in {out / "results.jsonl"}, counted '
            "in no metric); "
            f"run the same command again to retry exactly those",
            err=True,
        )
        raise typer.Exit(EXIT_INCOMPLETE)


class _ProgressBar:
    """The run's progress bar, a new one each round (``run_session``'s ``progress``), with
    the round's calls and cost so far; and the batch rounds' lines between them."""

    def __init__(self) -> None:
        self._bar: Progress | None = None
        self._task: TaskID | None = None
        self._calls, self._cost = 0, 0.0

    def __call__(self, done: int, total: int, record: Record | None) -> None:
        if record is None or self._bar is None:  # a round starts
            self._open()
        if record is not None and record.trace is not None:
            self._calls += record.trace.calls
            if record.trace.cost:
                self._cost += record.trace.cost
        info = f"calls {self._calls}" + (f" · ${self._cost:.4f}" if self._cost else "")
        assert self._bar is not None and self._task is not None
        self._bar.update(self._task, total=total, completed=done, info=info)

    def _open(self) -> None:
        from rich.progress import (
            BarColumn,
            MofNCompleteColumn,
            TextColumn,
            TimeElapsedColumn,
            TimeRemainingColumn,
        )
        from rich.progress import Progress as Bar

        self.close()
        self._calls, self._cost = 0, 0.0
        self._bar = Bar(
            TextColumn("[bold]bench run"),
            BarColumn(),
            MofNCompleteColumn(),
            TimeElapsedColumn(),
            TimeRemainingColumn(),
            TextColumn("{task.fields[info]}"),
            transient=False,
        )
        self._bar.start()
        self._task = self._bar.add_task("run", total=None, info="")

    def close(self) -> None:
        """Stop the round's bar (its last state stays on the screen)."""
        if self._bar is not None:
            self._bar.stop()
            self._bar = None

    def batch_event(self, event: BatchEvent) -> None:
        """A batch round's line: its submission (the round's bar ends first), then its import."""
        if event.report is None:
            self.close()
            typer.echo(
                f"batch round {event.round}: submitting {event.requests} {event.what} "
                f"requests to {event.client} and waiting"
            )
        else:
            typer.echo(f"  stored {event.report.stored} answers ({event.report.failed} failed)")


def _describer(
    describer: str,
    options,
    problem_set,
    images: Path | None,
    base_url: str | None,
    save_dir: Path | None = None,
    spend=None,
):
    """The describe hook for the runner: None for the source texts."""
    if describer == "source":
        if images is not None:
            raise CorsError(
                "--images is for a VLM describer; with --describer source the texts are the "
                "catalogue's"
            )
        return None
    from cors.benchmark.describe import make_describer

    return make_describer(
        describer,
        options,
        problem_set,
        images_dir=images,
        base_url=base_url,
        save_dir=save_dir,
        spend=spend,
    )


def _partial_line(problem_set, envs, selection) -> str:
    """``partial run: 135 of 1350 problems (…)``, or ``""`` for the whole benchmark."""
    if not selection.partial:
        return ""
    from cors.benchmark.runner import selected_problems

    n, of = (
        len(selected_problems(problem_set, envs, selection)),
        len(selected_problems(problem_set, envs)),
    )
    return (
        f"partial run: {n} of {of} problems ({selection.describe()}); fewer records per cell, "
        "wider intervals\n"
    )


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
            f"  {names.get(planner, planner):<40} BM {fmt(s['behavior_match']):>5}  CV "
            f"{fmt(s['critical_violation']):>5}"
            f"  OC {fmt(s['over_conservatism']):>5}  n={s['n']}"
        )
    return "\n".join(lines)


def report(
    dirs: Annotated[
        list[Path],
        typer.Argument(
            metavar="DIR...",
            help=(
                "Run directories; several give one Table I with every planner of every run, and "
                "Table II."
            ),
        ),
    ],
    fmt: Annotated[str, typer.Option("--format", help="md, latex or csv.")] = "md",
    ci: Annotated[
        bool, typer.Option("--ci/--no-ci", help="95 % cluster bootstrap intervals.")
    ] = True,
    reps: Annotated[int, typer.Option(min=100, help="Bootstrap resamples.")] = 2000,
    benchmark: BenchmarkOption = None,
    data: DataOption = None,
) -> None:
    """Print Table I (with intervals; every planner of every run), model use, and across runs \
Table II.

    With --benchmark / --data, every run must have been made on that problem set."""
    from cors.benchmark.report import FORMATS
    from cors.benchmark.report import report as make_report

    if fmt not in FORMATS:
        fail_line(f"unknown format {fmt!r}; choose one of {', '.join(FORMATS)}")
    from cors.cli.bench_online import online_report

    online = online_report(dirs)
    if online is not None:  # runs of the online track: its own Table I
        typer.echo(online, nl=False)
        return
    try:
        if benchmark is not None or data is not None:
            _check_runs_label(dirs, benchmark, data)
        typer.echo(make_report(dirs, fmt, ci=ci, reps=reps), nl=False)
    except CorsError as exc:
        fail_line(str(exc))


def view(
    run_dirs: Annotated[list[Path], typer.Argument(metavar="DIR...", help=f"{RUN_DIRS} one page.")],
    out: Annotated[
        Path | None, typer.Option(help="HTML file to write (default the first DIR's viewer.html).")
    ] = None,
    images: Annotated[Path | None, typer.Option(help=f"Show the images of {RENDERS}.")] = None,
    serve: Annotated[
        bool, typer.Option(help="Also serve it on http://127.0.0.1:PORT until Ctrl-C.")
    ] = False,
    port: Annotated[int, typer.Option(help="Port for --serve.")] = 8765,
    benchmark: BenchmarkOption = None,
    data: DataOption = None,
) -> None:
    """Write one self-contained HTML page to browse every problem, route and judgment."""
    from cors.benchmark.viewer import build_viewer, viewer_data

    try:
        runs, problem_set = _runs_and_problem_set(run_dirs, benchmark, data)
        index = _image_index(images, run_dirs)
        page = viewer_data(
            runs.records,
            problem_set,
            labels=runs.labels,
            images=index or None,
            partial=runs.partial,
            failed=runs.failed,
        )
    except CorsError as exc:
        fail_line(str(exc))
    target = out or run_dirs[0] / "viewer.html"
    names = ", ".join(map(str, run_dirs))
    title = f"CoRS run {names}" if len(run_dirs) == 1 else f"CoRS runs {names}"
    target.write_text(build_viewer(page, title=title), "utf-8")
    failed = sum(len(ids) for ids in runs.failed.values())
    typer.echo(
        f"wrote {target} ({len(page['problems'])} problems, {len(runs.records)} records"
        + (f", {failed} failed" if failed else "")
        + (f"; {page['partial']}" if page["partial"] else "")
        + ")"
    )
    if serve:
        _serve(target, port)


def _serve(target: Path, port: int) -> None:
    handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(target.parent))
    with http.server.ThreadingHTTPServer(("127.0.0.1", port), handler) as httpd:
        typer.echo(f"serving on http://127.0.0.1:{port}/{target.name} — Ctrl-C to stop")
        thread = threading.Thread(target=httpd.serve_forever, daemon=True)
        thread.start()
        try:
            thread.join()
        except KeyboardInterrupt:
            httpd.shutdown()


def _runs_and_problem_set(
    run_dirs: list[Path], benchmark: str | None, data: Path | None
) -> tuple[Merged, Any]:
    """The runs read together (:func:`cors.benchmark.report.read_runs`) and the problem set
    they were made on."""
    from cors.benchmark import load_problem_set
    from cors.benchmark.report import read_runs

    runs = read_runs(run_dirs)
    problem_set = load_problem_set(version=benchmark or _run_version(runs.records, data), data=data)
    _check_records_fit(runs.records, problem_set, ", ".join(map(str, run_dirs)))
    return runs, problem_set


def _image_index(images: Path | None, run_dirs: list[Path]) -> dict[tuple[str, str], list[str]]:
    """(scenario, region) → image paths: of ``--images``, else of each run's own images."""
    from cors.benchmark.viewer import render_index, run_images

    sources = [images] if images else [s for s in map(run_images, run_dirs) if s is not None]
    index: dict[tuple[str, str], list[str]] = {}
    for source in sources:
        for key, paths in render_index(source).items():
            index.setdefault(key, paths)
    return index


def batch_import(
    results: Annotated[
        Path, typer.Argument(metavar="FILE", help="The provider's batch results file (JSONL).")
    ],
    model: Annotated[
        str, typer.Option(help="The model the batch was for, e.g. anthropic:claude-haiku-4-5.")
    ],
    cache: Annotated[
        str | None, typer.Option(help="The cache the run uses (default as for 'bench run').")
    ] = None,
    base_url: Annotated[str | None, typer.Option(help="Provider base URL, as for the run.")] = None,
) -> None:
    """Load a provider's batch results into the model cache; then run 'cors bench run' again."""
    from cors.models import import_batch_results, make_model
    from cors.models.options import default_cache_path

    try:
        client = make_model(
            model, provider_options={"base_url": base_url}, cache=cache or str(default_cache_path())
        )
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
    run_dirs: Annotated[
        list[Path], typer.Argument(metavar="DIR...", help=f"{RUN_DIRS} one figure.")
    ],
    out: Annotated[Path, typer.Option(help="Output file: .png, .svg or .pdf.")] = Path(
        "problem_types.png"
    ),
    benchmark: BenchmarkOption = None,
    data: DataOption = None,
) -> None:
    """Behaviour match by problem type and abstraction level (the paper's Fig. 4).

    With --benchmark / --data, the runs must have been made on that problem set."""
    from cors.benchmark.figures import problem_type_figure
    from cors.benchmark.report import read_runs

    try:
        if benchmark is not None or data is not None:
            _check_runs_label(run_dirs, benchmark, data)
        runs = read_runs(run_dirs)
        written = problem_type_figure(runs.records, out, runs.labels, note=runs.partial)
        typer.echo(f"wrote {written}")
    except CorsError as exc:
        fail_line(str(exc))


@figure_app.command("case")
def figure_case(
    run_dirs: Annotated[
        list[Path], typer.Argument(metavar="DIR...", help=f"{RUN_DIRS} one figure.")
    ],
    problem: Annotated[str, typer.Option(help="Problem id, e.g. hospital-v2/s7/p00/coarse-1.")],
    out: Annotated[Path | None, typer.Option(help="Output file: .png, .svg or .pdf.")] = None,
    images: Annotated[Path | None, typer.Option(help=f"Draw the images of {RENDERS}.")] = None,
    benchmark: BenchmarkOption = None,
    data: DataOption = None,
) -> None:
    """A case study in the style of the paper's Fig. 5: routes, ranking and region images."""
    from cors.benchmark.figures import case_figure

    target = out or Path(problem.replace("/", "_") + ".png")
    try:
        index = _image_index(images, run_dirs)
        scenario_id = problem.rsplit("/", 2)[0]
        region_images = {rid: paths for (sid, rid), paths in index.items() if sid == scenario_id}
        runs, problem_set = _runs_and_problem_set(run_dirs, benchmark, data)
        written = case_figure(
            runs.records, problem_set, problem, target, labels=runs.labels, images=region_images
        )
        typer.echo(f"wrote {written}")
    except CorsError as exc:
        fail_line(str(exc))
