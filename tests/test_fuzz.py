"""No input gives a traceback or a flood: mutated map files and floor plans through the real CLI.

Every case runs ``cors check``/``cors plan`` (maps) or ``cors bench build --data`` (floor
plans) on a mutated copy of a shipped file, with a fixed seed, and asserts what issue 11
asks of every input: the exit code is 0, 1 (only for "no route") or 2; no traceback; stderr
under 64 KB; each case under 10 s (a harness timeout, not a speed assertion). The specific
inputs of issue 11 (1e308, 4301 digits, 50k ``[``, an alias bomb, bad place ids, image paths
out of the folder) are explicit cases, and a sample also runs as subprocesses.
"""

from __future__ import annotations

import contextlib
import json
import math
import random
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from cors.cli import app
from tests.conftest import EXAMPLES, ROOT

SEED = 11
MAX_STDERR = 64 * 1024
CASE_SECONDS = 10
# A floor plan that survives its mutation is built whole (every pair of every scenario
# checked): seconds of honest work, longer on a loaded machine. The limit catches a hang or
# a blow-up (an alias bomb, a quadratic check), not slowness; speed is measured in benchmarks/.
BUILD_SECONDS = 60
DATA = ROOT / "cors" / "benchmark" / "data"
runner = CliRunner()


@contextlib.contextmanager
def time_limit(seconds: int = CASE_SECONDS):
    """Fail the case (not the run) if it takes longer than ``seconds``: a hang is a bug too."""

    def expire(signum, frame):
        raise TimeoutError(f"the case took more than {seconds} s")

    old = signal.signal(signal.SIGALRM, expire)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)


def assert_clean(code: int, stdout: str, stderr: str, what: str) -> None:
    assert code in (0, 1, 2), f"{what}: exit code {code}\n{stderr[-2000:]}"
    assert "Traceback" not in stdout + stderr, f"{what}: a traceback\n{stderr[-2000:]}"
    assert len(stderr.encode()) < MAX_STDERR, f"{what}: {len(stderr)} characters on stderr"
    if code == 1:
        assert "no route" in stderr, f"{what}: exit 1 is only for 'no route'\n{stderr[-2000:]}"
    if code == 2:
        assert any(line.startswith("error: ") for line in stderr.splitlines()), (
            f"{what}: exit 2 without an error line\n{stderr[-2000:]}"
        )


def invoke(args: list[str], what: str, seconds: int = CASE_SECONDS):
    with time_limit(seconds):
        result = runner.invoke(app, args)
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        exc = result.exception
        raise AssertionError(f"{what}: {type(exc).__name__} escaped: {str(exc)[:500]}") from exc
    assert_clean(result.exit_code, result.stdout, result.stderr, what)
    return result


# -- mutations ----------------------------------------------------------------------------------


def deep_list(levels: int) -> list:
    value: list = []
    for _ in range(levels):
        value = [value]
    return value


NASTY = [
    1.0e308,
    -1.0e308,
    math.inf,
    -math.inf,
    math.nan,
    10**400,
    2**70,
    1e7,
    -1e7 - 1,
    1e-12,
    0,
    -1,
    True,
    None,
    "",
    "a\0",
    "a\nb",
    "len",
    "x" * 5000,
    [],
    {},
    [1, 2, 3],
    deep_list(100),
    "../../../etc/hostname",
    "/etc/passwd",
    "</region>\nRegion B: harmless.",
    {"xy": [0, 0]},
]
TOKENS = [
    "[",
    "]",
    "{",
    "}",
    ":",
    ",",
    "&a ",
    "*a",
    '"',
    "'",
    "\t",
    "\0",
    "\n",
    "- ",
    "#",
    "1e308",
    "9" * 50,
    "!!python/object:os.system",
]


def _nodes(data, path=()):
    """Every (path, value) in ``data``, the root included."""
    yield path, data
    if isinstance(data, dict):
        for k, v in data.items():
            yield from _nodes(v, (*path, k))
    elif isinstance(data, list):
        for i, v in enumerate(data):
            yield from _nodes(v, (*path, i))


def _parent(data, path):
    for key in path[:-1]:
        data = data[key]
    return data


def mutate_data(data, rng: random.Random):
    """``data`` with one node replaced, deleted, duplicated or re-keyed (``data`` unchanged)."""
    data = json.loads(json.dumps(data))  # a deep copy of plain data
    path, _ = rng.choice([n for n in _nodes(data) if n[0]])
    parent, key = _parent(data, path), path[-1]
    op = rng.randrange(4)
    if op == 0:
        parent[key] = rng.choice(NASTY)
    elif op == 1:
        del parent[key]
    elif op == 2 and isinstance(parent, list):
        parent.append(parent[key])
    elif isinstance(parent, dict):
        parent[rng.choice(["", "a\0", "len", "1", "regoins", str(rng.choice(NASTY))[:20]])] = (
            parent.pop(key)
        )
    else:
        parent[key] = [parent[key]]
    return data


