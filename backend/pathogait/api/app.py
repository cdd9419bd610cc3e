"""The application factory: routes under /api, error handlers, limits, gzip, CORS, /docs, the dashboard at /."""

from __future__ import annotations

import asyncio
import logging
import time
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
from pathogait.api.services import worker as jobs
from pathogait.api.services.cache import ResultCache
from pathogait.api.services.pool import WorkerPool
from pathogait.api.settings import Settings

LOG = logging.getLogger("pathogait.api")
#: Limit of the warm-up in one worker (s): building the kernels is not a simulation, and takes minutes on a
#: loaded machine (PATHOGAIT_SIM_TIMEOUT_S would kill it and leave every request to build them again).
WARM_UP_TIMEOUT_S = 3600.0
#: Bodies at least this large are gzipped for clients that accept it (a simulation's, Plotly.js, ...), at the
#: fastest level: a lean normal-gait answer 13 kB instead of 11 kB at level 6, in a quarter of the CPU time
#: (0.2 against 0.9 ms; Plotly.js 125 against 248 ms), and every response is compressed again when it is sent.
GZIP_MIN_BYTES = 1024
GZIP_LEVEL = 1
DESCRIPTION = ("Pathological gait from a five-link biped walking simulator (Ephanov & Hurmuzlu 2001): simulate a "
               "gait with muscle weakness, normalise it to the gait cycle, compare it with human reference data.")


def create_app(settings: Settings | None = None, warm_up: bool = False) -> FastAPI:
    """A new application; its worker pool starts and stops with the application's lifespan.

    warm_up: build the compiled kernels in every worker as soon as the pool starts (pathogait serve does);
    until they are built, /api/health says "warming" and simulations wait (:func:`pathogait.api.deps.until_warm`).
    """
    settings = settings or Settings()

    @asynccontextmanager
    async def lifespan(app: FastAPI):
        pool = WorkerPool(settings.worker_count, settings.queue_size, settings.sim_timeout_s,
                          preload=("pathogait.api.services.worker",))
        await pool.start()
        app.state.pool = pool
        app.state.warm_up = asyncio.ensure_future(_warm_up(pool)) if warm_up else None
        try:
            yield
        finally:
            if app.state.warm_up is not None:
                app.state.warm_up.cancel()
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
    app.add_middleware(GZipMiddleware, minimum_size=GZIP_MIN_BYTES, compresslevel=GZIP_LEVEL)
    if settings.cors_origins:
        app.add_middleware(CORSMiddleware, allow_origins=settings.cors_origins, allow_methods=["GET", "POST"],
                           allow_headers=["Content-Type"], expose_headers=["X-Pathogait-Cache", "Retry-After"])
    mount_frontend(app, settings.frontend_path)
    return app


async def _warm_up(pool: WorkerPool) -> None:
    """One worker builds the kernels (numba writes them to its cache), then the others load them, together.
    A failure is logged and left to the requests (each worker then builds the kernels on its first call)."""
    started = time.perf_counter()
    try:
        await pool.run(jobs.warm_up, timeout_s=WARM_UP_TIMEOUT_S)
        await asyncio.gather(*(pool.run(jobs.warm_up, timeout_s=WARM_UP_TIMEOUT_S) for _ in range(pool.size - 1)))
    except Exception:
        LOG.exception("warming up the simulator failed; simulations will build the kernels themselves")
    else:
        LOG.info("simulator ready in %.1f s (compiled kernels built or loaded in %d workers)",
                 time.perf_counter() - started, pool.size)
