"""``pathogait serve``: the application under uvicorn, on the settings' host and port unless overridden."""

from __future__ import annotations

import os
import tempfile

import uvicorn

from pathogait import __version__
from pathogait.api.app import create_app
from pathogait.api.settings import Settings
from pathogait.engine.compiled import kernel, ode


def kernel_cache_dir() -> str | None:
    """Where numba caches the compiled kernels (its own rule: ``NUMBA_CACHE_DIR``, else the engine's
    ``__pycache__``, else the user's cache folder); None without numba, or where none of these is writable."""
    if kernel.numba is None:
        return None
    from numba.core.caching import FunctionCache

    try:
        return FunctionCache(ode._entry_points)._cache_path  # numba's search, for the file of the entry points
    except RuntimeError:  # "no locator available"
        return None


def ensure_kernel_cache_dir() -> str | None:
    """:func:`kernel_cache_dir`, after making sure there is one (None without numba).

    Where no folder is writable (a read-only ``site-packages`` and no writable home, as for a system service),
    numba would fail every simulation: ``NUMBA_CACHE_DIR`` is then set, for the workers this process starts, to a
    new private temporary folder, so that the kernels are built once per start instead."""
    folder = kernel_cache_dir()
    if folder is None and kernel.numba is not None:
        folder = os.environ["NUMBA_CACHE_DIR"] = tempfile.mkdtemp(prefix="pathogait-numba-")
    return folder


def run(host: str | None = None, port: int | None = None, workers: int | None = None) -> int:
    """Serve until interrupted; None takes the value from the settings (``PATHOGAIT_*``). Returns 0."""
    overrides = {name: value for name, value in (("host", host), ("port", port), ("workers", workers))
                 if value is not None}
    settings = Settings(**overrides)
    shown = f"[{settings.host}]" if ":" in settings.host else settings.host
    print(f"pathogait {__version__}: serving the dashboard and API on "
          f"http://{shown}:{settings.port}/ ({settings.worker_count} simulation workers)", flush=True)
    print(f"compiled kernels cached in {ensure_kernel_cache_dir() or '(none: numba is not installed)'}", flush=True)
    uvicorn.run(create_app(settings, warm_up=True), host=settings.host, port=settings.port, log_level="info")
    return 0
