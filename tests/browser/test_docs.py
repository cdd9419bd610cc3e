"""/docs in a real browser with every request beyond the server refused: the vendored Swagger UI lists the API."""

from __future__ import annotations

from urllib.parse import urlsplit

import pytest

from pathogait.api.docs import SWAGGER_UI

pytestmark = pytest.mark.browser

LOOPBACK = {"127.0.0.1", "localhost", "[::1]", "::1"}
ENDPOINTS = ("/api/health", "/api/presets", "/api/references", "/api/references/{ref_id}", "/api/simulate",
             "/api/sweep")


def test_docs_work_offline_and_list_the_endpoints(page, server):
    outside, loaded = [], []

    def only_loopback(route):
        url = route.request.url
        if url.startswith(("data:", "blob:")) or urlsplit(url).hostname in LOOPBACK:
            loaded.append(urlsplit(url).path)
            route.continue_()
        else:
            outside.append(url)
            route.abort()

    page.route("**/*", only_loopback)
    page.goto(f"{server}/docs")
    page.wait_for_selector(".opblock-summary-path", timeout=60_000)
    listed = page.locator(".opblock-summary-path").all_inner_texts()
    assert all(path in [p.replace("\u200b", "") for p in listed] for path in ENDPOINTS), listed
    assert outside == [], outside
    assert {f"/vendor/{SWAGGER_UI}-bundle.js", f"/vendor/{SWAGGER_UI}.css", "/openapi.json"} <= set(loaded), loaded
    assert page.title().startswith("pathogait")
    assert page.errors == [], page.errors
