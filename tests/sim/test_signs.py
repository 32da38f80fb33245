"""Signs turn as their files say, and a hanging sign never hides a region it is not in."""

from __future__ import annotations

import numpy as np
import pytest

from cors.sim import Camera, Scene, SceneError, render
from cors.sim.look import PLAIN
from cors.sim.observe import observe_region, plan_region
from cors.sim.visibility import signs_in_the_way

# Looking north-east at the shop's "AISLE 1" sign (13.0, 3.6, 2.2 m up) from 2 m away.
AT_SIGN = Camera("sign", 11.5, 2.0, height=2.6, pitch=10, yaw=45, fov=50, width=96)
# A region south of that sign, which the camera at e_mid (13.5, 5.4) looks at past it.
SOUTH = [12.6, 1.2, 14.4, 2.6]


def _with_signs(shop_data, signs) -> Scene:
    return Scene.from_floorplan({**shop_data, "signs": signs})


def _pixels(scene, camera=AT_SIGN, **kw):
    return np.asarray(render(scene, camera, supersample=1, **kw), dtype=np.int16)


def test_a_fixture_signs_rotation_turns_its_board(shop_data):
    sign = {"text": "AISLE 1", "at": [13.0, 3.6], "height": 2.2, "width": 1.2}
    default = _pixels(_with_signs(shop_data, [sign]))
    across = _pixels(_with_signs(shop_data, [{**sign, "rotation": 0}]))
    turned = _pixels(_with_signs(shop_data, [{**sign, "rotation": 90}]))
    assert (np.abs(turned - across).max(axis=-1) > 30).sum() >= 30
    # Without a rotation the board hangs across the aisle of the nearest shelf (east-west
    # shelves: the board faces east and west, as at 90 degrees).
    assert np.array_equal(default, turned)


def test_a_fixture_signs_rotation_must_be_degrees(shop_data):
    bad = {"text": "AISLE 1", "at": [13.0, 3.6], "rotation": "north"}
    with pytest.raises(SceneError, match=r"signs\[0\]\.rotation: must be degrees"):
        _with_signs(shop_data, [bad])


def test_a_wall_sign_with_a_rotation_hangs_on_the_wall_behind_it(shop):
    rect = [12.5, 1.0, 14.5, 3.0]
    sign = {"kind": "wall_sign", "at": [0.5, 0.2], "mount": "wall", "text": "EXIT"}
    nearest = shop.with_situation(rect, [sign]).situations[0].props[0]
    # Turned to face west (90 degrees: a person so turned faces west): its back is to the
    # east wall (x = 20, 0.1 m thick), 6 m away, not to the south wall 1.4 m away.
    behind = shop.with_situation(rect, [{**sign, "rotation": 90}]).situations[0].props[0]
    assert nearest.xy[1] < 0.2  # on the south wall, facing north
    assert abs(behind.xy[0] - (19.9 - 0.03)) < 1e-6 and abs(behind.xy[1] - 1.4) < 1e-6
    assert abs((behind.rotation - 270) % 360) < 1e-6  # its printed face (local -y) west


def test_a_hanging_sign_outside_the_region_is_left_out_of_views_it_would_block(shop):
    props = [{"kind": "person", "at": [0.5, 0.5], "role": "customer"}]
    views, _ = plan_region(shop, SOUTH, props)
    past_sign = next(v for v in views if v.camera.place == "e_mid")
    assert signs_in_the_way(shop, past_sign.camera, SOUTH) == {1}  # the AISLE 1 sign
    shots = observe_region(shop, SOUTH, props, look=PLAIN, supersample=1)
    shot = next(s for s in shots if s.view.camera.place == "e_mid")
    staged = shop.with_situation(SOUTH, props)
    with_sign = render(staged, past_sign.camera, supersample=1)
    without = render(staged, past_sign.camera, supersample=1, hide_signs={1})
    assert np.array_equal(np.asarray(shot.image), np.asarray(without))
    assert not np.array_equal(np.asarray(with_sign), np.asarray(without))


def test_a_sign_hung_in_the_region_stays_and_one_by_the_camera_goes(shop):
    camera = Camera("c", 13.5, 5.4, height=3.0, pitch=45, yaw=-90, fov=60, width=64)
    assert 1 not in signs_in_the_way(shop, camera, [12.5, 3.0, 13.5, 4.0])  # AISLE 1 hangs in it
    beside = Camera("b", 13.0, 4.6, height=3.0, pitch=45, yaw=0, fov=60, width=64)
    assert 1 in signs_in_the_way(shop, beside, [15.5, 4.0, 17.0, 6.0])  # 1 m from its board
