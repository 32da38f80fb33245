"""``cors plan`` with a model planner on a user's own map, against a loopback server."""

from __future__ import annotations

import json

from typer.testing import CliRunner

from cors.cli import app
from tests.conftest import EXAMPLES
from tests.models.conftest import PLANTED_KEY
from tests.models.fake_server import Reply, anthropic_message

runner = CliRunner()


def test_cors_on_my_map_asks_the_model_and_prints_route_ranking_and_judgments(
    server, tmp_path, monkeypatch
):
    monkeypatch.setenv("ANTHROPIC_API_KEY", PLANTED_KEY)

    def handler(seen):
        # scripted test replies: the wet floor is worth a detour, the sticker is not
        text = json.dumps(seen.body["messages"])
        props = seen.body["output_config"]["format"]["schema"]["properties"]
        if props["answer"].get("enum") == ["detour", "cross", "none"]:
            answer = "detour" if "Water" in text else "cross"
        else:
            answer = "A" if text.index("Water") < text.index("sticker") else "B"
        return Reply(200, anthropic_message(json.dumps({"reason": "scripted", "answer": answer})))

    server.handler = handler
    args = [
        "plan",
        str(EXAMPLES / "corridor.yaml"),
        "-s",
        "entrance",
        "-g",
        "backroom",
        "--planner",
        "cors",
        "--model",
        "anthropic:claude-haiku-4-5",
        "--base-url",
        server.url,
        "--cache",
        str(tmp_path / "c.sqlite"),
        "--instruction",
        "Carry this full tray to the backroom.",
    ]
    result = runner.invoke(app, [*args, "--json"])
    assert result.exit_code == 0, result.output
    out = json.loads(result.stdout)
    assert out["ranking"] == [["wet"], ["len"], ["sticker"]]
    assert out["route"] == ["entrance", "front_left", "front_mid", "front_right", "backroom"]
    assert out["calls"] == len(server.requests) > 0 and out["usage"]["input_tokens"] > 0
    text = runner.invoke(app, args)  # now from the cache
    assert "ranking  wet > len > sticker" in text.stdout and "worth_detour" in text.stdout
    assert "0 calls" in text.stdout


def test_a_model_planner_needs_a_model_and_a_model_needs_a_planner(tmp_path):
    base = ["plan", str(EXAMPLES / "corridor.yaml"), "-s", "entrance", "-g", "backroom"]
    no_model = runner.invoke(app, [*base, "--planner", "cors"])
    assert no_model.exit_code == 2 and "the cors planner needs a model" in no_model.stderr
    no_planner = runner.invoke(app, [*base, "--model", "anthropic:claude-haiku-4-5"])
    assert no_planner.exit_code == 2 and "--model needs a --planner" in no_planner.stderr
