"""The viewer page: self-contained, and working in a real headless browser."""

from __future__ import annotations

import asyncio
import base64
import dataclasses
import json
from concurrent.futures import ThreadPoolExecutor

import pytest

from cors.benchmark.report import Run
from cors.benchmark.runner import load_results, run_benchmark
from cors.benchmark.selection import Selection
from cors.benchmark.viewer import build_viewer, viewer_data
from cors.planners import make_planner
from tests.benchmark.fake import FakeProblemSet
from tests.benchmark.records import error_line

# a 2 x 1 PNG: the browser must decode it to the right size
PNG = base64.b64decode(
    "iVBORw0KGgoAAAANSUhEUgAAAAIAAAABCAIAAAB7QOjdAAAADUlEQVR4nGP4zwAE/wEHAAH/4iOeWQAAAABJRU5ErkJggg=="
)


@pytest.fixture(scope="module")
def page_file(tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    ps = FakeProblemSet()
    run = run_benchmark(ps, {n: make_planner(n) for n in ("shortest", "uniform", "reference")}, out)
    with ThreadPoolExecutor(1) as pool:  # the browser's event loop may be running in this thread
        pool.submit(asyncio.run, run).result()
    (out / "wet.png").write_bytes(PNG)
    images = {("shop-v1/s1", "wet"): [out / "wet.png", out / "missing.png"]}
    html = build_viewer(viewer_data(load_results(out), ps, images=images), title="test <run>")
    path = out / "viewer.html"
    path.write_text(html, "utf-8")
    return path


@pytest.fixture(scope="module")
def partial_page(tmp_path_factory):
    out = tmp_path_factory.mktemp("partial")
    ps = FakeProblemSet()

    async def describe(bench_problem, problem):  # a scripted describer: each text rewritten
        return dataclasses.replace(
            problem, texts={r: f"scripted view of {r}" for r in problem.texts}
        )

    run = run_benchmark(
        ps,
        {n: make_planner(n) for n in ("shortest", "reference")},
        out,
        selection=Selection(("shop-v1/s2/*",)),
        describe=describe,
        settings={"describer": "test:vlm"},
    )
    with ThreadPoolExecutor(1) as pool:  # the browser's event loop may be running in this thread
        pool.submit(asyncio.run, run).result()
    run = Run.read(out)
    path = out / "viewer.html"
    path.write_text(build_viewer(viewer_data(run.records, ps, partial=run.partial)), "utf-8")
    return path


def test_the_page_is_self_contained(page_file):
    html = page_file.read_text("utf-8")
    assert "http://" not in html.replace("http://www.w3.org/2000/svg", "")
    assert "https://" not in html and "<link" not in html and 'src="http' not in html
    assert "<title>test &lt;run&gt;</title>" in html
    data = html.split('<script id="data" type="application/json">', 1)[1].split("</script>", 1)[0]
    parsed = json.loads(data.replace("<\\/", "</"))
    assert len(parsed["problems"]) == 20 and set(parsed["records"]) == {
        "shortest",
        "uniform",
        "reference",
    }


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


def _open(browser, url):
    page = browser.new_page()
    errors = []
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(url)
    return page, errors


def test_each_region_shows_its_images_beside_the_text_the_planner_read(page_file, browser):
    page, errors = _open(browser, page_file.as_uri())
    page.locator("#list-body tr.row", has_text="shop-v1/s1/p00/coarse-1").click()
    wet = page.locator(".region-box[data-region=wet]")
    assert wet.locator("img").count() == 1  # the missing file is left out, not shown broken
    assert wet.locator("img").evaluate("i => [i.naturalWidth, i.naturalHeight]") == [2, 1]
    assert wet.locator(".imgs + .texts .read").inner_text().strip() != ""
    sticker = page.locator(".region-box[data-region=sticker]")
    assert sticker.locator("img").count() == 0 and "no images in this run" in sticker.inner_text()
    assert errors == []


def test_the_search_box_narrows_the_list_and_opens_a_problem_by_id(page_file, browser):
    page, errors = _open(browser, page_file.as_uri())
    rows = page.locator("#list-body tr.row")
    page.fill("#f-id", "ward-v1")
    assert rows.count() == 5 and "5 of 20 problems" in page.locator("#count").inner_text()
    page.fill("#f-id", "shop-v1/s2/p00/base-2")
    assert rows.count() == 1
    assert page.locator("#detail h3").inner_text() == "shop-v1/s2/p00/base-2"
    page.fill("#f-id", "s1/p01/det")
    page.press("#f-id", "Enter")  # Enter opens the first match
    assert page.locator("#detail h3").inner_text() == "shop-v1/s1/p01/detailed-1"
    page.fill("#f-id", "")
    assert rows.count() == 20
    # a link to a problem id opens it
    linked, more_errors = _open(browser, page_file.as_uri() + "#" + "ward-v1/s8/p00/base-3")
    assert linked.locator("#detail h3").inner_text() == "ward-v1/s8/p00/base-3"
    assert linked.locator("#list-body tr.row.sel").count() == 1
    assert errors == [] and more_errors == []


def test_a_partial_run_shows_its_problems_only_and_says_it_is_partial(partial_page, browser):
    page, errors = _open(browser, partial_page.as_uri())
    assert page.locator("#list-body tr.row").count() == 5
    banner = page.locator("#partial")
    assert (
        banner.is_visible()
        and "partial: 5 of 20 problems (problems shop-v1/s2/*)" in banner.inner_text()
    )
    page.locator("#list-body tr.row").first.click()
    wet = page.locator(".region-box[data-region=wet]")
    # the text the planners read is the describer's, with the source text beneath
    assert wet.locator(".read").inner_text() == "read (described by test:vlm): scripted view of wet"
    assert "source text:" in wet.inner_text()
    assert errors == []


def test_a_runs_images_are_the_render_directory_it_described_else_its_own(tmp_path):
    from cors.benchmark.viewer import render_index, run_images

    run, renders = tmp_path / "run", tmp_path / "renders"
    run.mkdir()
    assert run_images(run) is None
    (run / "images").mkdir()
    (run / "images" / "index.json").write_text(
        json.dumps({"scenarios": {"s/1": {"wet": {"images": [{"file": "a.png"}]}}}})
    )
    assert run_images(run) == run / "images"
    assert render_index(run / "images") == {("s/1", "wet"): [str(run / "images" / "a.png")]}
    renders.mkdir()
    (renders / "index.json").write_text(json.dumps({"scenarios": {}}))
    (run / "run.json").write_text(json.dumps({"settings": {"images": str(renders)}}))
    assert run_images(run) == renders


@pytest.fixture(scope="module")
def failed_page(tmp_path_factory):
    out = tmp_path_factory.mktemp("failed")
    ps = FakeProblemSet()
    run = run_benchmark(ps, {n: make_planner(n) for n in ("shortest", "reference")}, out)
    with ThreadPoolExecutor(1) as pool:  # the browser's event loop may be running in this thread
        pool.submit(asyncio.run, run).result()
    path = out / "results.jsonl"
    lines = [json.loads(x) for x in path.read_text().splitlines()]
    # two of reference's problems failed: error records in place of their results
    failed = [r["id"] for r in lines if r["planner"] == "reference"][:2]
    kept = [
        r if r["id"] not in failed or r["planner"] != "reference" else error_line(r, "HTTP 500")
        for r in lines
    ]
    path.write_text("".join(json.dumps(r) + "\n" for r in kept))
    run = Run.read(out)
    page = out / "viewer.html"
    page.write_text(build_viewer(viewer_data(run.records, ps, failed=run.failed)), "utf-8")
    return page, failed


def test_failed_problems_are_counted_in_a_banner_and_marked_in_the_list(failed_page, browser):
    path, failed = failed_page
    page, errors = _open(browser, path.as_uri())
    banner = page.locator("#failed")
    assert banner.is_visible() and "CoRS, reference judge (upper bound) 2" in banner.inner_text()
    assert page.locator("#list-body td.failed").count() == 2
    page.select_option("#f-planner", "reference")
    page.select_option("#f-outcome", "failed")
    rows = page.locator("#list-body tr.row")
    assert [t.split("\t")[0].strip() for t in rows.all_inner_texts()] == failed
    rows.first.click()
    assert "failed (no result; run again to retry)" in page.locator("#detail .legend").inner_text()
    assert errors == []


def test_a_run_without_failures_shows_no_failure_banner(page_file, browser):
    page, errors = _open(browser, page_file.as_uri())
    assert not page.locator("#failed").is_visible()
    assert page.locator("#list-body td.failed").count() == 0
    assert errors == []
