"""The mission journal: every mission, every acknowledged observation and every map put over
HTTP, in SQLite (WAL, ``synchronous=FULL``), so that a restart — or ``kill -9`` — goes on
where the service stopped.

An observation is written with its idempotency key, the answer it got and the mission's new
state (:meth:`cors.online.Mission.state`) in **one transaction, before it is answered**: an
answered observation is in the journal, and one that is not in the journal was never
answered (its client sends it again, with the same key, and it is applied then). A key seen
before returns the stored answer and applies nothing.

Owners are token digests (:mod:`cors.serve.auth`); no token is ever written.
"""

from __future__ import annotations

import json
import sqlite3
import threading
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cors.errors import CorsError

SCHEMA_VERSION = 1

_SCHEMA = """
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS maps (
    owner TEXT NOT NULL, id TEXT NOT NULL, digest TEXT NOT NULL, data TEXT NOT NULL,
    created REAL NOT NULL, PRIMARY KEY (owner, id));
CREATE TABLE IF NOT EXISTS missions (
    id TEXT PRIMARY KEY, owner TEXT NOT NULL, spec TEXT NOT NULL, state TEXT NOT NULL,
    last TEXT NOT NULL, created REAL NOT NULL, touched REAL NOT NULL);
CREATE INDEX IF NOT EXISTS missions_owner ON missions (owner);
CREATE TABLE IF NOT EXISTS observations (
    mission TEXT NOT NULL, key TEXT NOT NULL, digest TEXT NOT NULL, seq INTEGER NOT NULL,
    answer TEXT NOT NULL, at REAL NOT NULL, PRIMARY KEY (mission, key));
"""


class JournalError(CorsError):
    """The journal cannot be opened, read or written."""


@dataclass(frozen=True)
class MissionRow:
    """One journaled mission: its owner (a token digest), what it was asked to be (``spec``),
    its state, the last answer it gave (``last``), and when it was made and last used."""

    id: str
    owner: str
    spec: dict[str, Any]
    state: dict[str, Any]
    last: dict[str, Any]
    created: float
    touched: float


@dataclass(frozen=True)
class Stored:
    """An observation's stored answer, found by its key."""

    digest: str
    seq: int
    answer: dict[str, Any]


