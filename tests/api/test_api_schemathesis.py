"""Schemathesis, the OpenAPI fuzzer, against a live server: no 5xx, every body as openapi.json declares it, every
request outside the schema rejected (4xx), and every 422 naming a field of its request.

Bounded: the coverage phase (the schema's corners, a finite set) and 25 seeded fuzzed examples per operation
(positive and negative), simulations of at most ``MAX_STEPS`` steps and ``SIM_TIMEOUT_S`` each (a longer one is
a declared 200 ``timeout``); about 90 s on 2 cores.
"""

from __future__ import annotations

from urllib.parse import parse_qs, urlparse

import pytest
import schemathesis
from hypothesis import HealthCheck, settings
from schemathesis.checks import not_a_server_error
from schemathesis.specs.openapi.checks import negative_data_rejection, response_schema_conformance

from contracts import assert_fields_in_request
from live import live_server

from pathogait.api.schemas.requests import MAX_STEPS as SCHEMA_MAX_STEPS

MAX_STEPS = 8
SIM_TIMEOUT_S = "10"


@pytest.fixture(scope="module")
def live_schema(tmp_path_factory):
    with live_server(tmp_path_factory.mktemp("no-frontend"), workers=2, PATHOGAIT_SIM_TIMEOUT_S=SIM_TIMEOUT_S) as (
            url, _):
        yield schemathesis.openapi.from_url(url + "/openapi.json")


schema = schemathesis.pytest.from_fixture("live_schema")


def _bound(case) -> None:
    """Lower a valid step limit in the case's body to MAX_STEPS (an invalid one is kept: it must be rejected)."""
    steps = case.body.get("max_steps") if isinstance(case.body, dict) else None
    if type(steps) is int and MAX_STEPS < steps <= SCHEMA_MAX_STEPS:
        case.body["max_steps"] = MAX_STEPS


@schema.parametrize()
@settings(max_examples=25, deadline=None, derandomize=True, database=None, suppress_health_check=list(HealthCheck))
def test_the_live_api_answers_as_its_openapi_declares(case):
    _bound(case)
    response = case.call_and_validate(checks=[not_a_server_error, response_schema_conformance,
                                              negative_data_rejection], timeout=120)
    if response.status_code == 422:
        request = response.request
        body = request.body.encode() if isinstance(request.body, str) else request.body
        assert_fields_in_request(response.json(), body, parse_qs(urlparse(request.url).query, keep_blank_values=True))
