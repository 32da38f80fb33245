"""The FastAPI app of ``cors serve``: routes, the guard (token, body bounds, content type),
problem+json for every error, request ids, logs and metrics, over :mod:`cors.serve.missions`.

:func:`create_app` builds the app from a :class:`ServeConfig`; ``cors serve`` runs it with
uvicorn. The OpenAPI document is at ``/openapi.json`` (``/docs`` shows it).
"""

import asyncio
import contextlib
import logging
import os
import time
import uuid
from collections.abc import AsyncIterator, MutableMapping
from dataclasses import dataclass, field
from http.cookies import SimpleCookie
from pathlib import Path
from typing import Annotated, Any
from urllib.parse import parse_qsl, urlencode

from fastapi import Body, FastAPI, Header, Query, Request, Response
from fastapi import Path as PathParam
from fastapi.exceptions import RequestValidationError
from fastapi.openapi.utils import get_openapi
from fastapi.responses import HTMLResponse, JSONResponse, StreamingResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

from cors.errors import CorsError, clip, clip_text
from cors.planners.registry import planner_names
from cors.serve import page
from cors.serve.auth import COOKIE, Owner, Tokens, bearer
from cors.serve.backends import Backends
from cors.serve.journal import Journal
from cors.serve.limits import Limits
from cors.serve.maps import MAP_ID, MapStore, ServedMap, from_data
from cors.serve.metrics import CONTENT_TYPE, Metrics
from cors.serve.missions import Missions, summary, view
from cors.serve.problems import PROBLEM_JSON, PROBLEM_SCHEMA, Problem, problem_body, send_problem
from cors.serve.schemas import build, dump

log = logging.getLogger("cors.serve")

MISSION_ID = r"^[A-Za-z0-9_-]{1,64}$"
PUBLIC = frozenset({"/healthz"})
"""The paths that need no token."""


@dataclass
class ServeConfig:
    """What a service is made of: its maps, journal, tokens, bounds and model."""

    journal: Path
    maps: list[ServedMap] = field(default_factory=list)
    tokens: Tokens = field(default_factory=Tokens)
    limits: Limits = field(default_factory=Limits)
    backends: Backends = field(default_factory=Backends)
    expiry_interval: float | None = None
    """Seconds between sweeps for idle missions (default: a quarter of the idle time, at
    most 60)."""


def _request_id(scope: MutableMapping[str, Any]) -> str:
    return scope.setdefault("state", {}).setdefault("request_id", uuid.uuid4().hex)


class Observe:
    """The outermost layer: a request id, security headers, one log line and the metrics of
    every request, and a 500 problem (never a traceback) for anything unexpected."""

    def __init__(self, app: Any, metrics: Metrics):
        self.app = app
        self.metrics = metrics

    async def __call__(self, scope: dict[str, Any], receive: Any, send: Any) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        rid = _request_id(scope)
        t0 = time.perf_counter()
        status = {"code": 500, "started": False}

        async def sending(message: dict[str, Any]) -> None:
            if message["type"] == "http.response.start":
                status["code"], status["started"] = message["status"], True
                headers = list(message.get("headers", []))
                names = {k.lower() for k, _ in headers}
                headers.append((b"x-request-id", rid.encode()))
                headers.append((b"x-content-type-options", b"nosniff"))
                headers.append((b"referrer-policy", b"no-referrer"))
                if b"cache-control" not in names:
                    headers.append((b"cache-control", b"no-store"))
                message = {**message, "headers": headers}
            await send(message)

        try:
            await self.app(scope, receive, sending)
        except Exception as exc:
            log.error(
                "internal error",
                exc_info=exc if os.environ.get("CORS_DEBUG") else None,
                extra={"fields": {"request_id": rid, "error": type(exc).__name__}},
            )
            if not status["started"]:
                status["code"] = 500
                await send_problem(
                    send,
                    500,
                    "internal",
                    "an internal error; the request changed nothing it "
                    "reported, and the server goes on",
                    rid,
                )
        finally:
            route = scope.get("route")
            template = getattr(route, "path", None) or "<unmatched>"
            seconds = time.perf_counter() - t0
            self.metrics.request(scope["method"], template, status["code"], seconds)
            owner = scope.get("state", {}).get("owner")
            log.info(
                "request",
                extra={
                    "fields": {
                        "request_id": rid,
                        "method": scope["method"],
                        "path": template,
                        "status": status["code"],
                        "ms": round(seconds * 1000, 2),
                        **({"token": owner.name} if owner is not None else {}),
                    }
                },
            )


