"""Fixtures for the benchmark's content tests: the shipped problem set of each shipped version
(v1 and v2), and v2 freshly built."""

from __future__ import annotations

import pytest

from cors.benchmark import build_problem_set, load_problem_set

VERSIONS = ("v1", "v2")


@pytest.fixture(scope="session", params=VERSIONS)
def version(request):
    """A shipped benchmark version; tests using it run once for each."""
    return request.param


@pytest.fixture(scope="session")
def built_v2():
    """The v2 problem set built from the data files (every condition checked on the way)."""
    return build_problem_set(version="v2")


@pytest.fixture(scope="session")
def shipped(version):
    """The shipped problem set, as ``load_problem_set(version=...)`` returns it."""
    return load_problem_set(version=version)


@pytest.fixture(scope="session")
def shipped_v2():
    """The shipped v2 problem set, for tests of what only v2 promises (the ρ spread)."""
    return load_problem_set(version="v2")
