"""The batch rounds of ``cors bench run --batch`` as a library call (run_session): a
Python program gets the same run, round by round through the provider's batch API."""

from __future__ import annotations

import json

from cors.benchmark.runner import RESULTS
from cors.benchmark.session import run_session
from cors.judges.lineup import build_lineup
from cors.models.options import ModelOptions
from tests.benchmark.fake import FakeProblemSet
from tests.models.conftest import PLANTED_KEY
from tests.models.fake_server import anthropic_batch_handler
from tests.models.test_bench_run import _answer_batch


def test_run_session_goes_round_by_round_through_the_batch_api(server, tmp_path, monkeypatch):
    monkeypatch.setenv("ANTHROPIC_API_KEY", PLANTED_KEY)
    server.handler = anthropic_batch_handler(
        server.url, lambda lines: _answer_batch(lines, "anthropic")
    )
    options = ModelOptions(
        model="anthropic:claude-haiku-4-5",
        base_url=server.url,
        cache=str(tmp_path / "c.sqlite"),
        defer=True,
    )
    lineup = build_lineup(["shortest", "cors"], options)
    events = []
    session = run_session(
        FakeProblemSet(),
        lineup,
        tmp_path / "run",
        batch=True,
        poll_interval=0,
        on_batch=events.append,
    )
    # CoRS's sort needs a second round of questions after the first round's answers
    assert session.rounds >= 2 and [e.round for e in events if e.report is None] == list(
        range(1, session.rounds + 1)
    )
    assert all(e.what == "judge" and e.requests > 0 for e in events)
    assert not any(r.path == "/v1/messages" for r in server.requests)  # every answer came by batch
    assert session.run.deferred == 0 and session.run.summary["planners"]["cors"]["all"]["n"] == 20
    lines = (tmp_path / "run" / RESULTS).read_text().splitlines()
    assert len(lines) == 4 + 20 and all(json.loads(x)["status"] != "error" for x in lines)


def test_a_collecting_run_is_counted_and_exported_from_python(server, tmp_path, monkeypatch):
    from cors.benchmark.session import export_batches, pending

    monkeypatch.setenv("ANTHROPIC_API_KEY", PLANTED_KEY)
    options = ModelOptions(
        model="anthropic:claude-haiku-4-5",
        base_url=server.url,
        cache=str(tmp_path / "c.sqlite"),
        defer=True,
    )
    lineup = build_lineup(["cors"], options)
    session = run_session(FakeProblemSet(), lineup, tmp_path / "run")
    held = pending(lineup.client)
    # every problem waits on the first round's questions (problems share questions, asked
    # once); nothing was sent
    assert session.run.deferred == 20 and held.requests > 0 and held.estimate > 0
    assert server.requests == []
    files = export_batches(lineup, None, tmp_path / "batches")
    assert [(f.what, f.provider, f.path.name) for f in files] == [
        ("judge", "anthropic", "batch-anthropic.jsonl")
    ]
    assert len(files[0].path.read_text().splitlines()) == files[0].requests == held.requests
