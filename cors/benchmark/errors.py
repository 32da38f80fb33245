"""The benchmark's error: a data file or a problem-set condition that does not hold."""

from __future__ import annotations

from cors.errors import CorsError, problems_message


class BenchmarkError(CorsError, ValueError):
    """Benchmark data is malformed, or a built problem breaks a condition of docs/benchmark.md.

    The message names the file, environment, scenario and pair concerned.
    """


def join_problems(source: str, problems: list[str]) -> str:
    """One message for every problem of a file: one line, or a count and a (capped) list."""
    return problems_message(source, problems)
