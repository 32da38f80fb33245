"""``cors bench run`` with a model, end to end: both SDKs against a loopback server in the
real wire formats, all four model-based planners on one environment, then a rerun that
sends nothing, and a batch export / import round trip of a whole run.

The answers come from ``scripted_answer`` (tests/models/fake_server.py) — a test's deterministic script keyed on a
hash of the prompt, never a model's answer.
"""

from __future__ import annotations

import hashlib
import json

import pytest
from typer.testing import CliRunner

from cors.cli import app
from tests.models.conftest import PLANTED_KEY, another_process_holding_the_run_lock
from tests.models.fake_server import (
    Faults,
    Reply,
    anthropic_batch_handler,
    anthropic_handler,
    anthropic_message,
    openai_chat,
    openai_handler,
    request_schema,
    scripted_answer,
    text_of,
)

runner = CliRunner()
PLANNERS = "cors,absolute,direct,candidates"


def only_problems(monkeypatch, ids) -> None:
    """Make every ``cors bench run`` of this test a partial run on ``ids`` (its ``--problems``),
    through the real problem set and selection; the other commands are left as they are."""
    globs = ",".join(ids)
    plain = runner.invoke

    def invoke(cli, args, *rest, **kw):
        if list(args[:2]) == ["bench", "run"]:
            args = [*args, "--problems", globs]
        return plain(cli, args, *rest, **kw)

    monkeypatch.setattr(runner, "invoke", invoke)


def scenario_subset(monkeypatch, env: str, per_type: int = 1):
    """Run only the first ``per_type`` scenarios of each problem type of ``env`` (whole
    scenarios: every pair and instruction of each, so that questions are shared through the
    cache as in a full run); the number of problems. The full environment runs in
    benchmarks/fault_soak.py; here it would only repeat the same paths."""
    from cors.benchmark import load_problem_set

    full = load_problem_set()
    chosen: dict[str, list[str]] = {}
    for p in full.problems:
        ids = chosen.setdefault(p.scenario.type, [])
        if p.env == env and p.scenario.id not in ids and len(ids) < per_type:
            ids.append(p.scenario.id)
    keep = [sid for ids in chosen.values() for sid in ids]
    only_problems(monkeypatch, [f"{sid}/*" for sid in keep])
    return sum(p.scenario.id in keep for p in full.problems)


@pytest.fixture
def supermarket(monkeypatch):
    """One scenario of each problem type of the supermarket (4 × 50 problems)."""
    return scenario_subset(monkeypatch, "supermarket")


def bench(*args):
    return runner.invoke(
        app, ["bench", "run", "--planners", PLANNERS, "--envs", "supermarket", "-q", *args]
    )


@pytest.mark.parametrize(
    ("spec", "handler", "env"),
    [
        ("anthropic:claude-haiku-4-5", anthropic_handler, {"ANTHROPIC_API_KEY": PLANTED_KEY}),
        ("openai:gpt-4o-mini", openai_handler, {"OPENAI_API_KEY": PLANTED_KEY}),
    ],
)
def test_a_model_run_completes_records_cost_and_a_rerun_sends_nothing(
    server, tmp_path, monkeypatch, spec, handler, env, supermarket
):
    for k, v in env.items():
        monkeypatch.setenv(k, v)
    server.handler = handler
    out, cache = tmp_path / "run", tmp_path / "cache.sqlite"
    # a credential in the base URL (userinfo, sent as basic auth) is planted too
    url_with_key = server.url.replace("http://", f"http://cors:{PLANTED_KEY}@")
    result = bench(
        "--model", spec, "--base-url", url_with_key, "--cache", str(cache), "--out", str(out)
    )
    assert result.exit_code == 0, result.output
    assert PLANTED_KEY not in result.output
    assert json.loads((out / "run.json").read_text())["settings"]["base_url"] == server.url
    sent = len(server.requests)
    assert sent > 0
    records = [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]
    by = {p: [r for r in records if r["planner"] == p] for p in PLANNERS.split(",")}
    assert all(len(rs) == supermarket for rs in by.values()), {p: len(rs) for p, rs in by.items()}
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
    assert summary["direct"]["all"]["fallback_shortest"] == supermarket
    # the key is on the wire, and nowhere on disk
    for path in [*out.iterdir(), cache]:
        assert PLANTED_KEY.encode() not in path.read_bytes(), path
    # a second identical run into a new directory is answered by the cache alone
    again = bench(
        "--model",
        spec,
        "--base-url",
        url_with_key,
        "--cache",
        str(cache),
        "--out",
        str(tmp_path / "again"),
    )
    assert again.exit_code == 0, again.output
    assert len(server.requests) == sent
    assert "0 calls sent" in again.stdout


