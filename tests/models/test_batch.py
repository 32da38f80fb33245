"""Batch files: export in each provider's batch format, import results into the cache.

Result files here are written by the tests in the providers' documented result formats;
their answers are the tests', not a model's.
"""

from __future__ import annotations

import asyncio
import json

import pytest

from cors.errors import ModelError
from cors.models import (
    Message,
    ModelClient,
    ModelConfigError,
    Request,
    Settings,
    SpendLimitReached,
    export_batch,
    import_batch_results,
    parse_model_spec,
    run_batch,
)
from cors.models.testing import ScriptedProvider

from .conftest import PLANTED_KEY
from .fake_server import FakeServer, Reply, anthropic_message, openai_chat

SCHEMA = {
    "type": "object",
    "properties": {"answer": {"type": "string"}},
    "required": ["answer"],
    "additionalProperties": False,
}


def requests(n: int) -> list[Request]:
    return [
        Request((Message.user(f"question {i}"),), schema=SCHEMA, settings=Settings(max_tokens=50))
        for i in range(n)
    ]


def client(spec: str, tmp_path) -> ModelClient:
    provider = parse_model_spec(spec, api_key=PLANTED_KEY, base_url="http://127.0.0.1:9/v1")
    return ModelClient(provider, cache=tmp_path / "cache.sqlite", dry_run=True)


def read_lines(path) -> list[dict]:
    return [json.loads(line) for line in path.read_text().splitlines()]


def test_anthropic_batch_lines(tmp_path):
    c = client("anthropic:claude-haiku-4-5", tmp_path)
    reqs = requests(3)
    assert export_batch(c, reqs + reqs[:1], tmp_path / "b.jsonl") == 3  # each distinct request once
    lines = read_lines(tmp_path / "b.jsonl")
    assert [set(line) for line in lines] == [{"custom_id", "params"}] * 3
    assert [line["custom_id"] for line in lines] == [c.key(r) for r in reqs]
    params = lines[0]["params"]
    assert params["model"] == "claude-haiku-4-5" and params["max_tokens"] == 50
    assert params["messages"][0]["content"][0]["text"] == "question 0"
    assert params["output_config"]["format"]["schema"] == SCHEMA


def test_openai_batch_lines(tmp_path):
    c = client("openai:gpt-4o-mini", tmp_path)
    export_batch(c, requests(2), tmp_path / "b.jsonl")
    lines = read_lines(tmp_path / "b.jsonl")
    for line, r in zip(lines, requests(2)):
        assert line["custom_id"] == c.key(r)
        assert (line["method"], line["url"]) == ("POST", "/v1/chat/completions")
        assert line["body"]["model"] == "gpt-4o-mini"
        assert line["body"]["response_format"]["json_schema"]["schema"] == SCHEMA


def test_anthropic_results_fill_the_cache_and_the_next_run_sends_nothing(tmp_path):
    c = client("anthropic:claude-haiku-4-5", tmp_path)
    reqs = requests(3)
    export_batch(c, reqs, tmp_path / "b.jsonl")
    ids = [line["custom_id"] for line in read_lines(tmp_path / "b.jsonl")]
    results = [
        {
            "custom_id": ids[0],
            "result": {"type": "succeeded", "message": anthropic_message('{"answer": "zero"}')},
        },
        {
            "custom_id": ids[1],
            "result": {
                "type": "errored",
                "error": {"type": "error", "error": {"type": "api_error"}},
            },
        },
        {
            "custom_id": ids[2],
            "result": {
                "type": "succeeded",
                "message": anthropic_message('{"answer": "tw', stop_reason="max_tokens"),
            },
        },
        {
            "custom_id": "f" * 64,
            "result": {"type": "succeeded", "message": anthropic_message('{"answer": "?"}')},
        },
    ]
    (tmp_path / "r.jsonl").write_text("".join(json.dumps(r) + "\n" for r in results))
    report = import_batch_results(c, tmp_path / "r.jsonl", requests=reqs)
    assert (report.stored, report.failed, report.unknown, report.not_storable) == (1, 1, 1, 1)
    live = ModelClient(ScriptedProvider([]), cache=c.cache)  # a call would raise
    live.provider.model, live.provider.provider = c.provider.model, c.provider.provider
    live.provider.base_url = c.provider.base_url
    response = asyncio.run(live.generate(reqs[0]))
    assert response.cached and response.answer == {"answer": "zero"}
    assert export_batch(c, reqs, tmp_path / "b2.jsonl") == 2  # only the unanswered remain


def test_openai_results_are_imported(tmp_path):
    c = client("openai:gpt-4o-mini", tmp_path)
    reqs = requests(2)
    export_batch(c, reqs, tmp_path / "b.jsonl")
    ids = [line["custom_id"] for line in read_lines(tmp_path / "b.jsonl")]
    results = [
        {
            "id": "b1",
            "custom_id": ids[0],
            "response": {
                "status_code": 200,
                "request_id": "r",
                "body": openai_chat('{"answer": "x"}'),
            },
            "error": None,
        },
        {
            "id": "b2",
            "custom_id": ids[1],
            "response": {"status_code": 500, "request_id": "r", "body": {}},
            "error": None,
        },
    ]
    (tmp_path / "r.jsonl").write_text("\n".join(json.dumps(r) for r in results))
    report = import_batch_results(c, tmp_path / "r.jsonl")
    assert (report.stored, report.failed) == (1, 1)
    assert ids[0] in c.cache and ids[1] not in c.cache
    stored = c.cache.get(ids[0])
    assert stored.usage.cost == pytest.approx((100 * 0.15 + 20 * 0.60) / 1e6 * 0.5)  # batch price


