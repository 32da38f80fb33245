"""The README works as copied: every command and snippet that needs no API key is run.

The README's fenced blocks are read as a user would copy them, in order, in a fresh folder
holding a copy of ``examples/``: ``bash`` blocks line by line (``\\`` continues a line,
``&&`` chains commands, ``#`` starts a comment), a ``yaml`` block whose first line is
``# FILE`` is written to FILE, and ``python`` blocks are executed. ``pip install`` and
``export`` lines set up the user's environment and are not run here (the suite already runs
in an installed environment); a command that names a hosted model (``--model`` with a
provider) needs a key and is skipped. Nothing else is skipped, so an example that drifts from
the code fails this test.

A ``cors`` command runs with the words the README gives it, in the test's process (the
``cors`` console script's ``main``, as ``cors`` runs it) rather than in a new interpreter
each: importing the package again for each of a dozen commands was most of this test's time.
The simulator's command, which starts worker processes of its own, runs as ``python -m
cors.cli`` in a new interpreter, and so do the ``python`` blocks.
"""

from __future__ import annotations

import contextlib
import io
import os
import re
import shlex
import shutil
import subprocess
import sys
import traceback
from pathlib import Path

import pytest

from tests.conftest import EXAMPLES, ROOT

README = ROOT / "README.md"
FENCE = re.compile(r"^```(\w*)\n(.*?)^```", re.M | re.S)
SETUP = ("pip", "export", "python", "ruff", "mypy")  # setup and lint: .ci/run lints itself


def blocks(text: str) -> list[tuple[str, str]]:
    """The README's fenced code blocks as (language, body), in order."""
    return [(m.group(1), m.group(2)) for m in FENCE.finditer(text)]


def commands(body: str) -> list[list[str]]:
    """The commands of a bash block: continuation lines joined, comments and ``&&`` split."""
    joined = re.sub(r"\\\n\s*", " ", body)
    out: list[list[str]] = []
    for line in joined.splitlines():
        words = shlex.split(line, comments=True)
        while words:
            cut = words.index("&&") if "&&" in words else len(words)
            if words[:cut]:
                out.append(words[:cut])
            words = words[cut + 1 :]
    return out


def needs_key(argv: list[str]) -> bool:
    """A command that would call a hosted model (it needs an API key and the network)."""
    for flag in ("--model", "--describer", "--repaint"):
        if flag in argv:
            value = argv[argv.index(flag) + 1]
            if ":" in value:
                return True
    return False


@pytest.fixture()
def workdir(tmp_path: Path) -> Path:
    shutil.copytree(EXAMPLES, tmp_path / "examples")
    return tmp_path


def run_cors(argv: list[str], cwd: Path) -> subprocess.CompletedProcess[str]:
    """``argv`` run in a new interpreter, as ``python -m cors.cli ARGS``."""
    env = dict(os.environ, PYTHONPATH=str(ROOT), NO_COLOR="1", COLUMNS="120")
    return subprocess.run(
        [sys.executable, "-m", "cors.cli", *argv[1:]],
        cwd=cwd,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )


def run_cors_here(argv: list[str], cwd: Path, monkeypatch) -> subprocess.CompletedProcess[str]:
    """``argv`` run in this process through the console script's ``main`` (its one-line
    errors and exit codes included), in ``cwd``; the same result as :func:`run_cors`."""
    from cors.cli import main

    monkeypatch.chdir(cwd)
    monkeypatch.setattr(sys, "argv", list(argv))
    monkeypatch.setenv("NO_COLOR", "1")
    monkeypatch.setenv("COLUMNS", "120")
    out, err = io.StringIO(), io.StringIO()
    code: int | str | None = 0
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            main()
        except SystemExit as exc:
            code = exc.code
        except BaseException:  # noqa: BLE001 - reported as the traceback a user would see
            traceback.print_exc()
            code = 1
    code = 0 if code is None else code if isinstance(code, int) else 1
    return subprocess.CompletedProcess(argv, code, out.getvalue(), err.getvalue())


def test_readme_has_runnable_examples():
    kinds = [lang for lang, _ in blocks(README.read_text())]
    assert "bash" in kinds and "python" in kinds and "yaml" in kinds


# The simulator's command needs nothing the others make and takes the longest: it is its own
# test so that a parallel run of the suite spreads the work.
GROUPS = {"simulator": lambda argv: argv[:2] == ["cors", "render"]}
GROUPS["the rest"] = lambda argv: not GROUPS["simulator"](argv)


@pytest.mark.parametrize("group", list(GROUPS))
def test_every_readme_example_runs_as_copied(workdir: Path, group: str, monkeypatch):
    takes = GROUPS[group]
    ran = 0
    for lang, body in blocks(README.read_text()):
        if lang == "yaml":
            first = body.splitlines()[0]
            assert first.startswith("# "), f"a yaml block must name its file: {first!r}"
            (workdir / first[2:].split()[0]).write_text(body)
        elif lang == "python" and group == "the rest":
            proc = subprocess.run(
                [sys.executable, "-c", body],
                cwd=workdir,
                capture_output=True,
                text=True,
                env=dict(os.environ, PYTHONPATH=str(ROOT)),
                timeout=300,
            )
            assert proc.returncode == 0, f"README python snippet failed:\n{body}\n{proc.stderr}"
            ran += 1
        elif lang == "bash":
            for argv in commands(body):
                if argv[0] in SETUP or needs_key(argv) or not takes(argv):
                    continue
                assert argv[0] == "cors", f"README command not understood: {shlex.join(argv)}"
                proc = (
                    run_cors(argv, workdir)
                    if group == "simulator"
                    else run_cors_here(argv, workdir, monkeypatch)
                )
                assert proc.returncode == 0, (
                    f"README command failed ({proc.returncode}): {shlex.join(argv)}\n"
                    f"{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}"
                )
                assert "Traceback" not in proc.stderr
                ran += 1
    assert ran >= (1 if group == "simulator" else 10)
