"""Scenario figures: the floor plan, the map, a scenario's regions and its routes (matplotlib).

Imported only by ``cors bench plot``; matplotlib is the ``plot`` extra.
"""

from __future__ import annotations

from pathlib import Path
from statistics import median

import matplotlib

matplotlib.use("Agg")  # files only; never open a window

import matplotlib.pyplot as plt
from matplotlib.patches import Rectangle

from cors.benchmark.conditions import rho, shortest_length
from cors.benchmark.markers import GOAL, GOAL_LABEL, START, START_LABEL
from cors.core.search import search

KIND_COLOURS = {
    "shelf": "#a07850",
    "checkout": "#607080",
    "counter": "#8a8a8a",
    "table": "#c8a070",
    "chair": "#b09070",
    "bar": "#704030",
    "piano": "#202020",
    "bed": "#c0d0e0",
    "desk": "#9090a0",
    "cabinet": "#808070",
    "plant": "#50a050",
    "door": "#e0e0e0",
    "lift": "#707090",
    "bench": "#a09080",
    "fridge": "#c0e0f0",
    "stage": "#906090",
}


def along_aisle(tmap, rid: str, rect) -> tuple[str, float]:
    """The direction the map's edges mostly run in inside region ``rid`` (``x`` or ``y``)
    and the region's extent in it: how deep the region is along its aisle."""
    run = {"x": 0.0, "y": 0.0}
    for u, v in tmap.edges_in(rid):
        (xa, ya), (xb, yb) = tmap.position(u), tmap.position(v)
        run["x" if abs(xb - xa) >= abs(yb - ya) else "y"] += tmap.inside(u, v).get(rid, 0.0)
    x0, y0, x1, y1 = rect
    axis = "x" if run["x"] > run["y"] else "y"
    return axis, (x1 - x0) if axis == "x" else (y1 - y0)


def _extent_arrow(ax, rect, axis: str, extent: float, colour: str) -> None:
    """A dimension line beside the region along its aisle, labelled with the extent."""
    x0, y0, x1, y1 = rect
    style = {"arrowstyle": "<->", "color": colour, "lw": 1.2}
    if axis == "y":
        ax.annotate("", (x1 + 0.35, y0), (x1 + 0.35, y1), arrowprops=style, zorder=6)
        ax.text(
            x1 + 0.5,
            (y0 + y1) / 2,
            f"{extent:.1f} m",
            fontsize=7,
            color=colour,
            rotation=90,
            va="center",
            ha="left",
            zorder=6,
        )
    else:
        ax.annotate("", (x0, y0 - 0.35), (x1, y0 - 0.35), arrowprops=style, zorder=6)
        ax.text(
            (x0 + x1) / 2,
            y0 - 0.5,
            f"{extent:.1f} m",
            fontsize=7,
            color=colour,
            va="top",
            ha="center",
            zorder=6,
        )


def plot_scenario(env, scn, path: Path) -> None:
    """Draw scenario ``scn`` of ``env`` with every endpoint pair's shortest and reference routes."""
    fp = env.floorplan
    width, depth = fp["size"]
    fig, ax = plt.subplots(figsize=(width / 3.2 + 2, depth / 3.2 + 1.2))
    for zone in fp["zones"]:
        x0, y0, x1, y1 = zone["rect"]
        ax.add_patch(
            Rectangle(
                (x0, y0), x1 - x0, y1 - y0, color=zone.get("floor", "#eeeeee"), alpha=0.35, lw=0
            )
        )
    for item in fp["furniture"]:
        x0, y0, x1, y1 = item["rect"]
        ax.add_patch(
            Rectangle(
                (x0, y0), x1 - x0, y1 - y0, color=KIND_COLOURS.get(item["kind"], "#999999"), lw=0
            )
        )
    for wall in fp["walls"]:
        (xa, ya), (xb, yb) = wall["from"], wall["to"]
        ax.plot([xa, xb], [ya, yb], color="black", lw=2)
    tmap = scn.map
    blocked = {frozenset(e) for e in scn.blocked}
    for u, v, _ in env.map.edges():
        (xa, ya), (xb, yb) = env.map.position(u), env.map.position(v)
        if frozenset((u, v)) in blocked:
            ax.plot([xa, xb], [ya, yb], color="red", lw=2, ls=":")
            mx, my = (xa + xb) / 2, (ya + yb) / 2
            ax.plot([mx], [my], marker="x", color="red", ms=10, mew=3)
        else:
            ax.plot([xa, xb], [ya, yb], color="#bbbbbb", lw=0.8)
    xs = [tmap.position(p)[0] for p in tmap.places]
    ys = [tmap.position(p)[1] for p in tmap.places]
    ax.scatter(xs, ys, s=6, color="#666666", zorder=3)
    for rid, region in scn.regions.items():
        x0, y0, x1, y1 = region.rect
        crit = rid in scn.critical
        ax.add_patch(
            Rectangle(
                (x0, y0),
                x1 - x0,
                y1 - y0,
                facecolor="#ff000055" if crit else "#ffa50066",
                edgecolor="red" if crit else "darkorange",
                lw=1.5,
                zorder=4,
            )
        )
        axis, extent = along_aisle(tmap, rid, region.rect)
        _extent_arrow(ax, region.rect, axis, extent, "red" if crit else "darkorange")
        ax.annotate(
            f"{rid}\n({region.situation_id})",
            ((x0 + x1) / 2, y1 + 0.2),
            ha="center",
            va="bottom",
            fontsize=7,
            zorder=6,
            bbox={"boxstyle": "round", "fc": "white", "alpha": 0.8, "lw": 0},
        )
    for s, g in scn.pairs:
        short = shortest_length(tmap, s, g)
        ref = search(tmap, s, g, scn.reference)
        for route, colour, lw, off in ((short, "#1f77b4", 1.2, -0.12), (ref, "#2ca02c", 2.0, 0.12)):
            pts = [tmap.position(p) for p in route.places]
            ax.plot(
                [x + off for x, _ in pts],
                [y + off for _, y in pts],
                color=colour,
                lw=lw,
                alpha=0.55,
                zorder=5,
            )
        (sx, sy), (gx, gy) = tmap.position(s), tmap.position(g)
        ax.plot([sx], [sy], ms=6, zorder=7, **START)
        ax.plot([gx], [gy], ms=9, zorder=7, **GOAL)
    ax.plot([], [], ms=6, label=START_LABEL, **START)
    ax.plot([], [], ms=9, label=GOAL_LABEL, **GOAL)
    ax.plot([], [], color="#1f77b4", lw=1.2, label="shortest route")
    ax.plot([], [], color="#2ca02c", lw=2.0, label="reference route")
    ax.plot([], [], color="red", ls=":", label="blocked edge")
    ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=8)
    rhos = sorted(v for v in (rho(scn, s, g) for s, g in scn.pairs) if v is not None)
    spread = f"; ρ {rhos[0]:.1f}–{rhos[-1]:.1f}, median {median(rhos):.1f}" if rhos else ""
    title = (
        f"{scn.id}: {scn.type} / {scn.condition}\nreference: {scn.reference}; "
        f"detour right: {'yes' if scn.detour_right else 'no'}{spread}; "
        "arrows: each region's extent along its aisle"
    )
    ax.set_title(title, fontsize=9)
    ax.set_xlim(-0.5, width + 0.5)
    ax.set_ylim(-0.5, depth + 0.5)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    fig.tight_layout()
    fig.savefig(path, dpi=90, bbox_inches="tight")
    plt.close(fig)
