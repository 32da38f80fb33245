"""The VLM step through batches: ``cors bench run --describer MODEL`` with ``--batch-export``,
``--batch`` and ``--dry-run``, both SDKs against the loopback server in the real wire formats.

The first round exports the describe requests (images inline) and sends nothing; after
``cors bench batch-import`` the next round describes from the cache and exports the judge's
requests, which carry the descriptions. The answers are ``scripted_answer``'s, a test's
script, never a model's.
"""

from __future__ import annotations

import base64
import json

import pytest
from typer.testing import CliRunner

from cors.cli import app
from tests.models.conftest import PLANTED_KEY
from tests.models.fake_server import anthropic_batch_handler
from tests.models.test_bench_run import _answer_batch

runner = CliRunner()
SLICE = "restaurant-v2/s1/p0[01]/*"  # one scenario, two endpoint pairs: ten problems
PNG = b"\x89PNG\r\n\x1a\n"


def is_describe(body: dict, provider: str) -> bool:
    schema = (
        body["output_config"]["format"]
        if provider == "anthropic"
        else body["response_format"]["json_schema"]
    )["schema"]
    return "description" in schema["properties"]


def images_of(body: dict, provider: str) -> list[bytes]:
    out = []
    for m in body["messages"]:
        for block in m["content"] if isinstance(m["content"], list) else []:
            if provider == "anthropic" and block.get("type") == "image":
                out.append(base64.b64decode(block["source"]["data"]))
            elif provider == "openai" and block.get("type") == "image_url":
                out.append(base64.b64decode(block["image_url"]["url"].split(",", 1)[1]))
    return out


def body_of(line: dict, provider: str) -> dict:
    return line["params"] if provider == "anthropic" else line["body"]


def bench(*args):
    return runner.invoke(
        app, ["bench", "run", "--planners", "cors", "--problems", SLICE, "-q", *args]
    )


@pytest.mark.parametrize(
    ("judge", "vlm", "provider"),
    [
        ("anthropic:claude-haiku-4-5", "anthropic:claude-sonnet-4-5", "anthropic"),
        ("openai:gpt-4o-mini", "openai:gpt-4o", "openai"),
    ],
)
def test_batch_export_writes_the_describe_requests_first_then_the_judge_rounds(
    server, tmp_path, judge, vlm, provider, restaurant_s1_images
):
    """Every round is a new ``cors bench run``, as a user runs them; the describer reads the
    images of a ``cors render`` directory (``--images``, rendered once for the session), since
    rendering them again in each of the rounds proves nothing the in-process renders below
    do not (a live run, a batch-mode run and a dry run each render the slice)."""
    pytest.importorskip("PIL")
    cache, out, batches = tmp_path / "c.sqlite", tmp_path / "run", tmp_path / "batches"
    common = [
        "--model",
        judge,
        "--describer",
        vlm,
        "--base-url",
        server.url,
        "--cache",
        str(cache),
        "--out",
        str(out),
        "--batch-export",
        str(batches),
        "--images",
        str(restaurant_s1_images),
    ]
    describe_file, judge_file = (
        batches / f"batch-describe-{provider}.jsonl",
        batches / f"batch-{provider}.jsonl",
    )

    first = bench(*common)
    assert first.exit_code == 0, first.output
    assert "partial run: 10 of 1350 problems" in first.stdout  # a slice, and the export says so
    assert "0 records written; 10 problems wait" in first.stdout
    described = [json.loads(x) for x in describe_file.read_text().splitlines()]
    assert described and all(is_describe(body_of(x, provider), provider) for x in described)
    assert all(
        images_of(body_of(x, provider), provider)[0].startswith(PNG) for x in described
    )  # images inline
    assert judge_file.read_text() == ""  # the judge waits for the descriptions
    assert f"--model {vlm}" in first.stdout

    for round_ in range(1, 12):
        file = describe_file if round_ == 1 else judge_file
        lines = [json.loads(x) for x in file.read_text().splitlines()]
        answers = tmp_path / f"results-{round_}.jsonl"
        answers.write_text("".join(json.dumps(a) + "\n" for a in _answer_batch(lines, provider)))
        spec = vlm if round_ == 1 else judge
        imported = runner.invoke(
            app, ["bench", "batch-import", str(answers), "--model", spec, "--cache", str(cache)]
        )
        assert imported.exit_code == 0 and f"{len(lines)} answers stored" in imported.stdout, (
            imported.output
        )
        again = bench(*common)
        assert again.exit_code == 0, again.output
        assert describe_file.read_text() == ""  # described once, from the cache ever after
        pending = [json.loads(x) for x in judge_file.read_text().splitlines()]
        if round_ == 1:
            # the judge's first round reads what the describer wrote
            assert pending and all(
                "scripted description" in json.dumps(body_of(x, provider)) for x in pending
            )
        if not pending:
            break
    else:
        pytest.fail("the batch rounds did not finish")
    assert server.requests == []  # nothing went to a live endpoint
    records = [json.loads(x) for x in (out / "results.jsonl").read_text().splitlines()]
    assert len(records) == 10
    assert all(
        r["describer"] == vlm and set(r["texts"].values()) == {"scripted description"}
        for r in records
    )


