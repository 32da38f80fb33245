"""Secrets out of URLs: what is written to disk or shown names the server, never a credential.

A base URL may carry a credential: ``http://user:KEY@host`` (userinfo) or
``https://host/v1?api_key=KEY`` (a query parameter). :func:`redact_url` drops the userinfo
and every query parameter whose name or value looks like a key; :func:`redact_urls` does it
to every URL inside a text (an error message); :func:`redact_value` to every string in a
JSON-like value (the settings stored in ``run.json``).
"""

from __future__ import annotations

import re
from typing import Any
from urllib.parse import parse_qsl, urlencode, urlsplit, urlunsplit

REDACTED = "***"

# Query parameter names that carry credentials (compared lower-case, without - and _).
_SECRET_NAMES = re.compile(
    r"(key|token|secret|password|passwd|pwd|auth|credential|signature|sig|session)"
)
# A value that looks generated rather than chosen: long, and letters mixed with digits.
_KEYLIKE_VALUE = re.compile(r"^(?=.*[A-Za-z])(?=.*\d)[A-Za-z0-9_\-.~+/=]{16,}$")
_URL = re.compile(r"\b[a-zA-Z][a-zA-Z0-9+.\-]*://[^\s'\"<>()\[\]{}]+")


def _secret_param(name: str, value: str) -> bool:
    return bool(_SECRET_NAMES.search(name.lower().replace("-", "").replace("_", ""))) or bool(
        _KEYLIKE_VALUE.match(value)
    )


def redact_url(url: str) -> str:
    """``url`` without userinfo and with key-like query values replaced by ``***``."""
    try:
        parts = urlsplit(url)
        host = parts.hostname
        port = parts.port
    except ValueError:
        return url if "@" not in url else REDACTED
    if not parts.scheme or not parts.netloc:
        return url
    netloc = parts.netloc
    if "@" in netloc:
        netloc = (f"[{host}]" if host and ":" in host else host or "") + (
            f":{port}" if port else ""
        )
    query = parts.query
    if query:
        pairs = parse_qsl(query, keep_blank_values=True)
        query = urlencode([(k, REDACTED if _secret_param(k, v) else v) for k, v in pairs], safe="*")
    return urlunsplit((parts.scheme, netloc, parts.path, query, parts.fragment))


def redact_urls(text: str) -> str:
    """``text`` with every URL in it passed through :func:`redact_url`."""
    return _URL.sub(lambda m: redact_url(m.group(0)), text)


def redact_value(value: Any) -> Any:
    """A copy of a JSON-like ``value`` with every URL in its strings redacted."""
    if isinstance(value, str):
        return redact_urls(value)
    if isinstance(value, dict):
        return {k: redact_value(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [redact_value(v) for v in value]
    return value
