"""The ceiling-camera look: lamp light across the floor, sensor noise and compression,
bystanders outside the region — seeded, so images stay the same for the same inputs."""

from __future__ import annotations

import math

import numpy as np

from cors.sim import Camera
from cors.sim.look import PLAIN, Look, bystanders, light_field
from cors.sim.observe import observe_region
from cors.sim.render import png_bytes

AISLE = [7, 4.4, 9, 6.4]
WET = [{"kind": "puddle", "at": [0.5, 0.5], "size": [1.6, 1.1]}]


def test_the_light_varies_across_the_floor_and_is_even_when_plain():
    x, y = np.meshgrid(np.linspace(0, 20, 80), np.linspace(0, 12, 50))
    lit = light_field(x.ravel(), y.ravel(), Look(), 7)
    assert lit.max() - lit.min() > 0.2
    assert np.all(light_field(x.ravel(), y.ravel(), PLAIN, 7) == 1.0)


def test_camera_images_are_the_same_for_the_same_inputs(shop):
    one = [png_bytes(s.image) for s in observe_region(shop, AISLE, WET, region_id="wet")]
    two = [png_bytes(s.image) for s in observe_region(shop, AISLE, WET, region_id="wet")]
    assert one == two


def test_the_camera_look_adds_noise_that_the_plain_render_has_not(shop):
    look = observe_region(shop, AISLE, WET, region_id="wet", max_views=1)[0].image
    plain = observe_region(shop, AISLE, WET, region_id="wet", max_views=1, look=PLAIN)[0].image
    a, b = np.asarray(look, np.int16), np.asarray(plain, np.int16)
    assert a.shape == b.shape and np.abs(a - b).mean() > 1.0


def test_bystanders_stand_outside_the_region_and_off_the_furniture(shop):
    camera = Camera("c", 8.0, 5.4, height=3.0, pitch=45, yaw=0, fov=60)
    people = bystanders(shop, tuple(AISLE), [camera], Look(bystanders=3))
    assert people, "the test shop has places far enough from the region"
    x0, y0, x1, y1 = AISLE
    for (rx0, ry0, rx1, ry1), props in people:
        x, y = (rx0 + rx1) / 2, (ry0 + ry1) / 2
        assert math.hypot(max(x0 - x, 0, x - x1), max(y0 - y, 0, y - y1)) >= 1.5
        for f in shop.furniture:
            fx0, fy0, fx1, fy1 = f.rect
            assert not (fx0 < x < fx1 and fy0 < y < fy1), f"a bystander stands in {f.id}"
        assert props[0]["kind"] == "person"
    assert bystanders(shop, tuple(AISLE), [camera], PLAIN) == []


def test_people_staged_one_by_one_dress_apart_when_numbered_on(shop):
    from cors.sim.people import _person_colors

    person = [{"kind": "person", "at": [0.5, 0.5], "role": "customer"}]
    shirts = {
        _person_colors(
            shop.with_situation(AISLE, person, first_index=k).situations[0].props[0], "customer"
        )[0]
        for k in range(3)
    }
    assert len(shirts) == 3
