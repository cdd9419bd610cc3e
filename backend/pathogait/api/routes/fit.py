"""POST /api/fit: the closest simulated pathology to a measured gait (per preset, the nearest severity)."""

from __future__ import annotations

from fastapi import APIRouter, Request

from pathogait.analysis.request import AnalysisRequest
from pathogait.api.deps import CacheDep, PoolDep, SettingsDep, until_warm
from pathogait.api.routes.simulate import ERRORS
from pathogait.api.schemas.measured import FitOut
from pathogait.api.schemas.requests import FitIn
from pathogait.api.services import dispatch as runs

router = APIRouter(tags=["measured gait"])


@router.post("/fit", response_model=FitOut, responses=ERRORS)
async def closest_pathology(http: Request, body: FitIn, pool: PoolDep, cache: CacheDep, settings: SettingsDep
                            ) -> dict:
    """Each preset's severity whose simulated cycle is closest to the measured angles (sagittal GPS), ranked.

    One queue place for the whole search; its analyses share the /api/simulate cache; the search stops
    evaluating after PATHOGAIT_SIM_TIMEOUT_S and then says so (``complete`` false).
    """
    measured = body.curves.to_core()
    await until_warm(http)  # the search's time budget starts once the kernels are built
    return await runs.closest_pathology(pool, cache, measured, AnalysisRequest(side=body.side), settings.data_dir,
                                        settings.sim_timeout_s)
