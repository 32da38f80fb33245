"""The run viewer: one self-contained HTML file to browse every problem, route and judgment.

``cors bench view DIR`` writes ``DIR/viewer.html``: no server and no network — the data
and any region images are inlined. A person filters problems by environment, problem
type, abstraction level, planner and outcome, and for one problem sees the map with every
planner's route, the regions with their texts and images, CoRS's ranking with the reason
behind each judgment, and the model calls and cost it took. A search box finds problem
ids (and ``viewer.html#PROBLEM-ID`` opens one). The list is paged, so runs of thousands of
records stay responsive. A partial run shows only its problems and says it is partial.

Region images come from a ``cors render`` directory: the one given, else the one the run
described (``run.json``), else the images a VLM describer rendered into the run's
``images/``.
"""

from __future__ import annotations

import base64
import json
import mimetypes
from collections.abc import Mapping, Sequence
from importlib import resources
from pathlib import Path
from typing import Any

from cors.benchmark.record import Record
from cors.benchmark.render_dirs import INDEX, render_dirs
from cors.benchmark.report import ordered_planners
from cors.benchmark.runner import RUN
from cors.errors import CorsError
from cors.planners import registry


def _polygon(shape) -> list[list[float]]:
    return [[round(x, 3), round(y, 3)] for x, y in list(shape.exterior.coords)[:-1]]


def _data_uri(path: str | Path) -> str | None:
    path = Path(path)
    if not path.is_file():
        return None
    mime = mimetypes.guess_type(path.name)[0] or "application/octet-stream"
    return f"data:{mime};base64," + base64.b64encode(path.read_bytes()).decode("ascii")


def _furniture(problem_set: Any, env: str) -> list[list[Any]]:
    environment = problem_set.environments.get(env)
    floorplan = getattr(environment, "floorplan", None) or {}
    out = []
    for item in floorplan.get("furniture", []) or []:
        rect = item.get("rect") if isinstance(item, Mapping) else None
        if rect and len(rect) == 4:
            x0, y0, x1, y1 = rect
            out.append([min(x0, x1), min(y0, y1), max(x0, x1), max(y0, y1), item.get("kind", "")])
    return out


def render_index(images_dir: str | Path) -> dict[tuple[str, str], list[str]]:
    """(scenario id, region id) → image paths, from a ``cors render`` ``index.json``, or from
    each render directory in ``images_dir`` (one per environment, say; the first that lists
    a scenario's region wins)."""
    out: dict[tuple[str, str], list[str]] = {}
    for d in render_dirs(images_dir) or [Path(images_dir)]:
        for key, files in _one_index(d).items():
            out.setdefault(key, files)
    return out


def _one_index(images_dir: Path) -> dict[tuple[str, str], list[str]]:
    index_path = images_dir / INDEX
    try:
        index = json.loads(index_path.read_text("utf-8"))
    except (OSError, ValueError) as exc:
        raise CorsError(f"{index_path}: cannot read the render index ({exc})") from None
    out: dict[tuple[str, str], list[str]] = {}
    for scenario_id, regions in (index.get("scenarios") or {}).items():
        for region_id, entry in regions.items():
            files = entry.get("images", []) if isinstance(entry, Mapping) else entry
            out[(scenario_id, region_id)] = [
                str(images_dir / (f["file"] if isinstance(f, Mapping) else f)) for f in files
            ]
    return out


def run_images(run_dir: str | Path) -> Path | None:
    """The images of a run: the render directory (or folder of them) it described, else its
    own ``images/``."""
    run_dir = Path(run_dir)
    try:
        given = json.loads((run_dir / RUN).read_text("utf-8")).get("settings", {}).get("images")
    except (OSError, ValueError, AttributeError):
        given = None
    for candidate in ([Path(given)] if given else []) + [run_dir / "images"]:
        if render_dirs(candidate):
            return candidate
    return None


