"""Why pair choice fails and what to change: ρ of every candidate pair against the bands.

``cors bench build --explain`` prints :func:`explain_build`'s :class:`Explanation`: per
environment and scenario, how many endpoint pairs fail each condition, a histogram of ρ over
the pairs that meet every condition (bins aligned to the bands of rules v2 and the gaps
between them, :data:`BINS`), how many pairs each band holds against the environment's caps,
and for a failing group a :class:`~cors.benchmark.hints.Hint` per scenario computed from the
pairs' own geometry (:mod:`cors.benchmark.hints`).
"""

from __future__ import annotations

import math
import re
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from cors.benchmark.conditions import (
    RHO_MARGIN,
    RHO_MEDIAN,
    RHO_NEVER,
    RHO_PAYS,
    RHO_SCENARIO_SHARE,
    RHO_SETS,
    rho_set,
)
from cors.benchmark.errors import BenchmarkError
from cors.benchmark.hints import (
    BAND_NAMES,
    LIMITS,
    Candidate,
    Hint,
    band_counts,
    candidates,
    group_hints,
)
from cors.benchmark.scenarios import Scenario
from cors.maps.topological import Place

if TYPE_CHECKING:
    from cors.benchmark.problems import PairChoice, ProblemSet


BINS: tuple[tuple[str, float, float], ...] = (
    ("pays", 0.0, 0.5),
    ("pays", 0.5, 1.0),
    ("pays", 1.0, RHO_PAYS - RHO_MARGIN),
    ("refused", RHO_PAYS - RHO_MARGIN, RHO_MEDIAN[0] + RHO_MARGIN),
    ("middle", RHO_MEDIAN[0] + RHO_MARGIN, 2.0),
    ("middle", 2.0, 2.5),
    ("middle", 2.5, 3.0),
    ("middle", 3.0, 3.5),
    ("middle", 3.5, RHO_MEDIAN[1] - RHO_MARGIN),
    ("refused", RHO_MEDIAN[1] - RHO_MARGIN, RHO_NEVER + RHO_MARGIN),
    ("never", RHO_NEVER + RHO_MARGIN, 7.5),
    ("never", 7.5, 10.0),
    ("never", 10.0, 20.0),
    ("never", 20.0, math.inf),
)
"""The histogram's bins: each band split in steps, each gap one bin of its own."""


def condition_of(problem: str) -> str:
    """A pair's problem without its numbers ("the reference detour is too small (condition
    b)"), so that pairs failing the same condition count together."""
    return re.sub(r" \([^()]*\d[^()]*\)", "", problem)


def bin_of(value: float) -> int:
    """The index in :data:`BINS` of a ρ value, with the bands' open and closed ends."""
    pays_top, (mid_lo, mid_hi), never_lo = LIMITS["pays"][1], LIMITS["middle"], LIMITS["never"][0]
    for i, (_, lo, hi) in enumerate(BINS):
        if hi == pays_top or hi == mid_lo:  # [lo, hi): pays < 1.44, the low gap < 1.51
            if value < hi:
                return i
        elif hi == mid_hi or hi == never_lo:  # (lo, hi]: middle ≤ 3.99, the high gap ≤ 5.01
            if value <= hi:
                return i
        elif value < hi:
            return i
    return len(BINS) - 1


def _spans(c: Candidate) -> bool:
    """Whether the pair's shortest routes differ inside regions across a band edge."""
    return c.band is None and bin_of(c.lo) != bin_of(c.hi)


# -- the whole build -----------------------------------------------------------------------


@dataclass
class ScenarioReport:
    """One scenario of a group: its failures over every candidate pair, its ρ, its hint."""

    scenario: Scenario
    failures: Counter
    candidates: list[Candidate]
    chosen: list[tuple[Place, Place]]
    hint: Hint | None = None


@dataclass
class GroupReport:
    """One group of scenarios sharing pairs: what pair choice found, per scenario."""

    choice: PairChoice
    scenarios: list[ScenarioReport]
    passing: list[tuple[Place, Place]] = field(default_factory=list)
    """Every pair meeting every condition of the group (ρ aside)."""
    failure: str | None = None


