"""``cors bench run`` with a model, end to end: both SDKs against a loopback server in the
real wire formats, all four model-based planners on one environment, then a rerun that
sends nothing, and a batch export / import round trip of a whole run.

The answers come from ``scripted_answer`` below — a test's deterministic script keyed on a
hash of the prompt, never a model's answer.
"""

from __future__ import annotations

import hashlib
import json

import pytest
from typer.testing import CliRunner

from cors.cli import app
from tests.models.conftest import PLANTED_KEY
from tests.models.fake_server import Reply, anthropic_message, openai_chat

runner = CliRunner()
PLANNERS = "cors,absolute,direct,candidates"


def scripted_answer(schema: dict, text: str) -> str:
    """A deterministic scripted reply that fits ``schema``; varied by a hash of the prompt."""
    h = int(hashlib.sha256(text.encode()).hexdigest(), 16)
    props = schema["properties"]
    if "description" in props:
        return json.dumps({"description": "scripted description"})
    if "route" in props:
        return json.dumps({"reason": "scripted", "route": ["n0", "n1"]})  # not a route: a fallback
    choices = props["answer"]["enum"]
    return json.dumps({"reason": "scripted", "answer": choices[h % len(choices)]})


def _text(content) -> str:
    if isinstance(content, str):
        return content
    return "".join(block.get("text", "") for block in content if isinstance(block, dict))


def anthropic_handler(seen):
    body = seen.body
    schema = body["output_config"]["format"]["schema"]
    text = "".join(_text(m["content"]) for m in body["messages"])
    return Reply(200, anthropic_message(scripted_answer(schema, text), input_tokens=300, output_tokens=40))


def openai_handler(seen):
    body = seen.body
    schema = body["response_format"]["json_schema"]["schema"]
    text = "".join(_text(m["content"]) for m in body["messages"] if m["role"] == "user")
    return Reply(200, openai_chat(scripted_answer(schema, text), prompt_tokens=300, completion_tokens=40))


def bench(*args):
    return runner.invoke(app, ["bench", "run", "--planners", PLANNERS, "--envs", "supermarket", "-q", *args])


@pytest.mark.parametrize(
    ("spec", "handler", "env"),
    [
        ("anthropic:claude-haiku-4-5", anthropic_handler, {"ANTHROPIC_API_KEY": PLANTED_KEY}),
        ("openai:gpt-4o-mini", openai_handler, {"OPENAI_API_KEY": PLANTED_KEY}),
    ],
)
def test_a_model_run_completes_records_cost_and_a_rerun_sends_nothing(server, tmp_path, monkeypatch, spec, handler, env):
    for k, v in env.items():
        monkeypatch.setenv(k, v)
    server.handler = handler
    out, cache = tmp_path / "run", tmp_path / "cache.sqlite"
    result = bench("--model", spec, "--base-url", server.url, "--cache", str(cache), "--out", str(out))
    assert result.exit_code == 0, result.output
    sent = len(server.requests)
    assert sent > 0
    records = [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]
    by = {p: [r for r in records if r["planner"] == p] for p in PLANNERS.split(",")}
    assert all(len(rs) == 450 for rs in by.values()), {p: len(rs) for p, rs in by.items()}
    for r in records:
        assert r["model"] == spec and r["prompt_version"] and r["describer"] == "source"
        assert r["route"][0] == r["start"] and r["route"][-1] == r["goal"]
    # problems whose instructions agree (pairs with the same goal, the same phrasing) share
    # CoRS's questions through the cache: fewer calls than questions
    asked = sum(len(r["trace"]["judgments"]) for r in by["cors"])
    assert 0 < sum(r["trace"]["calls"] for r in by["cors"]) < asked
    assert all(r["status"] == "fallback_shortest" for r in by["direct"])  # n0, n1 is never a route
    summary = json.loads((out / "summary.json").read_text())["planners"]
    for p in PLANNERS.split(","):
        s = summary[p]["all"]
        assert s["calls"] > 0 and s["input_tokens"] > 0 and s["cost"] > 0, (p, s)
    assert summary["direct"]["all"]["fallback_shortest"] == 450
    # the key is on the wire, and nowhere on disk
    for path in [*out.iterdir(), cache]:
        assert PLANTED_KEY.encode() not in path.read_bytes(), path
    # a second identical run into a new directory is answered by the cache alone
    again = bench("--model", spec, "--base-url", server.url, "--cache", str(cache), "--out", str(tmp_path / "again"))
    assert again.exit_code == 0, again.output
    assert len(server.requests) == sent
    assert "0 calls sent" in again.stdout