def test_a_model_planner_without_a_model_is_a_one_line_error(tmp_path):
    result = bench("--out", str(tmp_path / "x"))
    assert result.exit_code == 2 and "need a model: add --model" in result.stderr


def test_dry_run_counts_calls_and_keeps_no_result(server, tmp_path):
    server.handler = anthropic_handler
    result = runner.invoke(
        app,
        [
            "bench",
            "run",
            "--planners",
            "cors,absolute",
            "--envs",
            "supermarket",
            "-q",
            "--model",
            "anthropic:claude-haiku-4-5",
            "--base-url",
            server.url,
            "--cache",
            str(tmp_path / "c.sqlite"),
            "--out",
            str(tmp_path / "run"),
            "--dry-run",
        ],
    )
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
            text = "".join(text_of(m["content"]) for m in params["messages"])
            reply = scripted_answer(params["output_config"]["format"]["schema"], text)
            out.append(
                {
                    "custom_id": line["custom_id"],
                    "result": {"type": "succeeded", "message": anthropic_message(reply)},
                }
            )
        else:
            body = line["body"]
            text = "".join(text_of(m["content"]) for m in body["messages"] if m["role"] == "user")
            reply = scripted_answer(body["response_format"]["json_schema"]["schema"], text)
            out.append(
                {
                    "id": "b",
                    "custom_id": line["custom_id"],
                    "error": None,
                    "response": {"status_code": 200, "request_id": "r", "body": openai_chat(reply)},
                }
            )
    return out


@pytest.mark.parametrize(
    ("spec", "provider"),
    [("anthropic:claude-haiku-4-5", "anthropic"), ("openai:gpt-4o-mini", "openai")],
)
def test_batch_export_and_import_round_trip_a_whole_run(
    server, tmp_path, spec, provider, supermarket
):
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
        imported = runner.invoke(
            app, ["bench", "batch-import", str(answers), "--model", spec, "--cache", str(cache)]
        )
        assert imported.exit_code == 0, imported.output
        assert f"{len(lines)} answers stored" in imported.stdout
    else:
        pytest.fail("the batch rounds did not finish")
    assert server.requests == []  # nothing went to the live endpoint
    records = (out / "results.jsonl").read_text().splitlines()
    assert len(records) == 4 * supermarket
    assert round_ >= 2  # CoRS's sort needs more than one round of answers


