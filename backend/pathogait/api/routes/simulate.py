"""POST /api/simulate: one analysis, as JSON or as the gait cycle in CSV; cached."""

from __future__ import annotations

import json
from typing import Literal

from fastapi import APIRouter, Body, Depends, Query, Request, Response

from pathogait.api.deps import CacheDep, PoolDep, SettingsDep
from pathogait.api.export import cycle_csv
from pathogait.api.schemas.requests import SimulateIn
from pathogait.api.schemas.responses import ErrorOut, SimulateOut
from pathogait.api.services import dispatch as runs
from pathogait.errors import InputError

router = APIRouter(tags=["simulation"])
CACHE_HEADER = "X-Pathogait-Cache"
ERRORS = {422: {"model": ErrorOut}, 503: {"model": ErrorOut, "description": "overloaded (see Retry-After)"}}


async def _object_or_nothing(request: Request) -> None:
    """The body is optional, but a JSON body must be an object (``null`` is not a request)."""
    if (await request.body()).strip() == b"null":
        raise InputError("body", "must be a JSON object: send {} or no body for the normal gait")


@router.post("/simulate", response_model=SimulateOut, dependencies=[Depends(_object_or_nothing)], responses={
    **ERRORS, 200: {"content": {"text/csv": {}}, "description": "the analysis (JSON), or its gait cycle (CSV)"}})
async def simulate(pool: PoolDep, cache: CacheDep, settings: SettingsDep, body: SimulateIn = Body(None),
                   format: Literal["json", "csv"] = Query("json", description="json: the analysis; csv: its cycle")
                   ) -> Response:
    """Simulate a gait (normal if the body is empty), normalise, compare; a fall is a 200 with status fell."""
    request = (body or SimulateIn()).to_core()
    key = runs.cache_key("simulate", request.canonical())
    (content, _), hit = await cache.get_or_compute(
        key, lambda: runs.analysis(pool, request, settings.data_dir), keep=lambda value: value[1])
    headers = {CACHE_HEADER: "hit" if hit else "miss"}
    if format == "csv":
        out = json.loads(content)
        headers["X-Pathogait-Status"] = out["status"]
        return Response(cycle_csv(out), media_type="text/csv", headers=headers)
    return Response(content, media_type="application/json", headers=headers)
