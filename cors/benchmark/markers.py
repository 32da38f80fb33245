"""The start and goal markers every plot and figure draws: start ▲, goal ★ (as in the paper).

The viewer draws the same shapes in SVG; legends show the marker beside the word."""

from __future__ import annotations

from typing import Any

START: dict[str, Any] = {"marker": "^", "color": "black", "linestyle": "none"}
"""matplotlib style of the start: a filled triangle (▲)."""
GOAL: dict[str, Any] = {"marker": "*", "color": "black", "linestyle": "none"}
"""matplotlib style of the goal: a star (★)."""
START_LABEL = "start"
GOAL_LABEL = "goal"
