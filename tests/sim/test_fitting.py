"""Props fitted to the place (cors.sim.fitting) and the place's own drawings (shelves, loads).

The test shop: shelf_1 spans y 3..4.2 and shelf_2 y 6.6..7.8 (x 4..12), so the middle aisle
runs east-west between y 4.2 and 6.6; the outer walls are 0.2 m thick at x = 0 and x = 20.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from PIL import Image

from cors.sim import Camera, Scene, render
from cors.sim.loads import cabinet_doors, plates_top, wrap_pack_top
from cors.sim.scene import SceneError
from cors.sim.shelving import grocery_face

AISLE = [6.5, 4.4, 9.5, 6.4]


def _staged(shop, props):
    return shop.with_situation(AISLE, props).situations[-1].props


def test_a_barrier_across_spans_its_passage_from_shelf_to_shelf(shop):
    # Turned 90 degrees: its width runs north-south, across the east-west aisle.
    [fitted] = _staged(
        shop,
        [{"kind": "barrier", "at": [0.5, 0.3], "size": [1.0, 0.1], "rotation": 90, "across": True}],
    )
    assert fitted.size[0] == pytest.approx(6.6 - 4.2, abs=0.01)
    assert fitted.xy[1] == pytest.approx((4.2 + 6.6) / 2, abs=0.01)
    [plain] = _staged(
        shop, [{"kind": "barrier", "at": [0.5, 0.3], "size": [1.0, 0.1], "rotation": 90}]
    )
    assert plain.size[0] == 1.0  # without `across` the file's width stands


def test_a_cable_with_its_socket_on_the_wall_reaches_the_nearest_wall(shop):
    spec = {"kind": "cable", "at": [0.5, 0.5], "size": [2.0, 0.05], "lamp": True}
    [plain] = _staged(shop, [spec])
    [fitted] = _staged(shop, [{**spec, "socket": "wall"}])
    a = math.radians(plain.rotation)
    plug = (plain.xy[0] + math.cos(a), plain.xy[1] + math.sin(a))
    b = math.radians(fitted.rotation)
    socket = (
        fitted.xy[0] - fitted.size[0] / 2 * math.cos(b),
        fitted.xy[1] - fitted.size[0] / 2 * math.sin(b),
    )
    lamp = (
        fitted.xy[0] + fitted.size[0] / 2 * math.cos(b),
        fitted.xy[1] + fitted.size[0] / 2 * math.sin(b),
    )
    assert lamp == pytest.approx(plug, abs=1e-6)  # the lamp end stays where the file put it
    # The region's nearest wall face is shelf-free: the south wall's face at y = 0.1.
    assert socket[1] == pytest.approx(0.1, abs=0.02)
    assert fitted.get("on_wall") is True and plain.get("on_wall") is None


@pytest.mark.parametrize("rotation", [0, 35, 200])
def test_a_sticker_arrow_points_at_the_nearest_shelf_however_it_is_turned(shop, rotation):
    # Near the north side of the aisle: the nearest shelf face is shelf_2's at y = 6.6.
    [sticker] = _staged(
        shop,
        [
            {
                "kind": "floor_sticker",
                "at": [0.5, 0.9],
                "arrow": "shelf",
                "rotation": rotation,
                "text": "SALE",
            }
        ],
    )
    world = (sticker.get("arrow_angle") + rotation) % 360
    assert world == pytest.approx(90.0, abs=0.5)


def test_the_shelf_arrow_is_drawn_towards_the_shelf(shop):
    """From straight above, the arrow's tip is on the shelf's side of the sticker."""
    top = Camera("top", 8.0, 5.9, height=2.5, pitch=89.9, yaw=0, fov=40, width=128)
    spec = {
        "kind": "floor_sticker",
        "at": [0.5, 0.75],
        "size": [1.0, 1.0],
        "text": "",
        "color": "#d62828",
        "rotation": 30,
    }
    pixels = {}
    for arrow in ("none", "shelf"):
        scene = shop.with_situation(AISLE, [{**spec, "arrow": arrow}])
        pixels[arrow] = np.asarray(render(scene, top, supersample=1), dtype=np.int16)
    drawn = np.abs(pixels["shelf"] - pixels["none"]).max(axis=-1) > 60
    rows, cols = np.nonzero(drawn)
    assert len(rows) > 20
    # The camera looks down with east at the image top, so north (shelf_2) is image left.
    # The arrow's head is its heavy end: most of its pixels lie in the tip's half.
    mid = (cols.min() + cols.max()) / 2
    assert (cols < mid).sum() > 1.5 * (cols > mid).sum()


def test_grocery_shelves_show_price_tags_and_products_not_bars():
    face = grocery_face(7, 4.0, 1.8)
    assert face.shape[1] == int(4.0 * 80)
    tags = np.all(face == (252, 252, 246), axis=-1)
    assert tags.sum() > 100  # white price labels along the shelf lips
    assert not np.array_equal(face, grocery_face(8, 4.0, 1.8))
    assert np.array_equal(face, grocery_face(7, 4.0, 1.8))  # seeded


def test_the_supermarket_shelf_shows_its_end_cap_and_stocked_top(shop_data):

    scene = Scene.from_floorplan(shop_data)
    # Looking west at shelf_1's east end (x = 12) from the aisle's east end.
    cam = Camera("end", 14.5, 3.6, height=2.0, pitch=20, yaw=180, fov=50, width=96)
    image = np.asarray(render(scene, cam, supersample=1), dtype=np.int16)
    plain = dict(shop_data, furniture=[dict(f, kind="cabinet") for f in shop_data["furniture"]])
    other = np.asarray(render(Scene.from_floorplan(plain), cam, supersample=1), dtype=np.int16)
    assert (np.abs(image - other).max(axis=-1) > 40).sum() > 200


def test_trolley_loads_are_pictured():
    plates = plates_top(0.55, 0.9, 2, 3)
    assert plates.shape[:2] == (180, 110)
    assert (np.all(plates > 235, axis=-1)).sum() > 0.4 * plates.shape[0] * plates.shape[1]
    pack = wrap_pack_top(0.25, 0.45)
    blue = (pack[..., 2] > 180) & (pack[..., 0] < 120)
    assert blue.mean() > 0.4 and (np.all(pack < 60, axis=-1)).any()  # tape stripes
    doors = Image.fromarray(cabinet_doors(1.0, 1.2))
    assert doors.size == (200, 240)


@pytest.mark.parametrize("load", ["plates", "instruments", "meals"])
def test_each_trolley_load_draws_differently(shop, load):
    cam = Camera("close", 6.8, 5.4, height=3.0, pitch=45, yaw=0, fov=70, width=128)

    def px(spec):
        scene = shop.with_situation(AISLE, [{"kind": "trolley", "at": [0.5, 0.5], **spec}])
        return np.asarray(render(scene, cam, supersample=1), dtype=np.int16)

    assert (np.abs(px({"load": load}) - px({"load": "drawers"})).max(axis=-1) > 30).sum() > 50


def test_people_across_fill_the_passage_from_shelf_to_shelf(shop):
    # The aisle region runs east-west (3 m x 2 m), between shelf faces at y = 4.2 and 6.6:
    # `at` is then [across, along], the across fraction taken of the shelf-to-shelf width.
    props = [
        {"kind": "person", "at": [0.0, 0.5], "across": True},
        {"kind": "person", "at": [1.0, 0.2], "across": True},
        {"kind": "person", "at": [0.0, 0.5]},
    ]
    first, last, plain = _staged(shop, props)
    assert first.xy == pytest.approx((8.0, 4.2 + 0.25), abs=0.01)  # against shelf_1's face
    assert last.xy == pytest.approx((6.5 + 0.2 * 3, 6.6 - 0.25), abs=0.01)  # against shelf_2's
    assert plain.xy == pytest.approx((6.5, 5.4), abs=0.01)  # without `across`: the region's rect


def test_a_cane_across_lies_perpendicular_to_its_passage(shop):
    [cane] = _staged(shop, [{"kind": "cane", "at": [0.5, 0.5], "across": True}])
    assert cane.rotation == pytest.approx(90.0)  # across the east-west aisle
    [plain] = _staged(shop, [{"kind": "cane", "at": [0.5, 0.5]}])
    assert plain.rotation == 0.0


def test_a_chair_facing_away_turns_its_back_to_the_nearest_table(shop_data):
    data = {
        **shop_data,
        "furniture": [
            *shop_data["furniture"],
            {"id": "t1", "kind": "table", "rect": [7.5, 2.0, 8.5, 3.0], "height": 0.75},
        ],
    }
    scene = Scene.from_floorplan(data)
    [chair] = (
        scene.with_situation(
            [7.0, 4.4, 9.0, 6.4], [{"kind": "chair", "at": [0.5, 0.0], "facing": "away"}]
        )
        .situations[-1]
        .props
    )
    # The table is due south of the chair (x = 8): the seat (local +y) faces north, away.
    front = math.radians(chair.rotation + 90)
    assert (math.cos(front), math.sin(front)) == pytest.approx((0.0, 1.0), abs=1e-6)


def test_a_person_with_face_turns_squarely_to_that_prop(shop):
    props = [
        {"kind": "piano", "at": [0.0, 0.5]},
        {"kind": "person", "at": [1.0, 0.0], "pose": "sitting", "face": 0, "rotation": 33},
    ]
    piano, listener = _staged(shop, props)
    front = math.radians(listener.rotation + 90)
    to_piano = math.atan2(piano.xy[1] - listener.xy[1], piano.xy[0] - listener.xy[0])
    assert (math.cos(front), math.sin(front)) == pytest.approx(
        (math.cos(to_piano), math.sin(to_piano)), abs=1e-6
    )


def test_a_wall_sign_on_the_wall_hangs_on_the_nearest_wall_facing_out(shop):
    # Near the aisle's south edge: the nearest wall face is the south wall's at y = 0.1
    # (shelves are furniture, not walls).
    [sign] = _staged(shop, [{"kind": "wall_sign", "at": [0.5, 0.0], "mount": "wall", "text": "X"}])
    assert sign.xy[1] == pytest.approx(0.1 + 0.03, abs=0.02)
    assert sign.get("on_wall") is True
    # The board's text face (local -y) points north, out into the room.
    assert math.sin(math.radians(sign.rotation - 90)) == pytest.approx(1.0, abs=1e-6)


@pytest.mark.parametrize("face", [1, 5, True, "piano"])
def test_face_must_name_another_prop(shop, face):
    with pytest.raises(SceneError, match="face must be the index of another prop"):
        _staged(
            shop, [{"kind": "piano", "at": [0, 0]}, {"kind": "person", "at": [1, 1], "face": face}]
        )


def test_a_bed_beside_the_door_stands_next_to_the_opening_inside_the_room(shop):
    # door_1 is an opening in a north-south wall at x = 15..15.15, y = 8.6..9.6; the
    # region lies east of it, in the backroom.
    [bed] = (
        shop.with_situation(
            [15.2, 8.6, 17.0, 9.6], [{"kind": "bed", "at": [0.3, 0.2], "beside": "door"}]
        )
        .situations[-1]
        .props
    )
    assert bed.rotation == 90.0  # its length runs east-west, its head at the wall
    assert bed.xy[0] == pytest.approx(15.075 + 0.1 + 2.05 / 2, abs=1e-6)  # inside, east
    assert bed.xy[1] + 0.95 / 2 < 8.6  # wholly beside the opening, not across it
    [plain] = (
        shop.with_situation([15.2, 8.6, 17.0, 9.6], [{"kind": "bed", "at": [0.3, 0.2]}])
        .situations[-1]
        .props
    )
    assert 8.6 < plain.xy[1] < 9.6


def test_a_meal_trolley_carries_covered_plates_on_its_top(shop):
    above = Camera("above", 8.0, 4.6, height=3.0, pitch=75, yaw=90, fov=30, width=160)
    trolley = {"kind": "trolley", "at": [0.5, 0.5], "load": "meals"}
    img = np.asarray(
        render(shop.with_situation(AISLE, [trolley]), above, supersample=1), dtype=np.int16
    )
    r, g, b = (img[..., k] for k in range(3))
    tray = (r > 170) & (g > 150) & (b < 150) & (r - b > 50)  # the tan tray under the covers
    assert tray.sum() >= 10
