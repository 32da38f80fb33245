"""``cors bench run --track online``: the online track (cors/benchmark/online.py) from the
command line: its rows on its problems, the records and the track's Table I."""

from __future__ import annotations

import asyncio
import json
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import typer

from cors.cli.common import fail_line

RESULTS = "online-results.jsonl"
TABLE = "online-table.md"


def run_online_track(
    *,
    rows: Sequence[str],
    out: Path,
    envs: Sequence[str] | None,
    sample: float | None,
    options: Any,
    quiet: bool,
    benchmark: str | None,
    data: Path | None,
) -> None:
    """Run the track's ``rows`` and write ``out/online-results.jsonl`` and
    ``out/online-table.md``; the CoRS rows use the model of ``options`` (a
    :class:`~cors.models.options.ModelOptions`), or the reference judge (upper bound)."""
    from cors.benchmark import load_problem_set
    from cors.benchmark.online import ROWS, online_problems, run_track, table, table_markdown
    from cors.judges.lineup import build_lineup

    unknown = [r for r in rows if r not in ROWS]
    if unknown:
        fail_line(
            f"--planners: {unknown[0]!r} is not a row of the online track; "
            f"choose from {', '.join(ROWS)}"
        )
    if sample is not None and not 0 < sample <= 1:
        fail_line(f"--sample must be in (0, 1], got {sample}")
    problems = online_problems(load_problem_set(version=benchmark, data=data), envs)
    if sample is not None:
        step = max(1, round(1 / sample))
        problems = problems[::step]
    judge = None
    if options.model and any(r.startswith("cors-") for r in rows):
        judge = build_lineup(["cors"], options).judge
    done = {"n": 0}

    def progress(n: int, total: int) -> None:
        if not quiet and (n == total or n - done["n"] >= max(1, total // 20)):
            done["n"] = n
            print(f"online track: {n}/{total} missions", file=sys.stderr, flush=True)

    records = asyncio.run(
        run_track(problems, rows, judge=judge, seed=options.seed, progress=progress)
    )
    out.mkdir(parents=True, exist_ok=True)
    with open(out / RESULTS, "w", encoding="utf-8") as f:
        for rec in records:
            f.write(json.dumps(rec, sort_keys=True, default=str) + "\n")
    md = table_markdown(table(records))
    (out / TABLE).write_text(md, encoding="utf-8")
    typer.echo(md, nl=False)
    typer.echo(f"wrote {out / RESULTS} ({len(records)} records) and {out / TABLE}")


def online_report(dirs: Sequence[Path]) -> str | None:
    """The online track's Table I over the records of ``dirs``, if every one is an online
    run directory (it holds ``online-results.jsonl`` and no ``results.jsonl``); else None."""
    from cors.benchmark.online import table, table_markdown

    if not dirs or not all(
        (d / RESULTS).is_file() and not (d / "results.jsonl").exists() for d in dirs
    ):
        return None
    records = []
    for d in dirs:
        for n, line in enumerate((d / RESULTS).read_text(encoding="utf-8").splitlines(), 1):
            if not line.strip():
                continue
            try:
                rec = json.loads(line)
            except json.JSONDecodeError as exc:
                fail_line(f"{d / RESULTS}: line {n} is not JSON ({exc.msg})")
            missing = _missing(rec)
            if missing:
                fail_line(
                    f"{d / RESULTS}: line {n} is not an online-track record "
                    f"(no {missing}); run 'cors bench run --track online' again"
                )
            records.append(rec)
    return table_markdown(table(records))


RECORD_KEYS = ("row", "label", "outcome", "questions_update", "calls_update", "update_seconds")
OUTCOME_KEYS = ("behavior_match", "critical_violation", "over_conservatism")


def _missing(rec: Any) -> str | None:
    """The first key an online-track record lacks, or None."""
    if not isinstance(rec, dict):
        return "object"
    for key in RECORD_KEYS:
        if key not in rec:
            return repr(key)
    if not isinstance(rec["outcome"], dict):
        return "'outcome' object"
    return next((f"'outcome.{k}'" for k in OUTCOME_KEYS if k not in rec["outcome"]), None)


__all__ = ["RESULTS", "TABLE", "online_report", "run_online_track"]
