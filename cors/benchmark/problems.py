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
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, replace
from importlib import resources
from pathlib import Path
from typing import Any

from cors.benchmark.catalogue import Situation, parse_catalogue
from cors.benchmark.conditions import (
    RHO_BAND_SHARE,
    RHO_SCENARIO_SHARE,
    RHO_SETS,
    PairResult,
    check_pair,
    rho,
    rho_band,
    rho_range,
    rho_set,
    shortest_length,
    spread_problems,
)
from cors.benchmark.errors import BenchmarkError
from cors.benchmark.floorplan import load_floorplan
from cors.benchmark.scenarios import Instruction, Scenario, parse_scenarios
from cors.core.search import Route, search
from cors.errors import clip_text
from cors.maps.datafile import MAX_FILE_BYTES
from cors.maps.files import map_from_data, read_data
from cors.maps.topological import Place, TopologicalMap
from cors.planners.base import Problem

PAIRS_PER_SCENARIO = 10


RULES = ("v1", "v2")
"""The benchmark versions whose rules a data folder can be built under (its manifest's
``version``): v1 checks the scenario conditions, v2 adds the spread of ρ
(:mod:`cors.benchmark.conditions`)."""

DEFAULT_VERSION = "v2"
"""The shipped version the commands use when ``--benchmark`` is not given."""

MANIFEST = "benchmark.yaml"


def data_dir() -> Path:
    """The directory of the shipped benchmark data."""
    return Path(str(resources.files("cors.benchmark").joinpath("data")))


@dataclass(frozen=True)
class Manifest:
    """A benchmark version of a data folder: what ``benchmark[-VERSION].yaml`` says.

    ``version`` names the rules (v1 or v2); ``label`` is what records and the problem file
    carry: the version itself for the shipped data, ``VERSION+NAME`` for any other folder
    (``name`` from the manifest, else the folder's name), so a run on a user's environments
    is never mistaken for one on the shipped benchmark.
    """

    path: Path
    root: Path
    version: str
    label: str
    seed: int
    environments: list[str]
    floorplan: str
    scenarios: str
    problems: Path


def _is_shipped(root: Path) -> bool:
    return root.resolve() == data_dir().resolve()


def _manifest_files(root: Path) -> list[Path]:
    return sorted(p for p in root.glob("benchmark*.yaml") if p.is_file())


def _read_manifest(path: Path) -> Manifest:
    root = path.parent
    if not path.is_file():
        raise BenchmarkError(f"{path}: no such file; a data folder needs a {MANIFEST}")
    data = read_data(path)
    files = data.get("files", {}) if isinstance(data, Mapping) else None
    if not (
        isinstance(data, Mapping)
        and isinstance(data.get("version"), str)
        and isinstance(data.get("seed"), int)
        and isinstance(data.get("environments"), list)
        and all(isinstance(e, str) for e in data["environments"])
        and isinstance(files, Mapping)
    ):
        raise BenchmarkError(f"{path}: needs version, seed and environments (a list of folders)")
    version = data["version"]
    if version not in RULES:
        raise BenchmarkError(
            f"{path}: version {version!r} is not a benchmark version; choose one of {', '.join(RULES)}"
        )
    name = data.get("name") or root.resolve().name
    label = version if _is_shipped(root) else f"{version}+{name}"
    problems = data.get("problems") or f"problems-{version}.json"
    return Manifest(
        path,
        root,
        version,
        label,
        data["seed"],
        list(data["environments"]),
        str(files.get("floorplan", "floorplan.yaml")),
        str(files.get("scenarios", "scenarios.yaml")),
        root / problems,
    )


def find_manifest(version: str | None = None, data: str | Path | None = None) -> Manifest:
    """The manifest of benchmark ``version`` in the data folder ``data`` (default: shipped).

    A folder's manifests are ``benchmark.yaml`` and ``benchmark-*.yaml``; without
    ``version`` it is ``benchmark.yaml`` (for the shipped data, :data:`DEFAULT_VERSION`).
    """
    root = Path(data) if data is not None else data_dir()
    if not root.is_dir():
        raise BenchmarkError(f"{root}: no such data folder")
    if version is None and data is None:
        version = DEFAULT_VERSION
    if version is None:
        return _read_manifest(root / MANIFEST)
    if version not in RULES:
        raise BenchmarkError(
            f"unknown benchmark version {version!r}; choose one of {', '.join(RULES)}"
        )
    found = [_read_manifest(p) for p in _manifest_files(root)]
    for m in found:
        if m.version == version:
            return m
    have = ", ".join(f"{m.version} ({m.path.name})" for m in found) or "none"
    raise BenchmarkError(f"{root}: no manifest of benchmark {version}; it has: {have}")


