"""`pathogait serve` under uvicorn on a free loopback port, spoken to over real HTTP."""

from __future__ import annotations

import httpx
import pytest

from contracts import assert_error
from live import live_server


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    with live_server(tmp_path_factory.mktemp("no-frontend")) as running:
        yield running


def test_serve_prints_its_url(server):
    url, banner = server
    assert url + "/" in banner and "1 simulation workers" in banner


def test_health_simulation_and_errors_over_http(server):
    url, _ = server
    assert httpx.get(url + "/api/health").json()["workers"] == 1
    body = {"gait": {"clearance": 0.5}, "max_steps": 2}  # stops at once
    r = httpx.post(url + "/api/simulate", json=body, timeout=60)
    assert r.status_code == 200 and r.json()["status"] in ("fell", "failed") and r.headers["x-pathogait-cache"] == "miss"
    assert httpx.post(url + "/api/simulate", json=body, timeout=60).headers["x-pathogait-cache"] == "hit"
    assert_error(httpx.post(url + "/api/simulate", json={"gait": {"speed": -1}}), 422, "gait.speed")
    assert "not installed" in httpx.get(url + "/").text
