"""``cors serve``: CoRS as an HTTP/JSON service, a thin layer over :mod:`cors.online`.

* :mod:`~cors.serve.app` — the FastAPI app (:func:`create_app`, :class:`ServeConfig`);
* :mod:`~cors.serve.missions` — missions with owners, the journal, events and bounds;
* :mod:`~cors.serve.journal` — the SQLite (WAL) journal that a restart resumes from;
* :mod:`~cors.serve.auth`, :mod:`~cors.serve.limits`, :mod:`~cors.serve.problems` — tokens,
  bounds, and errors as problem+json;
* :mod:`~cors.serve.events`, :mod:`~cors.serve.metrics`, :mod:`~cors.serve.logs`,
  :mod:`~cors.serve.page` — server-sent events, Prometheus metrics, JSON logs, the live page;
* :mod:`~cors.serve.maps`, :mod:`~cors.serve.schemas`, :mod:`~cors.serve.backends` — the
  maps served, the request bodies, and the model behind it all.

It needs the ``serve`` extra (FastAPI, uvicorn, prometheus-client). See docs/service.md.
"""

from typing import Any

__all__ = ["ServeConfig", "create_app"]


def __getattr__(name: str) -> Any:
    # lazily, so that cors.serve.limits (the CLI's defaults) imports without the extra
    if name in __all__:
        from cors.serve import app

        return getattr(app, name)
    raise AttributeError(f"module 'cors.serve' has no attribute {name!r}")
