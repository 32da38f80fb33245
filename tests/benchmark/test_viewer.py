"""The viewer page: self-contained, and working in a real headless browser."""

from __future__ import annotations

import asyncio
import json
import os
import shutil

import pytest

from cors.benchmark.runner import load_results, run_benchmark
from cors.benchmark.viewer import build_viewer, viewer_data
from cors.planners import make_planner
from tests.benchmark.fake import FakeProblemSet


@pytest.fixture(scope="module")
def page_file(tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    ps = FakeProblemSet()
    asyncio.run(run_benchmark(ps, {n: make_planner(n) for n in ("shortest", "uniform", "reference")}, out))
    html = build_viewer(viewer_data(load_results(out), ps), title="test <run>")
    path = out / "viewer.html"
    path.write_text(html, "utf-8")
    return path


def test_the_page_is_self_contained(page_file):
    html = page_file.read_text("utf-8")
    assert "http://" not in html.replace("http://www.w3.org/2000/svg", "")
    assert "https://" not in html and "<link" not in html and "src=\"http" not in html
    assert "<title>test &lt;run&gt;</title>" in html
    data = html.split('<script id="data" type="application/json">', 1)[1].split("</script>", 1)[0]
    parsed = json.loads(data.replace("<\\/", "</"))
    assert len(parsed["problems"]) == 20 and set(parsed["records"]) == {"shortest", "uniform", "reference"}


def _chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


@pytest.fixture(scope="module")
def browser():
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        if os.environ.get("CI"):
            pytest.fail("playwright is not installed: CI must test the viewer in a real browser")
        pytest.skip("playwright is not installed")
    exe = _chromium()
    if exe is None:
        if os.environ.get("CI"):
            pytest.fail("no Chromium on this machine: CI must install Debian's chromium")
        pytest.skip("no Chromium")
    with sync_playwright() as p:
        b = p.chromium.launch(
            executable_path=exe,
            args=["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                  "--disable-background-networking", "--disable-component-update", "--disable-sync"],
        )
        yield b
        b.close()


def test_the_page_loads_filters_and_draws_routes_in_a_browser(page_file, browser):
    page = browser.new_page()
    errors = []
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(page_file.as_uri())
    rows = page.locator("#list-body tr.row")
    assert rows.count() == 20
    page.select_option("#f-env", "ward")
    assert rows.count() == 5
    page.select_option("#f-env", "")
    page.select_option("#f-planner", "shortest")
    page.select_option("#f-outcome", "mismatch")
    assert 0 < rows.count() < 20
    page.select_option("#f-outcome", "")
    page.select_option("#f-level", "detailed")
    assert rows.count() == 4
    rows.first.click()
    assert page.locator("#map polyline.route").count() == 3
    assert page.locator("#map polygon.region").count() == 2
    assert page.locator("#map .start").count() == 1 and page.locator("#map .goal").count() == 1
    assert "reference ranking" in page.locator("#detail").inner_text()
    assert errors == []
