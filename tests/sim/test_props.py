"""Prop details that the image tests do not pin down: clothes, extents, import seams."""

from __future__ import annotations

import subprocess
import sys

from cors.sim.people import _person_colors
from cors.sim.props import prop_points


def test_people_of_one_situation_wear_different_clothes(shop):
    queue = [{"kind": "person", "at": [0.5, 0.1 + 0.2 * k], "role": "customer"} for k in range(5)]
    staged = shop.with_situation([7, 4.4, 9, 6.4], queue)
    shirts = [_person_colors(p, "customer")[0] for p in staged.situations[0].props]
    assert len(set(shirts)) == 5


def test_prop_points_give_tall_props_their_height(shop):
    staged = shop.with_situation(
        [7, 4.4, 9, 6.4],
        [{"kind": "worker_on_ladder", "at": [0.5, 0.5]}, {"kind": "puddle", "at": [0.2, 0.2]}],
    )
    tops, corners = prop_points(staged.situations[0])
    assert len(tops) == 1 and tops[0][2] > 2.5  # the worker's hard hat, not the puddle
    assert corners.shape[1] == 3 and len(corners) == 8 + 4


def test_the_simulator_does_not_import_the_benchmark():
    code = (
        "import sys, cors.sim, cors.cli.render, cors.sim.sources, cors.sim.batch; "
        "sys.exit('cors.benchmark' in sys.modules)"
    )
    assert subprocess.run([sys.executable, "-c", code], check=False).returncode == 0
