"""Behaviour under load, with real worker processes: overload (503), wall-clock limit, a worker dying."""

from __future__ import annotations

import os
import time

from contracts import assert_error

from pathogait.api.schemas.simulate import SimulateOut
from pathogait.api.services.pool import WorkerPool

FAILS = {"gait": {"clearance": 0.5}}  # stops at once: a simulation that costs nothing
STOPPED = ("fell", "failed")


async def _occupy(pool: WorkerPool, seconds: float):
    async with pool.admission():
        await pool.run(time.sleep, seconds)


def test_a_full_pool_answers_503_with_retry_after(make_client):
    with make_client(workers=1, queue_size=0, retry_after_s=7) as c:
        assert c.post("/api/simulate", json=FAILS).status_code == 200  # the worker is up
        busy = c.portal.start_task_soon(_occupy, c.app.state.pool, 2.0)
        while c.get("/api/health").json()["busy"] == 0:
            time.sleep(0.01)
        r = c.post("/api/simulate", json={**FAILS, "max_steps": 2})
        assert assert_error(r, 503)["error"] == "overloaded" and r.headers["retry-after"] == "7"
        assert c.post("/api/simulate", json=FAILS).headers["x-pathogait-cache"] == "hit"  # the cache still answers
        busy.result(timeout=10)
        assert c.post("/api/simulate", json={**FAILS, "max_steps": 2}).status_code == 200


def test_a_simulation_past_the_limit_reports_timeout_and_is_not_cached(make_client, monkeypatch):
    with make_client(sim_timeout_s=0.5) as c:
        pool = c.app.state.pool
        real_run = pool.run
        first_pid = c.portal.call(real_run, os.getpid)  # the worker is up (start-up is not timed)

        async def stuck(func, *args):  # a simulation that would take 30 s, whatever the engine's speed
            return await real_run(time.sleep, 30)

        monkeypatch.setattr(pool, "run", stuck)
        slow = {"max_steps": 1}
        began = time.monotonic()
        r = c.post("/api/simulate", json=slow)
        assert r.status_code == 200 and r.json()["status"] == "timeout" and time.monotonic() - began < 5
        SimulateOut.model_validate_json(r.content)  # the timeout body is a declared simulation result
        assert "0.5 s limit" in r.json()["message"]
        assert r.json()["input"]["max_steps"] == 1 and r.json()["cycle"] is None
        assert r.json()["summary"]["status"] == "timeout" and not r.json()["summary"]["walking"]
        again = c.post("/api/simulate?format=csv", json=slow)
        assert again.headers["x-pathogait-status"] == "timeout" and again.headers["x-pathogait-cache"] == "miss"
        health = c.get("/api/health").json()
        assert health["workers_replaced"] == 2 and health["cache_entries"] == 0
        assert c.portal.call(real_run, os.getpid) != first_pid  # a new worker serves


def test_a_worker_that_dies_fails_its_request_cleanly_and_is_replaced(make_client, monkeypatch):
    with make_client() as c:
        pool = c.app.state.pool
        real_run = pool.run

        async def crash(func, *args):
            return await real_run(os._exit, 9)

        monkeypatch.setattr(pool, "run", crash)
        r = c.post("/api/simulate", json=FAILS)
        assert assert_error(r, 503)["error"] == "worker_died" and "retry-after" in r.headers
        monkeypatch.setattr(pool, "run", real_run)
        assert c.post("/api/simulate", json=FAILS).json()["status"] in STOPPED
        assert c.get("/api/health").json()["workers_replaced"] == 1
