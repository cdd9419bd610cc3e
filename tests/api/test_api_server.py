"""`pathogait serve` under uvicorn on a free loopback port, spoken to over real HTTP."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time

import httpx
import pytest

from contracts import assert_error


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    port = _free_port()
    env = {**os.environ, "PATHOGAIT_FRONTEND_DIR": str(tmp_path_factory.mktemp("no-frontend"))}
    process = subprocess.Popen([sys.executable, "-m", "pathogait.cli", "serve", "--host", "127.0.0.1", "--port",
                                str(port), "--workers", "1"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               text=True, env=env)
    try:
        banner = process.stdout.readline()
        url = f"http://127.0.0.1:{port}"
        for _ in range(300):
            try:
                if httpx.get(url + "/api/health", timeout=1).status_code == 200:
                    break
            except httpx.TransportError:
                time.sleep(0.1)
        yield url, banner
    finally:
        process.send_signal(signal.SIGINT)
        try:
            process.wait(timeout=20)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()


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
