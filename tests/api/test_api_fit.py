"""A measured gait through the API: POST /api/score, POST /api/fit (422 naming the field, the search on the
workers), and the stored adults' cycles as example files (GET /api/references/{id}/subjects/{subject}.csv)."""

from __future__ import annotations

import csv
import io
import json

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from pathogait.clinical.measured import ANGLE_COLUMNS, measured_cycle, score_measured, subject_columns
from pathogait.clinical.norms import load_norms
from pathogait.clinical.presets import PRESETS

SUBJECT_CSV = "/api/references/fukuchi2018-adults/subjects/WBDS07.csv"


def _columns(text: str) -> dict[str, list[float]]:
    rows = list(csv.DictReader(io.StringIO(text)))
    return {name: [float(row[name]) for row in rows] for name in rows[0]}


@pytest.fixture(scope="module")
def curves(client):
    r = client.get(SUBJECT_CSV)
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/csv")
    assert "WBDS07" in r.headers["content-disposition"]
    return _columns(r.text)


def test_the_example_file_is_the_stored_subject(curves):
    adults = load_norms("fukuchi2018-adults")
    assert curves == subject_columns(adults, "WBDS07")
    assert list(curves) == ["percent", *ANGLE_COLUMNS, "hip_moment_nm_kg", "knee_moment_nm_kg", "ankle_moment_nm_kg"]


@pytest.mark.parametrize("path, field", [
    ("/api/references/nope/subjects/WBDS07.csv", "ref_id"),
    ("/api/references/fukuchi2018-adults/subjects/WBDS99.csv", "subject"),
    ("/api/references/schwartz2008-children-free/subjects/WBDS07.csv", "subject"),
])
def test_an_unknown_reference_or_subject_is_404_naming_it(client, path, field):
    r = client.get(path)
    assert r.status_code == 404 and r.json()["errors"][0]["field"] == field


def test_score_is_the_cores_score(client, curves):
    r = client.post("/api/score", json={"curves": curves})
    assert r.status_code == 200
    body = r.json()
    assert body == score_measured(measured_cycle(curves), load_norms("fukuchi2018-adults"))
    assert 0 <= body["percentile"]["percentile"] <= 100 and body["percentile"]["n_normal"] == 42
    children = client.post("/api/score", json={"curves": curves, "reference": "schwartz2008-children-free"}).json()
    assert children["percentile"] is None and children["reference"]["sagittal_gps"] > 0


def _with(curves, column, index, value):
    values = list(curves[column])
    values[index] = value
    return {**curves, column: values}


@pytest.mark.parametrize("route", ["/api/score", "/api/fit"])
@pytest.mark.parametrize("change, field, words", [
    (lambda c: {**c, "knee_flexion_deg": c["knee_flexion_deg"][:50]}, "curves.knee_flexion_deg", "50 rows"),
    (lambda c: _with(c, "ankle_dorsiflexion_deg", 30, None), "curves.ankle_dorsiflexion_deg", "row 31"),
    (lambda c: _with(c, "percent", 5, 3.0), "curves.percent", "row 6"),
    (lambda c: _with(c, "hip_flexion_deg", 70, 121.0), "curves.hip_flexion_deg", "beyond ±120"),
    (lambda c: {k: v for k, v in c.items() if k != "hip_flexion_deg"}, "curves.hip_flexion_deg", "required"),
    (lambda c: {**c, "pelvis": c["percent"]}, "curves.pelvis", "not permitted"),
    (lambda c: _with(c, "knee_flexion_deg", 0, "12"), "curves.knee_flexion_deg.0", ""),
])
def test_a_bad_cycle_is_422_naming_the_column(client, curves, route, change, field, words):
    r = client.post(route, json={"curves": change(curves)})
    assert r.status_code == 422, r.text
    error = r.json()["errors"][0]
    assert error["field"] == field and words in error["message"], error


@pytest.mark.parametrize("route, body, field", [
    ("/api/fit", {}, "curves"),
    ("/api/fit", {"side": "middle"}, "side"),
    ("/api/score", {"reference": "nope"}, "reference"),
    ("/api/score", {"hip": "pelvis"}, "hip"),
])
def test_other_bad_fields_are_named(client, curves, route, body, field):
    payload = {"curves": curves, **body} if body != {} else {}
    r = client.post(route, json=payload)
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == field, r.text


def test_fit_of_a_real_adult_reports_every_preset(make_client, curves):
    angles = {k: curves[k] for k in ("percent", *ANGLE_COLUMNS)}
    with make_client(workers=2, cache_size=256) as c:  # its own cache: the shared client's stays as it was
        r = c.post("/api/fit", json={"curves": angles})
        health = c.get("/api/health").json()
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["complete"] and {row["preset"] for row in body["ranking"]} == set(PRESETS)
    assert all(row["distance_deg"] > 0 for row in body["ranking"])
    assert [row["rank"] for row in body["ranking"]] == list(range(1, len(PRESETS) + 1))
    assert body["tie_deg"] > 0 and body["note"]
    evaluated = sum(row["evaluated"] for row in body["ranking"])
    assert health["admitted"] == 0 and health["cache_entries"] == evaluated  # every analysis went through the cache


def test_a_fit_past_its_time_limit_answers_and_says_so(make_client, curves):
    with make_client(workers=1, sim_timeout_s=0.01) as c:
        r = c.post("/api/fit", json={"curves": curves})
    assert r.status_code == 200, r.text
    body = r.json()
    assert not body["complete"] and "time limit" in body["note"]
    assert all(row["distance_deg"] is None for row in body["ranking"])


def test_openapi_describes_the_measured_columns(client):
    schema = client.get("/openapi.json").json()
    assert {"/api/score", "/api/fit", "/api/references/{ref_id}/subjects/{subject}.csv"} <= set(schema["paths"])
    columns = schema["components"]["schemas"]["CurvesIn"]["properties"]
    assert columns["knee_flexion_deg"]["unit"] == "deg" and columns["hip_moment_nm_kg"]["unit"] == "N m/kg"
    assert set(schema["components"]["schemas"]["CurvesIn"]["required"]) == {"percent", *ANGLE_COLUMNS}


cells = st.one_of(st.none(), st.floats(allow_nan=True, allow_infinity=True), st.integers(-500, 500),
                  st.text(max_size=4), st.booleans())


@given(columns=st.dictionaries(st.sampled_from(["percent", *ANGLE_COLUMNS, "knee_moment_nm_kg", "other"]),
                               st.one_of(st.lists(cells, max_size=110), cells), max_size=6),
       keep=st.booleans())
@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
def test_score_never_fails_on_any_columns(client, curves, columns, keep):
    body = {"curves": {**(curves if keep else {}), **columns}}
    r = client.post("/api/score", content=json.dumps(body), headers={"Content-Type": "application/json"})
    assert r.status_code in (200, 422), r.text
    if r.status_code == 422:
        assert all(e["field"].startswith("curves") for e in r.json()["errors"]), r.text
