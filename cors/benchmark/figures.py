"""The paper's figures from stored results: behaviour match by problem type and level
(Fig. 4) and case studies (Fig. 5). PNG and vector (SVG or PDF) by the output's suffix."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cors.benchmark.markers import GOAL, GOAL_LABEL, START, START_LABEL
from cors.benchmark.metrics import LEVELS, TYPE_LABELS, TYPES, type_level_scores
from cors.benchmark.record import Record
from cors.benchmark.report import ordered_planners
from cors.errors import CorsError, install_hint
from cors.planners import registry

MARKERS = "osD^v<>P*X"
COLORS = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf")


class FigureError(CorsError):
    """A figure cannot be drawn from the given results."""


def _pyplot():
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise FigureError(f"figures need matplotlib: {install_hint('plot')}") from None
    return plt


def problem_type_figure(
    records: Sequence[Record],
    out: str | Path,
    labels: Mapping[str, str] | None = None,
    *,
    note: str = "",
) -> Path:
    """Fig. 4: behaviour match by problem type (panels) and abstraction level (x), one
    marker per planner; at ``base`` the marker is the mean of the phrasings, the bar their range.
    ``note`` (e.g. a partial run's "partial: 135 of 1350 problems") is printed above."""
    if not records:
        raise FigureError("no records to draw")
    plt = _pyplot()
    data = type_level_scores(records)
    names = {**registry.labels(), **(labels or {})}
    planners = ordered_planners(list(data))
    types = [t for t in TYPES if any((t, lv) in data[p] for p in planners for lv in LEVELS)]
    fig, axes = plt.subplots(
        1, len(types), figsize=(3.2 * len(types), 3.2), sharey=True, squeeze=False
    )
    width = 0.6 / max(1, len(planners))
    for ax, t in zip(axes[0], types):
        for k, planner in enumerate(planners):
            xs, ys, lo, hi = [], [], [], []
            for i, level in enumerate(LEVELS):
                cell = data[planner].get((t, level))
                if cell is None:
                    continue
                xs.append(i - 0.3 + width * (k + 0.5))
                ys.append(cell["mean"])
                # the bar runs from the lowest phrasing to the highest, around the mean
                lo.append(max(0.0, cell["mean"] - cell["min"]))
                hi.append(max(0.0, cell["max"] - cell["mean"]))
            ax.errorbar(
                xs,
                ys,
                yerr=[lo, hi],
                fmt=MARKERS[k % len(MARKERS)],
                color=COLORS[k % len(COLORS)],
                capsize=2,
                markersize=5,
                linewidth=1,
                label=names.get(planner, planner),
            )
        ax.set_title(TYPE_LABELS.get(t, t), fontsize=10)
        ax.set_xticks(range(len(LEVELS)), LEVELS)
        ax.set_ylim(-5, 105)
        ax.grid(axis="y", alpha=0.3)
    axes[0][0].set_ylabel("Behavior match (%)")
    handles, lbls = axes[0][0].get_legend_handles_labels()
    ncol = min(3, len(lbls))
    rows = -(-len(lbls) // ncol)
    fig.legend(handles, lbls, loc="lower center", ncol=ncol, fontsize=8, frameon=False)
    if note:
        fig.suptitle(note, fontsize=8, color="#7a5200")
    fig.tight_layout(rect=(0, 0.06 + 0.06 * rows, 1, 0.93 if note else 1))
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=150, metadata=_metadata(out))
    plt.close(fig)
    return out


def _metadata(out: Path) -> dict[str, Any]:
    # no creation dates: the same results give the same file
    suffix = out.suffix.lower()
    if suffix == ".png":
        return {"Software": None}
    if suffix == ".svg":
        return {"Date": None}
    if suffix == ".pdf":
        return {"CreationDate": None}
    return {}


def case_figure(
    records: Sequence[Record],
    problem_set: Any,
    problem_id: str,
    out: str | Path,
    *,
    labels: Mapping[str, str] | None = None,
    images: Mapping[str, Sequence[str | Path]] | None = None,
) -> Path:
    """Fig. 5 style, written to ``out``: see :func:`draw_case`."""
    plt = _pyplot()
    fig = draw_case(records, problem_set, problem_id, labels=labels, images=images)
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=150, metadata=_metadata(out))
    plt.close(fig)
    return out


def region_names(scenario: Any) -> dict[str, str]:
    """region id → ``"1 spill (spilled fluid)"``: its number in the figure, id and situation."""
    situations = {
        rid: getattr(r, "situation_id", "")
        for rid, r in (getattr(scenario, "regions", None) or {}).items()
    }
    out = {}
    for i, rid in enumerate(scenario.map.regions, 1):
        situation = situations.get(rid, "").replace("_", " ")
        out[rid] = f"{i} {rid}" + (f" ({situation})" if situation and situation != rid else "")
    return out


