"""The image-edit repaint: the real openai SDK against the loopback server, its cache, cors render.

Every image the server sends back is made by the test (a flat colour), never by a model.
"""

from __future__ import annotations

import asyncio
import base64
import io
import json
import logging
import sys
from email.parser import BytesParser
from email.policy import HTTP
from pathlib import Path

import numpy as np
import pytest
from PIL import Image
from typer.testing import CliRunner

from cors.cli.render import app
from cors.models.client import RetryPolicy
from cors.models.errors import CacheError, ModelConfigError, ProviderError
from cors.sim.render import png_bytes
from cors.sim.repaint import (
    REPAINT_PROMPT_VERSION,
    Repainter,
    RepaintTask,
    repaint_files,
    repaint_prompt,
)
from tests.models.fake_server import FakeServer, Reply, Seen, openai_error
from tests.sim.test_cli import ARGS, HERE  # the small test shop, rendered fast

# A made-up key planted to check that no file or message ever contains it.
PLANTED_KEY = "sk-planted-0123456789abcdefSECRET"
DESCRIPTION = "A worker stands on a stepladder, reaching to the top shelf."


def _png(color: tuple[int, int, int], size: int = 16) -> bytes:
    return png_bytes(Image.new("RGB", (size, size), color))


RENDERED = _png((90, 90, 90))
PAINTED = _png((200, 30, 30))
# Noise does not compress, so half of its file cuts the pixel data (a flat image would not).
NOISE = png_bytes(
    Image.fromarray(np.random.default_rng(0).integers(0, 255, (64, 64, 3), dtype=np.uint8))
)


def _images_reply(data: bytes) -> Reply:
    """The body shape of POST /v1/images/edits; the image in it is the test's."""
    return Reply(
        200,
        {
            "created": 0,
            "data": [{"b64_json": base64.b64encode(data).decode()}],
            "usage": {
                "input_tokens": 50,
                "output_tokens": 4000,
                "total_tokens": 4050,
                "input_tokens_details": {"image_tokens": 40, "text_tokens": 10},
            },
        },
    )


def _form(seen: Seen) -> dict[str, bytes]:
    """The fields of a multipart/form-data request body, by name."""
    message = BytesParser(policy=HTTP).parsebytes(
        b"content-type: " + seen.headers["content-type"].encode() + b"\r\n\r\n" + seen.raw
    )
    return {
        part.get_param("name", header="content-disposition"): part.get_payload(decode=True)
        for part in message.iter_parts()
    }


@pytest.fixture
def server():
    srv = FakeServer().start()
    yield srv
    srv.stop()


@pytest.fixture(autouse=True)
def _no_real_endpoints(monkeypatch):
    # Tests never reach a real API (the model tests' conftest does the same for its own).
    for name in ("OPENAI_API_KEY", "OPENAI_BASE_URL", "CORS_CACHE"):
        monkeypatch.delenv(name, raising=False)


class Sleeps:
    """Records the waits between attempts instead of waiting."""

    def __init__(self) -> None:
        self.waits: list[float] = []

    async def __call__(self, seconds: float) -> None:
        self.waits.append(seconds)


def _repainter(server: FakeServer, tmp_path: Path, **options) -> Repainter:
    options.setdefault("retry", RetryPolicy(max_attempts=3, base_delay=0.0))
    return Repainter(
        "openai:gpt-image-1", base_url=server.url + "/v1", cache=tmp_path / "cache", **options
    )


def test_the_edit_request_carries_model_prompt_and_image(server, tmp_path):
    server.queue(_images_reply(PAINTED))
    out = asyncio.run(_repainter(server, tmp_path).repaint(RENDERED, DESCRIPTION))
    assert out == PAINTED
    (seen,) = server.requests
    assert (seen.method, seen.path) == ("POST", "/v1/images/edits")
    assert seen.headers["content-type"].startswith("multipart/form-data")
    form = _form(seen)
    assert form["model"] == b"gpt-image-1"
    assert form["image"] == RENDERED
    assert form["size"] == b"1024x1024"
    assert DESCRIPTION in form["prompt"].decode()
    assert form["prompt"].decode() == repaint_prompt(DESCRIPTION)


def test_a_second_identical_repaint_comes_from_the_cache(server, tmp_path):
    server.queue(_images_reply(PAINTED))
    asyncio.run(_repainter(server, tmp_path).repaint(RENDERED, DESCRIPTION))
    again = _repainter(server, tmp_path)  # a new process would build a new one
    assert asyncio.run(again.repaint(RENDERED, DESCRIPTION)) == PAINTED
    assert len(server.requests) == 1
    assert (again.stats.calls, again.stats.cache_hits) == (0, 1)


