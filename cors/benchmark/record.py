"""The result record: one planner's answer to one problem, as a line of ``results.jsonl``.

The runner makes a :class:`Record` for every answer (:func:`cors.benchmark.runner.make_record`)
and for every problem that failed (:func:`~cors.benchmark.runner.error_record`, status
``error``: no result, so the result's fields are ``None``), and writes
:meth:`Record.to_json`. Metrics, bootstrap, reports, the viewer and the figures read the
attributes of the records :func:`~cors.benchmark.runner.load_results` returns.

The shape of a stored record is ``cors/schemas/record.schema.json`` (:func:`record_problems`
checks a record against it, and checks in code what a schema cannot say: that the outcome
follows from the route and the reference, that the route joins start and goal, …).

Versions: a record carries ``record_version`` (:data:`RECORD_VERSION`). A record without
one is version 1, written before records had a type; :meth:`Record.from_json` upgrades it
on reading (the outcome's ``over_conservative`` is ``over_conservatism``, as the metric is
named; a record from before describers has the source texts' ``describer``), so an old
``results.jsonl`` reads, and reports, as it did.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cache
from importlib import resources
from typing import Any

from cors.errors import CorsError, clip
from cors.planners.base import Status

RECORD_VERSION = 2
"""The version of the records this code writes (version 1: no ``record_version`` key)."""

SOURCE = "source"
"""The describer of a record whose planner read the catalogue's own texts."""


class RecordError(CorsError):
    """A stored record cannot be read (a key missing, a version this code does not know)."""


@dataclass(frozen=True)
class Reference:
    """The reference route of a record's problem: the regions it crosses, whether it detours,
    its length, and the ranking it follows."""

    crossed: tuple[str, ...]
    detour: bool
    length: float
    ranking: str

    def to_json(self) -> dict[str, Any]:
        return {
            "crossed": list(self.crossed),
            "detour": self.detour,
            "length": self.length,
            "ranking": self.ranking,
        }

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> Reference:
        return cls(tuple(data["crossed"]), data["detour"], data["length"], data["ranking"])


@dataclass(frozen=True)
class Outcome:
    """A record's metric flags: ``None`` where the metric does not apply to its problem."""

    behavior_match: bool
    critical_violation: bool | None
    over_conservatism: bool | None

    def to_json(self) -> dict[str, Any]:
        return {
            "behavior_match": self.behavior_match,
            "critical_violation": self.critical_violation,
            "over_conservatism": self.over_conservatism,
        }

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> Outcome:
        return cls(data["behavior_match"], data["critical_violation"], data["over_conservatism"])


@dataclass(frozen=True)
class Trace:
    """What the planner did: its ranking (groups, best first), every judgment (the
    :meth:`cors.core.sort.Judgment.to_json` objects, with reasons), rounds, model calls sent,
    fallbacks, whether it is an upper bound, token use and cost, and any notes."""

    ranking: tuple[tuple[str, ...], ...] | None = None
    judgments: tuple[Mapping[str, Any], ...] = ()
    rounds: int = 0
    calls: int = 0
    fallbacks: int = 0
    upper_bound: bool = False
    usage: Mapping[str, Any] = field(default_factory=dict)
    notes: Mapping[str, Any] | None = None

    @property
    def cost(self) -> float | None:
        """The cost in USD of the calls sent, where known."""
        return self.usage.get("cost")

    def to_json(self) -> dict[str, Any]:
        out = {
            "ranking": None if self.ranking is None else [list(g) for g in self.ranking],
            "judgments": [dict(j) for j in self.judgments],
            "rounds": self.rounds,
            "calls": self.calls,
            "fallbacks": self.fallbacks,
            "upper_bound": self.upper_bound,
            "usage": dict(self.usage),
        }
        if self.notes:
            out["notes"] = dict(self.notes)
        return out

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> Trace:
        ranking = data.get("ranking")
        return cls(
            ranking=None if ranking is None else tuple(tuple(g) for g in ranking),
            judgments=tuple(data.get("judgments") or ()),
            rounds=data.get("rounds", 0),
            calls=data.get("calls", 0),
            fallbacks=data.get("fallbacks", 0),
            upper_bound=data.get("upper_bound", False),
            usage=dict(data.get("usage") or {}),
            notes=dict(data["notes"]) if data.get("notes") else None,
        )


@dataclass(frozen=True)
class Pairs:
    """Of the region-to-region comparisons a planner made, how many agree with the reference."""

    agree: int
    total: int


# the fields of a result, written by every record but an error record, in this order
_RESULT = (
    "scenario_number",
    "type",
    "condition",
    "level",
    "phrasing",
    "route",
    "length",
    "inside",
    "crossed",
    "detour",
    "reference",
    "shortest_length",
    "critical",
    "detour_right",
    "outcome",
    "trace",
    "seconds",
)


