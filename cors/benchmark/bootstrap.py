"""Cluster bootstrap confidence intervals for the benchmark's rates.

The problems of one scenario share its regions, and the five instructions of one endpoint
pair share its map geometry, so they are not independent draws. The interval therefore
resamples **clusters**: within each environment, scenarios with replacement, and within
each drawn scenario, its endpoint pairs with replacement; every record of a drawn pair
(all its instructions) comes along. Environments are strata: each keeps its number of
scenarios. The interval is the percentile interval of the resampled rates.

A resample can draw only records where the rate does not apply (a denominator of 0, e.g.
only scenarios without a critical region); it has no rate and is dropped. The interval
says how many it dropped (:attr:`Interval.dropped`), since many drops mean the interval
rests on fewer resamples than asked for.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from cors.benchmark.record import Record

Fraction = Callable[[Record], tuple[float, float]]
"""A record's contribution to a rate: (numerator, denominator), (0, 0) where it does not apply."""


def outcome_fraction(key: str) -> Fraction:
    """The fraction for an outcome flag (``behavior_match``, ``critical_violation``,
    ``over_conservatism``)."""

    def fraction(record: Record) -> tuple[float, float]:
        v = None if record.outcome is None else getattr(record.outcome, key)
        return (0.0, 0.0) if v is None else (float(bool(v)), 1.0)

    return fraction


def pairs_fraction(record: Record) -> tuple[float, float]:
    """The fraction for pair agreement: the record's agreeing comparisons of all it made."""
    p = record.pairs
    return (0.0, 0.0) if p is None else (float(p.agree), float(p.total))


class Interval(tuple):
    """``(low, high)`` in per cent, with ``reps`` resamples asked for and ``dropped`` of them
    dropped for an empty denominator (the percentiles are over the other ``reps - dropped``)."""

    reps: int
    dropped: int

    def __new__(cls, low: float, high: float, *, reps: int, dropped: int) -> Interval:
        interval = super().__new__(cls, (low, high))
        interval.reps = reps
        interval.dropped = dropped
        return interval

    def __repr__(self) -> str:
        return f"Interval({self[0]}, {self[1]}, reps={self.reps}, dropped={self.dropped})"


def cluster_interval(
    records: Sequence[Record],
    fraction: Fraction,
    *,
    reps: int = 2000,
    seed: int = 0,
    level: float = 0.95,
) -> Interval | None:
    """The ``level`` percentile interval (per cent, one decimal) of a pooled rate, or None.

    None when no record applies, or when every resample was dropped."""
    # env -> scenario -> pair -> [num, den]
    tree: dict[str, dict[str, dict[Any, list[float]]]] = defaultdict(lambda: defaultdict(dict))
    for r in records:
        num, den = fraction(r)
        cell = tree[r.env][r.scenario].setdefault(r.pair, [0.0, 0.0])
        cell[0] += num
        cell[1] += den
    if sum(c[1] for env in tree.values() for sc in env.values() for c in sc.values()) == 0:
        return None
    rng = np.random.default_rng(seed)
    num_total = np.zeros(reps)
    den_total = np.zeros(reps)
    for env in sorted(tree):
        scenarios = [tree[env][s] for s in sorted(tree[env])]
        arrays = [
            np.array([cell for _, cell in sorted(sc.items(), key=lambda kv: str(kv[0]))])
            for sc in scenarios
        ]
        n = len(arrays)
        drawn = rng.integers(0, n, size=(reps, n))
        for k in range(n):
            for s, arr in enumerate(arrays):
                mask = drawn[:, k] == s
                m = int(mask.sum())
                if not m:
                    continue
                picks = rng.integers(0, len(arr), size=(m, len(arr)))
                num_total[mask] += arr[picks, 0].sum(axis=1)
                den_total[mask] += arr[picks, 1].sum(axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        rates = np.where(den_total > 0, num_total / den_total, np.nan)
    dropped = int(np.isnan(rates).sum())
    if dropped == reps:
        return None
    alpha = (1.0 - level) / 2.0
    lo, hi = np.nanquantile(rates, [alpha, 1.0 - alpha])
    return Interval(
        round(100.0 * float(lo), 1), round(100.0 * float(hi), 1), reps=reps, dropped=dropped
    )
