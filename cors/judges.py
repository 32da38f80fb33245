"""Judges: what a planner asks about regions, and the reference judge.

A judge answers the two questions of Section IV of the CoRS paper from the instruction and
the regions' texts alone (it never sees region ids):

* ``worth_detour(instruction, text)`` → ``detour``, ``cross`` or ``none`` (equation 3);
* ``compare(instruction, text_a, text_b)`` → ``a``, ``b`` or ``tie``: which of the two
  regions the robot should avoid more (equation 4).

:class:`ReferenceJudge` answers from a given reference ranking. It is an **upper bound**,
not a model: its answers are the benchmark's ground truth, and everything it produces is
labelled as such. Model-backed judges come with the model layer.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Literal, Protocol, runtime_checkable

from cors.errors import JudgeError
from cors.ranking import RankingLike, as_ranking

WorthDetourAnswer = Literal["detour", "cross", "none"]
CompareAnswer = Literal["a", "b", "tie"]
WORTH_DETOUR_ANSWERS: tuple[str, ...] = ("detour", "cross", "none")
COMPARE_ANSWERS: tuple[str, ...] = ("a", "b", "tie")


@dataclass(frozen=True)
class Verdict:
    """A judge's answer to one question, with the reason it gave.

    ``fallback`` is true when the judge could not get a usable answer and took the defined
    default instead; ``calls`` counts the model calls it made for this answer (0 for a
    judge without a model or a cached answer); ``usage`` carries tokens and cost when a
    model was asked.
    """

    answer: str
    reason: str = ""
    fallback: bool = False
    calls: int = 0
    usage: Mapping[str, Any] = field(default_factory=dict)


@runtime_checkable
class Judge(Protocol):
    """What CoRS asks. Implementations are async so that many questions run at once."""

    name: str
    is_reference: bool

    async def worth_detour(self, instruction: str, text: str) -> Verdict: ...

    async def compare(self, instruction: str, text_a: str, text_b: str) -> Verdict: ...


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


def check_verdict(kind: str, verdict: object) -> Verdict:
    """Raise :class:`JudgeError` unless ``verdict`` is a valid answer to a ``kind`` question."""
    allowed = WORTH_DETOUR_ANSWERS if kind == "worth_detour" else COMPARE_ANSWERS
    if not isinstance(verdict, Verdict) or verdict.answer not in allowed:
        got = verdict.answer if isinstance(verdict, Verdict) else verdict
        raise JudgeError(f"{kind} answer must be one of {', '.join(allowed)}; got {got!r}")
    return verdict


__all__ = [
    "COMPARE_ANSWERS",
    "WORTH_DETOUR_ANSWERS",
    "Judge",
    "ReferenceJudge",
    "Verdict",
    "check_verdict",
]
