"""The service's security against a real server: tokens on every endpoint but /healthz, one
token blind to another's missions, bounded bodies, JSON only, problem+json for every error,
and no key, token or path in any body or log line."""

from __future__ import annotations

import base64

import pytest
from typer.testing import CliRunner

from cors.cli import app
from cors.serve.auth import TokenError, Tokens
from tests.models.conftest import PLANTED_KEY
from tests.serve.conftest import OTHER, QUOTA, ROBOT, corridor_mission, is_problem

PNG = b"\x89PNG\r\n\x1a\n" + b"\0" * 64


@pytest.mark.parametrize(
    ("method", "path"),
    [
        ("GET", "/openapi.json"),
        ("GET", "/docs"),
        ("GET", "/metrics"),
        ("GET", "/v1/maps"),
        ("GET", "/v1/maps/corridor"),
        ("PUT", "/v1/maps/mine"),
        ("POST", "/v1/plan"),
        ("POST", "/v1/missions"),
        ("GET", "/v1/missions"),
        ("GET", "/v1/missions/abc"),
        ("DELETE", "/v1/missions/abc"),
        ("POST", "/v1/missions/abc/observations"),
        ("GET", "/v1/missions/abc/events"),
        ("GET", "/missions/abc"),
        ("GET", "/no/such/path"),
    ],
)
def test_every_endpoint_but_healthz_needs_a_token(served, method, path):
    for headers in (
        {},
        {"authorization": "Bearer not-a-token-of-this-server"},
        {"authorization": f"Basic {ROBOT}"},
    ):
        r = served.request(
            method, path, headers=headers, json={} if method in ("POST", "PUT") else None
        )
        body = is_problem(r, 401)
        assert r.headers["www-authenticate"].startswith("Bearer")
        assert ROBOT not in r.text and "not-a-token" not in body["detail"]
    assert served.request("GET", "/healthz").json() == {"status": "ok"}


def test_a_second_token_cannot_see_the_first_tokens_missions(robot):
    made = robot.request("POST", "/v1/missions", token=ROBOT, json=corridor_mission())
    assert made.status_code == 201, made.text
    mid = made.json()["id"]
    for method, path, body in (
        ("GET", f"/v1/missions/{mid}", None),
        ("DELETE", f"/v1/missions/{mid}", None),
        ("GET", f"/v1/missions/{mid}/events?follow=false", None),
        ("GET", f"/missions/{mid}", None),
        ("POST", f"/v1/missions/{mid}/observations", {"key": "k1", "cleared": ["wet"]}),
    ):
        r = robot.request(method, path, token=OTHER, json=body)
        assert is_problem(r, 404)["type"] == "urn:cors:problem:no-mission"
    assert robot.request("GET", "/v1/missions", token=OTHER).json() == {"missions": []}
    # and nothing the other token tried changed it
    mine = robot.request("GET", f"/v1/missions/{mid}", token=ROBOT).json()
    assert mine["seq"] == 1 and [
        m["id"] for m in robot.request("GET", "/v1/missions", token=ROBOT).json()["missions"]
    ] == [mid]


def test_an_oversized_body_is_413_before_it_is_read(robot):
    big = {"key": "k", "regions": {"wet": {"text": "x" * 100, "images": ["A" * 250_000]}}}
    r = robot.request("POST", "/v1/missions/abc/observations", token=ROBOT, json=big)
    assert is_problem(r, 413)["type"] == "urn:cors:problem:body-too-large"

    # a chunked body with no length is counted as it comes
    def chunks():
        for _ in range(30):
            yield b"x" * 10_000

    r = robot.request(
        "POST",
        "/v1/plan",
        token=ROBOT,
        content=chunks(),
        headers={"content-type": "application/json"},
    )
    is_problem(r, 413)


def test_bad_json_and_bad_fields_are_422_problems_naming_what(robot):
    r = robot.request(
        "POST",
        "/v1/plan",
        token=ROBOT,
        content=b'{"map": "corridor",',
        headers={"content-type": "application/json"},
    )
    assert is_problem(r, 422)["detail"] == "the body is not valid JSON"
    r = robot.request(
        "POST", "/v1/plan", token=ROBOT, json={**corridor_mission(), "planner": "astrology"}
    )
    body = is_problem(r, 422)
    assert body["errors"][0]["loc"] == ["body", "planner"] and "astrology" not in r.text
    r = robot.request("POST", "/v1/plan", token=ROBOT, json={**corridor_mission(), "surprise": 1})
    assert "surprise" in is_problem(r, 422)["detail"]
    r = robot.request("POST", "/v1/plan", token=ROBOT, json=corridor_mission(start="moon"))
    assert "start 'moon' is not a place on the map" in is_problem(r, 422)["detail"]


def test_a_body_that_is_not_json_is_415(robot):
    r = robot.request(
        "POST",
        "/v1/plan",
        token=ROBOT,
        content=b"map=corridor",
        headers={"content-type": "text/plain"},
    )
    assert is_problem(r, 415)["type"] == "urn:cors:problem:content-type"


