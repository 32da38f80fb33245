"""The persistent response cache: SQLite in WAL mode, keyed by a hash of the whole request.

The key is the SHA-256 of the canonical JSON (sorted keys, no spaces) of the provider, the
model, the base URL, every generation setting, the prompt version and the full messages,
image bytes included. Nothing else enters it — in particular no API key. Entries are JSON
text, never pickles. Only complete, non-empty answers are stored (see
:meth:`ResponseCache.put`). A failure to read or write raises :class:`CacheError`; it is
never swallowed, because a silently broken cache pays for every call again.
"""

from __future__ import annotations

import hashlib
import json
import sqlite3
import threading
import time
from pathlib import Path
from typing import Any

from cors.models.errors import CacheError
from cors.models.types import Completion, Request


def canonical_json(value: Any) -> str:
    """JSON with sorted keys and no whitespace: equal values give equal text."""
    return json.dumps(
        value, sort_keys=True, separators=(",", ":"), ensure_ascii=False, allow_nan=False
    )


def request_key(provider: str, model: str, base_url: str | None, request: Request) -> str:
    """The cache key of ``request`` sent to ``model`` of ``provider`` at ``base_url``."""
    payload = {
        "provider": provider,
        "model": model,
        "base_url": base_url,
        "request": request.to_json(),
    }
    return hashlib.sha256(canonical_json(payload).encode("utf-8")).hexdigest()


_SCHEMA = """
CREATE TABLE IF NOT EXISTS responses (
    key TEXT PRIMARY KEY,
    provider TEXT NOT NULL,
    model TEXT NOT NULL,
    created REAL NOT NULL,
    response TEXT NOT NULL
)
"""


class ResponseCache:
    """A response cache in one SQLite file, safe to share between processes (WAL mode)."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        self._lock = threading.Lock()
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            # check_same_thread=False: the lock above serialises access from any thread.
            self._db = sqlite3.connect(self.path, timeout=30.0, check_same_thread=False)
            self._db.execute("PRAGMA journal_mode=WAL")
            self._db.execute("PRAGMA synchronous=NORMAL")
            self._db.execute(_SCHEMA)
            self._db.commit()
        except (OSError, sqlite3.Error) as exc:
            raise CacheError(f"cannot open the response cache {self.path}: {exc}") from exc

    def get(self, key: str) -> Completion | None:
        """The stored completion for ``key``, or ``None``."""
        try:
            with self._lock:
                row = self._db.execute(
                    "SELECT response FROM responses WHERE key = ?", (key,)
                ).fetchone()
        except sqlite3.Error as exc:
            raise CacheError(f"cannot read the response cache {self.path}: {exc}") from exc
        if row is None:
            return None
        try:
            return Completion.from_json(json.loads(row[0]))
        except (ValueError, KeyError, TypeError) as exc:
            raise CacheError(
                f"response cache {self.path}: entry {key[:12]}… is not a valid response ({exc}); "
                "delete the file or the entry"
            ) from exc

    @staticmethod
    def storable(completion: Completion) -> bool:
        """Only complete, non-empty answers are cached: never errors, refusals or truncations."""
        return completion.stop_reason == "end" and bool(completion.text.strip())

    def put(self, key: str, provider: str, model: str, completion: Completion) -> bool:
        """Store ``completion`` under ``key`` if :meth:`storable`; whether it was stored."""
        if not self.storable(completion):
            return False
        try:
            with self._lock:
                self._db.execute(
                    "INSERT OR REPLACE INTO responses (key, provider, model, created, response) "
                    "VALUES (?, ?, ?, ?, ?)",
                    (
                        key,
                        provider,
                        model,
                        time.time(),
                        json.dumps(completion.to_json(), ensure_ascii=False),
                    ),
                )
                self._db.commit()
        except sqlite3.Error as exc:
            raise CacheError(f"cannot write the response cache {self.path}: {exc}") from exc
        return True

    def __contains__(self, key: str) -> bool:
        try:
            with self._lock:
                return (
                    self._db.execute("SELECT 1 FROM responses WHERE key = ?", (key,)).fetchone()
                    is not None
                )
        except sqlite3.Error as exc:
            raise CacheError(f"cannot read the response cache {self.path}: {exc}") from exc

    def __len__(self) -> int:
        with self._lock:
            return self._db.execute("SELECT COUNT(*) FROM responses").fetchone()[0]

    def close(self) -> None:
        with self._lock:
            self._db.close()

    def __repr__(self) -> str:
        return f"ResponseCache({str(self.path)!r})"
