"""Dependencies of the routes: the settings, worker pool and cache held by the application.

The getters are ``async`` although they do not wait: FastAPI runs a plain function dependency in its thread
pool, a round trip of about 0.1 ms (and a wake-up of a thread) per dependency and request.
"""

from __future__ import annotations

import asyncio
from typing import Annotated

from fastapi import Depends, Request

from pathogait.api.services.cache import ResultCache
from pathogait.api.services.pool import WorkerPool
from pathogait.api.settings import Settings


async def get_settings(request: Request) -> Settings:
    return request.app.state.settings


async def get_pool(request: Request) -> WorkerPool:
    return request.app.state.pool


async def get_cache(request: Request) -> ResultCache:
    return request.app.state.cache


def warming(request: Request) -> bool:
    """Whether the workers are still building the compiled kernels (``create_app(warm_up=True)``)."""
    task = request.app.state.warm_up
    return task is not None and not task.done()


async def until_warm(request: Request) -> None:
    """Wait until the warm-up is over (the simulation routes do, once their input is valid: no worker builds
    the kernels twice, and none is taken from the warm-up)."""
    if warming(request):
        await asyncio.wait([request.app.state.warm_up])


SettingsDep = Annotated[Settings, Depends(get_settings)]
PoolDep = Annotated[WorkerPool, Depends(get_pool)]
CacheDep = Annotated[ResultCache, Depends(get_cache)]
