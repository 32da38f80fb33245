"""Public places are drawn with what they have: doors, seats, a gate podium, uniforms, a
scanner, a departures screen, a vending machine, windows, bags (issue 21)."""

from __future__ import annotations

import numpy as np
import pytest

from cors.sim import Camera, Scene, render
from cors.sim.fixtures import SEAT_Z
from cors.sim.legibility import best_reading
from cors.sim.observe import plan_region
from cors.sim.propframe import Frame
from cors.sim.props import DRAW, text_faces
from cors.sim.textures import Canvas
from cors.sim.visibility import occluders

# A hall with an inner wall at y = 5 and an opening in it at x 4..5.2, seen from the south.
HALL = {
    "id": "hall-v1",
    "size": [10, 8],
    "walls": [
        {"from": [0, 0], "to": [10, 0]},
        {"from": [10, 0], "to": [10, 8]},
        {"from": [10, 8], "to": [0, 8]},
        {"from": [0, 8], "to": [0, 0]},
        {"from": [0, 5], "to": [4, 5]},
        {"from": [5.2, 5], "to": [10, 5]},
    ],
    "map": {"places": {"a": [4.6, 1.5], "b": [4.6, 3.5]}, "edges": [["a", "b"]]},
}
OPENING = [4.0, 4.9, 5.2, 5.1]
SOUTH = Camera("south", 4.6, 1.0, height=3.0, pitch=25, yaw=90, fov=55, width=96)
FLOOR = [3.0, 2.0, 6.2, 4.0]


def _hall(*furniture: dict) -> Scene:
    return Scene.from_floorplan({**HALL, "furniture": list(furniture)})


def _pixels(scene: Scene, camera: Camera = SOUTH) -> np.ndarray:
    return np.asarray(render(scene, camera, supersample=1), dtype=np.int16)


def _differ(a: np.ndarray, b: np.ndarray) -> int:
    return int((np.abs(a - b).max(axis=-1) > 30).sum())


def _door(**keys) -> dict:
    return {"id": "door", "kind": "door", "rect": OPENING, **keys}


def test_a_door_with_a_state_stands_in_its_opening_and_each_state_looks_its_own():
    flat, opened, closed, staff = (
        _pixels(_hall(_door(**keys)))
        for keys in ({}, {"state": "open"}, {"state": "closed"}, {"state": "staff_only"})
    )
    for name, image in (("open", opened), ("closed", closed), ("staff_only", staff)):
        assert _differ(image, flat) >= 150, f"a {name} door should stand up, not lie flat"
    assert _differ(opened, closed) >= 100
    red = lambda img: int(((img[..., 0] > 150) & (img[..., 1] < 80) & (img[..., 2] < 80)).sum())  # noqa: E731
    assert red(staff) >= 15 and red(closed) == 0  # the red STAFF ONLY plate
    assert _differ(_pixels(_hall(_door(state="closed", sign="CREW ONLY"))), closed) >= 5


def test_a_shut_door_hides_what_is_behind_it_and_an_open_one_does_not():
    walls = len(occluders(_hall()))
    assert len(occluders(_hall(_door(state="closed")))) == walls + 1
    assert len(occluders(_hall(_door(state="staff_only")))) == walls + 1
    assert len(occluders(_hall(_door(state="open")))) == walls


def test_a_window_shows_glazing_over_its_wall():
    wall = _pixels(_hall())
    window = _pixels(_hall({"id": "w", "kind": "window", "rect": [5.6, 4.9, 8.6, 5.1]}))
    changed = np.abs(window - wall).max(axis=-1) > 30
    blue = changed & (window[..., 2] > window[..., 0] + 25)
    assert blue.sum() >= 100


@pytest.mark.parametrize("kind", ["gate_podium", "vending_machine"])
def test_a_front_faces_its_facing(kind):
    rect = [3.9, 3.0, 5.3, 3.8]
    south = _pixels(_hall({"id": "x", "kind": kind, "rect": rect, "facing": "south"}))
    north = _pixels(_hall({"id": "x", "kind": kind, "rect": rect, "facing": "north"}))
    assert _differ(south, north) >= 40