def draw_case(
    records: Sequence[Record],
    problem_set: Any,
    problem_id: str,
    *,
    labels: Mapping[str, str] | None = None,
    images: Mapping[str, Sequence[str | Path]] | None = None,
) -> Any:
    """One problem's map with each planner's route (offset where they coincide; CoRS on
    the map's own geometry), start ▲ and goal ★, its regions numbered and named on the map
    (red for critical), the ranking CoRS returned, a legend beneath the map, and each
    region's first image below that; the matplotlib figure."""
    problem, mine = _case_records(records, problem_set, problem_id)
    plt = _pyplot()
    names = {**registry.labels(), **(labels or {})}
    sc = problem.scenario
    tmap = sc.map
    regions = list(tmap.regions.items())
    named = region_names(sc)
    region_images = {rid: list((images or {}).get(rid, reg.images)) for rid, reg in regions}
    n_img = sum(1 for rid, _ in regions if region_images[rid])
    planners = ordered_planners(list(mine))
    layout = _CaseLayout.of(tmap, len(planners), n_img)
    fig = plt.figure(figsize=(layout.width, layout.height))
    ax = fig.add_axes((0.05, layout.y_map, 0.9, layout.map_h / layout.height))
    blocked = list(getattr(sc, "blocked", []))
    _draw_floor(ax, problem_set.environments.get(problem.env), tmap, blocked)
    _draw_regions(ax, regions, sc.critical, named)
    handles = _draw_routes(ax, tmap, planners, mine, names)
    handles += _draw_endpoints(ax, tmap, problem, bool(blocked))
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xticks([])
    ax.set_yticks([])
    # the legend sits beneath the map, never on it
    fig.legend(
        handles=handles,
        loc="upper center",
        bbox_to_anchor=(0.5, layout.y_map - 0.01 / layout.height),
        ncol=3,
        fontsize=7,
        frameon=False,
    )
    if not n_img:  # no image titles to name the regions: a key beneath the legend
        fig.text(
            0.5,
            0.02,
            "Regions: " + "; ".join(named[rid] for rid, _ in regions),
            ha="center",
            va="bottom",
            fontsize=7,
            wrap=True,
        )
    ax.set_title(_case_title(problem_id, problem.instruction, mine), fontsize=8)
    if n_img:
        shown = [(rid, region_images[rid][0]) for rid, _ in regions if region_images[rid]]
        _draw_images(fig, plt, shown, named, layout)
    return fig


def _case_records(
    records: Sequence[Record], problem_set: Any, problem_id: str
) -> tuple[Any, dict[str, Record]]:
    """The problem and each planner's record of it (or of its pair); :class:`FigureError` if
    the benchmark has no such problem or the records none of it."""
    problem = next((p for p in problem_set.problems if p.id == problem_id), None)
    if problem is None:
        raise FigureError(f"no problem {problem_id!r} in the benchmark")
    pair = problem_id.rsplit("/", 1)[0]
    mine = {r.planner: r for r in records if r.id in (problem_id, pair)}
    if not mine:
        raise FigureError(f"the run has no record for problem {problem_id!r}")
    return problem, mine


@dataclass(frozen=True)
class _CaseLayout:
    """Heights in inches: title, map, legend, images; the map keeps the plan's aspect ratio."""

    width: float
    height: float
    map_h: float
    img_h: float
    y_map: float

    @classmethod
    def of(cls, tmap: Any, n_planners: int, n_img: int) -> _CaseLayout:
        xs_all = [tmap.position(p)[0] for p in tmap.places]
        ys_all = [tmap.position(p)[1] for p in tmap.places]
        aspect = (max(ys_all) - min(ys_all) + 2) / max(1e-9, max(xs_all) - min(xs_all) + 2)
        width = 7.0
        map_h = min(6.0, max(2.5, 0.9 * width * aspect))
        n_legend = n_planners + 4
        legend_h = 0.22 * -(-n_legend // 3) + 0.2 + (0.0 if n_img else 0.25)
        title_h, img_h = 0.75, (1.9 if n_img else 0.0)
        height = title_h + map_h + legend_h + img_h + 0.1
        return cls(width, height, map_h, img_h, (img_h + legend_h + 0.05) / height)


def _draw_floor(ax: Any, environment: Any, tmap: Any, blocked: Sequence[tuple[Any, Any]]) -> None:
    """Furniture, the map's edges, and the scenario's blocked edges (dashed red)."""
    from matplotlib.patches import Rectangle

    for item in (getattr(environment, "floorplan", None) or {}).get("furniture", []) or []:
        x0, y0, x1, y1 = item["rect"]
        ax.add_patch(
            Rectangle(
                (min(x0, x1), min(y0, y1)), abs(x1 - x0), abs(y1 - y0), color="#d7d2c8", zorder=0
            )
        )
    for u, v, _ in tmap.edges():
        (x0, y0), (x1, y1) = tmap.position(u), tmap.position(v)
        ax.plot([x0, x1], [y0, y1], color="#c8c8c8", linewidth=0.8, zorder=1)
    for u, v in blocked:
        (x0, y0), (x1, y1) = tmap.position(u), tmap.position(v)
        ax.plot([x0, x1], [y0, y1], color="#c62828", linestyle="--", linewidth=1.2, zorder=1)


def _draw_regions(
    ax: Any, regions: Sequence[tuple[str, Any]], critical: Any, named: Mapping[str, str]
) -> None:
    """Each region (red if critical), numbered and named just above it."""
    from matplotlib.patches import Polygon as MplPolygon

    for rid, reg in regions:
        crit = rid in critical
        ax.add_patch(
            MplPolygon(
                list(reg.shape.exterior.coords),
                closed=True,
                alpha=0.4,
                zorder=2,
                color="#e53935" if crit else "#ffb300",
            )
        )
        # the name just above the region, so it hides no route through it
        x0, _, x1, top = reg.shape.bounds
        number, _, _ = named[rid].partition(" ")
        ax.text(
            (x0 + x1) / 2,
            top + 0.15,
            f"{number} {rid}",
            ha="center",
            va="bottom",
            fontsize=7.5,
            weight="bold",
            zorder=7,
            bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.8},
        )


