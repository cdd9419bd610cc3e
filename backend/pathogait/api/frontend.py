"""The dashboard's static files at ``/``, or a page saying where they were expected."""

from __future__ import annotations

import html
from pathlib import Path

from fastapi import FastAPI
from fastapi.responses import HTMLResponse
from fastapi.staticfiles import StaticFiles


def mount_frontend(app: FastAPI, directory: Path) -> None:
    """Serve ``directory`` (with its index.html) at ``/``; call after the API routes are included."""
    if (directory / "index.html").is_file():
        app.mount("/", StaticFiles(directory=directory, html=True), name="frontend")
        return
    page = (f"<!doctype html><title>pathogait</title><h1>pathogait</h1><p>The dashboard is not installed: no "
            f"index.html in <code>{html.escape(str(directory))}</code> (set PATHOGAIT_FRONTEND_DIR). The REST API "
            f"is running: see <a href=\"/docs\">/docs</a>.</p>")

    @app.get("/", include_in_schema=False)
    def missing_frontend() -> HTMLResponse:
        return HTMLResponse(page)
