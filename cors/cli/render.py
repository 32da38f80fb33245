"""The ``cors render`` command: observation images of every region of an environment.

One command (:func:`render`, also runnable alone as ``app``); the main CLI registers it as
``cors render``, a plain command with no sub-commands. Logic lives in :mod:`cors.sim`; this
module parses arguments and prints progress.
"""

from __future__ import annotations

import os
import time
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from cors.cli.common import fail_line
from cors.cli.options import BenchmarkOption, DataOption
from cors.errors import CorsError, install_hint

if TYPE_CHECKING:  # Pillow-dependent modules: imported inside the command, after its check
    from cors.sim.batch import RegionJob
    from cors.sim.repaint import Repainter, RepaintTask

SHOWN_FAILURES = 5
"""Failed repaints listed one by one; one cause (a bad key, a quota) fails every image."""

app = typer.Typer(
    help="Render the simulator's observation images of an environment's regions.",
    add_completion=False,
    pretty_exceptions_enable=False,
)


# A command, not a group callback: a group would read `--situations A B`'s B as a
# sub-command name and show `COMMAND [ARGS]...` in its help.
@app.command(context_settings={"allow_interspersed_args": True})
def render(
    env: Annotated[
        str,
        typer.Argument(
            metavar="ENV_OR_FLOORPLAN",
            help="A benchmark environment (supermarket, restaurant, hospital; with --data, one of that folder's) or a floorplan.yaml.",
        ),
    ],
    out: Annotated[
        Path, typer.Option("--out", "-o", help="Directory for the images and index.json.")
    ],
    more_files: Annotated[
        list[Path] | None,
        typer.Argument(
            metavar="SITUATION_FILES",
            help="More files for --situations: `--situations A B` reads both A and B.",
            show_default=False,
        ),
    ] = None,
    scenario: Annotated[
        str | None,
        typer.Option(
            help="Render only this scenario: its id (supermarket-v2/s1) or, when that names "
            "one scenario, its last part (s1)."
        ),
    ] = None,
    situations: Annotated[
        list[Path] | None,
        typer.Option(
            help="With a floorplan.yaml: the file(s) holding 'situations:' and 'scenarios:' "
            "(--situations A B, or --situations A --situations B).",
        ),
    ] = None,
    contact_sheet: Annotated[
        bool,
        typer.Option(
            "--contact-sheet",
            help="Also write one labelled grid PNG per scenario.",
        ),
    ] = False,
    whole_catalogue: Annotated[
        bool,
        typer.Option(
            "--catalogue",
            help=(
                "Render every situation of the catalogue once (scenario 'catalogue') instead: "
                "in a region of a scenario that uses it, else in a region sized for it."
            ),
        ),
    ] = False,
    max_views: Annotated[
        int, typer.Option(min=1, max=3, help="Images per region, best first.")
    ] = 3,
    height: Annotated[
        float | None, typer.Option(help="Camera mounting height, metres (default: 3.0).")
    ] = None,
    pitch: Annotated[
        float | None,
        typer.Option(
            help="Camera pitch below the horizon, degrees; 90 = straight down (default: 40)."
        ),
    ] = None,
    fov: Annotated[
        float | None,
        typer.Option(help="Camera field of view across the image, degrees (default: 60)."),
    ] = None,
    aim: Annotated[
        str | None,
        typer.Option(
            help="'region': cameras turn towards the region; 'aisle': fixed, along the aisle (default: region)."
        ),
    ] = None,
    size: Annotated[
        int | None, typer.Option(help="Image width and height, pixels (default: 512).")
    ] = None,
    supersample: Annotated[
        float | None,
        typer.Option(min=1, max=4, help="Rays per pixel side, anti-aliasing (default: 1.5)."),
    ] = None,
    jobs: Annotated[int, typer.Option(min=0, help="Worker processes (0 = one per CPU).")] = 0,
    plain: Annotated[
        bool,
        typer.Option(
            "--plain",
            help="Plain renders: even light, no sensor noise or compression, no bystanders.",
        ),
    ] = False,
    repaint: Annotated[
        str | None,
        typer.Option(
            metavar="SPEC",
            help="Also repaint every image with an image-edit model, e.g. openai:gpt-image-1 "
            "(paid calls; off by default): writes <image>_repainted.png beside each image.",
        ),
    ] = None,
    repaint_base_url: Annotated[
        str | None,
        typer.Option(help="The image model's base URL (default: $OPENAI_BASE_URL, else OpenAI's)."),
    ] = None,
    repaint_cache: Annotated[
        Path | None,
        typer.Option(
            help="Directory of repainted images already paid for (default: beside the model cache)."
        ),
    ] = None,
    repaint_size: Annotated[
        str, typer.Option(help="Size of the repainted images, as the image API takes it.")
    ] = "1024x1024",
    repaint_quality: Annotated[
        str | None,
        typer.Option(help="The image model's quality: low, medium or high (default: the model's)."),
    ] = None,
    repaint_connections: Annotated[
        int, typer.Option(min=1, help="Repaint requests in flight at once.")
    ] = 4,
    benchmark: BenchmarkOption = None,
    data: DataOption = None,
) -> None:
    """Write every region's observation images and an index.json under --out."""
    try:
        from cors.benchmark.renders import BENCHMARK_ENVS, from_benchmark
        from cors.sim.batch import Settings, render_jobs
        from cors.sim.batch import contact_sheet as write_sheet
        from cors.sim.camera import CameraRig
        from cors.sim.look import PLAIN, Look
        from cors.sim.render import SUPERSAMPLE
        from cors.sim.sources import from_files
    except ImportError as exc:
        typer.echo(f"error: rendering needs Pillow: {install_hint('sim')} ({exc})", err=True)
        raise typer.Exit(2) from None

    if more_files and not situations:
        fail_line(
            f"unexpected argument(s) {' '.join(map(str, more_files))}: files after ENV are "
            "read only with --situations (cors render FLOORPLAN --situations A B --out DIR)"
        )
    situations = [*(situations or []), *(more_files or [])]
    try:
        path = Path(env)
        if path.is_file():
            if not situations:
                fail_line(
                    f"{env} is a floor plan: also pass --situations FILE with its situations and scenarios"
                )
            source = from_files(path, situations)
        elif env in BENCHMARK_ENVS or "-v" in env or data is not None or benchmark is not None:
            source = from_benchmark(env, version=benchmark, data=data)
        else:
            fail_line(
                f"{env!r} is neither a file nor a benchmark environment ({', '.join(BENCHMARK_ENVS)})"
            )
        source = source.whole_catalogue() if whole_catalogue else source.only(scenario)
        repainter = None
        if repaint is not None:
            # Checked before rendering: a missing key or description fails in a second, not
            # after minutes of ray casting.
            from cors.sim.repaint import Repainter

            missing = sorted({j.situation_id for j in source.jobs if not j.description})
            if missing:
                fail_line(
                    "--repaint draws each situation from its description, and these situations "
                    f"have none: {', '.join(missing)} (add 'description:' to the catalogue)"
                )
            repainter = Repainter(
                repaint, base_url=repaint_base_url, cache=repaint_cache, quality=repaint_quality
            )
        # Only what was given overrides the rig; its defaults live in CameraRig alone.
        mount = {"height": height, "pitch": pitch, "fov": fov, "width": size, "aim": aim}
        rig = CameraRig(**{k: v for k, v in mount.items() if v is not None})
        settings = Settings(rig, max_views, supersample or SUPERSAMPLE, PLAIN if plain else Look())
        workers = jobs or os.cpu_count() or 1
        start = time.perf_counter()
        index = render_jobs(
            source.floorplan,
            source.jobs,
            out,
            settings=settings,
            workers=workers,
            env_id=source.env_id,
        )
        count = sum(len(r["images"]) for sc in index["scenarios"].values() for r in sc.values())
        typer.echo(
            f"{count} images of {len(source.jobs)} regions in {time.perf_counter() - start:.1f} s -> {out}/index.json"
        )
        if repainter is not None:
            _repaint(repainter, index, source.jobs, out, repaint_size, repaint_connections)
        if contact_sheet:
            for sid in index["scenarios"]:
                typer.echo(f"contact sheet: {write_sheet(index, sid, out)}")
    except CorsError as exc:
        fail_line(str(exc))


