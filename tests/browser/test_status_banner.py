"""The status banner says what a result or an error is: a preset not defined at the gait parameters (issue 16's
pathology_note) and a server fault with the id it was logged under (a 500), in real Chromium."""

from __future__ import annotations

import json

import httpx
import pytest

from test_dashboard import SIM_WAIT_MS, open_dashboard

pytestmark = pytest.mark.browser

#: A polio cap relative to a normal gait that completes no step at this clearance (issue 16's example).
UNDEFINED = {"gait": {"clearance": 0.5}, "pathology": {"preset": "poliomyelitis", "severity": 50}}


def test_a_preset_undefined_at_the_gait_says_so_instead_of_the_normal_gaits_failure(page, server):
    note = httpx.post(f"{server}/api/simulate", json=UNDEFINED, timeout=600).json()["pathology_note"]
    assert note, "the example no longer gives a pathology_note: choose another"
    open_dashboard(page, server, "preset=poliomyelitis&severity=50&hm=0.5")
    assert page.evaluate("window.pathogait.result.pathology_note") == note
    assert page.inner_text("#status-headline").startswith("Not simulated")
    assert note in page.inner_text("#status")
    assert page.errors == [], page.errors


def test_a_server_fault_shows_the_id_it_was_logged_under(page, server):
    body = {"ok": False, "status": 500, "error": "internal_error", "errors": [], "id": "4711abcdef01",
            "message": "internal server error (id 4711abcdef01, logged)"}  # the shape of api.errors._internal
    page.route("**/api/simulate*", lambda route: route.fulfill(status=500, content_type="application/json",
                                                               body=json.dumps(body)))
    page.goto(f"{server}/?preset=myelodysplasia&severity=40")
    page.wait_for_function("document.getElementById('status').dataset.status === 'error'", timeout=SIM_WAIT_MS)
    assert "4711abcdef01" in page.inner_text("#status-error-id")
    assert page.inner_text("#status-headline") == "Could not simulate"