def test_a_model_planner_without_a_model_is_a_one_line_error(tmp_path):
    result = bench("--out", str(tmp_path / "x"))
    assert result.exit_code == 2 and "need a model: add --model" in result.stderr


def test_dry_run_counts_calls_and_keeps_no_result(server, tmp_path):
    server.handler = anthropic_handler
    result = runner.invoke(app, ["bench", "run", "--planners", "cors,absolute", "--envs", "supermarket", "-q",
                                 "--model", "anthropic:claude-haiku-4-5", "--base-url", server.url,
                                 "--cache", str(tmp_path / "c.sqlite"), "--out", str(tmp_path / "run"), "--dry-run"])
    assert result.exit_code == 0, result.output
    assert "model calls would be sent" in result.stdout and "estimated cost $" in result.stdout
    assert server.requests == []
    assert not (tmp_path / "run").exists()  # no placeholder answer is kept anywhere


def _answer_batch(lines: list[dict], provider: str) -> list[dict]:
    """The provider's batch results for ``lines``, answered by the same script."""
    out = []
    for line in lines:
        if provider == "anthropic":
            params = line["params"]
            text = "".join(_text(m["content"]) for m in params["messages"])
            reply = scripted_answer(params["output_config"]["format"]["schema"], text)
            out.append({"custom_id": line["custom_id"],
                        "result": {"type": "succeeded", "message": anthropic_message(reply)}})
        else:
            body = line["body"]
            text = "".join(_text(m["content"]) for m in body["messages"] if m["role"] == "user")
            reply = scripted_answer(body["response_format"]["json_schema"]["schema"], text)
            out.append({"id": "b", "custom_id": line["custom_id"], "error": None,
                        "response": {"status_code": 200, "request_id": "r", "body": openai_chat(reply)}})
    return out


@pytest.mark.parametrize(("spec", "provider"), [("anthropic:claude-haiku-4-5", "anthropic"), ("openai:gpt-4o-mini", "openai")])
def test_batch_export_and_import_round_trip_a_whole_run(server, tmp_path, spec, provider):
    cache, out, batches = tmp_path / "c.sqlite", tmp_path / "run", tmp_path / "batches"
    common = ["--model", spec, "--base-url", server.url, "--cache", str(cache), "--out", str(out)]
    for round_ in range(1, 12):
        result = bench(*common, "--batch-export", str(batches))
        assert result.exit_code == 0, result.output
        file = batches / f"batch-{provider}.jsonl"
        lines = [json.loads(x) for x in file.read_text().splitlines()]
        if not lines:
            break
        answers = tmp_path / f"results-{round_}.jsonl"
        answers.write_text("".join(json.dumps(a) + "\n" for a in _answer_batch(lines, provider)))
        imported = runner.invoke(app, ["bench", "batch-import", str(answers), "--model", spec, "--cache", str(cache)])
        assert imported.exit_code == 0, imported.output
        assert f"{len(lines)} answers stored" in imported.stdout
    else:
        pytest.fail("the batch rounds did not finish")
    assert server.requests == []  # nothing went to the live endpoint
    records = (out / "results.jsonl").read_text().splitlines()
    assert len(records) == 4 * 450
    assert round_ >= 2  # CoRS's sort needs more than one round of answers


