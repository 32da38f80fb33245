"""Fixtures for the benchmark's content tests: the shipped and a freshly built problem set."""

from __future__ import annotations

import pytest

from cors.benchmark import build_problem_set, load_problem_set


@pytest.fixture(scope="session")
def built():
    """The problem set built from the data files (every condition checked on the way)."""
    return build_problem_set()


@pytest.fixture(scope="session")
def shipped():
    """The shipped problem set, as ``load_problem_set()`` returns it."""
    return load_problem_set()
