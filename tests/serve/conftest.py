"""A real ``cors serve`` on loopback for the service's tests: a subprocess on a port it picks,
waited for on ``/healthz``, spoken to over real HTTP (httpx), and its model a loopback fake
server speaking the Anthropic wire protocol through the official SDK (tests/models)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import httpx
import pytest

from tests.conftest import EXAMPLES, ROOT
from tests.models.conftest import PLANTED_KEY
from tests.models.fake_server import FakeServer, anthropic_handler

pytest.importorskip("fastapi", reason="the service's tests need the serve extra")

CORRIDOR = EXAMPLES / "corridor.yaml"
TOKENS = {
    "robot": "robot-token-0123456789abcdef",
    "other": "other-token-0123456789abcdef",
    "quota": "quota-token-0123456789abcdef",
}
ROBOT, OTHER, QUOTA = TOKENS["robot"], TOKENS["other"], TOKENS["quota"]
MODEL = "anthropic:claude-haiku-4-5"


class Server:
    """``cors serve ARGS`` in a subprocess; :meth:`start` waits until it answers."""

    def __init__(self, args: list[str], tmp: Path, env: dict[str, str] | None = None):
        self.args = list(args)
        self.tmp = tmp
        self.env = {
            **os.environ,
            "PYTHONPATH": str(ROOT),
            "XDG_STATE_HOME": str(tmp / "state"),
            "CORS_CACHE": str(tmp / "models.sqlite"),
            **(env or {}),
        }
        for name in ("ANTHROPIC_BASE_URL", "OPENAI_BASE_URL", "CORS_JOURNAL"):
            if name not in (env or {}):
                self.env.pop(name, None)
        self.proc: subprocess.Popen[bytes] | None = None
        self.url = ""
        self.log = tmp / "server.log"
        self._log_offset = 0
        self._http: httpx.Client | None = None

    def start(self, timeout: float = 60.0) -> Server:
        self._log_offset = self.log.stat().st_size if self.log.exists() else 0
        with self.log.open("ab") as err:
            self.proc = subprocess.Popen(
                [sys.executable, "-m", "cors.cli", "serve", *self.args, "--port", "0"],
                cwd=self.tmp,
                env=self.env,
                stdout=subprocess.DEVNULL,
                stderr=err,
            )
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise AssertionError(f"cors serve exited {self.proc.returncode}:\n{self.output()}")
            port = self._port()
            if port:
                self.url = f"http://127.0.0.1:{port}"
                try:
                    if self.http.get(self.url + "/healthz", timeout=2).status_code == 200:
                        return self
                except httpx.TransportError:
                    pass
            time.sleep(0.05)
        self.stop()
        raise AssertionError(f"cors serve did not answer in {timeout} s:\n{self.output()}")

    def _port(self) -> int | None:
        # uvicorn says where it listens ("Uvicorn running on http://127.0.0.1:PORT"), as JSON
        for line in self.output().splitlines():
            if "Uvicorn running on" in line:
                return int(line.split("127.0.0.1:", 1)[1].split()[0].strip('"'))
        return None

    def output(self) -> str:
        if not self.log.exists():
            return ""
        with self.log.open("rb") as f:
            f.seek(self._log_offset)
            return f.read().decode("utf-8", "replace")

    def log_lines(self) -> list[dict]:
        return [json.loads(line) for line in self.output().splitlines() if line.startswith("{")]

    def request(self, method: str, path: str, *, token: str | None = None, **kw) -> httpx.Response:
        headers = dict(kw.pop("headers", None) or {})
        if token is not None:
            headers["authorization"] = f"Bearer {token}"
        return self.http.request(
            method, self.url + path, headers=headers, timeout=kw.pop("timeout", 60), **kw
        )

    @property
    def http(self) -> httpx.Client:
        # one client (one SSL context, pooled connections): a client per request costs ~0.5 s
        # under load
        if self._http is None:
            self._http = httpx.Client(timeout=60)
        return self._http

    def kill(self) -> None:
        """``kill -9``: no shutdown, no flush."""
        assert self.proc is not None
        self.proc.send_signal(signal.SIGKILL)
        self.proc.wait(timeout=30)

    def stop(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            try:
                self.proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(timeout=15)


def is_problem(response: httpx.Response, status: int | None = None) -> dict:
    """The response's problem document, checked: problem+json with the RFC 9457 members."""
    assert response.headers["content-type"].startswith("application/problem+json"), response.text
    body = response.json()
    assert set(body) >= {"type", "title", "status", "detail", "instance"}, body
    assert body["status"] == response.status_code
    assert body["instance"] == f"urn:uuid:{response.headers['x-request-id']}"
    if status is not None:
        assert response.status_code == status, body
    return body


@pytest.fixture(scope="session")
def model_server():
    """The fake Anthropic server every model test's ``cors serve`` talks to."""
    srv = FakeServer().start()
    srv.handler = anthropic_handler
    yield srv
    srv.stop()


@pytest.fixture(scope="session")
def token_file(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("tokens") / "tokens.txt"
    path.write_text(
        "# two robots\n" + "".join(f"{name}:{token}\n" for name, token in TOKENS.items())
    )
    return path


@pytest.fixture(scope="session")
def served(tmp_path_factory, model_server, token_file):
    """One server for the security, fuzzing, model and page tests: two tokens, the corridor,
    a model (the fake server), small bounds so that going past them is cheap."""
    tmp = tmp_path_factory.mktemp("served")
    args = [
        "--map",
        str(CORRIDOR),
        "--token-file",
        str(token_file),
        "--model",
        MODEL,
        "--base-url",
        model_server.url,
        "--describer",
        MODEL,
        "--retry-delay",
        "0.01",
        "--max-body-bytes",
        "200000",
        "--max-image-bytes",
        "50000",
        "--max-missions",
        "4",
        "--journal",
        str(tmp / "journal.sqlite"),
    ]
    server = Server(args, tmp, {"ANTHROPIC_API_KEY": PLANTED_KEY}).start()
    yield server
    server.stop()


@pytest.fixture
def robot(served):
    """The served server, with the robot's missions deleted after the test (the bound on
    missions a token holds is small)."""
    yield served
    for token in (ROBOT, OTHER):
        for m in served.request("GET", "/v1/missions", token=token).json()["missions"]:
            served.request("DELETE", f"/v1/missions/{m['id']}", token=token)


def corridor_mission(planner: str = "reference", **extra) -> dict:
    """A mission request on the corridor: the reference planner on 'wet > len > sticker'."""
    body = {
        "map": "corridor",
        "start": "entrance",
        "goal": "backroom",
        "planner": planner,
        "instruction": "Carry this full tray to the backroom.",
        **extra,
    }
    if planner in ("reference", "oracle") and "ranking" not in extra:
        body["ranking"] = "wet > len > sticker"
    return body
