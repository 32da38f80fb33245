"""Which cameras see a region: the frustum, and lines of sight blocked by tall shelves."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

from cors.sim import Camera, CameraRig, Scene, SceneError, region_views
from cors.sim.visibility import occluders, view_of

# The aisle between the two shelves of the test shop (shelf_1 y 3..4.2, shelf_2 y 6.6..7.8).
MIDDLE_AISLE = (7.0, 4.6, 9.0, 6.2)


def test_a_region_behind_a_tall_shelf_is_not_seen_from_the_next_aisle(shop):
    # In the south aisle, looking north across shelf_1 (1.8 m) at the middle aisle.
    behind = Camera("south", 8.0, 1.5, height=3.0, pitch=40, yaw=90, fov=80)
    view = view_of(behind, MIDDLE_AISLE, occluders(shop))
    assert view.visible < 0.2


def test_the_same_region_is_seen_from_its_own_aisle(shop):
    along = Camera("west", 4.0, 5.4, height=3.0, pitch=40, yaw=0, fov=80)
    view = view_of(along, MIDDLE_AISLE, occluders(shop))
    assert view.visible == 1.0
    assert view.area > 0


def test_without_the_shelf_the_next_aisle_camera_would_see_the_region(shop):
    behind = Camera("south", 8.0, 1.5, height=3.0, pitch=40, yaw=90, fov=80)
    assert view_of(behind, MIDDLE_AISLE, []).visible > 0.8


def test_a_region_outside_the_frustum_is_not_seen(shop):
    looking_away = Camera("west", 4.0, 5.4, height=3.0, pitch=40, yaw=180, fov=80)
    assert view_of(looking_away, MIDDLE_AISLE, occluders(shop)).visible == 0.0


def test_views_of_a_region_are_one_to_three_best_first(shop):
    views = region_views(shop, MIDDLE_AISLE, region_id="aisle")
    assert 1 <= len(views) <= 3
    assert [v.score for v in views] == sorted((v.score for v in views), reverse=True)
    assert all(v.visible >= 0.5 for v in views)
    assert "a_south" not in {v.camera.place for v in views}  # behind shelf_1


def test_a_region_no_camera_sees_is_an_error_naming_it(shop_data):
    # A closet walled off to the camera height in the south-east corner, with no place in it.
    data = copy.deepcopy(shop_data)
    data["walls"] += [
        {"from": [18, 0], "to": [18, 4], "height": 3.0, "thickness": 0.2},
        {"from": [18, 4], "to": [20, 4], "height": 3.0, "thickness": 0.2},
    ]
    closet = Scene.from_floorplan(data)
    with pytest.raises(SceneError, match="region 'hidden'.*no camera sees"):
        region_views(closet, (18.5, 0.5, 19.5, 3.5), region_id="hidden")


def test_cameras_turn_towards_the_region_they_observe(shop):
    views = region_views(shop, MIDDLE_AISLE)
    assert len(views) >= 2
    for view in views:
        cam = view.camera
        if math.dist((cam.x, cam.y), (8.0, 5.4)) < 0.3:
            continue  # a camera at the region's centre keeps its aisle heading
        heading = math.degrees(math.atan2(5.4 - cam.y, 8.0 - cam.x)) % 360
        assert abs((cam.yaw - heading + 180) % 360 - 180) < 1e-3
        assert 40 <= cam.pitch <= 70


def test_fixed_aisle_cameras_are_available(shop):
    views = region_views(shop, MIDDLE_AISLE, rig=CameraRig(aim="aisle"))
    assert {v.camera.yaw for v in views} <= {0.0, 180.0}


def test_cameras_tilt_up_to_keep_a_tall_prop_in_view(shop):
    rect = (7.0, 4.6, 9.0, 6.2)
    low = {v.camera.place: v.camera for v in region_views(shop, rect)}
    tall = {v.camera.place: v.camera for v in region_views(shop, rect, tops=[(8.0, 5.4, 2.7)])}
    shared = set(low) & set(tall)
    assert shared
    for place in shared:
        cam = tall[place]
        assert cam.pitch <= low[place].pitch
        # The top of the prop projects inside the image, below its top edge.
        col_row = cam.project_point((8.0, 5.4, 2.7))
        assert col_row is not None and 0 <= col_row[1] < cam.image_height


def test_a_view_that_cuts_off_a_prop_counts_it(shop):
    along = Camera("west", 4.0, 5.4, height=3.0, pitch=40, yaw=0, fov=60)
    inside = np.array([[8.0, 5.4, 0.0], [8.0, 5.4, 1.7]])
    behind = np.array([[8.0, 5.4, 0.0], [1.0, 5.4, 0.0]])  # the second is behind the camera
    assert view_of(along, MIDDLE_AISLE, occluders(shop), inside).framed == 1.0
    assert view_of(along, MIDDLE_AISLE, occluders(shop), behind).framed == 0.5