def _repaint(
    repainter: Repainter,
    index: dict[str, Any],
    jobs: tuple[RegionJob, ...],
    out: Path,
    size: str,
    connections: int,
) -> None:
    """Repaint the images just rendered, record them in index.json and print the counts."""
    import asyncio

    from cors.sim.batch import write_index
    from cors.sim.repaint import record_repainted, repaint_files, repaint_tasks

    tasks = repaint_tasks(index, {(j.scenario_id, j.region_id): j.description for j in jobs})

    def progress(done: int, total: int, task: RepaintTask, error: str | None) -> None:
        typer.echo(f"repaint {done}/{total}: {task.file}" + (" FAILED" if error else ""), err=True)

    start = time.perf_counter()
    report = asyncio.run(
        repaint_files(repainter, tasks, out, size=size, concurrency=connections, progress=progress)
    )
    record_repainted(index, report)
    write_index(out, index)
    stats = repainter.stats
    typer.echo(
        f"repainted {len(report.written)} of {len(tasks)} images with {repainter.name} in "
        f"{time.perf_counter() - start:.1f} s: {stats.calls} calls, {stats.cache_hits} from the "
        f"cache ({repainter.cache.directory}), {stats.retries} retries, {len(report.failed)} failed"
    )
    if report.failed:
        failed = sorted(report.failed.items())
        for file, error in failed[:SHOWN_FAILURES]:
            typer.echo(f"error: repainting {file}: {error}", err=True)
        if len(failed) > SHOWN_FAILURES:
            typer.echo(f"... and {len(failed) - SHOWN_FAILURES} more failed", err=True)
        typer.echo(
            "run the same command again to retry them; what was repainted is cached", err=True
        )
        raise typer.Exit(1)