def default_path(version: str | None = None, data: str | Path | None = None) -> Path:
    """Where the built problem set of ``version`` lives, e.g. ``data/problems-v2.json``."""
    return find_manifest(version, data).problems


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
    rules: str = "v1"
    """The benchmark version whose rules the set was built under (``version`` is its label)."""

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


def load_environment(
    name: str, root: Path | None = None, manifest: Manifest | None = None
) -> Environment:
    """An environment from ``<root>/<name>/`` (floor plan, catalogue, scenarios), without pairs.

    The file names come from ``manifest`` (default: the shipped default version's).
    """
    manifest = manifest or find_manifest(None, root)
    folder = manifest.root / name
    if not folder.is_dir():
        raise BenchmarkError(f"{manifest.path}: environment {name!r} has no folder {folder}")
    fp_path = folder / manifest.floorplan
    fp = load_floorplan(fp_path)
    env_id = fp["id"]
    _check_id_version(env_id, manifest, fp_path)
    tmap = map_from_data(fp["map"], source=str(fp_path))
    catalogue = _catalogue(folder / "situations.yaml", env_id)
    sc_path = folder / manifest.scenarios
    scenarios = parse_scenarios(read_data(sc_path), env_id, name, tmap, catalogue, str(sc_path))
    return Environment(env_id, name, tmap, fp, catalogue, scenarios)


def _check_id_version(env_id: str, manifest: Manifest, path: Path) -> None:
    """An environment id that names a version (``office-v1``) names the manifest's, so that
    problem ids never say one version while the build applied another's rules."""
    base = _base(env_id)
    named = env_id[len(base) + 1 :] if base != env_id else None
    if named is not None and named != manifest.version:
        raise BenchmarkError(
            f"{path}: id {env_id!r} names version {named}, but {manifest.path.name} builds "
            f"{manifest.version}; name it {base + '-' + manifest.version!r} (and the `env` of its "
            "scenarios file the same)"
        )


def _base(env_id: str) -> str:
    """An environment id without its version: ``supermarket-v2`` → ``supermarket``."""
    head, sep, tail = env_id.rpartition("-v")
    return head if sep and tail.isdigit() else env_id


def _catalogue(path: Path, env_id: str) -> dict[str, Situation]:
    """The situation catalogue, shared by every version of the environment (its ``env`` may
    name any version: ``supermarket-v1`` serves ``supermarket-v2`` too)."""
    data = read_data(path)
    named = data.get("env") if isinstance(data, Mapping) else None
    if isinstance(named, str) and _base(named) == _base(env_id):
        env_id = named
    return parse_catalogue(data, env_id, str(path))


def load_environments(manifest: Manifest) -> dict[str, Environment]:
    """Every environment of the manifest, loaded and checked, in its order."""
    return {name: load_environment(name, manifest.root, manifest) for name in manifest.environments}


# -- choosing pairs ------------------------------------------------------------------------


def pair_groups(scenarios: list[Scenario]) -> list[list[Scenario]]:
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


@dataclass
class PairChoice:
    """What choosing one group's pairs found: the pairs chosen, the pairs that met every
    condition (ρ aside), the failures counted, and the environment's ρ bands before."""

    group: list[Scenario]
    candidates: int
    chosen: list[tuple[Place, Place]] = field(default_factory=list)
    passing: list[tuple[Place, Place]] = field(default_factory=list)
    """Pairs meeting every condition of every scenario of the group (ρ's bands aside)."""
    why: Counter = field(default_factory=Counter)
    before: Counter = field(default_factory=Counter)
    """The environment's pairs per (ρ set, band) before this group's were chosen."""

    @property
    def complete(self) -> bool:
        return len(self.chosen) == PAIRS_PER_SCENARIO


Check = Callable[[Scenario, Place, Place], tuple[str, ...]]
"""A pair check for pair choice: the problems of one scenario's pair (quick: it may stop at
condition (a)); :func:`quick_problems` unless something remembers them."""


def quick_problems(scn: Scenario, s: Place, g: Place) -> tuple[str, ...]:
    """The problems :func:`check_pair` finds when searching pairs (it stops at condition a)."""
    return check_pair(scn, s, g, quick=True).problems


