"""Shared fixtures and hypothesis settings for the test suite."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

settings.register_profile(
    "ci", max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow]
)
settings.register_profile(
    "dev", max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow]
)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci" if os.environ.get("CI") else "dev"))

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"

# The tests that take longest (whole-environment runs, a build, renders), longest first: they
# start first, so that the two workers of a parallel run (-n 2) share them and neither ends
# the run alone on one of them. A prefix of a test id; the order only schedules, it selects
# nothing, and a test not named here runs in its usual place.
LONG_FIRST = (
    "tests/test_readme.py::test_every_readme_example_runs_as_copied[simulator]",
    "tests/benchmark/test_problems.py::test_shipped_file_is_byte_identical_to_a_fresh_build",
    "tests/test_readme.py::test_every_readme_example_runs_as_copied",
    "tests/models/test_bench_run.py::test_a_model_run_completes_records_cost_and_a_rerun_sends_nothing",
    "tests/models/test_bench_run.py::test_batch_export_and_import_round_trip_a_whole_run",
    "tests/benchmark/test_user_env.py",
    "tests/benchmark/test_airport_env.py",
    "tests/models/test_bench_run.py::test_a_vlm_describer_describes_rendered_images_and_the_judge_reads_its_texts",
    "tests/test_fuzz.py",
    "tests/models/test_describe_batch.py",
    "tests/benchmark/test_build_errors.py::test_v2_rules_refuse_thin_regions_naming_environment_and_pairs",
    "tests/benchmark/test_selection.py",
    "tests/models/test_bench_run.py",
    "tests/sim/test_look.py",
    "tests/sim/test_catalogue_facts.py",
)


def pytest_collection_modifyitems(items):
    def rank(item) -> int:
        return next(
            (i for i, p in enumerate(LONG_FIRST) if item.nodeid.startswith(p)), len(LONG_FIRST)
        )

    items.sort(key=rank)  # stable: the rest keep their order


def _chromium() -> str | None:
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


@pytest.fixture(scope="module")
def browser():
    """Debian's Chromium driven by Playwright (the viewer's and the live page's tests). It
    skips on a developer's machine without them and fails under CI, which must have both."""
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        if os.environ.get("CI"):
            pytest.fail("playwright is not installed: CI must test pages in a real browser")
        pytest.skip("playwright is not installed")
    exe = _chromium()
    if exe is None:
        if os.environ.get("CI"):
            pytest.fail("no Chromium on this machine: CI must install Debian's chromium")
        pytest.skip("no Chromium")
    with sync_playwright() as p:
        b = p.chromium.launch(
            executable_path=exe,
            args=[
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--disable-quic",
                "--no-first-run",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
            ],
        )
        yield b
        b.close()
