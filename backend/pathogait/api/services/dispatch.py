"""Analyses and sweeps through the worker pool: admission, wall-clock limit, results ready to cache.

Each runner first checks the reference (a cached result needs no check), then returns ``(result, cacheable)``:
an analysis' :class:`~pathogait.api.lean.Answer` or a sweep's JSON body, and False when it reports a timeout
(which depends on the load, not on the request). A sweep's points, an atlas' cells and a fit's candidates are
analyses like those of POST /api/simulate and share its cache entries both ways.
"""

from __future__ import annotations

import asyncio
import json

from starlette.concurrency import run_in_threadpool

from pathogait.analysis import fit, sweep
from pathogait.analysis.request import AnalysisRequest
from pathogait.api.lean import Answer, answer, encode
from pathogait.api.schemas.base import TIMEOUT
from pathogait.api.schemas.simulate import SimulateOut
from pathogait.api.services import worker as jobs
from pathogait.api.services.cache import ResultCache
from pathogait.api.services.pool import CallTimeout, WorkerPool
from pathogait.clinical.measured import MeasuredCycle
from pathogait.clinical.norms import Norms, load_norms, loaded
from pathogait.errors import InputError, PathogaitError


def cache_key(kind: str, canonical: dict) -> str:
    return kind + ":" + json.dumps(canonical, sort_keys=True, allow_nan=False)


#: The request fields that name what load_norms is asked for (the names of its arguments too).
REFERENCE_FIELDS = ("reference", "hip", "side")


async def requested_norms(ref_id: str, data_dir, hip: str, side: str = "both") -> Norms:
    """The reference a request names; InputError (→ 422) for an unknown id or an option it lacks.

    These are the only checks of a request that need the data folder (a setting), so the schema cannot do them.
    A loaded reference comes from load_norms' cache at once, in about 20 µs, less than a round trip to a thread
    (about 120 µs); a first load reads CSV files, in a thread.
    """
    try:
        if loaded(ref_id, data_dir, hip, side):
            return load_norms(ref_id, data_dir, hip, side)
        return await run_in_threadpool(load_norms, ref_id, data_dir, hip, side)
    except PathogaitError as exc:
        if exc.field not in REFERENCE_FIELDS:
            raise  # the data folder itself is broken: a 500
        raise InputError(exc.field, exc.detail) from None


async def check_reference(request: AnalysisRequest, data_dir) -> None:
    """Validate the request's reference and hip option before queuing (see :func:`requested_norms`)."""
    await requested_norms(request.reference, data_dir, request.hip)


def timeout_result(request: AnalysisRequest, exc: CallTimeout) -> dict:
    """What a simulation stopped by the wall-clock limit reports: every key of SimulateOut, nothing simulated."""
    nothing = {name: None for name, field in SimulateOut.model_fields.items() if field.is_required()}
    out = {**nothing, "status": TIMEOUT, "message": f"{exc}: the server stopped it (PATHOGAIT_SIM_TIMEOUT_S)",
           "input": request.canonical(), "preset": request.preset, "severity_pct": request.severity_pct,
           "converged": False, "steps": []}
    return {**out, "summary": sweep.summarise(out)}


async def analysis(pool: WorkerPool, request: AnalysisRequest, data_dir) -> tuple[Answer, bool]:
    await check_reference(request, data_dir)
    async with pool.admission():
        return await _analysis_answer(pool, request, data_dir)


async def _analysis_answer(pool: WorkerPool, request: AnalysisRequest, data_dir) -> tuple[Answer, bool]:
    try:
        return await pool.run(jobs.simulate_answer, request, data_dir), True
    except CallTimeout as exc:
        return answer(timeout_result(request, exc)), False


async def cached_analysis(pool: WorkerPool, cache: ResultCache, request: AnalysisRequest, data_dir) -> dict:
    """The request's analysis (a copy of its own), from (and into) the /api/simulate cache; the caller holds
    admission."""
    (result, _), _ = await cache.get_or_compute(cache_key("simulate", request.canonical()),
                                                lambda: _analysis_answer(pool, request, data_dir),
                                                keep=lambda value: value[1])
    return result.analysis()


def _bridge(loop: asyncio.AbstractEventLoop, one):
    """A blocking ``evaluate(requests)`` for a thread: ``one(request)`` for each, gathered on ``loop``."""
    async def batch(requests: list[AnalysisRequest]) -> list:
        return list(await asyncio.gather(*(one(r) for r in requests)))

    return lambda requests: asyncio.run_coroutine_threadsafe(batch(requests), loop).result()


async def severity_sweep(pool: WorkerPool, cache: ResultCache, base: AnalysisRequest, severities: list[float],
                         data_dir) -> tuple[bytes, bool]:
    """The sweep's orchestration runs in a thread; each of its analyses is a cached pool call."""
    async def point(request: AnalysisRequest) -> dict:
        return (await cached_analysis(pool, cache, request, data_dir))["summary"]

    evaluate = _bridge(asyncio.get_running_loop(), point)
    await check_reference(base, data_dir)
    async with pool.admission():
        out = await run_in_threadpool(sweep.sweep, base, severities, data_dir=data_dir, evaluate=evaluate)
    statuses = [p["status"] for p in out["points"] + out["threshold"]["probes"]]
    return encode({"input": sweep_input(base, severities), **out}), TIMEOUT not in statuses


async def closest_pathology(pool: WorkerPool, cache: ResultCache, measured: MeasuredCycle, base: AnalysisRequest,
                            data_dir, budget_s: float) -> dict:
    """:func:`pathogait.analysis.fit.fit` in a thread, one admission for the whole search, each analysis a
    cached pool call, at most one per worker at a time; past ``budget_s`` none is started and the answer says
    so (the search then lasts at most ``budget_s`` plus one simulation's wall-clock limit)."""
    loop = asyncio.get_running_loop()
    deadline, slots = loop.time() + budget_s, asyncio.Semaphore(pool.size)

    async def angles(request: AnalysisRequest):
        async with slots:
            if loop.time() > deadline:
                return fit.NOT_EVALUATED
            out = await cached_analysis(pool, cache, request, data_dir)
        return fit.NOT_EVALUATED if out["status"] == TIMEOUT else fit.walking_angles(out)

    evaluate = _bridge(loop, angles)
    tie_deg = await run_in_threadpool(fit.tie_threshold_deg, data_dir)
    async with pool.admission():
        return await run_in_threadpool(fit.fit, measured, base, evaluate, tie_deg, budget_s)


def sweep_input(base: AnalysisRequest, severities: list[float]) -> dict:
    """The canonical input of a sweep: the common request without its severity, and the severities."""
    canonical = base.canonical()
    del canonical["severity_pct"]
    return {**canonical, "severities": severities}
