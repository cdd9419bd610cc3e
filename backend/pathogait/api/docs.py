"""``/docs``: Swagger UI from the dashboard's vendored copy (frontend/vendor), so that it works offline.

ReDoc is not offered (FastAPI would load it from a CDN); ``/openapi.json`` is the description both read.
"""

from __future__ import annotations

from fastapi import FastAPI
from fastapi.openapi.docs import get_swagger_ui_html
from fastapi.responses import HTMLResponse

#: The vendored release (npm package swagger-ui-dist), as its files are named in frontend/vendor.
SWAGGER_UI = "swagger-ui-5.36.0"
ASSETS = f"/vendor/{SWAGGER_UI}"


def add_docs(app: FastAPI) -> None:
    """Serve Swagger UI at ``/docs`` (its assets come from the dashboard mounted at ``/``)."""

    @app.get("/docs", include_in_schema=False)
    def swagger_ui() -> HTMLResponse:
        return get_swagger_ui_html(
            openapi_url=app.openapi_url, title=f"{app.title} — API",
            swagger_js_url=f"{ASSETS}-bundle.js", swagger_css_url=f"{ASSETS}.css",
            swagger_favicon_url=f"{ASSETS}-favicon-32x32.png",
            # no validator badge: Swagger UI would send the description to validator.swagger.io
            swagger_ui_parameters={"validatorUrl": None})