def test_a_vlm_describer_describes_rendered_images_and_the_judge_reads_its_texts(server, tmp_path, monkeypatch):
    pytest.importorskip("PIL")
    monkeypatch.setenv("ANTHROPIC_API_KEY", PLANTED_KEY)

    def handler(seen):
        body = seen.body
        if "description" in body["output_config"]["format"]["schema"]["properties"]:
            images = [b for m in body["messages"] for b in m["content"] if isinstance(b, dict) and b.get("type") == "image"]
            assert images and images[0]["source"]["media_type"] == "image/png"
            return Reply(200, anthropic_message(json.dumps({"description": f"scripted view of {len(images)} images"})))
        return anthropic_handler(seen)

    server.handler = handler
    out = tmp_path / "run"
    result = runner.invoke(app, ["bench", "run", "--planners", "cors", "--envs", "supermarket", "-q",
                                 "--model", "anthropic:claude-haiku-4-5", "--describer", "anthropic:claude-sonnet-4-5",
                                 "--base-url", server.url, "--cache", str(tmp_path / "c.sqlite"), "--out", str(out)])
    assert result.exit_code == 0, result.output
    describes = [r for r in server.requests if "description" in r.body["output_config"]["format"]["schema"]["properties"]]
    regions = sum(len(s.regions) for s in __import__("cors.benchmark", fromlist=["x"]).load_problem_set()
                  .environments["supermarket"].scenarios)
    # each region is described once for all its problems; scenarios that share an
    # arrangement show the same images, so they share the request through the cache
    assert 0 < len(describes) <= regions
    records = [json.loads(x) for x in (out / "results.jsonl").read_text().splitlines()]
    assert len(records) == 450
    assert all(r["describer"] == "anthropic:claude-sonnet-4-5" for r in records)
    assert all(set(r["texts"].values()) <= {f"scripted view of {n} images" for n in (1, 2, 3)} for r in records)
    judged = [r for r in server.requests if r not in describes]
    assert any("scripted view of" in json.dumps(r.body) for r in judged)


def test_batch_mode_submits_each_round_to_the_batch_endpoint_and_finishes_the_run(server, tmp_path, monkeypatch):
    monkeypatch.setenv("ANTHROPIC_API_KEY", PLANTED_KEY)
    batches: dict[str, list[dict]] = {}

    def status(bid, state):
        return {"id": bid, "type": "message_batch", "processing_status": state,
                "request_counts": {"processing": 0, "succeeded": len(batches[bid]), "errored": 0, "canceled": 0,
                                   "expired": 0},
                "created_at": "2026-01-01T00:00:00Z", "expires_at": "2026-01-02T00:00:00Z", "ended_at": None,
                "archived_at": None, "cancel_initiated_at": None,
                "results_url": f"{server.url}/v1/messages/batches/{bid}/results" if state == "ended" else None}

    def handle(seen):
        if seen.method == "POST" and seen.path == "/v1/messages/batches":
            bid = f"msgbatch_{len(batches) + 1}"
            batches[bid] = seen.body["requests"]
            return Reply(200, status(bid, "in_progress"))
        parts = seen.path.strip("/").split("/")
        if seen.method == "GET" and len(parts) == 4 and parts[3] in batches:
            return Reply(200, status(parts[3], "ended"))
        if seen.method == "GET" and len(parts) == 5 and parts[4] == "results":
            lines = _answer_batch(batches[parts[3]], "anthropic")
            return Reply(200, raw="".join(json.dumps(x) + "\n" for x in lines).encode())
        return Reply(404, {"type": "error", "error": {"type": "not_found_error", "message": seen.path}})

    server.handler = handle
    out = tmp_path / "run"
    result = runner.invoke(app, ["bench", "run", "--planners", "cors,absolute", "--envs", "restaurant", "-q",
                                 "--model", "anthropic:claude-haiku-4-5", "--base-url", server.url,
                                 "--cache", str(tmp_path / "c.sqlite"), "--out", str(out), "--batch",
                                 "--poll-interval", "0"])
    assert result.exit_code == 0, result.output
    assert len(batches) >= 2 and "batch round 2" in result.stdout
    assert not any(r.path == "/v1/messages" for r in server.requests)  # every answer came by batch
    assert len((out / "results.jsonl").read_text().splitlines()) == 2 * 450
