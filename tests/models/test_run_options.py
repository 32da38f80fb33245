"""Run options that reach the model client: the spend cap and the default answer cache.

Each is checked by what a user would see — a run that stops before it pays, a cache file
where the documentation says it is — not by reading the option back from the object that
was built from it.
"""

from __future__ import annotations

import sqlite3

import pytest
from typer.testing import CliRunner

from cors.cli import app
from tests.conftest import EXAMPLES
from tests.models.conftest import PLANTED_KEY
from tests.models.test_bench_run import anthropic_handler

runner = CliRunner()
SPEC = "anthropic:claude-haiku-4-5"


def plan_with_model(server, *extra: str):
    return runner.invoke(
        app,
        [
            "plan",
            str(EXAMPLES / "corridor.yaml"),
            "-s",
            "entrance",
            "-g",
            "backroom",
            "--planner",
            "cors",
            "--model",
            SPEC,
            "--base-url",
            server.url,
            "--instruction",
            "Carry this carefully to the backroom.",
            *extra,
        ],
    )


def cached_answers(path) -> int:
    with sqlite3.connect(path) as db:
        tables = [r[0] for r in db.execute("select name from sqlite_master where type='table'")]
        return sum(db.execute(f"select count(*) from {t}").fetchone()[0] for t in tables)


def test_without_cache_option_answers_are_kept_in_the_user_cache_folder(
    server, tmp_path, monkeypatch
):
    monkeypatch.setenv("ANTHROPIC_API_KEY", PLANTED_KEY)
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    monkeypatch.delenv("XDG_CACHE_HOME", raising=False)
    monkeypatch.delenv("CORS_CACHE", raising=False)
    server.handler = anthropic_handler
    first = plan_with_model(server)
    assert first.exit_code == 0, first.output
    sent = len(server.requests)
    assert sent > 0
    cache = tmp_path / "home" / ".cache" / "cors" / "models.sqlite"
    assert cache.is_file() and cached_answers(cache) > 0
    again = plan_with_model(server)
    assert again.exit_code == 0, again.output
    assert len(server.requests) == sent  # answered from the default cache alone


def test_cors_cache_and_xdg_cache_home_move_the_default_cache(server, tmp_path, monkeypatch):
    monkeypatch.setenv("ANTHROPIC_API_KEY", PLANTED_KEY)
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    server.handler = anthropic_handler
    monkeypatch.delenv("CORS_CACHE", raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert plan_with_model(server).exit_code == 0
    assert (tmp_path / "xdg" / "cors" / "models.sqlite").is_file()
    monkeypatch.setenv("CORS_CACHE", str(tmp_path / "elsewhere.sqlite"))
    assert plan_with_model(server).exit_code == 0
    assert (tmp_path / "elsewhere.sqlite").is_file()
    assert not (tmp_path / "home" / ".cache").exists()


def test_max_cost_stops_a_run_before_it_pays_for_more(server, tmp_path, monkeypatch):
    monkeypatch.setenv("ANTHROPIC_API_KEY", PLANTED_KEY)
    server.handler = anthropic_handler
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
            SPEC,
            "--base-url",
            server.url,
            "--cache",
            str(tmp_path / "c.sqlite"),
            "--out",
            str(out),
            "--max-cost",
            "0.000001",
        ],
    )
    assert result.exit_code != 0
    assert "spend cap" in result.output
    # the cap is below the worst case of a single call: nothing was sent, nothing paid
    assert len(server.requests) == 0


def test_max_cost_is_one_budget_for_the_describer_and_the_judge_together(
    server, tmp_path, monkeypatch
):
    pytest.importorskip("PIL")
    from cors.models import Usage, price_for
    from tests.models.fake_server import (
        Reply,
        anthropic_message,
        request_schema,
        scripted_answer,
        text_of,
    )
    from tests.models.test_describe_batch import SLICE, is_describe

    monkeypatch.setenv("ANTHROPIC_API_KEY", PLANTED_KEY)
    # every answer, describe or judge, is this long: a short prompt (below the client's estimate
    # of the input, as real prompts are) and nearly --max-tokens of output
    usage = Usage(100, 1000)

    def handler(seen):
        text = "".join(text_of(m["content"]) for m in seen.body["messages"])
        answer = scripted_answer(request_schema(seen.body), text)
        return Reply(
            200,
            anthropic_message(
                answer, input_tokens=usage.input_tokens, output_tokens=usage.output_tokens
            ),
        )

    server.handler = handler
    judge, vlm = SPEC, "anthropic:claude-sonnet-4-5"
    per_judge, per_describe = (
        price_for("claude-haiku-4-5").cost(usage),
        price_for("claude-sonnet-4-5").cost(usage),
    )
    cap = 0.062
    # alone, each would fit the cap (one describe call; the ten problems' judge calls, one at a
    # time, with the worst case of the next in reserve), together they would not
    assert per_describe < cap and 10 * per_judge + 0.0056 < cap < per_describe + 10 * per_judge
    result = runner.invoke(
        app,
        [
            "bench",
            "run",
            "--planners",
            "cors",
            "--problems",
            SLICE,
            "-q",
            "--jobs",
            "1",
            "--model",
            judge,
            "--describer",
            vlm,
            "--base-url",
            server.url,
            "--cache",
            str(tmp_path / "c.sqlite"),
            "--out",
            str(tmp_path / "run"),
            "--max-cost",
            str(cap),
        ],
    )
    assert result.exit_code != 0 and f"spend cap ${cap:.4f} reached for {judge}" in result.output, (
        result.output
    )
    described = sum(is_describe(r.body, "anthropic") for r in server.requests)
    judged = len(server.requests) - described
    assert described == 1 and judged > 0
    assert (
        described * per_describe + judged * per_judge <= cap
    )  # what the run paid, both clients together
