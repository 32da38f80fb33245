"""A zoomed view of the small props a situation is judged by (``detail``: cors.sim.detail)."""

from __future__ import annotations

import numpy as np
import pytest

from cors.sim import SceneError
from cors.sim.detail import DETAIL_FRACTION, PERSON_FRACTION, detail_parts, detail_points, span
from cors.sim.legibility import best_reading
from cors.sim.observe import observe_region, plan_region
from cors.sim.props import prop_corners, text_faces
from cors.sim.render import render_png

AISLE = [6.5, 4.4, 9.5, 6.4]
BOWL = {"kind": "bowl", "at": [0.5, 0.5], "upside_down": True, "detail": True}
SOUP = {"kind": "spill", "at": [0.5, 0.5], "substance": "soup"}
WET = {"kind": "floor_sticker", "at": [0.6, 0.5], "text": "WET", "size": [0.3, 0.3]}


def _spans(shop, props, **kw):
    views, drawn = plan_region(shop, AISLE, props, **kw)
    staged = shop.root.with_situation(AISLE, drawn).situations[-1]
    points = detail_points(staged)
    return views, [span(v.camera, points) for v in views], staged


def test_a_detail_too_small_in_every_view_gets_a_zoomed_view_where_it_is_large(shop):
    plain, _ = plan_region(shop, AISLE, [{**BOWL, "detail": False}, SOUP])
    views, spans, _ = _spans(shop, [BOWL, SOUP])
    assert all(span < DETAIL_FRACTION for span in spans[: len(plain)])  # small in every view
    assert len(views) == len(plain) + 1  # a free slot: the zoom is added
    assert spans[-1] >= DETAIL_FRACTION
    assert views[-1].camera.fov < plain[0].camera.fov
    assert views[-1].camera.fov >= 12.0


def test_a_point_detail_frames_that_part_of_the_prop(shop):
    bed = {"kind": "bed", "at": [0.5, 0.5], "occupant": "patient", "eyes": "closed"}
    views, spans, staged = _spans(shop, [{**bed, "detail": [0.5, 0.86]}])
    assert spans[-1] >= DETAIL_FRACTION > max(spans[:-1])
    # The zoom looks at the head end (local +y), not at the bed's middle.
    cam = views[-1].camera
    head = staged.props[0].xy[0], staged.props[0].xy[1] + 0.7
    col, _ = cam.project_point((*head, 0.8))
    assert abs(col - cam.width / 2) < cam.width * 0.2


def test_without_detail_or_with_a_large_detail_the_views_are_unchanged(shop):
    plain, _ = plan_region(shop, AISLE, [{**BOWL, "detail": False}, SOUP])
    unmarked, _ = plan_region(shop, AISLE, [{k: v for k, v in BOWL.items() if k != "detail"}, SOUP])
    assert unmarked == plain
    pool = {"kind": "spill", "at": [0.5, 0.5], "span": [0.9, 0.9]}
    views, spans, _ = _spans(shop, [{**pool, "detail": True}])
    assert views == plan_region(shop, AISLE, [pool])[0]
    assert max(spans) >= DETAIL_FRACTION


def test_a_small_detail_beside_a_large_one_still_gets_the_zoom(shop):
    pool = {"kind": "spill", "at": [0.5, 0.5], "span": [0.9, 0.9], "detail": True}
    views, spans, staged = _spans(shop, [pool, {**BOWL, "at": [0.4, 0.5]}])
    bowl = detail_parts(staged)[1]
    assert len(views) == 3
    assert span(views[-1].camera, bowl) > max(span(v.camera, bowl) for v in views[:-1])


def test_at_max_views_the_zoom_replaces_the_last_view_not_the_best(shop):
    plain, _ = plan_region(shop, AISLE, [SOUP], max_views=2)
    views, spans, _ = _spans(shop, [BOWL, SOUP], max_views=2)
    assert len(views) == len(plain) == 2
    assert views[0] == plain[0]
    assert spans[1] >= DETAIL_FRACTION


@pytest.mark.parametrize("max_views", [1, 2, 3])
def test_a_text_zoom_needed_to_read_a_text_is_never_displaced(shop, max_views):
    without, _ = plan_region(shop, AISLE, [WET, SOUP], max_views=max_views)
    views, drawn = plan_region(shop, AISLE, [WET, SOUP, BOWL], max_views=max_views)
    staged = shop.root.with_situation(AISLE, drawn).situations[-1]
    faces = text_faces(staged)
    assert any(best_reading(f, [v.camera for v in without]) for f in faces)
    assert any(best_reading(f, [v.camera for v in views]) for f in faces)
    assert len(views) <= max_views


def test_the_detail_view_is_deterministic(shop):
    a = observe_region(shop, AISLE, [BOWL, SOUP])
    b = observe_region(shop, AISLE, [BOWL, SOUP])
    assert [i.view for i in a] == [i.view for i in b]
    assert render_png(shop.with_situation(AISLE, [BOWL, SOUP]), a[-1].view.camera) == render_png(
        shop.with_situation(AISLE, [BOWL, SOUP]), b[-1].view.camera
    )
    assert a[-1].image.tobytes() == b[-1].image.tobytes()


@pytest.mark.parametrize("bad", ["yes", [0.5], [0.5, 2.0], 1])
def test_a_bad_detail_value_is_one_error_naming_the_prop(shop, bad):
    with pytest.raises(SceneError, match=r"prop 0 \(bowl\): detail must be"):
        plan_region(shop, AISLE, [{**BOWL, "detail": bad}])


@pytest.mark.parametrize(
    ("pose", "holding"), [("standing", "phone_call"), ("sitting", "laptop"), ("lying", "none")]
)
def test_detail_on_a_person_zooms_on_the_upper_body_whatever_the_pose(shop, pose, holding):
    """A whole standing person spans some 30 % of a view, so ``detail: true`` framed by the
    whole body never zoomed; the upper body is framed, and zoomed in on until it is large."""
    person = {"kind": "person", "at": [0.5, 0.5], "pose": pose, "holding": holding}
    plain, _ = plan_region(shop, AISLE, [person])
    views, spans, staged = _spans(shop, [{**person, "detail": True}])
    assert len(views) == len(plain) + 1 and views[-1].camera.fov < 35
    assert spans[-1] >= PERSON_FRACTION
    upper = detail_parts(staged)[0]
    whole = prop_corners(staged.props[0])
    if pose == "lying":  # head, arms and chest: the half of the body towards the head
        assert np.ptp(upper[:, :2], axis=0).max() < 0.7 * np.ptp(whole[:, :2], axis=0).max()
    else:  # the head down to the waist, not the legs
        assert upper[:, 2].min() > 0.3 * whole[:, 2].max()
        assert upper[:, 2].max() == pytest.approx(whole[:, 2].max())
