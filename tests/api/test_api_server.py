"""`pathogait serve` under uvicorn on a free loopback port, spoken to over real HTTP."""

from __future__ import annotations

import os

import httpx
import pytest

from contracts import assert_error
from live import live_server
from pathogait.api.server import ensure_kernel_cache_dir, kernel_cache_dir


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


def test_the_kernel_cache_is_where_numba_puts_it(monkeypatch):
    pytest.importorskip("numba")
    monkeypatch.delenv("NUMBA_CACHE_DIR", raising=False)
    folder = kernel_cache_dir()
    assert os.path.isdir(folder) and "NUMBA_CACHE_DIR" not in os.environ
    assert ensure_kernel_cache_dir() == folder and "NUMBA_CACHE_DIR" not in os.environ


def test_nowhere_writable_for_the_kernels_gives_the_workers_a_private_folder(monkeypatch):
    """A read-only site-packages and no writable home: numba finds no cache folder and would fail every
    simulation, so serve points NUMBA_CACHE_DIR (inherited by its workers) at a new temporary folder."""
    caching = pytest.importorskip("numba.core.caching")

    def no_locator(py_func):
        raise RuntimeError(f"cannot cache function {py_func.__qualname__!r}: no locator available")

    monkeypatch.setattr(caching, "FunctionCache", no_locator)
    monkeypatch.setenv("NUMBA_CACHE_DIR", "")  # recorded, so that the teardown removes what serve sets
    monkeypatch.delenv("NUMBA_CACHE_DIR")
    assert kernel_cache_dir() is None and "NUMBA_CACHE_DIR" not in os.environ  # the question changes nothing
    folder = ensure_kernel_cache_dir()
    assert os.environ["NUMBA_CACHE_DIR"] == folder and os.listdir(folder) == [] and os.access(folder, os.W_OK)
    os.rmdir(folder)
