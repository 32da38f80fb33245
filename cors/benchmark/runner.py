"""The resumable benchmark runner: planners × problems → ``results.jsonl`` and ``summary.json``.

A planner that reads the instruction solves every problem (five instructions per scenario
and endpoint pair); one that does not solves each scenario and pair once. Every record is
appended to ``results.jsonl`` as one whole line and flushed, so a run can be killed at any
moment: run again with the same output directory and finished records are skipped, and a
torn last line (a kill in the middle of a write) is dropped and redone. ``summary.json`` is
computed from the records alone.

A model request that fails after its retries fails its problem, not the run: the other
problems go on, the failed ones are tried once more at the end (after ``retry_pause``
seconds), and those still failing are recorded with ``status: "error"`` and the reason.
Error records count in no metric, and the next run on the directory retries exactly them.
A spend cap, an exhausted quota, a broken cache or a wrong configuration still stop the run
(every further problem would meet them too).

One run writes to a directory at a time: the run holds an exclusive lock on its
``run.lock`` (released by the OS if the process dies), and a second run stops at once,
naming the first one's process.
"""

from __future__ import annotations

import asyncio
import contextlib
import fcntl
import json
import os
import platform
import socket
import time
from collections import Counter
from collections.abc import Awaitable, Callable, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cors import __version__
from cors.benchmark.metrics import judge_record, pair_agreement_counts, summarise
from cors.benchmark.record import SOURCE, Pairs, Record, RecordError, Reference, Trace
from cors.benchmark.selection import Selection, check_same
from cors.benchmark.spec import crossed, is_detour
from cors.errors import CorsError, JudgeError
from cors.models.errors import Deferred, ProviderError, QuotaExceeded
from cors.models.redact import redact_urls, redact_value
from cors.planners import Planner, PlanResult, Problem, Status, registry

RESULTS = "results.jsonl"
SUMMARY = "summary.json"
RUN = "run.json"
LOCK = "run.lock"
ERROR = Status.ERROR.value
"""The status of a record whose problem failed (a model request failed after its retries)."""
RETRY_PAUSE = 30.0
"""Seconds a run waits before trying its failed problems once more."""


class RunError(CorsError):
    """A run cannot start or go on (an unreadable results file, a mismatched benchmark)."""


class RunLocked(RunError):
    """Another process is running on the same run directory."""


_HELD: dict[Path, tuple[int, int]] = {}  # run directories this process holds: fd, depth


@contextlib.contextmanager
def run_lock(out: str | Path) -> Iterator[None]:
    """Hold the exclusive lock of run directory ``out`` (re-entrant within one process).

    ``fcntl.flock`` on ``out/run.lock``: the OS releases it when the process ends, however
    it ends, so a killed run never leaves a stale lock. A second process raises
    :class:`RunLocked` at once, naming the holder's process id, host and start time.
    """
    out = Path(out)
    try:
        out.mkdir(parents=True, exist_ok=True)
        key = out.resolve()
    except OSError as exc:
        raise RunError(f"cannot use {out} as the run directory: {exc.strerror or exc}") from None
    if key in _HELD:
        fd, depth = _HELD[key]
        _HELD[key] = (fd, depth + 1)
        try:
            yield
        finally:
            fd, depth = _HELD[key]
            _HELD[key] = (fd, depth - 1)
        return
    path = out / LOCK
    try:
        fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
    except OSError as exc:
        raise RunError(f"cannot create the lock file {path}: {exc.strerror or exc}") from None
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        holder = _holder(fd)
        os.close(fd)
        raise RunLocked(
            f"{out} is in use by another run ({holder}); wait for it to finish or use another --out"
        ) from None
    try:
        os.ftruncate(fd, 0)
        info = {
            "pid": os.getpid(),
            "host": socket.gethostname(),
            "started": time.strftime("%Y-%m-%d %H:%M:%S %Z"),
        }
        os.write(fd, (json.dumps(info) + "\n").encode("utf-8"))
        _HELD[key] = (fd, 1)
        yield
    finally:
        _HELD.pop(key, None)
        os.close(fd)  # closing the descriptor releases the lock


def _holder(fd: int) -> str:
    try:
        info = json.loads(os.pread(fd, 4096, 0).decode("utf-8") or "{}")
    except (OSError, ValueError):
        info = {}
    if not info.get("pid"):
        return "a process that has not written its id yet"
    return f"process {info['pid']} on {info.get('host', '?')}, started {info.get('started', '?')}"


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
            chosen = [
                g[0]
                for g in problem_set.pairs()
                if g[0].env in keep and any(p.id in selected for p in g)
            ]
        tasks += [Task(name, record_id(p, planner.reads_instruction), p) for p in chosen]
    return tasks


