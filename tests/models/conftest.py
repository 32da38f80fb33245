"""Fixtures for the model tests: a loopback provider server and a planted API key."""

from __future__ import annotations

import contextlib
import subprocess
import sys

import pytest

from .fake_server import FakeServer

# A made-up key planted to check that no file or message ever contains it.
PLANTED_KEY = "sk-planted-0123456789abcdefSECRET"


@pytest.fixture
def server():
    srv = FakeServer().start()
    yield srv
    srv.stop()


@pytest.fixture(autouse=True)
def _no_real_endpoints(monkeypatch):
    # Tests never reach a real API: clear every variable that could point a client at one.
    for name in (
        "ANTHROPIC_API_KEY",
        "ANTHROPIC_BASE_URL",
        "ANTHROPIC_AUTH_TOKEN",
        "ANTHROPIC_PROFILE",
        "OPENAI_API_KEY",
        "OPENAI_BASE_URL",
    ):
        monkeypatch.delenv(name, raising=False)


@contextlib.contextmanager
def another_process_holding_the_run_lock(out):
    """Another process that holds ``out``'s run lock until the block ends; yields its
    :class:`subprocess.Popen` (its ``pid``; ``kill()`` it to end it at once)."""
    code = (
        "import sys\nfrom cors.benchmark.runner import run_lock\n"
        f"with run_lock({str(out)!r}):\n    print('held', flush=True)\n    sys.stdin.read()\n"
    )
    holder = subprocess.Popen(
        [sys.executable, "-c", code], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True
    )
    try:
        assert holder.stdout.readline().strip() == "held"
        yield holder
    finally:
        holder.stdin.close()
        holder.wait(timeout=30)


@pytest.fixture(scope="session")
def restaurant_s1_images(tmp_path_factory):
    """A ``cors render`` directory of restaurant-v2/s1 (the describer tests' slice), rendered
    once per test process for the tests whose claim is about batches, not about rendering
    (the runs that render in-process are test_a_live_run_... and test_a_vlm_describer_...)."""
    from typer.testing import CliRunner

    from cors.cli import app

    out = tmp_path_factory.mktemp("renders")
    result = CliRunner().invoke(
        app,
        [
            "render",
            "restaurant",
            "--scenario",
            "restaurant-v2/s1",
            "--out",
            str(out),
            "--jobs",
            "1",
        ],
    )
    assert result.exit_code == 0, result.output
    return out
