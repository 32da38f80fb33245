"""The problem set: environments, scenarios with their endpoint pairs, and the 1350 problems.

:func:`build_problem_set` reads the data files, chooses ten endpoint pairs per scenario
with a fixed seed among the pairs that meet every condition (:mod:`cors.benchmark.conditions`)
and returns a :class:`ProblemSet`; :meth:`ProblemSet.to_json` writes it canonically.
:func:`load_problem_set` reads the shipped JSON, rebuilds the set from the data files with
the stored pairs and fails if the two differ, so a stale file is never used silently.
"""

from __future__ import annotations

import json
import random
from collections import Counter
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from importlib import resources
from pathlib import Path
from typing import Any

from cors.benchmark.catalogue import Situation, load_catalogue
from cors.benchmark.conditions import PairResult, check_pair, shortest_length
from cors.benchmark.errors import BenchmarkError
from cors.benchmark.floorplan import load_floorplan
from cors.benchmark.scenarios import Instruction, Scenario, parse_scenarios
from cors.mapfile import map_from_data, read_data
from cors.maps import Place, TopologicalMap
from cors.planners.base import Problem
from cors.search import Route, search

PAIRS_PER_SCENARIO = 10


def data_dir() -> Path:
    """The directory of the shipped benchmark data."""
    return Path(str(resources.files("cors.benchmark").joinpath("data")))


def default_path() -> Path:
    """Where the built problem set ships: ``cors/benchmark/data/problems-v1.json``."""
    return data_dir() / "problems-v1.json"


@dataclass(frozen=True)
class Environment:
    """An environment: its map (no regions), floor plan, situation catalogue and scenarios."""

    id: str
    name: str
    map: TopologicalMap = field(repr=False)
    floorplan: dict[str, Any] = field(repr=False)
    catalogue: dict[str, Situation] = field(repr=False)
    scenarios: list[Scenario] = field(repr=False)


@dataclass(frozen=True)
class BenchProblem:
    """One problem: a scenario, an endpoint pair and one of the scenario's five instructions."""

    id: str
    env: str
    scenario: Scenario = field(repr=False)
    pair: int
    start: Place
    goal: Place
    level: str
    phrasing: int
    instruction: str
    reference_route: Route = field(repr=False)
    shortest_length: float
    texts: dict[str, str] = field(repr=False)

    def problem(self) -> Problem:
        """The problem as planners take it (map with regions, endpoints, instruction, truth)."""
        scn = self.scenario
        return Problem(
            scn.map,
            self.start,
            self.goal,
            self.instruction,
            dict(self.texts),
            scn.reference,
            dict(scn.rationale),
            self.id,
        )


@dataclass(frozen=True)
class ProblemSet:
    """The benchmark's problems, in a fixed order: environment, scenario, pair, instruction."""

    version: str
    seed: int
    environments: dict[str, Environment]
    problems: list[BenchProblem]

    def pairs(self) -> list[list[BenchProblem]]:
        """The five instruction variants of each (scenario, pair), in order."""
        groups: dict[tuple[str, int], list[BenchProblem]] = {}
        for p in self.problems:
            groups.setdefault((p.scenario.id, p.pair), []).append(p)
        return list(groups.values())

    def to_json(self) -> str:
        """The set as canonical JSON: same inputs, byte-identical text."""
        return json.dumps(_to_data(self), sort_keys=True, indent=1, ensure_ascii=False) + "\n"


# -- reading the data files ----------------------------------------------------------------


def _manifest(root: Path) -> dict[str, Any]:
    data = read_data(root / "benchmark.yaml")
    if not (
        isinstance(data, Mapping)
        and isinstance(data.get("version"), str)
        and isinstance(data.get("seed"), int)
        and isinstance(data.get("environments"), list)
    ):
        raise BenchmarkError(f"{root / 'benchmark.yaml'}: needs version, seed and environments")
    return dict(data)


def load_environment(name: str, root: Path | None = None) -> Environment:
    """An environment from ``<root>/<name>/`` (floor plan, catalogue, scenarios), without pairs."""
    folder = (root or data_dir()) / name
    fp_path = folder / "floorplan.yaml"
    fp = load_floorplan(fp_path)
    env_id = fp["id"]
    tmap = map_from_data(fp["map"], source=str(fp_path))
    catalogue = load_catalogue(folder / "situations.yaml", env_id)
    sc_path = folder / "scenarios.yaml"
    scenarios = parse_scenarios(read_data(sc_path), env_id, name, tmap, catalogue, str(sc_path))
    return Environment(env_id, name, tmap, fp, catalogue, scenarios)


def _load_all(root: Path | None) -> tuple[dict[str, Any], dict[str, Environment]]:
    root = root or data_dir()
    manifest = _manifest(root)
    envs = {name: load_environment(name, root) for name in manifest["environments"]}
    return manifest, envs


