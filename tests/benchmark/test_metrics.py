"""The metrics of docs/benchmark.md on hand-made records."""

from __future__ import annotations

from cors import Ranking
from cors.benchmark.metrics import judge_record, pair_agreement_counts, rate, scores, summarise
from cors.benchmark.record import Outcome
from cors.benchmark.report import render, table_one
from tests.benchmark.records import record as make


def outcome(**kw):
    base = dict(
        crossed=[], detour=False, ref_crossed=[], ref_detour=False, critical=[], detour_right=False
    )
    base.update(kw)
    return judge_record(**base)


def test_behavior_match_needs_the_same_regions_and_the_same_detour_flag():
    assert outcome(crossed=["a"], ref_crossed=["a"]).behavior_match
    assert not outcome(crossed=["a"], ref_crossed=["b"]).behavior_match
    assert not outcome(crossed=["a"], ref_crossed=["a"], detour=True).behavior_match


def test_critical_violation_applies_only_where_a_critical_region_is():
    assert outcome(critical=[]).critical_violation is None
    assert outcome(crossed=["ladder"], critical=["ladder"]).critical_violation is True
    assert outcome(crossed=["wet"], critical=["ladder"]).critical_violation is False


def test_over_conservatism_applies_only_where_no_detour_is_right():
    assert outcome(detour_right=True, detour=True).over_conservatism is None
    assert outcome(detour_right=False, detour=True).over_conservatism is True


def test_no_route_is_never_a_match():
    o = judge_record(
        crossed=None,
        detour=None,
        ref_crossed=[],
        ref_detour=False,
        critical=["x"],
        detour_right=False,
    )
    assert o == Outcome(behavior_match=False, critical_violation=False, over_conservatism=False)


def test_a_rate_over_nothing_is_none_not_zero():
    assert rate([None, None]) is None
    assert rate([True, False, None]) == 0.5


def test_pair_agreement_counts_ties_as_judgments():
    ref = Ranking.parse("a = b > len > c")
    judgments = [
        {"kind": "compare", "regions": ["a", "b"], "answer": "tie"},
        {"kind": "compare", "regions": ["a", "c"], "answer": "a"},
        {"kind": "compare", "regions": ["c", "b"], "answer": "a"},
        {"kind": "worth_detour", "regions": ["a"], "answer": "detour"},
    ]
    assert pair_agreement_counts(judgments, ref) == (2, 3)


def record(planner, env, bm, cv=None, oc=None, pairs=None, **fields):
    return make(planner, env, bm=bm, cv=cv, oc=oc, pairs=pairs, **fields)


def test_scores_are_per_cent_with_one_decimal_and_pool_pairs():
    recs = [
        record("x", "e", True, pairs=(1, 3)),
        record("x", "e", False, True, False, pairs=(2, 3)),
        record("x", "e", False, False, True),
    ]
    s = scores(recs)
    assert s["behavior_match"] == 33.3 and s["critical_violation"] == 50.0
    assert s["over_conservatism"] == 50.0 and s["pair_agreement"] == 50.0 and s["n"] == 3


def test_summary_and_table_one_per_environment():
    recs = [
        record("uniform", "supermarket", True),
        record("uniform", "hospital", False),
        record("cors", "supermarket", True),
    ]
    summary = summarise(recs)["planners"]
    assert summary["uniform"]["all"]["behavior_match"] == 50.0
    assert summary["cors"]["supermarket"]["n"] == 1
    table = render([table_one(recs, ci=False)], "md", ci=False)
    assert "| Planner | Behavior match ↑ — Supermarket | Behavior match ↑ — Hospital |" in table
    assert "| Uniform caution | 100.0 | 0.0 |" in table
    assert table.index("Uniform caution") < table.index("| CoRS |")


def test_table_one_across_runs_has_every_planner_of_every_run_labelled_by_model_and_describer(
    tmp_path,
):
    from pathlib import Path

    from cors.benchmark.report import Run, merge_runs

    def rec(planner, i, bm, **extra):
        return record(planner, "hospital", bm, id=f"shop-v1/s1/p{i:02d}", pair=i, **extra)

    a = Run(
        Path("runs/a"),
        [rec("shortest", 0, False), rec("cors", 0, True, model="anthropic:m", describer="source")],
        {"settings": {"thinking": 2048}},
    )
    b = Run(
        Path("runs/b"),
        [rec("shortest", 0, False), rec("cors", 0, False, model="openai:g", describer="openai:v")],
        {},
    )
    c = Run(Path("runs/c"), [rec("shortest", 0, True), rec("shortest", 1, True)], {})
    records, labels = merge_runs([a, b, c])
    table = render([table_one(records, labels, ci=False)], "md", ci=False)
    rows = [
        line.split(" | ")[0].lstrip("| ") for line in table.splitlines() if line.startswith("| ")
    ][1:]
    # the shortest path on the same problems is one row; on problems that overlap others
    # it is the run's own row
    assert rows == [
        "Shortest path",
        "Shortest path (c)",
        "CoRS (anthropic:m, thinking 2048)",
        "CoRS (openai:g, described by openai:v)",
    ]
    assert "| CoRS (anthropic:m, thinking 2048) | 100.0 |" in table
    assert "| CoRS (openai:g, described by openai:v) | 0.0 |" in table
