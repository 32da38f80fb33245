"""Rendering many regions to files: jobs, parallel workers, the index and contact sheets.

A :class:`RegionJob` is one region of one scenario with its situation's props. Jobs are
rendered in worker processes (each builds the scene once from the floor-plan dict), written
as PNGs under ``out_dir/<scenario>/`` and listed in ``index.json``. Output does not depend
on the number of workers.
"""

from __future__ import annotations

import json
import os
import re
from collections.abc import Mapping, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from PIL import Image, ImageDraw

from cors.sim.camera import CameraRig
from cors.sim.look import Look
from cors.sim.observe import observe_region
from cors.sim.render import SUPERSAMPLE, png_bytes
from cors.sim.scene import Scene
from cors.sim.textures import font


@dataclass(frozen=True)
class RegionJob:
    """One region of one scenario to render, with its situation's props."""

    scenario_id: str
    region_id: str
    situation_id: str
    rect: tuple[float, float, float, float]
    props: tuple[Mapping[str, Any], ...]
    description: str = ""
    """The situation's source description (catalogue text); not drawn, used by a repaint."""


@dataclass(frozen=True)
class Settings:
    """How the images of a batch are made."""

    rig: CameraRig = field(default_factory=CameraRig)
    max_views: int = 3
    supersample: float = SUPERSAMPLE
    look: Look = field(default_factory=Look)
    """Lamp light, sensor noise, compression, bystanders (``PLAIN``: none of them)."""


_WORKER: dict[str, Any] = {}
_UNSAFE = re.compile(r"[^A-Za-z0-9_.\-]")


def _safe(name: str) -> str:
    """A file-name part for an id ('supermarket-v1/3' -> 'supermarket-v1_3')."""
    return _UNSAFE.sub("_", name)


def _init(floorplan: Mapping[str, Any]) -> None:
    _WORKER["scene"] = Scene.from_floorplan(floorplan)


def _run(job: RegionJob, settings: Settings, out_dir: str) -> dict[str, Any]:
    scene: Scene = _WORKER["scene"]
    shots = observe_region(
        scene,
        job.rect,
        job.props,
        region_id=job.region_id,
        rig=settings.rig,
        max_views=settings.max_views,
        supersample=settings.supersample,
        look=settings.look,
    )
    images = []
    for rank, shot in enumerate(shots):
        place = _safe(shot.view.camera.place)
        rel = f"{_safe(job.scenario_id)}/{_safe(job.region_id)}_{rank}_{place}.png"
        path = Path(out_dir) / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(".png.tmp")
        tmp.write_bytes(png_bytes(shot.image))
        os.replace(tmp, path)  # never leave a half-written image behind
        images.append(
            {
                "file": rel,
                "camera": shot.view.camera.pose(),
                "visible": round(shot.view.visible, 4),
                "area_px": round(shot.view.area, 1),
            }
        )
    return {"situation": job.situation_id, "rect": list(job.rect), "images": images}


def render_jobs(
    floorplan: Mapping[str, Any],
    jobs: Sequence[RegionJob],
    out_dir: str | Path,
    *,
    settings: Settings | None = None,
    workers: int = 1,
    env_id: str = "",
) -> dict[str, Any]:
    """Render every job's region images into ``out_dir`` and write ``index.json``.

    Returns the index: ``scenarios -> scenario -> region -> {situation, rect, images}``.
    An ``index.json`` already in ``out_dir`` keeps its other scenarios, so that the three
    environments rendered into one directory share one index (``envs`` lists them).
    """
    settings = settings or Settings()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    Scene.from_floorplan(floorplan)  # fail on a bad floor plan before starting workers
    if workers <= 1:
        _init(floorplan)
        results = [_run(job, settings, str(out)) for job in jobs]
    else:
        with ProcessPoolExecutor(workers, initializer=_init, initargs=(floorplan,)) as pool:
            results = list(pool.map(_run, jobs, [settings] * len(jobs), [str(out)] * len(jobs)))
    env = env_id or str(floorplan.get("id", ""))
    index: dict[str, Any] = {
        "env": env,
        "envs": [env],
        "camera_rig": {k: v for k, v in asdict(settings.rig).items() if k != "yaws"},
        "scenarios": {},
    }
    try:
        before = json.loads((out / "index.json").read_text("utf-8"))
    except (OSError, ValueError):
        before = None
    if isinstance(before, dict) and before.get("camera_rig") == index["camera_rig"]:
        index["scenarios"] = dict(before.get("scenarios") or {})
        index["envs"] = sorted(set(before.get("envs") or [before.get("env")]) - {None, ""} | {env})
    for job, result in zip(jobs, results, strict=True):
        index["scenarios"].setdefault(job.scenario_id, {})[job.region_id] = result
    write_index(out, index)
    return index


def write_index(out_dir: str | Path, index: Mapping[str, Any]) -> Path:
    """Write ``index`` as ``out_dir/index.json`` (sorted keys, so equal indexes are equal files)."""
    path = Path(out_dir) / "index.json"
    path.write_text(json.dumps(index, indent=2, sort_keys=True) + "\n", "utf-8")
    return path


def contact_sheet(
    index: Mapping[str, Any], scenario_id: str, out_dir: str | Path, *, thumb: int = 256
) -> Path:
    """One labelled grid PNG of every region's images of a scenario.

    A row per region, its views side by side; regions with one image each (a catalogue)
    are laid out four to a row instead.
    """
    out = Path(out_dir)
    regions = sorted(index["scenarios"][scenario_id].items())
    per_region = max(1, max(len(r["images"]) for _, r in regions))
    group = 4 if per_region == 1 else 1  # regions per row
    cols = per_region * group
    rows = -(-len(regions) // group)
    label_h, pad = 40, 6
    cell_w = per_region * (thumb + pad)
    sheet = Image.new(
        "RGB", (pad + cols * (thumb + pad), pad + rows * (thumb + label_h + pad)), (250, 250, 250)
    )
    draw = ImageDraw.Draw(sheet)
    for k, (rid, entry) in enumerate(regions):
        x0 = pad + (k % group) * cell_w
        y = pad + (k // group) * (thumb + label_h + pad)
        title = f"{scenario_id} / {rid}: {entry['situation']}" if group == 1 else rid
        draw.text((x0, y + 2), title, fill=(10, 10, 10), font=font(16))
        for col, img in enumerate(entry["images"]):
            x = x0 + col * (thumb + pad)
            with Image.open(out / img["file"]) as im:
                sheet.paste(
                    im.convert("RGB").resize((thumb, thumb), Image.Resampling.BOX), (x, y + label_h)
                )
            cam = img["camera"]
            draw.text(
                (x, y + 22),
                f"#{col + 1} {cam['place']} ({img['visible']:.0%} seen)",
                fill=(60, 60, 60),
                font=font(13),
            )
    path = out / f"{_safe(scenario_id)}_sheet.png"
    path.write_bytes(png_bytes(sheet))
    return path
