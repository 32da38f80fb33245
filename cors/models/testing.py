"""A scripted provider for tests: answers come from the test, never from a model.

Nothing here is a model's output. A :class:`ScriptedProvider` replies from a list, a
generator or a function of the request that a test supplies, so that every model-driven
path — including wrong, inconsistent, malformed and failing answers — runs offline.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from typing import Any

from cors.models.types import Completion, Request, Usage

ScriptItem = str | Completion | BaseException | Any
"""A scripted reply: text (a complete answer), a :class:`Completion`, or an exception to raise.
A dict or list is sent as its JSON text."""


class ScriptedProvider:
    """Replies from ``script``: a list or iterator of replies, or ``f(request) -> reply``.

    ``requests`` records every request it was sent. Running out of a list raises
    ``IndexError`` in the test, not a made-up answer.
    """

    provider = "scripted"
    base_url = None

    def __init__(
        self,
        script: Iterable[ScriptItem] | Callable[[Request], ScriptItem],
        *,
        model: str = "scripted",
    ):
        self.model = model
        self.requests: list[Request] = []
        self._fn: Callable[[Request], ScriptItem] | None = script if callable(script) else None
        self._items: Iterator[ScriptItem] | None = None if callable(script) else iter(script)

    async def generate(self, request: Request) -> Completion:
        self.requests.append(request)
        if self._fn is not None:
            item = self._fn(request)
        else:
            assert self._items is not None
            try:
                item = next(self._items)
            except StopIteration:
                raise IndexError("the scripted provider ran out of replies") from None
        return as_completion(item)


def as_completion(item: ScriptItem) -> Completion:
    """A scripted reply as a completion (raising it if it is an exception)."""
    import json

    if isinstance(item, BaseException):
        raise item
    if isinstance(item, Completion):
        return item
    if not isinstance(item, str):
        item = json.dumps(item)
    return Completion(item, "end", Usage(10, 5), "scripted")