class Guard:
    """Inside :class:`Observe`: the token (401), then the body's size (413) and type (415).

    The token comes as ``Authorization: Bearer TOKEN``, or for a ``GET`` as the page's cookie;
    a ``GET`` with ``?token=`` (a link to the live page) sets the cookie and is redirected to
    the same address without it."""

    def __init__(self, app: Any, tokens: Tokens, limits: Limits):
        self.app = app
        self.tokens = tokens
        self.limits = limits

    async def __call__(self, scope: dict[str, Any], receive: Any, send: Any) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        rid = _request_id(scope)
        headers = {k.decode("latin-1").lower(): v.decode("latin-1") for k, v in scope["headers"]}
        method = scope["method"]
        if scope["path"] not in PUBLIC:
            query = parse_qsl(
                scope.get("query_string", b"").decode("latin-1"), keep_blank_values=True
            )
            given = dict(query).get("token")
            if method == "GET" and given is not None:
                await self._login(
                    scope, send, given, [(k, v) for k, v in query if k != "token"], rid
                )
                return
            token = bearer(headers.get("authorization"))
            if token is None and method in ("GET", "HEAD"):
                cookie = SimpleCookie()
                with contextlib.suppress(Exception):
                    cookie.load(headers.get("cookie", ""))
                token = cookie[COOKIE].value if COOKIE in cookie else None
            owner = self.tokens.owner(token)
            if owner is None:
                await send_problem(
                    send,
                    401,
                    "unauthorized",
                    "this server needs a token: send the header "
                    "'Authorization: Bearer TOKEN' with a token of its --token-file",
                    rid,
                    headers={"WWW-Authenticate": 'Bearer realm="cors"'},
                )
                return
            scope["state"]["owner"] = owner
        if method in ("POST", "PUT", "PATCH"):
            body = await self._body(scope, receive, send, headers, rid)
            if body is None:
                return
            kind = headers.get("content-type", "").split(";")[0].strip().lower()
            if body and not (
                kind == "application/json"
                or (kind.startswith("application/") and kind.endswith("+json"))
            ):
                await send_problem(
                    send,
                    415,
                    "content-type",
                    "a request body is JSON: send it with 'Content-Type: application/json'",
                    rid,
                )
                return
            receive = _replay(body)
        await self.app(scope, receive, send)

    async def _body(
        self, scope: dict[str, Any], receive: Any, send: Any, headers: dict[str, str], rid: str
    ) -> bytes | None:
        limit = self.limits.max_body_bytes
        too_big = f"the request body is larger than {limit} bytes (--max-body-bytes)"
        declared = headers.get("content-length")
        if declared is not None and (not declared.isdigit() or int(declared) > limit):
            await send_problem(
                send,
                413 if declared.isdigit() else 400,
                "body-too-large" if declared.isdigit() else "bad-request",
                too_big if declared.isdigit() else "the Content-Length header is not a number",
                rid,
            )
            return None
        chunks, size = [], 0
        while True:
            message = await receive()
            if message["type"] == "http.disconnect":
                return None
            chunk = message.get("body", b"")
            size += len(chunk)
            if size > limit:
                await send_problem(send, 413, "body-too-large", too_big, rid)
                return None
            chunks.append(chunk)
            if not message.get("more_body"):
                return b"".join(chunks)

    async def _login(
        self, scope: dict[str, Any], send: Any, token: str, rest: list[tuple[str, str]], rid: str
    ) -> None:
        owner = self.tokens.owner(token)
        if owner is None or not self.tokens.required:
            await send_problem(
                send,
                401,
                "unauthorized",
                "the token of this link is not one of the server's",
                rid,
                headers={"WWW-Authenticate": 'Bearer realm="cors"'},
            )
            return
        scope["state"]["owner"] = owner
        location = scope["path"] + (("?" + urlencode(rest)) if rest else "")
        cookie = f"{COOKIE}={token}; Path=/; HttpOnly; SameSite=Strict"
        if scope.get("scheme") == "https":
            cookie += "; Secure"
        await send(
            {
                "type": "http.response.start",
                "status": 303,
                "headers": [
                    (b"location", location.encode("latin-1")),
                    (b"set-cookie", cookie.encode("latin-1")),
                    (b"content-length", b"0"),
                ],
            }
        )
        await send({"type": "http.response.body", "body": b""})


