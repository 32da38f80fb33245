"""Write the version-1 results fixture: two small run directories made by the code before
records had a type (commit 504428d), and the ``cors bench report`` output they gave.

Run from the repository root, with the code of that commit:

    python -m tests.benchmark.records_v1.make RENDER_DIR

RENDER_DIR is ``cors render restaurant --scenario restaurant-v2/s1 --out RENDER_DIR``. The
model answers come from the loopback fake server's script (tests/models/fake_server.py),
never from a model. ``main/`` has every planner on eight problems of three environments,
with Direct planning's requests of two problems failing in a first run and of one still
failing in a second (error records, one superseded); ``vlm/`` has CoRS and the shortest
path with a VLM describer on one endpoint pair, reading RENDER_DIR's images.

The CSV reports were changed once by hand since, when the CSV's ``planner`` column came to
hold the planner (``shortest``, not the row key ``shortest#1``) and every row of the tables
by type and of model use its row's ``label``; nothing else in them changed, and the markdown
reports are as that code gave them.
"""

from __future__ import annotations

import os
import shutil
import sys
from pathlib import Path

from typer.testing import CliRunner

from cors.benchmark import load_problem_set
from cors.cli import app
from tests.models.fake_server import FakeServer, Reply, anthropic_handler, text_of

HERE = Path(__file__).parent
MODEL = "anthropic:claude-haiku-4-5"
MAIN_PROBLEMS = (
    "supermarket-v2/s2/p00/*,supermarket-v2/s3/p00/base-1,"
    "hospital-v2/s7/p00/detailed-1,restaurant-v2/s1/p00/coarse-1"
)
VLM_PROBLEMS = "restaurant-v2/s1/p00/*"
FAILING = ("supermarket-v2/s2/p00/base-2", "hospital-v2/s7/p00/detailed-1")


def main(render_dir: str) -> None:
    os.environ["ANTHROPIC_API_KEY"] = "sk-fixture-not-a-key"
    runner = CliRunner()
    ps = load_problem_set()
    instruction = {p.id: p.instruction for p in ps.problems}
    failing = {"ids": set(FAILING)}
    server = FakeServer().start()

    def handler(seen):
        body = seen.body
        text = "".join(text_of(m["content"]) for m in body["messages"])
        is_route = "route" in body["output_config"]["format"]["schema"]["properties"]
        asked = (f"The robot's instruction: {instruction[i]}" for i in failing["ids"])
        if is_route and any(a in text for a in asked):
            return Reply(500, {"type": "error", "error": {"type": "api_error", "message": "down"}})
        return anthropic_handler(seen)

    server.handler = handler
    scratch = Path(os.environ.get("TMPDIR", "/tmp")) / "cors-records-v1-cache.sqlite"
    scratch.unlink(missing_ok=True)
    common = [
        "--model",
        MODEL,
        "--base-url",
        server.url,
        "--cache",
        str(scratch),
        "-q",
        "--retry-delay",
        "0",
        "--retry-pause",
        "0",
    ]
    try:
        for name in ("main", "vlm"):
            shutil.rmtree(HERE / name, ignore_errors=True)
        every = "shortest,uniform,oracle,reference,cors,absolute,direct,candidates"
        main_args = [
            "bench",
            "run",
            "--planners",
            every,
            "--problems",
            MAIN_PROBLEMS,
            "--out",
            str(HERE / "main"),
            *common,
        ]
        first = runner.invoke(app, main_args)
        print(first.output, first.exit_code)
        failing["ids"] = {FAILING[1]}
        second = runner.invoke(app, main_args)
        print(second.output, second.exit_code)
        vlm = runner.invoke(
            app,
            [
                "bench",
                "run",
                "--planners",
                "shortest,cors",
                "--problems",
                VLM_PROBLEMS,
                "--describer",
                MODEL,
                "--images",
                render_dir,
                "--out",
                str(HERE / "vlm"),
                *common,
            ],
        )
        print(vlm.output, vlm.exit_code)
    finally:
        server.stop()
        scratch.unlink(missing_ok=True)
    os.chdir(HERE)
    for name, dirs in (("main", ["main"]), ("vlm", ["vlm"]), ("both", ["main", "vlm"])):
        for fmt in ("md", "csv"):
            got = runner.invoke(app, ["bench", "report", *dirs, "--format", fmt])
            assert got.exit_code == 0, got.output
            (HERE / f"report-{name}.{fmt}").write_text(got.stdout, "utf-8")
    for name in ("main", "vlm"):
        (HERE / name / "run.lock").unlink(missing_ok=True)


if __name__ == "__main__":
    main(sys.argv[1])