@dataclass
class EnvReport:
    """One environment: its caps, its groups, and the bands its chosen pairs fill."""

    env_id: str
    places: int
    caps: dict[str, int]
    totals: dict[str, int]
    """Per ρ set, how many pairs the environment's scenarios of that set hold."""
    groups: list[GroupReport] = field(default_factory=list)
    bands: Counter = field(default_factory=Counter)


@dataclass
class Explanation:
    """A build with every step shown: :meth:`text` is what ``--explain`` prints; ``problem_set``
    is the built set, or None and ``error`` the one-line failure."""

    rules: str
    envs: list[EnvReport]
    problem_set: ProblemSet | None
    error: str | None

    def text(self) -> str:
        """The explanation as plain text (histograms drawn with ``#``)."""
        lines: list[str] = []
        for env in self.envs:
            lines += _env_text(env, self.rules)
        return "\n".join(lines) + "\n"


def explain_build(root: str | Path | None = None, version: str | None = None) -> Explanation:
    """Build like :func:`~cors.benchmark.problems.build_problem_set`, keeping what each step
    found; a failing group does not stop it (the groups after it are chosen as the build
    would, with the failing group's pairs as far as they went)."""
    from cors.benchmark import problems as pb

    manifest = pb.find_manifest(version, root)
    envs = pb.load_environments(manifest)
    memo: dict[tuple[str, Place, Place], tuple[str, ...]] = {}

    def check(scn: Scenario, s: Place, g: Place) -> tuple[str, ...]:
        key = (scn.id, s, g)
        if key not in memo:
            memo[key] = pb.quick_problems(scn, s, g)
        return memo[key]

    reports, pairs, error = [], {}, None
    try:
        for env in envs.values():
            caps = pb.band_caps(env.scenarios)
            sets = Counter(rho_set(s) for s in env.scenarios)
            totals = {w: sets[w] * pb.PAIRS_PER_SCENARIO for w in RHO_SETS}
            report = EnvReport(env.id, len(env.map.places), caps, totals)
            places = sorted(env.map.places, key=str)
            all_pairs = [(s, g) for s in places for g in places if s != g]
            for group in pb.pair_groups(env.scenarios):
                failures: dict[str, Counter[str]] = {scn.id: Counter() for scn in group}
                passing: list[
                    tuple[Place, Place]
                ] = []  # every pair, not only those a passing group's choice looked at
                for s, g in all_pairs:
                    ok = True
                    for scn in group:
                        found = check(scn, s, g)
                        failures[scn.id].update(condition_of(p) for p in found)
                        ok = ok and not found
                    if ok:
                        passing.append((s, g))
                choice = pb.choose_group(
                    group,
                    env.map.places,
                    manifest.seed,
                    manifest.version,
                    report.bands,
                    caps,
                    check,
                )
                grp = GroupReport(choice, [], passing=passing)
                for scn in group:
                    cands = candidates(scn, passing) if manifest.version != "v1" else []
                    grp.scenarios.append(
                        ScenarioReport(scn, failures[scn.id], cands, choice.chosen)
                    )
                    pairs[scn.id] = choice.chosen
                if not choice.complete:
                    grp.failure = pb.failure_message(
                        choice, manifest.version, report.bands, caps, pointer=False
                    )
                    error = error or grp.failure
                    if manifest.version != "v1":
                        by = {h.scenario.id: h for h in group_hints(choice, caps)}
                        for sr in grp.scenarios:
                            sr.hint = by.get(sr.scenario.id)
                report.groups.append(grp)
            reports.append(report)
    finally:
        pb.forget_rho()
    built = None
    if error is None:
        try:
            built = pb.assemble(manifest, envs, pairs)
        except BenchmarkError as exc:
            error = str(exc)
    return Explanation(manifest.version, reports, built, error)


