"""A planner added by another package: one registry entry, shipped under the
``cors.planners`` entry point group, and it is in ``cors bench run --help``, the dry run,
the report (its label and place among the rows) and the viewer's filter — no other table
names it. The package is a temporary folder on ``PYTHONPATH`` with a ``.dist-info`` whose
``entry_points.txt`` declares the spec; every command runs in a process of its own, as
the console script would."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import textwrap

import pytest

from tests.conftest import ROOT
from tests.models.conftest import PLANTED_KEY
from tests.models.fake_server import anthropic_handler

LABEL = "Careful detours (a test's plugin)"
PLUGIN = '''
"""A test's planner: asks WorthDetour of every region, keeps the ones worth a detour
above len and the others below."""

from cors.core.ranking import Ranking
from cors.planners.base import BasePlanner
from cors.planners.classical import plan_on
from cors.planners.registry import PlannerSpec


class Careful(BasePlanner):
    name = "careful"
    uses_model = True
    reads_instruction = True

    def __init__(self, judge):
        self.judge = judge

    async def _plan(self, problem):
        above, below = [], []
        for rid, text in problem.region_texts().items():
            verdict = await self.judge.worth_detour(problem.instruction, text)
            (above if verdict.answer == "detour" else below).append(rid)
        levels = [" = ".join(above)] * bool(above) + ["len"] + [" = ".join(below)] * bool(below)
        return plan_on(problem, Ranking.parse(" > ".join(levels)))


SPEC = PlannerSpec("careful", "Careful detours (a test's plugin)", 75, True, True,
                   lambda judge, seed=0: Careful(judge), "a test's plugin: WorthDetour alone")
'''
PROBLEMS = "restaurant-v2/s1/p00/*"


@pytest.fixture
def plugin_env(tmp_path):
    """The environment of a process that has the plugin package installed."""
    site = tmp_path / "site"
    (site / "careful_plugin").mkdir(parents=True)
    (site / "careful_plugin" / "__init__.py").write_text(textwrap.dedent(PLUGIN))
    info = site / "careful_plugin-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: careful-plugin\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text("[cors.planners]\ncareful = careful_plugin:SPEC\n")
    env = {k: v for k, v in os.environ.items() if not k.startswith(("ANTHROPIC_", "OPENAI_"))}
    return {
        **env,
        "PYTHONPATH": os.pathsep.join([str(site), str(ROOT)]),
        "COLUMNS": "250",
        "ANTHROPIC_API_KEY": PLANTED_KEY,
    }


def cors(env, *args):
    done = subprocess.run(
        [sys.executable, "-c", "from cors.cli import main; main()", *args],
        capture_output=True,
        text=True,
        env=env,
        check=False,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_a_planner_from_an_entry_point_is_in_every_table_the_registry_feeds(
    plugin_env, server, tmp_path
):
    server.handler = anthropic_handler
    # the command line's choices and help: among the planners that need a model
    help_text = cors(plugin_env, "bench", "run", "--help")
    among = r"\(no model\); [\w, ]*\bcareful\b[\w, ]* \(need --model\)"
    assert re.search(among, help_text), help_text
    model = [
        "--model",
        "anthropic:claude-haiku-4-5",
        "--base-url",
        server.url,
        "--cache",
        str(tmp_path / "cache.sqlite"),
        "--problems",
        PROBLEMS,
        "-q",
    ]
    # the dry run counts its questions: one WorthDetour a region, for each of the 5 problems
    dry = cors(
        plugin_env,
        "bench",
        "run",
        "--planners",
        "careful",
        *model,
        "--dry-run",
        "--out",
        str(tmp_path / "dry"),
    )
    counted = re.search(r"anthropic:claude-haiku-4-5: (\d+) model calls would be sent", dry)
    calls = int(counted.group(1))
    assert calls > 0 and calls % 5 == 0 and server.requests == []
    # a run, then the report: its label, in its place between CoRS and the reference judge
    out = tmp_path / "run"
    cors(
        plugin_env,
        "bench",
        "run",
        "--planners",
        "shortest,reference,careful",
        *model,
        "--out",
        str(out),
    )
    assert len(server.requests) == calls  # the dry run counted what the run sent
    report = cors(plugin_env, "bench", "report", str(out), "--no-ci")
    table = report.split("### Table I")[1].split("\n\n")[1]
    rows = [line.split(" | ")[0].lstrip("| ") for line in table.splitlines()[2:]]
    assert rows == ["Shortest path", LABEL, "CoRS, reference judge (upper bound)"]
    # the viewer's planner filter
    cors(plugin_env, "bench", "view", str(out))
    html = (out / "viewer.html").read_text()
    data = json.loads(
        html.split('<script id="data" type="application/json">', 1)[1]
        .split("</script>", 1)[0]
        .replace("<\\/", "</")
    )
    assert {"id": "careful", "label": LABEL} in data["planners"]


def test_without_the_package_the_planner_is_unknown(plugin_env, tmp_path):
    env = {**plugin_env, "PYTHONPATH": str(ROOT)}
    args = ["bench", "run", "--planners", "careful", "--out", str(tmp_path / "x")]
    done = subprocess.run(
        [sys.executable, "-c", "from cors.cli import main; main()", *args],
        capture_output=True,
        text=True,
        env=env,
        check=False,
        timeout=300,
    )
    assert done.returncode == 2 and "unknown planner 'careful'" in done.stderr
