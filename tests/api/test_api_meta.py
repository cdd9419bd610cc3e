"""GET endpoints: health, meta, presets, references, OpenAPI, the dashboard at / and CORS."""

from __future__ import annotations

import dataclasses
import math

import pytest
from pydantic import ValidationError
from contracts import assert_error

from pathogait import __version__
from pathogait.analysis.request import AnalysisRequest
from pathogait.analysis.sweep import TOLERANCE_PCT
from pathogait.api.schemas.requests import MAX_CUSTOM, MAX_SEVERITIES, MAX_STEPS, SimulateIn
from pathogait.clinical.norms import HIP_OPTIONS, list_norms
from pathogait.clinical.pathology import ACTIONS, MuscleModifier
from pathogait.clinical.phases import HUMAN_TOE_OFF_PCT, RANCHO_PHASES
from pathogait.clinical.presets import PRESETS
from pathogait.control.constraints import GAIT_RANGES, GaitParameters, StepLengthReading
from pathogait.engine.options import STEPS_RANGE, SimulationOptions
from pathogait.vocabulary import JOINTS, SIDES


def test_health_reports_version_and_pool(client):
    r = client.get("/api/health")
    assert r.status_code == 200
    body = r.json()
    assert body["status"] == "ok" and body["version"] == __version__
    assert body["workers"] == 2 and body["capacity"] == 2 + 16


#: The gait fields of a request and the core's names for them.
CORE_GAIT = {"step_length": "step_length_m", "speed": "speed_m_s", "clearance": "clearance_m",
             "knee_bias": "knee_bias_rad"}


def test_meta_states_the_core_constants(client):
    meta = client.get("/api/meta").json()
    core, gait = AnalysisRequest(), GaitParameters()
    assert [f["name"] for f in meta["gait"]] == list(CORE_GAIT)
    for field in meta["gait"]:
        name = CORE_GAIT[field["name"]]
        assert (field["min"], field["max"]) == GAIT_RANGES[name] and field["default"] == getattr(gait, name)
        assert field["label"] and field["unit"] and 0 < field["step"] < field["max"] - field["min"]
    assert [r["value"] for r in meta["step_length_readings"]] == [r.value for r in StepLengthReading]
    assert meta["default_step_length_reading"] == gait.step_length_reading.value
    steps = (meta["max_steps"]["min"], meta["max_steps"]["max"], meta["max_steps"]["default"])
    assert steps == (*STEPS_RANGE, SimulationOptions().max_steps) == (1, MAX_STEPS, core.max_steps) == (1, 500, 40)
    severity = meta["severity"]
    assert severity["min"] == 0 and severity["max"] == max(p.max_severity_pct for p in PRESETS.values())
    assert severity["default"] == core.severity_pct == meta["paper_severity_pct"] == 100
    assert meta["default_preset"] == core.preset and meta["default_side"] == core.side
    assert [s["value"] for s in meta["sides"]] == list(SIDES)
    assert meta["joints"] == list(JOINTS) and meta["actions"] == list(ACTIONS)
    kinds = {k["name"]: k for k in meta["modifier_kinds"]}
    assert set(kinds) == {f.name for f in dataclasses.fields(MuscleModifier)} - {"joint", "action", "side"}
    assert (kinds["strength"]["min"], kinds["strength"]["max"]) == (0, 1)
    assert (kinds["max_torque_nm"]["min"], kinds["max_torque_nm"]["max"]) == (0, None)
    assert meta["max_custom"] == MAX_CUSTOM == len(JOINTS) * len(ACTIONS) * len(SIDES)
    assert meta["max_sweep_severities"] == MAX_SEVERITIES and meta["sweep_tolerance_pct"] == TOLERANCE_PCT
    assert [h["value"] for h in meta["hip_options"]] == list(HIP_OPTIONS) and meta["default_hip"] == core.hip
    assert meta["default_reference"] == core.reference in [r["id"] for r in list_norms()]
    assert {p["name"]: (p["start_pct"], p["end_pct"]) for p in meta["phases"]} == dict(RANCHO_PHASES)
    assert all(p["long_name"] for p in meta["phases"]) and meta["human_toe_off_pct"] == HUMAN_TOE_OFF_PCT


def _body(field: str, value) -> dict:
    """A POST /api/simulate body setting one meta field (its dotted place in the request)."""
    place = {"max_steps": ("max_steps",), "severity": ("pathology", "severity"),
             **{name: ("gait", name) for name in CORE_GAIT}}[field]
    body = value
    for key in reversed(place):
        body = {key: body}
    if place[0] == "pathology":
        body["pathology"]["preset"] = max(PRESETS, key=lambda p: PRESETS[p].max_severity_pct)
    return body


