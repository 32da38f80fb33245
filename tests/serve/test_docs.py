"""The service's docs work as written: the curl sessions of docs/service.md and of the
README's service section, and the robot's client, run against a real ``cors serve`` on
loopback, each output compared with the one the doc shows.

A ``console`` block is a shell session: ``$ `` starts a command (a line ending in ``\\``
goes on), the lines up to the next command are its output, where ``...`` stands for
anything. ``$ cors serve ARGS &`` starts the server (with ``--port 0``, a journal of the
test's own); the others run in order in one bash, in a folder holding a copy of
``examples/``, with ``http://127.0.0.1:8000`` the server's address and ``cors`` this
checkout's. A ``python`` block of docs/service.md runs after the session, its output
compared with the ``text`` block that follows it (the README's are run by
tests/test_readme.py). A ``bash`` block of docs/service.md may only install or name a hosted
model (it needs a key): nothing else is left unrun.
"""

from __future__ import annotations

import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import EXAMPLES, ROOT
from tests.serve.conftest import Server

DOCS = {"service": ROOT / "docs" / "service.md", "readme": ROOT / "README.md"}
FENCE = re.compile(r"^```(\w*)\n(.*?)^```", re.MULTILINE | re.DOTALL)
DEFAULT = "http://127.0.0.1:8000"
MARK = "@@cors-doc-command@@"


def blocks(text: str) -> list[tuple[str, str]]:
    return [(m.group(1), m.group(2)) for m in FENCE.finditer(text)]


def session(body: str) -> list[tuple[str, str]]:
    """A console block as ``(command, expected output)`` pairs."""
    out: list[tuple[str, list[str]]] = []
    going_on = False
    for line in body.splitlines():
        if going_on:
            out[-1] = (out[-1][0] + "\n" + line, out[-1][1])
        elif line.startswith("$ "):
            out.append((line[2:], []))
        else:
            assert out, f"output before any command: {line!r}"
            out[-1][1].append(line)
        going_on = line.endswith("\\")
    return [(cmd, "\n".join(lines)) for cmd, lines in out]


def matches(expected: str, got: str) -> bool:
    pattern = ".*?".join(re.escape(part) for part in expected.strip().split("..."))
    return re.fullmatch(pattern, got.strip(), re.DOTALL) is not None


def serve_args(command: str) -> list[str] | None:
    """The arguments of ``cors serve ARGS &``, or None for any other command."""
    words = shlex.split(command)
    if words[:2] == ["cors", "serve"] and words[-1] == "&":
        return words[2:-1]
    return None


def needs_key(words: list[str]) -> bool:
    return any(
        flag in words and ":" in words[words.index(flag) + 1] for flag in ("--model", "--describer")
    )


@pytest.fixture(scope="module")
def tools():
    missing = [t for t in ("bash", "curl", "jq") if shutil.which(t) is None]
    if missing:
        if os.environ.get("CI"):
            pytest.fail(f"the docs' sessions need {', '.join(missing)}: CI must install them")
        pytest.skip(f"no {', '.join(missing)} on this machine")


@pytest.fixture(scope="module")
def servers(tmp_path_factory):
    """One server per set of arguments, shared by the docs that start the same one."""
    started: dict[tuple[str, ...], Server] = {}

    def get(args: list[str], cwd: Path) -> Server:
        key = tuple(args)
        if key not in started:
            tmp = tmp_path_factory.mktemp("doc-server")
            shutil.copytree(EXAMPLES, tmp / "examples")
            env = {"CORS_JOURNAL": str(tmp / "journal.sqlite")}
            started[key] = Server(args, tmp, env).start()
        return started[key]

    yield get
    for server in started.values():
        server.stop()


def run_session(commands: list[str], cwd: Path, url: str) -> list[str]:
    """Each command's output (stdout and stderr), run in order in one bash."""
    cors = f"{shlex.quote(sys.executable)} -m cors.cli"
    script = [f'cors() {{ {cors} "$@"; }}']
    for cmd in commands:
        script += [f"echo {MARK}", cmd.replace(DEFAULT, url) + " 2>&1"]
    env = dict(os.environ, PYTHONPATH=str(ROOT), NO_COLOR="1", COLUMNS="120")
    proc = subprocess.run(
        ["bash", "-c", "\n".join(script)],
        cwd=cwd,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    return proc.stdout.split(MARK + "\n")[1:]


@pytest.mark.parametrize("doc", list(DOCS))
def test_the_docs_curl_sessions_and_client_run_as_written(doc, tools, servers, tmp_path):
    shutil.copytree(EXAMPLES, tmp_path / "examples")
    found = blocks(DOCS[doc].read_text())
    steps: list[tuple[str, str]] = []
    server = None
    for lang, body in found:
        if lang == "console":
            for cmd, expected in session(body):
                args = serve_args(cmd)
                if args is not None:
                    assert server is None, "one server per doc"
                    server = servers(args, tmp_path)
                else:
                    steps.append((cmd, expected))
        elif lang == "bash" and doc == "service":
            for line in body.splitlines():
                words = shlex.split(line, comments=True)
                assert not words or words[0] in ("pip", "export") or needs_key(words), (
                    f"a bash block the test does not run: {line!r} (make it a console session)"
                )
    assert server is not None and steps, f"{doc}: no session with a server"
    outputs = run_session([c for c, _ in steps], tmp_path, server.url)
    assert len(outputs) == len(steps)
    for (cmd, expected), got in zip(steps, outputs, strict=True):
        assert matches(expected, got), f"$ {cmd}\nexpected:\n{expected}\ngot:\n{got}"
    ran = 0
    for (lang, body), after in zip(found, found[1:] + [("", "")], strict=True):
        if lang != "python" or doc != "service":
            continue
        assert after[0] == "text", "a python block is followed by the text it prints"
        proc = subprocess.run(
            [sys.executable, "-c", body.replace(DEFAULT, server.url)],
            cwd=tmp_path,
            capture_output=True,
            text=True,
            timeout=120,
            check=False,
        )
        assert proc.returncode == 0, proc.stderr
        assert matches(after[1], proc.stdout), f"expected:\n{after[1]}\ngot:\n{proc.stdout}"
        ran += 1
    assert ran == (1 if doc == "service" else 0)
    assert "Traceback" not in server.output()