def choose_pairs(
    group: list[Scenario],
    places: list[Place],
    seed: int,
    rules: str = "v1",
    bands: Counter | None = None,
    caps: Mapping[str, int] | None = None,
) -> list[tuple[Place, Place]]:
    """Ten endpoint pairs meeting every condition of every scenario in ``group``.

    All ordered pairs are shuffled with a generator seeded by ``seed`` and the group's first
    scenario id, then taken in that order while they pass; a pair whose reverse was taken
    is skipped. Under rules v2 a pair must also put ρ of every scenario of the group in a
    band (:func:`~cors.benchmark.conditions.rho_band`) whose count in ``bands`` (the
    environment's, per ρ set and band, shared by its groups) is still below the set's cap in
    ``caps``. Raises :class:`BenchmarkError` naming the scenario, the conditions that
    failed most often and the next step (:mod:`cors.benchmark.hints`) when fewer than ten
    pairs pass.
    """
    bands = Counter() if bands is None else bands
    choice = choose_group(group, places, seed, rules, bands, caps or {})
    if not choice.complete:
        raise BenchmarkError(failure_message(choice, rules, bands, caps or {}))
    return choice.chosen


def choose_group(
    group: list[Scenario],
    places: list[Place],
    seed: int,
    rules: str,
    bands: Counter,
    caps: Mapping[str, int],
    check: Check = quick_problems,
) -> PairChoice:
    """:func:`choose_pairs` without raising: what it chose and found (``bands`` is updated
    with the chosen pairs' bands)."""
    lead = group[0]
    candidates = [
        (s, g) for s in sorted(places, key=str) for g in sorted(places, key=str) if s != g
    ]
    random.Random(f"{seed}/{lead.id}").shuffle(candidates)
    choice = PairChoice(group, len(candidates), before=Counter(bands))
    chosen, why = choice.chosen, choice.why
    taken: set[frozenset] = set()
    local: Counter = Counter()
    held: list[tuple[Place, Place]] = []  # pass, but their scenario's band is at its share
    for s, g in candidates:
        # A pair whose reverse was taken is skipped, but still checked: the pairs that pass
        # are what a hint is computed from (cors.benchmark.hints).
        skip = frozenset((s, g)) in taken
        ok: bool | None = True
        for scn in group:
            problems = check(scn, s, g)
            if problems:
                if not skip:
                    why.update(f"s{scn.number}: {p}" for p in problems)
                ok = False
                break
        if ok:
            choice.passing.append((s, g))
        if skip:
            continue
        if ok and rules != "v1":
            ok = _bands_fit(group, s, g, bands, caps, why, local)
            if ok is None:
                held.append((s, g))
                continue
        if ok:
            chosen.append((s, g))
            taken.add(frozenset((s, g)))
            if len(chosen) == PAIRS_PER_SCENARIO:
                return choice
    # Too few pairs in balanced bands: fill up with the held ones, under the environment's
    # caps, those whose bands have the most room first.
    while held:
        held.sort(key=lambda pair: _fullness(group, pair, bands, caps))
        s, g = held.pop(0)
        if frozenset((s, g)) not in taken and _bands_fit(group, s, g, bands, caps, why):
            chosen.append((s, g))
            taken.add(frozenset((s, g)))
            if len(chosen) == PAIRS_PER_SCENARIO:
                return choice
    return choice


def failure_message(
    choice: PairChoice,
    rules: str,
    bands: Counter,
    caps: Mapping[str, int],
    *,
    pointer: bool = True,
) -> str:
    """One line: the group, how many pairs passed, the most common failures, the bands so
    far, and the next step to take (with ``pointer``, then where to see more: ``--explain``)."""
    from cors.benchmark.hints import next_step

    names = ", ".join(s.id for s in choice.group)
    common = "; ".join(f"{p} ({n}×)" for p, n in choice.why.most_common(4))
    text = (
        f"{names}: only {len(choice.chosen)} of {choice.candidates} endpoint pairs meet every "
        f"condition, {PAIRS_PER_SCENARIO} are needed; most common failures: {common}"
    )
    if rules != "v1":
        text += "; the environment's ρ bands so far: " + ", ".join(
            f"{w} {b} {n}/{caps.get(w, 0)}" for (w, b), n in sorted(bands.items())
        )
    return f"{text}; next: {next_step(choice, rules, caps, pointer=pointer)}"


_RHO_MEMO: dict[tuple[int, Place, Place], tuple[float, float] | None] = {}


