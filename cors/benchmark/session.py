"""A whole benchmark run as ``cors bench run`` makes it: the run and, through a provider's
batch API, its batch rounds.

:func:`run_session` runs a lineup (:func:`cors.judges.lineup.build_lineup`) on the problem
set into a run directory (:func:`cors.benchmark.runner.run_benchmark`). With
``batch=True`` the model clients collect their uncached requests instead of sending them
(``ModelOptions(defer=True)``); after each run the requests each client holds are
submitted to its provider's batch API (a VLM describer's first: the planners read what it
writes), the session waits for the answers (polling every ``poll_interval`` seconds), stores
them in the cache and runs again, until no request waits. The run directory's lock is held
across every round. ``cors bench run`` parses its options, builds the lineup and the
describer, calls this and prints; a Python program or a service does the same::

    lineup = build_lineup(["cors"], ModelOptions(model="anthropic:claude-haiku-4-5", defer=True))
    result = run_session(load_problem_set(), lineup, "runs/haiku", batch=True)
"""

from __future__ import annotations

import asyncio
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cors.benchmark.record import Record
from cors.benchmark.runner import RETRY_PAUSE, RunResult, run_benchmark, run_lock
from cors.benchmark.selection import Selection

Progress = Callable[[int, int, Record | None], None]
"""``progress(done, total, record)``: at the start of every round (``record`` None) and after
every record written."""


@dataclass(frozen=True)
class BatchEvent:
    """A batch round's step for one client: ``report`` is None when its ``requests`` are
    submitted, and the import's :class:`~cors.models.batch.BatchImport` once they are in."""

    round: int
    what: str  # "describe" (the VLM describer's requests) or "judge"
    client: str
    requests: int
    report: Any | None = None


@dataclass(frozen=True)
class SessionResult:
    """The last round's :class:`~cors.benchmark.runner.RunResult` and how many batch rounds
    were submitted before it."""

    run: RunResult
    rounds: int = 0


def session_clients(lineup: Any, describe: Any | None = None) -> list[Any]:
    """The run's model clients, the describer's first (the planners read what it writes)."""
    return [c for c in (describe.client if describe else None, lineup.client) if c is not None]


def run_session(
    problem_set: Any,
    lineup: Any,
    out: str | Path,
    *,
    describe: Any | None = None,
    envs: Sequence[str] | None = None,
    jobs: int = 8,
    settings: Mapping[str, Any] | None = None,
    retry_pause: float = RETRY_PAUSE,
    selection: Selection | None = None,
    batch: bool = False,
    poll_interval: float = 60.0,
    progress: Progress | None = None,
    on_batch: Callable[[BatchEvent], None] | None = None,
) -> SessionResult:
    """Run ``lineup``'s planners on the problem set into ``out``, round after batch round.

    ``describe`` is a VLM describer (:func:`cors.benchmark.describe.make_describer`) or None
    for the source texts. ``settings`` are stored in ``run.json`` over the lineup's own (the
    describer's spec, say). Without ``batch`` this is one run; with it, each client's pending
    requests are submitted and the run goes on until none waits; ``on_batch`` hears each
    submission and import. The other arguments are :func:`run_benchmark`'s. Blocks: it runs
    each round in an event loop of its own, so call it outside one.
    """
    out = Path(out)
    run_settings = {**lineup.settings, **dict(settings or {})}
    clients = session_clients(lineup, describe)
    rounds = 0
    with run_lock(out):  # one writer across every round
        while True:
            result = asyncio.run(
                run_benchmark(
                    problem_set,
                    lineup.planners,
                    out,
                    envs=envs,
                    jobs=jobs,
                    progress=progress,
                    settings=run_settings,
                    describe=describe,
                    retry_pause=retry_pause,
                    selection=selection,
                )
            )
            waiting = [c for c in clients if c.pending]
            if not batch or not waiting:
                return SessionResult(result, rounds)
            rounds += 1
            for client in waiting:
                what = "describe" if describe is not None and client is describe.client else "judge"
                n = len(client.pending)
                if on_batch:
                    on_batch(BatchEvent(rounds, what, client.name, n))
                report = asyncio.run(submit_batch(client, poll_interval))
                if on_batch:
                    on_batch(BatchEvent(rounds, what, client.name, n, report))


async def submit_batch(client: Any, poll_interval: float = 60.0) -> Any:
    """Send the requests ``client`` holds to its provider's batch API and wait for them; the
    :class:`~cors.models.batch.BatchImport`. The client collects again afterwards."""
    from cors.models.batch import run_batch

    pending = list(client.pending.values())
    client.pending.clear()
    client.defer = False
    try:
        return await run_batch(client, pending, poll_interval=poll_interval)
    finally:
        client.defer = True


@dataclass(frozen=True)
class Pending:
    """The requests a client holds after a dry run or a collecting (deferred) run: how many,
    how many the cache answered, and their cost at most (every answer as long as
    ``max_tokens``)."""

    client: str
    requests: int
    cache_hits: int
    estimate: float


def pending(client: Any) -> Pending:
    """What ``client`` holds (:class:`Pending`), as a dry run reports it."""
    estimate = sum(client.estimate_cost(r) or 0.0 for r in client.pending.values())
    return Pending(client.name, len(client.pending), client.stats.cache_hits, estimate)


@dataclass(frozen=True)
class BatchFile:
    """A batch file :func:`export_batches` wrote: whose requests, for which provider, where."""

    what: str  # "describe" or "judge", as in :class:`BatchEvent`
    provider: str
    path: Path
    requests: int


def export_batches(lineup: Any, describe: Any | None, out_dir: str | Path) -> list[BatchFile]:
    """Write the requests the run's clients hold as provider batch files in ``out_dir``
    (``batch-describe-PROVIDER.jsonl`` for a VLM describer's, ``batch-PROVIDER.jsonl`` for the
    judge's), the describer's first. A file is written even when empty, so that a file of an
    earlier round is never submitted again."""
    from cors.models import export_batch

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    files = []
    kinds = (
        (describe.client if describe else None, "describe", "batch-describe"),
        (lineup.client, "judge", "batch"),
    )
    for client, what, stem in kinds:
        if client is None:
            continue
        path = out_dir / f"{stem}-{client.provider.provider}.jsonl"
        n = export_batch(client, client.pending.values(), path)
        files.append(BatchFile(what, client.provider.provider, path, n))
    return files


__all__ = [
    "BatchEvent",
    "BatchFile",
    "Pending",
    "Progress",
    "SessionResult",
    "export_batches",
    "pending",
    "run_session",
    "session_clients",
    "submit_batch",
]
