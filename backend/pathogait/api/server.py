"""``pathogait serve``: the application under uvicorn, on the settings' host and port unless overridden."""

from __future__ import annotations

import uvicorn

from pathogait import __version__
from pathogait.api.app import create_app
from pathogait.api.settings import Settings


def run(host: str | None = None, port: int | None = None, workers: int | None = None) -> int:
    """Serve until interrupted; None takes the value from the settings (``PATHOGAIT_*``). Returns 0."""
    overrides = {name: value for name, value in (("host", host), ("port", port), ("workers", workers))
                 if value is not None}
    settings = Settings(**overrides)
    shown = f"[{settings.host}]" if ":" in settings.host else settings.host
    print(f"pathogait {__version__}: serving the dashboard and API on "
          f"http://{shown}:{settings.port}/ ({settings.worker_count} simulation workers)", flush=True)
    uvicorn.run(create_app(settings, warm_up=True), host=settings.host, port=settings.port, log_level="info")
    return 0
