"""Errors as ``application/problem+json`` (RFC 9457): one shape for every refusal and failure.

A :class:`Problem` raised anywhere in a request becomes a response with ``type``, ``title``,
``status``, ``detail`` and ``instance`` (the request's id, ``urn:uuid:…``). A detail never
carries a traceback, a credential or a filesystem path: :func:`safe_detail` clips it,
redacts URLs and keys (:mod:`cors.models.redact`) and replaces absolute paths.
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping
from http import HTTPStatus
from typing import Any

from cors.errors import clip_text
from cors.models.redact import redact_urls

PROBLEM_JSON = "application/problem+json"
TYPE_PREFIX = "urn:cors:problem:"

# An absolute POSIX or Windows path of two parts or more: never shown to a client. The
# service's own URL paths (/v1/..., /missions/...) are not files and stay.
_PATH = re.compile(
    r"(?<![\w.:/])(?:[A-Za-z]:\\|/(?!v1/|missions/|openapi|docs|metrics|healthz))(?:[^\s'\"/\\]+[/\\])+"
    r"[^\s'\"/\\,;:)]*"
)
_BEARER = re.compile(r"(?i)bearer\s+\S+")


class Problem(Exception):
    """A refusal or failure that the service answers with a problem document.

    ``slug`` names the kind (``type`` is ``urn:cors:problem:SLUG``); ``headers`` go on the
    response (``WWW-Authenticate`` for 401, ``Retry-After`` for 429 and 503)."""

    def __init__(
        self,
        status: int,
        slug: str,
        detail: str,
        *,
        title: str | None = None,
        headers: Mapping[str, str] | None = None,
        extra: Mapping[str, Any] | None = None,
    ):
        super().__init__(detail)
        self.status = status
        self.slug = slug
        self.detail = detail
        self.title = title or HTTPStatus(status).phrase
        self.headers = dict(headers or {})
        self.extra = dict(extra or {})


def safe_detail(text: str, *secrets: str) -> str:
    """``text`` fit for a client: no secret, credential in a URL, bearer token or absolute
    path in it, and at most about 1000 characters."""
    for s in secrets:
        if s:
            text = text.replace(s, "***")
    text = _BEARER.sub("Bearer ***", redact_urls(text))
    text = _PATH.sub("<path>", text)
    return clip_text(text, 1000)


def problem_body(
    status: int,
    slug: str,
    detail: str,
    request_id: str,
    *,
    title: str | None = None,
    extra: Mapping[str, Any] | None = None,
) -> dict[str, Any]:
    """The problem document (RFC 9457) as a dict."""
    body = {
        "type": TYPE_PREFIX + slug,
        "title": title or HTTPStatus(status).phrase,
        "status": status,
        "detail": safe_detail(detail),
        "instance": f"urn:uuid:{request_id}",
    }
    body.update(extra or {})
    return body


def problem_bytes(
    status: int,
    slug: str,
    detail: str,
    request_id: str,
    *,
    title: str | None = None,
    extra: Mapping[str, Any] | None = None,
) -> bytes:
    return json.dumps(
        problem_body(status, slug, detail, request_id, title=title, extra=extra)
    ).encode("utf-8")


async def send_problem(
    send: Any,
    status: int,
    slug: str,
    detail: str,
    request_id: str,
    *,
    headers: Mapping[str, str] | None = None,
) -> None:
    """Send a problem response straight through ASGI (for the middlewares, before routing)."""
    body = problem_bytes(status, slug, detail, request_id)
    raw = [(b"content-type", PROBLEM_JSON.encode()), (b"content-length", str(len(body)).encode())]
    raw += [(k.lower().encode("latin-1"), v.encode("latin-1")) for k, v in (headers or {}).items()]
    await send({"type": "http.response.start", "status": status, "headers": raw})
    await send({"type": "http.response.body", "body": body})


# The problem documents' shape, for the OpenAPI document's error responses.
PROBLEM_SCHEMA: dict[str, Any] = {
    "type": "object",
    "required": ["type", "title", "status", "detail", "instance"],
    "properties": {
        "type": {"type": "string", "description": "urn:cors:problem:SLUG, the kind of problem"},
        "title": {"type": "string"},
        "status": {"type": "integer"},
        "detail": {"type": "string"},
        "instance": {
            "type": "string",
            "description": "urn:uuid: of the request (its X-Request-ID)",
        },
        "errors": {"type": "array", "items": {"type": "object"}},
    },
}

__all__ = [
    "PROBLEM_JSON",
    "PROBLEM_SCHEMA",
    "TYPE_PREFIX",
    "Problem",
    "problem_body",
    "problem_bytes",
    "safe_detail",
    "send_problem",
]
