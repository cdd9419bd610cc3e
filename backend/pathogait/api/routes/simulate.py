"""POST /api/simulate: one analysis, as JSON (lean by default, or full) or as the gait cycle in CSV; cached."""

from __future__ import annotations

from typing import Literal

from fastapi import APIRouter, Body, Depends, Query, Request, Response
from starlette.concurrency import run_in_threadpool

from pathogait.api.deps import CacheDep, PoolDep, SettingsDep, until_warm
from pathogait.api.export import cycle_csv
from pathogait.api.lean import gunzipped
from pathogait.api.schemas.error import ErrorOut
from pathogait.api.schemas.requests import SimulateIn
from pathogait.api.schemas.simulate import SimulateOut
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
async def simulate(http: Request, pool: PoolDep, cache: CacheDep, settings: SettingsDep,
                   body: SimulateIn = Body(None),
                   format: Literal["json", "csv"] = Query("json", description="json: the analysis; csv: its cycle"),
                   detail: Literal["lean", "full"] = Query(
                       "lean", description="lean: without reference_curves (see GET /api/references/{id}), floats "
                                           "to 6 significant digits; full: the analysis as computed")) -> Response:
    """Simulate a gait (normal if the body is empty), normalise, compare; a fall is a 200 with status fell."""
    request = (body or SimulateIn()).to_core()
    key = runs.cache_key("simulate", request.canonical())
    await until_warm(http)
    (answer, _), hit = await cache.get_or_compute(
        key, lambda: runs.analysis(pool, request, settings.data_dir), keep=lambda value: value[1])
    headers = {CACHE_HEADER: "hit" if hit else "miss"}
    if format == "csv":
        out = answer.analysis()
        headers["X-Pathogait-Status"] = out["status"]
        return Response(cycle_csv(out), media_type="text/csv", headers=headers)
    if detail == "full":
        return Response(await run_in_threadpool(lambda: answer.full), media_type="application/json", headers=headers)
    if "gzip" in http.headers.get("Accept-Encoding", ""):  # GZipMiddleware's test; it passes this body through
        return Response(answer.lean_gz, media_type="application/json",
                        headers={**headers, "Content-Encoding": "gzip", "Vary": "Accept-Encoding"})
    return Response(gunzipped(answer.lean_gz), media_type="application/json", headers=headers)
