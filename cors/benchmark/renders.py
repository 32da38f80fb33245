"""The benchmark's environments as the simulator's render sets
(:class:`cors.sim.sources.RenderSet`): every region of every scenario, with its situation's
props and description. Here, not in the simulator, so that the simulator imports nothing
from the benchmark."""

from __future__ import annotations

from pathlib import Path

from cors.benchmark.problems import load_problem_set
from cors.errors import CorsError
from cors.sim.batch import RegionJob
from cors.sim.errors import SceneError
from cors.sim.sources import RenderSet

BENCHMARK_ENVS = ("supermarket", "restaurant", "hospital")
"""The shipped environments, by the names ``cors render`` takes."""


def from_benchmark(
    name: str, *, version: str | None = None, data: str | Path | None = None
) -> RenderSet:
    """The regions of every scenario of a benchmark environment (``cors.benchmark``): of the
    shipped problem set (``version``, default the newest) or of a user's ``data`` folder."""
    try:
        problem_set = load_problem_set(version=version, data=data)
    except CorsError as exc:
        raise SceneError(str(exc)) from None
    envs = problem_set.environments
    key = name if name in envs else next((k for k in envs if k.split("-v")[0] == name), None)
    if key is None:
        raise SceneError(f"no environment {name!r}; environments: {', '.join(envs)}")
    env = envs[key]
    jobs = []
    for scenario in env.scenarios:
        for rid, region in scenario.regions.items():
            sid = region.situation_id
            if sid not in env.catalogue:
                raise SceneError(
                    f"scenario {scenario.id!r} region {rid!r}: "
                    f"no situation {sid!r} in the catalogue"
                )
            jobs.append(
                RegionJob(
                    str(scenario.id),
                    str(rid),
                    str(sid),
                    region.rect,  # a tuple already
                    tuple(env.catalogue[sid].props),
                    str(env.catalogue[sid].description),
                )
            )
    catalogue = {str(sid): tuple(s.props) for sid, s in env.catalogue.items()}
    descriptions = {str(sid): str(s.description) for sid, s in env.catalogue.items()}
    return RenderSet(
        str(env.floorplan.get("id", key)), env.floorplan, tuple(jobs), catalogue, descriptions
    )


__all__ = ["BENCHMARK_ENVS", "from_benchmark"]
