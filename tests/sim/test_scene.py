"""Floor-plan and situation validation: every problem is reported, naming what is wrong."""

from __future__ import annotations

import copy

import pytest

from cors.errors import CorsError
from cors.sim import FURNITURE, PROPS, Scene, SceneError


def test_the_test_shop_loads_with_its_places_and_furniture(shop):
    assert shop.size == (20.0, 12.0)
    assert {"shelf_1", "shelf_2"} <= {f.id for f in shop.furniture}
    assert shop.places["a_mid"] == (8.0, 5.4)
    assert ("a_mid", "e_mid") in shop.edges


def test_the_known_kinds_are_those_of_the_format():
    assert set(FURNITURE) == {
        "shelf",
        "checkout",
        "counter",
        "table",
        "chair",
        "bar",
        "piano",
        "bed",
        "desk",
        "cabinet",
        "plant",
        "door",
        "lift",
        "bench",
        "fridge",
        "stage",
        "sofa",
        "printer",
        "pallet_rack",
        "seats",
        "gate_desk",
        "partition",
        "gate_podium",
        "vending_machine",
        "window",
    }
    # An office, a warehouse and an airport gate can be drawn (issue 12).
    assert {"sofa", "printer", "desk", "pallet", "luggage_trolley", "suitcase", "cable"} <= set(
        PROPS
    )
    assert "office_worker" in PROPS["person"].keys["role"]
    assert PROPS["cable"].keys["taped"] == (True, False)
    # A public place too: an airport gate, a station (issue 21).
    public = {
        "seat_row",
        "backpack",
        "handbag",
        "security_arch",
        "baggage_scanner",
        "departures_screen",
    }
    assert public <= set(PROPS)
    assert {"gate_agent", "security", "cleaner"} <= set(PROPS["person"].keys["role"])
    assert FURNITURE["door"].keys["state"] == ("open", "closed", "staff_only")


def test_a_sleeper_on_a_sofa_lies_on_it_not_on_the_floor(shop):
    from cors.sim.propframe import Frame
    from cors.sim.props import DRAW
    from cors.sim.textures import Canvas

    staged = shop.with_situation(
        [7, 4.4, 9, 6.4], [{"kind": "sofa", "at": [0.5, 0.5], "occupant": "office_worker"}]
    )
    prop = staged.situations[0].props[0]
    solids: list = []
    DRAW["sofa"](prop, Frame(prop), solids, Canvas((0, 0, 1, 1), 1))
    lowest_body = min(s.corners()[:, 2].min() for s in solids[-9:])  # the sleeper, drawn last
    assert lowest_body > 0.3


def test_span_sizes_a_prop_by_its_region(shop):
    long_thin = [5, 2, 6.2, 10]  # 1.2 m wide, 8 m deep
    staged = shop.with_situation(
        long_thin, [{"kind": "puddle", "at": [0.5, 0.5], "span": [0.9, 0.95]}]
    )
    assert staged.situations[0].props[0].size == pytest.approx((1.08, 7.6))
    queue = [{"kind": "person", "at": [0.5, 0.1 + 0.2 * k]} for k in range(5)]
    ys = [p.xy[1] for p in shop.with_situation(long_thin, queue).situations[0].props]
    assert max(ys) - min(ys) == pytest.approx(0.8 * 8)  # a queue spreads along a long region
    with pytest.raises(SceneError, match=r"span is \[fx, fy\]"):
        shop.with_situation(long_thin, [{"kind": "puddle", "at": [0.5, 0.5], "span": [0, 2]}])


def test_an_unknown_furniture_kind_is_an_error_naming_it(shop_data):
    data = copy.deepcopy(shop_data)
    data["furniture"][0]["kind"] = "spaceship"
    with pytest.raises(SceneError, match="furniture 'shelf_1': unknown furniture kind 'spaceship'"):
        Scene.from_floorplan(data)


def test_a_bad_rect_is_an_error_naming_the_furniture(shop_data):
    data = copy.deepcopy(shop_data)
    data["furniture"][1]["rect"] = [12, 6.6, 4, 7.8]
    with pytest.raises(SceneError, match=r"furniture 'shelf_2': rect.*x0 < x1"):
        Scene.from_floorplan(data)
    data["furniture"][1]["rect"] = [4, 6.6, 12]
    with pytest.raises(SceneError, match=r"furniture 'shelf_2': rect: must be \[x0, y0, x1, y1\]"):
        Scene.from_floorplan(data)


def test_every_problem_of_a_floor_plan_is_reported_at_once(shop_data):
    data = copy.deepcopy(shop_data)
    data["furniture"][0]["kind"] = "spaceship"
    data["walls"][0]["height"] = -1
    data["zones"][0]["floor"] = "brown"
    with pytest.raises(SceneError) as err:
        Scene.from_floorplan(data)
    assert len(err.value.problems) == 3
    assert isinstance(err.value, CorsError)


def test_a_floor_plan_without_places_has_no_cameras_and_is_an_error(shop_data):
    data = copy.deepcopy(shop_data)
    del data["map"]
    with pytest.raises(SceneError, match="map.places"):
        Scene.from_floorplan(data)


def test_an_unknown_prop_kind_is_an_error(shop):
    with pytest.raises(SceneError, match=r"region 'r': prop 0: unknown prop kind 'dragon'"):
        shop.with_situation([7, 4.4, 9, 6.4], [{"kind": "dragon", "at": [0.5, 0.5]}], region_id="r")


def test_a_situation_without_props_is_an_error(shop):
    with pytest.raises(SceneError, match="at least one prop"):
        shop.with_situation([7, 4.4, 9, 6.4], [], region_id="r")


@pytest.mark.parametrize(
    ("prop", "message"),
    [
        ({"kind": "person", "at": [0.5, 0.5], "pose": "flying"}, "pose must be one of"),
        ({"kind": "person", "at": [0.5, 0.5], "colour": "#ffffff"}, "unknown key 'colour'"),
        ({"kind": "puddle", "at": [0.5, 0.5], "color": "blue"}, "color must be '#rrggbb'"),
        ({"kind": "puddle", "at": [0.5]}, "at: must be two finite numbers"),
        ({"kind": "puddle", "at": [0.5, 0.5], "size": [0, 1]}, "size must be positive"),
        ({"kind": "fallen_box", "at": [0.5, 0.5], "hazard": "yes"}, "hazard must be one of"),
    ],
)
def test_a_malformed_prop_is_an_error_saying_what_is_wrong(shop, prop, message):
    with pytest.raises(SceneError, match=message):
        shop.with_situation([7, 4.4, 9, 6.4], [prop], region_id="r")


def test_a_bad_region_rect_is_an_error(shop):
    with pytest.raises(SceneError, match=r"region 'r': rect"):
        shop.with_situation([9, 4.4, 7, 6.4], [{"kind": "puddle", "at": [0.5, 0.5]}], region_id="r")


def test_staging_a_situation_leaves_the_scene_unchanged(shop):
    staged = shop.with_situation([7, 4.4, 9, 6.4], [{"kind": "puddle", "at": [0.5, 0.5]}])
    assert shop.situations == ()
    assert len(staged.situations) == 1
    assert staged.root is shop
    # Region-relative 'at' becomes a world position inside the region.
    assert staged.situations[0].props[0].xy == pytest.approx((8.0, 5.4))
