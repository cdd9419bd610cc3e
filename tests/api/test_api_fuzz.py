"""Property-based fuzzing of the request schemas: no input yields a 5xx (the pool is stubbed: no simulation)."""

from __future__ import annotations

import json

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from contracts import assert_error

from pathogait.analysis.sweep import summarise
from pathogait.api.lean import answer
from pathogait.api.schemas.requests import SimulateIn, SweepIn
from pathogait.clinical.pathology import ACTIONS, JOINTS, SIDES
from pathogait.clinical.presets import PRESETS

scalars = st.one_of(st.none(), st.booleans(), st.integers(-10**6, 10**6), st.text(max_size=12),
                    st.floats(allow_nan=True, allow_infinity=True), st.sampled_from(["normal", "left", "knee", "0.8"]))
anything = st.recursive(scalars, lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=8),
                                                                                            inner, max_size=4),
                        max_leaves=12)
numbers = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-5, 600), anything)


def maybe(strategy):
    return st.one_of(strategy, anything)


gait = st.fixed_dictionaries({}, optional={"step_length": numbers, "speed": numbers, "clearance": numbers,
                                           "knee_bias": numbers, "step_length_reading": maybe(
                                               st.sampled_from(["foot_separation", "printed"]))})
modifier = st.fixed_dictionaries({"joint": maybe(st.sampled_from(JOINTS)), "action": maybe(st.sampled_from(ACTIONS)),
                                  "side": maybe(st.sampled_from(SIDES))},
                                 optional={"strength": numbers, "max_torque_nm": numbers})
pathology = st.fixed_dictionaries({}, optional={"preset": maybe(st.sampled_from(list(PRESETS))),
                                                "severity": numbers, "side": maybe(st.sampled_from(SIDES)),
                                                "custom": st.one_of(st.lists(modifier, max_size=14), anything)})
common = {"gait": maybe(gait), "reference": maybe(st.sampled_from(["fukuchi2018-adults", "nobody"])),
          "hip": maybe(st.sampled_from(["flexion", "thigh_inclination"])), "max_steps": numbers}
simulate_bodies = st.one_of(st.fixed_dictionaries({}, optional={**common, "pathology": maybe(pathology)}), anything)
sweep_bodies = st.one_of(st.fixed_dictionaries({}, optional={
    **common, "preset": maybe(st.sampled_from(list(PRESETS))), "side": maybe(st.sampled_from(SIDES)),
    "severities": st.one_of(st.lists(numbers, max_size=25), anything)}), anything)
FUZZ = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])


@pytest.fixture(scope="module")
def stubbed(make_client):
    """An app whose pool answers without simulating, and without a cache (every request is validated)."""
    async def run(func, request, data_dir):  # a fall, with its sweep summary as the worker adds it
        out = {"status": "fell", "message": "", "input": request.canonical(), "cycle": None,
               "severity_pct": request.severity_pct, "effort": None, "comparison": None, "spatiotemporal": None}
        return answer({**out, "summary": summarise(out)})

    with make_client(cache_size=0) as c:
        c.app.state.pool.run = run
        yield c


def _post(client, path, body):
    return client.post(path, content=json.dumps(body, allow_nan=True), headers={"content-type": "application/json"})


def _check(r, schema, body):
    assert r.status_code < 500, r.text
    if r.status_code == 200:  # accepted only if the schema accepts it (a JSON null is no body)
        schema.model_validate_json(json.dumps({} if body is None else body))
    else:
        assert_error(r, 422)


@FUZZ
@given(body=simulate_bodies, csv=st.booleans())
def test_simulate_never_answers_5xx(stubbed, body, csv):
    _check(_post(stubbed, "/api/simulate" + ("?format=csv" if csv else ""), body), SimulateIn, body)


@FUZZ
@given(body=sweep_bodies)
def test_sweep_never_answers_5xx(stubbed, body):
    _check(_post(stubbed, "/api/sweep", body), SweepIn, body)