def _replay(body: bytes) -> Any:
    sent = False

    async def receive() -> dict[str, Any]:
        nonlocal sent
        if not sent:
            sent = True
            return {"type": "http.request", "body": body, "more_body": False}
        await asyncio.Event().wait()  # as a server does: the next message is the disconnect
        return {"type": "http.disconnect"}

    return receive


def _problem_response(request: Request, exc: Problem) -> JSONResponse:
    rid = _request_id(request.scope)
    body = problem_body(exc.status, exc.slug, exc.detail, rid, title=exc.title, extra=exc.extra)
    return JSONResponse(body, status_code=exc.status, headers=exc.headers, media_type=PROBLEM_JSON)


def _errors(exc: RequestValidationError) -> list[dict[str, Any]]:
    """Pydantic's errors without the input they quote (it may be large, or anything)."""
    return [
        {
            "loc": [str(p) for p in e.get("loc", ())][:10],
            "msg": clip_text(str(e.get("msg", "")), 300),
            "type": str(e.get("type", "")),
        }
        for e in exc.errors()[:20]
    ]


ERRORS: dict[int | str, dict[str, Any]] = {
    status: {"description": desc, "content": {PROBLEM_JSON: {"schema": PROBLEM_SCHEMA}}}
    for status, desc in (
        (401, "no token, or not one of the server's"),
        (404, "no such mission or map"),
        (413, "a body, or an image, too large"),
        (415, "not JSON, or an image not PNG/JPEG"),
        (422, "the request is not valid"),
        (429, "too many missions, maps or streams"),
    )
}
MODEL_ERRORS: dict[int | str, dict[str, Any]] = {
    status: {"description": desc, "content": {PROBLEM_JSON: {"schema": PROBLEM_SCHEMA}}}
    for status, desc in (
        (409, "a key reused for another observation, or a mission that cannot run"),
        (502, "the model failed (this request only)"),
        (503, "the spend cap is reached, or the journal cannot be written"),
    )
}