def forget_rho() -> None:
    """Drop the ρ values pair choice remembered (a build does when it ends)."""
    _RHO_MEMO.clear()


def _rho(scn: Scenario, s: Place, g: Place) -> tuple[float, float] | None:
    """:func:`rho_range`, remembered per scenario object and pair (pair choice asks repeatedly)."""
    key = (id(scn), s, g)
    if key not in _RHO_MEMO:
        _RHO_MEMO[key] = rho_range(scn, s, g)
    return _RHO_MEMO[key]


def _bands_fit(
    group: list[Scenario],
    s: Place,
    g: Place,
    bands: Counter,
    caps: Mapping[str, int],
    why: Counter,
    local: Counter | None = None,
) -> bool | None:
    """Whether the pair's ρ bands still have room for every scenario of ``group`` (then it
    counts them): in the environment's ``bands`` under ``caps`` and, given ``local``, in the
    group's own count per scenario and band under :data:`RHO_SCENARIO_SHARE` of its pairs
    (None when only that fails, so the pair can be taken later if too few others pass)."""
    got: Counter = Counter()
    mine: list[tuple[int, str]] = []
    for scn in group:
        which = rho_set(scn)
        if which is None:
            continue
        value = _rho(scn, s, g)
        band = None if value is None else rho_band(value)
        if band is None:
            why[f"s{scn.number}: ρ between the bands"] += 1
            return False
        got[which, band] += 1
        if bands[which, band] + got[which, band] > caps.get(which, 0):
            why[f"s{scn.number}: the environment's {which} ρ band {band!r} is full"] += 1
            return False
        mine.append((scn.number, band))
    if local is not None:
        # First pass: each band within its share of the scenario's pairs and within an even
        # third of the environment's, so later groups still find room in every band.
        if any(local[k] >= RHO_SCENARIO_SHARE * PAIRS_PER_SCENARIO for k in mine) or any(
            bands[k] + n > caps.get(k[0], 0) * 5 / 6 for k, n in got.items()
        ):
            return None
        local.update(mine)
    bands.update(got)
    return True


def _fullness(group: list[Scenario], pair, bands: Counter, caps: Mapping[str, int]) -> float:
    """How full the pair's fullest ρ band already is, as a share of its cap."""
    worst = 0.0
    for scn in group:
        which = rho_set(scn)
        value = None if which is None else _rho(scn, *pair)
        band = None if value is None else rho_band(value)
        if band is not None:
            worst = max(worst, bands[which, band] / max(caps.get(which, 0), 1))
    return worst


def band_caps(scenarios: list[Scenario]) -> dict[str, int]:
    """Per ρ set, how many of an environment's pairs one band may hold (rules v2)."""
    count = Counter(rho_set(s) for s in scenarios)
    return {k: int(RHO_BAND_SHARE * PAIRS_PER_SCENARIO * count[k]) for k in RHO_SETS}


# -- assembling ----------------------------------------------------------------------------


