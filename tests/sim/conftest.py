"""Fixtures of the simulator tests: the small test shop (20 x 12 m, two shelves)."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from cors.sim import Scene

HERE = Path(__file__).parent
SHOP = HERE / "shop.yaml"
SITUATIONS = HERE / "situations.yaml"


@pytest.fixture(scope="session")
def shop_data() -> dict:
    return yaml.safe_load(SHOP.read_text("utf-8"))


@pytest.fixture(scope="session")
def shop(shop_data) -> Scene:
    return Scene.from_floorplan(shop_data)


@pytest.fixture(scope="session")
def catalogue() -> dict:
    return yaml.safe_load(SITUATIONS.read_text("utf-8"))["situations"]