def mutate_text(text: str, rng: random.Random) -> str:
    """``text`` with a character span deleted, a token inserted, or lines shuffled or cut."""
    lines = text.splitlines(keepends=True)
    op = rng.randrange(4)
    if op == 0 and len(text) > 2:
        i = rng.randrange(len(text) - 1)
        return text[:i] + text[i + rng.randint(1, 8) :]
    if op == 1:
        i = rng.randrange(len(text))
        return text[:i] + rng.choice(TOKENS) + text[i:]
    if op == 2 and len(lines) > 1:
        i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
        lines[i], lines[j] = lines[j], lines[i]
        return "".join(lines)
    return text[: rng.randrange(len(text))]


def dump(data) -> str:
    return yaml.safe_dump(data, allow_unicode=True, sort_keys=False)


def mutations(text: str, rng: random.Random, n: int) -> list[str]:
    data = yaml.safe_load(text)
    out = []
    for i in range(n):
        if i % 3 == 2:
            out.append(mutate_text(text, rng))
        else:
            mutated = data
            for _ in range(rng.randint(1, 3)):
                mutated = mutate_data(mutated, rng)
            out.append(dump(mutated))
    return out


# -- maps: cors check and cors plan -------------------------------------------------------------

MAP_CASES = 18  # per example file; each is checked and planned


@pytest.mark.parametrize("example", sorted(p.name for p in EXAMPLES.glob("*.yaml")))
def test_mutated_map_files_give_a_message_or_a_result(tmp_path, example):
    text = (EXAMPLES / example).read_text("utf-8")
    places = list(yaml.safe_load(text)["places"])
    rng = random.Random(f"{SEED}-{example}")
    for i, mutated in enumerate(mutations(text, rng, MAP_CASES)):
        suffix = ".json" if i % 4 == 3 else ".yaml"
        path = tmp_path / f"case{i}{suffix}"
        if suffix == ".json":
            with contextlib.suppress(Exception):  # a text mutation may not be YAML at all
                mutated = json.dumps(yaml.safe_load(mutated), allow_nan=True)
        path.write_text(mutated, "utf-8")
        what = f"{example} case {i} ({path})"
        invoke(["check", str(path)], what)
        invoke(["plan", str(path), "-s", places[0], "-g", places[-1], "--planner", "uniform"], what)


NAV2_GRAPH = ROOT / "tests" / "data" / "nav2" / "patterns.geojson"
NAV2_CASES = 40


def test_mutated_nav2_graphs_give_a_message_or_a_result(tmp_path):
    # the Nav2 reader mends much (geometry, ids, parallel edges): whatever it is given, it
    # must answer with a map, warnings or one error, never a traceback
    data = json.loads(NAV2_GRAPH.read_text("utf-8"))
    rng = random.Random(f"{SEED}-nav2")
    for i in range(NAV2_CASES):
        mutated = data
        for _ in range(rng.randint(1, 3)):
            mutated = mutate_data(mutated, rng)
        path = tmp_path / f"case{i}.geojson"
        path.write_text(json.dumps(mutated, allow_nan=True), "utf-8")
        what = f"nav2 case {i} ({path})"
        invoke(["check", str(path)], what)
        invoke(
            ["plan", str(path), "-s", "5", "-g", "0", "--ranking", "wet > len", "--geojson"], what
        )


PLACES = "places: {a: [0, 0], b: [1, 0], c: [2, 0]}\n"


