"""Batch files: pending requests out in a provider's batch format, its results into the cache.

Each line's ``custom_id`` is the request's cache key, so importing a results file fills the
cache and the next ordinary run answers every batched request from it without a call.

* Anthropic Message Batches: ``{"custom_id", "params"}`` per line; results carry
  ``{"custom_id", "result": {"type": "succeeded", "message": …}}``.
* OpenAI Batch API: ``{"custom_id", "method": "POST", "url": "/v1/chat/completions",
  "body"}``; output lines carry ``{"custom_id", "response": {"status_code", "body"}, "error"}``.

:func:`run_batch` also submits the file through the provider's batch endpoint, polls until
the batch ends and stores the answers.
"""

from __future__ import annotations

import json
import os
import tempfile
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from cors.errors import ModelError
from cors.models.client import ModelClient
from cors.models.errors import ModelConfigError
from cors.models.pricing import with_cost
from cors.models.types import Completion, Request, Usage

BATCH_DISCOUNT = 0.5
"""Both providers bill batched tokens at half the list price."""


@dataclass(frozen=True)
class BatchImport:
    """What importing a results file did: answers stored, lines that failed, ids not asked."""

    stored: int
    failed: int
    unknown: int
    not_storable: int = 0
    batch_id: str = ""


def _batch_provider(client: ModelClient):
    provider = client.provider
    if not hasattr(provider, "batch_line") or not hasattr(provider, "parse_batch_result"):
        raise ModelConfigError(f"{client.name} has no batch format (only anthropic and openai do)")
    return provider


def export_batch(client: ModelClient, requests: Iterable[Request], path: str | Path) -> int:
    """Write the requests that are not cached yet as a batch file; how many lines were written.

    Each distinct request is written once. The file is replaced atomically.
    """
    provider = _batch_provider(client)
    seen: set[str] = set()
    lines: list[str] = []
    for request in requests:
        key = client.key(request)
        if key in seen or client.has_usable(request, key):
            continue
        seen.add(key)
        lines.append(json.dumps(provider.batch_line(request, key), ensure_ascii=False))
    _write_atomic(Path(path), "".join(line + "\n" for line in lines))
    return len(lines)


def import_batch_results(
    client: ModelClient, path: str | Path, *, requests: Iterable[Request] | None = None
) -> BatchImport:
    """Store the answers of a provider's batch results file in ``client``'s cache.

    With ``requests``, only lines whose ``custom_id`` is the key of one of them are taken;
    others count as ``unknown``. Failed, refused or truncated answers are not stored.
    """
    provider = _batch_provider(client)
    if client.cache is None:
        raise ModelConfigError("importing batch results needs a client with a cache")
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise ModelError(f"cannot read the batch results file {path}: {exc}") from exc
    lines = []
    for number, raw in enumerate(text.splitlines(), 1):
        if not raw.strip():
            continue
        try:
            line = json.loads(raw)
            line["custom_id"]
        except (ValueError, KeyError, TypeError):
            raise ModelError(
                f"{path}:{number}: not a batch result line (JSON with a custom_id)"
            ) from None
        lines.append(line)
    wanted = None if requests is None else {client.key(r): r for r in requests}
    return _store(client, provider, lines, wanted)


def _store(
    client: ModelClient,
    provider,
    lines: Iterable[dict],
    wanted: dict[str, Request] | None,
    batch_id: str = "",
) -> BatchImport:
    """Store the answers of ``lines``. With the ``wanted`` requests known, only usable answers
    are stored (an unusable one is counted in ``client.rejected``, to be asked again); without
    them only complete ones, and the client ignores any that do not fit their schema."""
    cache = client.cache
    if cache is None:  # the callers refuse a client without one first
        raise ModelConfigError("storing batch results needs a client with a cache")
    stored = failed = unknown = not_storable = 0
    for line in lines:
        custom_id = line.get("custom_id")
        if not isinstance(custom_id, str) or (wanted is not None and custom_id not in wanted):
            unknown += 1  # a line with no (string) id is nobody's answer
            continue
        try:
            completion = provider.parse_batch_result(line)
        except (KeyError, TypeError, AttributeError):
            completion = None
        if completion is None:
            failed += 1
            continue
        completion = _discounted(completion, client)
        client.record_usage(completion.usage)
        client.stats.batched += 1
        if wanted is not None:
            problem = client.usable(wanted[custom_id], completion)[1]
            if problem is not None:
                client.stats.unusable += 1
                client.rejected.setdefault(custom_id, []).append(problem)
                not_storable += 1
                continue
        if cache.put(custom_id, client.provider.provider, client.provider.model, completion):
            stored += 1
        else:
            not_storable += 1
    return BatchImport(stored, failed, unknown, not_storable, batch_id)


async def run_batch(
    client: ModelClient,
    requests: Iterable[Request],
    *,
    poll_interval: float = 60.0,
    max_wait: float = 24 * 3600.0,
) -> BatchImport:
    """Submit the uncached ``requests`` as one batch, poll until it ends, store the answers.

    Waits ``poll_interval`` seconds between polls (with the client's sleep function). A
    batch still running after ``max_wait`` seconds raises :class:`ModelError` naming its id;
    its results can be downloaded later and loaded with :func:`import_batch_results`.
    The spend cap applies to the batch's worst-case cost at the batch price.
    """
    provider = _batch_provider(client)
    if not hasattr(provider, "submit_batch"):
        raise ModelConfigError(f"{client.name} cannot submit batches")
    if client.cache is None:
        raise ModelConfigError("a batch needs a client with a cache to keep its answers")
    if client.dry_run:
        raise ModelConfigError(
            "a dry run submits no batch; export the requests with export_batch instead"
        )
    pending: dict[str, Request] = {}
    for request in requests:
        key = client.key(request)
        if key not in pending and not client.has_usable(request, key):
            pending[key] = request
    if not pending:
        return BatchImport(0, 0, 0)
    if client.spend is not None:
        worst = sum(client.estimate_cost(r) or 0.0 for r in pending.values()) * BATCH_DISCOUNT
        client.spend.check(
            worst, client.name, f"a batch of {len(pending)} requests (nothing was submitted)"
        )
    lines = [provider.batch_line(r, key) for key, r in pending.items()]
    batch_id = await provider.submit_batch(lines)
    waited = 0.0
    while True:
        done, status = await provider.poll_batch(batch_id)
        if done:
            break
        if waited >= max_wait:
            raise ModelError(
                f"batch {batch_id} is still {status} after {waited:g} s; "
                "download its results later "
                "and load them with import_batch_results"
            )
        await client._sleep(poll_interval)
        waited += poll_interval
    return _store(client, provider, await provider.batch_results(batch_id), pending, batch_id)


def _discounted(completion: Completion, client: ModelClient) -> Completion:
    usage = with_cost(completion.usage, client.price)
    cost = None if usage.cost is None else usage.cost * BATCH_DISCOUNT
    usage = Usage(
        usage.input_tokens,
        usage.output_tokens,
        usage.cache_read_tokens,
        usage.cache_write_tokens,
        cost,
    )
    return Completion(completion.text, completion.stop_reason, usage, completion.model)


def _write_atomic(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.name + ".", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
