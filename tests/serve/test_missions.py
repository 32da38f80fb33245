"""Missions with the model against a real server: the cors planner asks the model (the fake
server, through the official SDK), judgments stream as server-sent events, images are
described by --describer, and a failing model fails only its request."""

from __future__ import annotations

import base64
import json
import threading

from tests.models.conftest import PLANTED_KEY
from tests.models.fake_server import Reply, anthropic_error, anthropic_handler
from tests.serve.conftest import ROBOT, corridor_mission, is_problem

PNG = b"\x89PNG\r\n\x1a\n" + b"\0" * 64


def events_of(text: str) -> list[tuple[str, dict]]:
    """``(event, data)`` of a text/event-stream body."""
    out = []
    for block in text.strip().split("\n\n"):
        fields = dict(
            line.split(": ", 1) for line in block.splitlines() if not line.startswith(":")
        )
        if "event" in fields:
            out.append((fields["event"], json.loads(fields["data"])))
    return out


def test_the_cors_planner_asks_the_model_and_streams_each_judgment_before_the_route(
    robot, model_server
):
    made = robot.request("POST", "/v1/missions", token=ROBOT, json=corridor_mission("cors"))
    assert made.status_code == 201, made.text
    body = made.json()
    update = body["update"]
    assert update["calls"] > 0 and {j["kind"] for j in update["judgments"]} >= {"worth_detour"}
    assert sorted(r for g in update["ranking"] for r in g) == ["len", "sticker", "wet"]
    assert update["feature"]["geometry"]["type"] == "LineString"
    assert made.headers["location"] == f"/v1/missions/{body['id']}"
    stream = robot.request("GET", f"/v1/missions/{body['id']}/events?follow=false", token=ROBOT)
    assert stream.headers["content-type"].startswith("text/event-stream")
    events = events_of(stream.text)
    kinds = [k for k, _ in events]
    assert kinds == ["judgment"] * len(update["judgments"]) + ["route"]
    streamed = [(d["kind"], d["regions"], d["answer"]) for _, d in events[:-1]]
    assert sorted(streamed) == sorted(
        (j["kind"], j["regions"], j["answer"]) for j in update["judgments"]
    )
    assert events[-1][1]["seq"] == 1 and events[-1][1]["route"] == update["route"]

    # a stream that follows sees the next update's judgments as they come, then its route
    got: list[str] = []
    opened = threading.Event()

    def follow():
        with robot.http.stream(
            "GET",
            f"{robot.url}/v1/missions/{body['id']}/events",
            headers={"authorization": f"Bearer {ROBOT}", "last-event-id": str(len(events))},
            timeout=60,
        ) as r:
            opened.set()
            for line in r.iter_lines():
                got.append(line)
                if line.startswith("data:") and '"seq":2' in line and "event: route" in got[-2]:
                    return

    reader = threading.Thread(target=follow, daemon=True)
    reader.start()
    assert opened.wait(30)
    seen = robot.request(
        "POST",
        f"/v1/missions/{body['id']}/observations",
        token=ROBOT,
        json={"key": "o1", "at": "front_left", "regions": {"sticker": {"text": "A wet sticker."}}},
    )
    assert seen.status_code == 200, seen.text
    reader.join(30)
    assert not reader.is_alive()
    later = events_of("\n".join(got) + "\n\n")
    assert [k for k, _ in later] == ["judgment"] * len(seen.json()["update"]["judgments"]) + [
        "route"
    ]
    assert all(d["seq"] == 2 for _, d in later)

    metrics = robot.request("GET", "/metrics", token=ROBOT).text
    calls = [
        line
        for line in metrics.splitlines()
        if line.startswith("cors_model_calls_total{") and 'role="judge"' in line
    ]
    assert calls and float(calls[0].rsplit(" ", 1)[1]) > 0
    assert 'cors_observations_total{outcome="applied"}' in metrics
    assert (
        'cors_http_request_duration_seconds_bucket{le="0.005",method="POST",route="/v1/missions"}'
        in metrics
    )
    assert "cors_model_spend_usd_total" in metrics and "cors_model_cache_hits_total" in metrics


def test_images_are_described_by_the_describer_and_the_judge_reads_the_description(
    robot, model_server
):
    mid = robot.request("POST", "/v1/missions", token=ROBOT, json=corridor_mission("cors")).json()[
        "id"
    ]
    before = len(model_server.requests)
    image = base64.b64encode(PNG).decode()
    r = robot.request(
        "POST",
        f"/v1/missions/{mid}/observations",
        token=ROBOT,
        json={"key": "img-1", "regions": {"wet": {"images": [image]}}},
    )
    assert r.status_code == 200, r.text
    sent = model_server.requests[before:]
    assert any(
        b.get("type") == "image"
        for s in sent
        for m in s.body["messages"]
        for b in m["content"]
        if isinstance(b, dict)
    )
    state = robot.request("GET", f"/v1/missions/{mid}", token=ROBOT).json()
    assert state["regions"]["wet"]["text"] == "scripted description"


def test_a_failing_model_fails_only_that_request_and_applies_nothing(robot, model_server):
    mid = robot.request("POST", "/v1/missions", token=ROBOT, json=corridor_mission("cors")).json()[
        "id"
    ]
    path = f"/v1/missions/{mid}/observations"
    change = {"key": "wet-again", "regions": {"wet": {"text": "A bigger puddle than before."}}}
    model_server.handler = lambda seen: Reply(
        500, anthropic_error("api_error", f"down; key {PLANTED_KEY}")
    )
    try:
        r = robot.request("POST", path, token=ROBOT, json=change)
        body = is_problem(r, 502)
        assert body["type"] == "urn:cors:problem:model-failed" and PLANTED_KEY not in r.text
        assert robot.request("GET", "/healthz").status_code == 200
        assert (
            robot.request(
                "POST", "/v1/plan", token=ROBOT, json=corridor_mission("shortest")
            ).status_code
            == 200
        )
        mission = robot.request("GET", f"/v1/missions/{mid}", token=ROBOT).json()
        assert (
            mission["seq"] == 1
            and mission["regions"]["wet"]["text"] != change["regions"]["wet"]["text"]
        )
    finally:
        model_server.handler = anthropic_handler
    # the failed observation was never journaled: sent again with its key, it is applied now, once
    again = robot.request("POST", path, token=ROBOT, json=change)
    assert (
        again.status_code == 200
        and again.json()["update"]["seq"] == 2
        and not again.json()["replayed"]
    )
    assert robot.request("POST", path, token=ROBOT, json=change).json()["replayed"] is True
    assert PLANTED_KEY not in robot.output()


def test_a_point_on_an_edge_plans_from_there_and_the_feature_starts_at_it(robot):
    mid = robot.request("POST", "/v1/missions", token=ROBOT, json=corridor_mission()).json()["id"]
    r = robot.request(
        "POST", f"/v1/missions/{mid}/observations", token=ROBOT, json={"key": "p", "at": [0.3, 4.0]}
    )
    update = r.json()["update"]
    assert update["at"]["edge"] == ["entrance", "front_left"] and update["route"][1] == "front_left"
    assert update["feature"]["geometry"]["coordinates"][0] == [0.0, 4.0]
    assert update["feature"]["properties"]["places"][0] == "front_left"