def _rules_text(env: EnvReport, rules: str) -> list[str]:
    if rules == "v1":
        return [f"{env.env_id}: rules v1 (no ρ rule); {env.places} places"]
    (p_top, (m_lo, m_hi), n_lo) = LIMITS["pays"][1], LIMITS["middle"], LIMITS["never"][0]
    caps = ", ".join(f"{w} {n} of {env.totals[w]}" for w, n in env.caps.items() if n)
    share = round(RHO_SCENARIO_SHARE * 10)
    return [
        f"{env.env_id}: rules v2; {env.places} places, {env.places * (env.places - 1)} pairs",
        (
            f"  ρ bands: pays ρ < {p_top:g} | refused {p_top:g} ≤ ρ < {m_lo:g} | middle "
            f"{m_lo:g} ≤ ρ ≤ {m_hi:g} | refused {m_hi:g} < ρ ≤ {n_lo:g} | never ρ > {n_lo:g}"
        ),
        f"  caps (hard): at most 40 % of the environment's pairs per band and set: {caps}",
        (
            f"  first pass (a preference): at most {share} of a scenario's 10 pairs per band, "
            "and each band within 5/6 of its cap; then a fill-up pass takes the pairs held "
            "back, under the caps"
        ),
    ]


def _env_text(env: EnvReport, rules: str) -> list[str]:
    lines = _rules_text(env, rules)
    for grp in env.groups:
        choice = grp.choice
        names = ", ".join(f"s{s.number}" for s in choice.group)
        state = "ok" if choice.complete else "FAILS"
        lines.append("")
        lines.append(
            f"  {names}: {len(choice.chosen)} of 10 pairs chosen ({state}); "
            f"{len(grp.passing)} of {choice.candidates} pairs meet every condition of the group"
        )
        for sr in grp.scenarios:
            lines += _scenario_text(sr, choice, env, rules)
    lines.append("")
    if rules != "v1":
        lines.append(
            "  the environment's chosen pairs per band: "
            + ", ".join(
                f"{w} {b} {env.bands[w, b]}/{env.caps[w]}"
                for w in RHO_SETS
                if env.caps.get(w)
                for b in BAND_NAMES
            )
        )
    return lines


def _scenario_text(sr: ScenarioReport, choice, env: EnvReport, rules: str) -> list[str]:
    scn = sr.scenario
    which = rho_set(scn)
    lines = [f"    {scn.id}" + (f" ({which})" if which and rules != "v1" else "")]
    failed = "; ".join(f"{p} {n}" for p, n in sr.failures.most_common())
    lines.append(f"      pairs failing each condition (alone): {failed or 'none'}")
    if which is None or rules == "v1":
        return lines
    cands = sr.candidates
    counts = Counter(bin_of(c.hi) for c in cands)
    peak = max(counts.values(), default=0)
    per = max(1, math.ceil(peak / 40))
    lines.append(
        f"      ρ of the {len(cands)} pairs meeting every condition (one # per {per} "
        f"pair{'s' if per > 1 else ''}):"
    )
    for i, (band, lo, hi) in enumerate(BINS):
        top = "∞" if hi == math.inf else f"{hi:.2f}"
        n = counts[i]
        lines.append(f"        {band:8s} {lo:5.2f}–{top:5s} {n:5d} {'#' * math.ceil(n / per)}")
    spans = sum(_spans(c) for c in cands)
    bc = band_counts(cands)
    lines.append(
        "      in bands: "
        + ", ".join(f"{k} {n}" for k, n in bc.items())
        + (
            f" ({spans} of the refused span a band edge over their shortest routes)"
            if spans
            else ""
        )
    )
    chosen: Counter[str] = Counter()
    by_pair = {c.pair: c for c in cands}
    for pair in sr.chosen:
        c = by_pair.get(pair)
        chosen[(c.band or "refused") if c else "?"] += 1
    lines.append(
        f"      chosen {len(sr.chosen)}: "
        + (", ".join(f"{b} {chosen[b]}" for b in (*BAND_NAMES, "refused") if chosen[b]) or "none")
        + f"; the environment's {which} bands before this group: "
        + ", ".join(f"{b} {choice.before[which, b]}/{env.caps[which]}" for b in BAND_NAMES)
    )
    if sr.hint is not None:
        lines.append(f"      hint: {sr.hint.text}")
    return lines
