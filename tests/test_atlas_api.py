"""POST /api/atlas and GET/DELETE /api/atlas/{id}: validation, progress, the shared cache, cancel, time limit,
the queue place."""

from __future__ import annotations

import asyncio
import json
import time

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from pathogait.analysis.atlas import AXES, axis_range, cell_summary
from pathogait.api.lean import answer
from pathogait.api.schemas.requests import AtlasIn
from pathogait.api.services import worker as jobs
from pathogait.api.services.atlas_jobs import AtlasJobs
from pathogait.clinical.presets import PRESETS

#: Poliomyelitis at 0 % walks and at 100 % fails (README): a boundary in between.
BODY = {"preset": "poliomyelitis", "max_steps": 3, "x": {"name": "severity", "lo": 0, "hi": 100, "n": 2},
        "y": {"name": "speed", "lo": 1.2, "hi": 1.6, "n": 2}}


def finish(client, job: dict, timeout_s: float = 300) -> dict:
    """Poll until the job has ended; the cells are gathered with ``since`` as a client would."""
    cells, deadline = list(job["cells"]), time.monotonic() + timeout_s
    while job["state"] == "running":
        assert time.monotonic() < deadline, job
        time.sleep(0.1)
        job = client.get(f"/api/atlas/{job['id']}", params={"since": len(cells)}).json()
        assert job["since"] == len(cells)
        cells += job["cells"]
    return {**job, "cells": cells}


def test_an_atlas_runs_through_the_simulate_cache(make_client):
    with make_client(workers=2, cache_size=64) as c:
        r = c.post("/api/atlas", json=BODY)
        assert r.status_code == 202 and r.json()["total"] == 4
        job = finish(c, r.json())
        assert job["state"] == "done" and job["done"] == 4 == len(job["cells"])
        assert job["x"]["values"] == [0, 100] and job["y"]["unit"] == "m/s"
        by_cell = {(cell["severity"], cell["speed"]): cell for cell in job["cells"]}
        hits = c.app.state.cache.hits
        for (severity, speed), cell in by_cell.items():
            one = c.post("/api/simulate", params={"detail": "full"},  # the analysis as the atlas read it
                         json={"pathology": {"preset": "poliomyelitis", "severity": severity},
                               "gait": {"speed": speed}, "max_steps": 3})
            assert one.headers["x-pathogait-cache"] == "hit"  # the cell opened in the main view is cached
            expected = cell_summary(one.json())
            assert cell["status"] == expected["status"] and cell["sagittal_gps_deg"] == expected["sagittal_gps_deg"]
            assert cell["min_normal_force_n"] == expected["min_normal_force_n"]
        assert c.app.state.cache.hits == hits + 4
        assert [by_cell[(s, 1.2)]["walking"] for s in (0, 100)] == [True, False]
        assert job["boundary"] and all(seg["x0"] == seg["x1"] == 50 for seg in job["boundary"])
        again = c.post("/api/atlas", json=BODY)  # an identical atlas is the kept job
        assert again.status_code == 200 and again.json()["id"] == job["id"] and again.json()["state"] == "done"


@pytest.mark.parametrize("change, field", [
    ({"x": {"name": "severity", "lo": 0, "hi": 150, "n": 3}}, "x"),  # beyond the preset's maximum
    ({"y": {"name": "speed", "lo": 0.1, "hi": 1, "n": 3}}, "y"),  # below GAIT_RANGES
    ({"y": {"name": "k", "lo": 1, "hi": 1500, "n": 3}}, "y"),  # beyond GAIN_RANGES
    ({"y": {"name": "severity", "lo": 0, "hi": 50, "n": 3}}, "y"),  # the same parameter twice
    ({"y": {"name": "speed", "lo": 1, "hi": 2, "n": 22}}, "y.n"),  # more than 21 values
    ({"y": {"name": "speed", "lo": 2, "hi": 1, "n": 3}}, "y"),
    ({"y": {"name": "height", "lo": 0, "hi": 1, "n": 3}}, "y.name"),
    ({"severity": 150}, "severity"),
    ({"reference": "nobody"}, "reference"),
])
def test_invalid_atlases_are_422_naming_the_field(client, change, field):
    r = client.post("/api/atlas", json={**BODY, **change})
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == field, r.json()


def test_an_unknown_job_is_404(client):
    for r in (client.get("/api/atlas/nope"), client.delete("/api/atlas/nope")):
        assert r.status_code == 404 and r.json()["errors"][0]["field"] == "job_id"


