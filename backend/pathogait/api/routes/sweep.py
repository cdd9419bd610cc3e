"""POST /api/sweep: a preset at several severities and its walkable threshold; cached."""

from __future__ import annotations

from fastapi import APIRouter, Request, Response

from pathogait.api.deps import CacheDep, PoolDep, SettingsDep, until_warm
from pathogait.api.routes.simulate import CACHE_HEADER, ERRORS
from pathogait.api.schemas.requests import SweepIn
from pathogait.api.schemas.sweep import SweepOut
from pathogait.api.services import dispatch as runs

router = APIRouter(tags=["simulation"])


@router.post("/sweep", response_model=SweepOut, responses=ERRORS)
async def severity_sweep(http: Request, body: SweepIn, pool: PoolDep, cache: CacheDep,
                         settings: SettingsDep) -> Response:
    """Status and summary metrics per severity, and the largest severity that still walks (bisected to 1 %)."""
    base = body.to_core()
    key = runs.cache_key("sweep", runs.sweep_input(base, body.severities))
    await until_warm(http)
    (content, _), hit = await cache.get_or_compute(
        key, lambda: runs.severity_sweep(pool, cache, base, body.severities, settings.data_dir), keep=lambda v: v[1])
    return Response(content, media_type="application/json", headers={CACHE_HEADER: "hit" if hit else "miss"})