def test_a_vlm_describer_describes_rendered_images_and_the_judge_reads_its_texts(
    server, tmp_path, monkeypatch
):
    """The describer renders in the run (no ``--images``) and describes each region once for
    all the problems that show it: one scenario, all its 50 problems (rendering is the cost,
    and what more scenarios add is more of the same images; the batch rounds over rendered
    images are tests/models/test_describe_batch.py's)."""
    pytest.importorskip("PIL")
    only_problems(monkeypatch, ["supermarket-v2/s1/*"])
    n = 50
    monkeypatch.setenv("ANTHROPIC_API_KEY", PLANTED_KEY)

    def handler(seen):
        body = seen.body
        if "description" in body["output_config"]["format"]["schema"]["properties"]:
            images = [
                b
                for m in body["messages"]
                for b in m["content"]
                if isinstance(b, dict) and b.get("type") == "image"
            ]
            assert images and images[0]["source"]["media_type"] == "image/png"
            return Reply(
                200,
                anthropic_message(
                    json.dumps({"description": f"scripted view of {len(images)} images"})
                ),
            )
        return anthropic_handler(seen)

    server.handler = handler
    out = tmp_path / "run"
    result = runner.invoke(
        app,
        [
            "bench",
            "run",
            "--planners",
            "cors",
            "--envs",
            "supermarket",
            "-q",
            "--model",
            "anthropic:claude-haiku-4-5",
            "--describer",
            "anthropic:claude-sonnet-4-5",
            "--base-url",
            server.url,
            "--cache",
            str(tmp_path / "c.sqlite"),
            "--out",
            str(out),
        ],
    )
    assert result.exit_code == 0, result.output
    describes = [
        r
        for r in server.requests
        if "description" in r.body["output_config"]["format"]["schema"]["properties"]
    ]
    from cors.benchmark import load_problem_set

    records = [json.loads(x) for x in (out / "results.jsonl").read_text().splitlines()]
    ran = {r["scenario"] for r in records}
    scenarios = {
        p.scenario.id: p.scenario for p in load_problem_set().problems if p.scenario.id in ran
    }
    regions = sum(len(s.regions) for s in scenarios.values())
    # each region is described once for all its problems; scenarios that share an
    # arrangement show the same images, so they share the request through the cache
    assert 0 < len(describes) <= regions
    assert len(records) == n
    assert all(r["describer"] == "anthropic:claude-sonnet-4-5" for r in records)
    assert all(
        set(r["texts"].values()) <= {f"scripted view of {n} images" for n in (1, 2, 3)}
        for r in records
    )
    judged = [r for r in server.requests if r not in describes]
    assert any("scripted view of" in json.dumps(r.body) for r in judged)


def test_batch_mode_submits_each_round_to_the_batch_endpoint_and_finishes_the_run(
    server, tmp_path, monkeypatch
):
    n = scenario_subset(monkeypatch, "restaurant")
    monkeypatch.setenv("ANTHROPIC_API_KEY", PLANTED_KEY)
    server.handler = handle = anthropic_batch_handler(
        server.url, lambda lines: _answer_batch(lines, "anthropic")
    )
    batches = handle.batches
    out = tmp_path / "run"
    result = runner.invoke(
        app,
        [
            "bench",
            "run",
            "--planners",
            "cors,absolute",
            "--envs",
            "restaurant",
            "-q",
            "--model",
            "anthropic:claude-haiku-4-5",
            "--base-url",
            server.url,
            "--cache",
            str(tmp_path / "c.sqlite"),
            "--out",
            str(out),
            "--batch",
            "--poll-interval",
            "0",
        ],
    )
    assert result.exit_code == 0, result.output
    assert len(batches) >= 2 and "batch round 2" in result.stdout
    assert not any(r.path == "/v1/messages" for r in server.requests)  # every answer came by batch
    assert len((out / "results.jsonl").read_text().splitlines()) == 2 * n


def _cache_entries(path) -> list[dict]:
    import sqlite3

    db = sqlite3.connect(path)
    try:
        return [json.loads(row[0]) for row in db.execute("SELECT response FROM responses")]
    finally:
        db.close()


def unusable_entries(cache_path, schemas) -> list[dict]:
    """Cache entries that are not a complete JSON answer fitting one of ``schemas``."""
    import jsonschema

    validators = [jsonschema.Draft202012Validator(s) for s in schemas]
    bad = []
    for entry in _cache_entries(cache_path):
        try:
            value = json.loads(entry["text"])
        except ValueError:
            bad.append(entry)
            continue
        if entry["stop_reason"] != "end" or not any(v.is_valid(value) for v in validators):
            bad.append(entry)
    return bad


@pytest.fixture
def few_problems(monkeypatch):
    """``cors bench run`` on every 10th supermarket problem (45), to keep the fault tests fast."""
    from cors.benchmark import load_problem_set

    subset = [p for p in load_problem_set().problems if p.env == "supermarket"][::10]
    only_problems(monkeypatch, [p.id for p in subset])
    return subset


def fault_run(server, tmp_path, planners="absolute,direct"):
    return [
        "bench",
        "run",
        "--planners",
        planners,
        "--envs",
        "supermarket",
        "-q",
        "--model",
        "anthropic:claude-haiku-4-5",
        "--base-url",
        server.url,
        "--cache",
        str(tmp_path / "c.sqlite"),
        "--out",
        str(tmp_path / "run"),
        "--retry-delay",
        "0",
        "--retry-pause",
        "0",
    ]


