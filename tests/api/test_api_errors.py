"""Bad input: every error is one JSON shape naming the field; nothing reaches a simulation or a 500."""

from __future__ import annotations

import pytest

from contracts import assert_error

from pathogait.api.schemas.requests import MAX_CUSTOM, MAX_SEVERITIES, MAX_SEVERITY_PCT, MAX_STEPS
from pathogait.clinical.presets import PRESETS
from pathogait.engine.options import SimulationOptions
from pathogait.errors import PathogaitError

POLIO_MAX = PRESETS["poliomyelitis"].max_severity_pct


@pytest.fixture
def no_simulation(client, monkeypatch):
    """Fail the test if a request reaches the worker pool."""
    async def forbidden(*args):
        raise AssertionError("a bad request reached the pool")

    monkeypatch.setattr(client.app.state.pool, "run", forbidden)
    return client


@pytest.mark.parametrize("body, field", [
    ({"gait": {"speed": 5.0}}, "gait.speed"),
    ({"gait": {"step_length": 0.05}}, "gait.step_length"),
    ({"gait": {"clearance": -0.1}}, "gait.clearance"),
    ({"gait": {"knee_bias": "0.2"}}, "gait.knee_bias"),
    ({"gait": {"speed": True}}, "gait.speed"),
    ({"gait": {"step_length_reading": "halved"}}, "gait.step_length_reading"),
    ({"gait": {"sped": 1.0}}, "gait.sped"),
    ({"gait": [1, 2]}, "gait"),
    ({"pathology": {"preset": "scurvy"}}, "pathology.preset"),
    ({"pathology": {"severity": -1}}, "pathology.severity"),
    ({"pathology": {"severity": 105}}, "pathology.severity"),  # the normal preset stops at 100 %
    ({"pathology": {"preset": "poliomyelitis", "severity": POLIO_MAX + 1}}, "pathology.severity"),
    ({"pathology": {"side": "both"}}, "pathology.side"),
    ({"pathology": {"custom": [{"joint": "elbow", "action": "flexor", "side": "left", "strength": 0.5}]}},
     "pathology.custom.0.joint"),
    ({"pathology": {"custom": [{"joint": "knee", "action": "flexor", "side": "left", "strength": 1.5}]}},
     "pathology.custom.0.strength"),
    ({"pathology": {"custom": [{"joint": "knee", "action": "flexor", "side": "left", "max_torque_nm": -5}]}},
     "pathology.custom.0.max_torque_nm"),
    ({"pathology": {"custom": [{"joint": "knee", "action": "flexor", "side": "left"}]}}, "pathology.custom.0"),
    ({"pathology": {"custom": [{"joint": "knee", "action": "flexor", "side": "left", "strength": 0.5}]
                    * (MAX_CUSTOM + 1)}}, "pathology.custom"),
    ({"reference": "nobody"}, "reference"),
    ({"reference": "../../etc/passwd"}, "reference"),
    ({"hip": "pelvis"}, "hip"),
    ({"max_steps": 0}, "max_steps"),
    ({"max_steps": MAX_STEPS + 1}, "max_steps"),
    ({"max_steps": 2.5}, "max_steps"),
    ({"seed": 1}, "seed"),
])
def test_simulate_rejects_bad_fields_with_422_naming_them(no_simulation, body, field):
    assert_error(no_simulation.post("/api/simulate", json=body), 422, field)


def test_options_a_reference_lacks_are_422(no_simulation):
    child = next(r["id"] for r in no_simulation.get("/api/references").json() if r["group"] == "children")
    assert_error(no_simulation.post("/api/simulate", json={"reference": child, "hip": "thigh_inclination"}), 422,
                 "hip")


@pytest.mark.parametrize("raw, field", [
    (b'{"gait": {"speed": NaN}}', "gait.speed"),
    (b'{"gait": {"speed": Infinity}}', "gait.speed"),
    (b'{"pathology": {"severity": -Infinity}}', "pathology.severity"),
    (b'{"gait": {"speed": 1e999}}', "gait.speed"),
    (b'{"gait": ', "body"),
    (b'[1, 2, 3]', "body"),
    (b'"normal"', "body"),
])
def test_non_finite_numbers_and_broken_json_are_422(no_simulation, raw, field):
    r = no_simulation.post("/api/simulate", content=raw, headers={"content-type": "application/json"})
    assert_error(r, 422, field)


def test_oversized_bodies_are_422_whether_declared_or_streamed(no_simulation):
    big = b'{"max_steps": 3' + b" " * 70_000 + b"}"
    assert_error(no_simulation.post("/api/simulate", content=big, headers={"content-type": "application/json"}),
                 422, "body")

    def chunks():
        yield big[:40_000]
        yield big[40_000:]

    r = no_simulation.post("/api/simulate", content=chunks(), headers={"content-type": "application/json"})
    assert_error(r, 422, "body")


@pytest.mark.parametrize("body, field", [
    ({"severities": [0, 50]}, "preset"),
    ({"preset": "poliomyelitis"}, "severities"),
    ({"preset": "poliomyelitis", "severities": []}, "severities"),
    ({"preset": "poliomyelitis", "severities": list(range(MAX_SEVERITIES + 1))}, "severities"),
    ({"preset": "poliomyelitis", "severities": [0, MAX_SEVERITY_PCT + 1]}, "severities.1"),
    ({"preset": "poliomyelitis", "severities": [0, POLIO_MAX + 1]}, "severities"),
    ({"preset": "normal", "severities": [0, 110]}, "severities"),
    ({"preset": "poliomyelitis", "severities": [0, "50"]}, "severities.1"),
    ({"preset": "poliomyelitis", "severities": [50], "pathology": {}}, "pathology"),
    ({"preset": "poliomyelitis", "severities": [50], "gait": {"speed": 0}}, "gait.speed"),
])
def test_sweep_rejects_bad_fields(no_simulation, body, field):
    assert_error(no_simulation.post("/api/sweep", json=body), 422, field)


def test_query_and_route_errors_share_the_shape(no_simulation):
    assert_error(no_simulation.post("/api/simulate?format=xlsx", json={}), 422, "format")
    assert assert_error(no_simulation.get("/api/simulate"), 405)["error"] == "method_not_allowed"
    assert assert_error(no_simulation.get("/api/nothing"), 404)["error"] == "not_found"
    assert assert_error(no_simulation.get("/api/references/nobody"), 404, "ref_id")["error"] == "not_found"


@pytest.mark.parametrize("exc", [RuntimeError("bug"), PathogaitError("phases", "a core error escaping: a bug")])
def test_an_unexpected_exception_is_a_500_with_an_id_that_is_logged(client, monkeypatch, caplog, exc):
    async def broken(*args):
        raise exc

    monkeypatch.setattr(client.app.state.pool, "run", broken)
    monkeypatch.setattr(client.app.state.cache, "size", 0)
    with caplog.at_level("ERROR", logger="pathogait.api"):
        body = assert_error(client.post("/api/simulate", json={"max_steps": 7}), 500)
    assert body["error"] == "internal_error" and "bug" not in body["message"] and body["errors"] == []
    logged = [r for r in caplog.records if body["id"] in r.getMessage()]
    assert logged and logged[0].exc_info[1] is exc


def test_the_step_limit_agrees_with_the_simulator():
    SimulationOptions(max_steps=MAX_STEPS)
    with pytest.raises(PathogaitError):
        SimulationOptions(max_steps=MAX_STEPS + 1)
