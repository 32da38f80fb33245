"""Missions: a first plan, observations that change the route, positions on edges, and a
mission that survives its process."""

from __future__ import annotations

import asyncio

import pytest

from cors import load_map
from cors.judges.base import Answer
from cors.judges.reference import ReferenceJudge
from cors.online.mission import Mission, MissionError, Seen
from cors.online.position import Position, locate
from cors.planners import make_planner
from tests.conftest import EXAMPLES
from tests.online.test_reranking import PreorderJudge

CORRIDOR = EXAMPLES / "corridor.yaml"
WET, STICKER = "c-1 water on the tiles", "c1 a sale sticker"


def corridor_mission(**kw):
    tmap = load_map(CORRIDOR)
    return Mission(
        tmap,
        "entrance",
        "backroom",
        "Carry the tray.",
        texts={"wet": WET, "sticker": STICKER},
        **kw,
    )


def test_the_first_plan_sorts_every_region_and_goes_round_the_wet_floor():
    mission = corridor_mission(judge=PreorderJudge())
    first = asyncio.run(mission.start_plan())
    assert str(first.ranking) == "wet > len > sticker"
    assert first.route.places == ("entrance", "front_left", "front_mid", "front_right", "backroom")
    assert not first.changed and first.seq == 1


def test_a_region_that_clears_changes_the_route_with_no_question():
    judge = PreorderJudge()
    mission = corridor_mission(judge=judge)
    asyncio.run(mission.start_plan())
    asked = len(judge.asked)
    update = asyncio.run(mission.observe(at="entrance", cleared=["wet"]))
    assert update.changed and update.route.places == ("entrance", "aisle", "backroom")
    assert (
        len(judge.asked) == asked
        and update.judgments == ()
        and str(update.ranking) == "len > sticker"
    )


def test_a_new_region_is_judged_and_placed_with_few_questions():
    judge = PreorderJudge()
    mission = corridor_mission(judge=judge)
    asyncio.run(mission.start_plan())
    ladder = Seen(
        text="c-2 a worker up a ladder",
        polygon=((11.0, 9.0), (13.0, 9.0), (13.0, 11.0), (11.0, 11.0)),
    )
    update = asyncio.run(mission.observe(at="front_left", regions={"ladder": ladder}))
    assert str(update.ranking) == "ladder > wet > len > sticker"
    assert [j.kind for j in update.judgments] == ["worth_detour", "compare"]  # one group above len
    assert "ladder" in mission.current_map.regions


def test_a_changed_text_moves_the_region_across_len():
    mission = corridor_mission(judge=PreorderJudge())
    asyncio.run(mission.start_plan())
    update = asyncio.run(mission.observe(regions={"wet": "c2 the floor has been dried"}))
    assert update.changed and str(update.ranking) == "len > sticker > wet"  # c1 before c2
    assert update.route.places == ("entrance", "aisle", "backroom")


def test_a_point_is_snapped_to_the_nearest_edge_and_plans_from_there():
    tmap = load_map(CORRIDOR)
    pos = locate(tmap, (1.0, 0.3))
    assert isinstance(pos, Position) and (pos.u, pos.v) == ("entrance", "aisle")
    assert (pos.x, pos.y) == (1.0, 0.0) and pos.off == pytest.approx(0.3)
    assert locate(tmap, (0.0004, 0.0)) == "entrance"
    mission = corridor_mission(judge=PreorderJudge())
    asyncio.run(mission.start_plan())
    update = asyncio.run(mission.observe(at=(1.0, 0.3)))
    assert update.route.places[0] == pos and update.route.places[1] == "entrance"
    assert update.route.length == pytest.approx(1.0 + 36.0) and update.calls == 0


def test_bad_observations_are_refused_before_anything_changes():
    mission = corridor_mission(judge=PreorderJudge())
    asyncio.run(mission.start_plan())
    before = mission.state()
    with pytest.raises(MissionError, match="region 'hole' is new: give its polygon"):
        asyncio.run(mission.observe(regions={"hole": "c-3 an open hatch"}))
    with pytest.raises(MissionError, match="cleared region 'nope' is not on the map"):
        asyncio.run(mission.observe(cleared=["nope"]))
    with pytest.raises(MissionError, match="images need a describer"):
        asyncio.run(mission.observe(regions={"wet": Seen(images=(b"\x89PNG",))}))
    assert mission.state() == before