# -- choosing pairs ------------------------------------------------------------------------


def _groups(scenarios: list[Scenario]) -> list[list[Scenario]]:
    """Scenarios grouped by shared endpoint pairs (``pairs_with``), each led by its first."""
    by_number = {s.number: s for s in scenarios}
    root: dict[int, int] = {}
    for s in scenarios:
        n = s.number
        while by_number[n].pairs_with is not None:
            n = by_number[n].pairs_with  # type: ignore[assignment]
        root[s.number] = n
    groups: dict[int, list[Scenario]] = {}
    for s in scenarios:
        groups.setdefault(root[s.number], []).append(s)
    return list(groups.values())


def choose_pairs(
    group: list[Scenario], places: list[Place], seed: int
) -> list[tuple[Place, Place]]:
    """Ten endpoint pairs meeting every condition of every scenario in ``group``.

    All ordered pairs are shuffled with a generator seeded by ``seed`` and the group's first
    scenario id, then taken in that order while they pass; a pair whose reverse was taken
    is skipped. Raises :class:`BenchmarkError` naming the scenario and the conditions that
    failed most often when fewer than ten pairs pass.
    """
    lead = group[0]
    candidates = [
        (s, g) for s in sorted(places, key=str) for g in sorted(places, key=str) if s != g
    ]
    random.Random(f"{seed}/{lead.id}").shuffle(candidates)
    chosen: list[tuple[Place, Place]] = []
    taken: set[frozenset] = set()
    why: Counter[str] = Counter()
    for s, g in candidates:
        if frozenset((s, g)) in taken:
            continue
        ok = True
        for scn in group:
            result = check_pair(scn, s, g, quick=True)
            if result.problems:
                why.update(f"s{scn.number}: {p}" for p in result.problems)
                ok = False
                break
        if ok:
            chosen.append((s, g))
            taken.add(frozenset((s, g)))
            if len(chosen) == PAIRS_PER_SCENARIO:
                return chosen
    names = ", ".join(s.id for s in group)
    common = "; ".join(f"{p} ({n}×)" for p, n in why.most_common(4))
    raise BenchmarkError(
        f"{names}: only {len(chosen)} of {len(candidates)} endpoint pairs meet every condition, "
        f"{PAIRS_PER_SCENARIO} are needed; most common failures: {common}"
    )


# -- assembling ----------------------------------------------------------------------------


def _assemble(
    version: str,
    seed: int,
    envs: dict[str, Environment],
    pairs: Mapping[str, list[tuple[Place, Place]]],
    *,
    check: bool = True,
) -> ProblemSet:
    """The problem set for the given pairs; with ``check``, every condition of every pair is verified."""
    problems: list[BenchProblem] = []
    out_envs: dict[str, Environment] = {}
    for name, env in envs.items():
        scenarios = []
        for scn in env.scenarios:
            scn = replace(scn, pairs=list(pairs[scn.id]))
            scenarios.append(scn)
            if len({frozenset(p) for p in scn.pairs}) != PAIRS_PER_SCENARIO:
                raise BenchmarkError(
                    f"{scn.id}: needs {PAIRS_PER_SCENARIO} distinct endpoint pairs, got "
                    f"{len(scn.pairs)}; run 'cors bench build'"
                )
            for i, (s, g) in enumerate(scn.pairs):
                unknown = [q for q in (s, g) if not scn.map.has_place(q)]
                if unknown:
                    raise BenchmarkError(
                        f"{scn.id} pair p{i:02d}: {unknown[0]!r} is not a place of the map"
                    )
                if check:
                    result = check_pair(scn, s, g)
                else:
                    result = PairResult(
                        s,
                        g,
                        search(scn.map, s, g, scn.reference),
                        shortest_length(scn.map, s, g).length,
                        (),
                    )
                if result.problems:
                    raise BenchmarkError(
                        f"{scn.id} pair p{i:02d} ({s} → {g}): " + "; ".join(result.problems)
                    )
                names = {"start": scn.map.name(s) or str(s), "goal": scn.map.name(g) or str(g)}
                for ins in scn.instructions:
                    problems.append(
                        BenchProblem(
                            id=f"{scn.id}/p{i:02d}/{ins.key}",
                            env=name,
                            scenario=scn,
                            pair=i,
                            start=s,
                            goal=g,
                            level=ins.level,
                            phrasing=ins.phrasing,
                            instruction=ins.render(names),
                            reference_route=result.reference_route,  # type: ignore[arg-type]
                            shortest_length=result.shortest_length,
                            texts=dict(scn.texts),
                        )
                    )
        out_envs[name] = replace(env, scenarios=scenarios)
    return ProblemSet(version, seed, out_envs, problems)


