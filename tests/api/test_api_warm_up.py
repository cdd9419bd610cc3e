"""create_app(warm_up=True), as pathogait serve runs it: /api/health says "warming" and simulations wait until
every worker has built (or loaded) the compiled kernels; a failed warm-up leaves the server serving."""

from __future__ import annotations

import asyncio
import threading
import time
import warnings

import pytest

from pathogait.analysis.sweep import summarise
from pathogait.api.app import create_app
from pathogait.api.lean import answer
from pathogait.api.services import worker as jobs
from pathogait.api.services.pool import WorkerPool
from pathogait.api.settings import Settings

with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    from fastapi.testclient import TestClient


class GatedPool:
    """WorkerPool.run stand-in: warm-ups wait for ``gate`` (or fail if ``fail``), analyses answer at once."""

    def __init__(self, fail: bool = False):
        self.gate, self.fail, self.calls = threading.Event(), fail, []

    async def run(self, pool, func, *args, timeout_s=None):
        self.calls.append(func.__name__)
        if func is jobs.warm_up:
            assert timeout_s > pool.timeout_s
            while not self.gate.is_set():
                await asyncio.sleep(0.01)
            if self.fail:
                raise RuntimeError("no compiler")
            return None
        out = {"status": "fell", "message": "stand-in", "input": args[0].canonical(), "cycle": None,
               "severity_pct": args[0].severity_pct, "effort": None, "comparison": None, "spatiotemporal": None}
        return answer({**out, "summary": summarise(out)})  # a fall, with its sweep summary as the worker adds it


@pytest.fixture
def gated(monkeypatch, tmp_path):
    def make(fail: bool = False):
        stand_in = GatedPool(fail)
        monkeypatch.setattr(WorkerPool, "run", lambda pool, func, *args, **kw: stand_in.run(pool, func, *args, **kw))
        app = create_app(Settings(workers=3, frontend_dir=tmp_path), warm_up=True)
        return stand_in, TestClient(app, raise_server_exceptions=False)
    return make


def _post_in_thread(client, out: list, path: str = "/api/simulate", body: dict | None = None):
    body = {"max_steps": 2} if body is None else body
    thread = threading.Thread(target=lambda: out.append(client.post(path, json=body)))
    thread.start()
    return thread


def test_simulations_wait_for_the_warm_up_of_every_worker(gated):
    pool, client = gated()
    with client:
        assert client.get("/api/health").json()["status"] == "warming"
        answers: list = []
        thread = _post_in_thread(client, answers)
        time.sleep(0.5)
        assert answers == [] and pool.calls == ["warm_up"]  # the request waits; only one worker builds first
        invalid = client.post("/api/sweep", json={"preset": "normal", "severities": [200]})
        assert invalid.status_code == 422 and answers == []  # an input error does not wait
        pool.gate.set()
        thread.join(30)
        assert answers[0].status_code == 200 and answers[0].json()["message"] == "stand-in"
        assert pool.calls == ["warm_up"] * 3 + ["simulate_answer"]
        assert client.get("/api/health").json()["status"] == "ok"


def test_a_failed_warm_up_is_logged_and_the_server_serves(gated, caplog):
    pool, client = gated(fail=True)
    pool.gate.set()
    with client:
        r = client.post("/api/simulate", json={"max_steps": 2})
        assert r.status_code == 200 and client.get("/api/health").json()["status"] == "ok"
    assert "warming up the simulator failed" in caplog.text


def test_without_warm_up_nothing_is_built_at_start(monkeypatch, tmp_path):
    stand_in = GatedPool()
    monkeypatch.setattr(WorkerPool, "run", lambda pool, func, *args, **kw: stand_in.run(pool, func, *args, **kw))
    with TestClient(create_app(Settings(workers=1, frontend_dir=tmp_path))) as client:
        assert client.get("/api/health").json()["status"] == "ok" and stand_in.calls == []


#: A valid body of each route that simulates besides /api/simulate (a fit: flat angles, 101 rows).
SIMULATING = {
    "/api/sweep": {"preset": "poliomyelitis", "severities": [50], "max_steps": 2},
    "/api/atlas": {"preset": "poliomyelitis", "max_steps": 2, "x": {"name": "severity", "lo": 0, "hi": 100, "n": 2},
                   "y": {"name": "speed", "lo": 1.2, "hi": 1.6, "n": 2}},
    "/api/fit": {"curves": {"percent": list(range(101)), "hip_flexion_deg": [0.0] * 101,
                            "knee_flexion_deg": [0.0] * 101, "ankle_dorsiflexion_deg": [0.0] * 101}},
}


@pytest.mark.parametrize("path", list(SIMULATING))
def test_every_simulating_route_waits_for_the_warm_up(gated, path):
    pool, client = gated()
    with client:
        answers: list = []
        thread = _post_in_thread(client, answers, path, SIMULATING[path])
        time.sleep(0.5)
        assert answers == [] and pool.calls == ["warm_up"]  # a fit's budget, an atlas' time limit not yet started
        pool.gate.set()
        thread.join(30)
        assert answers and answers[0].status_code in (200, 202), answers[0].text if answers else "no answer"