def assemble(
    manifest: Manifest,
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
        if check and manifest.version != "v1":
            spread = rho_spread_problems(env.id, scenarios)
            if spread:
                raise BenchmarkError("; ".join(spread))
    return ProblemSet(manifest.label, manifest.seed, out_envs, problems, manifest.version)


def rho_values(scenarios: list[Scenario]) -> dict[str, list[tuple[str, int, float]]]:
    """Per ρ set, (scenario id, pair index, ρ) of every pair of ``scenarios`` that has a ρ."""
    out: dict[str, list[tuple[str, int, float]]] = {k: [] for k in RHO_SETS}
    for scn in scenarios:
        which = rho_set(scn)
        if which is None:
            continue
        for i, (s, g) in enumerate(scn.pairs):
            value = rho(scn, s, g)
            if value is not None:
                out[which].append((scn.id, i, value))
    return out


def rho_spread_problems(env_id: str, scenarios: list[Scenario]) -> list[str]:
    """How an environment's pairs break the v2 spread of ρ; each names the scenario and pairs
    furthest off (empty when the spread holds)."""
    out = []
    for which, rows in rho_values(scenarios).items():
        found = spread_problems([v for _, _, v in rows], f"{env_id} {which}")
        if found:
            off = sorted(rows, key=lambda r: abs(r[2] - 2.5))[-3:]
            named = ", ".join(f"{sid} pair p{i:02d} (ρ {v:.2f})" for sid, i, v in off)
            out += [f"{p} (furthest off: {named})" for p in found]
    return out


def rho_summary(ps: ProblemSet) -> dict[str, dict[str, dict[str, float] | None]]:
    """Per environment, the p10 / p50 / p90 of ρ in each set (``info --json``'s ``rho``)."""
    from cors.benchmark.conditions import percentile

    out = {}
    for name, env in ps.environments.items():
        per = {}
        for which, rows in rho_values(env.scenarios).items():
            values = [v for _, _, v in rows]
            per[which] = (
                {f"p{q}": round(percentile(values, q), 3) for q in (10, 50, 90)} if values else None
            )
        out[name] = per
    return out


def build_problem_set(root: str | Path | None = None, version: str | None = None) -> ProblemSet:
    """Build the problem set of ``version`` from the data folder ``root`` (default: shipped),
    checking every condition of every pair under that version's rules."""
    manifest = find_manifest(version, root)
    envs = load_environments(manifest)
    pairs: dict[str, list[tuple[Place, Place]]] = {}
    try:
        for env in envs.values():
            bands: Counter = Counter()
            caps = band_caps(env.scenarios)
            for group in pair_groups(env.scenarios):
                chosen = choose_pairs(
                    group, env.map.places, manifest.seed, manifest.version, bands, caps
                )
                for scn in group:
                    pairs[scn.id] = chosen
    finally:
        forget_rho()
    return assemble(manifest, envs, pairs)


def load_problem_set(
    path: str | Path | None = None,
    *,
    version: str | None = None,
    data: str | Path | None = None,
    check: bool = False,
) -> ProblemSet:
    """Read a built problem set and rebuild it from the data files it was built from.

    The one place every command resolves ``--benchmark VERSION`` / ``--data DIR`` (and
    ``--problems FILE``) to a problem set: the manifest of ``version`` in ``data`` (default:
    the shipped data, version :data:`DEFAULT_VERSION`) names the data files, ``path``
    (default: the manifest's problem file) gives the pairs. Raises :class:`BenchmarkError`
    if the file does not match the data (run ``cors bench build``). ``check`` re-verifies
    every condition of every pair first (slower; names the failing scenario and pair).
    """
    manifest = find_manifest(version, data)
    path = Path(path) if path else manifest.problems
    build = "cors bench build" + (f" --data {manifest.root}" if data is not None else "")
    build += f" --benchmark {manifest.version}" if version else ""
    try:
        with path.open("rb") as f:
            raw = f.read(MAX_FILE_BYTES + 1)
        if len(raw) > MAX_FILE_BYTES:
            raise BenchmarkError(
                f"{path}: larger than {MAX_FILE_BYTES // 2**20} MiB, not a problem set; run '{build}'"
            )
        text = raw.decode("utf-8")
        loaded = json.loads(text)
    except FileNotFoundError:
        raise BenchmarkError(f"{path}: no such file; run '{build}' to create it") from None
    except RecursionError:
        raise BenchmarkError(
            f"{path}: values nest too deeply, not a problem set; run '{build}'"
        ) from None
    except (OSError, ValueError) as exc:
        raise BenchmarkError(
            f"{path}: cannot read the problem set ({clip_text(str(exc))})"
        ) from None
    return _from_text(text, loaded, str(path), manifest, check, build)


def _from_text(
    text: str, data: Any, source: str, manifest: Manifest, check: bool, build: str
) -> ProblemSet:
    if isinstance(data, Mapping) and data.get("version") not in (None, manifest.label):
        raise BenchmarkError(
            f"{source}: a problem set of benchmark {data.get('version')!r}, not "
            f"{manifest.label!r}; choose it with --benchmark (and --data) or run '{build}'"
        )
    envs = load_environments(manifest)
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
        raise BenchmarkError(f"{source}: no pairs for scenario {missing[0]}; run '{build}'")
    # The conditions were checked when the file was built; comparing the rebuilt text with the
    # file catches any change to the data since, at a fraction of the cost of rechecking.
    pairs = {k: [(str(s), str(g)) for s, g in v] for k, v in pairs.items()}
    built = assemble(manifest, envs, pairs, check=check)
    if built.to_json() != text:
        raise BenchmarkError(
            f"{source}: the problem set does not match the data files it was built from; "
            f"run '{build}' to rebuild it"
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
    "DEFAULT_VERSION",
    "RULES",
    "BenchProblem",
    "Environment",
    "Instruction",
    "Manifest",
    "ProblemSet",
    "build_problem_set",
    "default_path",
    "find_manifest",
    "load_environment",
    "load_problem_set",
    "rho_summary",
]
