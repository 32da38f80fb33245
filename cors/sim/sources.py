"""Where the regions to render come from: plain files, as a :class:`RenderSet`.

The benchmark's environments become a render set in :mod:`cors.benchmark.renders` (the
simulator imports nothing from the benchmark). The file form is a floor plan plus a
situations file holding a catalogue (``situations:``, as in docs/floorplan-format.md) and
``scenarios:``, each ``{id, regions: {region_id: {rect, situation}}}``; catalogue and
scenarios may also come in two files.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from cors.errors import MapError, clip
from cors.maps.datafile import is_hashable
from cors.maps.files import read_data
from cors.maps.topological import MAX_COORD
from cors.sim.batch import RegionJob
from cors.sim.errors import SceneError

FILE_KEYS = ("env", "situations", "scenarios")
"""The keys of a situations file (docs/floorplan-format.md); any other is refused."""
SITUATION_KEYS = ("description", "critical", "props", "facts")
"""The keys of a catalogue entry (``description`` is read by a repaint, ``critical`` and
``facts`` by the benchmark); any other is refused."""


@dataclass(frozen=True)
class RenderSet:
    """A floor plan and the region jobs of its scenarios."""

    env_id: str
    floorplan: Mapping[str, Any]
    jobs: tuple[RegionJob, ...]
    catalogue: Mapping[str, tuple[Mapping[str, Any], ...]] = field(default_factory=dict)
    """Every situation's props, also those that no scenario uses."""
    descriptions: Mapping[str, str] = field(default_factory=dict)
    """Every situation's source description (catalogue text), where it has one."""

    def scenario_ids(self) -> list[str]:
        return list(dict.fromkeys(j.scenario_id for j in self.jobs))

    def only(self, scenario: str | None) -> RenderSet:
        """The regions of one scenario, named by its id (``supermarket-v2/s1``) or, when that
        names one scenario of the set, by its last part (``s1``)."""
        if scenario is None:
            return self
        ids = self.scenario_ids()
        if scenario not in ids:
            short = [i for i in ids if i.rsplit("/", 1)[-1] == scenario]
            if len(short) == 1:
                scenario = short[0]
        jobs = tuple(j for j in self.jobs if j.scenario_id == scenario)
        if not jobs:
            raise SceneError(
                f"no scenario {scenario!r}; scenarios: {', '.join(self.scenario_ids())}"
            )
        return RenderSet(self.env_id, self.floorplan, jobs, self.catalogue, self.descriptions)

    def whole_catalogue(self) -> RenderSet:
        """Every situation of the catalogue once, as scenario ``catalogue``: each in a region
        of a scenario that uses it, or else in a region sized for it (:mod:`cors.sim.staging`)."""
        from cors.sim.scene import Scene
        from cors.sim.staging import staging_rect

        home: dict[str, tuple[float, float, float, float]] = {}
        for job in self.jobs:
            home.setdefault(job.situation_id, job.rect)
        scene = None
        taken = list(dict.fromkeys(job.rect for job in self.jobs))
        jobs = []
        for sid, props in self.catalogue.items():
            rect = home.get(sid)
            if rect is None:
                scene = scene or Scene.from_floorplan(self.floorplan, source=self.env_id)
                rect = staging_rect(scene, props, taken, f"situation {clip(sid, 40)!r}")
            jobs.append(
                RegionJob("catalogue", sid, sid, rect, tuple(props), self.descriptions.get(sid, ""))
            )
        if not jobs:
            raise SceneError("the catalogue has no situations to stage")
        return RenderSet(
            self.env_id, self.floorplan, tuple(jobs), self.catalogue, self.descriptions
        )


def _scenario_id(spec: Any, i: int) -> str:
    """A scenario's ``id``, else ``s<number>`` (the benchmark's files number them), else its
    index."""
    if isinstance(spec, Mapping) and spec.get("id") is not None:
        return str(spec["id"])
    if isinstance(spec, Mapping) and spec.get("number") is not None:
        return f"s{spec['number']}"
    return f"s{i + 1}"