def current(out) -> dict:
    return {
        (r["planner"], r["id"]): r
        for r in map(json.loads, (out / "results.jsonl").read_text().splitlines())
    }


def test_a_run_through_faults_finishes_and_caches_no_unusable_answer(
    server, tmp_path, monkeypatch, few_problems
):
    # the soak in small: 30 % of requests 429/529/500 (retry-after-ms 1), every 7th
    # answer cut off at max_tokens and every 11th not JSON (benchmarks/fault_soak.py: full size)
    monkeypatch.setenv("ANTHROPIC_API_KEY", PLANTED_KEY)
    server.handler = anthropic_handler
    server.faults = Faults(rate=0.3, truncate_every=7, non_json_every=11, seed=5)
    first = runner.invoke(app, fault_run(server, tmp_path))
    assert first.exit_code == 0, first.output
    records = current(tmp_path / "run")
    assert len(records) == 2 * 45 and all(r["status"] != "error" for r in records.values())
    injected = server.faults.injected
    assert injected["status"] > 0 and injected["truncated"] > 0 and injected["non_json"] > 0
    assert (
        unusable_entries(tmp_path / "c.sqlite", [request_schema(s.body) for s in server.requests])
        == []
    )
    # what was asked again is told: retries, and unusable answers that were asked again
    assert "retries" in first.stdout and "unusable answers asked again" in first.stdout
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert summary["failed"] == {} and summary["planners"]["absolute"]["all"]["n"] == 45


def test_problems_whose_requests_keep_failing_are_errors_and_the_next_run_retries_exactly_them(
    server, tmp_path, monkeypatch, few_problems
):
    monkeypatch.setenv("ANTHROPIC_API_KEY", PLANTED_KEY)
    broken = {"on": True}

    def handler(
        seen,
    ):  # a quarter of Direct planning's requests (by a hash of the prompt) fail while broken
        text = "".join(text_of(m["content"]) for m in seen.body["messages"])
        if broken["on"] and hashlib.sha256(text.encode()).digest()[0] % 4 == 0:
            return Reply(500, {"type": "error", "error": {"type": "api_error", "message": "down"}})
        return anthropic_handler(seen)

    server.handler = handler
    first = runner.invoke(app, fault_run(server, tmp_path, "direct"))
    assert first.exit_code == 3, first.output
    assert "problems still failed" in first.stderr and "run the same command again" in first.stderr
    errors = {k for k, r in current(tmp_path / "run").items() if r["status"] == "error"}
    assert errors and all("HTTP 500" in current(tmp_path / "run")[k]["error"] for k in errors)
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert summary["failed"] == {"direct": len(errors)}
    assert summary["planners"]["direct"]["all"]["n"] == 45 - len(
        errors
    )  # errors count in no metric
    broken["on"] = False
    sent = len(server.requests)
    second = runner.invoke(app, fault_run(server, tmp_path, "direct"))
    assert second.exit_code == 0, second.output
    assert f"{len(errors)} records written, {45 - len(errors)} already done" in second.stdout
    assert len(server.requests) - sent == len(
        errors
    )  # exactly the failed problems were asked again
    assert all(r["status"] != "error" for r in current(tmp_path / "run").values())


def test_two_runs_on_one_out_the_second_stops_at_once(server, tmp_path, monkeypatch):
    out = tmp_path / "run"
    server.handler = anthropic_handler
    monkeypatch.setenv("ANTHROPIC_API_KEY", PLANTED_KEY)
    with another_process_holding_the_run_lock(out) as holder:
        second = runner.invoke(
            app,
            [
                "bench",
                "run",
                "--planners",
                "absolute",
                "--envs",
                "supermarket",
                "-q",
                "--model",
                "anthropic:claude-haiku-4-5",
                "--base-url",
                server.url,
                "--cache",
                str(tmp_path / "c.sqlite"),
                "--out",
                str(out),
            ],
        )
        assert second.exit_code == 2
        assert f"in use by another run (process {holder.pid} on " in second.stderr
        assert server.requests == [] and not (out / "results.jsonl").exists()
