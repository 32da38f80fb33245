"""``cors serve``: run the HTTP/JSON service (:mod:`cors.serve`) with uvicorn.

FastAPI and uvicorn are imported only when the command runs, so that ``cors`` works without
the ``serve`` extra; without it the command says how to install it, on one line.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Annotated

import typer

from cors.cli.common import fail, fail_line
from cors.cli.options import (
    BaseUrlOption,
    BothOrdersOption,
    CacheOption,
    DescriberBaseUrlOption,
    MaxTokensFieldOption,
    MaxTokensOption,
    TemperatureOption,
    ThinkingOption,
    TimeoutOption,
)
from cors.errors import CorsError, install_hint
from cors.serve.limits import Limits as _Limits

DEFAULT_LIMITS = _Limits()


def default_journal() -> Path:
    """``$CORS_JOURNAL``, else ``$XDG_STATE_HOME/cors/serve.sqlite`` (``~/.local/state``)."""
    if os.environ.get("CORS_JOURNAL"):
        return Path(os.environ["CORS_JOURNAL"])
    base = Path(os.environ.get("XDG_STATE_HOME") or Path.home() / ".local" / "state")
    return base / "cors" / "serve.sqlite"


def serve(
    maps: Annotated[
        list[str] | None,
        typer.Option(
            "--map",
            help=(
                "A map to serve, [ID=]FILE (YAML, JSON or Nav2 GeoJSON; the id defaults to the "
                "file's stem); repeat for more."
            ),
        ),
    ] = None,
    host: Annotated[
        str, typer.Option(help="Address to listen on; one that is not loopback needs --token-file.")
    ] = "127.0.0.1",
    port: Annotated[int, typer.Option(min=0, max=65535, help="Port to listen on.")] = 8000,
    token_file: Annotated[
        Path | None,
        typer.Option(
            help=(
                "Tokens, one a line: NAME:TOKEN or TOKEN (at least 16 characters). Without it "
                "the server takes requests with no token, on loopback only."
            )
        ),
    ] = None,
    journal: Annotated[
        Path | None,
        typer.Option(
            help=(
                "The mission journal (SQLite; default $CORS_JOURNAL or "
                "~/.local/state/cors/serve.sqlite)."
            )
        ),
    ] = None,
    model: Annotated[
        str | None,
        typer.Option(
            help=(
                "Judging model for the cors planner (and direct, candidates, absolute), e.g. "
                "anthropic:claude-haiku-4-5."
            )
        ),
    ] = None,
    base_url: BaseUrlOption = None,
    max_tokens_field: MaxTokensFieldOption = None,
    describer: Annotated[
        str | None,
        typer.Option(
            help=(
                "A VLM spec that describes observation images (default: none; images are then "
                "refused)."
            )
        ),
    ] = None,
    describer_base_url: DescriberBaseUrlOption = None,
    cache: CacheOption = None,
    max_connections: Annotated[
        int, typer.Option(min=1, help="Model requests in flight at once, all missions together.")
    ] = 8,
    max_rpm: Annotated[
        float | None, typer.Option(help="At most this many model requests a minute.")
    ] = None,
    max_cost: Annotated[
        float | None,
        typer.Option(
            help=(
                "Refuse model calls that would spend more than this (USD), the judge and the "
                "describer together."
            )
        ),
    ] = None,
    timeout: TimeoutOption = 120.0,
    max_tokens: MaxTokensOption = 1024,
    temperature: TemperatureOption = None,
    thinking: ThinkingOption = None,
    both_orders: BothOrdersOption = False,
    retry_delay: Annotated[
        float, typer.Option(min=0, help="Base seconds of the backoff between model attempts.")
    ] = 1.0,
    max_body_bytes: Annotated[
        int, typer.Option(min=1, help="Largest request body.")
    ] = DEFAULT_LIMITS.max_body_bytes,
    max_regions: Annotated[
        int, typer.Option(min=1, help="Regions in one observation (or texts in a request).")
    ] = DEFAULT_LIMITS.max_regions,
    max_text: Annotated[
        int, typer.Option(min=1, help="Characters of a region's text or an instruction.")
    ] = DEFAULT_LIMITS.max_text,
    max_images: Annotated[
        int, typer.Option(min=1, help="Images of one region in one observation.")
    ] = DEFAULT_LIMITS.max_images,
    max_image_bytes: Annotated[
        int, typer.Option(min=1, help="Bytes of one image (PNG or JPEG).")
    ] = DEFAULT_LIMITS.max_image_bytes,
    max_polygon_points: Annotated[
        int, typer.Option(min=3, help="Corners of a region's polygon.")
    ] = DEFAULT_LIMITS.max_polygon_points,
    max_missions: Annotated[
        int, typer.Option(min=1, help="Missions one token holds at once.")
    ] = DEFAULT_LIMITS.max_missions,
    max_maps: Annotated[
        int, typer.Option(min=1, help="Maps one token may put.")
    ] = DEFAULT_LIMITS.max_maps,
    idle_seconds: Annotated[
        float, typer.Option(min=1, help="A mission with no request for this long is deleted.")
    ] = DEFAULT_LIMITS.idle_seconds,
    max_subscribers: Annotated[
        int, typer.Option(min=1, help="Event streams open on one mission at once.")
    ] = DEFAULT_LIMITS.max_subscribers,
    log_level: Annotated[str, typer.Option(help="debug, info, warning or error.")] = "info",
) -> None:
    """Serve CoRS over HTTP/JSON: routes, missions, observations, events (docs/service.md)."""
    try:
        import uvicorn

        from cors.serve import ServeConfig, create_app
        from cors.serve.auth import Tokens, is_loopback
        from cors.serve.backends import Backends
        from cors.serve.limits import Limits
        from cors.serve.logs import echo, log_config
        from cors.serve.maps import load_file, map_spec
    except ImportError as exc:
        fail(f"cors serve needs the serve extra: {install_hint('serve')} ({exc.name} is missing)")
    from cors.models.options import ModelOptions

    if log_level.lower() not in ("debug", "info", "warning", "error"):
        fail(f"--log-level {log_level!r}: choose debug, info, warning or error")
    try:
        tokens = Tokens.from_file(token_file) if token_file is not None else Tokens()
        if not tokens.required and not is_loopback(host):
            fail(
                f"--host {host} is not a loopback address: serving it needs --token-file (every "
                "request "
                "then needs one of its tokens)"
            )
        limits = Limits(
            max_body_bytes,
            max_regions,
            max_text,
            max_images,
            max_image_bytes,
            max_polygon_points,
            max_missions,
            max_maps,
            idle_seconds,
            max_subscribers,
        )
        served, ids = [], set()
        for spec in maps or []:
            ident, path = map_spec(spec)
            if ident in ids:
                fail(f"--map {spec}: the map id {ident!r} is given twice (name one ID=FILE)")
            ids.add(ident)
            try:
                served.append(load_file(ident, path))
            except CorsError as exc:
                fail_line(f"--map {spec}: {exc}")
        options = ModelOptions(
            model=model,
            base_url=base_url,
            max_tokens_field=max_tokens_field,
            cache=cache,
            max_connections=max_connections,
            max_requests_per_minute=max_rpm,
            max_cost=max_cost,
            timeout=timeout,
            max_tokens=max_tokens,
            temperature=temperature,
            thinking=thinking,
            both_orders=both_orders,
            retry_delay=retry_delay,
        )
        backends = Backends.open(options, describer, describer_base_url)
        app = create_app(
            ServeConfig(journal or default_journal(), served, tokens, limits, backends)
        )
    except (CorsError, ValueError) as exc:
        fail_line(str(exc))
    if not tokens.required:
        echo(
            "warning: no --token-file: anyone who can reach this loopback address can use the "
            "service"
        )
    echo(
        f"cors serve: http://{host}:{port} (OpenAPI at /openapi.json, /docs); maps: "
        + (", ".join(m.id for m in served) or "none yet (PUT /v1/maps/ID)")
    )
    uvicorn.run(
        app,
        host=host,
        port=port,
        log_config=log_config(log_level),
        access_log=False,
        timeout_graceful_shutdown=5,
        server_header=False,
    )


__all__ = ["default_journal", "serve"]
