"""Projection: known points land on known pixels; points behind the camera are rejected."""

from __future__ import annotations

import numpy as np
import pytest

from cors.sim import Camera, CameraRig, SceneError, place_cameras


def test_straight_down_camera_shows_the_plan_north_up():
    cam = Camera("p", 0.0, 0.0, height=3.0, pitch=90, yaw=90, fov=90, width=512)
    # fov 90 at 512 px: focal length 256 px; a point 1 m east at 3 m depth is 256/3 px right.
    assert cam.project_point((0.0, 0.0, 0.0)) == pytest.approx((256.0, 256.0))
    assert cam.project_point((1.0, 0.0, 0.0)) == pytest.approx((256 + 256 / 3, 256.0))
    assert cam.project_point((0.0, 1.0, 0.0)) == pytest.approx((256.0, 256 - 256 / 3))


def test_pitched_camera_puts_its_optical_axis_at_the_image_centre():
    cam = Camera("p", 2.0, 1.0, height=3.0, pitch=45, yaw=0, fov=80, width=512)
    # Looking east 45 degrees down from 3 m: the axis meets the floor 3 m east.
    assert cam.project_point((5.0, 1.0, 0.0)) == pytest.approx((256.0, 256.0))
    # Nearer floor points appear lower in the image, points to the north appear left.
    assert cam.project_point((4.0, 1.0, 0.0))[1] > 256
    assert cam.project_point((5.0, 2.0, 0.0))[0] < 256


def test_a_point_behind_the_camera_is_rejected():
    cam = Camera("p", 0.0, 0.0, height=3.0, pitch=45, yaw=0, fov=80)
    assert cam.project_point((-4.0, 0.0, 0.0)) is None
    down = Camera("p", 0.0, 0.0, height=3.0, pitch=90, fov=80)
    assert down.project_point((0.5, 0.5, 3.5)) is None


def test_pixel_rays_project_back_onto_their_pixels():
    cam = Camera("p", 1.0, 2.0, height=3.0, pitch=40, yaw=30, fov=80, width=64)
    rays = cam.rays()
    for row, col in [(0, 0), (10, 50), (63, 63), (32, 5)]:
        point = cam.position + 2.5 * rays[row, col].astype(float)
        assert cam.project_point(tuple(point)) == pytest.approx((col + 0.5, row + 0.5), abs=1e-3)


def test_cameras_look_along_the_longest_edge_at_their_place():
    places = {"a": (0.0, 0.0), "b": (0.0, 6.0), "c": (2.0, 0.0)}
    cams = place_cameras(places, [("a", "b"), ("a", "c")])
    assert cams["a"].yaw == pytest.approx(90.0)
    assert cams["c"].yaw == pytest.approx(180.0)
    fixed = place_cameras(places, [("a", "b")], CameraRig(yaw=0.0, pitch=90))
    assert {c.yaw for c in fixed.values()} == {0.0}


def test_an_impossible_camera_is_a_clear_error():
    with pytest.raises(SceneError, match="fov"):
        Camera("p", 0, 0, fov=180)
    with pytest.raises(SceneError, match="pitch"):
        Camera("p", 0, 0, pitch=120)


def test_rays_are_unit_vectors():
    rays = Camera("p", 0, 0, width=16).rays(2)
    assert rays.shape == (32, 32, 3)
    assert np.allclose(np.linalg.norm(rays, axis=-1), 1, atol=1e-5)
