"""``--catalogue``: a situation no scenario uses is staged in a region sized for it."""

from __future__ import annotations

import copy

import pytest
import yaml
from shapely.geometry import box

from cors.sim import SceneError
from cors.sim.sources import RenderSet
from cors.sim.staging import MARGIN, MIN_SIDE, staging_rect, staging_size
from tests.sim.conftest import SITUATIONS

SMALL = [{"kind": "puddle", "at": [0.5, 0.5], "size": [1.2, 0.8]}]
BED = [{"kind": "bed", "at": [0.5, 0.5], "rotation": 90}]  # 2 m long, turned along x
SLEEPER = [
    {"kind": "person", "at": [0.5, 0.5], "pose": "lying", "rotation": 90},
    {"kind": "backpack", "near": 0, "offset": [1.1, 0.0]},
    {"kind": "suitcase", "near": 1, "offset": [0.9, 0.0]},
]
QUEUE = [{"kind": "person", "at": [f, 0.5]} for f in (0.1, 0.3, 0.5, 0.7, 0.9)]


def test_a_small_situation_gets_the_smallest_region():
    assert staging_size(SMALL) == (MIN_SIDE, MIN_SIDE)
    assert staging_size(QUEUE) == (MIN_SIDE, MIN_SIDE)  # placed by fractions: it spreads


def test_a_region_holds_the_largest_thing_with_a_margin_around_it():
    from cors.kinds import PROPS

    w, d = PROPS["bed"].size
    assert staging_size(BED) == (max(MIN_SIDE, d + 2 * MARGIN), max(MIN_SIDE, w + 2 * MARGIN))


def test_a_group_placed_by_offsets_is_held_whole():
    from cors.kinds import PROPS

    person_w = PROPS["person"].size[1]  # lying along x at rotation 90
    suitcase_w = PROPS["suitcase"].size[0]
    extent = person_w / 2 + 1.1 + 0.9 + suitcase_w / 2
    assert staging_size(SLEEPER)[0] == pytest.approx(max(MIN_SIDE, extent + 2 * MARGIN))


def test_the_region_is_on_free_floor_and_off_the_scenarios_regions(shop):
    taken = [(7, 4.4, 9, 6.4), (0.5, 4.4, 3.5, 6.4)]
    rect = staging_rect(shop, SMALL, taken)
    assert (rect[2] - rect[0], rect[3] - rect[1]) == pytest.approx((MIN_SIDE, MIN_SIDE))
    here = box(*rect)
    assert all(here.intersection(box(*f.rect)).area == 0 for f in shop.blockers())
    assert all(here.intersection(box(*r)).area == 0 for r in taken)
    centre = ((rect[0] + rect[2]) / 2, (rect[1] + rect[3]) / 2)
    assert centre in shop.places.values()


def test_the_catalogue_keeps_used_situations_in_their_regions_and_sizes_the_rest(shop_data):
    data = yaml.safe_load(SITUATIONS.read_text("utf-8"))
    situations = copy.deepcopy(data["situations"])
    situations["asleep"] = {"description": "A traveller asleep.", "props": SLEEPER}
    jobs = _jobs_of(shop_data, data["scenarios"])
    catalogue = {sid: tuple(s["props"]) for sid, s in situations.items()}
    staged = {
        j.situation_id: j.rect
        for j in RenderSet("shop", shop_data, jobs, catalogue).whole_catalogue().jobs
    }
    for job in jobs:
        assert staged[job.situation_id] == next(
            j.rect for j in jobs if j.situation_id == job.situation_id
        )
    rect = staged["asleep"]
    assert rect[2] - rect[0] == pytest.approx(staging_size(SLEEPER)[0])
    assert rect not in {j.rect for j in jobs}


def _jobs_of(floorplan, scenarios):
    from cors.sim.batch import RegionJob

    return tuple(
        RegionJob(sc["id"], rid, spec["situation"], tuple(spec["rect"]), ())
        for sc in scenarios
        for rid, spec in sc["regions"].items()
    )


def test_a_wrong_prop_of_an_unused_situation_is_named():
    with pytest.raises(SceneError, match="situation 'asleep': prop 1 \\(backpack\\): near must"):
        staging_size([SLEEPER[0], {**SLEEPER[1], "near": 3}], "situation 'asleep'")