@dataclass(frozen=True)
class Record:
    """One planner's answer to one problem (or, for a planner that reads no instruction, to
    one scenario and endpoint pair): ids, provenance, the route and the inputs of every
    metric, the outcome, the trace and timings.

    An error record (``status`` :attr:`Status.ERROR`) has the ids, ``error`` and provenance;
    its result fields are ``None``. See ``cors/schemas/record.schema.json`` for each field.
    """

    id: str
    planner: str
    benchmark: str
    env: str
    scenario: str
    pair: int
    start: Any  # a place id, as the map names it
    goal: Any
    status: Status
    scenario_number: int | None = None
    type: str | None = None
    condition: str | None = None
    level: str | None = None
    phrasing: int | None = None
    route: tuple[Any, ...] | None = None
    length: float | None = None
    inside: Mapping[str, float] | None = None
    crossed: tuple[str, ...] | None = None
    detour: bool | None = None
    reference: Reference | None = None
    shortest_length: float | None = None
    critical: tuple[str, ...] | None = None
    detour_right: bool | None = None
    outcome: Outcome | None = None
    trace: Trace | None = None
    seconds: float | None = None
    wall_seconds: float | None = None
    describer: str = SOURCE
    texts: Mapping[str, str] | None = None
    """The region texts the planner read, where they are not the source texts (a describer's)."""
    model: str | None = None
    prompt_version: str | None = None
    pairs: Pairs | None = None
    error: str | None = None
    """Why the problem failed (an error record's only)."""
    record_version: int = field(default=RECORD_VERSION, init=False)
    """Always :data:`RECORD_VERSION`: an older record is upgraded when it is read."""

    @property
    def is_error(self) -> bool:
        """Whether the problem failed: no result, in no metric, retried by the next run."""
        return self.status == Status.ERROR

    def to_json(self) -> dict[str, Any]:
        """The record as stored: a JSON object of ``record.schema.json``."""
        out: dict[str, Any] = {
            "record_version": self.record_version,
            "id": self.id,
            "planner": self.planner,
            "benchmark": self.benchmark,
            "env": self.env,
            "scenario": self.scenario,
            "pair": self.pair,
            "start": self.start,
            "goal": self.goal,
            "status": str(self.status),
            "describer": self.describer,
        }
        if self.wall_seconds is not None:
            out["wall_seconds"] = self.wall_seconds
        if self.is_error:
            # an error record names the run's model and prompt version, null where there is none
            out.update(error=self.error, model=self.model, prompt_version=self.prompt_version)
            return out
        for name in _RESULT:
            out[name] = getattr(self, name)
        out["route"] = None if self.route is None else list(self.route)
        out["inside"] = dict(self.inside or {})
        out["crossed"] = None if self.crossed is None else list(self.crossed)
        out["critical"] = list(self.critical or ())
        out["reference"] = None if self.reference is None else self.reference.to_json()
        out["outcome"] = None if self.outcome is None else self.outcome.to_json()
        out["trace"] = (self.trace or Trace()).to_json()
        if self.texts is not None:
            out["texts"] = dict(self.texts)
        if self.model is not None or self.prompt_version is not None:  # a planner with a model
            out["model"], out["prompt_version"] = self.model, self.prompt_version
        if self.pairs is not None:
            out["pairs"] = {"agree": self.pairs.agree, "total": self.pairs.total}
        return out

    def to_line(self) -> str:
        """The record as one line of ``results.jsonl`` (keys sorted, no newline)."""
        return json.dumps(self.to_json(), sort_keys=True)

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> Record:
        """The record stored as ``data``, upgraded to :data:`RECORD_VERSION` if older;
        :class:`RecordError` for one that is not a record or is of a newer version."""
        if not isinstance(data, Mapping):
            raise RecordError(f"a record is a JSON object, got {clip(data, 80)}")
        version = data.get("record_version", 1)
        if version != RECORD_VERSION:
            data = upgrade(data)
        try:
            return cls._from_current(data)
        except KeyError as exc:
            raise RecordError(f"record {clip(data.get('id'), 80)} has no {exc.args[0]!r}") from None
        except (TypeError, ValueError) as exc:
            raise RecordError(f"record {clip(data.get('id'), 80)} is malformed: {exc}") from None

    @classmethod
    def _from_current(cls, d: Mapping[str, Any]) -> Record:
        status = Status(d["status"])
        ids: dict[str, Any] = {
            "id": d["id"],
            "planner": d["planner"],
            "benchmark": d["benchmark"],
            "env": d["env"],
            "scenario": d["scenario"],
            "pair": d["pair"],
            "start": d["start"],
            "goal": d["goal"],
            "status": status,
            "wall_seconds": d.get("wall_seconds"),
            "describer": d["describer"],
            "model": d.get("model"),
            "prompt_version": d.get("prompt_version"),
        }
        if status == Status.ERROR:
            return cls(**ids, error=d.get("error"))
        route, crossed, pairs, texts = d["route"], d["crossed"], d.get("pairs"), d.get("texts")
        return cls(
            **ids,
            scenario_number=d.get("scenario_number"),
            type=d["type"],
            condition=d.get("condition"),
            level=d["level"],
            phrasing=d["phrasing"],
            route=None if route is None else tuple(route),
            length=d["length"],
            inside=dict(d.get("inside") or {}),
            crossed=None if crossed is None else tuple(crossed),
            detour=d["detour"],
            reference=Reference.from_json(d["reference"]),
            shortest_length=d.get("shortest_length"),
            critical=tuple(d["critical"]),
            detour_right=d["detour_right"],
            outcome=Outcome.from_json(d["outcome"]),
            trace=Trace.from_json(d.get("trace") or {}),
            seconds=d.get("seconds"),
            texts=None if texts is None else dict(texts),
            pairs=None if pairs is None else Pairs(pairs["agree"], pairs["total"]),
        )