def from_files(floorplan: str | Path, situations: Sequence[str | Path]) -> RenderSet:
    """A floor-plan file and the files holding its situation catalogue and scenarios."""
    try:
        plan = read_data(floorplan)
        catalogue: dict[str, Any] = {}
        scenarios: list[Any] = []
        for path in situations:
            data = read_data(path)
            if not isinstance(data, Mapping):
                raise SceneError(f"{path}: must be a mapping with 'situations' and/or 'scenarios'")
            unknown = [clip(k, 40) for k in data if k not in FILE_KEYS]
            if unknown:
                raise SceneError(
                    f"{path}: unknown key(s) {', '.join(unknown)}; a situations file "
                    f"takes {', '.join(FILE_KEYS)}"
                )
            found, listed = data.get("situations") or {}, data.get("scenarios") or []
            if not isinstance(found, Mapping) or not isinstance(listed, list):
                raise SceneError(f"{path}: 'situations' must be a mapping and 'scenarios' a list")
            catalogue.update(found)
            scenarios.extend(listed)
    except MapError as exc:
        raise SceneError(str(exc)) from None
    if not isinstance(plan, Mapping):
        raise SceneError(f"{floorplan}: a floor plan must be a mapping")
    if not scenarios:
        raise SceneError("no scenarios: the situations file needs 'scenarios: [{id, regions}]'")
    jobs = []
    problems = []
    for i, sc in enumerate(scenarios):
        sid = _scenario_id(sc, i)
        regions = sc.get("regions") if isinstance(sc, Mapping) else None
        if not isinstance(regions, Mapping) or not regions:
            problems.append(f"scenario {sid!r}: needs regions: {{region_id: {{rect, situation}}}}")
            continue
        for rid, spec in regions.items():
            situation = (
                spec.get("situation", spec.get("situation_id"))
                if isinstance(spec, Mapping)
                else None
            )
            if not is_hashable(situation) or situation not in catalogue:
                problems.append(
                    f"scenario {clip(sid, 40)} region {clip(rid, 40)}: no situation "
                    f"{clip(situation, 80)} in the catalogue"
                )
                continue
            props = (
                catalogue[situation].get("props")
                if isinstance(catalogue[situation], Mapping)
                else None
            )
            rect = spec.get("rect") if isinstance(spec, Mapping) else None
            if not (
                isinstance(rect, list)
                and len(rect) == 4
                and all(
                    isinstance(v, (int, float)) and not isinstance(v, bool) and abs(v) <= MAX_COORD
                    for v in rect
                )
            ):
                problems.append(
                    f"scenario {clip(sid, 40)} region {clip(rid, 40)}: rect must be "
                    f"[x0, y0, x1, y1] in metres within ±{MAX_COORD:g}, got {clip(rect, 80)}"
                )
                continue
            jobs.append(
                RegionJob(
                    sid,
                    str(rid),
                    str(situation),
                    (float(rect[0]), float(rect[1]), float(rect[2]), float(rect[3])),
                    tuple(props or ()),
                    _description(catalogue[situation]),
                )
            )
    for sid, spec in catalogue.items():
        unknown = (
            [clip(k, 40) for k in spec if k not in SITUATION_KEYS]
            if isinstance(spec, Mapping)
            else []
        )
        if unknown:
            problems.append(
                f"situation {clip(sid, 40)}: unknown key(s) {', '.join(unknown)}; "
                f"a situation takes {', '.join(SITUATION_KEYS)}"
            )
    if problems:
        raise SceneError(problems)
    props_of = {
        str(sid): tuple(spec.get("props") or ()) if isinstance(spec, Mapping) else ()
        for sid, spec in catalogue.items()
    }
    descriptions = {str(sid): _description(spec) for sid, spec in catalogue.items()}
    return RenderSet(
        str(plan.get("id", Path(floorplan).stem)), plan, tuple(jobs), props_of, descriptions
    )


def _description(spec: Any) -> str:
    """A catalogue entry's ``description``, or "" (rendering needs none; a repaint does)."""
    value = spec.get("description") if isinstance(spec, Mapping) else None
    return value.strip() if isinstance(value, str) else ""