def test_the_cache_key_changes_with_the_image_text_size_and_prompt_version(
    server, tmp_path, monkeypatch
):
    r = _repainter(server, tmp_path)
    key = r.key(RENDERED, DESCRIPTION)
    assert r.key(PAINTED, DESCRIPTION) != key
    assert r.key(RENDERED, "A puddle of water.") != key
    assert r.key(RENDERED, DESCRIPTION, size="1536x1024") != key
    monkeypatch.setattr("cors.sim.repaint.REPAINT_PROMPT_VERSION", REPAINT_PROMPT_VERSION + "x")
    assert r.key(RENDERED, DESCRIPTION) != key


def test_the_cache_keys_are_those_earlier_versions_wrote(tmp_path):
    # Pinned digests: a change here means every repaint already paid for misses the cache.
    r = Repainter("openai:gpt-image-1", base_url="http://127.0.0.1:9/v1", cache=tmp_path)
    image = b"\x89PNG\r\n\x1a\nnot decoded by key()"
    assert r.key(image, DESCRIPTION) == (
        "dacca90de549e070b586ea78d048b2f755bd39fbdc9917805e7956422b5c3614"
    )
    assert r.key(image, "A puddle.", size="1536x1024") == (
        "071aa95f806060963c0d8d30da163a26db92033e995e82dc8d0a2c6e91285c82"
    )
    high = Repainter(
        "openai:gpt-image-1", base_url="http://127.0.0.1:9/v1", cache=tmp_path, quality="high"
    )
    assert high.key(image, DESCRIPTION) == (
        "431a923448c4af4f08c762d414193fb46b09aa24a082722aa61bbf478aa66032"
    )


def test_a_429_is_retried_after_the_time_the_server_asks(server, tmp_path):
    server.queue(
        Reply(429, openai_error("rate_limit_exceeded", "slow down"), headers={"retry-after": "7"}),
        _images_reply(PAINTED),
    )
    sleeps = Sleeps()
    r = _repainter(server, tmp_path, sleep=sleeps)
    assert asyncio.run(r.repaint(RENDERED, DESCRIPTION)) == PAINTED
    assert len(server.requests) == 2
    assert sleeps.waits == [7.0]
    assert r.stats.retries == 1


def test_a_400_is_not_retried_and_names_the_problem(server, tmp_path):
    server.queue(
        Reply(400, openai_error("invalid_value", "Invalid size '7x7'")), _images_reply(PAINTED)
    )
    with pytest.raises(ProviderError, match="HTTP 400: Invalid size") as info:
        asyncio.run(_repainter(server, tmp_path, sleep=Sleeps()).repaint(RENDERED, DESCRIPTION))
    assert info.value.retryable is False
    assert len(server.requests) == 1


