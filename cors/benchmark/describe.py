"""The VLM describer: each region's text written by a vision model from its rendered images.

Algorithm 1, line 2 of the paper: ``t_r = Describe(o_r)``. For every scenario the
simulator renders each region's observation images (or a ``cors render`` directory
supplies them); a vision-language model describes them through the model layer (cached
like every call); the description replaces the source text in every problem of the
scenario. A scenario is described once per run, however many problems share it.

Through batches (the run's ``--batch-export``/``--batch``) the describer's client collects
instead of sending: the first round's batch holds every region's describe request, images
inline; every problem of a scenario still to be described is deferred
(:class:`~cors.models.errors.Deferred`), and once the answers are in the cache the next
round describes from it and the judge's rounds follow. In a dry run the requests are
counted and the planners read the source texts in their place (nothing is kept).
"""

from __future__ import annotations

import asyncio
import dataclasses
import json
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from cors.benchmark.render_dirs import INDEX, render_dirs
from cors.errors import CorsError, clip, install_hint
from cors.maps.files import read_data
from cors.maps.images import read_image
from cors.models.errors import Deferred
from cors.planners import Problem


class DescriberError(CorsError):
    """The region images for the describer cannot be had."""


def render_region_images(environment: Any, scenario: Any) -> dict[str, list[bytes]]:
    """region id → its observation images as PNG bytes, rendered by the simulator."""
    try:
        from cors.sim.observe import observe_region
        from cors.sim.render import png_bytes
        from cors.sim.scene import Scene
    except ImportError as exc:
        raise DescriberError(
            f"describing images needs the simulator: {install_hint('sim')} ({exc})"
        ) from None
    scene = Scene.from_floorplan(environment.floorplan, source=environment.id)
    out: dict[str, list[bytes]] = {}
    for rid, region in scenario.regions.items():
        props = environment.catalogue[region.situation_id].props
        views = observe_region(scene, region.rect, props, region_id=rid)
        out[rid] = [png_bytes(v.image) for v in views]
    return out


def images_from_render_dir(images_dir: Path, scenario_id: str) -> dict[str, list[bytes]]:
    """region id → PNG bytes, from a ``cors render`` output directory's index.json, or from
    the first of the render directories in ``images_dir`` (one per environment, say) that
    lists the scenario."""
    dirs = render_dirs(images_dir) or [Path(images_dir)]
    for d in dirs:
        regions = _listed_regions(d, scenario_id)
        if regions:
            return _region_images(d, regions)
    where = (
        dirs[0] / INDEX if len(dirs) == 1 else f"{images_dir} (in {len(dirs)} render directories)"
    )
    raise DescriberError(
        f"{where} has no images of scenario {scenario_id}; render it with cors render"
    )


def _listed_regions(images_dir: Path, scenario_id: str) -> Mapping[str, Any] | None:
    """The regions a render directory's index lists for ``scenario_id``, or None."""
    index_path = images_dir / INDEX
    try:
        index = read_data(index_path)
    except CorsError as exc:
        raise DescriberError(f"cannot read the render index: {exc}") from None
    if not isinstance(index, Mapping) or not isinstance(index.get("scenarios") or {}, Mapping):
        raise DescriberError(f"{index_path}: not a render index (a mapping with 'scenarios')")
    regions = (index.get("scenarios") or {}).get(scenario_id)
    return regions if isinstance(regions, Mapping) and regions else None


def _region_images(images_dir: Path, regions: Mapping[str, Any]) -> dict[str, list[bytes]]:
    out = {}
    for rid, entry in regions.items():
        listed = entry.get("images", []) if isinstance(entry, Mapping) else []
        files = [f.get("file") if isinstance(f, Mapping) else f for f in listed]
        try:  # only PNG or JPEG files inside the render directory are sent to a model
            out[rid] = [read_image(f, images_dir) for f in files]
        except (ValueError, OSError) as exc:
            raise DescriberError(f"{images_dir / INDEX}: region {clip(rid, 40)}: {exc}") from None
    return out


def save_region_images(out_dir: Path, scenario_id: str, images: Mapping[str, list[bytes]]) -> None:
    """Keep a scenario's rendered images under ``out_dir`` with a ``cors render``-style
    ``index.json`` (so ``cors bench view`` and ``figure case`` show what the describer saw)."""
    out_dir = Path(out_dir)
    index_path = out_dir / "index.json"
    try:
        index = json.loads(index_path.read_text("utf-8"))
    except (OSError, ValueError):
        index = {}
    entry = {}
    try:
        for rid, pngs in images.items():
            files = []
            for k, data in enumerate(pngs):
                rel = f"{_safe(scenario_id)}/{_safe(rid)}_{k}.png"
                path = out_dir / rel
                path.parent.mkdir(parents=True, exist_ok=True)
                path.write_bytes(data)
                files.append({"file": rel})
            entry[rid] = {"images": files}
        index.setdefault("scenarios", {})[scenario_id] = entry
        tmp = index_path.with_suffix(".json.tmp")
        tmp.write_text(json.dumps(index, indent=1, sort_keys=True) + "\n", "utf-8")
        tmp.replace(index_path)
    except OSError as exc:
        raise DescriberError(
            f"cannot keep the rendered images in {out_dir}: {exc.strerror or exc}"
        ) from None


