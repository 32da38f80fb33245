"""The benchmark's error: a data file or a problem-set condition that does not hold."""

from __future__ import annotations

from cors.errors import CorsError


class BenchmarkError(CorsError, ValueError):
    """Benchmark data is malformed, or a built problem breaks a condition of BENCHMARK.md.

    The message names the file, environment, scenario and pair concerned.
    """