def build_problem_set(root: str | Path | None = None) -> ProblemSet:
    """Build the problem set from the data files, checking every condition of every pair."""
    manifest, envs = _load_all(Path(root) if root else None)
    pairs: dict[str, list[tuple[Place, Place]]] = {}
    for env in envs.values():
        for group in _groups(env.scenarios):
            chosen = choose_pairs(group, env.map.places, manifest["seed"])
            for scn in group:
                pairs[scn.id] = chosen
    return _assemble(manifest["version"], manifest["seed"], envs, pairs)


def load_problem_set(path: str | Path | None = None, *, check: bool = False) -> ProblemSet:
    """Read a built problem set (default: the shipped one) and rebuild it from the data files.

    The pairs come from the file; everything else from the data files. Raises
    :class:`BenchmarkError` if the file does not match the data (run ``cors bench build``).
    ``check`` re-verifies every condition of every pair first (slower; names the failing
    scenario and pair).
    """
    path = Path(path) if path else default_path()
    try:
        text = path.read_text("utf-8")
        data = json.loads(text)
    except FileNotFoundError:
        raise BenchmarkError(f"{path}: no such file; run 'cors bench build' to create it") from None
    except (OSError, ValueError) as exc:
        raise BenchmarkError(f"{path}: cannot read the problem set ({exc})") from None
    return _from_text(text, data, str(path), check)


def _from_text(text: str, data: Any, source: str, check: bool) -> ProblemSet:
    manifest, envs = _load_all(None)
    try:
        pairs = {
            scn["id"]: [tuple(p) for p in scn["pairs"]]
            for env in data["environments"].values()
            for scn in env["scenarios"]
        }
    except (KeyError, TypeError, AttributeError):
        raise BenchmarkError(
            f"{source}: not a problem set file (no environments with scenarios and pairs)"
        ) from None
    missing = [s.id for e in envs.values() for s in e.scenarios if s.id not in pairs]
    if missing:
        raise BenchmarkError(
            f"{source}: no pairs for scenario {missing[0]}; run 'cors bench build'"
        )
    # The conditions were checked when the file was built; comparing the rebuilt text with the
    # file catches any change to the data since, at a fraction of the cost of rechecking.
    pairs = {k: [(str(s), str(g)) for s, g in v] for k, v in pairs.items()}
    built = _assemble(manifest["version"], manifest["seed"], envs, pairs, check=check)
    if built.to_json() != text:
        raise BenchmarkError(
            f"{source}: the problem set does not match the data files it was built from; "
            "run 'cors bench build' to rebuild it"
        )
    return built


# -- JSON ----------------------------------------------------------------------------------


def _r(x: float) -> float:
    return round(float(x), 6)


def _route(route: Route) -> dict[str, Any]:
    # No places: among routes of equal cost (equal length and length inside each region,
    # since reference rankings tie no regions) which one a search returns is its own
    # tie-breaking; the file records what every correct search agrees on.
    return {
        "length": _r(route.length),
        "inside": {r: _r(m) for r, m in sorted(route.inside.items())},
    }


def _to_data(ps: ProblemSet) -> dict[str, Any]:
    envs = {}
    for name, env in ps.environments.items():
        envs[name] = {
            "id": env.id,
            "name": env.floorplan["name"],
            "places": len(env.map.places),
            "edges": env.map.graph.number_of_edges(),
            "scenarios": [
                {
                    "id": s.id,
                    "number": s.number,
                    "type": s.type,
                    "condition": s.condition,
                    "regions": {
                        r.id: {
                            "rect": [_r(c) for c in r.rect],
                            "situation": r.situation_id,
                            "text": s.texts[r.id],
                        }
                        for r in s.regions.values()
                    },
                    "blocked": [list(e) for e in s.blocked],
                    "reference": str(s.reference),
                    "rationale": s.rationale,
                    "critical": sorted(s.critical),
                    "detour_right": s.detour_right,
                    "cross": sorted(s.cross),
                    "instructions": [
                        {"level": i.level, "phrasing": i.phrasing, "text": i.text}
                        for i in s.instructions
                    ],
                    "pairs": [list(p) for p in s.pairs],
                }
                for s in env.scenarios
            ],
        }
    problems = [
        {
            "id": p.id,
            "env": p.env,
            "scenario": p.scenario.id,
            "pair": p.pair,
            "start": p.start,
            "goal": p.goal,
            "level": p.level,
            "phrasing": p.phrasing,
            "instruction": p.instruction,
            "reference_route": _route(p.reference_route),
            "shortest_length": _r(p.shortest_length),
        }
        for p in ps.problems
    ]
    return {"version": ps.version, "seed": ps.seed, "environments": envs, "problems": problems}


__all__ = [
    "BenchProblem",
    "Environment",
    "Instruction",
    "ProblemSet",
    "build_problem_set",
    "default_path",
    "load_environment",
    "load_problem_set",
]