def test_meta_bounds_are_the_ones_the_api_enforces(client):
    meta = client.get("/api/meta").json()
    fields = meta["gait"] + [meta["max_steps"], meta["severity"]]
    for field in fields:
        for bound, outside in ((field["min"], -1), (field["max"], 1)):
            SimulateIn.model_validate(_body(field["name"], bound))  # the bound itself is accepted
            beyond = bound + outside * (1 if isinstance(bound, int) else 1e-9)
            with pytest.raises(ValidationError):
                SimulateIn.model_validate(_body(field["name"], beyond))
        assert SimulateIn.model_validate(_body(field["name"], field["default"]))
    custom = {"pathology": {"custom": [{"joint": "hip", "action": "flexor", "side": "left", "strength": 1.0}]
                            * meta["max_custom"]}}
    SimulateIn.model_validate(custom)
    custom["pathology"]["custom"].append(custom["pathology"]["custom"][0])
    with pytest.raises(ValidationError):
        SimulateIn.model_validate(custom)


def test_meta_is_in_the_openapi_description(client):
    schema = client.get("/openapi.json").json()
    assert "/api/meta" in schema["paths"] and "MetaOut" in schema["components"]["schemas"]
    assert "summary" in schema["components"]["schemas"]["SimulateOut"]["properties"]


def test_presets(client):
    body = client.get("/api/presets").json()
    assert [p["name"] for p in body] == list(PRESETS)
    polio = next(p for p in body if p["name"] == "poliomyelitis")
    assert polio["paper_section"] == "§4.4" and polio["affected_side"] == "one"
    assert polio["default_severity_pct"] == 100 and math.isclose(polio["max_severity_pct"], 100 / 0.84)
    assert next(p for p in body if p["name"] == "myelodysplasia")["affected_side"] == "both"


def test_references_list_matches_the_catalogue(client):
    assert client.get("/api/references").json() == list_norms()


def test_reference_curves_have_101_samples_with_units_and_provenance(client):
    body = client.get("/api/references/fukuchi2018-adults").json()
    assert body["percent"] == list(range(101)) and body["subjects"] == body["n"] > 0
    knee = body["curves"]["angle"]["knee"]
    assert knee["unit"] == "deg" and len(knee["mean"]) == len(knee["sd"]) == len(knee["n"]) == 101
    assert body["source"] and body["licence"]


def test_reference_options_and_unknown_ids(client):
    thigh = client.get("/api/references/fukuchi2018-adults", params={"hip": "thigh_inclination", "side": "right"})
    assert thigh.status_code == 200 and thigh.json()["hip"] == "thigh_inclination" and thigh.json()["side"] == "right"
    assert_error(client.get("/api/references/nope"), 404, "ref_id")
    child = next(r["id"] for r in list_norms() if r["group"] == "children")
    assert_error(client.get(f"/api/references/{child}", params={"side": "right"}), 422, "side")
    assert_error(client.get(f"/api/references/{child}", params={"hip": "thigh_inclination"}), 422, "hip")
    assert_error(client.get("/api/references/fukuchi2018-adults", params={"hip": "pelvis"}), 422, "hip")


def test_openapi_describes_fields_with_units(client):
    schema = client.get("/openapi.json").json()
    assert {"/api/health", "/api/presets", "/api/references", "/api/references/{ref_id}", "/api/simulate",
            "/api/sweep"} <= set(schema["paths"])
    speed = schema["components"]["schemas"]["GaitIn"]["properties"]["speed"]
    assert speed["unit"] == "m/s" and speed["minimum"] == 0.2 and speed["maximum"] == 3.0 and speed["description"]
    assert client.get("/docs").status_code == 200


def test_missing_dashboard_is_a_page_saying_so(client):
    r = client.get("/")
    assert r.status_code == 200 and "not installed" in r.text and "PATHOGAIT_FRONTEND_DIR" in r.text


def test_dashboard_is_served_from_the_frontend_folder(make_client, tmp_path):
    (tmp_path / "js").mkdir()
    (tmp_path / "index.html").write_text("<!doctype html><title>dash</title>")
    (tmp_path / "js" / "app.js").write_text("export const x = 1;")
    with make_client(frontend_dir=tmp_path) as c:
        assert "<title>dash</title>" in c.get("/").text
        assert c.get("/js/app.js").headers["content-type"].startswith("text/javascript")
        assert c.get("/api/health").status_code == 200
        missing = c.get("/nothing.js")
        assert missing.status_code == 404 and missing.json()["error"] == "not_found"


def test_cors_is_off_by_default_and_configurable(client, make_client):
    origin = {"Origin": "http://lab.example"}
    assert "access-control-allow-origin" not in client.get("/api/health", headers=origin).headers
    with make_client(cors_origins=["http://lab.example"]) as c:
        r = c.get("/api/health", headers=origin)
        assert r.headers["access-control-allow-origin"] == "http://lab.example"
        other = c.get("/api/health", headers={"Origin": "http://elsewhere.example"})
        assert "access-control-allow-origin" not in other.headers