def test_the_axes_and_their_ranges(client):
    axes = client.get("/api/atlas/axes", params={"preset": "myelodysplasia"}).json()
    assert [(a["name"], a["lo"], a["hi"]) for a in axes] == [
        (a["name"], *axis_range(a["name"], "myelodysplasia")) for a in axes]
    assert client.get("/api/atlas/axes", params={"preset": "nobody"}).status_code == 422


def _slow_walk(seconds: float):
    """A pool call answering a walking cell after ``seconds``."""
    async def run(func, request, data_dir):
        assert func is jobs.simulate_answer
        await asyncio.sleep(seconds)
        return answer({"input": request.canonical(), "severity_pct": request.severity_pct,
                            "status": "walking-converged", "message": "", "effort": None, "comparison": None,
                            "spatiotemporal": None, "failure": None, "steps": []})
    return run


def test_cancel_keeps_the_cells_so_far_and_frees_the_queue_place(make_client, monkeypatch):
    with make_client(workers=1, cache_size=0) as c:
        monkeypatch.setattr(c.app.state.pool, "run", _slow_walk(0.2))
        job = c.post("/api/atlas", json={**BODY, "x": {"name": "severity", "lo": 0, "hi": 100, "n": 10}}).json()
        assert c.app.state.pool.admitted == 1  # one queue place for the whole atlas
        time.sleep(0.7)
        out = c.delete(f"/api/atlas/{job['id']}").json()
        assert out["state"] == "cancelled" and 0 < out["done"] < out["total"] == 20 and out["boundary"] == []
        assert c.app.state.pool.admitted == 0
        assert c.get(f"/api/atlas/{job['id']}").json()["done"] == out["done"]


def test_the_overall_time_limit_stops_an_atlas_with_its_cells(make_client, monkeypatch):
    with make_client(workers=1, cache_size=0) as c:
        c.app.state.atlas_jobs = AtlasJobs(time_limit_s=0.5)
        monkeypatch.setattr(c.app.state.pool, "run", _slow_walk(0.2))
        job = finish(c, c.post("/api/atlas", json=BODY | {"max_steps": 4}).json())
        assert job["state"] == "timeout" and 0 < job["done"] < 4 and "0.5 s limit" in job["message"]
        assert c.app.state.pool.admitted == 0


def test_a_full_queue_is_503(make_client, monkeypatch):
    with make_client(workers=1, queue_size=0, cache_size=0) as c:
        monkeypatch.setattr(c.app.state.pool, "run", _slow_walk(0.5))
        first = c.post("/api/atlas", json=BODY)
        second = c.post("/api/atlas", json={**BODY, "max_steps": 5})
        assert first.status_code == 202 and second.status_code == 503 and "retry-after" in second.headers
        c.delete(f"/api/atlas/{first.json()['id']}")


numbers = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-5, 600), st.text(max_size=4),
                    st.none())
axis = st.one_of(st.fixed_dictionaries({"name": st.sampled_from([*AXES, "height"]), "lo": numbers, "hi": numbers,
                                        "n": st.one_of(st.integers(-1, 30), numbers)}), numbers)
atlas_bodies = st.fixed_dictionaries({"preset": st.sampled_from([*PRESETS, "nobody"])}, optional={
    "x": axis, "y": axis, "severity": numbers, "side": st.sampled_from(["right", "left", "up"]),
    "max_steps": numbers, "gait": st.fixed_dictionaries({}, optional={"speed": numbers, "knee_bias": numbers})})


@pytest.fixture(scope="module")
def stubbed(make_client):
    """An app whose pool answers a fall at once, without a cache (every request is validated)."""
    with make_client(cache_size=0) as c:
        async def run(func, request, data_dir):
            return answer({"input": request.canonical(), "severity_pct": request.severity_pct, "status": "fell",
                                "message": "", "effort": None, "comparison": None, "spatiotemporal": None,
                                "failure": None, "steps": []})
        c.app.state.pool.run = run
        yield c


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(body=atlas_bodies)
def test_any_atlas_body_is_accepted_by_the_schema_or_422_naming_one_of_its_fields(stubbed, body):
    r = stubbed.post("/api/atlas", content=json.dumps(body, allow_nan=True), headers={"content-type": "application/json"})
    assert r.status_code in (200, 202, 422), r.text
    if r.status_code == 422:
        field = r.json()["errors"][0]["field"]
        required = {name for name, f in AtlasIn.model_fields.items() if f.is_required()}
        assert field.split(".")[0] in set(body) | required, (field, body)  # present, or missing and required
    else:
        AtlasIn.model_validate_json(json.dumps(body))
        finish(stubbed, r.json())
