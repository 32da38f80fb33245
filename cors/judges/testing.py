"""Test doubles for code that takes a judge: a judge whose answers a test scripts.

Answers scripted here are a test's, never a model's; nothing in the library presents them
as model output.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

from cors.judges.base import Verdict

Script = Callable[..., str | Verdict] | Mapping[Any, str]


class ScriptedJudge:
    """A judge that answers from functions (or dicts) a test supplies, and logs every question.

    ``worth_detour`` is called as ``f(instruction, text)`` or looked up by ``text``;
    ``compare`` as ``f(instruction, text_a, text_b)`` or looked up by ``(text_a, text_b)``.
    Either may return an answer string or a :class:`Verdict`. ``log`` lists every
    question as ``("worth_detour", text)`` or ``("compare", text_a, text_b)``.
    """

    is_reference = False

    def __init__(
        self,
        worth_detour: Script | None = None,
        compare: Script | None = None,
        *,
        name: str = "scripted",
    ):
        self._worth = worth_detour
        self._compare = compare
        self.name = name
        self.log: list[tuple[str, ...]] = []

    async def worth_detour(self, instruction: str, text: str) -> Verdict:
        self.log.append(("worth_detour", text))
        return _verdict(self._worth, (instruction, text), text, "detour")

    async def compare(self, instruction: str, text_a: str, text_b: str) -> Verdict:
        self.log.append(("compare", text_a, text_b))
        return _verdict(self._compare, (instruction, text_a, text_b), (text_a, text_b), "tie")


def _verdict(script: Script | None, args: tuple, key: Any, default: str) -> Verdict:
    if script is None:
        out: str | Verdict = default
    elif callable(script):
        out = script(*args)
    else:
        out = script[key]
    return out if isinstance(out, Verdict) else Verdict(out, "scripted")
