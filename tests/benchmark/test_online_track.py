"""The online track: problems made from the v2 scenarios, the reference judge's upper bound
(CoRS online scores BM 100 exactly, offline lower), and the incremental ranking's savings."""

from __future__ import annotations

import asyncio
import json
import math
from collections import Counter

import pytest

from cors.benchmark import load_problem_set
from cors.benchmark.online import (
    ROWS,
    OnlineTrackError,
    online_problems,
    reference_judge,
    run_track,
    table,
    table_markdown,
)
from cors.benchmark.spec import crossed
from cors.core.search import route_on, search
from cors.online.reranking import max_calls


@pytest.fixture(scope="module")
def problems():
    return online_problems(load_problem_set())


@pytest.fixture(scope="module")
def sample(problems):
    return problems[::9]


@pytest.fixture(scope="module")
def records(sample):
    return asyncio.run(run_track(sample))


def test_every_environment_has_each_variant_and_the_change_both_ways(problems):
    by_env = Counter((p.env, p.variant.split("-")[0]) for p in problems)
    for env in ("supermarket-v2", "restaurant-v2", "hospital-v2"):
        assert by_env[(env, "change")] == 2 * 10 * 4  # s1 -> s2 and s2 -> s1, 10 pairs, 4 phrasings
        assert by_env[(env, "appears")] == by_env[(env, "clears")] > 0
    assert len({p.id for p in problems}) == len(problems)
    # the detailed phrasing names the situation of the start: it is not used
    assert {p.level for p in problems} == {"coarse", "base"}


def test_the_places_that_see_a_change_are_those_whose_camera_sees_its_region(problems):
    from cors.sim.camera import CameraRig, region_cameras
    from cors.sim.scene import Scene
    from cors.sim.visibility import MIN_VISIBLE, occluders, view_of

    env = load_problem_set().environments["supermarket"]
    scene = Scene.from_floorplan(env.floorplan, source=env.id)
    boxes = occluders(scene.root)
    p = next(q for q in problems if q.env == "supermarket-v2" and q.variant == "change")
    ((rect, _),) = [p.final.regions[r] for r in p.changed]
    cams = region_cameras(scene.places, scene.edges, rect, CameraRig())
    by_camera = {c.place: view_of(c, rect, boxes, None) for c in cams.values()}
    assert p.seeing == {q for q, v in by_camera.items() if v.visible >= MIN_VISIBLE and v.area}
    assert 0 < len(p.seeing) < len(p.base.places)  # some places see it, not all
    far = max(p.base.places, key=lambda q: rect_distance(p.base.position(q), rect))
    assert far not in p.seeing


def rect_distance(xy, rect):
    x, y = xy
    return math.hypot(max(rect[0] - x, 0, x - rect[2]), max(rect[1] - y, 0, y - rect[3]))


def test_the_trigger_is_the_first_place_of_the_start_reference_that_sees_the_change(problems):
    for p in problems[::37]:
        first = search(
            p.initial_map, p.start, p.goal, p.initial.ranking if p.initial.regions else None
        )
        seen = [q for q in first.places if q in p.seeing]
        assert p.trigger == (seen[0] if seen else p.start)
        i = first.places.index(p.trigger)
        assert p.reference_route.places[: i + 1] == first.places[: i + 1]
        after = search(p.final_map, p.trigger, p.goal, p.final.ranking if p.final.regions else None)
        assert p.reference_route.places[i:] == after.places


def test_cors_online_with_the_reference_judge_scores_bm_100_and_offline_lower(records):
    rows = {r["row"]: r for r in table(records)}
    assert rows["cors-online"]["behavior_match"] == 100.0
    assert rows["cors-scratch"]["behavior_match"] == 100.0
    assert rows["cors-offline"]["behavior_match"] < 100.0
    assert all(r["upper_bound"] for r in records if r["row"].startswith("cors-"))
    assert "reference judge (upper bound)" in rows["cors-online"]["label"]
    md = table_markdown(table(records))
    assert md.count("\n") == 2 + len(ROWS) and "CoRS offline" in md


def test_online_drives_the_from_scratch_routes_with_fewer_questions(records):
    by = {(r["id"], r["row"]): r for r in records}
    fewer = 0
    for (pid, row), rec in by.items():
        if row != "cors-online" or not rec["observed"]:
            continue
        scratch = by[(pid, "cors-scratch")]
        assert rec["route"] == scratch["route"]
        assert rec["questions_update"] <= scratch["questions_update"]
        fewer += rec["questions_update"] < scratch["questions_update"]
    assert fewer > 0