@pytest.mark.parametrize(
    "answer",
    [b"GIF89a not a png at all", NOISE[: len(NOISE) // 2], b""],
    ids=["gif", "truncated", "empty"],
)
def test_an_answer_that_is_not_a_png_is_an_error_and_is_not_cached(server, tmp_path, answer):
    server.queue(_images_reply(answer), _images_reply(PAINTED))
    r = _repainter(server, tmp_path, sleep=Sleeps())
    with pytest.raises(ProviderError):
        asyncio.run(r.repaint(RENDERED, DESCRIPTION))
    assert len(r.cache) == 0
    # Not cached: the next call asks again and keeps the good answer.
    assert asyncio.run(r.repaint(RENDERED, DESCRIPTION)) == PAINTED
    assert len(server.requests) == 2


def test_a_damaged_cache_entry_is_an_error_not_a_silent_miss(server, tmp_path):
    server.queue(_images_reply(PAINTED))
    r = _repainter(server, tmp_path)
    asyncio.run(r.repaint(RENDERED, DESCRIPTION))
    r.cache.path(r.key(RENDERED, DESCRIPTION)).write_bytes(b"\x89PNG\r\n\x1a\ntruncated")
    with pytest.raises(CacheError, match="delete the file"):
        asyncio.run(r.repaint(RENDERED, DESCRIPTION))
    assert len(server.requests) == 1


def test_the_api_key_is_sent_but_never_written_or_shown(server, tmp_path, monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", PLANTED_KEY)
    monkeypatch.setenv("OPENAI_BASE_URL", server.url + "/v1")
    server.queue(
        Reply(401, openai_error("invalid_api_key", f"Incorrect API key provided: {PLANTED_KEY}")),
        _images_reply(PAINTED),
    )
    r = Repainter("openai:gpt-image-1", cache=tmp_path / "cache")
    with pytest.raises(ProviderError) as info:
        asyncio.run(r.repaint(RENDERED, DESCRIPTION))
    assert PLANTED_KEY not in str(info.value)
    asyncio.run(r.repaint(RENDERED, DESCRIPTION))
    assert server.requests[-1].headers["authorization"] == f"Bearer {PLANTED_KEY}"
    assert PLANTED_KEY not in repr(r)
    for path in tmp_path.rglob("*"):
        assert PLANTED_KEY not in path.name
        if path.is_file():
            assert PLANTED_KEY.encode() not in path.read_bytes(), path


def test_the_api_key_is_in_no_log_line_of_a_repaint(server, tmp_path, monkeypatch, caplog):
    monkeypatch.setenv("OPENAI_API_KEY", PLANTED_KEY)
    caplog.set_level(logging.DEBUG)  # the SDK's and the HTTP library's debug logs too
    server.queue(
        Reply(401, openai_error("invalid_api_key", f"Incorrect API key provided: {PLANTED_KEY}")),
        _images_reply(PAINTED),
    )
    r = _repainter(server, tmp_path)
    with pytest.raises(ProviderError):
        asyncio.run(r.repaint(RENDERED, DESCRIPTION))
    asyncio.run(r.repaint(RENDERED, DESCRIPTION))
    assert "images/edits" in caplog.text  # the logs were captured, and they name the call
    assert PLANTED_KEY not in caplog.text


def test_the_spend_cap_refuses_a_repaint_before_anything_is_sent(server, tmp_path):
    from cors.models import SpendLimitReached

    server.queue(_images_reply(PAINTED))
    # gpt-image-1 lists a high-quality square image at $0.167: over a $0.10 cap.
    r = _repainter(server, tmp_path, quality="high", spend_cap=0.10)
    with pytest.raises(SpendLimitReached, match="spend cap"):
        asyncio.run(r.repaint(RENDERED, DESCRIPTION))
    assert server.requests == []
    assert len(r.cache) == 0


def test_a_repaint_is_priced_and_an_unusable_answer_is_paid_for_and_a_failure(server, tmp_path):
    server.queue(_images_reply(b"GIF89a not a png at all"))
    r = _repainter(server, tmp_path, quality="low")
    with pytest.raises(ProviderError, match="is not a PNG image.*; it is not kept"):
        asyncio.run(r.repaint(RENDERED, DESCRIPTION))
    stats = r.stats
    assert (stats.calls, stats.failures, len(r.cache)) == (1, 1, 0)
    # The listed price of a low-quality square image, and 50 input tokens at $10 a million.
    assert stats.usage.cost == pytest.approx(0.011 + 50 * 10.0 / 1_000_000)
    assert (stats.usage.input_tokens, stats.usage.output_tokens) == (50, 4000)


def test_without_a_key_against_openai_itself_it_says_what_to_set(tmp_path):
    with pytest.raises(ModelConfigError, match="OPENAI_API_KEY"):
        Repainter("openai:gpt-image-1", cache=tmp_path)


def test_an_unknown_backend_is_a_clear_error(tmp_path):
    with pytest.raises(ValueError, match="unknown repaint backend 'gemini'"):
        Repainter("gemini:imagen", cache=tmp_path)


def test_repaint_files_keeps_to_the_concurrency_limit(server, tmp_path):
    r = _repainter(server, tmp_path)
    in_flight, most = 0, 0

    async def counting(image_png: bytes, description: str, *, size: str) -> bytes:
        nonlocal in_flight, most
        in_flight += 1
        most = max(most, in_flight)
        await asyncio.sleep(0.01)  # lets the other tasks start if the limit allowed them
        in_flight -= 1
        return PAINTED

    r.repaint = counting  # the limit is repaint_files' own, whatever the repainter does
    for i in range(6):
        (tmp_path / f"v{i}.png").write_bytes(RENDERED)
    tasks = [RepaintTask(f"v{i}.png", DESCRIPTION) for i in range(6)]
    report = asyncio.run(repaint_files(r, tasks, tmp_path, concurrency=2))
    assert most == 2
    assert sorted(report.written) == sorted(t.file for t in tasks)
    assert (tmp_path / "v0_repainted.png").read_bytes() == PAINTED


# -- cors render --repaint -------------------------------------------------------------


def _paint_by_request(seen: Seen) -> Reply:
    """Answers each edit with the uploaded image tinted red (so each copy differs)."""
    with Image.open(io.BytesIO(_form(seen)["image"])) as im:
        tinted = Image.blend(im.convert("RGB"), Image.new("RGB", im.size, (255, 0, 0)), 0.5)
    return _images_reply(png_bytes(tinted))


def test_render_with_repaint_writes_copies_and_index_entries(server, tmp_path, monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", PLANTED_KEY)
    server.handler = _paint_by_request
    out, cache = tmp_path / "out", tmp_path / "cache"
    repaint = [
        "--repaint",
        "openai:gpt-image-1",
        "--repaint-base-url",
        server.url + "/v1",
        "--repaint-cache",
        str(cache),
    ]
    result = CliRunner().invoke(app, [*ARGS, "--scenario", "s2", "--out", str(out), *repaint])
    assert result.exit_code == 0, result.output
    index = json.loads((out / "index.json").read_text())
    images = [img for entry in index["scenarios"]["s2"].values() for img in entry["images"]]
    assert images and len(server.requests) == len(images)
    for image in images:
        assert image["repainted"] == image["file"].removesuffix(".png") + "_repainted.png"
        with Image.open(out / image["repainted"]) as im:
            assert im.format == "PNG"
    prompts = {_form(s)["prompt"].decode() for s in server.requests}
    assert repaint_prompt(DESCRIPTION) in prompts  # the ladder region's catalogue text
    assert f"repainted {len(images)} of {len(images)} images" in result.output
    for path in tmp_path.rglob("*"):
        if path.is_file():
            assert PLANTED_KEY.encode() not in path.read_bytes(), path

    again = CliRunner().invoke(app, [*ARGS, "--scenario", "s2", "--out", str(out), *repaint])
    assert again.exit_code == 0, again.output
    assert len(server.requests) == len(images)  # all from the cache
    assert f"0 calls, {len(images)} from the cache" in again.output


def test_a_failed_repaint_exits_1_and_keeps_the_others(server, tmp_path):
    def handler(seen: Seen) -> Reply:
        if len(server.requests) == 1:
            return Reply(400, openai_error("moderation_blocked", "Your request was rejected"))
        return _paint_by_request(seen)

    server.handler = handler
    out = tmp_path / "out"
    result = CliRunner().invoke(
        app,
        [
            *ARGS,
            "--scenario",
            "s1",
            "--out",
            str(out),
            "--repaint-connections",
            "1",
            "--repaint",
            "openai:gpt-image-1",
            "--repaint-base-url",
            server.url + "/v1",
            "--repaint-cache",
            str(tmp_path / "cache"),
        ],
    )
    assert result.exit_code == 1
    assert "Your request was rejected" in result.output
    images = json.loads((out / "index.json").read_text())["scenarios"]["s1"]["wet"]["images"]
    assert len(images) >= 2
    assert "repainted" not in images[0]
    assert all("repainted" in img for img in images[1:])


def test_render_without_repaint_sends_nothing_and_writes_what_it_always_did(
    server, tmp_path, monkeypatch
):
    from cors.sim.batch import Settings, render_jobs
    from cors.sim.camera import CameraRig
    from cors.sim.sources import from_files

    monkeypatch.setenv("OPENAI_BASE_URL", server.url + "/v1")
    out = tmp_path / "cli"
    result = CliRunner().invoke(app, [*ARGS, "--scenario", "s2", "--out", str(out)])
    assert result.exit_code == 0, result.output
    source = from_files(HERE / "shop.yaml", [HERE / "situations.yaml"]).only("s2")
    render_jobs(
        source.floorplan,
        source.jobs,
        tmp_path / "direct",
        settings=Settings(CameraRig(width=64), supersample=1),
        env_id=source.env_id,
    )
    files = sorted(p.relative_to(out) for p in out.rglob("*") if p.is_file())
    assert files == sorted(
        p.relative_to(tmp_path / "direct") for p in (tmp_path / "direct").rglob("*") if p.is_file()
    )
    for rel in files:
        assert (out / rel).read_bytes() == (tmp_path / "direct" / rel).read_bytes()
    assert not [f for f in files if "repaint" in str(f)]
    assert "repaint" not in (out / "index.json").read_text()
    assert server.requests == []


def test_repaint_of_a_situation_without_a_description_fails_before_rendering(server, tmp_path):
    bare = tmp_path / "bare.yaml"
    bare.write_text(
        "situations:\n  s: {props: [{kind: puddle, at: [0.5, 0.5]}]}\n"
        "scenarios:\n  - {id: x1, regions: {wet: {rect: [7, 4.4, 9, 6.4], situation: s}}}\n"
    )
    result = CliRunner().invoke(
        app,
        [
            str(HERE / "shop.yaml"),
            "--situations",
            str(bare),
            "--out",
            str(tmp_path / "o"),
            "--repaint",
            "openai:gpt-image-1",
            "--repaint-base-url",
            server.url + "/v1",
        ],
    )
    assert result.exit_code == 2
    assert "have none: s" in result.output
    assert not (tmp_path / "o").exists()
    assert server.requests == []


def test_without_the_openai_sdk_it_names_the_extra_to_install(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "openai", None)  # import openai now fails
    with pytest.raises(ModelConfigError, match=r"pip install 'cors-planner\[openai\]'"):
        Repainter("openai:gpt-image-1", base_url="http://127.0.0.1:9/v1", cache=tmp_path)