def error_record(
    task: Task, reason: str, version: str, wall: float, settings: Mapping[str, Any] | None = None
) -> Record:
    """The record of a problem that failed: its ids, ``status: "error"`` and why; no
    result (it counts in no metric) and a later run retries it."""
    settings = settings or {}
    p = task.problem
    return Record(
        id=task.record_id,
        planner=task.planner,
        benchmark=version,
        env=p.env,
        scenario=p.scenario.id,
        pair=p.pair,
        start=p.start,
        goal=p.goal,
        status=Status.ERROR,
        error=redact_urls(reason),
        model=settings.get("model"),
        prompt_version=settings.get("prompt_version"),
        describer=settings.get("describer", SOURCE),
        wall_seconds=round(wall, 6),
    )


def current_records(records: Iterable[Record]) -> dict[tuple[str, str], Record]:
    """The latest record of every (planner, id): an error row is superseded by a later result."""
    return {(r.planner, r.id): r for r in records}


def selected_problems(
    problem_set: Any, envs: Sequence[str] | None = None, selection: Selection | None = None
) -> list[Any]:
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
) -> Record:
    """The record of one planner's answer: ids, provenance, route, metric inputs, trace,
    timings."""
    settings = settings or {}
    p = task.problem
    scenario = p.scenario
    ref = p.reference_route
    reference = Reference(
        tuple(sorted(crossed(ref))),
        is_detour(ref.length, p.shortest_length),
        round(ref.length, 6),
        str(scenario.reference),
    )
    route = result.route
    got_crossed = None if route is None else tuple(sorted(crossed(route)))
    got_detour = None if route is None else is_detour(route.length, p.shortest_length)
    trace = Trace(
        ranking=None if result.ranking is None else tuple(result.ranking.groups),
        judgments=tuple(j.to_json() for j in result.judgments),
        rounds=result.rounds,
        calls=result.calls,
        fallbacks=result.fallbacks,
        upper_bound=result.upper_bound,
        usage=dict(result.usage),
        notes=dict(result.notes) or None,
    )
    describer = settings.get("describer", SOURCE)
    agree, total = (
        pair_agreement_counts(trace.judgments, scenario.reference) if result.judgments else (0, 0)
    )
    return Record(
        id=task.record_id,
        planner=task.planner,
        benchmark=version,
        env=p.env,
        scenario=scenario.id,
        scenario_number=scenario.number,
        type=scenario.type,
        condition=scenario.condition,
        pair=p.pair,
        level=p.level if planner.reads_instruction else None,
        phrasing=p.phrasing if planner.reads_instruction else None,
        start=p.start,
        goal=p.goal,
        status=Status(result.status),
        route=None if route is None else tuple(route.places),
        length=None if route is None else round(route.length, 6),
        inside={} if route is None else {r: round(m, 6) for r, m in sorted(route.inside.items())},
        crossed=got_crossed,
        detour=got_detour,
        reference=reference,
        shortest_length=round(p.shortest_length, 6),
        critical=tuple(sorted(scenario.critical)),
        detour_right=scenario.detour_right,
        outcome=judge_record(
            crossed=got_crossed,
            detour=got_detour,
            ref_crossed=reference.crossed,
            ref_detour=reference.detour,
            critical=scenario.critical,
            detour_right=scenario.detour_right,
        ),
        trace=trace,
        seconds=round(result.seconds, 6),
        wall_seconds=round(wall, 6),
        describer=describer,
        # what the planner read, where it is not the source text
        texts=dict(texts) if texts is not None and describer != SOURCE else None,
        model=settings.get("model") if planner.uses_model else None,
        prompt_version=settings.get("prompt_version") if planner.uses_model else None,
        pairs=Pairs(agree, total) if total else None,
    )


def _parse(path: Path) -> tuple[list[Record], int, int]:
    """The records of a results file, the byte length of its whole lines, and its size.

    Every record is written as one line ending in a newline, so bytes after the last
    newline are a write cut short by a kill. A whole line that is not a JSON record is
    damage, not a kill: that is an error naming the line, and nothing is dropped. Records of
    an older version are upgraded (:meth:`Record.from_json`).
    """
    data = path.read_bytes()
    whole = data.rfind(b"\n") + 1
    records = []
    for i, line in enumerate(data[:whole].split(b"\n")[:-1]):
        if not line.strip():
            continue
        try:
            row = json.loads(line)
        except ValueError:
            raise RunError(
                f"{path}: line {i + 1} is not a whole JSON record; the file is damaged "
                "(move it away to start afresh)"
            ) from None
        try:
            records.append(Record.from_json(row))
        except RecordError as exc:
            raise RunError(f"{path}: line {i + 1}: {exc}") from None
    return records, whole, len(data)