def test_images_are_bounded_and_must_be_png_or_jpeg(robot):
    mid = robot.request(
        "POST", "/v1/missions", token=ROBOT, json=corridor_mission("shortest")
    ).json()["id"]
    path = f"/v1/missions/{mid}/observations"
    gif = base64.b64encode(b"GIF89a" + b"\0" * 32).decode()
    r = robot.request(
        "POST", path, token=ROBOT, json={"key": "a", "regions": {"wet": {"images": [gif]}}}
    )
    assert is_problem(r, 415)["type"] == "urn:cors:problem:image-type"
    big = base64.b64encode(
        PNG + b"\0" * 50_000
    ).decode()  # the schema bounds the base64 text (--max-image-bytes)
    r = robot.request(
        "POST", path, token=ROBOT, json={"key": "b", "regions": {"wet": {"images": [big]}}}
    )
    body = is_problem(r, 422)
    assert body["errors"][0]["type"] == "string_too_long" and body["errors"][0]["loc"][-2:] == [
        "images",
        "0",
    ]
    r = robot.request(
        "POST", path, token=ROBOT, json={"key": "c", "regions": {"wet": {"images": ["@@@@"]}}}
    )
    assert "not base64" in is_problem(r, 422)["detail"]
    r = robot.request(
        "POST",
        path,
        token=ROBOT,
        json={
            "key": "d",
            "regions": {
                "hole": {"text": "an open hatch", "polygon": [[0, 0], [1, 0]] + [[1, 1]] * 300}
            },
        },
    )
    assert is_problem(r, 422)["errors"][0]["type"] == "too_long"
    assert (
        robot.request("GET", f"/v1/missions/{mid}", token=ROBOT).json()["seq"] == 1
    )  # nothing applied


def test_a_token_holds_a_bounded_number_of_missions(robot):
    made = [
        robot.request("POST", "/v1/missions", token=QUOTA, json=corridor_mission("shortest"))
        for _ in range(4)
    ]
    assert [r.status_code for r in made] == [201] * 4
    r = robot.request("POST", "/v1/missions", token=QUOTA, json=corridor_mission("shortest"))
    assert (
        is_problem(r, 429)["type"] == "urn:cors:problem:too-many-missions"
        and "retry-after" in r.headers
    )
    for m in made:
        assert (
            robot.request("DELETE", f"/v1/missions/{m.json()['id']}", token=QUOTA).status_code
            == 204
        )
    assert (
        robot.request(
            "POST", "/v1/missions", token=QUOTA, json=corridor_mission("shortest")
        ).status_code
        == 201
    )
    for m in robot.request("GET", "/v1/missions", token=QUOTA).json()["missions"]:
        robot.request("DELETE", f"/v1/missions/{m['id']}", token=QUOTA)


def test_no_body_or_log_line_carries_a_key_a_token_or_a_path(robot, token_file):
    # a path and a key planted where a careless error message would repeat them
    planted = {"map": f"{token_file}", "start": PLANTED_KEY, "goal": "backroom"}
    replies = [
        robot.request("POST", "/v1/plan", token=ROBOT, json=planted),
        robot.request(
            "POST", "/v1/plan", token=ROBOT, json=corridor_mission(start=f"{token_file}")
        ),
        robot.request(
            "PUT",
            "/v1/maps/planted",
            token=ROBOT,
            json={
                "places": {"a": [0, 0], "b": [1, 0]},
                "edges": [["a", "b"]],
                "regions": {"r": {"rect": [0, 0, 1, 1], "images": [str(token_file)]}},
            },
        ),
        robot.request("GET", f"/v1/maps/{PLANTED_KEY[:20]}", token=ROBOT),
    ]
    for r in replies:
        assert r.status_code in (404, 422), r.text
        is_problem(r)
        assert str(token_file) not in r.text and str(token_file.parent) not in r.text
        assert ROBOT not in r.text and "Traceback" not in r.text
    logs = robot.output()
    assert (
        ROBOT not in logs
        and OTHER not in logs
        and PLANTED_KEY not in logs
        and str(token_file) not in logs
    )
    lines = robot.log_lines()
    requests = [line for line in lines if line.get("msg") == "request"]
    assert requests and all(
        {"request_id", "method", "path", "status", "ms"} <= set(line) for line in requests
    )
    assert {"/v1/plan", "/v1/maps/{map_id}"} <= {line["path"] for line in requests}


def test_a_non_loopback_address_needs_a_token_file(tmp_path, token_file):
    runner = CliRunner()
    for host in ("0.0.0.0", "192.0.2.1", "example.org", "::"):
        r = runner.invoke(app, ["serve", "--host", host, "--journal", str(tmp_path / "j.sqlite")])
        assert r.exit_code == 2 and "needs --token-file" in r.stderr, r.output
    assert not (tmp_path / "j.sqlite").exists()
    bad = tmp_path / "weak.txt"
    bad.write_text("robot:short\n")
    r = runner.invoke(
        app, ["serve", "--token-file", str(bad), "--journal", str(tmp_path / "j.sqlite")]
    )
    assert (
        r.exit_code == 2
        and "line 1: a token is at least 16" in r.stderr
        and "short" not in r.stderr
    )


def test_tokens_are_found_by_digest_and_each_owns_its_own():
    tokens = Tokens({"a": "a" * 20, "b": "b" * 20})
    a, b = tokens.owner("a" * 20), tokens.owner("b" * 20)
    assert a.name == "a" and b.name == "b" and a.id != b.id and "a" * 20 not in a.id
    assert (
        tokens.owner("a" * 19) is None and tokens.owner("") is None and tokens.owner(None) is None
    )
    assert Tokens().owner(None).name == "anonymous"  # no token file: loopback only
    with pytest.raises(TokenError, match="line 2: the same token is on two lines"):
        path = __import__("pathlib").Path(__import__("tempfile").mkdtemp()) / "t"
        path.write_text("x" * 16 + "\n" + "y:" + "x" * 16 + "\n")
        Tokens.from_file(path)


def test_without_the_extra_cors_serve_says_how_to_install_it(monkeypatch, tmp_path):
    import sys

    monkeypatch.setitem(sys.modules, "uvicorn", None)  # as if the serve extra were not installed
    r = CliRunner().invoke(app, ["serve", "--journal", str(tmp_path / "j.sqlite")])
    assert r.exit_code == 2
    assert r.stderr.strip().count("\n") == 0 and "pip install '.[serve]'" in r.stderr