def test_a_changed_region_costs_at_most_the_bound(sample, records):
    problems = {p.id: p for p in sample}
    for rec in records:
        if rec["row"] != "cors-online" or not rec["observed"]:
            continue
        p = problems[rec["id"]]
        new = [r for r in p.changed if r in p.final.regions]
        assert len(new) <= 1
        if new:
            ranking = p.final.ranking
            side = ranking.level[new[0]] < ranking.len_level
            groups = {
                ranking.level[r]
                for r in p.final.regions
                if r != new[0] and (ranking.level[r] < ranking.len_level) == side
            }
            assert rec["questions_update"] <= max_calls(len(groups))
        else:
            assert rec["questions_update"] == 0  # a cleared region asks nothing


def test_the_driven_route_is_a_route_on_the_map_and_offline_never_observes(sample, records):
    problems = {p.id: p for p in sample}
    for rec in records:
        p = problems[rec["id"]]
        assert rec["route"][0] == p.start and rec["route"][-1] == p.goal
        route_on(p.final_map, rec["route"])  # raises if a step is not an edge
        if rec["row"] == "cors-offline":
            assert not rec["observed"] and rec["questions_update"] is None


def test_offline_drives_into_what_appeared_where_online_goes_round(sample, records):
    by = {(r["id"], r["row"]): r for r in records}
    into = 0
    for p in sample:
        new = next(iter(p.changed))
        if not p.variant.startswith("appears") or new in crossed(p.reference_route):
            continue
        offline, online = by[(p.id, "cors-offline")], by[(p.id, "cors-online")]
        assert new not in crossed(route_on(p.final_map, online["route"]))
        if new in crossed(route_on(p.final_map, offline["route"])):
            assert not offline["outcome"]["behavior_match"]
            into += 1
    assert into > 0


def test_the_reference_judge_knows_both_situations(problems):
    change = next(p for p in problems if p.variant == "change")
    judge = reference_judge(change)
    assert judge.is_reference
    for sit in (change.initial, change.final):
        for region, (_, text) in sit.regions.items():
            want = "detour" if sit.ranking.level[region] < sit.ranking.len_level else "cross"
            assert asyncio.run(judge.worth_detour("", text)).answer == want


def test_an_unknown_environment_is_refused_naming_the_environments():
    with pytest.raises(OnlineTrackError, match="no environment 'nowhere'; environments: "):
        online_problems(load_problem_set(), ["nowhere"])


def test_an_unknown_row_is_refused(sample):
    with pytest.raises(
        OnlineTrackError, match="unknown online row 'astar'; choose from cors-online"
    ):
        asyncio.run(run_track(sample[:1], ["astar"]))


def test_bench_run_track_online_writes_records_and_its_table(tmp_path):
    from typer.testing import CliRunner

    from cors.cli import app

    out = tmp_path / "online"
    args = [
        "bench",
        "run",
        "--track",
        "online",
        "--planners",
        "cors-online,cors-offline",
        "--envs",
        "hospital-v2",
        "--sample",
        "0.05",
        "--out",
        str(out),
        "-q",
    ]
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 0, result.output
    lines = (out / "online-results.jsonl").read_text().splitlines()
    assert lines and {json.loads(x)["env"] for x in lines} == {"hospital-v2"}
    table_md = (out / "online-table.md").read_text()
    assert "| CoRS online (incremental), reference judge (upper bound) |" in table_md
    assert table_md in result.output
    report = CliRunner().invoke(app, ["bench", "report", str(out)])
    assert report.exit_code == 0 and report.output == table_md
    (out / "online-results.jsonl").write_text('{"row": "cors-online"}\n')
    torn = CliRunner().invoke(app, ["bench", "report", str(out)])
    assert torn.exit_code == 2
    assert "line 1 is not an online-track record (no 'label')" in torn.output
    bad = CliRunner().invoke(
        app, ["bench", "run", "--track", "online", "--planners", "direct", "--out", str(out)]
    )
    assert bad.exit_code == 2
    assert "'direct' is not a row of the online track; choose from cors-online" in bad.output


def test_a_robot_that_saw_the_change_elsewhere_is_held_to_its_own_way_there(problems):
    from cors.benchmark.online import reference_from

    # a robot that saw the change at the start, where the reference sees it later and the
    # final situation's route from the start differs from the reference's way
    cases = [
        (p, search(p.final_map, p.start, p.goal, p.final.ranking))
        for p in problems[::7]
        if p.trigger != p.start
    ]
    p, from_start = next((p, r) for p, r in cases if r.places != p.reference_route.places)
    assert reference_from(p, (p.start,)).places == from_start.places
    assert reference_from(p, None) == p.reference_route  # never saw it: the problem's own
    first = search(p.initial_map, p.start, p.goal, p.initial.ranking)
    i = first.places.index(p.trigger)
    assert reference_from(p, first.places[: i + 1]).places == p.reference_route.places