def test_a_broken_results_file_names_the_line(tmp_path):
    c = client("openai:gpt-4o-mini", tmp_path)
    (tmp_path / "r.jsonl").write_text('{"custom_id": "a", "response": null}\nnot json\n')
    with pytest.raises(ModelError, match=r"r.jsonl:2: not a batch result line"):
        import_batch_results(c, tmp_path / "r.jsonl")


def test_a_provider_without_a_batch_format_is_refused(tmp_path):
    with pytest.raises(ModelConfigError, match="no batch format"):
        export_batch(ModelClient(ScriptedProvider([])), requests(1), tmp_path / "b.jsonl")


def test_a_dry_run_collects_the_requests_to_batch(tmp_path):
    c = client("anthropic:claude-haiku-4-5", tmp_path)
    reqs = requests(2)

    async def ask():
        for r in reqs + reqs:
            await c.generate(r)

    asyncio.run(ask())
    assert list(c.pending) == [c.key(r) for r in reqs]
    assert export_batch(c, c.pending.values(), tmp_path / "b.jsonl") == 2


# -- submitting through the batch endpoints (a loopback server plays the provider) ------------------------


class Waits:
    def __init__(self) -> None:
        self.waits: list[float] = []

    async def __call__(self, seconds: float) -> None:
        self.waits.append(seconds)


@pytest.fixture
def batch_server():
    srv = FakeServer().start()
    yield srv
    srv.stop()


def test_run_batch_through_the_anthropic_batch_endpoints(batch_server, tmp_path):
    srv = batch_server
    submitted: list[dict] = []
    polls = {"n": 0}

    def handle(seen):
        if seen.method == "POST" and seen.path == "/v1/messages/batches":
            submitted.extend(seen.body["requests"])
            return Reply(200, batch("in_progress"))
        if seen.method == "GET" and seen.path == "/v1/messages/batches/msgbatch_1":
            polls["n"] += 1
            return Reply(200, batch("in_progress" if polls["n"] < 3 else "ended"))
        if seen.method == "GET" and seen.path == "/v1/messages/batches/msgbatch_1/results":
            lines = [
                {
                    "custom_id": r["custom_id"],
                    "result": {
                        "type": "succeeded",
                        "message": {
                            **anthropic_message('{"answer": "batched"}'),
                            "id": "msg_" + r["custom_id"][:8],
                        },
                    },
                }
                for r in submitted
            ]
            return Reply(200, raw="".join(json.dumps(x) + "\n" for x in lines).encode())
        return Reply(
            404, {"type": "error", "error": {"type": "not_found_error", "message": seen.path}}
        )

    def batch(status):
        return {
            "id": "msgbatch_1",
            "type": "message_batch",
            "processing_status": status,
            "request_counts": {
                "processing": 0,
                "succeeded": 2,
                "errored": 0,
                "canceled": 0,
                "expired": 0,
            },
            "created_at": "2026-01-01T00:00:00Z",
            "expires_at": "2026-01-02T00:00:00Z",
            "ended_at": None,
            "archived_at": None,
            "cancel_initiated_at": None,
            "results_url": f"{srv.url}/v1/messages/batches/msgbatch_1/results"
            if status == "ended"
            else None,
        }

    srv.handler = handle
    waits = Waits()
    provider = parse_model_spec("anthropic:claude-haiku-4-5", api_key=PLANTED_KEY, base_url=srv.url)
    c = ModelClient(provider, cache=tmp_path / "cache.sqlite", sleep=waits)
    report = asyncio.run(run_batch(c, requests(2), poll_interval=5.0))
    assert (report.stored, report.failed, report.batch_id) == (2, 0, "msgbatch_1")
    assert [r["custom_id"] for r in submitted] == [c.key(r) for r in requests(2)]
    assert waits.waits == [5.0, 5.0]  # polled three times
    before = len(srv.requests)
    responses = asyncio.run(_all(c, requests(2)))
    assert all(r.cached and r.answer == {"answer": "batched"} for r in responses)
    assert len(srv.requests) == before  # answered from the cache
    assert asyncio.run(run_batch(c, requests(2))).stored == 0  # nothing left to submit


async def _all(c, reqs):
    return [await c.generate(r) for r in reqs]


