"""Hand-made records for the metric, bootstrap and report tests, and error records as the
runner writes them."""

from __future__ import annotations

from typing import Any

from cors.benchmark.record import Outcome, Pairs, Record, Reference, Trace
from cors.planners.base import Status


def record(
    planner: str = "uniform",
    env: str = "shop",
    *,
    bm: bool = True,
    cv: bool | None = None,
    oc: bool | None = None,
    scenario: str = "shop-v1/s1",
    pair: int = 0,
    id: str | None = None,
    pairs: tuple[int, int] | None = None,
    **fields: Any,
) -> Record:
    """A result record of ``planner`` with the outcome flags given; every other field a
    plausible value (a route of two places crossing nothing)."""
    base: dict[str, Any] = {
        "id": id or f"{scenario}/p{pair:02d}",
        "planner": planner,
        "benchmark": "fake-v1",
        "env": env,
        "scenario": scenario,
        "pair": pair,
        "start": "a",
        "goal": "b",
        "status": Status.OK,
        "scenario_number": 1,
        "type": "unstated_care",
        "condition": "worth_detour",
        "level": None,
        "phrasing": None,
        "route": ("a", "b"),
        "length": 1.0,
        "inside": {},
        "crossed": (),
        "detour": False,
        "reference": Reference((), False, 1.0, "len"),
        "shortest_length": 1.0,
        "critical": (),
        "detour_right": False,
        "outcome": Outcome(bm, cv, oc),
        "trace": Trace(),
        "seconds": 0.0,
        "wall_seconds": 0.0,
        "pairs": None if pairs is None else Pairs(*pairs),
    }
    return Record(**{**base, **fields})


def error_line(result: dict[str, Any], reason: str = "HTTP 500 after 5 attempts") -> dict[str, Any]:
    """The stored error record the runner writes for the problem of the stored ``result``."""
    keep = (
        "record_version",
        "id",
        "planner",
        "benchmark",
        "env",
        "scenario",
        "pair",
        "start",
        "goal",
        "describer",
    )
    return {
        **{k: result[k] for k in keep},
        "status": "error",
        "error": reason,
        "model": None,
        "prompt_version": None,
        "wall_seconds": 0.5,
    }