class Journal:
    """The SQLite journal at ``path`` (created with its folder where missing).

    One connection, used from worker threads under a lock (``asyncio.to_thread``): the
    event loop never waits on a disk write.
    """

    def __init__(self, path: str | Path):
        self.path = Path(path)
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self._db = sqlite3.connect(
                self.path, check_same_thread=False, isolation_level=None, timeout=30
            )
            self._db.execute("PRAGMA journal_mode=WAL")
            # FULL: a committed observation survives a power cut too, not only a killed process
            self._db.execute("PRAGMA synchronous=FULL")
            self._db.execute("PRAGMA foreign_keys=ON")
            self._db.executescript(_SCHEMA)
            version = self._db.execute("SELECT value FROM meta WHERE key = 'schema'").fetchone()
            if version is None:
                self._db.execute("INSERT INTO meta VALUES ('schema', ?)", (str(SCHEMA_VERSION),))
            elif int(version[0]) != SCHEMA_VERSION:
                raise JournalError(
                    f"the journal has schema version {version[0]}, this cors serve reads "
                    f"{SCHEMA_VERSION}"
                )
        except sqlite3.Error as exc:
            raise JournalError(f"cannot open the mission journal: {exc}") from None
        self._lock = threading.Lock()

    def close(self) -> None:
        with self._lock:
            self._db.close()

    # -- writing (each one transaction) -----------------------------------------------------

    def _tx(self, statements: list[tuple[str, tuple[Any, ...]]]) -> None:
        with self._lock:
            try:
                self._db.execute("BEGIN IMMEDIATE")
                try:
                    for sql, args in statements:
                        self._db.execute(sql, args)
                except BaseException:
                    self._db.execute("ROLLBACK")
                    raise
                self._db.execute("COMMIT")
            except sqlite3.Error as exc:
                raise JournalError(f"cannot write the mission journal: {exc}") from None

    def add_mission(self, row: MissionRow) -> None:
        """A new mission and its first answer."""
        self._tx(
            [
                (
                    "INSERT INTO missions VALUES (?, ?, ?, ?, ?, ?, ?)",
                    (
                        row.id,
                        row.owner,
                        _dump(row.spec),
                        _dump(row.state),
                        _dump(row.last),
                        row.created,
                        row.touched,
                    ),
                )
            ]
        )

    def add_observation(
        self,
        mission: str,
        key: str,
        digest: str,
        seq: int,
        answer: dict[str, Any],
        state: dict[str, Any],
        when: float | None = None,
    ) -> None:
        """An applied observation, its answer and the mission's new state, together; ``when``
        (default now) is when the mission was last used, the start of its idle time."""
        now = time.time() if when is None else when
        self._tx(
            [
                (
                    "INSERT INTO observations VALUES (?, ?, ?, ?, ?, ?)",
                    (mission, key, digest, seq, _dump(answer), now),
                ),
                (
                    "UPDATE missions SET state = ?, last = ?, touched = ? WHERE id = ?",
                    (_dump(state), _dump(answer), now, mission),
                ),
            ]
        )

    def touch(self, mission: str, when: float) -> None:
        self._tx([("UPDATE missions SET touched = ? WHERE id = ?", (when, mission))])

    def delete_mission(self, mission: str) -> None:
        """The mission and its observations."""
        self._tx(
            [
                ("DELETE FROM observations WHERE mission = ?", (mission,)),
                ("DELETE FROM missions WHERE id = ?", (mission,)),
            ]
        )

    def put_map(self, owner: str, map_id: str, digest: str, data: Any) -> None:
        self._tx(
            [
                (
                    "INSERT INTO maps VALUES (?, ?, ?, ?, ?)",
                    (owner, map_id, digest, _dump(data), time.time()),
                )
            ]
        )

    # -- reading ----------------------------------------------------------------------------

    def observation(self, mission: str, key: str) -> Stored | None:
        """The stored answer of the observation ``key`` of ``mission``, if it was applied."""
        with self._lock:
            row = self._db.execute(
                "SELECT digest, seq, answer FROM observations WHERE mission = ? AND key = ?",
                (mission, key),
            ).fetchone()
        return None if row is None else Stored(row[0], int(row[1]), json.loads(row[2]))

    def observations(self, mission: str) -> list[tuple[str, int]]:
        """``(key, seq)`` of every applied observation of ``mission``, in order."""
        with self._lock:
            rows = self._db.execute(
                "SELECT key, seq FROM observations WHERE mission = ? ORDER BY seq", (mission,)
            ).fetchall()
        return [(k, int(s)) for k, s in rows]

    def missions(self) -> Iterator[MissionRow]:
        with self._lock:
            rows = self._db.execute(
                "SELECT id, owner, spec, state, last, created, touched FROM missions ORDER BY "
                "created"
            ).fetchall()
        for r in rows:
            yield MissionRow(
                r[0], r[1], json.loads(r[2]), json.loads(r[3]), json.loads(r[4]), r[5], r[6]
            )

    def maps(self) -> list[tuple[str, str, str, Any]]:
        """``(owner, id, digest, data)`` of every map put over HTTP."""
        with self._lock:
            rows = self._db.execute(
                "SELECT owner, id, digest, data FROM maps ORDER BY created"
            ).fetchall()
        return [(o, i, d, json.loads(data)) for o, i, d, data in rows]


def _dump(value: Any) -> str:
    return json.dumps(value, separators=(",", ":"), allow_nan=False)


__all__ = ["SCHEMA_VERSION", "Journal", "JournalError", "MissionRow", "Stored"]
