"""POST /api/simulate with real simulations: the full analysis, falls, CSV, cache, canonical input."""

from __future__ import annotations

import csv
import io

import pytest

from pathogait.analysis.request import AnalysisRequest
from pathogait.analysis.sweep import summarise
from pathogait.api.lean import answer
from pathogait.api.schemas.simulate import SimulateOut
from pathogait.clinical.cycle import ANGLES, MOMENTS

#: Cannot walk (a 0.5 m swing-tip parabola): it stops at the first step within milliseconds, a real simulation
#: that costs almost nothing.
FAILS = {"gait": {"clearance": 0.5}}
#: Three steps of the normal gait: the shortest walk with a gait cycle (a few seconds now).
WALKS = {"max_steps": 3}


@pytest.fixture(scope="module")
def walk(client):
    r = client.post("/api/simulate", json=WALKS)
    assert r.status_code == 200
    return r


def test_walk_returns_the_full_analysis(walk):
    SimulateOut.model_validate_json(walk.content)
    body = walk.json()
    assert body["status"] == "walking-not-converged" and len(body["steps"]) == 3
    assert body["cycle"]["percent"] == list(range(101))
    assert set(body["cycle"]["legs"]) == {"right", "left"}
    for key in ANGLES + MOMENTS:
        assert len(body["cycle"]["legs"]["left"][key]) == 101
    assert body["spatiotemporal"]["step_time_s"] > 0 and body["phases"]["model"]
    assert body["comparison"]["reference"]["sagittal_gps"] > 0 and body["comparison"]["model_normal"] is not None
    assert set(body["effort"]) == {"right", "left"}


def test_the_answer_carries_the_sweep_summary_of_itself(walk, client):
    body = walk.json()
    summary = body.pop("summary")
    assert summary == summarise(body) and summary["walking"] and summary["severity_pct"] == 100
    assert summary["sagittal_gps_deg"] == body["comparison"]["reference"]["sagittal_gps"]
    fails = client.post("/api/simulate", json=FAILS).json()
    assert fails["summary"]["status"] == fails["status"] and not fails["summary"]["walking"]
    assert fails["summary"]["effort_abs_impulse_nms"] is None


def test_the_input_is_echoed_in_canonical_form(walk):
    expected = AnalysisRequest(max_steps=3).canonical()
    assert walk.json()["input"] == expected


def test_identical_requests_hit_the_cache_with_identical_bodies(client, walk):
    # the same canonical request spelled differently: defaults given explicitly, fields reordered
    again = client.post("/api/simulate", json={"pathology": {"side": "right", "preset": "normal"},
                                                "max_steps": 3, "gait": {"speed": 1.4}})
    assert walk.headers["x-pathogait-cache"] == "miss" and again.headers["x-pathogait-cache"] == "hit"
    assert again.content == walk.content


def test_csv_export_has_one_row_per_percent_and_a_column_per_leg_and_curve(client, walk):
    r = client.post("/api/simulate", params={"format": "csv"}, json=WALKS)
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/csv")
    assert r.headers["x-pathogait-status"] == "walking-not-converged" and r.headers["x-pathogait-cache"] == "hit"
    rows = list(csv.DictReader(io.StringIO(r.text)))
    assert len(rows) == 101 and float(rows[50]["percent"]) == 50
    legs = walk.json()["cycle"]["legs"]
    assert float(rows[10]["left_knee_flexion_deg"]) == pytest.approx(legs["left"]["knee_flexion_deg"][10])
    assert {f"normal_right_{key}" for key in ANGLES + MOMENTS} <= set(rows[0])


def test_a_gait_that_cannot_walk_is_a_200_with_its_status_and_what_was_simulated(client):
    r = client.post("/api/simulate", json=FAILS)
    assert r.status_code == 200
    SimulateOut.model_validate_json(r.content)
    body = r.json()
    assert body["status"] in ("fell", "failed") and body["message"].startswith(f"{body['status']} at step 1")
    assert body["failure"]["step"] == 1 and body["cycle"] is None and body["cycle_note"]
    assert body["input"]["gait"]["clearance_m"] == 0.5 and body["steps"] == []
    csv_text = client.post("/api/simulate?format=csv", json=FAILS).text
    assert csv_text == "percent\n"


@pytest.fixture
def requests_seen(client, monkeypatch):
    """The core requests that reach the pool (which answers without simulating; no cache)."""
    seen = []

    async def fake_run(func, request, data_dir):
        seen.append(request)
        return answer({"status": "fell"})

    monkeypatch.setattr(client.app.state.pool, "run", fake_run)
    monkeypatch.setattr(client.app.state.cache, "size", 0)
    return seen


def test_an_empty_body_is_the_normal_gait_request(client, requests_seen):
    """No body, and {}, make the default AnalysisRequest (checked without simulating 40 steps)."""
    assert client.post("/api/simulate").status_code == 200
    assert client.post("/api/simulate", json={}).status_code == 200
    assert requests_seen == [AnalysisRequest(), AnalysisRequest()]


def test_custom_modifiers_and_hip_reach_the_core(client, requests_seen):
    body = {"pathology": {"preset": "poliomyelitis", "severity": 50, "side": "left",
                          "custom": [{"joint": "ankle", "action": "flexor", "side": "right", "strength": 0.5},
                                     {"joint": "hip", "action": "extensor", "side": "left", "max_torque_nm": 30}]},
            "hip": "thigh_inclination", "max_steps": 12,
            "gait": {"step_length": 0.7, "step_length_reading": "printed"}}
    assert client.post("/api/simulate", json=body).status_code == 200
    request = requests_seen[0]
    assert (request.preset, request.severity_pct, request.side, request.hip) == ("poliomyelitis", 50, "left",
                                                                                 "thigh_inclination")
    assert [(m.joint, m.strength, m.max_torque_nm) for m in request.custom] == [("ankle", 0.5, None),
                                                                                ("hip", 1.0, 30)]
    assert request.gait.step_length_m == 0.7 and request.gait.step_length_reading.value == "printed"


def test_a_walk_whose_model_mid_swing_is_empty_answers_200_with_null_deviations(client):
    """Issue 16: the tibia passes vertical before the feet are adjacent, so the model's MSw is empty."""
    r = client.post("/api/simulate", json={"gait": {"step_length": 0.8, "speed": 0.8, "clearance": 0.02,
                                                    "knee_bias": -0.1}, "max_steps": 6})
    assert r.status_code == 200
    out = SimulateOut.model_validate_json(r.content)
    msw = next(p for p in out.phases.model if p.name == "MSw")
    assert msw.start_pct == msw.end_pct
    assert out.comparison.model_normal.joints["knee"].phases["MSw"].mean_deviation is None
    assert out.effort["right"]["knee"].MSw.abs_impulse_nms is None
    assert out.effort["right"]["knee"].TSw.abs_impulse_nms > 0  # the swing's end still has its effort


def test_a_polio_preset_whose_normal_gait_completes_no_step_is_a_200_saying_so(client):
    r = client.post("/api/simulate", json={"gait": {"clearance": 0.5}, "pathology": {"preset": "poliomyelitis"}})
    assert r.status_code == 200
    out = SimulateOut.model_validate_json(r.content)
    assert out.status == out.normal.status == "failed" and out.pathology is None and out.cycle is None
    assert out.message == out.pathology_note and "normal gait" in out.pathology_note
