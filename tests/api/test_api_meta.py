"""GET endpoints: health, presets, references, OpenAPI, the dashboard at / and CORS."""

from __future__ import annotations

import math

from contracts import assert_error

from pathogait import __version__
from pathogait.clinical.norms import list_norms
from pathogait.clinical.presets import PRESETS


def test_health_reports_version_and_pool(client):
    r = client.get("/api/health")
    assert r.status_code == 200
    body = r.json()
    assert body["status"] == "ok" and body["version"] == __version__
    assert body["workers"] == 2 and body["capacity"] == 2 + 16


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
