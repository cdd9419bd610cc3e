"""The ``model`` field (contact model and controller) on /api/simulate and /api/sweep: defaults, echo, cache, 422s."""

from __future__ import annotations

import pytest

from pathogait.analysis.request import AnalysisRequest
from pathogait.api.schemas.requests import SimulateIn
from pathogait.control.sliding_mode import GAIN_RANGES, ControllerGains
from pathogait.engine.results import WALKING_STATUSES
from test_api_errors import assert_error, no_simulation  # noqa: F401 (fixture)

PRESETS_AT_100 = ("normal", "myelodysplasia", "poliomyelitis", "poliomyelitis_hyperextension")
#: The assumptions before the default of docs/assumptions.md.
BEFORE = {"contact": "unilateral", "controller": {"lam": [10.0, 10.0, 10.0, 10.0]}}


@pytest.fixture(scope="module")
def own(make_client):
    """A client of its own, so that these real results do not answer other modules' requests from the cache."""
    with make_client(workers=2, cache_size=64) as c:
        yield c


@pytest.mark.parametrize("preset", PRESETS_AT_100)
def test_without_a_model_field_every_preset_walks_at_100_with_a_cycle_and_a_contact_block(own, preset):
    r = own.post("/api/simulate", json={"pathology": {"preset": preset, "severity": 100}})
    assert r.status_code == 200
    body = r.json()
    assert body["status"] == "walking-converged", body["message"]
    assert body["cycle"]["percent"] == list(range(101)) and len(body["cycle"]["knee_flexion_deg"]) == 101
    assert body["contact"]["model"] == "pinned" and isinstance(body["contact"]["violated"], bool)
    assert body["input"]["model"] == AnalysisRequest().canonical()["model"]


def test_unilateral_contact_with_the_gains_before_gives_the_results_before(own):
    """The hyperextension preset lost ground contact in step 1 before the default changed; it still does."""
    r = own.post("/api/simulate", json={"pathology": {"preset": "poliomyelitis_hyperextension"}, "model": BEFORE,
                                           "max_steps": 20})
    body = r.json()
    assert r.status_code == 200 and body["status"] == "failed" and body["failure"]["cause"] == "flight"
    assert body["failure"]["step"] == 1 and body["contact"]["model"] == "unilateral" and body["contact"]["violated"]
    assert body["input"]["model"]["controller"]["lam"] == [10.0] * 4


def test_unilateral_contact_alone_stops_the_polio_walk_that_pinned_lets_go_on(own):
    body = {"pathology": {"preset": "poliomyelitis"}, "max_steps": 20}
    pinned = own.post("/api/simulate", json=body).json()
    unilateral = own.post("/api/simulate", json={**body, "model": {"contact": "unilateral"}}).json()
    assert pinned["status"] in WALKING_STATUSES and pinned["contact"]["violated"]
    assert unilateral["status"] == "failed" and unilateral["failure"]["cause"] == "flight"
    assert unilateral["failure"]["step"] == pinned["contact"]["first_violation"]["step"]


def test_the_model_is_echoed_complete_and_is_part_of_the_cache_key(own):
    first = own.post("/api/simulate", json={"max_steps": 3, "model": {"controller": {"k": 21.0}}})
    assert first.status_code == 200 and first.headers["x-pathogait-cache"] == "miss"
    model = first.json()["input"]["model"]
    expected = AnalysisRequest(gains=ControllerGains(k=21.0)).canonical()["model"]
    assert model == expected and set(model["controller"]) == set(GAIN_RANGES) | {"law"}
    spelled_out = own.post("/api/simulate", json={"max_steps": 3, "model": expected})
    assert spelled_out.headers["x-pathogait-cache"] == "hit" and spelled_out.content == first.content
    other = own.post("/api/simulate", json={"max_steps": 3, "model": {"controller": {"k": 22.0}}})
    assert other.headers["x-pathogait-cache"] == "miss"


def test_the_sweep_takes_the_model_and_echoes_it(own):
    r = own.post("/api/sweep", json={"preset": "myelodysplasia", "severities": [100], "max_steps": 2,
                                        "gait": {"clearance": 0.5}, "model": BEFORE})
    assert r.status_code == 200
    assert r.json()["input"]["model"]["contact"] == "unilateral"
    assert r.json()["input"]["model"]["controller"]["lam"] == [10.0] * 4


def test_the_schema_gives_every_gain_its_range_and_unit_from_the_core():
    props = SimulateIn.model_json_schema()["$defs"]["ControllerIn"]["properties"]
    for name, (lo, hi) in GAIN_RANGES.items():
        schema = props[name]["items"] if props[name]["type"] == "array" else props[name]
        assert (schema["minimum"], schema["maximum"]) == (lo, hi) and props[name]["unit"]


@pytest.mark.parametrize("model, field", [
    ({"contact": "sticky"}, "model.contact"),
    ({"contact": 1}, "model.contact"),
    ({"controller": {"law": "bang_bang"}}, "model.controller.law"),
    ({"controller": {"alpha": [10, 10, 10, 10]}}, "model.controller.alpha"),
    ({"controller": {"alpha": [10, 10, 10, 10, 0]}}, "model.controller.alpha.4"),
    ({"controller": {"lam": [30, 30, 30]}}, "model.controller.lam"),
    ({"controller": {"lam": [30, 30, 30, 1000]}}, "model.controller.lam.3"),
    ({"controller": {"lam": 30}}, "model.controller.lam"),
    ({"controller": {"k": 0}}, "model.controller.k"),
    ({"controller": {"k": "20"}}, "model.controller.k"),
    ({"controller": {"boundary": 100}}, "model.controller.boundary"),
    ({"controller": {"kd": -1}}, "model.controller.kd"),
    ({"controller": {"gain": 1}}, "model.controller.gain"),
    ({"friction": 0.5}, "model.friction"),
])
def test_a_bad_model_value_is_a_422_naming_it(no_simulation, model, field):  # noqa: F811
    assert_error(no_simulation.post("/api/simulate", json={"model": model}), 422, field)
    assert_error(no_simulation.post("/api/sweep", json={"preset": "poliomyelitis", "severities": [50],
                                                        "model": model}), 422, field)
