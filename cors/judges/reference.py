"""The reference judge: answers from a given ranking, the upper bound of a perfect judge.

Its answers are the benchmark's ground truth (or a ranking the user gives), not a model's,
and everything it produces is labelled as an upper bound.
"""

from __future__ import annotations

from collections.abc import Mapping

from cors.core.ranking import RankingLike, as_ranking
from cors.errors import JudgeError
from cors.judges.base import Verdict


class ReferenceJudge:
    """Answers from a reference ranking: the upper bound of a perfect judge.

    ``texts`` maps each region of the ranking to the text the planner will ask about; the
    judge finds the region by its text. Two regions with the same text must stand at the
    same level, or the judge cannot tell which is meant and raises :class:`JudgeError`.
    ``rationale`` (region → one line) is returned as the reason where given.
    """

    is_reference = True

    def __init__(
        self,
        reference: RankingLike,
        texts: Mapping[str, str],
        rationale: Mapping[str, str] | None = None,
        *,
        name: str = "reference (upper bound)",
    ):
        self.reference = as_ranking(reference)
        self.reference.check_regions(texts)
        self.name = name
        self._rationale = dict(rationale or {})
        self._level: dict[str, int] = {}
        self._region: dict[str, str] = {}
        for region, text in texts.items():
            level = self.reference.level[region]
            if text in self._level and self._level[text] != level:
                raise JudgeError(
                    f"regions {self._region[text]!r} and {region!r} have the same text but "
                    "different reference levels; the reference judge cannot tell them apart"
                )
            self._level[text] = level
            self._region[text] = region

    def _lookup(self, text: str) -> tuple[int, str]:
        try:
            return self._level[text], self._region[text]
        except KeyError:
            raise JudgeError(f"the reference judge has no region with the text {text!r}") from None

    def _reason(self, region: str) -> str:
        line = self._rationale.get(region)
        return f"reference ranking '{self.reference}'" + (f": {line}" if line else "")

    async def worth_detour(self, instruction: str, text: str) -> Verdict:
        level, region = self._lookup(text)
        answer = "detour" if level < self.reference.len_level else "cross"
        return Verdict(answer, self._reason(region))

    async def compare(self, instruction: str, text_a: str, text_b: str) -> Verdict:
        (la, ra), (lb, rb) = self._lookup(text_a), self._lookup(text_b)
        answer = "a" if la < lb else "b" if lb < la else "tie"
        reason = self._reason(ra if answer != "b" else rb)
        return Verdict(answer, reason)


__all__ = ["ReferenceJudge"]