def test_images_are_described_first():
    class Describer:
        async def describe(self, images):
            return Answer("c2 a dry floor, nothing on it")

    mission = corridor_mission(judge=PreorderJudge(), describer=Describer())
    asyncio.run(mission.start_plan())
    update = asyncio.run(mission.observe(regions={"wet": Seen(images=(b"png bytes",))}))
    assert mission.state()["regions"]["wet"]["text"] == "c2 a dry floor, nothing on it"
    assert update.route.places == ("entrance", "aisle", "backroom")


def test_a_restored_mission_goes_on_with_its_ranking_and_history_and_asks_nothing():
    judge = PreorderJudge()
    mission = corridor_mission(judge=judge)
    asyncio.run(mission.start_plan())
    asyncio.run(mission.observe(at="front_left", regions={"wet": "c-1 still wet"}))
    state = mission.state()
    asked = len(judge.asked)
    back = Mission.restore(state, load_map(CORRIDOR), judge=judge)
    route = asyncio.run(back.resume())
    assert route.places == mission.route.places and back.ranking == mission.ranking
    assert back.history == mission.history and back.seq == mission.seq == 2
    assert len(judge.asked) == asked
    assert back.state() == state


def test_from_scratch_sorts_every_region_again():
    judge = PreorderJudge()
    mission = corridor_mission(judge=judge, scratch=True)
    asyncio.run(mission.start_plan())
    update = asyncio.run(mission.observe(regions={"wet": "c-1 a bigger puddle"}))
    assert {j.kind for j in update.judgments} >= {"worth_detour"} and len(update.judgments) >= 2


def test_a_planner_plans_again_on_each_change():
    tmap = load_map(CORRIDOR)
    mission = Mission(tmap, "entrance", "backroom", planner=make_planner("uniform"))
    first = asyncio.run(mission.start_plan())
    assert first.route.crossed() == {"sticker"}
    update = asyncio.run(mission.observe(at="entrance", cleared=["sticker", "wet"]))
    assert update.route.places == ("entrance", "aisle", "backroom") and update.changed


def test_a_mission_needs_a_judge_or_a_planner_and_real_places():
    tmap = load_map(CORRIDOR)
    with pytest.raises(MissionError, match="a judge or a planner"):
        Mission(tmap, "entrance", "backroom")
    with pytest.raises(Exception, match="goal 'moon' is not a place"):
        Mission(
            tmap,
            "entrance",
            "moon",
            judge=ReferenceJudge("wet > len > sticker", {"wet": "w", "sticker": "s"}),
        )


def test_a_point_snaps_to_the_nearest_drawing_and_its_offset_runs_along_a_path():
    from shapely.geometry import LineString, Point

    from cors import TopologicalMap

    path = [[0.0, 0.0], [0.0, 4.0], [6.0, 4.0]]  # an L-shaped edge a -> b
    tmap = TopologicalMap(
        {"a": (0.0, 0.0), "b": (6.0, 4.0), "c": (6.0, -3.0)},
        [("a", "b", {"path": path}), ("b", "c"), ("c", "a")],
    )
    for xy in [(0.5, 3.0), (2.0, 4.6), (5.0, 3.5), (3.0, -1.0), (6.4, 1.0)]:
        pos = locate(tmap, xy)
        lines = {
            ("a", "b"): LineString(path),
            ("b", "c"): LineString([(6, 4), (6, -3)]),
            ("c", "a"): LineString([(6, -3), (0, 0)]),
        }
        nearest = min(lines, key=lambda k: lines[k].distance(Point(xy)))
        assert (pos.u, pos.v) == nearest
        assert pos.offset == pytest.approx(lines[nearest].project(Point(xy)))
        assert pos.off == pytest.approx(lines[nearest].distance(Point(xy)))


def test_an_update_says_how_much_of_its_time_the_judge_took():
    class SlowJudge(PreorderJudge):
        async def worth_detour(self, instruction, text):
            await asyncio.sleep(0.05)
            return await super().worth_detour(instruction, text)

        async def compare(self, instruction, a, b):
            await asyncio.sleep(0.05)
            return await super().compare(instruction, a, b)

    mission = corridor_mission(judge=SlowJudge())
    first = asyncio.run(mission.start_plan())
    update = asyncio.run(mission.observe(regions={"sticker": "c-2 a fallen crate"}))
    for u in (first, update):  # the questions of one round are asked at once
        rounds = len({j.round for j in u.judgments})
        assert rounds and 0.05 * rounds <= u.model_seconds <= u.seconds
        assert u.to_json()["model_seconds"] == round(u.model_seconds, 6)
    moved = asyncio.run(mission.observe(at="front_left"))  # nothing new: the judge is not asked
    assert moved.judgments == () and moved.model_seconds < 0.05
