"""Every record of a model run (the four model planners through the real SDK against the
loopback server) fits cors/schemas/record.schema.json and reads back as itself."""

from __future__ import annotations

import json

from typer.testing import CliRunner

from cors.benchmark.record import Record, record_problems
from cors.cli import app
from tests.models.conftest import PLANTED_KEY
from tests.models.fake_server import anthropic_handler


def test_every_record_of_a_model_run_fits_the_schema_and_reads_back(server, tmp_path, monkeypatch):
    monkeypatch.setenv("ANTHROPIC_API_KEY", PLANTED_KEY)
    server.handler = anthropic_handler
    out = tmp_path / "run"
    result = CliRunner().invoke(
        app,
        [
            "bench",
            "run",
            "--planners",
            "shortest,cors,absolute,direct,candidates",
            "-q",
            "--problems",
            "supermarket-v2/s3/p00/*",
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
    assert result.exit_code == 0, result.output
    lines = [json.loads(x) for x in (out / "results.jsonl").read_text().splitlines()]
    assert len(lines) == 1 + 4 * 5
    model = [r for r in lines if r["planner"] != "shortest"]
    assert all(r["model"] and r["trace"]["usage"]["cost"] for r in model)
    assert any("pairs" in r for r in model) and all(r["trace"]["judgments"] for r in model)
    assert {r["id"]: record_problems(r) for r in lines if record_problems(r)} == {}
    assert all(Record.from_json(r).to_json() == r for r in lines)
