"""The commonsense sort: regions and ``len`` into a ranking, from a judge's answers.

Section IV-C of the CoRS paper: the comparator of equation 5 compares two regions by the
judge's ``compare`` and a region with ``len`` by its ``worth_detour`` answer (``detour``
and ``none`` above ``len``, ``cross`` below). A seeded three-way quicksort orders
``R ∪ {len}`` into tie groups.

Every ``worth_detour`` answer is asked before anything else (the first round), so ``len``
is the first pivot: the regions answered ``detour`` or ``none`` go above it and those
answered ``cross`` below it, as the paper promises, whatever the ``compare`` answers.
Each side is then sorted by the seeded three-way quicksort, concurrently by rounds: each
later round asks, all at once, the comparisons of every partition at one depth of the
recursion. Latency thus grows with the depth of the sort (about ``log n`` rounds), not with
its number of comparisons. Which region of a pair is shown first (as "Region A") is drawn
per pair from the seed, so a judge's position bias does not always fall on the pivot.

Each region's ``worth_detour`` is asked once, each pair of regions at most once, and the
sort returns a permutation of its input in finitely many rounds whatever the answers:
inconsistent or non-transitive answers change the order within a side of ``len``, never
termination and never the side.
"""

from __future__ import annotations

import asyncio
import random
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from cors.core.ranking import LEN, Ranking
from cors.judges.base import Judge, Verdict, check_verdict


@dataclass(frozen=True)
class Judgment:
    """One answer the sort used: the question, the regions it was about, and the verdict."""

    kind: str  # "worth_detour" or "compare"
    regions: tuple[str, ...]  # (r,) or (a, b) in the order they were shown
    answer: str
    reason: str = ""
    fallback: bool = False
    calls: int = 0
    round: int = 0
    usage: Mapping[str, Any] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "kind": self.kind,
            "regions": list(self.regions),
            "answer": self.answer,
            "reason": self.reason,
            "round": self.round,
        }
        if self.fallback:
            out["fallback"] = True
        if self.calls:
            out["calls"] = self.calls
        if self.usage:
            out["usage"] = dict(self.usage)
        return out


@dataclass(frozen=True)
class SortResult:
    """The ranking, every judgment behind it, and how many rounds of questions it took."""

    ranking: Ranking
    judgments: tuple[Judgment, ...]
    rounds: int

    @property
    def calls(self) -> int:
        return sum(j.calls for j in self.judgments)

    @property
    def fallbacks(self) -> int:
        return sum(j.fallback for j in self.judgments)


async def commonsense_sort(
    instruction: str,
    texts: Mapping[str, str],
    judge: Judge,
    *,
    seed: int = 0,
) -> SortResult:
    """Sort the regions of ``texts`` (region → text) and ``len`` into a commonsense ranking.

    ``seed`` fixes the pivots. The judge sees only the instruction and texts. Judgments are
    recorded in the order the questions were issued.
    """
    regions = list(texts)
    if LEN in texts:
        raise ValueError("'len' cannot be a region")
    rng = random.Random(seed)
    worth: dict[str, str] = {}
    pair: dict[tuple[str, str], int] = {}  # (x, y) -> +1 if x above y, -1 below, 0 tie

    async def ask_worth(region: str, rnd: int) -> None:
        verdict = check_verdict(
            "worth_detour", await judge.worth_detour(instruction, texts[region])
        )
        worth[region] = verdict.answer
        record(slots[(region,)], "worth_detour", (region,), verdict, rnd)

    async def ask_pair(a: str, b: str, rnd: int) -> None:
        """Ask about ``a`` (shown as Region A) and ``b`` (Region B)."""
        verdict = check_verdict("compare", await judge.compare(instruction, texts[a], texts[b]))
        sign = {"a": 1, "b": -1, "tie": 0}[verdict.answer]
        pair[(a, b)], pair[(b, a)] = sign, -sign
        record(slots[(a, b)], "compare", (a, b), verdict, rnd)

    # Judgments are kept in the order the questions were issued, not the order answers came.
    slots: dict[tuple[str, ...], int] = {}
    recorded: list[Judgment | None] = []

    def reserve(key: tuple[str, ...]) -> None:
        slots[key] = len(recorded)
        recorded.append(None)

    def record(index: int, kind: str, key: tuple[str, ...], v: Verdict, rnd: int) -> None:
        recorded[index] = Judgment(
            kind, key, v.answer, v.reason, v.fallback, v.calls, rnd, dict(v.usage)
        )

    rounds = 0
    if regions:
        rounds = 1
        for r in regions:
            reserve((r,))
        await asyncio.gather(*(ask_worth(r, rounds) for r in regions))

    # len is the first pivot: its partition needs only the WorthDetour answers.
    # The final order is a list of slots: a finished tie group, or a partition still to sort.
    above = [r for r in regions if worth[r] != "cross"]
    below = [r for r in regions if worth[r] == "cross"]
    order: list[tuple[bool, list[str]]] = [
        (len(part) <= 1, part) for part in (above, [LEN], below) if part
    ]
    while not all(done for done, _ in order):
        pivots: dict[int, str] = {}
        questions: list[tuple[str, str]] = []
        for i, (done, items) in enumerate(order):
            if done:
                continue
            pivot = items[rng.randrange(len(items))]
            pivots[i] = pivot
            for x in items:
                if x != pivot:
                    questions.append((x, pivot) if rng.random() < 0.5 else (pivot, x))
        rounds += 1
        for q in questions:
            reserve(q)
        await asyncio.gather(*(ask_pair(a, b, rounds) for a, b in questions))
        new_order: list[tuple[bool, list[str]]] = []
        for i, (done, items) in enumerate(order):
            if i not in pivots:
                new_order.append((done, items))
                continue
            pivot = pivots[i]
            higher: list[str] = []
            tied = [pivot]
            lower: list[str] = []
            for x in items:
                if x != pivot:
                    sign = pair[(x, pivot)]
                    (higher if sign > 0 else lower if sign < 0 else tied).append(x)
            for part, finished in ((higher, False), (tied, True), (lower, False)):
                if part:
                    new_order.append((finished or len(part) == 1, part))
        order = new_order

    judgments = [j for j in recorded if j is not None]
    return SortResult(Ranking(tuple(tuple(items) for _, items in order)), tuple(judgments), rounds)
