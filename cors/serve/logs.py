"""Structured logs: one JSON object a line on stderr, one line per request (its id, method,
route template, status and duration) and one per event of note (a mission started, expired,
not resumed). A request's body, query and headers are never logged, so neither is a token.
"""

from __future__ import annotations

import json
import logging
import sys
import time
from typing import Any

from cors.serve.problems import safe_detail


class JsonFormatter(logging.Formatter):
    """A log record as one JSON line: time, level, logger, message and its ``fields``."""

    def format(self, record: logging.LogRecord) -> str:
        out: dict[str, Any] = {
            "ts": round(record.created, 3),
            "level": record.levelname.lower(),
            "logger": record.name,
            "msg": safe_detail(record.getMessage()),
        }
        fields = getattr(record, "fields", None)
        if isinstance(fields, dict):
            out.update(fields)
        if record.exc_info and record.exc_info[0] is not None:
            # the kind of failure, for the operator; the traceback only on request (CORS_DEBUG)
            out["error"] = record.exc_info[0].__name__
        return json.dumps(out, default=str)


def log_config(level: str = "info") -> dict[str, Any]:
    """A :func:`logging.config.dictConfig` for uvicorn and ``cors.serve``: JSON on stderr."""
    handler = {"class": "logging.StreamHandler", "formatter": "json", "stream": "ext://sys.stderr"}
    return {
        "version": 1,
        "disable_existing_loggers": False,
        "formatters": {"json": {"()": JsonFormatter}},
        "handlers": {"stderr": handler},
        "loggers": {
            "cors.serve": {"handlers": ["stderr"], "level": level.upper(), "propagate": False},
            "uvicorn": {"handlers": ["stderr"], "level": level.upper(), "propagate": False},
            "uvicorn.error": {"handlers": ["stderr"], "level": level.upper(), "propagate": False},
            "uvicorn.access": {"handlers": [], "level": "WARNING", "propagate": False},
        },
    }


def now() -> float:
    return time.perf_counter()


def echo(line: str) -> None:
    """A line for the person who started the server (stderr, not JSON)."""
    print(line, file=sys.stderr, flush=True)


__all__ = ["JsonFormatter", "echo", "log_config", "now"]
