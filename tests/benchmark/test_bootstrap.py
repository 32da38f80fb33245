"""Cluster bootstrap intervals: they contain the estimate, shrink with data, and respect clusters."""

from __future__ import annotations

import random

import numpy as np

from cors.benchmark.bootstrap import cluster_interval, outcome_fraction, pairs_fraction
from tests.benchmark.records import record


def records(pattern, scenarios=9, pairs=10, per_pair=5, env="e"):
    out = []
    for s in range(scenarios):
        for p in range(pairs):
            for i in range(per_pair):
                out.append(
                    record(
                        env=env,
                        scenario=f"s{s}",
                        pair=p,
                        bm=pattern(s, p, i),
                        id=f"{env}/s{s}/p{p:02d}/i{i}",
                    )
                )
    return out


BM = outcome_fraction("behavior_match")


def test_a_constant_outcome_has_a_degenerate_interval():
    assert cluster_interval(records(lambda s, p, i: True), BM) == (100.0, 100.0)


def test_the_interval_contains_the_estimate_and_is_seeded():
    recs = records(lambda s, p, i: (s + p) % 3 == 0)
    lo, hi = cluster_interval(recs, BM, seed=1)
    est = 100 * sum(r.outcome.behavior_match for r in recs) / len(recs)
    assert lo <= est <= hi
    assert cluster_interval(recs, BM, seed=1) == (lo, hi)


def test_outcomes_that_vary_only_between_scenarios_give_a_wider_interval_than_within():
    # same overall rate (1/3); clustered by scenario vs spread evenly over instructions
    by_scenario = records(lambda s, p, i: s % 3 == 0)
    within_pairs = records(lambda s, p, i: (s * 50 + p * 5 + i) % 3 == 0)
    lo1, hi1 = cluster_interval(by_scenario, BM)
    lo2, hi2 = cluster_interval(within_pairs, BM)
    assert hi1 - lo1 > 2 * (hi2 - lo2)


def pairs_bootstrap(pattern, scenarios=9, pairs=10, reps=2000, seed=7):
    """The 95 % interval of the two-stage bootstrap, written out independently of the
    module: scenarios with replacement, then endpoint pairs with replacement in each."""
    rng = random.Random(seed)
    rates = []
    for _ in range(reps):
        drawn = [
            (s, rng.randrange(pairs))
            for s in (rng.randrange(scenarios) for _ in range(scenarios))
            for _ in range(pairs)
        ]
        rates.append(sum(bool(pattern(s, p, 0)) for s, p in drawn) / len(drawn))
    lo, hi = np.quantile(rates, [0.025, 0.975])
    return 100 * lo, 100 * hi


def test_outcomes_that_vary_only_between_pairs_are_resampled_by_pair_not_by_problem():
    # Every scenario has 4 of its 10 pairs matching, and the five problems of a pair agree:
    # the spread comes from the pairs alone. A pair is one cluster, however many problems it
    # has, so five problems a pair give exactly the interval of one problem a pair (the same
    # draws); resampling the 50 problems of a scenario instead would narrow it (to about
    # 35-45 from 30-50).
    def pattern(s, p, _i):
        return (s + p) % 5 < 2

    five = cluster_interval(records(pattern, per_pair=5), BM)
    assert five == cluster_interval(records(pattern, per_pair=1), BM)
    lo, hi = pairs_bootstrap(pattern)
    assert abs(five[0] - lo) <= 2.5 and abs(five[1] - hi) <= 2.5, (five, (lo, hi))


def test_no_applicable_record_gives_none():
    recs = records(lambda s, p, i: None)
    assert cluster_interval(recs, BM) is None
    assert cluster_interval(recs, pairs_fraction) is None


def test_it_says_how_many_resamples_it_dropped_for_an_empty_denominator():
    # Only scenario s0 of nine has applicable records: a resample misses it with
    # probability (8/9)**9 ≈ 0.346, so about 692 of 2000 resamples have no rate.
    recs = records(lambda s, p, i: (p % 2 == 0) if s == 0 else None)
    interval = cluster_interval(recs, BM, reps=2000)
    assert interval.reps == 2000
    expected = 2000 * (8 / 9) ** 9
    sd = (2000 * (8 / 9) ** 9 * (1 - (8 / 9) ** 9)) ** 0.5
    assert abs(interval.dropped - expected) < 5 * sd
    lo, hi = interval
    assert lo <= 50.0 <= hi


def test_no_resample_is_dropped_when_every_record_applies():
    interval = cluster_interval(records(lambda s, p, i: (s + p) % 2 == 0), BM, reps=500)
    assert interval.dropped == 0 and interval.reps == 500
