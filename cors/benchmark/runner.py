"""The resumable benchmark runner: planners × problems → ``results.jsonl`` and ``summary.json``.

A planner that reads the instruction solves every problem (five instructions per scenario
and endpoint pair); one that does not solves each scenario and pair once. Every record is
appended to ``results.jsonl`` as one whole line and flushed, so a run can be killed at any
moment: run again with the same output directory and finished records are skipped, and a
torn last line (a kill in the middle of a write) is dropped and redone. ``summary.json`` is
computed from the records alone.
"""

from __future__ import annotations

import asyncio
import json
import os
import platform
import time
from collections.abc import Awaitable, Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cors import __version__
from cors.benchmark.metrics import judge_record, pair_agreement_counts, summarise
from cors.benchmark.selection import Selection, check_same
from cors.benchmark.spec import crossed, is_detour
from cors.errors import CorsError
from cors.models.errors import Deferred
from cors.planners import Planner, PlanResult, Problem

RESULTS = "results.jsonl"
SUMMARY = "summary.json"
RUN = "run.json"


class RunError(CorsError):
    """A run cannot start or go on (an unreadable results file, a mismatched benchmark)."""


@dataclass(frozen=True)
class Task:
    """One planner on one problem: ``record_id`` is the problem id, or the pair id for a
    planner that reads no instruction."""

    planner: str
    record_id: str
    problem: Any  # cors.benchmark.BenchProblem


def record_id(problem: Any, reads_instruction: bool) -> str:
    """The id a record is stored under: the problem's, or its (scenario, pair)'s."""
    return problem.id if reads_instruction else problem.id.rsplit("/", 1)[0]


def plan_tasks(
    problem_set: Any,
    planners: Mapping[str, Planner],
    envs: Sequence[str] | None = None,
    selection: Selection | None = None,
) -> list[Task]:
    """Every (planner, problem) the run needs, in a fixed order.

    With a partial ``selection`` a planner that reads no instruction solves the endpoint
    pairs of the selected problems."""
    unknown = sorted(set(envs or ()) - set(problem_set.environments))
    if unknown:
        raise RunError(
            f"unknown environment {', '.join(unknown)}; choose from {', '.join(problem_set.environments)}"
        )
    keep = set(envs) if envs else set(problem_set.environments)
    selected = {p.id for p in selected_problems(problem_set, envs, selection)}
    tasks = []
    for name, planner in planners.items():
        if planner.reads_instruction:
            chosen = [p for p in problem_set.problems if p.id in selected]
        else:
            chosen = [g[0] for g in problem_set.pairs() if g[0].env in keep and any(p.id in selected for p in g)]
        tasks += [Task(name, record_id(p, planner.reads_instruction), p) for p in chosen]
    return tasks


def selected_problems(problem_set: Any, envs: Sequence[str] | None = None,
                      selection: Selection | None = None) -> list[Any]:
    """The problems of ``envs`` (default all) that ``selection`` keeps (default all)."""
    keep = set(envs) if envs else set(problem_set.environments)
    problems = [p for p in problem_set.problems if p.env in keep]
    return selection.choose(problems) if selection is not None else problems