def read_records(path: Path) -> list[Record]:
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
    failed: int = 0  # problems recorded as errors by this run (the next run retries them)
    recovered: int = 0  # problems that failed at first and succeeded when tried again at the end


# Failures that are a problem's own (a request that failed after its retries, an unusable
# description): the problem fails and the run goes on. QuotaExceeded is a ProviderError too,
# but every later request would meet it: it stops the run, like a spend cap or a cache error.
_PROBLEM_FAILURES = (ProviderError, JudgeError)


async def run_benchmark(
    problem_set: Any,
    planners: Mapping[str, Planner],
    out: str | Path,
    *,
    envs: Sequence[str] | None = None,
    jobs: int = 4,
    progress: Callable[[int, int, Record | None], None] | None = None,
    settings: Mapping[str, Any] | None = None,
    describe: Callable[[Any, Problem], Awaitable[Problem]] | None = None,
    retry_pause: float = RETRY_PAUSE,
    selection: Selection | None = None,
) -> RunResult:
    """Run ``planners`` on the problem set, appending to ``out/results.jsonl``; resumable.

    ``jobs`` problems are planned at once (what matters for planners that wait on a model).
    ``progress(done, total, record)`` is called once at the start (record ``None``) and
    after every record. ``settings`` (model, describer, …) are stored in ``run.json``, with
    secrets taken out of any URL. ``describe(bench_problem, problem)`` may replace the
    problem's region texts (a VLM describer). ``selection`` makes the run partial (recorded
    in ``run.json``; going on with another selection is refused). A planner whose model
    answers are deferred to a batch file writes no record for that problem; a later run,
    after the batch is imported, goes on. A problem whose model request fails is tried once
    more at the end, ``retry_pause`` seconds after the rest, and recorded as an error if it
    fails again. Raises :class:`RunLocked` if another process runs on ``out``.
    """
    out = Path(out)
    with run_lock(out):
        return await _run(
            problem_set,
            planners,
            out,
            envs,
            jobs,
            progress,
            settings,
            describe,
            retry_pause,
            selection,
        )


async def _run(
    problem_set, planners, out, envs, jobs, progress, settings, describe, retry_pause, selection
) -> RunResult:
    results_path = out / RESULTS
    version = problem_set.version
    selection = selection or Selection()
    existing = _existing_records(results_path, out, version, selection)
    done = {key for key, r in current_records(existing).items() if not r.is_error}
    tasks = plan_tasks(problem_set, planners, envs, selection)
    todo = [t for t in tasks if (t.planner, t.record_id) not in done]
    write_json(out / RUN, _run_info(problem_set, planners, envs, settings, selection))
    total = len(tasks)
    if progress:
        progress(total - len(todo), total, None)
    with results_path.open("ab") as sink:
        solver = _Solver(
            planners,
            version,
            settings,
            describe,
            jobs,
            sink,
            existing,
            progress,
            total - len(todo),
            total,
        )
        await solver.solve_all(todo)
        first_failures = len(solver.failures)
        if solver.failures:
            await asyncio.sleep(retry_pause)  # a provider in trouble may have recovered
            await solver.solve_all([task for task, _, _ in solver.failures.values()])
        for task, reason, wall in solver.failures.values():
            solver.write(error_record(task, reason, version, wall, settings))
    summary = _summary(problem_set, envs, selection, tasks, existing)
    write_json(out / SUMMARY, summary)
    failed = len(solver.failures)
    written = len(todo) - solver.deferred - failed
    return RunResult(
        summary, written, total - len(todo), out, solver.deferred, failed, first_failures - failed
    )


def _existing_records(
    results_path: Path, out: Path, version: str, selection: Selection
) -> list[Record]:
    """The records a run goes on from; refuses another benchmark's or another selection's."""
    existing = read_records(results_path)
    other = {r.benchmark for r in existing} - {version}
    if other:
        raise RunError(
            f"{results_path} holds results of benchmark {', '.join(map(str, sorted(other)))}, "
            f"not {version}; use a new --out directory"
        )
    if existing:
        check_same(_read_run(out / RUN), selection, str(out))
    return existing


def _run_info(
    problem_set: Any,
    planners: Mapping[str, Planner],
    envs: Sequence[str] | None,
    settings: Mapping[str, Any] | None,
    selection: Selection,
) -> dict[str, Any]:
    """``run.json``: versions, the planners with their labels and capabilities, the settings
    (secrets taken out of URLs) and any selection."""
    labels = registry.labels()
    return {
        "benchmark": problem_set.version,
        "cors_version": __version__,
        "python": platform.python_version(),
        "planners": {
            name: {
                "label": labels.get(name, name),
                "uses_model": p.uses_model,
                "reads_instruction": p.reads_instruction,
            }
            for name, p in planners.items()
        },
        "envs": list(envs) if envs else sorted(problem_set.environments),
        "settings": redact_value(dict(settings or {})),
        **_selection_entry(problem_set, envs, selection),
    }


