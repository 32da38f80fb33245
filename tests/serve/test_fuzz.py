"""The API fuzzed from its own OpenAPI document (schemathesis) against the live server: valid
and invalid requests to every operation, with a token, give no 5xx, and every error is
problem+json (RFC 9457)."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis.errors import Unsatisfiable

from tests.serve.conftest import ROBOT

schemathesis = pytest.importorskip("schemathesis")

EXAMPLES = 10
"""Examples per operation and mode: the run takes well under a minute on two busy cores."""


def test_no_request_from_the_openapi_document_gives_a_5xx_and_every_error_is_problem_json(robot):
    from schemathesis import GenerationMode
    from schemathesis.checks import not_a_server_error

    auth = {"Authorization": f"Bearer {ROBOT}"}
    schema = schemathesis.openapi.from_url(robot.url + "/openapi.json", headers=auth)
    operations = [result.ok() for result in schema.get_all_operations()]
    assert {op.label for op in operations} >= {
        "POST /v1/plan",
        "POST /v1/missions",
        "POST /v1/missions/{mission_id}/observations",
        "PUT /v1/maps/{map_id}",
        "GET /v1/missions/{mission_id}/events",
        "GET /metrics",
    }
    seen: dict[int, int] = {}
    skipped: list[str] = []
    for op in operations:
        for mode in (GenerationMode.POSITIVE, GenerationMode.NEGATIVE):

            @given(case=op.as_strategy(generation_mode=mode))
            @settings(
                max_examples=EXAMPLES,
                deadline=None,
                database=None,
                phases=[Phase.generate],
                suppress_health_check=list(HealthCheck),
            )
            def check(case):
                response = case.call(headers=auth, timeout=20)
                seen[response.status_code] = seen.get(response.status_code, 0) + 1
                case.validate_response(response, checks=[not_a_server_error])
                if response.status_code >= 400:
                    kind = response.headers.get("content-type") or [""]
                    kind = (
                        kind[0] if isinstance(kind, list) else kind
                    )  # schemathesis keeps a list a header
                    assert kind.startswith("application/problem+json"), (
                        case.as_curl_command(),
                        response.text,
                    )
                    body = response.json()
                    assert body["status"] == response.status_code and body["type"].startswith(
                        "urn:cors:problem:"
                    )
                    assert "Traceback" not in response.text

            try:
                check()
            except Unsatisfiable:
                # an operation with nothing to get wrong (no parameters, no body) has no negative
                # case
                assert mode == GenerationMode.NEGATIVE, op.label
                skipped.append(op.label)
    print("statuses seen:", dict(sorted(seen.items())))
    assert all(status < 500 for status in seen), seen
    assert len(skipped) < len(operations) / 2, skipped
    assert (
        200 in seen and 422 in seen and 404 in seen
    )  # the run reached handlers, not only the validator
    assert robot.request("GET", "/healthz").status_code == 200