def make_record(
    task: Task,
    planner: Planner,
    result: PlanResult,
    version: str,
    wall: float,
    settings: Mapping[str, Any] | None = None,
    texts: Mapping[str, str] | None = None,
) -> dict[str, Any]:
    """The stored row for one planner's answer: ids, provenance, route, metric inputs, trace,
    timings."""
    settings = settings or {}
    p = task.problem
    scenario = p.scenario
    ref = p.reference_route
    ref_crossed = sorted(crossed(ref))
    ref_detour = is_detour(ref.length, p.shortest_length)
    route = result.route
    got_crossed = None if route is None else sorted(crossed(route))
    got_detour = None if route is None else is_detour(route.length, p.shortest_length)
    record: dict[str, Any] = {
        "id": task.record_id,
        "planner": task.planner,
        "benchmark": version,
        "env": p.env,
        "scenario": scenario.id,
        "scenario_number": scenario.number,
        "type": scenario.type,
        "condition": scenario.condition,
        "pair": p.pair,
        "level": p.level if planner.reads_instruction else None,
        "phrasing": p.phrasing if planner.reads_instruction else None,
        "start": p.start,
        "goal": p.goal,
        "status": result.status,
        "route": None if route is None else list(route.places),
        "length": None if route is None else round(route.length, 6),
        "inside": {} if route is None else {r: round(m, 6) for r, m in sorted(route.inside.items())},
        "crossed": got_crossed,
        "detour": got_detour,
        "reference": {
            "crossed": ref_crossed,
            "detour": ref_detour,
            "length": round(ref.length, 6),
            "ranking": str(scenario.reference),
        },
        "shortest_length": round(p.shortest_length, 6),
        "critical": sorted(scenario.critical),
        "detour_right": scenario.detour_right,
        "outcome": judge_record(
            crossed=got_crossed,
            detour=got_detour,
            ref_crossed=ref_crossed,
            ref_detour=ref_detour,
            critical=scenario.critical,
            detour_right=scenario.detour_right,
        ),
        "trace": {
            "ranking": None if result.ranking is None else result.ranking.to_json(),
            "judgments": [j.to_json() for j in result.judgments],
            "rounds": result.rounds,
            "calls": result.calls,
            "fallbacks": result.fallbacks,
            "upper_bound": result.upper_bound,
            "usage": dict(result.usage),
            **({"notes": dict(result.notes)} if result.notes else {}),
        },
        "seconds": round(result.seconds, 6),
        "wall_seconds": round(wall, 6),
        "describer": settings.get("describer", "source"),
    }
    if texts is not None and record["describer"] != "source":
        record["texts"] = dict(texts)  # what the planner read, where it is not the source text
    if planner.uses_model:
        record["model"] = settings.get("model")
        record["prompt_version"] = settings.get("prompt_version")
    if result.judgments:
        agree, total = pair_agreement_counts(record["trace"]["judgments"], scenario.reference)
        if total:
            record["pairs"] = {"agree": agree, "total": total}
    return record


def _parse(path: Path) -> tuple[list[dict[str, Any]], int, int]:
    """The records of a results file, the byte length of its whole lines, and its size.

    Every record is written as one line ending in a newline, so bytes after the last
    newline are a write cut short by a kill. A whole line that is not JSON is damage, not a
    kill: that is an error naming the line, and nothing is dropped.
    """
    data = path.read_bytes()
    whole = data.rfind(b"\n") + 1
    records = []
    for i, line in enumerate(data[:whole].split(b"\n")[:-1]):
        if not line.strip():
            continue
        try:
            records.append(json.loads(line))
        except ValueError:
            raise RunError(
                f"{path}: line {i + 1} is not a whole JSON record; the file is damaged "
                "(move it away to start afresh)"
            ) from None
    return records, whole, len(data)


def read_records(path: Path) -> list[dict[str, Any]]:
    """The records of a results file; a torn last line is cut off the file, to be redone."""
    if not path.exists():
        return []
    records, whole, size = _parse(path)
    if whole < size:
        with path.open("r+b") as f:
            f.truncate(whole)
    return records


def write_json(path: Path, data: Any) -> None:
    """Write JSON atomically: a kill leaves the old file or the new one, never half of one."""
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(json.dumps(data, indent=2, sort_keys=True) + "\n", "utf-8")
    os.replace(tmp, path)


@dataclass(frozen=True)
class RunResult:
    summary: dict[str, Any]
    done: int  # records written by this run
    skipped: int  # records found finished
    out: Path
    deferred: int = 0  # problems waiting on answers set aside for a batch file


