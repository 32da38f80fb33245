"""Batch files: export in each provider's batch format, import results into the cache.

Result files here are written by the tests in the providers' documented result formats;
their answers are the tests', not a model's.
"""

from __future__ import annotations

import asyncio
import json

import pytest

from cors.errors import ModelError
from cors.models import Message, ModelClient, ModelConfigError, Request, Settings, export_batch, import_batch_results, parse_model_spec
from cors.models.testing import ScriptedProvider

from .conftest import PLANTED_KEY
from .fake_server import anthropic_message, openai_chat

SCHEMA = {"type": "object", "properties": {"answer": {"type": "string"}}, "required": ["answer"], "additionalProperties": False}


def requests(n: int) -> list[Request]:
    return [Request((Message.user(f"question {i}"),), schema=SCHEMA, settings=Settings(max_tokens=50)) for i in range(n)]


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
        {"custom_id": ids[0], "result": {"type": "succeeded", "message": anthropic_message('{"answer": "zero"}')}},
        {"custom_id": ids[1], "result": {"type": "errored", "error": {"type": "error", "error": {"type": "api_error"}}}},
        {"custom_id": ids[2], "result": {"type": "succeeded", "message": anthropic_message('{"answer": "tw', stop_reason="max_tokens")}},
        {"custom_id": "f" * 64, "result": {"type": "succeeded", "message": anthropic_message('{"answer": "?"}')}},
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
        {"id": "b1", "custom_id": ids[0], "response": {"status_code": 200, "request_id": "r", "body": openai_chat('{"answer": "x"}')}, "error": None},
        {"id": "b2", "custom_id": ids[1], "response": {"status_code": 500, "request_id": "r", "body": {}}, "error": None},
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
