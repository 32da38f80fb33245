"""The live page of a mission (``/missions/{id}``) in headless Chromium, against the real
server: it opens from a link with the token, draws the map, the regions and the route
planned, lists the judgments as they stream in, redraws the route driven and planned at each
update, says when the mission ends, and breaks no rule of its Content-Security-Policy."""

from __future__ import annotations

from tests.serve.conftest import ROBOT, corridor_mission


def test_the_live_page_draws_the_mission_and_streams_its_judgments_in_a_browser(robot, browser):
    # the page's waits are Playwright's own (no script evaluated in the page, which its CSP forbids)
    from playwright.sync_api import expect

    made = robot.request("POST", "/v1/missions", token=ROBOT, json=corridor_mission("cors"))
    assert made.status_code == 201, made.text
    mid, first = made.json()["id"], made.json()["update"]
    page = browser.new_page()
    errors: list[str] = []
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.on("response", lambda r: errors.append(f"{r.status} {r.url}") if r.status >= 400 else None)
    # a link with the token: the server sets the page's cookie and drops the token from the address
    page.goto(f"{robot.url}/missions/{mid}?token={ROBOT}")
    assert page.url == f"{robot.url}/missions/{mid}"
    judgments = page.locator("#judgments li.judgment")
    expect(judgments).to_have_count(len(first["judgments"]))
    assert page.locator("#map polygon.region").count() == 2
    assert page.locator("#map polyline.planned").count() == 1
    assert page.locator("#map polyline.driven").count() == 0
    assert page.locator("#map circle.place").count() == 6
    # the map's edges are drawn (a Nav2 export's MultiLineStrings), and sizes are in map
    # units: a region's label and the route's stroke are small beside the map
    assert page.locator("#map polyline.edge").count() >= 6
    map_box = page.locator("#map").bounding_box()
    label_box = page.locator("#map text.region-label").first.bounding_box()
    route_box = page.locator("#map polyline.planned").bounding_box()
    assert map_box and label_box and route_box
    assert label_box["height"] < 0.1 * map_box["height"]
    assert route_box["width"] < map_box["width"] and route_box["height"] < map_box["height"]
    assert "update 1" in page.locator("#state").inner_text()
    planned = page.locator("#map polyline.planned").get_attribute("points") or ""
    assert len(planned.split()) == len(first["feature"]["geometry"]["coordinates"])
    ranking = " > ".join(" = ".join(g) for g in first["ranking"])
    assert page.locator("#ranking").inner_text() == ranking

    # the robot moves and sees the sticker change: the page shows the new judgments and routes
    seen = robot.request(
        "POST",
        f"/v1/missions/{mid}/observations",
        token=ROBOT,
        json={
            "key": "p1",
            "at": "front_left",
            "regions": {"sticker": {"text": "The sticker is peeling and slippery."}},
        },
    )
    assert seen.status_code == 200, seen.text
    update = seen.json()["update"]
    assert update["judgments"], "the changed region was judged again"
    expect(page.locator("#state")).to_contain_text("update 2")
    total = len(first["judgments"]) + len(update["judgments"])
    expect(judgments).to_have_count(total)
    kinds = [judgments.nth(i).get_attribute("data-kind") for i in range(total)]
    assert kinds == [j["kind"] for j in first["judgments"] + update["judgments"]]
    assert "sticker" in judgments.nth(total - 1).inner_text()
    assert page.locator("#map polyline.driven").count() == 1
    planned = page.locator("#map polyline.planned").get_attribute("points") or ""
    assert len(planned.split()) == len(update["feature"]["geometry"]["coordinates"])
    assert page.locator("#map circle.robot").count() == 1

    robot.request("DELETE", f"/v1/missions/{mid}", token=ROBOT)
    expect(page.locator("#state")).to_contain_text("the mission has ended")
    assert errors == []
    page.close()
