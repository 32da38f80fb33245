"""Judges: what a planner asks about regions, and who answers.

* :mod:`~cors.judges.base` — the judge protocols, :class:`Verdict` and :class:`Answer`;
* :mod:`~cors.judges.reference` — :class:`ReferenceJudge`, answers from a given ranking
  (an upper bound, not a model);
* :mod:`~cors.judges.llm` — :class:`~cors.judges.llm.LLMJudge`, the questions asked of a
  chat model (imports the model layer; not imported here);
* :mod:`~cors.judges.prompts` — the versioned prompts and their answer schemas;
* :mod:`~cors.judges.testing` — a judge whose answers a test scripts.
"""

from cors.judges.base import (
    COMPARE_ANSWERS,
    WORTH_DETOUR_ANSWERS,
    Answer,
    Judge,
    Verdict,
    check_verdict,
)
from cors.judges.reference import ReferenceJudge

__all__ = [
    "COMPARE_ANSWERS",
    "WORTH_DETOUR_ANSWERS",
    "Answer",
    "Judge",
    "ReferenceJudge",
    "Verdict",
    "check_verdict",
]