def viewer_data(
    records: Sequence[Record],
    problem_set: Any,
    *,
    labels: Mapping[str, str] | None = None,
    images: Mapping[tuple[str, str], Sequence[str | Path]] | None = None,
    partial: str = "",
    failed: Mapping[str, Sequence[str]] | None = None,
) -> dict[str, Any]:
    """The data the page shows: scenarios (geometry once each), problems and compact records.

    ``partial`` (a run's "partial: n of N problems") limits the problems to those with a
    record and is shown on the page. ``failed`` (planner → ids of problems that failed and
    have no result, :attr:`cors.benchmark.report.Run.failed`) are marked failed in the list
    and counted in a banner."""
    failed = {p: sorted(ids) for p, ids in (failed or {}).items() if ids}
    failed_ids = {i for ids in failed.values() for i in ids}
    envs = {r.env for r in records} | {
        p.env
        for p in problem_set.problems
        if p.id in failed_ids or p.id.rsplit("/", 1)[0] in failed_ids
    }
    problems = [p for p in problem_set.problems if p.env in envs]
    if partial:
        ids = {r.id for r in records} | failed_ids
        problems = [p for p in problems if p.id in ids or p.id.rsplit("/", 1)[0] in ids]
    scenarios: dict[str, Any] = {}
    for p in problems:
        sc = p.scenario
        if sc.id in scenarios:
            continue
        tmap = sc.map
        regions = {}
        for rid, region in tmap.regions.items():
            paths = list((images or {}).get((sc.id, rid), region.images))
            regions[rid] = {
                "polygon": _polygon(region.shape),
                "text": p.texts.get(rid, region.text or ""),
                "images": [uri for uri in map(_data_uri, paths) if uri],
            }
        scenarios[sc.id] = {
            "env": p.env,
            "number": sc.number,
            "type": sc.type,
            "condition": sc.condition,
            "reference": str(sc.reference),
            "critical": sorted(sc.critical),
            "places": {str(q): [round(c, 3) for c in tmap.position(q)] for q in tmap.places},
            "edges": [[str(u), str(v)] for u, v, _ in tmap.edges()],
            "blocked": [[str(u), str(v)] for u, v in getattr(sc, "blocked", [])],
            "regions": regions,
            "furniture": _furniture(problem_set, p.env),
        }
    by_planner: dict[str, dict[str, Any]] = {}
    for r in records:
        by_planner.setdefault(r.planner, {})[r.id] = _page_record(r)
    names = {**registry.labels(), **(labels or {})}
    return {
        "partial": partial,
        "failed": failed,
        "planners": [
            {"id": p, "label": names.get(p, p)} for p in ordered_planners([*by_planner, *failed])
        ],
        "scenarios": scenarios,
        "problems": [
            {
                "id": p.id,
                "scenario": p.scenario.id,
                "pair": p.pair,
                "level": p.level,
                "phrasing": p.phrasing,
                "instruction": p.instruction,
                "start": str(p.start),
                "goal": str(p.goal),
            }
            for p in problems
        ],
        "records": by_planner,
    }


def _page_record(r: Record) -> dict[str, Any]:
    """What the page shows of one record."""
    trace = r.trace
    return {
        "route": None if r.route is None else list(r.route),
        "length": r.length,
        "crossed": None if r.crossed is None else list(r.crossed),
        "status": str(r.status),
        "outcome": None if r.outcome is None else r.outcome.to_json(),
        "ranking": None if trace is None or trace.ranking is None else [*map(list, trace.ranking)],
        "judgments": [
            {k: j.get(k) for k in ("kind", "regions", "answer", "reason", "fallback")}
            for j in (trace.judgments if trace else ())
        ],
        "calls": trace.calls if trace else 0,
        "rounds": trace.rounds if trace else 0,
        "fallbacks": trace.fallbacks if trace else 0,
        "cost": trace.cost if trace else None,
        **({"texts": dict(r.texts), "describer": r.describer} if r.texts else {}),
    }


def build_viewer(data: Mapping[str, Any], title: str = "CoRS benchmark run") -> str:
    """The self-contained HTML page for ``data`` (from :func:`viewer_data`)."""
    template = (
        resources.files("cors.benchmark").joinpath("templates/viewer.html").read_text("utf-8")
    )
    payload = json.dumps(data, separators=(",", ":"), sort_keys=True).replace("</", "<\\/")
    safe_title = title.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
    return template.replace("__TITLE__", safe_title).replace("__DATA__", payload)
