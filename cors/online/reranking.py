"""The incremental commonsense ranking: a region that appears or changes is placed with a
few questions, one that clears is removed with none.

The comparator is the sort's (equation 5 of the CoRS paper, :mod:`cors.core.sort`): a new
or changed region is asked WorthDetour, which decides its side of ``len`` (``detour`` and
``none`` above, ``cross`` below); it is then inserted among the tie groups on that side by
binary search with Compare against one region of the middle group (a tie joins that group).
That is at most ``1 + ceil(log2(g + 1))`` questions for ``g`` groups on its side, against
about ``n log n`` for a sort from scratch. Regions that did not change keep their place and
their judgments. Which region of a pair is shown as "Region A", and which region of a group
stands for it, are drawn from the seed and the regions' ids, so an update asks the same
questions in any process; the model client's cache answers a question asked before.

With a judge whose answers follow one total preorder, insertions and removals in any order
give the ranking a fresh sort gives (a property test checks it); with any answers, regions
answered ``detour`` or ``none`` stay above ``len`` and ``cross`` below it.
"""

from __future__ import annotations

import asyncio
import hashlib
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from cors.core.ranking import LEN, Ranking
from cors.core.sort import Judgment, SortResult
from cors.judges.base import Judge, Verdict, check_verdict


def _draw(*parts: object) -> int:
    """A number from ``parts`` that is the same in every process (``hash`` of a str is not)."""
    digest = hashlib.sha256("\x1f".join(map(str, parts)).encode("utf-8")).digest()
    return int.from_bytes(digest[:8], "big")


@dataclass
class IncrementalRanking:
    """A commonsense ranking kept up to date one region at a time.

    ``above`` and ``below`` are the tie groups on each side of ``len``, the most avoided
    first; ``worth`` is each region's WorthDetour answer and ``texts`` the text it was
    judged by. Build one with :meth:`from_sort` (after a full sort) or empty, then call
    :meth:`update`.
    """

    instruction: str
    judge: Judge
    seed: int = 0
    texts: dict[str, str] = field(default_factory=dict)
    worth: dict[str, str] = field(default_factory=dict)
    above: list[list[str]] = field(default_factory=list)
    below: list[list[str]] = field(default_factory=list)

    @classmethod
    def from_sort(
        cls,
        result: SortResult,
        texts: Mapping[str, str],
        instruction: str,
        judge: Judge,
        *,
        seed: int = 0,
    ) -> IncrementalRanking:
        """The ranking a full sort returned, with its WorthDetour answers, to go on from."""
        worth = {j.regions[0]: j.answer for j in result.judgments if j.kind == "worth_detour"}
        groups = [list(g) for g in result.ranking.groups]
        at = result.ranking.len_level
        return cls(instruction, judge, seed, dict(texts), worth, groups[:at], groups[at + 1 :])

    @property
    def ranking(self) -> Ranking:
        """The current ranking: the groups above ``len``, ``len``, the groups below."""
        return Ranking(tuple(tuple(g) for g in (*self.above, [LEN], *self.below)))

    def __contains__(self, region: object) -> bool:
        return region in self.texts

    def remove(self, region: str) -> None:
        """Take ``region`` out (it cleared); no question is asked. ``KeyError`` if absent."""
        if region not in self.texts:
            raise KeyError(region)
        del self.texts[region]
        del self.worth[region]
        for side in (self.above, self.below):
            for group in side:
                if region in group:
                    group.remove(region)
                    if not group:
                        side.remove(group)
                    return

    async def update(
        self, texts: Mapping[str, str], *, round_offset: int = 0
    ) -> tuple[Judgment, ...]:
        """Place every region of ``texts`` (new, or with a new text) and return the judgments.

        A region already ranked with the same text is left where it is and asks nothing. The
        WorthDetour questions of all the changed regions are asked at once (one round); then
        each is inserted by binary search, one region after another, so that each insertion
        sees the ones before it. Judgments carry their round, counted from ``round_offset``.
        """
        changed = {r: t for r, t in texts.items() if self.texts.get(r) != t}
        if LEN in changed:
            raise ValueError("'len' cannot be a region")
        for region in changed:
            if region in self.texts:
                self.remove(region)
        if not changed:
            return ()
        first = round_offset + 1
        verdicts = await asyncio.gather(
            *(self.judge.worth_detour(self.instruction, t) for t in changed.values())
        )
        judgments = []
        for region, verdict in zip(changed, verdicts, strict=True):
            verdict = check_verdict("worth_detour", verdict)
            judgments.append(_judgment("worth_detour", (region,), verdict, first))
            self.worth[region] = verdict.answer
        rnd = first
        for region, text in changed.items():
            asked = await self._insert(region, text, rnd)
            judgments += asked
            rnd += len(asked)
        return tuple(judgments)

    async def _insert(self, region: str, text: str, rnd: int) -> list[Judgment]:
        """Binary insertion of ``region`` among the groups on its side of ``len``."""
        side = self.below if self.worth[region] == "cross" else self.above
        asked: list[Judgment] = []
        lo, hi = 0, len(side)
        while lo < hi:
            mid = (lo + hi) // 2
            group = side[mid]
            pivot = sorted(group)[
                _draw(self.seed, "pivot", region, text, *sorted(group)) % len(group)
            ]
            a, b = (
                (region, pivot)
                if _draw(self.seed, "order", *sorted((region, pivot))) % 2
                else (pivot, region)
            )
            text_a = text if a == region else self.texts[a]
            text_b = text if b == region else self.texts[b]
            verdict = check_verdict(
                "compare", await self.judge.compare(self.instruction, text_a, text_b)
            )
            asked.append(_judgment("compare", (a, b), verdict, rnd + 1 + len(asked)))
            sign = {"a": 1, "b": -1, "tie": 0}[verdict.answer] * (1 if a == region else -1)
            if sign > 0:  # avoided more than the group at mid: it goes before it
                hi = mid
            elif sign < 0:
                lo = mid + 1
            else:
                group.append(region)
                break
        else:
            side.insert(lo, [region])
        self.texts[region] = text
        return asked

    def state(self) -> dict[str, Any]:
        """Everything but the judge, as JSON: enough to go on after a restart."""
        return {
            "instruction": self.instruction,
            "seed": self.seed,
            "texts": dict(self.texts),
            "worth": dict(self.worth),
            "above": [list(g) for g in self.above],
            "below": [list(g) for g in self.below],
        }

    @classmethod
    def from_state(cls, state: Mapping[str, Any], judge: Judge) -> IncrementalRanking:
        return cls(
            state["instruction"],
            judge,
            int(state["seed"]),
            dict(state["texts"]),
            dict(state["worth"]),
            [list(g) for g in state["above"]],
            [list(g) for g in state["below"]],
        )


def _judgment(kind: str, regions: tuple[str, ...], v: Verdict, rnd: int) -> Judgment:
    return Judgment(kind, regions, v.answer, v.reason, v.fallback, v.calls, rnd, dict(v.usage))


def max_calls(groups_on_side: int) -> int:
    """The most questions one region's insertion asks with ``g`` groups on its side:
    ``1 + ceil(log2(g + 1))``."""
    return 1 + (groups_on_side).bit_length()


__all__ = ["IncrementalRanking", "max_calls"]