def create_app(config: ServeConfig) -> FastAPI:
    """The service over ``config``'s maps, journal, tokens, bounds and model."""
    limits = config.limits
    schemas = build(limits, ["cors", *[n for n in planner_names() if n != "cors"]])
    PlanRequest, Observation, MapDocument = (
        schemas.PlanRequest,
        schemas.Observation,
        schemas.MapDocument,
    )
    journal = Journal(config.journal)
    maps = MapStore()
    for served in config.maps:
        maps.add(served)
    holder: dict[str, Missions] = {}

    def clients() -> list[tuple[str, Any]]:
        return list(config.backends.clients)

    metrics = Metrics(clients, lambda: len(holder["missions"]) if holder else 0)
    missions = holder["missions"] = Missions(maps, config.backends, journal, limits, metrics)
    interval = config.expiry_interval or min(60.0, limits.idle_seconds / 4)

    @contextlib.asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        for owner, ident, _, data in journal.maps():
            try:
                maps.add(await asyncio.to_thread(from_data, ident, owner, data))
            except CorsError as exc:  # a map this version reads no more: its missions wait
                log.warning(
                    "map not loaded", extra={"fields": {"map": ident, "reason": str(exc)[:300]}}
                )
        resumed, dormant = await missions.resume_all()
        log.info(
            "serving",
            extra={
                "fields": {
                    "maps": len(maps.visible("")),
                    "missions_resumed": resumed,
                    "missions_dormant": dormant,
                    "tokens": config.tokens.required,
                }
            },
        )

        async def sweep() -> None:
            while True:
                await asyncio.sleep(interval)
                with contextlib.suppress(Exception):
                    await missions.expire()

        task = asyncio.create_task(sweep())
        try:
            yield
        finally:
            task.cancel()
            for m in list(missions.live.values()):
                if hasattr(m, "channel"):
                    m.channel.close()
            journal.close()

    app = FastAPI(
        title="CoRS service",
        version="1",
        summary=(
            "Commonsense-grounded path planning over HTTP: routes, missions, observations, events."
        ),
        lifespan=lifespan,
        responses=ERRORS,
    )
    app.state.missions = missions
    app.state.metrics = metrics
    app.state.config = config

    @app.exception_handler(Problem)
    async def on_problem(request: Request, exc: Problem) -> JSONResponse:
        return _problem_response(request, exc)

    @app.exception_handler(RequestValidationError)
    async def on_invalid(request: Request, exc: RequestValidationError) -> JSONResponse:
        errors = _errors(exc)
        first = errors[0] if errors else {"loc": [], "msg": "not valid"}
        where = ".".join(p for p in first["loc"] if p != "body") or "the request"
        detail = f"{where}: {first['msg']}" + (
            f" (and {len(errors) - 1} more)" if len(errors) > 1 else ""
        )
        if errors and errors[0]["type"] == "json_invalid":
            detail = "the body is not valid JSON"
        return _problem_response(request, Problem(422, "invalid", detail, extra={"errors": errors}))

    @app.exception_handler(Exception)
    async def on_error(
        request: Request, exc: Exception
    ) -> JSONResponse:  # what Observe did not catch
        return _problem_response(
            request, Problem(500, "internal", "an internal error; the server goes on")
        )

    @app.exception_handler(StarletteHTTPException)
    async def on_http(request: Request, exc: StarletteHTTPException) -> JSONResponse:
        slug = {404: "not-found", 405: "method-not-allowed"}.get(exc.status_code, "http")
        detail = {
            404: f"no such path {clip(request.url.path, 100)}",
            405: f"{request.method} is not allowed here",
        }.get(exc.status_code, str(exc.detail))
        return _problem_response(
            request, Problem(exc.status_code, slug, detail, headers=exc.headers)
        )

    def owner_of(request: Request) -> Owner:
        return request.scope["state"]["owner"]

    MissionId = Annotated[str, PathParam(pattern=MISSION_ID, description="a mission id")]
    MapId = Annotated[str, PathParam(pattern=MAP_ID.pattern, description="a map id")]

    @app.get("/healthz", tags=["service"], responses={})
    async def healthz() -> dict[str, str]:
        """Whether the server answers (no token needed)."""
        return {"status": "ok"}

    @app.get(
        "/metrics",
        tags=["service"],
        response_class=Response,
        responses={200: {"content": {CONTENT_TYPE: {"schema": {"type": "string"}}}}},
    )
    async def get_metrics() -> Response:
        """Requests, latency, missions, observations, judgments, model calls, cache hits and
        spend (Prometheus text)."""
        return Response(metrics.exposition(), media_type=CONTENT_TYPE)

    @app.get("/v1/maps", tags=["maps"])
    async def list_maps(request: Request) -> dict[str, Any]:
        """The maps this token may plan on: the server's and its own."""
        return {"maps": [m.summary() for m in maps.visible(owner_of(request).id)]}

    @app.get("/v1/maps/{map_id}", tags=["maps"])
    async def get_map(request: Request, map_id: MapId) -> dict[str, Any]:
        """A map as a Nav2 route graph (GeoJSON FeatureCollection)."""
        served = maps.get(owner_of(request).id, map_id)
        if served is None:
            raise Problem(404, "no-map", f"there is no map {map_id}")
        return {"map": served.summary(), "geojson": served.geojson()}

    @app.put("/v1/maps/{map_id}", tags=["maps"], status_code=201, responses=MODEL_ERRORS)
    async def put_map(
        request: Request,
        response: Response,
        map_id: MapId,
        document: Annotated[MapDocument, Body()],  # type: ignore[valid-type]  # built per app
    ) -> dict[str, Any]:
        """Put a map (a CoRS map or a Nav2 route graph) under ``map_id``, once: the same map
        again changes nothing (200); another one under the same id is a conflict (409)."""
        owner = owner_of(request).id
        data = dump(document)
        served = maps.exact(owner, map_id)
        if maps.exact("", map_id) is not None:
            raise Problem(
                409,
                "map-exists",
                f"{map_id} is a map of the server (--map); put yours under another id",
            )
        from cors.serve.maps import data_digest

        if served is not None:
            if served.digest != data_digest(data):
                raise Problem(
                    409,
                    "map-exists",
                    f"a different map {map_id} is there already; maps are put once "
                    "(put this one under a new id)",
                )
            response.status_code = 200
            return {"map": served.summary(), "created": False}
        if maps.count(owner) >= limits.max_maps:
            raise Problem(
                429,
                "too-many-maps",
                f"this token has put {limits.max_maps} maps, the most it may (--max-maps)",
            )
        try:
            served = await asyncio.to_thread(from_data, map_id, owner, data)
            await asyncio.to_thread(journal.put_map, owner, map_id, served.digest, data)
        except CorsError as exc:
            from cors.serve.missions import problem_of

            raise problem_of(exc, uses_model=False) from None
        maps.add(served)
        response.headers["Location"] = f"/v1/maps/{map_id}"
        return {"map": served.summary(), "created": True}

    @app.post("/v1/plan", tags=["routes"], responses=MODEL_ERRORS)
    async def plan(request: Request, req: PlanRequest) -> dict[str, Any]:  # type: ignore[valid-type]  # built per app
        """Plan one route in one shot (nothing is kept)."""
        return await missions.plan(owner_of(request).id, dump(req))

    @app.post("/v1/missions", tags=["missions"], status_code=201, responses=MODEL_ERRORS)
    async def create_mission(
        request: Request,
        response: Response,
        req: PlanRequest,  # type: ignore[valid-type]  # built per app
    ) -> dict[str, Any]:
        """Start a mission: its id and its first plan."""
        body = await missions.create(owner_of(request).id, dump(req))
        response.headers["Location"] = body["links"]["self"]
        return body

    @app.get("/v1/missions", tags=["missions"])
    async def list_missions(request: Request) -> dict[str, Any]:
        """This token's missions."""
        return {"missions": [summary(m) for m in missions.owned(owner_of(request).id)]}

    @app.get("/v1/missions/{mission_id}", tags=["missions"], responses=MODEL_ERRORS)
    async def get_mission(request: Request, mission_id: MissionId) -> dict[str, Any]:
        """A mission now: position, route (and as a Nav2 feature), ranking, regions, history."""
        return view(await missions.get(owner_of(request).id, mission_id))

    @app.delete(
        "/v1/missions/{mission_id}", tags=["missions"], status_code=204, response_class=Response
    )
    async def delete_mission(request: Request, mission_id: MissionId) -> Response:
        """End a mission (its journal entries go too)."""
        await missions.delete(owner_of(request).id, mission_id)
        return Response(status_code=204)

    @app.post("/v1/missions/{mission_id}/observations", tags=["missions"], responses=MODEL_ERRORS)
    async def observe(
        request: Request,
        response: Response,
        mission_id: MissionId,
        obs: Observation,  # type: ignore[valid-type]  # built per app
    ) -> dict[str, Any]:
        """What the robot sees now; the answer is the update (route, ranking, judgments). Sent
        again with the same key, it is answered from the journal and applied once."""
        answer, replayed = await missions.observe(owner_of(request).id, mission_id, dump(obs))
        response.headers["Idempotent-Replayed"] = "true" if replayed else "false"
        return answer

    @app.get(
        "/v1/missions/{mission_id}/events",
        tags=["missions"],
        response_class=StreamingResponse,
        responses={200: {"content": {"text/event-stream": {"schema": {"type": "string"}}}}},
    )
    async def events(
        request: Request,
        mission_id: MissionId,
        follow: Annotated[
            bool, Query(description="false: the events so far, then the stream ends")
        ] = True,
        last_event_id: Annotated[str | None, Header(max_length=20)] = None,
    ) -> StreamingResponse:
        """Server-sent events: ``judgment`` as each arrives, ``route`` at each update,
        ``deleted`` at the end."""
        live = await missions.get(owner_of(request).id, mission_id)
        if follow and live.channel.subscribers >= limits.max_subscribers:
            raise Problem(
                429,
                "too-many-streams",
                f"{limits.max_subscribers} event streams are open on this "
                "mission, the most there may be",
                headers={"Retry-After": "5"},
            )
        after = int(last_event_id) if last_event_id and last_event_id.isdigit() else 0

        async def stream() -> AsyncIterator[bytes]:
            metrics.streams.inc()
            try:
                async for chunk in live.channel.stream(after, follow=follow):
                    if await request.is_disconnected():
                        return
                    yield chunk
            finally:
                metrics.streams.dec()

        return StreamingResponse(
            stream(),
            media_type="text/event-stream",
            headers={"Cache-Control": "no-store", "X-Accel-Buffering": "no"},
        )

    @app.get(
        "/missions/{mission_id}",
        tags=["pages"],
        response_class=HTMLResponse,
        responses={200: {"content": {"text/html": {"schema": {"type": "string"}}}}},
    )
    async def mission_page(request: Request, mission_id: MissionId) -> HTMLResponse:
        """The live page of a mission: the map, regions, route driven and planned, judgments."""
        live = await missions.get(owner_of(request).id, mission_id)
        return page.response(live.id, live.spec["map"])

    def openapi() -> dict[str, Any]:
        if app.openapi_schema is None:
            doc = get_openapi(
                title=app.title, version=app.version, summary=app.summary, routes=app.routes
            )
            doc.setdefault("components", {})["securitySchemes"] = {
                "bearer": {
                    "type": "http",
                    "scheme": "bearer",
                    "description": "a token of --token-file",
                }
            }
            if config.tokens.required:
                doc["security"] = [{"bearer": []}]
                doc["paths"]["/healthz"]["get"]["security"] = []
            for path_item in doc["paths"].values():
                for op in path_item.values():
                    responses = op.get("responses", {})
                    if "422" in responses:  # FastAPI's own 422 shape: ours is problem+json
                        responses["422"] = {
                            "description": "the request is not valid",
                            "content": {PROBLEM_JSON: {"schema": PROBLEM_SCHEMA}},
                        }
            app.openapi_schema = doc
        return app.openapi_schema

    app.openapi = openapi  # type: ignore[method-assign]  # FastAPI's documented way to shape the document

    # the last added is the outermost: Observe (ids, logs, metrics, 500s), then Guard
    app.add_middleware(Guard, tokens=config.tokens, limits=limits)
    app.add_middleware(Observe, metrics=metrics)
    return app


__all__ = ["ServeConfig", "create_app"]
