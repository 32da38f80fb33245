"""The run viewer: one self-contained HTML file to browse every problem, route and judgment.

``cors bench view DIR`` writes ``DIR/viewer.html``: no server and no network — the data
and any region images are inlined. A person filters problems by environment, problem
type, abstraction level, planner and outcome, and for one problem sees the map with every
planner's route, the regions with their texts and images, CoRS's ranking with the reason
behind each judgment, and the model calls and cost it took. The list is paged, so runs of
thousands of records stay responsive.
"""

from __future__ import annotations

import base64
import json
import mimetypes
from collections.abc import Mapping, Sequence
from importlib import resources
from pathlib import Path
from typing import Any

from cors.benchmark.report import LABELS, ordered_planners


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


def viewer_data(
    records: Sequence[Mapping[str, Any]],
    problem_set: Any,
    *,
    labels: Mapping[str, str] | None = None,
    images: Mapping[tuple[str, str], Sequence[str | Path]] | None = None,
) -> dict[str, Any]:
    """The data the page shows: scenarios (geometry once each), problems and compact records."""
    envs = {r["env"] for r in records}
    problems = [p for p in problem_set.problems if p.env in envs]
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
        trace = r.get("trace", {})
        by_planner.setdefault(r["planner"], {})[r["id"]] = {
            "route": r["route"],
            "length": r["length"],
            "crossed": r["crossed"],
            "status": r["status"],
            "outcome": r["outcome"],
            "ranking": trace.get("ranking"),
            "judgments": [
                {k: j.get(k) for k in ("kind", "regions", "answer", "reason", "fallback")}
                for j in trace.get("judgments", [])
            ],
            "calls": trace.get("calls", 0),
            "rounds": trace.get("rounds", 0),
            "fallbacks": trace.get("fallbacks", 0),
            "cost": (trace.get("usage") or {}).get("cost"),
            **({"texts": r["texts"], "describer": r.get("describer")} if r.get("texts") else {}),
        }
    names = {**LABELS, **(labels or {})}
    return {
        "planners": [{"id": p, "label": names.get(p, p)} for p in ordered_planners(list(by_planner))],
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


def build_viewer(data: Mapping[str, Any], title: str = "CoRS benchmark run") -> str:
    """The self-contained HTML page for ``data`` (from :func:`viewer_data`)."""
    template = resources.files("cors.benchmark").joinpath("templates/viewer.html").read_text("utf-8")
    payload = json.dumps(data, separators=(",", ":"), sort_keys=True).replace("</", "<\\/")
    safe_title = title.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
    return template.replace("__TITLE__", safe_title).replace("__DATA__", payload)
