"""Fixtures of the browser tests: a real pathogait server on a free loopback port and Debian's Chromium
driven by Playwright (which cannot download its own browser here).

Simulations take seconds each, so the server and the browser live for the whole session, the server has a
generous wall-clock limit, and the tests wait minutes rather than seconds. Screenshots and the measured
timings are written to ``artifacts/`` (gitignored).
"""

from __future__ import annotations

import json
import os
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

CHROMIUM = Path(os.environ.get("PATHOGAIT_CHROMIUM", "/usr/bin/chromium"))
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]
REPO = Path(__file__).resolve().parents[2]
ARTIFACTS = REPO / "artifacts"
SCREENSHOTS = ARTIFACTS / "screenshots"
VIEWPORT = {"width": 1440, "height": 900}


def pytest_configure(config):
    config.addinivalue_line("markers", "browser: drives the dashboard in Chromium against a real server")


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wait_for_health(url: str, process: subprocess.Popen, timeout_s: float = 120.0) -> dict:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if process.poll() is not None:
            raise RuntimeError(f"the server exited with code {process.returncode}")
        try:
            with urllib.request.urlopen(f"{url}/api/health", timeout=2) as response:
                return json.load(response)
        except OSError:
            time.sleep(0.3)
    raise RuntimeError(f"no answer from {url}/api/health within {timeout_s:.0f} s")


@pytest.fixture(scope="session")
def server(tmp_path_factory):
    """Base URL of `pathogait serve` on a free port (dashboard at /, API under /api)."""
    port = _free_port()
    env = {**os.environ, "PATHOGAIT_SIM_TIMEOUT_S": "900", "PATHOGAIT_QUEUE_SIZE": "64",
           "PYTHONUNBUFFERED": "1"}
    log = (tmp_path_factory.mktemp("server") / "server.log").open("w")
    process = subprocess.Popen([sys.executable, "-m", "pathogait.cli", "serve", "--host", "127.0.0.1",
                                "--port", str(port)], cwd=REPO, env=env, stdout=log, stderr=subprocess.STDOUT)
    url = f"http://127.0.0.1:{port}"
    try:
        _wait_for_health(url, process)
        yield url
    finally:
        process.terminate()
        try:
            process.wait(timeout=20)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()
        log.close()


@pytest.fixture(scope="session")
def browser_context(tmp_path_factory):
    """One Chromium with a fresh profile for the session (downloads accepted)."""
    if not CHROMIUM.exists():
        pytest.skip(f"no Chromium at {CHROMIUM} (apt-get install chromium; .ci/run does)")
    sync_api = pytest.importorskip("playwright.sync_api")
    profile = tmp_path_factory.mktemp("chromium-profile")
    with sync_api.sync_playwright() as playwright:
        context = playwright.chromium.launch_persistent_context(
            str(profile), executable_path=str(CHROMIUM), args=CHROMIUM_ARGS, headless=True,
            accept_downloads=True, viewport=VIEWPORT)
        context.set_default_timeout(30_000)
        try:
            yield context
        finally:
            context.close()


@pytest.fixture
def page(browser_context):
    """A new tab; ``page.errors`` collects console errors and uncaught exceptions."""
    tab = browser_context.new_page()
    tab.errors = []
    tab.on("console", lambda m: tab.errors.append(f"console.{m.type}: {m.text}") if m.type == "error" else None)
    tab.on("pageerror", lambda e: tab.errors.append(f"uncaught: {e}"))
    yield tab
    tab.close()


@pytest.fixture(scope="session")
def screenshots():
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    return SCREENSHOTS


@pytest.fixture(scope="session")
def timing_log():
    """Append one measured timing (a dict) to artifacts/timings.jsonl and print it."""
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    path = ARTIFACTS / "timings.jsonl"

    def log(**entry):
        line = json.dumps(entry)
        print(f"[timing] {line}")
        with path.open("a") as f:
            f.write(line + "\n")

    return log


@pytest.fixture(scope="session")
def downloads_dir(tmp_path_factory):
    path = tmp_path_factory.mktemp("downloads")
    yield path
    shutil.rmtree(path, ignore_errors=True)
