"""Rendering: every prop kind shows, situations differ, output is byte-for-byte repeatable."""

from __future__ import annotations

import numpy as np
import pytest

from cors.sim import PROPS, Camera, CameraRig, png_bytes, render, render_png

SMALL = CameraRig(width=96)


AISLE = [6.5, 4.4, 9.5, 6.4]
# Looking east along the middle aisle from 1.5 m before the region.
CAMERA = Camera("test", 5.0, 5.4, height=3.0, pitch=40, yaw=0, fov=80, width=96)

EXAMPLES = {
    "person": {"pose": "standing", "role": "worker", "holding": "basket"},
    "infant": {"pose": "crawling"},
    "floor_sign": {"text": "WET FLOOR"},
    "wall_sign": {"text": "STAFF ONLY"},
    "floor_sticker": {"text": "SALE"},
    "fallen_box": {"hazard": True},
    # Things smaller than a hand are drawn larger, so that 96 px show them at 4 m.
    "cup": {"size": [0.3, 0.3]},
    "bowl": {"size": [0.4, 0.4]},
    "bottle": {"size": [0.2, 0.2]},
    "syringes": {"size": [1.5, 1.0]},
    "paper_cups": {"size": [0.4, 0.4]},
}


def _pixels(scene, camera=CAMERA):
    return np.asarray(render(scene, camera, supersample=1), dtype=np.int16)


@pytest.mark.parametrize("kind", sorted(PROPS))
def test_every_prop_kind_changes_the_image(shop, kind):
    prop = {"kind": kind, "at": [0.5, 0.5], **EXAMPLES.get(kind, {})}
    empty = _pixels(shop)
    staged = _pixels(shop.with_situation(AISLE, [prop]))
    changed = np.abs(staged - empty).max(axis=-1) > 30
    # A few pixels suffice at 96 px: a cane lying 4 m away covers about ten of them.
    assert changed.sum() >= 5, f"a {kind} should visibly change the view of its region"


def test_images_of_different_situations_differ(shop, catalogue):
    wet = _pixels(shop.with_situation(AISLE, catalogue["wet_floor"]["props"]))
    sign = _pixels(shop.with_situation(AISLE, catalogue["cleaning_sign"]["props"]))
    assert (np.abs(wet - sign).max(axis=-1) > 30).sum() >= 50


@pytest.mark.parametrize(
    ("variant_a", "variant_b"),
    [
        ({"kind": "person", "pose": "standing"}, {"kind": "person", "pose": "lying"}),
        ({"kind": "fallen_box", "hazard": True}, {"kind": "fallen_box", "hazard": False}),
        ({"kind": "floor_sign", "text": "WET FLOOR"}, {"kind": "floor_sign", "text": "CLEANING"}),
        ({"kind": "spill", "substance": "oil"}, {"kind": "spill", "color": "#d6a012"}),
        ({"kind": "spill", "substance": "soup"}, {"kind": "spill", "color": "#cc541e"}),
        (
            {"kind": "bottle", "size": [0.2, 0.2], "style": "oil"},
            {"kind": "bottle", "size": [0.2, 0.2]},
        ),
        (
            {"kind": "bottle", "size": [0.2, 0.2], "leaking": "oil"},
            {"kind": "bottle", "size": [0.2, 0.2]},
        ),
        (
            {"kind": "cup", "size": [0.3, 0.3], "leaking": "brown"},
            {"kind": "cup", "size": [0.3, 0.3]},
        ),
        (
            {"kind": "canister", "size": [0.3, 0.2], "split": True},
            {"kind": "canister", "size": [0.3, 0.2]},
        ),
        ({"kind": "packet", "held": True}, {"kind": "packet"}),
        ({"kind": "bowl", "size": [0.5, 0.5], "spoon": True}, {"kind": "bowl", "size": [0.5, 0.5]}),
    ],
)
def test_prop_options_change_what_is_drawn(shop, variant_a, variant_b):
    close = Camera("close", 6.8, 5.4, height=3.0, pitch=45, yaw=0, fov=70, width=128)
    a = _pixels(
        shop.with_situation(AISLE, [{**variant_a, "at": [0.5, 0.5], "rotation": 90}]), close
    )
    b = _pixels(
        shop.with_situation(AISLE, [{**variant_b, "at": [0.5, 0.5], "rotation": 90}]), close
    )
    assert (np.abs(a - b).max(axis=-1) > 30).sum() >= 10


def test_rendering_twice_gives_identical_png_bytes(shop, catalogue):
    staged = shop.with_situation(AISLE, catalogue["wet_floor"]["props"])
    first = render_png(staged, CAMERA)
    again = render_png(shop.with_situation(AISLE, catalogue["wet_floor"]["props"]), CAMERA)
    assert first == again


def test_pngs_carry_no_time_stamp_or_text_chunks(shop):
    data = png_bytes(render(shop, CAMERA, supersample=1))
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    for chunk in (b"tIME", b"tEXt", b"iTXt", b"zTXt"):
        assert chunk not in data


def test_image_size_follows_the_camera(shop):
    image = render(shop, SMALL.at("p", (5.0, 5.4), 0.0), supersample=1)
    assert image.size == (96, 96)
    assert image.mode == "RGB"


def test_a_camera_behind_a_shelf_does_not_show_the_region(shop):
    """What visibility says is what the renderer shows: the shelf hides the puddle."""
    hidden = Camera("south", 8.0, 1.5, height=3.0, pitch=40, yaw=90, fov=80, width=96)
    puddle = [{"kind": "puddle", "at": [0.5, 0.5], "size": [1.5, 1.0]}]
    empty = _pixels(shop, hidden)
    staged = _pixels(shop.with_situation(AISLE, puddle), hidden)
    assert (np.abs(staged - empty).max(axis=-1) > 30).sum() == 0


def test_every_furniture_kind_renders_distinctly(shop_data):
    from cors.sim import FURNITURE, Scene

    images = {}
    for kind in FURNITURE:
        data = dict(shop_data)
        height = {} if kind == "door" else {"height": FURNITURE[kind].height}
        data["furniture"] = [{"id": "thing", "kind": kind, "rect": [8.0, 4.9, 9.6, 5.9], **height}]
        cam = Camera("c", 6.0, 5.4, height=3.0, pitch=45, yaw=0, fov=70, width=64)
        images[kind] = np.asarray(
            render(Scene.from_floorplan(data), cam, supersample=1), dtype=np.int16
        )
    kinds = sorted(images)
    for i, a in enumerate(kinds):
        for b in kinds[i + 1 :]:
            assert np.abs(images[a] - images[b]).max() > 30, f"{a} and {b} look the same"