def _summary(
    problem_set: Any,
    envs: Sequence[str] | None,
    selection: Selection,
    tasks: Sequence[Task],
    records: Iterable[Record],
) -> dict[str, Any]:
    """``summary.json``: the scores of the run's current records, and its failed problems."""
    wanted = {(t.planner, t.record_id) for t in tasks}
    current = [r for key, r in current_records(records).items() if key in wanted]
    summary = summarise(r for r in current if not r.is_error)
    summary["failed"] = dict(sorted(Counter(r.planner for r in current if r.is_error).items()))
    summary["benchmark"] = problem_set.version
    summary.update(_selection_entry(problem_set, envs, selection))
    return summary


class _Solver:
    """Plans tasks ``jobs`` at a time and appends each record as it comes; keeps the
    problems that failed (to be tried again, then recorded as errors) and counts those
    deferred to a batch."""

    def __init__(
        self,
        planners: Mapping[str, Planner],
        version: str,
        settings: Mapping[str, Any] | None,
        describe: Callable[[Any, Problem], Awaitable[Problem]] | None,
        jobs: int,
        sink: Any,
        records: list[Record],
        progress: Callable[[int, int, Record | None], None] | None,
        count: int,
        total: int,
    ):
        self.planners, self.version, self.settings = planners, version, settings
        self.describe = describe
        self.semaphore = asyncio.Semaphore(max(1, jobs))
        self.sink, self.records, self.progress = sink, records, progress
        self.count, self.total = count, total
        self.deferred = 0
        self.failures: dict[tuple[str, str], tuple[Task, str, float]] = {}

    def write(self, record: Record) -> None:
        """Append ``record`` as one whole line, flushed: a kill leaves whole lines only."""
        self.sink.write((record.to_line() + "\n").encode("utf-8"))
        self.sink.flush()
        self.records.append(record)

    async def solve(self, task: Task) -> None:
        async with self.semaphore:
            planner = self.planners[task.planner]
            t0 = time.perf_counter()
            try:
                problem = task.problem.problem()
                if self.describe is not None:
                    problem = await self.describe(task.problem, problem)
                result = await planner.plan(problem)
            except Deferred:
                self.deferred += 1  # its answers are in a batch file; the next run goes on
                return
            except QuotaExceeded:
                raise
            except _PROBLEM_FAILURES as exc:
                reason = str(exc) or type(exc).__name__
                wall = time.perf_counter() - t0
                self.failures[(task.planner, task.record_id)] = (task, reason, wall)
                return
            self.failures.pop((task.planner, task.record_id), None)
            record = make_record(
                task,
                planner,
                result,
                self.version,
                time.perf_counter() - t0,
                self.settings,
                problem.texts,
            )
            self.write(record)
            self.count += 1
            if self.progress:
                self.progress(self.count, self.total, record)

    async def solve_all(self, batch: Sequence[Task]) -> None:
        """Solve ``batch``; the first error that stops the run cancels the rest."""
        running = [asyncio.ensure_future(self.solve(t)) for t in batch]
        try:
            await asyncio.gather(*running)
        except BaseException:
            for fut in running:
                fut.cancel()
            await asyncio.gather(*running, return_exceptions=True)
            raise


def _read_run(path: Path) -> dict[str, Any] | None:
    try:
        return json.loads(path.read_text("utf-8"))
    except (OSError, ValueError):
        return None


def _selection_entry(
    problem_set: Any, envs: Sequence[str] | None, selection: Selection
) -> dict[str, Any]:
    """``{"selection": {globs or sample and seed, n, of}}`` for a partial run, else nothing."""
    spec = selection.spec()
    if spec is None:
        return {}
    n = len(selected_problems(problem_set, envs, selection))
    return {"selection": {**spec, "n": n, "of": len(selected_problems(problem_set, envs))}}


def load_results(out: str | Path, *, errors: bool = False) -> list[Record]:
    """The records of a run directory (for reports), without changing the file; records of
    an older version are upgraded as they are read.

    Error records (problems that failed; no result) are left out unless ``errors``.
    """
    path = Path(out) / RESULTS
    if not path.exists():
        raise RunError(f"{out}: no {RESULTS}; run 'cors bench run --out {out}' first")
    records = _parse(path)[0]
    return records if errors else [r for r in records if not r.is_error]