def test_batch_mode_submits_the_describe_batch_then_the_judge_batches(
    server, tmp_path, monkeypatch
):
    pytest.importorskip("PIL")
    monkeypatch.setenv("ANTHROPIC_API_KEY", PLANTED_KEY)
    server.handler = handle = anthropic_batch_handler(
        server.url, lambda lines: _answer_batch(lines, "anthropic")
    )
    batches = handle.batches
    out = tmp_path / "run"
    result = bench(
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
        "--batch",
        "--poll-interval",
        "0",
    )
    assert result.exit_code == 0, result.output
    assert (
        "batch round 1: submitting" in result.stdout
        and "describe requests to anthropic:claude-sonnet-4-5" in result.stdout
    )
    first, *later = batches.values()
    assert all(
        x["params"]["model"] == "claude-sonnet-4-5" and is_describe(x["params"], "anthropic")
        for x in first
    )
    assert later and all(x["params"]["model"] == "claude-haiku-4-5" for b in later for x in b)
    assert not any(r.path == "/v1/messages" for r in server.requests)  # every answer came by batch
    assert len((out / "results.jsonl").read_text().splitlines()) == 10


def test_a_dry_run_counts_the_describe_requests_and_sends_nothing(server, tmp_path):
    pytest.importorskip("PIL")
    result = bench(
        "--model",
        "anthropic:claude-haiku-4-5",
        "--describer",
        "anthropic:claude-sonnet-4-5",
        "--base-url",
        server.url,
        "--cache",
        str(tmp_path / "c.sqlite"),
        "--out",
        str(tmp_path / "run"),
        "--dry-run",
    )
    assert result.exit_code == 0, result.output
    assert "partial run: 10 of 1350 problems" in result.stdout
    line = next(
        x for x in result.stdout.splitlines() if x.startswith("anthropic:claude-sonnet-4-5:")
    )
    assert int(line.split()[1]) > 0 and "describe requests" in line
    assert any(x.startswith("anthropic:claude-haiku-4-5:") for x in result.stdout.splitlines())
    assert server.requests == [] and not (tmp_path / "run").exists()


def test_a_live_run_reports_the_describers_calls_and_keeps_its_images_for_the_viewer(
    server, tmp_path, monkeypatch
):
    pytest.importorskip("PIL")
    monkeypatch.setenv("ANTHROPIC_API_KEY", PLANTED_KEY)
    from tests.models.test_bench_run import anthropic_handler

    server.handler = anthropic_handler
    result = bench(
        "--model",
        "anthropic:claude-haiku-4-5",
        "--describer",
        "anthropic:claude-sonnet-4-5",
        "--base-url",
        server.url,
        "--cache",
        str(tmp_path / "c.sqlite"),
        "--out",
        str(tmp_path / "run"),
    )
    assert result.exit_code == 0, result.output
    describes = [r for r in server.requests if is_describe(r.body, "anthropic")]
    assert describes and all(images_of(r.body, "anthropic") for r in describes)
    assert (
        "describer: " in result.stdout and "model: " in result.stdout
    )  # each client's calls and cost
    # the run keeps the images the describer saw; the viewer shows them beside the texts
    index = json.loads((tmp_path / "run" / "images" / "index.json").read_text())
    assert set(index["scenarios"]) == {"restaurant-v2/s1"}
    viewed = runner.invoke(app, ["bench", "view", str(tmp_path / "run")])
    assert viewed.exit_code == 0 and "partial: 10 of 1350 problems" in viewed.stdout, viewed.output
    html = (tmp_path / "run" / "viewer.html").read_text()
    shown = html.count("data:image/png;base64,")
    assert (
        shown == sum(len(r["images"]) for r in index["scenarios"]["restaurant-v2/s1"].values()) > 0
    )


def test_images_that_cannot_be_kept_are_a_one_line_error(tmp_path):
    from cors.benchmark.describe import DescriberError, save_region_images

    blocker = tmp_path / "images"
    blocker.write_text("a file where the images folder would go")
    with pytest.raises(DescriberError, match="cannot keep the rendered images in"):
        save_region_images(blocker, "restaurant-v2/s1", {"wet": [PNG]})


def test_a_deferred_scenario_is_asked_again_with_the_images_it_was_first_given(
    restaurant_s1_images, tmp_path
):
    """Across batch rounds the describer takes a scenario's images once: the second round
    asks again from them even though the render directory is gone by then."""
    import asyncio
    import shutil
    from types import SimpleNamespace

    from cors.benchmark.describe import Describer
    from cors.models.errors import Deferred

    images = tmp_path / "renders"
    shutil.copytree(restaurant_s1_images, images)
    asked: list[list[bytes]] = []

    class ScriptedJudge:  # defers every request of the first round, then answers
        name = "scripted"
        model = SimpleNamespace(dry_run=False)

        async def describe(self, pngs):
            asked.append(pngs)
            if len(asked) == 1:
                raise Deferred("set aside for a batch")
            return SimpleNamespace(value="scripted description")

    describer = Describer(ScriptedJudge(), problem_set=None, images_dir=images)
    problem = SimpleNamespace(scenario=SimpleNamespace(id="restaurant-v2/s1"), env="restaurant")
    with pytest.raises(Deferred):
        asyncio.run(describer.texts_of(problem))
    shutil.rmtree(images)
    texts = asyncio.run(describer.texts_of(problem))
    assert texts and set(texts.values()) == {"scripted description"}
    assert asked[-1] == asked[0] and asked[0][0].startswith(PNG)
