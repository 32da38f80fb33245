"""Tables from stored results: the paper's Table I layout, from ``results.jsonl`` alone."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from cors.benchmark.metrics import summarise

PLANNER_ORDER = ("shortest", "uniform", "oracle", "direct", "candidates", "absolute", "cors", "reference")
LABELS = {
    "shortest": "Shortest path",
    "uniform": "Uniform caution",
    "oracle": "Oracle ranking",
    "direct": "Direct planning",
    "candidates": "Candidate selection",
    "absolute": "Absolute scoring",
    "cors": "CoRS",
    "reference": "CoRS, reference judge (upper bound)",
}
ENV_LABELS = {"supermarket": "Supermarket", "restaurant": "Restaurant", "hospital": "Hospital"}
ENV_ORDER = ("supermarket", "restaurant", "hospital")


def ordered_planners(names: Sequence[str]) -> list[str]:
    known = [p for p in PLANNER_ORDER if p in names]
    return known + sorted(set(names) - set(known))


def _cell(x: float | None) -> str:
    return "–" if x is None else f"{x:.1f}"


def table_one(records: Sequence[Mapping[str, Any]], labels: Mapping[str, str] | None = None) -> str:
    """Table I as markdown: behaviour match, critical violation and over-conservatism per
    planner and environment (per cent)."""
    summary = summarise(records)["planners"]
    if not summary:
        return "_no results_\n"
    envs = [e for e in ENV_ORDER if any(e in s for s in summary.values())]
    envs += sorted({e for s in summary.values() for e in s if e != "all"} - set(envs))
    names = {**LABELS, **(labels or {})}
    metrics = [("behavior_match", "BM ↑"), ("critical_violation", "CV ↓"), ("over_conservatism", "OC ↓")]
    header = ["Planner"] + [f"{short} {ENV_LABELS.get(e, e)}" for _, short in metrics for e in envs]
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join(["---"] + [":-:"] * (len(header) - 1)) + "|"]
    for planner in ordered_planners(list(summary)):
        row = [names.get(planner, planner)]
        for key, _ in metrics:
            row += [_cell(summary[planner].get(e, {}).get(key)) for e in envs]
        lines.append("| " + " | ".join(row) + " |")
    counts = ", ".join(
        f"{names.get(p, p)} n={summary[p]['all']['n']}" for p in ordered_planners(list(summary))
    )
    lines.append("")
    lines.append(
        "All values in %. BM: behavior match; CV: critical violation; OC: over-conservatism. "
        f"Records: {counts}. Planners that read no instruction solve each scenario and "
        "endpoint pair once; the others solve all five instructions."
    )
    return "\n".join(lines) + "\n"
