"""Health, pathology presets and human reference datasets."""

from __future__ import annotations

from typing import Literal

import numpy as np
from fastapi import APIRouter, Query, Request
from starlette.concurrency import run_in_threadpool

from pathogait import __version__
from pathogait.analysis.request import AnalysisRequest
from pathogait.api.deps import CacheDep, PoolDep, SettingsDep, warming
from pathogait.api.errors import FieldHTTPException
from pathogait.api.schemas.responses import ErrorOut, HealthOut, PresetOut, ReferenceOut, ReferenceSummaryOut
from pathogait.clinical.norms import HIP_OPTIONS, NORM_SIDES, list_norms, load_norms
from pathogait.clinical.presets import PRESETS

router = APIRouter(tags=["meta"])
_DEFAULT = AnalysisRequest()


@router.get("/health", response_model=HealthOut)
def health(request: Request, pool: PoolDep, cache: CacheDep) -> dict:
    """Server status ("warming" while the workers build the compiled kernels), version, pool and cache counters."""
    return {"status": "warming" if warming(request) else "ok", "version": __version__, "workers": pool.size,
            "busy": pool.busy, "admitted": pool.admitted, "capacity": pool.size + pool.queue_size,
            "workers_replaced": pool.replaced, "cache_entries": len(cache), "cache_hits": cache.hits,
            "cache_misses": cache.misses}


@router.get("/presets", response_model=list[PresetOut])
def presets() -> list[dict]:
    """Pathology presets: description, paper section, default severity, affected side, what they set."""
    return [{"name": p.name, "title": p.title, "description": p.description, "paper_section": p.paper_section,
             "affected_side": "one" if p.one_sided else "both", "default_severity_pct": _DEFAULT.severity_pct,
             "max_severity_pct": p.max_severity_pct, "parameters": p.parameters} for p in PRESETS.values()]


@router.get("/references", response_model=list[ReferenceSummaryOut])
async def references(settings: SettingsDep) -> list[dict]:
    """Human reference datasets (ids for POST /api/simulate's reference)."""
    return await run_in_threadpool(list_norms, settings.data_dir)


def _values(array: np.ndarray) -> list:
    return [None if np.isnan(v) else float(v) for v in array]


@router.get("/references/{ref_id}", response_model=ReferenceOut, responses={404: {"model": ErrorOut}})
async def reference(ref_id: str, settings: SettingsDep,
                    hip: Literal[HIP_OPTIONS] = Query("flexion", description="hip as flexion or thigh inclination"),
                    side: Literal[NORM_SIDES] = Query("both", description="both sides averaged per subject, or one leg")) -> dict:
    """One reference dataset's curves: mean, SD and n per sample, units, conventions, provenance."""
    known = [r["id"] for r in await run_in_threadpool(list_norms, settings.data_dir)]
    if ref_id not in known:
        raise FieldHTTPException(404, "ref_id", f"unknown reference {ref_id!r}; available: {', '.join(known)}")
    ref = await run_in_threadpool(load_norms, ref_id, settings.data_dir, hip, side)
    curves: dict[str, dict] = {}
    for (joint, quantity), c in ref.curves.items():
        curves.setdefault(quantity, {})[joint] = {"unit": c.unit, "convention": c.convention, "mean": _values(c.mean),
                                                  "sd": _values(c.sd), "n": c.n.tolist()}
    return {"id": ref.id, "title": ref.title, "group": ref.group, "population": ref.population,
            "condition": ref.condition, "description": ref.description, "n": ref.n, "source": ref.source,
            "licence": ref.licence, "side": ref.side, "hip": ref.hip, "percent": ref.percent.tolist(),
            "subjects": len(ref.subject_ids), "curves": curves}
