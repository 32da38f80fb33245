"""Partial runs: which of the benchmark's problems a run solves.

A model is worth a full run only if a slice says so. A :class:`Selection` keeps the
problems whose ids match any of some globs (``supermarket-v1/s1/*``), and/or a stratified
sample: a fraction of the problems of every (environment, scenario, level) cell, seeded.
The sample's size is ``round(fraction × N)``, shared among the cells by largest remainder
(ties broken by the seed), so 10 % of the 1350 problems is 135: one coarse, three base and
one detailed instruction of each scenario.

A partial run records its selection in ``run.json``; going on with a different one is
refused (:func:`check_same`), and reports say "partial: n of N problems".
"""

from __future__ import annotations

import fnmatch
import random
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from cors.errors import CorsError


class SelectionError(CorsError):
    """A selection of problems is malformed, matches nothing, or differs from the run's."""


@dataclass(frozen=True)
class Selection:
    """Problem-id globs and/or a stratified sample (``fraction`` of each cell, ``seed``)."""

    globs: tuple[str, ...] = ()
    fraction: float | None = None
    seed: int = 0

    def __post_init__(self) -> None:
        if self.fraction is not None and not 0 < self.fraction <= 1:
            raise SelectionError(f"--sample must be a fraction in (0, 1], got {self.fraction:g}")
        if any(not g.strip() for g in self.globs):
            raise SelectionError(
                "--problems has an empty glob; write e.g. --problems 'supermarket-v1/s1/*'"
            )

    @property
    def partial(self) -> bool:
        return bool(self.globs) or self.fraction is not None

    def spec(self) -> dict[str, Any] | None:
        """What a run records and compares on resume (``None`` for the whole benchmark)."""
        if not self.partial:
            return None
        out: dict[str, Any] = {}
        if self.globs:
            out["problems"] = list(self.globs)
        if self.fraction is not None:
            out["sample"] = self.fraction
            out["seed"] = self.seed
        return out

    def choose(self, problems: Sequence[Any]) -> list[Any]:
        """The selected problems, in the order given (each has ``id``, ``env``, ``scenario``, ``level``)."""
        chosen = list(problems)
        if self.globs:
            for glob in self.globs:
                if not any(fnmatch.fnmatchcase(p.id, glob) for p in chosen):
                    example = chosen[0].id if chosen else "supermarket-v1/s1/p00/coarse-1"
                    raise SelectionError(
                        f"--problems {glob!r} matches no problem id (ids look like {example!r})"
                    )
            chosen = [p for p in chosen if any(fnmatch.fnmatchcase(p.id, g) for g in self.globs)]
        if self.fraction is not None:
            keep = set(
                stratified_sample(
                    [p.id for p in chosen], [stratum(p) for p in chosen], self.fraction, self.seed
                )
            )
            chosen = [p for p in chosen if p.id in keep]
        return chosen

    def describe(self) -> str:
        """A short phrase: ``problems supermarket-v1/s1/*``, ``a stratified 10 % sample, seed 1``."""
        return describe_spec(self.spec())


def stratum(problem: Any) -> tuple[str, str, str]:
    """The cell a problem is sampled in: environment, scenario, level."""
    return (problem.env, problem.scenario.id, problem.level)


def stratified_sample(
    ids: Sequence[str], strata: Sequence[Any], fraction: float, seed: int
) -> list[str]:
    """``round(fraction × len(ids))`` ids, each stratum's share by largest remainder, seeded.

    Every stratum gets ``floor(fraction × n)`` and the remaining places go to the strata with
    the largest fractional parts (ties in an order drawn from ``seed``); within a stratum the
    ids are drawn with the same generator. The same input gives the same sample.
    """
    rng = random.Random(seed)
    cells: dict[Any, list[str]] = {}
    for i, s in zip(ids, strata):
        cells.setdefault(s, []).append(i)
    keys = sorted(cells, key=repr)
    target = round(fraction * len(ids))
    quota = {k: int(fraction * len(cells[k])) for k in keys}
    order = list(keys)
    rng.shuffle(order)  # tie-breaking among equal remainders
    order.sort(key=lambda k: fraction * len(cells[k]) - quota[k], reverse=True)
    for k in order[: max(0, target - sum(quota.values()))]:
        quota[k] += 1
    out: list[str] = []
    for k in keys:
        out += rng.sample(sorted(cells[k]), min(quota[k], len(cells[k])))
    return out


def describe_spec(spec: Mapping[str, Any] | None) -> str:
    if not spec:
        return "all problems"
    parts = []
    if spec.get("problems"):
        parts.append("problems " + ",".join(spec["problems"]))
    if spec.get("sample") is not None:
        parts.append(f"a stratified {100 * spec['sample']:g} % sample, seed {spec.get('seed', 0)}")
    return " and ".join(parts)


def check_same(recorded: Mapping[str, Any] | None, selection: Selection, where: str) -> None:
    """Refuse to go on with a run whose records were made with another selection."""
    before = (recorded or {}).get("selection")
    before_spec = (
        None
        if not before
        else {k: before[k] for k in ("problems", "sample", "seed") if k in before}
    )
    if (before_spec or None) != selection.spec():
        raise SelectionError(
            f"{where} was run on {describe_spec(before_spec)}, not {describe_spec(selection.spec())}; "
            "go on with the same --problems/--sample/--seed, or use a new --out directory"
        )


def partial_note(run: Mapping[str, Any] | None) -> str:
    """``partial: 135 of 1350 problems (a stratified 10 % sample, seed 1)``, or ``""``."""
    sel = (run or {}).get("selection")
    if not sel:
        return ""
    return f"partial: {sel.get('n')} of {sel.get('of')} problems ({describe_spec(sel)})"
