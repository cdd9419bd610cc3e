"""POST /api/sweep: points per severity, the bisected threshold through the pool, cache, timeouts."""

from __future__ import annotations

import time

from pathogait.analysis import sweep
from pathogait.api.lean import answer
from pathogait.api.schemas.sweep import SweepOut
from pathogait.api.services import worker as jobs

FAILS = {"clearance": 0.5}  # no severity walks; each stops at once


def test_a_real_sweep_of_a_gait_that_cannot_walk(client):
    r = client.post("/api/sweep", json={"preset": "myelodysplasia", "side": "left", "severities": [100, 50],
                                        "gait": FAILS, "max_steps": 2})
    assert r.status_code == 200 and r.headers["x-pathogait-cache"] == "miss"
    SweepOut.model_validate_json(r.content)
    body = r.json()
    assert [p["severity_pct"] for p in body["points"]] == [50, 100]
    assert all(p["status"] in ("fell", "failed") and not p["walking"] for p in body["points"])
    assert body["threshold"]["walkable_up_to_pct"] is None and body["threshold"]["fails_at_pct"] == 0
    assert body["input"]["severities"] == [50, 100] and body["input"]["side"] == "left"
    assert "severity_pct" not in body["input"]
    again = client.post("/api/sweep", json={"preset": "myelodysplasia", "side": "left", "severities": [50, 100, 50],
                                            "gait": FAILS, "max_steps": 2})
    assert again.headers["x-pathogait-cache"] == "hit" and again.content == r.content


def _stand_in(threshold):
    """A pool call answering an analysis that walks below ``threshold`` % (the parts a sweep summarises)."""
    async def run(func, request, data_dir):
        assert func is jobs.simulate_answer
        walking = request.severity_pct < threshold
        out = {"input": request.canonical(), "severity_pct": request.severity_pct,
               "status": "walking-converged" if walking else "fell", "message": "",
               "effort": None, "comparison": None, "spatiotemporal": None}
        return answer({**out, "summary": sweep.summarise(out)})
    return run


def test_sweep_points_share_the_simulate_cache(make_client):
    with make_client(workers=2, cache_size=64) as c:
        common = {"gait": FAILS, "max_steps": 2}
        alone = c.post("/api/simulate", json={**common, "pathology": {"preset": "myelodysplasia", "severity": 50}})
        assert alone.headers["x-pathogait-cache"] == "miss"
        hits = c.app.state.cache.hits
        out = c.post("/api/sweep", json={**common, "preset": "myelodysplasia", "severities": [50, 100]}).json()
        assert c.app.state.cache.hits == hits + 1  # the 50 % point came from the cache
        assert out["points"][0] == sweep.summarise(alone.json()) == alone.json()["summary"]
        later = c.post("/api/simulate", json={**common, "pathology": {"preset": "myelodysplasia", "severity": 100}})
        assert later.headers["x-pathogait-cache"] == "hit"
        assert out["points"][1] == sweep.summarise(later.json()) == later.json()["summary"]


def test_the_threshold_is_bisected_through_the_pool(client, monkeypatch):
    monkeypatch.setattr(client.app.state.pool, "run", _stand_in(42.0))
    r = client.post("/api/sweep", json={"preset": "myelodysplasia", "severities": [0, 25, 50, 75, 100]})
    t = r.json()["threshold"]
    assert r.status_code == 200 and t["walkable_up_to_pct"] < 42 <= t["fails_at_pct"]
    assert t["fails_at_pct"] - t["walkable_up_to_pct"] <= t["tolerance_pct"] == 1 and t["monotone"]


def test_a_point_past_the_limit_is_a_timeout_and_the_sweep_is_not_cached(make_client, monkeypatch):
    with make_client(workers=2, sim_timeout_s=0.3) as c:
        pool = c.app.state.pool
        real_run, fake = pool.run, _stand_in(60.0)

        async def run(func, request, data_dir):
            if request.severity_pct == 100:
                return await real_run(time.sleep, 10)
            return await fake(func, request, data_dir)

        monkeypatch.setattr(pool, "run", run)
        body = {"preset": "poliomyelitis", "severities": [0, 100]}
        r = c.post("/api/sweep", json=body)
        SweepOut.model_validate_json(r.content)  # timeouts are declared points
        out = r.json()
        assert [p["status"] for p in out["points"]] == ["walking-converged", "timeout"]
        assert out["threshold"]["walkable_up_to_pct"] < 60 <= out["threshold"]["fails_at_pct"]
        assert c.post("/api/sweep", json=body).headers["x-pathogait-cache"] == "miss"