def upgrade(data: Mapping[str, Any]) -> dict[str, Any]:
    """A stored record of an older version as a record of :data:`RECORD_VERSION`.

    Version 1 (no ``record_version``): the outcome's ``over_conservative`` is renamed
    ``over_conservatism``; a record from before describers gets the source texts' describer."""
    version = data.get("record_version", 1)
    if not isinstance(version, int) or version > RECORD_VERSION or version < 1:
        raise RecordError(
            f"record {clip(data.get('id'), 80)} is of version {clip(version, 20)}; this CoRS reads "
            f"versions 1 to {RECORD_VERSION} (a newer CoRS wrote it?)"
        )
    out = dict(data)
    if version == 1:
        outcome = out.get("outcome")
        if isinstance(outcome, Mapping) and "over_conservative" in outcome:
            outcome = dict(outcome)
            outcome["over_conservatism"] = outcome.pop("over_conservative")
            out["outcome"] = outcome
        out.setdefault("describer", SOURCE)
    out["record_version"] = RECORD_VERSION
    return out


@cache
def schema() -> dict[str, Any]:
    """The JSON Schema of a stored record (``cors/schemas/record.schema.json``)."""
    text = resources.files("cors").joinpath("schemas/record.schema.json").read_text("utf-8")
    return json.loads(text)


def record_problems(data: Mapping[str, Any]) -> list[str]:
    """Every way a stored record breaks ``record.schema.json`` and, if it fits the schema, the
    checks a schema cannot make; ``[]`` for a good record of :data:`RECORD_VERSION`."""
    import jsonschema

    validator = jsonschema.Draft202012Validator(schema())
    errors = sorted(validator.iter_errors(data), key=lambda e: list(map(str, e.absolute_path)))
    problems = [
        f"{'.'.join(map(str, e.absolute_path)) or 'the record'}: {e.message}" for e in errors
    ]
    return problems or cross_field_problems(Record.from_json(data))


def cross_field_problems(record: Record) -> list[str]:
    """What a schema cannot say about a record: that its id is its scenario's and pair's, its
    route joins start and goal, its outcome follows from its route and the reference, and
    its pair agreement counts no more agreements than comparisons."""
    from cors.benchmark.metrics import judge_record

    out = []
    if not record.id.startswith(f"{record.scenario}/p"):
        out.append(f"id {record.id!r} is not of scenario {record.scenario!r}")
    if record.level is not None and not record.id.endswith(f"/{record.level}-{record.phrasing}"):
        out.append(f"id {record.id!r} is not of level {record.level}, phrasing {record.phrasing}")
    route = record.route
    if route is not None and (route[0] != record.start or route[-1] != record.goal):
        out.append(f"the route does not join start {record.start!r} and goal {record.goal!r}")
    ref = record.reference
    if ref is not None and record.outcome is not None:
        outcome = judge_record(
            crossed=record.crossed,
            detour=record.detour,
            ref_crossed=ref.crossed,
            ref_detour=ref.detour,
            critical=record.critical or (),
            detour_right=bool(record.detour_right),
        )
        if outcome != record.outcome:
            out.append(
                f"the outcome {record.outcome} does not follow from the route and the "
                f"reference ({outcome})"
            )
    if record.pairs is not None and record.pairs.agree > record.pairs.total:
        out.append(f"pair agreement {record.pairs.agree} of {record.pairs.total}")
    return out


__all__ = [
    "RECORD_VERSION",
    "Outcome",
    "Pairs",
    "Record",
    "RecordError",
    "Reference",
    "Trace",
    "cross_field_problems",
    "record_problems",
    "schema",
    "upgrade",
]
