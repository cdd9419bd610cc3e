"""The application factory: routes under /api, error handlers, limits, gzip, CORS, /docs, the dashboard at /."""

from __future__ import annotations

from contextlib import asynccontextmanager

from fastapi import FastAPI
from fastapi.middleware.cors import CORSMiddleware
from fastapi.middleware.gzip import GZipMiddleware

from pathogait import __version__
from pathogait.api import errors
from pathogait.api.body_limit import BodyLimit
from pathogait.api.docs import add_docs
from pathogait.api.frontend import mount_frontend
from pathogait.api.routes import api_router
from pathogait.api.services.cache import ResultCache
from pathogait.api.services.pool import WorkerPool
from pathogait.api.settings import Settings

#: Bodies at least this large are gzipped for clients that accept it (a simulation's, Plotly.js, ...).
GZIP_MIN_BYTES = 1024
DESCRIPTION = ("Pathological gait from a five-link biped walking simulator (Ephanov & Hurmuzlu 2001): simulate a "
               "gait with muscle weakness, normalise it to the gait cycle, compare it with human reference data.")


def create_app(settings: Settings | None = None) -> FastAPI:
    """A new application; its worker pool starts and stops with the application's lifespan."""
    settings = settings or Settings()

    @asynccontextmanager
    async def lifespan(app: FastAPI):
        pool = WorkerPool(settings.worker_count, settings.queue_size, settings.sim_timeout_s,
                          preload=("pathogait.api.services.worker",))
        await pool.start()
        app.state.pool = pool
        try:
            yield
        finally:
            await pool.close()

    app = FastAPI(title="pathogait", version=__version__, description=DESCRIPTION, lifespan=lifespan,
                  docs_url=None, redoc_url=None)
    app.state.settings = settings
    app.state.cache = ResultCache(settings.cache_size)
    app.state.lean_cache = ResultCache(settings.cache_size)
    errors.install(app)
    app.include_router(api_router)
    add_docs(app)
    app.add_middleware(BodyLimit, max_bytes=settings.max_body_bytes)
    app.add_middleware(GZipMiddleware, minimum_size=GZIP_MIN_BYTES, compresslevel=6)
    if settings.cors_origins:
        app.add_middleware(CORSMiddleware, allow_origins=settings.cors_origins, allow_methods=["GET", "POST"],
                           allow_headers=["Content-Type"], expose_headers=["X-Pathogait-Cache", "Retry-After"])
    mount_frontend(app, settings.frontend_path)
    return app
