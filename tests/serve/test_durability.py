"""kill -9 and a restart: every acknowledged observation is there exactly once (sent again with
its key it is answered from the journal, not applied again), the mission goes on with its
ranking and history, and an observation that was in flight when the server died is applied
once when it is sent again."""

from __future__ import annotations

import sqlite3
import threading
import time

import httpx

from tests.models.conftest import PLANTED_KEY
from tests.models.fake_server import Reply, anthropic_handler
from tests.serve.conftest import CORRIDOR, MODEL, Server, corridor_mission

LADDER = [[11, 7], [13, 7], [13, 9], [11, 9]]
OBSERVATIONS = [
    {"key": "k1", "at": "front_left"},
    {"key": "k2", "at": [5.0, 8.2], "cleared": ["wet"]},
    {
        "key": "k3",
        "at": "front_mid",
        "regions": {
            "wet": {
                "text": "Water covers the tiles across the aisle.",
                "polygon": [[13, -1.5], [15, -1.5], [15, 1.5], [13, 1.5]],
            }
        },
    },
    {"key": "k4", "regions": {"sticker": {"text": "The sticker peels."}}},
    {"key": "k5", "at": "front_right", "cleared": ["sticker"]},
]


def test_kill_9_then_restart_resumes_every_mission_with_no_observation_lost_or_applied_twice(
    tmp_path, model_server
):
    journal = tmp_path / "journal.sqlite"
    args = [
        "--map",
        str(CORRIDOR),
        "--journal",
        str(journal),
        "--model",
        MODEL,
        "--base-url",
        model_server.url,
        "--retry-delay",
        "0.01",
    ]
    env = {"ANTHROPIC_API_KEY": PLANTED_KEY}
    first = Server(args, tmp_path, env).start()
    try:
        m1 = first.request("POST", "/v1/missions", json=corridor_mission()).json()
        answers = []
        for obs in OBSERVATIONS:
            r = first.request("POST", f"/v1/missions/{m1['id']}/observations", json=obs)
            assert r.status_code == 200, r.text
            answers.append(r.json())
        assert [a["update"]["seq"] for a in answers] == [2, 3, 4, 5, 6]
        m2 = first.request("POST", "/v1/missions", json=corridor_mission("cors")).json()

        # an observation in flight: the model answers slowly, and the server dies meanwhile
        asked = len(model_server.requests)
        model_server.handler = lambda seen: Reply(**{**vars(anthropic_handler(seen)), "delay": 5.0})
        in_flight = {"key": "slow", "regions": {"wet": {"text": "A puddle, spreading."}}}
        failed: list[BaseException] = []

        def send():
            try:
                first.request(
                    "POST", f"/v1/missions/{m2['id']}/observations", json=in_flight, timeout=30
                )
            except httpx.HTTPError as exc:  # the server was killed under it
                failed.append(exc)

        sender = threading.Thread(target=send, daemon=True)
        sender.start()
        deadline = time.monotonic() + 30
        while len(model_server.requests) == asked and time.monotonic() < deadline:
            time.sleep(0.02)
        assert len(model_server.requests) > asked, "the observation never reached the model"
        first.kill()
        sender.join(30)
        assert failed, "the in-flight observation was answered before the kill"
    finally:
        model_server.handler = anthropic_handler
        first.stop()

    second = Server(args, tmp_path, env).start()
    try:
        back = second.request("GET", f"/v1/missions/{m1['id']}").json()
        last = answers[-1]["update"]
        assert back["seq"] == 6 and len(back["history"]) == 6
        assert back["ranking"] == last["ranking"] and back["route"] == last["route"]
        assert back["position"] == "front_right" and "sticker" not in back["regions"]
        for obs, answer in zip(OBSERVATIONS, answers, strict=True):
            again = second.request("POST", f"/v1/missions/{m1['id']}/observations", json=obs)
            assert again.status_code == 200 and again.headers["idempotent-replayed"] == "true"
            assert again.json()["update"] == answer["update"]
        assert second.request("GET", f"/v1/missions/{m1['id']}").json()["seq"] == 6
        goes_on = second.request(
            "POST", f"/v1/missions/{m1['id']}/observations", json={"key": "k6", "at": "backroom"}
        )
        assert goes_on.json()["update"]["seq"] == 7

        # the observation in flight was never acknowledged, so it is not there; sent again, it
        # is applied once
        back2 = second.request("GET", f"/v1/missions/{m2['id']}").json()
        assert back2["seq"] == 1 and len(back2["history"]) == 1
        assert (
            back2["ranking"] == m2["update"]["ranking"] and back2["route"] == m2["update"]["route"]
        )
        applied = second.request("POST", f"/v1/missions/{m2['id']}/observations", json=in_flight)
        assert (
            applied.status_code == 200
            and applied.json()["update"]["seq"] == 2
            and not applied.json()["replayed"]
        )
        assert second.request(
            "POST", f"/v1/missions/{m2['id']}/observations", json=in_flight
        ).json()["replayed"]
        resumed = [line for line in second.log_lines() if line.get("msg") == "serving"]
        assert resumed and resumed[0]["missions_resumed"] == 2
    finally:
        second.stop()
    with sqlite3.connect(journal) as db:
        keys = db.execute(
            "SELECT mission, key, COUNT(*) FROM observations GROUP BY mission, key"
        ).fetchall()
        assert sorted((k, n) for _, k, n in keys) == sorted(
            [(o["key"], 1) for o in OBSERVATIONS] + [("k6", 1), ("slow", 1)]
        )
        assert db.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
        stored = " ".join(str(row) for row in db.execute("SELECT * FROM missions"))
        assert PLANTED_KEY not in stored
