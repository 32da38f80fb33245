"""``GET /metrics``: the service in Prometheus text (prometheus-client, one registry per app).

Requests by method, route template and status; request latency histograms by route; the
missions held; observations applied and replayed; judgments by kind; and, read from the
model clients at each scrape, model calls, cache hits, retries, failures and spend (USD).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from typing import Any

from prometheus_client import (
    CollectorRegistry,
    Counter,
    Gauge,
    Histogram,
    disable_created_metrics,
    generate_latest,
)
from prometheus_client.core import CounterMetricFamily, GaugeMetricFamily, Metric
from prometheus_client.registry import Collector

# no *_created series: they double the exposition and no dashboard here reads them
disable_created_metrics()

CONTENT_TYPE = "text/plain; version=0.0.4; charset=utf-8"

_BUCKETS = (0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0, 30.0, 60.0)


class _ModelCollector(Collector):
    """The model clients' running totals, read when scraped (no copy to keep in step)."""

    def __init__(self, clients: Callable[[], Iterable[tuple[str, Any]]]):
        self._clients = clients

    def collect(self) -> Iterable[Metric]:
        calls = CounterMetricFamily(
            "cors_model_calls", "Model requests sent to the provider", labels=["role", "model"]
        )
        hits = CounterMetricFamily(
            "cors_model_cache_hits", "Model answers taken from the cache", labels=["role", "model"]
        )
        retries = CounterMetricFamily(
            "cors_model_retries", "Model attempts retried", labels=["role", "model"]
        )
        failures = CounterMetricFamily(
            "cors_model_failures", "Model requests that failed", labels=["role", "model"]
        )
        spend = CounterMetricFamily(
            "cors_model_spend_usd", "What the model calls cost (USD)", labels=["role", "model"]
        )
        for role, client in self._clients():
            labels = [role, client.name]
            st = client.stats
            calls.add_metric(labels, st.calls)
            hits.add_metric(labels, st.cache_hits)
            retries.add_metric(labels, st.retries)
            failures.add_metric(labels, st.failures)
            spend.add_metric(labels, float(client.spent))
        yield from (calls, hits, retries, failures, spend)


class _MissionCollector(Collector):
    def __init__(self, count: Callable[[], int]):
        self._count = count

    def collect(self) -> Iterable[Metric]:
        g = GaugeMetricFamily("cors_missions", "Missions held (all tokens)")
        g.add_metric([], self._count())
        yield g


class Metrics:
    """The app's metrics; :meth:`exposition` is the ``/metrics`` body."""

    def __init__(
        self, clients: Callable[[], Iterable[tuple[str, Any]]], missions: Callable[[], int]
    ):
        self.registry = CollectorRegistry(auto_describe=True)
        self.requests = Counter(
            "cors_http_requests",
            "HTTP requests",
            ["method", "route", "status"],
            registry=self.registry,
        )
        self.latency = Histogram(
            "cors_http_request_duration_seconds",
            "HTTP request latency",
            ["method", "route"],
            buckets=_BUCKETS,
            registry=self.registry,
        )
        self.observations = Counter(
            "cors_observations", "Observations taken", ["outcome"], registry=self.registry
        )
        self.judgments = Counter(
            "cors_judgments", "Judgments made for missions", ["kind"], registry=self.registry
        )
        self.streams = Gauge("cors_event_streams", "Event streams open", registry=self.registry)
        self.registry.register(_ModelCollector(clients))
        self.registry.register(_MissionCollector(missions))

    def request(self, method: str, route: str, status: int, seconds: float) -> None:
        self.requests.labels(method, route, str(status)).inc()
        self.latency.labels(method, route).observe(seconds)

    def exposition(self) -> bytes:
        return generate_latest(self.registry)


__all__ = ["CONTENT_TYPE", "Metrics"]
