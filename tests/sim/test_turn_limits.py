"""A text prop is turned until its text reads, but a fallen box only a little: its open end
points at what spilled out of it."""

from __future__ import annotations

import math

from cors.kinds import PROPS
from cors.sim import Camera
from cors.sim.legibility import turn_to_read
from cors.sim.textures import TextFace


def _faces_of(prop, i):
    """One flat text on the prop, its baseline along the prop's rotation."""
    r = math.radians(float(prop.get("rotation", 0)))
    return [
        TextFace(
            "CORROSIVE",
            (0.0, 0.0, 0.3),
            (math.cos(r), math.sin(r), 0.0),
            (-math.sin(r), math.cos(r), 0.0),
            0.06,
            i,
        )
    ]


CAMERA = Camera("c", 0.0, -2.5, height=3.0, pitch=50, yaw=90, fov=60)


def test_an_upside_down_sign_turns_round_but_a_fallen_box_keeps_its_side():
    sign = turn_to_read([{"kind": "floor_sign", "rotation": 180}], _faces_of, [CAMERA])[0]
    box = turn_to_read([{"kind": "fallen_box", "rotation": 180}], _faces_of, [CAMERA])[0]
    assert abs(((sign["rotation"] - 180) + 180) % 360 - 180) > PROPS["fallen_box"].max_turn
    assert abs(((box["rotation"] - 180) + 180) % 360 - 180) <= PROPS["fallen_box"].max_turn


def test_a_fallen_box_within_reach_of_a_reading_is_still_turned_to_it():
    box = turn_to_read([{"kind": "fallen_box", "rotation": 0}], _faces_of, [CAMERA])[0]
    sign = turn_to_read([{"kind": "floor_sign", "rotation": 0}], _faces_of, [CAMERA])[0]
    assert box["rotation"] == sign["rotation"] != 0
