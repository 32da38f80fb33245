"""The judge protocol: what a planner asks about regions, and the answers it gets back.

A judge answers the two questions of Section IV of the CoRS paper from the instruction and
the regions' texts alone (it never sees region ids):

* ``worth_detour(instruction, text)`` → ``detour``, ``cross`` or ``none`` (equation 3);
* ``compare(instruction, text_a, text_b)`` → ``a``, ``b`` or ``tie``: which of the two
  regions the robot should avoid more (equation 4).

The reference judge (:mod:`cors.judges.reference`) answers from a given ranking: an upper
bound, not a model. Model-backed judges are in :mod:`cors.judges.llm`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Literal, Protocol, runtime_checkable

from cors.errors import JudgeError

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


@dataclass(frozen=True)
class Answer:
    """An answer that is not a Verdict's word: a score, a route, a candidate, a description.

    ``value`` is ``None`` only for a route or candidate the model gave no usable answer for.
    """

    value: Any
    reason: str = ""
    fallback: bool = False
    calls: int = 0
    usage: dict[str, Any] = field(default_factory=dict)
    problem: str | None = None


@runtime_checkable
class Judge(Protocol):
    """What CoRS asks. Implementations are async so that many questions run at once."""

    name: str
    is_reference: bool

    async def worth_detour(self, instruction: str, text: str) -> Verdict: ...

    async def compare(self, instruction: str, text_a: str, text_b: str) -> Verdict: ...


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
    "Answer",
    "Judge",
    "Verdict",
    "check_verdict",
]
