"""A loopback HTTP server that speaks the providers' wire formats, for tests only.

It records every request (path, headers, JSON body, raw bytes) and replies from a queue of scripted
replies that the test supplies. The replies are a test's, never a model's. Real SDKs are
pointed at it through their base URL; nothing is monkeypatched.

:class:`Faults` injects trouble into the generation endpoints (``/v1/messages``,
``…/chat/completions``): error statuses with ``retry-after``, answers cut off at
``max_tokens`` (Anthropic ``stop_reason: max_tokens``, OpenAI ``finish_reason: length``) and
answers that are not JSON, in each provider's own wire format.
"""

from __future__ import annotations

import base64
import hashlib
import json
import random
import threading
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from email.parser import BytesParser
from email.policy import HTTP
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any


@dataclass
class Reply:
    """One scripted HTTP reply: status, JSON body, extra headers, and a delay before it."""

    status: int = 200
    body: Any = None
    headers: dict[str, str] = field(default_factory=dict)
    delay: float = 0.0
    raw: bytes | None = None  # sent as is (e.g. a JSONL file) instead of the JSON body


@dataclass
class Seen:
    """One request the server received."""

    method: str
    path: str
    headers: dict[str, str]
    body: Any
    raw: bytes = b""  # the body as received (multipart uploads are not JSON)