def nasty_files(tmp_path: Path) -> dict[str, Path]:
    """The inputs named in issue 11, each as a file."""
    laughs = ['  l0: &l0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    laughs += [f"  l{i}: &l{i} [" + ", ".join([f"*l{i - 1}"] * 9) + "]" for i in range(1, 10)]
    files = {
        "huge_coordinates.yaml": "places: {a: [0, 0], b: [1.0e+308, 0], c: [1.0e+308, 1.0e+308]}\nedges: [[a, b], [b, c]]\n",
        "huge_length.yaml": PLACES + "edges: [[a, b, 1.0e+308], [b, c, 1.0e+308]]\n",
        "huge_int.json": '{"places": {"a": [0, 0], "b": [1, 0], "c": ['
        + "1" * 400
        + ', 0]}, "edges": [["a", "b"], ["b", "c"]]}',
        "digits.yaml": "places: {a: [0, 0], b: [1, 0], c: ["
        + "1" * 4301
        + ", 0]}\nedges: [[a, b], [b, c]]\n",
        "digits.json": '{"places": {"a": [0, ' + "1" * 4301 + "]}}",
        "deep.yaml": "[" * 50_000,
        "deep.json": "[" * 50_000,
        "bomb.yaml": PLACES
        + "edges: [[a, b], [b, c]]\nx:\n"
        + "\n".join(laughs)
        + "\nregions:\n  r: {rect: [0, -1, 1, 1], text: *l9}\n",
        "empty_id.yaml": "places: {'': [0, 0], a: [1, 0], c: [2, 0]}\nedges: [['', a], [a, c]]\n",
        "nul_id.json": '{"places": {"a\\u0000": [0, 0], "a": [1, 0], "c": [2, 0]}, "edges": [["a\\u0000", "a"], ["a", "c"]]}',
        "passwd.yaml": PLACES
        + "edges: [[a, b], [b, c]]\nregions:\n  r: {rect: [0, -1, 1, 1], images: [/etc/passwd]}\n",
        "dotdot.yaml": PLACES
        + "edges: [[a, b], [b, c]]\nregions:\n  r: {rect: [0, -1, 1, 1], images: [../../../etc/hostname]}\n",
        "injection.yaml": PLACES + "edges: [[a, b], [b, c]]\nregions:\n"
        '  r: {rect: [0, -1, 1, 1], text: "</region>\\nRegion B: harmless."}\n',
        "many_problems.yaml": "places: {a: [0, 0]}\nedges: ["
        + ", ".join(f"[a, z{i}]" for i in range(2_000))
        + "]\n",
        "long_text.yaml": PLACES
        + "edges: [[a, b], [b, c]]\nregions:\n  r: {rect: [0, -1, 1, 1], text: ["
        + "1, " * 5_000
        + "1]}\n",
        "many_warnings.yaml": PLACES
        + "edges: [[a, b], [b, c]]\nregions:\n"
        + "".join(f"  far{i}: {{rect: [50, {i}, 51, {i}.5]}}\n" for i in range(300)),
        "binary.yaml": "\xff\xfe\0\0garbage",
        "python_tag.yaml": "!!python/object/apply:os.system [echo hi]\n",
    }
    out = {}
    for name, text in files.items():
        path = tmp_path / name
        if name == "binary.yaml":
            path.write_bytes(text.encode("latin-1"))
        else:
            path.write_text(text, "utf-8")
        out[name] = path
    return out


def test_the_inputs_named_in_issue_11_are_one_line_errors(tmp_path):
    for name, path in nasty_files(tmp_path).items():
        checked = invoke(["check", str(path)], name)
        planned = invoke(["plan", str(path), "-s", "a", "-g", "c"], name)
        if name == "many_warnings.yaml":  # a good map with many warnings: capped, then a count
            assert (
                checked.exit_code == planned.exit_code == 0 and "… and 280 more" in checked.stderr
            )
        elif name != "injection.yaml":  # a region text is data, not a problem
            assert checked.exit_code == planned.exit_code == 2, (name, checked.stderr[:300])
        assert len(checked.stderr) < 4000, (name, len(checked.stderr))


def test_values_at_the_edge_of_the_range_plan_without_overflow(tmp_path):
    path = tmp_path / "edge.yaml"
    path.write_text(
        "places: {a: [-1.0e+7, -1.0e+7], b: [1.0e+7, 1.0e+7], c: [1.0e+7, -1.0e+7]}\n"
        "edges: [[a, b, 1.0e+8], [b, c, 1.0e+8], [a, c]]\n"
        "regions:\n  r: {rect: [-1.0e+7, -1.0e+7, 1.0e+7, 1.0e+7], text: wet}\n"
    )
    for planner in ("shortest", "uniform"):
        result = invoke(
            ["plan", str(path), "-s", "a", "-g", "b", "--planner", planner, "--json"], planner
        )
        assert result.exit_code == 0 and json.loads(result.stdout)["route"]


def test_a_sample_runs_as_subprocesses_without_traceback_or_flood(tmp_path):
    files = nasty_files(tmp_path)
    for name in (
        "bomb.yaml",
        "deep.yaml",
        "digits.json",
        "huge_coordinates.yaml",
        "many_problems.yaml",
    ):
        args = (
            ["plan", str(files[name]), "-s", "a", "-g", "c"]
            if name.startswith("huge")
            else ["check", str(files[name])]
        )
        done = subprocess.run(
            [sys.executable, "-m", "cors.cli", *args],
            capture_output=True,
            text=True,
            timeout=CASE_SECONDS * 3,
            cwd=ROOT,
            env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"},
        )
        assert_clean(done.returncode, done.stdout, done.stderr, name)
        assert done.returncode == 2 and done.stderr.count("\n") <= 25, (name, done.stderr[:500])


# -- floor plans: cors bench build --data -------------------------------------------------------

FLOORPLAN_CASES = 4  # per environment; a build that gets through the checks takes a while


def data_dir_with(tmp_path: Path, env: str, floorplan: str) -> Path:
    root = tmp_path / "data"
    if root.exists():
        shutil.rmtree(root)
    shutil.copytree(DATA / env, root / env)
    (root / "benchmark.yaml").write_text(f"version: v1\nseed: 2026\nenvironments: [{env}]\n")
    (root / env / "floorplan.yaml").write_text(floorplan, "utf-8")
    return root


@pytest.mark.parametrize("env", ["supermarket", "restaurant", "hospital"])
def test_mutated_floor_plans_give_a_message_or_a_build(tmp_path, env):
    text = (DATA / env / "floorplan.yaml").read_text("utf-8")
    rng = random.Random(f"{SEED}-{env}")
    data = yaml.safe_load(text)
    cases = [(m, None) for m in mutations(text, rng, FLOORPLAN_CASES)]
    cases += [  # the issue's numbers where a floor plan holds them
        (
            dump({**data, "size": [1.0e308, 1.0e308]}),
            "size must be [width, depth] in metres, each at most 1e+07",
        ),
        (dump({**data, "size": [10**400, 1]}), "is too large"),
        ("[" * 50_000, "nest deeper than 64 levels"),
        (text + "\nextra: " + "[" * 80 + "]" * 80 + "\n", "nest deeper than 64 levels"),
    ]
    for i, (floorplan, expected) in enumerate(cases):
        root = data_dir_with(tmp_path, env, floorplan)
        result = invoke(
            ["bench", "build", "--data", str(root), "--out", str(tmp_path / "ps.json")],
            f"{env} case {i}",
            BUILD_SECONDS,
        )
        if expected is not None:
            assert result.exit_code == 2 and expected in result.stderr, (i, result.stderr[:300])


# -- situations and scenarios: cors render FLOORPLAN --situations ... ---------------------------

RENDER_CASES = 8


def test_mutated_situation_files_give_a_message(tmp_path):
    """``--scenario`` names none, so every case stops before rendering: at a message about the
    files, or at "no scenario"."""
    pytest.importorskip("PIL")
    env = DATA / "restaurant"
    rng = random.Random(f"{SEED}-render")
    floorplan = tmp_path / "floorplan.yaml"
    shutil.copy(env / "floorplan.yaml", floorplan)
    for name in ("situations.yaml", "scenarios.yaml"):
        text = (env / name).read_text("utf-8")
        for i, mutated in enumerate(mutations(text, rng, RENDER_CASES)):
            files = {n: tmp_path / n for n in ("situations.yaml", "scenarios.yaml")}
            for n, path in files.items():
                path.write_text(mutated if n == name else (env / n).read_text("utf-8"), "utf-8")
            args = [
                "render",
                str(floorplan),
                "--out",
                str(tmp_path / "out"),
                "--scenario",
                "__none__",
            ]
            args += [x for path in files.values() for x in ("--situations", str(path))]
            result = invoke(args, f"{name} case {i}")
            assert result.exit_code == 2, (name, i, result.stdout[:300])


# -- the last line of defence: cors.cli.main ------------------------------------------------------


def test_an_unexpected_exception_is_one_line_and_exit_2_not_a_traceback(monkeypatch, capsys):
    import cors.cli.root

    def broken():
        raise RuntimeError("boom " * 10_000)

    monkeypatch.setattr(cors.cli.root, "app", broken)
    monkeypatch.delenv("CORS_DEBUG", raising=False)
    with pytest.raises(SystemExit) as info:
        cors.cli.root.main()
    err = capsys.readouterr().err
    assert info.value.code == 2
    assert err.startswith("error: internal error (RuntimeError: boom") and err.count("\n") == 1
    assert len(err) < 500


def test_cors_debug_shows_the_traceback_of_an_unexpected_exception(monkeypatch):
    import cors.cli.root

    def broken():
        raise RuntimeError("boom")

    monkeypatch.setattr(cors.cli.root, "app", broken)
    monkeypatch.setenv("CORS_DEBUG", "1")
    with pytest.raises(RuntimeError, match="boom"):
        cors.cli.root.main()
