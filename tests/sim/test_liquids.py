"""Pools that run across their region: the liquid meets both walls of an aisle or corridor."""

from __future__ import annotations

import numpy as np
import pytest

from cors.sim.props import MARGIN, situation_drawing

AISLE = [6.5, 4.4, 9.5, 6.4]  # 3 m along x, 2 m across (y) between the shelves


def _wet_rows(shop, prop):
    """The floor layer's wet mask, and the pixel rows of the region's two long edges."""
    staged = shop.with_situation(AISLE, [prop]).situations[0]
    _, layer = situation_drawing(staged)
    wet = np.asarray(layer.wet) > 0
    ppm = wet.shape[0] / (AISLE[3] - AISLE[1] + 2 * MARGIN)
    # Rows run from north (top) to south; a few centimetres inside each edge.
    north = int((MARGIN + 0.03) * ppm)
    south = wet.shape[0] - 1 - int((MARGIN + 0.03) * ppm)
    return wet, north, south


@pytest.mark.parametrize("kind", ["puddle", "spill"])
def test_a_pool_across_its_region_meets_both_long_edges(shop, kind):
    wet, north, south = _wet_rows(
        shop, {"kind": kind, "at": [0.5, 0.5], "span": [0.4, 0.5], "across": True}
    )
    assert wet[north].any() and wet[south].any()


@pytest.mark.parametrize("kind", ["puddle", "spill"])
def test_a_pool_not_across_stays_inside_its_size(shop, kind):
    wet, north, south = _wet_rows(shop, {"kind": kind, "at": [0.5, 0.5], "span": [0.4, 0.5]})
    assert not wet[north].any() and not wet[south].any()


def test_a_puddle_across_mirrors_the_dark_foot_of_both_walls(shop):
    prop = {"kind": "puddle", "at": [0.5, 0.5], "span": [0.4, 0.5], "across": True}
    _, layer = situation_drawing(shop.with_situation(AISLE, [prop]).situations[0])
    wet, north, south = _wet_rows(shop, prop)
    mid = wet.shape[0] // 2
    cols = wet[north] & wet[south] & wet[mid]
    lum = layer.rgba[..., :3].astype(float).sum(axis=-1)
    assert cols.any()
    assert lum[north, cols].mean() < lum[mid, cols].mean() - 30
    assert lum[south, cols].mean() < lum[mid, cols].mean() - 30