def test_seats_are_rows_of_seats_not_a_block():
    rect = [3.2, 3.0, 6.0, 3.7]
    seats = _pixels(_hall({"id": "s", "kind": "seats", "rect": rect}))
    block = _pixels(_hall({"id": "s", "kind": "counter", "rect": rect, "height": 0.8}))
    assert _differ(seats, block) >= 150
    blue = (seats[..., 2] > seats[..., 0] + 40) & (seats[..., 2] > 100)  # the blue pads
    assert blue.sum() >= 60


@pytest.mark.parametrize("where", ["seat_row", "seats"])
def test_a_sitting_or_lying_person_on_a_seat_row_is_drawn_on_it(where):
    scene = (
        _hall({"id": "s", "kind": "seats", "rect": [3.2, 2.7, 6.0, 3.4]})
        if where == "seats"
        else _hall()
    )
    row = [{"kind": "seat_row", "at": [0.5, 0.5], "seats": 4}] if where == "seat_row" else []
    region = [3.2, 2.6, 6.0, 3.5]
    people = [
        {"kind": "person", "at": [0.2, 0.5], "pose": "sitting", "role": "traveller"},
        {"kind": "person", "at": [0.7, 0.5], "pose": "lying", "role": "traveller"},
    ]
    staged = scene.with_situation(region, [*row, *people]).situations[0].props
    sitting, lying = staged[len(row)], staged[len(row) + 1]
    assert sitting.get("on_seat") == SEAT_Z and lying.get("on_seat") == SEAT_Z
    # Sitting on a seat, it brings no chair of its own; lying, it lies on the pads.
    own: list = []
    DRAW["person"](sitting, Frame(sitting), own, Canvas((0, 0, 1, 1), 1))
    alone = {"kind": "person", "at": [0.5, 0.5], "pose": "sitting"}
    chair: list = []
    plain = _hall().with_situation(FLOOR, [alone]).situations[0].props[0]
    DRAW["person"](plain, Frame(plain), chair, Canvas((0, 0, 1, 1), 1))
    assert len(own) == len(chair) - 6
    body: list = []
    DRAW["person"](lying, Frame(lying), body, Canvas((0, 0, 1, 1), 1))
    assert min(s.corners()[:, 2].min() for s in body) >= SEAT_Z - 0.05


def test_staff_uniforms_tell_apart():
    base = {"kind": "person", "at": [0.5, 0.5], "rotation": 180}
    camera = Camera("c", 4.6, 1.6, height=2.2, pitch=15, yaw=90, fov=40, width=96)
    images = {
        role: _pixels(_hall().with_situation(FLOOR, [{**base, "role": role}]), camera)
        for role in ("gate_agent", "security", "cleaner", "office_worker", "waiter", "musician")
    }
    roles = sorted(images)
    for i, a in enumerate(roles):
        for b in roles[i + 1 :]:
            assert _differ(images[a], images[b]) >= 20, f"a {a} and a {b} look the same"


@pytest.mark.parametrize("kind", ["backpack", "handbag", "security_arch", "baggage_scanner"])
def test_public_place_props_show(kind):
    down = Camera("down", 4.6, 1.2, height=3.0, pitch=50, yaw=90, fov=50, width=96)
    empty = _pixels(_hall(), down)
    staged = _pixels(_hall().with_situation(FLOOR, [{"kind": kind, "at": [0.5, 0.5]}]), down)
    assert _differ(staged, empty) >= 40


def test_the_departures_screen_prints_its_flights_legibly():
    text = "DEPARTURES\nBA117 NEW YORK 14:05\nLH903 FRANKFURT 14:20"
    screen = {"kind": "departures_screen", "at": [0.5, 0.5], "text": text}
    views, drawn = plan_region(_hall(), FLOOR, [screen])
    staged = _hall().with_situation(FLOOR, drawn).situations[0]
    faces = text_faces(staged)
    assert [f.text for f in faces] == [text]
    assert best_reading(faces[0], [v.camera for v in views])  # turned or zoomed until it reads