def _draw_routes(
    ax: Any,
    tmap: Any,
    planners: Sequence[str],
    mine: Mapping[str, Record],
    names: Mapping[str, str],
) -> list[Any]:
    """Each planner's route, offset from the others' (CoRS on the map); the legend handles."""
    from matplotlib.lines import Line2D

    step = 0.25
    handles = []
    for k, planner in enumerate(planners):
        route = mine[planner].route
        label = names.get(planner, planner)
        if not route:
            handles.append(
                Line2D(
                    [],
                    [],
                    color=COLORS[k % len(COLORS)],
                    linestyle=":",
                    label=label + " (no route)",
                )
            )
            continue
        off = 0.0 if planner == "cors" else step * (k - (len(planners) - 1) / 2)
        xs = [tmap.position(p)[0] + off for p in route]
        ys = [tmap.position(p)[1] + off for p in route]
        (line,) = ax.plot(
            xs, ys, color=COLORS[k % len(COLORS)], linewidth=2.2, alpha=0.9, zorder=3, label=label
        )
        handles.append(line)
    return handles


def _draw_endpoints(ax: Any, tmap: Any, problem: Any, blocked: bool) -> list[Any]:
    """Start ▲ and goal ★ on the map; the legend handles for them and the region colours."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    sx, sy = tmap.position(problem.start)
    gx, gy = tmap.position(problem.goal)
    ax.plot([sx], [sy], markersize=10, zorder=6, **START)
    ax.plot([gx], [gy], markersize=14, zorder=6, **GOAL)
    handles = [
        Line2D([], [], markersize=8, label=f"{START_LABEL} {problem.start}", **START),
        Line2D([], [], markersize=11, label=f"{GOAL_LABEL} {problem.goal}", **GOAL),
        Patch(color="#ffb300", alpha=0.4, label="region"),
        Patch(color="#e53935", alpha=0.4, label="critical region"),
    ]
    if blocked:
        handles.append(Line2D([], [], color="#c62828", linestyle="--", label="blocked edge"))
    return handles


def _case_title(problem_id: str, instruction: str, mine: Mapping[str, Record]) -> str:
    """The problem id, its instruction, and the ranking CoRS (else the reference) returned."""
    shown = mine.get("cors") or mine.get("reference")
    ranking = shown.trace.ranking if shown is not None and shown.trace is not None else None
    title = f"{problem_id}\n“{instruction}”"
    if ranking:
        title += "\nranking: " + " > ".join(" = ".join(g) for g in ranking)
    return title


def _draw_images(
    fig: Any,
    plt: Any,
    shown: Sequence[tuple[str, str | Path]],
    named: Mapping[str, str],
    layout: _CaseLayout,
) -> None:
    """Each region's first image in a row beneath the legend, titled with its name."""
    for j, (rid, path) in enumerate(shown):
        iax = fig.add_axes(
            (
                0.05 + j * 0.9 / len(shown),
                0.02,
                0.9 / len(shown) - 0.02,
                (layout.img_h - 0.3) / layout.height,
            )
        )
        try:
            iax.imshow(plt.imread(str(path)))
        except (OSError, ValueError, SyntaxError):
            iax.text(0.5, 0.5, "image unreadable", ha="center", va="center")
        iax.set_title(named[rid], fontsize=8)
        iax.axis("off")