@dataclass
class Faults:
    """Trouble on the generation endpoints: a fraction ``rate`` of requests (drawn with
    ``seed``) answered with one of ``statuses`` and ``retry-after-ms: retry_after_ms``; of the
    answers that get through, every ``truncate_every``-th is cut off at max_tokens and every
    ``non_json_every``-th is prose instead of JSON (0: never)."""

    rate: float = 0.3
    statuses: tuple[int, ...] = (429, 529, 500)
    retry_after_ms: int | None = 1
    truncate_every: int = 0
    non_json_every: int = 0
    seed: int = 0
    injected: dict[str, int] = field(
        default_factory=lambda: {"status": 0, "truncated": 0, "non_json": 0, "ok": 0}
    )

    def __post_init__(self) -> None:
        self._rng = random.Random(self.seed)
        self._answers = 0

    def apply(self, seen: Seen, answer: Callable[[Seen], Reply]) -> Reply:
        """The reply to ``seen``: a fault, or ``answer(seen)`` possibly spoiled."""
        anthropic = seen.path.endswith("/v1/messages")
        if self._rng.random() < self.rate:
            status = self._rng.choice(self.statuses)
            self.injected["status"] += 1
            headers = (
                {} if self.retry_after_ms is None else {"retry-after-ms": str(self.retry_after_ms)}
            )
            kind = (
                "overloaded_error"
                if status == 529
                else "rate_limit_error"
                if status == 429
                else "api_error"
            )
            body = (
                anthropic_error(kind, f"injected {status}")
                if anthropic
                else openai_error(kind, f"injected {status}", kind)
            )
            return Reply(status, body, headers)
        reply = answer(seen)
        if reply.status != 200 or not isinstance(reply.body, dict):
            return reply
        self._answers += 1
        body = json.loads(json.dumps(reply.body))
        if self.truncate_every and self._answers % self.truncate_every == 0:
            self.injected["truncated"] += 1
            _set_text(
                body, anthropic, lambda t: t[: len(t) // 2], "max_tokens" if anthropic else "length"
            )
        elif self.non_json_every and self._answers % self.non_json_every == 0:
            self.injected["non_json"] += 1
            _set_text(body, anthropic, lambda t: "I would say it is worth a detour.", None)
        else:
            self.injected["ok"] += 1
        return Reply(reply.status, body, reply.headers, reply.delay, reply.raw)


def _set_text(
    body: dict[str, Any], anthropic: bool, change: Callable[[str], str], stop: str | None
) -> None:
    if anthropic:
        block = body["content"][0]
        block["text"] = change(block["text"])
        if stop:
            body["stop_reason"] = stop
    else:
        choice = body["choices"][0]
        choice["message"]["content"] = change(choice["message"]["content"] or "")
        if stop:
            choice["finish_reason"] = stop


def _is_generation(path: str) -> bool:
    return path.endswith(("/v1/messages", "/chat/completions"))


class FakeServer:
    """A threaded HTTP server on 127.0.0.1 with a reply queue (or a reply function), and
    optional :class:`Faults` on the generation endpoints."""

    def __init__(self) -> None:
        self.requests: list[Seen] = []
        self.replies: deque[Reply] = deque()
        self.handler: Callable[[Seen], Reply] | None = None
        self.faults: Faults | None = None
        self._lock = threading.Lock()
        server = self

        class Handler(BaseHTTPRequestHandler):
            # HTTP/1.1 keeps connections alive, as real APIs do: the SDKs' pools reuse them
            # instead of opening a connection per request (every reply has a content-length)
            protocol_version = "HTTP/1.1"
            disable_nagle_algorithm = (
                True  # headers and body go in two writes: no delayed-ACK stall
            )

            def log_message(self, *args: Any) -> None:  # keep test output quiet
                pass

            def do_POST(self) -> None:
                self._serve("POST")

            def do_GET(self) -> None:
                self._serve("GET")

            def _serve(self, method: str) -> None:
                length = int(self.headers.get("content-length") or 0)
                raw = self.rfile.read(length)
                try:
                    body = json.loads(raw) if raw else None
                except ValueError:
                    body = raw.decode("utf-8", "replace")
                seen = Seen(
                    method, self.path, {k.lower(): v for k, v in self.headers.items()}, body, raw
                )
                with server._lock:
                    server.requests.append(seen)
                    if server.faults is not None and _is_generation(seen.path):
                        reply = server.faults.apply(seen, server._answer)
                    else:
                        reply = server._answer(seen)
                if reply.delay:
                    time.sleep(reply.delay)
                data = (
                    reply.raw if reply.raw is not None else json.dumps(reply.body).encode("utf-8")
                )
                try:
                    self.send_response(reply.status)
                    kind = (
                        "application/octet-stream" if reply.raw is not None else "application/json"
                    )
                    self.send_header("content-type", kind)
                    self.send_header("content-length", str(len(data)))
                    for k, v in reply.headers.items():
                        self.send_header(k, v)
                    self.end_headers()
                    self.wfile.write(data)
                except (BrokenPipeError, ConnectionResetError):
                    pass  # the client gave up (a timeout test)

        self._httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self._httpd.daemon_threads = True
        # A short poll interval: shutdown() waits for the next poll, and tests stop a server each.
        self._thread = threading.Thread(
            target=self._httpd.serve_forever, kwargs={"poll_interval": 0.02}, daemon=True
        )

    @property
    def url(self) -> str:
        host, port = self._httpd.server_address[:2]
        return f"http://{host}:{port}"

    def start(self) -> FakeServer:
        self._thread.start()
        return self

    def stop(self) -> None:
        self._httpd.shutdown()
        self._httpd.server_close()

    def queue(self, *replies: Reply) -> None:
        self.replies.extend(replies)

    def _answer(self, seen: Seen) -> Reply:
        if self.handler is not None:
            return self.handler(seen)
        if self.replies:
            return self.replies.popleft()
        return Reply(500, {"error": {"type": "api_error", "message": "no reply scripted"}})


# -- wire-format bodies (the shapes the real APIs return; the contents are the test's) ----


def anthropic_message(
    text: str,
    *,
    stop_reason: str = "end_turn",
    input_tokens: int = 100,
    output_tokens: int = 20,
    model: str = "claude-haiku-4-5",
) -> dict[str, Any]:
    return {
        "id": "msg_test",
        "type": "message",
        "role": "assistant",
        "model": model,
        "content": [{"type": "text", "text": text}] if text else [],
        "stop_reason": stop_reason,
        "stop_sequence": None,
        "usage": {
            "input_tokens": input_tokens,
            "output_tokens": output_tokens,
            "cache_read_input_tokens": 0,
            "cache_creation_input_tokens": 0,
        },
    }


def anthropic_error(kind: str, message: str) -> dict[str, Any]:
    return {"type": "error", "error": {"type": kind, "message": message}}


def openai_chat(
    text: str | None,
    *,
    finish_reason: str = "stop",
    refusal: str | None = None,
    prompt_tokens: int = 100,
    completion_tokens: int = 20,
    model: str = "gpt-4o-mini",
) -> dict[str, Any]:
    return {
        "id": "chatcmpl-test",
        "object": "chat.completion",
        "created": 0,
        "model": model,
        "choices": [
            {
                "index": 0,
                "finish_reason": finish_reason,
                "message": {"role": "assistant", "content": text, "refusal": refusal},
            }
        ],
        "usage": {
            "prompt_tokens": prompt_tokens,
            "completion_tokens": completion_tokens,
            "total_tokens": prompt_tokens + completion_tokens,
        },
    }


def openai_images(
    image: bytes, *, input_tokens: int = 50, output_tokens: int = 4000, **reported: str
) -> dict[str, Any]:
    """The body of ``POST /v1/images/edits`` holding ``image`` (the test's bytes, base64);
    ``reported`` adds what a server may say of the image (``size``, ``quality``, ``model``)."""
    return {
        "created": 0,
        "data": [{"b64_json": base64.b64encode(image).decode()}],
        "usage": {
            "input_tokens": input_tokens,
            "output_tokens": output_tokens,
            "total_tokens": input_tokens + output_tokens,
            "input_tokens_details": {"image_tokens": input_tokens - 10, "text_tokens": 10},
        },
        **reported,
    }


def form_fields(seen: Seen) -> dict[str, bytes]:
    """The fields of a multipart/form-data request (an image upload), by name."""
    message = BytesParser(policy=HTTP).parsebytes(
        b"content-type: " + seen.headers["content-type"].encode() + b"\r\n\r\n" + seen.raw
    )
    return {
        part.get_param("name", header="content-disposition"): part.get_payload(decode=True)
        for part in message.iter_parts()
    }


def openai_error(code: str, message: str, kind: str = "invalid_request_error") -> dict[str, Any]:
    return {"error": {"message": message, "type": kind, "code": code, "param": None}}


# -- scripted answers by schema (a test's deterministic script, never a model's) ---------------


def scripted_answer(schema: dict[str, Any], text: str) -> str:
    """A deterministic scripted reply that fits ``schema``; varied by a hash of the prompt."""
    h = int(hashlib.sha256(text.encode()).hexdigest(), 16)
    props = schema["properties"]
    if "description" in props:
        return json.dumps({"description": "scripted description"})
    if "route" in props:
        return json.dumps({"reason": "scripted", "route": ["n0", "n1"]})  # not a route: a fallback
    choices = props["answer"]["enum"]
    return json.dumps({"reason": "scripted", "answer": choices[h % len(choices)]})


def text_of(content: Any) -> str:
    if isinstance(content, str):
        return content
    return "".join(block.get("text", "") for block in content if isinstance(block, dict))


def request_schema(body: dict[str, Any]) -> dict[str, Any]:
    """The answer schema a generation request asks for, in either wire format."""
    if "output_config" in body:
        return body["output_config"]["format"]["schema"]
    return body["response_format"]["json_schema"]["schema"]


def anthropic_handler(seen: Seen) -> Reply:
    body = seen.body
    text = "".join(text_of(m["content"]) for m in body["messages"])
    return Reply(
        200,
        anthropic_message(
            scripted_answer(request_schema(body), text), input_tokens=300, output_tokens=40
        ),
    )


def openai_handler(seen: Seen) -> Reply:
    body = seen.body
    text = "".join(text_of(m["content"]) for m in body["messages"] if m["role"] == "user")
    return Reply(
        200,
        openai_chat(
            scripted_answer(request_schema(body), text), prompt_tokens=300, completion_tokens=40
        ),
    )


def anthropic_batch_handler(
    url: str, answer: Callable[[list[dict[str, Any]]], list[dict[str, Any]]]
):
    """A handler for the Anthropic Message Batches endpoints: a submitted batch is ``in
    progress`` once, then ``ended`` with the results ``answer(requests)`` gives. The handler's
    ``batches`` attribute holds every submitted batch's requests by id."""
    batches: dict[str, list[dict[str, Any]]] = {}

    def status(bid: str, state: str) -> dict[str, Any]:
        return {
            "id": bid,
            "type": "message_batch",
            "processing_status": state,
            "request_counts": {
                "processing": 0,
                "succeeded": len(batches[bid]),
                "errored": 0,
                "canceled": 0,
                "expired": 0,
            },
            "created_at": "2026-01-01T00:00:00Z",
            "expires_at": "2026-01-02T00:00:00Z",
            "ended_at": None,
            "archived_at": None,
            "cancel_initiated_at": None,
            "results_url": f"{url}/v1/messages/batches/{bid}/results" if state == "ended" else None,
        }

    def handle(seen: Seen) -> Reply:
        if seen.method == "POST" and seen.path == "/v1/messages/batches":
            bid = f"msgbatch_{len(batches) + 1}"
            batches[bid] = seen.body["requests"]
            return Reply(200, status(bid, "in_progress"))
        parts = seen.path.strip("/").split("/")
        if seen.method == "GET" and len(parts) == 4 and parts[3] in batches:
            return Reply(200, status(parts[3], "ended"))
        if seen.method == "GET" and len(parts) == 5 and parts[4] == "results":
            lines = answer(batches[parts[3]])
            return Reply(200, raw="".join(json.dumps(x) + "\n" for x in lines).encode())
        return Reply(
            404, {"type": "error", "error": {"type": "not_found_error", "message": seen.path}}
        )

    handle.batches = batches  # type: ignore[attr-defined]
    return handle
