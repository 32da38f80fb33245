"""People read for what they do: each pose key draws something a camera sees, not a caption."""

from __future__ import annotations

import numpy as np
import pytest

from cors.sim import Camera, render

# Open floor of the test shop, east of the shelves, seen from the south at head height.
SPOT = [12.4, 4.4, 15.6, 6.4]
FRONT = Camera("front", 14.0, 3.0, height=1.9, pitch=15, yaw=90, fov=40, width=160)
ABOVE = Camera("above", 14.0, 4.4, height=3.0, pitch=60, yaw=90, fov=45, width=160)


def _pixels(scene, props, camera=FRONT):
    staged = scene.with_situation(SPOT, props)
    return np.asarray(render(staged, camera, supersample=1), dtype=np.int16)


def _differ(shop, a: dict, b: dict, camera=FRONT) -> int:
    base = {"at": [0.5, 0.5], "rotation": 180}
    pa = _pixels(shop, [{**base, **a}], camera)
    pb = _pixels(shop, [{**base, **b}], camera)
    return int((np.abs(pa - pb).max(axis=-1) > 30).sum())


@pytest.mark.parametrize(
    ("key", "value"),
    [
        ("gesture", "talking"),
        ("gesture", "laughing"),
        ("gesture", "reading"),
        ("gesture", "reaching"),
        ("look", "left"),
        ("look", "right"),
        ("coat", True),
        ("holding", "packing"),
        ("holding", "menu"),
        ("holding", "phone_call"),
    ],
)
def test_each_person_key_changes_the_drawing(shop, key, value):
    plain = {"kind": "person", "role": "customer"}
    assert _differ(shop, plain, {**plain, key: value}) >= 20, (
        f"{key}: {value} draws nothing visible"
    )


def test_a_face_shows_from_the_front_and_not_from_the_back(shop):
    """The side a person faces reads from the pixels: eyes and mouth on the front only."""
    front = _pixels(shop, [{"kind": "person", "at": [0.5, 0.5], "rotation": 180}])
    back = _pixels(shop, [{"kind": "person", "at": [0.5, 0.5], "rotation": 0}])
    dark = lambda img: int((img.max(axis=-1) < 60).sum())  # noqa: E731 - eyes, not hair
    assert (np.abs(front - back).max(axis=-1) > 30).sum() >= 20
    assert dark(front) != dark(back)


def test_a_cashier_wears_a_name_badge(shop):
    cashier = _pixels(
        shop, [{"kind": "person", "at": [0.5, 0.5], "role": "cashier", "rotation": 180}]
    )
    white = (cashier.min(axis=-1) > 235).sum()
    assert white >= 4, "the white badge and shirt of a cashier should show"


def test_the_till_is_drawn_with_goods_and_a_bag(shop):
    empty = _pixels(shop, [{"kind": "cart", "at": [0.05, 0.05]}], ABOVE)
    till = _pixels(shop, [{"kind": "till", "at": [0.5, 0.5], "size": [1.8, 0.8]}], ABOVE)
    drawn = np.abs(till - empty).max(axis=-1) > 30
    r, g, b = (till[..., k] for k in range(3))
    warm = drawn & (r > 170) & (b < 110)  # red, orange and yellow groceries on the belt
    white = drawn & (till.min(axis=-1) > 225)  # the carrier bag in the bagging area
    assert warm.sum() >= 10 and white.sum() >= 10


def test_a_closed_eyed_patient_differs_from_an_open_eyed_one(shop):
    above = Camera("bed", 14.0, 4.6, height=3.0, pitch=70, yaw=90, fov=30, width=160)
    a = {"kind": "bed", "occupant": "patient", "eyes": "closed"}
    b = {**a, "eyes": "open"}
    assert _differ(shop, {**a, "rotation": 0}, {**b, "rotation": 0}, above) >= 4


def test_a_coat_over_the_arm_hangs_down_against_the_body(shop):
    """A coat folded over the forearm hangs down to the knee beside the body, not held out."""
    base = {"kind": "person", "role": "customer", "at": [0.5, 0.5], "rotation": 180}
    plain = _pixels(shop, [base])
    coat = _pixels(shop, [{**base, "holding": "coat"}])
    changed = np.argwhere(np.abs(coat - plain).max(axis=-1) > 30)
    body = np.argwhere(
        np.abs(plain - _pixels(shop, [{"kind": "cart", "at": [0.05, 0.05]}])).max(axis=-1) > 30
    )
    top, bottom = body[:, 0].min(), body[:, 0].max()
    assert len(changed) >= 20
    # It reaches down past the middle of the figure (the knee), and stays within its width.
    assert changed[:, 0].max() > top + 0.6 * (bottom - top)
    assert (
        body[:, 1].min() - 3 <= changed[:, 1].min() and changed[:, 1].max() <= body[:, 1].max() + 3
    )
