"""The benchmark's metrics (docs/benchmark.md), computed from result records.

Each record (:class:`~cors.benchmark.record.Record`) is one planner's answer to one
problem (or, for a planner that reads no instruction, to one scenario and endpoint pair,
which stands for its five instructions equally). A record carries the inputs of every
metric — ``crossed``, ``detour``, the reference's ``crossed`` and ``detour``, the
scenario's ``critical`` regions and ``detour_right`` — so that metrics, and any new table,
are computed from stored rows without a rerun.

* **Behavior match** (↑): ``crossed(P) == crossed(ref)`` and ``detour(P) == detour(ref)``.
* **Critical violation** (↓): among problems whose scenario has a critical region, the
  fraction whose route crosses one.
* **Over-conservatism** (↓): among problems where no detour is right, the fraction whose
  route detours.
* **Pair agreement** (↑): among the region-to-region comparisons a planner made, the
  fraction that agree with the reference ranking (a tie is a judgment too); pooled over
  problems. ``None`` for a planner that made no comparison.

A rate over no problems is ``None``, never 0.
"""

from __future__ import annotations

import math
from collections import defaultdict
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

from cors.benchmark.record import Outcome, Record
from cors.core.ranking import Ranking
from cors.planners.base import Status

METRICS = ("behavior_match", "critical_violation", "over_conservatism", "pair_agreement")


def judge_record(
    *,
    crossed: Iterable[str] | None,
    detour: bool | None,
    ref_crossed: Iterable[str],
    ref_detour: bool,
    critical: Iterable[str],
    detour_right: bool,
) -> Outcome:
    """The per-problem outcome: behaviour match, critical violation, over-conservatism.

    ``crossed`` and ``detour`` are ``None`` when the planner returned no route; that is
    never a match, and counts as neither a violation nor a detour.
    """
    critical = set(critical)
    if crossed is None or detour is None:
        return Outcome(
            behavior_match=False,
            critical_violation=False if critical else None,
            over_conservatism=None if detour_right else False,
        )
    crossed = set(crossed)
    return Outcome(
        behavior_match=crossed == set(ref_crossed) and detour == ref_detour,
        critical_violation=bool(crossed & critical) if critical else None,
        over_conservatism=None if detour_right else detour,
    )


def pair_agreement_counts(
    judgments: Sequence[Mapping[str, Any]], reference: Ranking
) -> tuple[int, int]:
    """(agreeing, total) over the ``compare`` judgments, against the reference ranking."""
    agree = total = 0
    level = reference.level
    for j in judgments:
        if j.get("kind") != "compare":
            continue
        a, b = j["regions"]
        if a not in level or b not in level:
            continue
        want = "a" if level[a] < level[b] else "b" if level[b] < level[a] else "tie"
        total += 1
        agree += j["answer"] == want
    return agree, total


def rate(values: Iterable[bool | None]) -> float | None:
    """The fraction of true values among the ones that apply (not ``None``), or ``None``."""
    applicable = [v for v in values if v is not None]
    if not applicable:
        return None
    return sum(applicable) / len(applicable)


def percent(x: float | None) -> float | None:
    """A fraction as a per cent with one decimal."""
    return None if x is None else round(100.0 * x, 1)


def scores(records: Sequence[Record]) -> dict[str, Any]:
    """The four metrics (per cent, one decimal) over ``records``, with ``n`` and model counts."""
    agree = sum(r.pairs.agree for r in records if r.pairs)
    total = sum(r.pairs.total for r in records if r.pairs)
    outcomes = [r.outcome for r in records if r.outcome is not None]
    out: dict[str, Any] = {
        "behavior_match": percent(rate(o.behavior_match for o in outcomes)),
        "critical_violation": percent(rate(o.critical_violation for o in outcomes)),
        "over_conservatism": percent(rate(o.over_conservatism for o in outcomes)),
        "pair_agreement": percent(agree / total) if total else None,
        "n": len(records),
    }
    trace = [r.trace for r in records if r.trace is not None]
    out["calls"] = sum(t.calls for t in trace)
    usage = [t.usage for t in trace]
    out["input_tokens"] = sum(u.get("input_tokens", 0) for u in usage)
    out["output_tokens"] = sum(u.get("output_tokens", 0) for u in usage)
    costs = [u.get("cost", 0.0) for u in usage if u]
    out["cost"] = None if any(c is None for c in costs) else round(sum(costs), 6)
    out["fallbacks"] = sum(t.fallbacks for t in trace)
    out["no_route"] = sum(r.status == Status.NO_ROUTE for r in records)
    out["fallback_shortest"] = sum(r.status == Status.FALLBACK_SHORTEST for r in records)
    return out


def summarise(records: Iterable[Record]) -> dict[str, Any]:
    """``{"planners": {name: {env: scores, ..., "all": scores}}}`` over all records but the
    errors (``status: "error"``: the problem failed and has no result)."""
    by: dict[str, dict[str, list[Record]]] = defaultdict(lambda: defaultdict(list))
    for r in records:
        if r.is_error:
            continue  # a problem that failed has no result: it counts in no metric
        by[r.planner][r.env].append(r)
    planners: dict[str, Any] = {}
    for name in sorted(by):
        envs = by[name]
        planners[name] = {env: scores(envs[env]) for env in sorted(envs)}
        planners[name]["all"] = scores([r for env in sorted(envs) for r in envs[env]])
    return {"planners": planners}


# -- behaviour match by problem type and instruction level (the paper's Fig. 4) ----------

TYPES = ("unstated_care", "situational_urgency", "robot_duty", "available_detour")
TYPE_LABELS = {
    "unstated_care": "Unstated care",
    "situational_urgency": "Situational urgency",
    "robot_duty": "Robot duty",
    "available_detour": "Available detour",
}
LEVELS = ("coarse", "base", "detailed")


def type_level_scores(
    records: Sequence[Record],
) -> dict[str, dict[tuple[str, str], dict[str, float]]]:
    """Behaviour match (per cent) per planner, problem type and level, pooled over environments.

    For ``base`` the value is the mean of the three phrasings, with their min and max
    (``min <= mean <= max`` always: equal phrasings have their own value as the mean); a
    planner that reads no instruction has one value per type, shown at every level.
    """
    acc: dict[str, dict[tuple[str, str, int], list[int]]] = defaultdict(
        lambda: defaultdict(lambda: [0, 0])
    )
    for r in records:
        levels = (
            [(r.level, r.phrasing)]
            if r.level
            else [("coarse", 1), ("base", 1), ("base", 2), ("base", 3), ("detailed", 1)]
        )
        for level, phrasing in levels:
            cell = acc[r.planner][(r.type, level, phrasing or 0)]
            cell[0] += bool(r.outcome and r.outcome.behavior_match)
            cell[1] += 1
    out: dict[str, dict[tuple[str, str], dict[str, float]]] = {}
    for planner, cells in acc.items():
        out[planner] = {}
        for t in TYPES:
            for level in LEVELS:
                values = [
                    100.0 * c[0] / c[1]
                    for (tt, lv, _), c in sorted(cells.items())
                    if tt == t and lv == level and c[1]
                ]
                if values:
                    lo, hi = min(values), max(values)
                    # in [min, max] though the float mean of equal values may land an ulp above
                    mean = min(max(math.fsum(values) / len(values), lo), hi)
                    out[planner][(t, level)] = {"mean": mean, "min": lo, "max": hi}
    return out
