"""The online track with a model judge (the loopback fake server, never a real model): the
CoRS rows ask it, their labels say no upper bound, and a second run is answered from the
cache."""

from __future__ import annotations

import json

from typer.testing import CliRunner

from cors.cli import app
from tests.models.conftest import PLANTED_KEY
from tests.models.fake_server import anthropic_handler

runner = CliRunner()


def test_the_online_track_with_a_model_asks_it_and_labels_its_rows_as_the_models(
    server, tmp_path, monkeypatch
):
    monkeypatch.setenv("ANTHROPIC_API_KEY", PLANTED_KEY)
    server.handler = anthropic_handler
    out, cache = tmp_path / "online", tmp_path / "cache.sqlite"
    args = [
        "bench", "run", "--track", "online", "--planners", "cors-online,cors-scratch",
        "--envs", "hospital-v2", "--sample", "0.02", "--model", "anthropic:claude-haiku-4-5",
        "--base-url", server.url, "--cache", str(cache), "--out", str(out), "-q",
    ]  # fmt: skip
    first = runner.invoke(app, args)
    assert first.exit_code == 0, first.output
    assert PLANTED_KEY not in first.output
    sent = len(server.requests)
    assert sent > 0
    records = [json.loads(x) for x in (out / "online-results.jsonl").read_text().splitlines()]
    assert records and not any(r["upper_bound"] for r in records)
    assert {r["label"] for r in records} == {
        "CoRS online (incremental)",
        "CoRS re-planned from scratch",
    }
    asked = [r for r in records if r["observed"] and r["questions_update"]]
    assert asked and any(r["calls_update"] for r in asked)
    assert PLANTED_KEY not in (out / "online-results.jsonl").read_text()
    again = runner.invoke(app, args)
    assert again.exit_code == 0, again.output
    assert len(server.requests) == sent  # every answer came from the cache
