"""Props placed in metres from another prop (``near: N`` with ``offset: [dx, dy]``)."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from cors.benchmark.catalogue import parse_catalogue
from cors.benchmark.errors import BenchmarkError
from cors.sim import Camera, SceneError, render

GROUP = [  # a traveller asleep across seats with a backpack and a handbag beside them
    {"kind": "person", "at": [0.5, 0.5], "pose": "lying", "rotation": 90},
    {"kind": "backpack", "near": 0, "offset": [1.1, 0.0]},
    {"kind": "handbag", "near": 1, "offset": [0.0, -0.45]},
]


def _xy(scene, rect, props):
    return [p.xy for p in scene.with_situation(rect, props).situations[0].props]


@pytest.mark.parametrize("rect", [[13.2, 4.9, 14.8, 5.9], [1.0, 0.6, 13.7, 3.6], [13, 1, 15, 3]])
def test_a_group_keeps_its_shape_in_any_region(shop, rect):
    person, bag, purse = _xy(shop, rect, GROUP)
    assert person == pytest.approx(((rect[0] + rect[2]) / 2, (rect[1] + rect[3]) / 2))
    assert (bag[0] - person[0], bag[1] - person[1]) == pytest.approx((1.1, 0.0))
    assert (purse[0] - bag[0], purse[1] - bag[1]) == pytest.approx((0.0, -0.45))


def test_a_prop_placed_near_another_moves_with_it_when_the_scene_moves_that_one(shop):
    # Across the aisle between the two shelves: the person goes to the middle of the passage.
    aisle = [6.5, 4.4, 9.5, 6.4]
    props = [
        {"kind": "person", "at": [0.15, 0.5], "across": True},
        {"kind": "handbag", "near": 0, "offset": [0.4, 0.1]},
    ]
    staged = shop.with_situation(aisle, props).situations[0].props
    parsed = (aisle[0] + 0.15 * 3.0, aisle[1] + 0.5 * 2.0)
    assert math.dist(staged[0].xy, parsed) > 0.2  # the fitting moved the person ...
    gap = (staged[1].xy[0] - staged[0].xy[0], staged[1].xy[1] - staged[0].xy[1])
    assert gap == pytest.approx((0.4, 0.1))  # ... and the bag with them


def test_the_offset_is_drawn_where_it_says(shop):
    camera = Camera("top", 14.0, 5.4, height=4.0, pitch=89, yaw=90, fov=50, width=128)
    rect = [13.0, 4.6, 15.0, 6.2]
    near = [{"kind": "box", "at": [0.3, 0.5]}, {"kind": "box", "near": 0, "offset": [0.8, 0.0]}]
    at = [{"kind": "box", "at": [0.3, 0.5]}, {"kind": "box", "at": [0.7, 0.5]}]  # 0.8 m of 2 m
    drawn = [
        np.asarray(render(shop.with_situation(rect, p), camera, supersample=1)) for p in (near, at)
    ]
    assert np.array_equal(drawn[0], drawn[1])


@pytest.mark.parametrize(
    ("props", "message"),
    [
        (
            [{"kind": "box", "near": 0, "offset": [0.5, 0]}],
            (
                "prop 0 (box): near must be the index of an earlier prop (none: the first prop "
                "needs 'at'), got 0"
            ),
        ),
        (
            [
                {"kind": "box", "at": [0.5, 0.5]},
                {"kind": "box", "near": 2, "offset": [1, 0]},
                {"kind": "box", "at": [0.2, 0.2]},
            ],
            "prop 1 (box): near must be the index of an earlier prop (0..0), got 2",
        ),
        (
            [{"kind": "box", "at": [0.5, 0.5]}, {"kind": "box", "near": 0}],
            "prop 1 (box): offset must be [dx, dy], metres east and north of prop 0, got None",
        ),
        (
            [{"kind": "box", "at": [0.5, 0.5]}, {"kind": "box", "offset": [0.5, 0]}],
            "prop 1 (box): near must be the index of an earlier prop (0..0), got None",
        ),
        (
            [
                {"kind": "box", "at": [0.5, 0.5]},
                {"kind": "box", "at": [0.5, 0.5], "near": 0, "offset": [0.5, 0]},
            ],
            "prop 1 (box): at and near/offset both place the prop; give one",
        ),
        (
            [{"kind": "box", "size": [0.4, 0.4]}],
            "prop 0 (box): needs at: [fx, fy] (fractions of the region) or near: N with offset",
        ),
        (
            [{"kind": "box", "at": [0.5, 0.5]}, {"kind": "box", "near": 0, "offset": [9, 0]}],
            (
                "prop 1 (box): offset [9, 0] from prop 0 puts it at (23.00, 5.40), far outside "
                "the region [13.0, 4.6, 15.0, 6.2]"
            ),
        ),
    ],
)
def test_a_wrong_near_or_offset_is_refused(shop, props, message):
    with pytest.raises(SceneError, match=re.escape(message)):
        shop.with_situation([13.0, 4.6, 15.0, 6.2], props)


def test_the_benchmark_catalogue_takes_near_and_refuses_it_wrong():
    def catalogue(props):
        spec = {
            "description": "A bag on the floor beside a person.",
            "critical": False,
            "props": props,
        }
        return {"env": "e", "situations": {"bag": spec}}

    good = parse_catalogue(catalogue(GROUP), "e", "situations.yaml")
    assert list(good) == ["bag"]
    bad = [GROUP[0], {"kind": "backpack", "near": 1, "offset": [0.6, 0.0]}]
    with pytest.raises(
        BenchmarkError,
        match=re.escape(
            "situation 'bag' props[1] (backpack): near must be the index of an earlier prop (0..0)"
        ),
    ):
        parse_catalogue(catalogue(bad), "e", "situations.yaml")


def test_a_bag_near_a_sleeper_on_the_seats_stays_beside_the_sleeper(shop):
    rect = [13.0, 4.6, 15.0, 6.2]
    props = [
        {"kind": "seat_row", "at": [0.5, 0.5], "seats": 4, "size": [2.4, 0.7]},
        {"kind": "person", "at": [0.62, 0.52], "pose": "lying"},  # off the row's middle
        {"kind": "backpack", "near": 1, "offset": [0.0, -0.6]},
    ]
    row, sleeper, bag = shop.with_situation(rect, props).situations[0].props
    assert sleeper.get("on_seat") is not None  # laid on the seats, moved from where it was put
    assert sleeper.xy != pytest.approx((13.0 + 0.62 * 2.0, 4.6 + 0.52 * 1.6))
    assert (bag.xy[0] - sleeper.xy[0], bag.xy[1] - sleeper.xy[1]) == pytest.approx((0.0, -0.6))
