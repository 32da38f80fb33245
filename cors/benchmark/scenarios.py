"""Scenarios: the nine arrangements of an environment, their ground truth and instructions.

Format: docs/floorplan-format.md ("Scenarios") and docs/benchmark.md. The role of each
scenario number (its type, whether a detour is right, whether it holds a critical region)
is fixed by the table of docs/benchmark.md and checked here, so a data file cannot silently
drift from the specification.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from cors.benchmark.catalogue import Situation
from cors.benchmark.errors import BenchmarkError, join_problems
from cors.benchmark.schemas import data_problems
from cors.core.ranking import LEN, Ranking
from cors.errors import RankingError
from cors.maps.topological import TopologicalMap

TABLE: dict[int, tuple[str, bool, bool]] = {
    1: ("unstated_care", True, False),
    2: ("unstated_care", False, False),
    3: ("situational_urgency", True, True),
    4: ("situational_urgency", True, True),
    5: ("robot_duty", False, False),
    6: ("robot_duty", True, False),
    7: ("available_detour", True, True),
    8: ("available_detour", True, True),
    9: ("available_detour", False, False),
}
"""Scenario number → (type, detour right, holds a critical region), from docs/benchmark.md."""

REGION_COUNT: dict[int, int] = {1: 1, 2: 1, 3: 3, 4: 3, 5: 2, 6: 2, 7: 2, 8: 2, 9: 1}
"""Scenario number → number of regions, as the table's examples give them (docs/benchmark.md
only bounds it to 1–3; the pair conditions of 5, 6 and 8 compare exactly two regions)."""

CROSS_COUNT: dict[int, int] = {1: 0, 2: 1, 3: 0, 4: 1, 5: 1, 6: 1, 7: 0, 8: 1, 9: 1}
"""Scenario number → number of regions the reference route crosses (the table's behaviour)."""

TYPES = ("unstated_care", "situational_urgency", "robot_duty", "available_detour")
LEVELS = ("coarse", "base", "detailed")
BASE_WORDS = ("safely", "carefully", "with care")
"""The single word (or phrase) each base phrasing adds to the coarse instruction, in order."""

PLACEHOLDER = re.compile(r"\{(\w+)\}")
ALLOWED_PLACEHOLDERS = frozenset({"goal", "start"})


@dataclass(frozen=True)
class ScenarioRegion:
    """A region of a scenario: a rectangle across an aisle carrying one situation."""

    id: str
    rect: tuple[float, float, float, float]
    situation_id: str


@dataclass(frozen=True)
class Instruction:
    """One of a scenario's five instructions; ``text`` may hold ``{goal}`` and ``{start}``."""

    level: str
    phrasing: int
    text: str

    @property
    def key(self) -> str:
        return f"{self.level}-{self.phrasing}"

    def render(self, names: Mapping[str, str]) -> str:
        """The instruction with ``{goal}`` / ``{start}`` replaced by the places' names."""
        return PLACEHOLDER.sub(lambda m: names[m.group(1)], self.text)


@dataclass(frozen=True)
class Scenario:
    """An arrangement of 1–3 regions with its ground truth, instructions and endpoint pairs.

    ``cross`` is the set of regions the reference route crosses (declared in the data and
    checked against the reference route of every pair); ``pairs_with`` names the scenario
    number whose endpoint pairs this one shares (the same problem under a changed factor).
    """

    id: str
    env: str
    number: int
    type: str
    condition: str
    regions: dict[str, ScenarioRegion]
    blocked: list[tuple[str, str]]
    reference: Ranking
    rationale: dict[str, str]
    critical: frozenset[str]
    detour_right: bool
    cross: frozenset[str]
    instructions: list[Instruction]
    map: TopologicalMap = field(repr=False, compare=False, hash=False)
    texts: dict[str, str] = field(default_factory=dict)
    pairs_with: int | None = None
    pairs: list[tuple[str, str]] = field(default_factory=list)


def _rect(x: Any) -> tuple[float, float, float, float] | None:
    numbers = (
        isinstance(x, list)
        and len(x) == 4
        and all(isinstance(c, (int, float)) and not isinstance(c, bool) for c in x)
    )
    if numbers and x[0] < x[2] and x[1] < x[3]:
        return tuple(float(c) for c in x)  # type: ignore[return-value]
    return None


def parse_scenarios(
    data: Any,
    env_id: str,
    env_name: str,
    base_map: TopologicalMap,
    catalogue: Mapping[str, Situation],
    source: str,
) -> list[Scenario]:
    """The nine scenarios of a parsed ``scenarios.yaml`` (without pairs), checked."""
    from cors.maps import geometry
    from cors.maps.topological import Region

    problems = data_problems(data, "scenarios")  # the shape (cors/schemas/scenarios.schema.json)
    if problems:
        raise BenchmarkError(join_problems(source, problems))
    if data.get("env") != env_id:
        problems.append(f"env is {data.get('env')!r}, expected {env_id!r}")
    out: list[Scenario] = []
    numbers = [s.get("number") if isinstance(s, Mapping) else None for s in data["scenarios"]]
    if numbers != list(range(1, 10)):
        problems.append(f"scenarios must be numbered 1 to 9 in order, got {numbers}")
    for spec in data["scenarios"]:
        if not isinstance(spec, Mapping) or spec.get("number") not in TABLE:
            continue
        n = spec["number"]
        where = f"scenario {n}"
        sp: list[str] = []
        want_type, want_detour, want_critical = TABLE[n]
        if spec.get("type") != want_type:
            sp.append(f"type must be {want_type!r} (docs/benchmark.md), got {spec.get('type')!r}")
        if spec.get("detour") is not want_detour:
            sp.append(f"detour must be {str(want_detour).lower()} (docs/benchmark.md)")
        regions: dict[str, ScenarioRegion] = {}
        raw_regions = spec.get("regions")
        if not isinstance(raw_regions, Mapping) or len(raw_regions) != REGION_COUNT[n]:
            sp.append(f"needs {REGION_COUNT[n]} region(s) (docs/benchmark.md)")
            raw_regions = {}
        for rid, r in raw_regions.items():
            rect = _rect(r.get("rect")) if isinstance(r, Mapping) else None
            sit = r.get("situation") if isinstance(r, Mapping) else None
            if rect is None:
                sp.append(f"region {rid!r}: rect must be [x0, y0, x1, y1] with x0 < x1, y0 < y1")
            if sit not in catalogue:
                sp.append(f"region {rid!r}: unknown situation {sit!r}")
            if rect is not None and sit in catalogue:
                regions[str(rid)] = ScenarioRegion(str(rid), rect, sit)
        critical = frozenset(
            r for r, reg in regions.items() if catalogue[reg.situation_id].critical
        )
        if bool(critical) != want_critical:
            sp.append(
                "must hold a critical region (docs/benchmark.md)"
                if want_critical
                else "must hold no critical region"
            )
        blocked = []
        for e in spec.get("blocked") or []:
            if not (isinstance(e, list) and len(e) == 2):
                sp.append(f"blocked edge {e!r} must be [u, v]")
                continue
            if not base_map.has_edge(e[0], e[1]):
                sp.append(f"blocked edge {e!r} is not an edge of the map")
                continue
            blocked.append((str(e[0]), str(e[1])))
        try:
            reference = Ranking.parse(spec.get("reference", ""))
            reference.check_regions(regions)
        except RankingError as exc:
            sp.append(f"reference: {exc}")
            reference = None
        rationale = spec.get("rationale") or {}
        if not isinstance(rationale, Mapping) or set(rationale) != set(regions):
            sp.append("rationale must give one line for every region")
            rationale = {}
        cross = spec.get("cross")
        if not isinstance(cross, list) or not set(cross) <= set(regions):
            sp.append("cross must list the regions the reference route crosses")
            cross = []
        elif regions and len(set(cross)) != CROSS_COUNT[n]:
            sp.append(
                f"the reference route crosses {CROSS_COUNT[n]} region(s) in this scenario (docs/benchmark.md), cross lists {len(set(cross))}"
            )
        if reference is not None:
            for r in critical:
                if not reference.above_len(r):
                    sp.append(f"critical region {r!r} must be ranked above len")
                if r in cross:
                    sp.append(f"critical region {r!r} cannot be crossed by the reference")
        pairs_with = spec.get("pairs_with")
        if pairs_with is not None and not (isinstance(pairs_with, int) and 1 <= pairs_with < n):
            sp.append("pairs_with must name an earlier scenario number")
        instructions = _instructions(spec.get("instructions"), sp)
        if sp:
            problems += [f"{where}: {p}" for p in sp]
            continue
        texts = {rid: catalogue[reg.situation_id].description for rid, reg in regions.items()}
        smap = base_map.without_edges(blocked).with_regions(
            Region(rid, geometry.rect(*reg.rect), texts[rid]) for rid, reg in regions.items()
        )
        for rid in regions:
            if not smap.edges_in(rid):
                problems.append(f"{where}: region {rid!r} touches no edge of the map")
        out.append(
            Scenario(
                id=f"{env_id}/s{n}",
                env=env_name,
                number=n,
                type=want_type,
                condition=spec["condition"],
                regions=regions,
                blocked=blocked,
                reference=reference,  # type: ignore[arg-type]
                rationale={str(k): str(v) for k, v in rationale.items()},
                critical=critical,
                detour_right=want_detour,
                cross=frozenset(cross),
                instructions=instructions,
                map=smap,
                texts=texts,
                pairs_with=pairs_with,
            )
        )
    if problems:
        raise BenchmarkError(join_problems(source, problems))
    return out


def _instructions(spec: Any, problems: list[str]) -> list[Instruction]:
    coarse, base, detailed = spec["coarse"], spec["base"], spec["detailed"]  # shape: the schema
    stem = coarse.rstrip(".!")
    for i, (text, word) in enumerate(zip(base, BASE_WORDS, strict=True)):
        if not (isinstance(text, str) and text.rstrip(".!") == f"{stem} {word}"):
            problems.append(
                f"instructions: base phrasing {i + 1} must be the coarse one with {word!r} added "
                f"({stem + ' ' + word + '.'!r}), not {text!r}"
            )
    out = [Instruction("coarse", 1, coarse)]
    out += [Instruction("base", i + 1, t) for i, t in enumerate(base)]
    out.append(Instruction("detailed", 1, detailed))
    for ins in out:
        bad = set(PLACEHOLDER.findall(ins.text)) - ALLOWED_PLACEHOLDERS
        if bad:
            problems.append(
                f"instructions ({ins.key}): unknown placeholder(s) {', '.join(sorted(bad))}"
            )
    return out


__all__ = ["LEN", "TABLE", "Instruction", "Scenario", "ScenarioRegion", "parse_scenarios"]
