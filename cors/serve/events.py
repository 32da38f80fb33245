"""Server-sent events: each mission's judgments as they arrive and each new route.

A :class:`Channel` per mission numbers its events, keeps the last :data:`KEEP` for a
subscriber that comes late (or reconnects with ``Last-Event-ID``), and hands each new one to
every subscriber's queue. :class:`EventJudge` wraps a mission's judge: every WorthDetour and
Compare verdict is published the moment the judge returns it, before the sort or the
insertion that asked for it has finished.
"""

from __future__ import annotations

import asyncio
import json
from collections import deque
from collections.abc import AsyncIterator, Callable, Mapping
from dataclasses import dataclass
from typing import Any

KEEP = 256
"""Events a channel keeps for subscribers that come late."""

QUEUE = 1024
"""Events a subscriber may fall behind by before it is dropped (it reconnects and catches up)."""

HEARTBEAT = 15.0
"""Seconds between comment lines on an idle stream (proxies close silent connections)."""


@dataclass(frozen=True)
class Event:
    id: int
    kind: str
    data: dict[str, Any]

    def encode(self) -> bytes:
        """The event in the ``text/event-stream`` format (one ``data:`` line of JSON)."""
        body = json.dumps(self.data, separators=(",", ":"), allow_nan=False)
        return f"id: {self.id}\nevent: {self.kind}\ndata: {body}\n\n".encode()


class Channel:
    """One mission's events: numbered, the last :data:`KEEP` kept, fanned out to subscribers."""

    def __init__(self) -> None:
        self._next = 1
        self.kept: deque[Event] = deque(maxlen=KEEP)
        self._subscribers: set[asyncio.Queue[Event | None]] = set()
        self.closed = False

    @property
    def subscribers(self) -> int:
        return len(self._subscribers)

    def publish(self, kind: str, data: dict[str, Any]) -> Event:
        event = Event(self._next, kind, data)
        self._next += 1
        self.kept.append(event)
        for q in list(self._subscribers):
            try:
                q.put_nowait(event)
            except asyncio.QueueFull:  # a subscriber that does not read: its stream ends
                self._subscribers.discard(q)
                _end(q)
        return event

    def close(self) -> None:
        """No more events (the mission was deleted or expired): every stream ends."""
        self.closed = True
        for q in list(self._subscribers):
            _end(q)
        self._subscribers.clear()

    async def stream(
        self, after: int = 0, *, follow: bool = True, heartbeat: float = HEARTBEAT
    ) -> AsyncIterator[bytes]:
        """The kept events after id ``after``, then (``follow``) every new one as it comes,
        with a comment line every ``heartbeat`` seconds while nothing happens."""
        q: asyncio.Queue[Event | None] = asyncio.Queue(QUEUE)
        if follow and not self.closed:
            self._subscribers.add(q)
        try:
            for old in list(self.kept):
                if old.id > after:
                    yield old.encode()
                    after = old.id
            if not follow or self.closed:
                return
            while True:
                try:
                    event: Event | None = await asyncio.wait_for(q.get(), heartbeat)
                except TimeoutError:
                    yield b": keep-alive\n\n"
                    continue
                if event is None:
                    return
                if event.id > after:
                    yield event.encode()
                    after = event.id
        finally:
            self._subscribers.discard(q)


def _end(q: asyncio.Queue[Event | None]) -> None:
    """End a subscriber's stream after what it has not read yet (the ``deleted`` event
    included); a full queue is emptied for the end marker (its subscriber reconnects with
    ``Last-Event-ID`` and gets the kept events again)."""
    try:
        q.put_nowait(None)
    except asyncio.QueueFull:
        while not q.empty():
            q.get_nowait()
        q.put_nowait(None)


class EventJudge:
    """A mission's judge that publishes every WorthDetour and Compare verdict as it returns.

    ``regions_of(text)`` names the regions a text belongs to (the judge sees texts only);
    ``seq()`` is the number the update being made will have. Anything else a planner asks of
    the judge (scores, routes, descriptions) goes to ``inner`` unpublished.
    """

    def __init__(
        self,
        inner: Any,
        channel: Channel,
        regions_of: Callable[[str], list[str]],
        seq: Callable[[], int],
        counted: Callable[[str], None] | None = None,
    ):
        self.inner = inner
        self.channel = channel
        self.regions_of = regions_of
        self.seq = seq
        self.counted = counted

    @property
    def name(self) -> str:
        return str(getattr(self.inner, "name", "judge"))

    @property
    def is_reference(self) -> bool:
        return bool(getattr(self.inner, "is_reference", False))

    def __getattr__(self, name: str) -> Any:
        return getattr(self.inner, name)

    async def worth_detour(self, instruction: str, text: str) -> Any:
        verdict = await self.inner.worth_detour(instruction, text)
        self._publish("worth_detour", [text], verdict)
        return verdict

    async def compare(self, instruction: str, text_a: str, text_b: str) -> Any:
        verdict = await self.inner.compare(instruction, text_a, text_b)
        self._publish("compare", [text_a, text_b], verdict)
        return verdict

    def _publish(self, kind: str, texts: list[str], verdict: Any) -> None:
        regions = [(self.regions_of(t) or ["?"])[0] for t in texts]
        if self.counted is not None:
            self.counted(kind)
        self.channel.publish(
            "judgment",
            {
                "seq": self.seq(),
                "kind": kind,
                "regions": regions,
                "answer": getattr(verdict, "answer", None),
                "reason": str(getattr(verdict, "reason", "")),
                "fallback": bool(getattr(verdict, "fallback", False)),
                "calls": int(getattr(verdict, "calls", 0) or 0),
            },
        )


def regions_by_text(texts: Mapping[str, str]) -> dict[str, list[str]]:
    """text → the regions with that text (sorted), for :class:`EventJudge`."""
    out: dict[str, list[str]] = {}
    for r, t in sorted(texts.items()):
        out.setdefault(t, []).append(r)
    return out


__all__ = ["HEARTBEAT", "KEEP", "Channel", "Event", "EventJudge", "regions_by_text"]
