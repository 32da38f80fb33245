"""The live page of a mission (``GET /missions/{id}``): the map, its regions, the route driven
and the route planned, and the judgments as they stream in.

One HTML file (``templates/mission.html``) with its script inline, no outside resource: it
reads ``/v1/missions/{id}`` and ``/v1/maps/{map}``, then follows ``/v1/missions/{id}/events``.
A per-response nonce lets only its own script and style run (Content-Security-Policy).
"""

from __future__ import annotations

import json
import secrets
from functools import cache
from importlib import resources

from fastapi.responses import HTMLResponse


@cache
def template() -> str:
    return resources.files("cors.serve").joinpath("templates/mission.html").read_text("utf-8")


def render(mission_id: str, map_id: str, nonce: str) -> str:
    """The page of ``mission_id`` on ``map_id`` (ids are plain: the routes' patterns allow
    no markup)."""
    boot = json.dumps({"id": mission_id, "map": map_id}).replace("<", "\\u003c")
    return (
        template()
        .replace("{{nonce}}", nonce)
        .replace("{{boot}}", boot)
        .replace("{{title}}", f"mission {mission_id}")
    )


def response(mission_id: str, map_id: str) -> HTMLResponse:
    nonce = secrets.token_urlsafe(16)
    csp = (
        f"default-src 'none'; script-src 'nonce-{nonce}'; style-src 'nonce-{nonce}'; connect-src "
        "'self'; "
        "img-src 'self' data:; base-uri 'none'; form-action 'none'; frame-ancestors 'none'"
    )
    return HTMLResponse(render(mission_id, map_id, nonce), headers={"Content-Security-Policy": csp})


__all__ = ["render", "response", "template"]