def _safe(name: str) -> str:
    """A file-name part for an id ('hospital-v1/s3' -> 'hospital-v1_s3')."""
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in name)


class Describer:
    """The runner's describe hook: replaces each problem's texts with the VLM's descriptions."""

    def __init__(
        self,
        judge: Any,
        problem_set: Any,
        *,
        images_dir: Path | None = None,
        name: str = "",
        save_dir: Path | None = None,
    ):
        self.judge = judge
        self.problem_set = problem_set
        self.images_dir = images_dir
        self.save_dir = save_dir  # where rendered images are kept (the run's images/), if anywhere
        self.name = name or judge.name
        self._texts: dict[str, asyncio.Future[dict[str, str]]] = {}
        # a scenario's images, rendered once per run: a deferred scenario is asked again in
        # every batch round, and rendering is the cost of asking
        self._images: dict[str, dict[str, list[bytes]]] = {}

    @property
    def client(self) -> Any:
        """The describer's model client (its ``pending`` requests go into a batch file)."""
        return self.judge.model

    async def texts_of(self, bench_problem: Any) -> dict[str, str] | None:
        """The scenario's texts as described (``None`` in a dry run: the source texts stand in).

        Raises :class:`Deferred` while its describe requests wait for a batch.
        """
        scenario = bench_problem.scenario
        future = self._texts.get(scenario.id)
        if future is None or _deferred(future):
            # a deferred scenario is asked again in the next round (the answers may be in by then)
            future = self._texts[scenario.id] = asyncio.ensure_future(self._describe(bench_problem))
        return await asyncio.shield(future)

    async def _describe(self, bench_problem: Any) -> dict[str, str] | None:
        from cors.judges.llm import JudgeError

        scenario = bench_problem.scenario
        images = self._images.get(scenario.id)
        if images is None:
            images = self._images[scenario.id] = await self._images_of(bench_problem)
        regions = list(images)
        # every region is asked before any outcome counts, so a batch round collects them all
        answers = await asyncio.gather(
            *(self.judge.describe(images[r]) for r in regions), return_exceptions=True
        )
        for answer in answers:
            if isinstance(answer, Deferred):
                raise answer
        if getattr(self.client, "dry_run", False):
            return None  # placeholder answers: the run is only counted
        for rid, answer in zip(regions, answers):
            if isinstance(answer, JudgeError):
                raise JudgeError(f"region {rid!r}: {answer}") from None
            if isinstance(answer, BaseException):
                raise answer
        return {rid: answer.value for rid, answer in zip(regions, answers)}

    async def _images_of(self, bench_problem: Any) -> dict[str, list[bytes]]:
        scenario = bench_problem.scenario
        if self.images_dir is not None:
            return images_from_render_dir(self.images_dir, scenario.id)
        environment = self.problem_set.environments[bench_problem.env]
        images = await asyncio.to_thread(render_region_images, environment, scenario)
        if self.save_dir is not None:
            save_region_images(self.save_dir, scenario.id, images)
        return images

    async def __call__(self, bench_problem: Any, problem: Problem) -> Problem:
        texts = await self.texts_of(bench_problem)
        return problem if texts is None else dataclasses.replace(problem, texts=texts)


def _deferred(future: asyncio.Future) -> bool:
    """Whether ``future`` (maybe of an earlier round's event loop) is to be asked again."""
    return future.done() and (future.cancelled() or isinstance(future.exception(), Deferred))


def make_describer(
    spec: str,
    options: Any,
    problem_set: Any,
    *,
    images_dir: Path | None = None,
    base_url: str | None = None,
    save_dir: Path | None = None,
    spend: Any = None,
) -> Describer:
    """A describer over the VLM ``spec``, with the run's cache and limits (``options``).

    ``spend`` is the run's :class:`~cors.models.SpendCap` (the lineup's), shared with the
    judge's client; without it the describer has a cap of ``options.max_cost`` of its own."""
    from cors.judges.llm import LLMJudge
    from cors.models import make_model
    from cors.models.options import default_cache_path
    from cors.models.types import Settings

    cache = options.cache or str(default_cache_path())
    Path(cache).parent.mkdir(parents=True, exist_ok=True)
    client = make_model(
        spec,
        provider_options={"base_url": base_url if base_url is not None else options.base_url},
        cache=cache,
        max_connections=options.max_connections,
        timeout=options.timeout,
        spend_cap=spend if spend is not None else options.max_cost,
        dry_run=options.dry_run,
        defer=options.defer,
    )
    judge = LLMJudge(client, settings=Settings(max_tokens=max(options.max_tokens, 512)))
    return Describer(judge, problem_set, images_dir=images_dir, name=spec, save_dir=save_dir)