async def run_benchmark(
    problem_set: Any,
    planners: Mapping[str, Planner],
    out: str | Path,
    *,
    envs: Sequence[str] | None = None,
    jobs: int = 4,
    progress: Callable[[int, int, dict[str, Any] | None], None] | None = None,
    settings: Mapping[str, Any] | None = None,
    describe: Callable[[Any, Problem], Awaitable[Problem]] | None = None,
    selection: Selection | None = None,
) -> RunResult:
    """Run ``planners`` on the problem set, appending to ``out/results.jsonl``; resumable.

    ``jobs`` problems are planned at once (what matters for planners that wait on a model).
    ``progress(done, total, record)`` is called once at the start (record ``None``) and
    after every record. ``settings`` (model, describer, …) are stored in ``run.json``.
    ``describe(bench_problem, problem)`` may replace the problem's region texts (a VLM
    describer). ``selection`` makes the run partial (recorded in ``run.json``; going on
    with another selection is refused). A planner whose model answers are deferred to a batch file writes no
    record for that problem; a later run, after the batch is imported, goes on.
    """
    out = Path(out)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise RunError(f"cannot use {out} as the run directory: {exc.strerror or exc}") from None
    results_path = out / RESULTS
    existing = read_records(results_path)
    version = problem_set.version
    other = {r.get("benchmark") for r in existing} - {version}
    if other:
        raise RunError(
            f"{results_path} holds results of benchmark {', '.join(map(str, sorted(other)))}, "
            f"not {version}; use a new --out directory"
        )
    selection = selection or Selection()
    if existing:
        check_same(_read_run(out / RUN), selection, str(out))
    done = {(r["planner"], r["id"]) for r in existing}
    tasks = plan_tasks(problem_set, planners, envs, selection)
    todo = [t for t in tasks if (t.planner, t.record_id) not in done]
    write_json(
        out / RUN,
        {
            "benchmark": version,
            "cors_version": __version__,
            "python": platform.python_version(),
            "planners": {
                name: {
                    "label": getattr(p, "label", name),
                    "uses_model": p.uses_model,
                    "reads_instruction": p.reads_instruction,
                }
                for name, p in planners.items()
            },
            "envs": list(envs) if envs else sorted(problem_set.environments),
            "settings": dict(settings or {}),
            **_selection_entry(problem_set, envs, selection),
        },
    )
    total = len(tasks)
    count = total - len(todo)
    if progress:
        progress(count, total, None)

    semaphore = asyncio.Semaphore(max(1, jobs))
    deferred = 0
    with results_path.open("ab") as sink:

        async def solve(task: Task) -> None:
            nonlocal count, deferred
            async with semaphore:
                planner = planners[task.planner]
                t0 = time.perf_counter()
                problem = task.problem.problem()
                try:
                    if describe is not None:
                        problem = await describe(task.problem, problem)
                    result = await planner.plan(problem)
                except Deferred:
                    deferred += 1  # its answers are in a batch file; the next run goes on
                    return
                record = make_record(
                    task, planner, result, version, time.perf_counter() - t0, settings, problem.texts
                )
                sink.write((json.dumps(record, sort_keys=True) + "\n").encode("utf-8"))
                sink.flush()
                existing.append(record)
                count += 1
                if progress:
                    progress(count, total, record)

        running = [asyncio.ensure_future(solve(t)) for t in todo]
        try:
            await asyncio.gather(*running)
        except BaseException:
            for fut in running:
                fut.cancel()
            await asyncio.gather(*running, return_exceptions=True)
            raise
    wanted = {(t.planner, t.record_id) for t in tasks}
    summary = summarise(r for r in existing if (r["planner"], r["id"]) in wanted)
    summary["benchmark"] = version
    summary.update(_selection_entry(problem_set, envs, selection))
    write_json(out / SUMMARY, summary)
    return RunResult(summary, len(todo) - deferred, total - len(todo), out, deferred)


def _read_run(path: Path) -> dict[str, Any] | None:
    try:
        return json.loads(path.read_text("utf-8"))
    except (OSError, ValueError):
        return None


def _selection_entry(problem_set: Any, envs: Sequence[str] | None, selection: Selection) -> dict[str, Any]:
    """``{"selection": {globs or sample and seed, n, of}}`` for a partial run, else nothing."""
    spec = selection.spec()
    if spec is None:
        return {}
    n = len(selected_problems(problem_set, envs, selection))
    return {"selection": {**spec, "n": n, "of": len(selected_problems(problem_set, envs))}}


def load_results(out: str | Path) -> list[dict[str, Any]]:
    """The records of a run directory (for reports), without changing the file."""
    path = Path(out) / RESULTS
    if not path.exists():
        raise RunError(f"{out}: no {RESULTS}; run 'cors bench run --out {out}' first")
    return _parse(path)[0]
