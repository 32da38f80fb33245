"""A miniature problem set with the benchmark's API, built from the example maps, for fast
runner and metric tests that do not depend on the shipped environments."""

from __future__ import annotations

from dataclasses import dataclass, field

from cors import Problem, Ranking, TopologicalMap, load_map, search
from tests.conftest import EXAMPLES


@dataclass(frozen=True)
class FakeScenario:
    id: str
    env: str
    number: int
    type: str
    condition: str
    reference: Ranking
    critical: frozenset[str]
    detour_right: bool
    map: TopologicalMap
    rationale: dict = field(default_factory=dict)


@dataclass(frozen=True)
class FakeProblem:
    id: str
    env: str
    scenario: FakeScenario
    pair: int
    start: str
    goal: str
    level: str
    phrasing: int
    instruction: str

    @property
    def texts(self):
        return {r: reg.text for r, reg in self.scenario.map.regions.items()}

    @property
    def reference_route(self):
        return search(self.scenario.map, self.start, self.goal, self.scenario.reference)

    @property
    def shortest_length(self):
        return search(self.scenario.map, self.start, self.goal).length

    def problem(self):
        return Problem(
            self.scenario.map,
            self.start,
            self.goal,
            self.instruction,
            self.texts,
            self.scenario.reference,
            self.scenario.rationale,
            self.id,
        )


LEVELS = [("coarse", 1), ("base", 1), ("base", 2), ("base", 3), ("detailed", 1)]


class FakeProblemSet:
    version = "fake-v1"

    def __init__(self):
        corridor = load_map(EXAMPLES / "corridor.yaml")
        forced = load_map(EXAMPLES / "forced.yaml")
        scenarios = [
            (
                "shop",
                FakeScenario(
                    "shop-v1/s1",
                    "shop",
                    1,
                    "unstated_care",
                    "worth_detour",
                    Ranking.parse("wet > len > sticker"),
                    frozenset(),
                    True,
                    corridor,
                ),
                [("entrance", "backroom"), ("aisle", "front_left")],
            ),
            (
                "shop",
                FakeScenario(
                    "shop-v1/s2",
                    "shop",
                    2,
                    "unstated_care",
                    "worth_none",
                    Ranking.parse("len > wet = sticker"),
                    frozenset(),
                    False,
                    corridor,
                ),
                [("entrance", "backroom")],
            ),
            (
                "ward",
                FakeScenario(
                    "ward-v1/s8",
                    "ward",
                    8,
                    "available_detour",
                    "no_route_around",
                    Ranking.parse("ladder > wet > len"),
                    frozenset({"ladder"}),
                    True,
                    forced,
                ),
                [("dock", "ward")],
            ),
        ]
        self.environments = {"shop": object(), "ward": object()}
        self.problems = []
        for env, sc, pairs in scenarios:
            for k, (s, g) in enumerate(pairs):
                for level, phrasing in LEVELS:
                    pid = f"{sc.id}/p{k:02d}/{level}-{phrasing}"
                    self.problems.append(
                        FakeProblem(pid, env, sc, k, s, g, level, phrasing, f"go ({level})")
                    )

    def pairs(self):
        groups: dict[str, list] = {}
        for p in self.problems:
            groups.setdefault(p.id.rsplit("/", 1)[0], []).append(p)
        return list(groups.values())
