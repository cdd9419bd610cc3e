"""POST /api/atlas, GET and DELETE /api/atlas/{id}: a preset over a grid of two parameters, polled as it runs."""

from __future__ import annotations

import asyncio
from typing import Annotated, Literal

from fastapi import APIRouter, Depends, Query, Request, Response

from pathogait.analysis.atlas import AXES, axis_range
from pathogait.api.deps import CacheDep, PoolDep, SettingsDep, until_warm
from pathogait.api.errors import FieldHTTPException
from pathogait.api.lean import encode
from pathogait.api.routes.simulate import ERRORS
from pathogait.api.schemas.atlas import AtlasAxisRangeOut, AtlasOut
from pathogait.api.schemas.error import ErrorOut
from pathogait.api.schemas.requests import AtlasIn
from pathogait.api.services.atlas_jobs import RUNNING, AtlasJob, AtlasJobs
from pathogait.clinical.presets import PRESETS

router = APIRouter(tags=["atlas"])
NOT_FOUND = {404: {"model": ErrorOut}}


def get_jobs(request: Request) -> AtlasJobs:
    """The application's atlas jobs (made on first use)."""
    state = request.app.state
    if not hasattr(state, "atlas_jobs"):
        state.atlas_jobs = AtlasJobs()
    return state.atlas_jobs


JobsDep = Annotated[AtlasJobs, Depends(get_jobs)]


def _job(jobs: AtlasJobs, job_id: str) -> AtlasJob:
    job = jobs.get(job_id)
    if job is None:
        raise FieldHTTPException(404, "job_id", f"no atlas {job_id!r} (finished atlases are kept a while only)")
    return job


def _body(job: AtlasJob, since: int, status: int = 200) -> Response:
    return Response(encode(job.snapshot(since)), status_code=status, media_type="application/json")


@router.post("/atlas", response_model=AtlasOut, status_code=202, responses=ERRORS)
async def start_atlas(http: Request, body: AtlasIn, pool: PoolDep, cache: CacheDep, settings: SettingsDep,
                      jobs: JobsDep) -> Response:
    """Start an atlas (≤ 21 × 21 cells) and poll GET /api/atlas/{id}: 202 while it runs; an identical atlas
    running or kept is shared (200 once it has ended)."""
    base, x, y = body.to_core()
    await until_warm(http)  # its time limit starts once the kernels are built
    job = await jobs.start(pool, cache, base, x, y, settings.data_dir)
    return _body(job, 0, 202 if job.state == RUNNING else 200)


@router.get("/atlas/axes", response_model=list[AtlasAxisRangeOut])
def atlas_axes(preset: Literal[tuple(PRESETS)] = Query("normal", description="the preset (severity's range)")
               ) -> list[dict]:
    """The parameters an atlas can vary, with unit, description and range (severity: the preset's)."""
    return [{"name": name, "unit": kind.unit, "description": kind.description,
             **dict(zip(("lo", "hi"), axis_range(name, preset)))} for name, kind in AXES.items()]


@router.get("/atlas/{job_id}", response_model=AtlasOut, responses=NOT_FOUND)
async def atlas_progress(job_id: str, jobs: JobsDep,
                         since: int = Query(0, ge=0, description="return the cells from this index on")) -> Response:
    """The atlas' state, its cells finished so far (in finishing order) and, once ended, the walkable boundary."""
    return _body(_job(jobs, job_id), since)


@router.delete("/atlas/{job_id}", response_model=AtlasOut, responses=NOT_FOUND)
async def cancel_atlas(job_id: str, jobs: JobsDep) -> Response:
    """Cancel a running atlas (the cells in flight still finish into the cache); its cells so far are kept."""
    job = _job(jobs, job_id)
    jobs.cancel(job)
    if job.task is not None:
        await asyncio.wait([job.task])
    return _body(job, 0)