def test_run_batch_through_the_openai_batch_endpoints(batch_server, tmp_path):
    srv = batch_server
    uploaded: list[dict] = []

    def handle(seen):
        if seen.method == "POST" and seen.path == "/v1/files":
            text = seen.body if isinstance(seen.body, str) else json.dumps(seen.body)
            uploaded.extend(
                json.loads(line) for line in text.splitlines() if line.startswith('{"custom_id"')
            )
            return Reply(
                200,
                {
                    "id": "file-in",
                    "object": "file",
                    "bytes": 1,
                    "created_at": 0,
                    "filename": "cors-batch.jsonl",
                    "purpose": "batch",
                    "status": "processed",
                },
            )
        if seen.method == "POST" and seen.path == "/v1/batches":
            assert (
                seen.body["input_file_id"] == "file-in"
                and seen.body["endpoint"] == "/v1/chat/completions"
            )
            return Reply(200, batch("validating", None))
        if seen.method == "GET" and seen.path == "/v1/batches/batch_1":
            return Reply(200, batch("completed", "file-out"))
        if seen.method == "GET" and seen.path == "/v1/files/file-out/content":
            lines = [
                {
                    "id": "r",
                    "custom_id": u["custom_id"],
                    "error": None,
                    "response": {
                        "status_code": 200,
                        "request_id": "q",
                        "body": openai_chat('{"answer": "batched"}'),
                    },
                }
                for u in uploaded
            ]
            return Reply(200, raw="".join(json.dumps(x) + "\n" for x in lines).encode())
        return Reply(
            404, {"error": {"message": seen.path, "type": "invalid_request_error", "code": None}}
        )

    def batch(status, output):
        return {
            "id": "batch_1",
            "object": "batch",
            "endpoint": "/v1/chat/completions",
            "input_file_id": "file-in",
            "completion_window": "24h",
            "status": status,
            "created_at": 0,
            "output_file_id": output,
        }

    srv.handler = handle
    provider = parse_model_spec("openai:gpt-4o-mini", api_key=PLANTED_KEY, base_url=srv.url + "/v1")
    c = ModelClient(provider, cache=tmp_path / "cache.sqlite", sleep=Waits())
    report = asyncio.run(run_batch(c, requests(3)))
    assert (report.stored, report.failed) == (3, 0)
    assert [u["custom_id"] for u in uploaded] == [c.key(r) for r in requests(3)]
    assert all(u["url"] == "/v1/chat/completions" for u in uploaded)
    assert c.stats.batched == 3 and c.stats.calls == 0
    for path in tmp_path.rglob("*"):
        assert PLANTED_KEY.encode() not in path.read_bytes()


def test_run_batch_respects_the_spend_cap(tmp_path):
    provider = parse_model_spec(
        "anthropic:claude-haiku-4-5", api_key=PLANTED_KEY, base_url="http://127.0.0.1:9"
    )
    c = ModelClient(provider, cache=tmp_path / "c.sqlite", spend_cap=1e-6)
    with pytest.raises(SpendLimitReached, match="nothing was submitted"):
        asyncio.run(run_batch(c, requests(2)))


def test_batched_answers_that_stay_unusable_end_in_the_fallback_and_are_never_stored(
    batch_server, tmp_path
):
    srv = batch_server
    batches: dict[str, list[dict]] = {}

    def status(bid, state):
        return {
            "id": bid,
            "type": "message_batch",
            "processing_status": state,
            "request_counts": {
                "processing": 0,
                "succeeded": 1,
                "errored": 0,
                "canceled": 0,
                "expired": 0,
            },
            "created_at": "2026-01-01T00:00:00Z",
            "expires_at": "2026-01-02T00:00:00Z",
            "ended_at": None,
            "archived_at": None,
            "cancel_initiated_at": None,
            "results_url": f"{srv.url}/v1/messages/batches/{bid}/results"
            if state == "ended"
            else None,
        }

    def handle(seen):  # every batched answer is cut off at max_tokens
        if seen.method == "POST" and seen.path == "/v1/messages/batches":
            bid = f"msgbatch_{len(batches) + 1}"
            batches[bid] = seen.body["requests"]
            return Reply(200, status(bid, "ended"))
        parts = seen.path.strip("/").split("/")
        if parts[-1] == "results":
            lines = [
                {
                    "custom_id": r["custom_id"],
                    "result": {
                        "type": "succeeded",
                        "message": anthropic_message('{"answer": "cut', stop_reason="max_tokens"),
                    },
                }
                for r in batches[parts[3]]
            ]
            return Reply(200, raw="".join(json.dumps(x) + "\n" for x in lines).encode())
        return Reply(200, status(parts[3], "ended"))

    srv.handler = handle
    provider = parse_model_spec("anthropic:claude-haiku-4-5", api_key=PLANTED_KEY, base_url=srv.url)
    c = ModelClient(provider, cache=tmp_path / "cache.sqlite", defer=True, sleep=Waits())
    (request,) = requests(1)
    for _ in range(3):  # asked once and twice more, each in a batch of its own
        with pytest.raises(ModelError):
            asyncio.run(c.generate(request))
        pending = list(c.pending.values())
        c.pending.clear()
        assert asyncio.run(run_batch(c, pending, poll_interval=0)).not_storable == 1
    response = asyncio.run(c.generate(request))  # no fourth batch: this run takes the fallback
    assert response.answer is None and "cut off at max_tokens" in response.parse_error
    assert len(response.rejected) == 2 and len(batches) == 3
    assert len(c.cache) == 0
