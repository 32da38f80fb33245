"""The typed result record: what the runner writes fits cors/schemas/record.schema.json and
reads back as the same record; a version-1 record is upgraded; what a schema cannot say is
checked in code."""

from __future__ import annotations

import asyncio
import dataclasses
import json

import pytest

from cors.benchmark.record import (
    RECORD_VERSION,
    Outcome,
    Record,
    RecordError,
    record_problems,
    upgrade,
)
from cors.benchmark.runner import RESULTS, run_benchmark
from cors.planners import make_planner
from tests.benchmark.fake import FakeProblemSet
from tests.benchmark.test_runner import Flaky


@pytest.fixture(scope="module")
def written(tmp_path_factory) -> list[dict]:
    """Every line the runner wrote for the fake problem set: the planners without a model,
    texts from a describer, and error records of a planner whose problems all failed."""
    out = tmp_path_factory.mktemp("run")
    ps = FakeProblemSet()

    async def describe(bench_problem, problem):  # a scripted describer: each text rewritten
        texts = {r: f"scripted view of {r}" for r in problem.texts}
        return dataclasses.replace(problem, texts=texts)

    planners = {n: make_planner(n) for n in ("shortest", "uniform", "oracle", "reference")}
    planners["flaky"] = Flaky(lambda p: p.id.startswith("shop-v1/s2/"))
    settings = {"describer": "test:vlm", "model": "test:m", "prompt_version": "p1"}
    asyncio.run(
        run_benchmark(ps, planners, out, describe=describe, retry_pause=0.0, settings=settings)
    )
    return [json.loads(line) for line in (out / RESULTS).read_text().splitlines()]


def test_every_record_the_runner_writes_fits_the_schema(written):
    assert {r["status"] for r in written} == {"ok", "error"}
    assert any("texts" in r for r in written)
    assert {r["id"]: record_problems(r) for r in written if record_problems(r)} == {}


def test_a_record_reads_back_as_the_record_it_was(written):
    for line in written:
        record = Record.from_json(line)
        assert Record.from_json(record.to_json()) == record
        assert record.to_json() == line


def test_every_record_is_of_the_current_version(written):
    assert {r["record_version"] for r in written} == {RECORD_VERSION}


def test_a_version_1_record_is_upgraded_on_reading(written):
    line = next(r for r in written if r["status"] == "ok")
    old = {k: v for k, v in line.items() if k != "record_version"}
    old["outcome"] = {
        **{k: v for k, v in line["outcome"].items() if k != "over_conservatism"},
        "over_conservative": line["outcome"]["over_conservatism"],
    }
    assert upgrade(old) == line
    assert Record.from_json(old) == Record.from_json(line)


def test_a_record_of_a_newer_version_is_refused(written):
    with pytest.raises(RecordError, match="version 3"):
        Record.from_json({**written[0], "record_version": 3})


def test_a_record_missing_a_field_names_it(written):
    line = {k: v for k, v in written[0].items() if k != "planner"}
    with pytest.raises(RecordError, match="has no 'planner'"):
        Record.from_json(line)


def test_the_schema_refuses_what_a_result_must_not_lack(written):
    line = next(r for r in written if r["status"] == "ok")
    no_outcome = {k: v for k, v in line.items() if k != "outcome"}
    assert any("outcome" in p for p in record_problems(no_outcome))
    assert any("route" in p for p in record_problems({**line, "status": "no_route"}))


def test_an_outcome_that_does_not_follow_from_the_route_is_a_problem(written):
    line = next(r for r in written if r["status"] == "ok" and r["outcome"]["behavior_match"])
    record = Record.from_json(line)
    flipped = Outcome(False, record.outcome.critical_violation, record.outcome.over_conservatism)
    wrong = dataclasses.replace(record, outcome=flipped)
    assert any("does not follow" in p for p in record_problems(wrong.to_json()))
