"""Health, the API's ranges and vocabularies, pathology presets and human reference datasets."""

from __future__ import annotations

from functools import cache
from typing import Literal

from fastapi import APIRouter, Query, Request
from starlette.concurrency import run_in_threadpool

from pathogait import __version__
from pathogait.analysis.request import AnalysisRequest
from pathogait.analysis.serialise import curve_json
from pathogait.analysis.sweep import TOLERANCE_PCT
from pathogait.api.deps import CacheDep, PoolDep, SettingsDep, warming
from pathogait.api.errors import FieldHTTPException
from pathogait.api.schemas.requests import GaitIn, ModifierIn, PathologyIn, SimulateIn, SweepIn
from pathogait.api.schemas.error import ErrorOut
from pathogait.api.schemas.meta import HealthOut, MetaOut, PresetOut
from pathogait.api.schemas.references import ReferenceOut, ReferenceSummaryOut
from pathogait.api.services.dispatch import requested_norms
from pathogait.clinical.norms import HIP_OPTIONS, NORM_SIDES, list_norms
from pathogait.clinical.pathology import ACTIONS
from pathogait.clinical.phases import HUMAN_TOE_OFF_PCT, PHASE_LONG_NAMES, RANCHO_PHASES
from pathogait.clinical.presets import PAPER_SEVERITY_PCT, PRESETS
from pathogait.control.constraints import StepLengthReading
from pathogait.vocabulary import JOINTS, SIDES

router = APIRouter(tags=["meta"])
_DEFAULT = AnalysisRequest()

#: The dashboard's label and input step of each numeric request field (ranges and defaults: the schemas).
_INPUTS = {
    "step_length": ("Step length SL", 0.01), "speed": ("Progression speed Vp", 0.05),
    "clearance": ("Swing-tip clearance Hm", 0.005), "knee_bias": ("Stance-knee bias σ", 0.01),
    "max_steps": ("Steps simulated at most", 1), "severity": ("Severity", 1),
    "strength": ("strength kept", 0.05), "max_torque_nm": ("torque cap", 1),
}
_READINGS = {StepLengthReading.FOOT_SEPARATION: "foot separation (SL between the feet)",
             StepLengthReading.PRINTED: "as printed (c1 = −4Hm/SL²)"}
_HIP = {"flexion": "hip flexion", "thigh_inclination": "thigh inclination (adults)"}


@cache
def _properties(model) -> dict:
    """The JSON schema of a request model's fields: the bounds and defaults the API validates with."""
    return model.model_json_schema()["properties"]


def _number(model, name: str) -> dict:
    """A numeric field of a request model as its JSON schema states it (bounds of the non-null branch)."""
    spec = _properties(model)[name]
    bounds = next((b for b in spec.get("anyOf", [spec]) if b.get("type") in ("number", "integer")), spec)
    label, step = _INPUTS[name]
    return {"name": name, "label": label, "unit": spec.get("unit", "1"), "min": bounds.get("minimum"),
            "max": bounds.get("maximum"), "step": step, "default": spec.get("default"),
            "description": spec["description"]}


def _property(model, name: str, key: str):
    return _properties(model)[name][key]


def _numbers(model) -> list[dict]:
    """The numeric fields of a request model, in their order."""
    return [_number(model, name) for name, field in model.model_fields.items()
            if field.annotation in (float, float | None)]


def _meta() -> dict:
    gait = _numbers(GaitIn)
    return {
        "gait": gait,
        "step_length_readings": [{"value": r.value, "label": _READINGS[r]} for r in StepLengthReading],
        "default_step_length_reading": _property(GaitIn, "step_length_reading", "default"),
        "max_steps": _number(SimulateIn, "max_steps"),
        "severity": _number(PathologyIn, "severity"),
        "paper_severity_pct": PAPER_SEVERITY_PCT,
        "default_preset": _property(PathologyIn, "preset", "default"),
        "sides": [{"value": side, "label": side.capitalize()} for side in SIDES],
        "default_side": _property(PathologyIn, "side", "default"),
        "joints": list(JOINTS), "actions": list(ACTIONS),
        "modifier_kinds": _numbers(ModifierIn),
        "max_custom": _property(PathologyIn, "custom", "maxItems"),
        "max_sweep_severities": _property(SweepIn, "severities", "maxItems"),
        "sweep_tolerance_pct": TOLERANCE_PCT,
        "hip_options": [{"value": hip, "label": _HIP[hip]} for hip in HIP_OPTIONS],
        "default_hip": _property(SimulateIn, "hip", "default"),
        "default_reference": _property(SimulateIn, "reference", "default"),
        "phases": [{"name": name, "long_name": PHASE_LONG_NAMES[name], "start_pct": a, "end_pct": b}
                   for name, (a, b) in RANCHO_PHASES.items()],
        "human_toe_off_pct": HUMAN_TOE_OFF_PCT,
    }


_META = _meta()


@router.get("/health", response_model=HealthOut)
def health(request: Request, pool: PoolDep, cache: CacheDep) -> dict:
    """Server status ("warming" while the workers build the compiled kernels), version, pool and cache counters."""
    return {"status": "warming" if warming(request) else "ok", "version": __version__, "workers": pool.size,
            "busy": pool.busy, "admitted": pool.admitted, "capacity": pool.size + pool.queue_size,
            "workers_replaced": pool.replaced, "cache_entries": len(cache), "cache_hits": cache.hits,
            "cache_misses": cache.misses}


@router.get("/meta", response_model=MetaOut)
def meta() -> dict:
    """Every range, default, limit and vocabulary of the requests, and the Rancho phases: a client copies none."""
    return _META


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


@router.get("/references/{ref_id}", response_model=ReferenceOut,
            responses={404: {"model": ErrorOut}, 422: {"model": ErrorOut}})
async def reference(ref_id: str, settings: SettingsDep,
                    hip: Literal[HIP_OPTIONS] = Query("flexion", description="hip as flexion or thigh inclination"),
                    side: Literal[NORM_SIDES] = Query("both", description="both sides averaged per subject, or one leg")) -> dict:
    """One reference dataset's curves: mean, SD and n per sample, units, conventions, provenance."""
    known = [r["id"] for r in await run_in_threadpool(list_norms, settings.data_dir)]
    if ref_id not in known:
        raise FieldHTTPException(404, "ref_id", f"unknown reference {ref_id!r}; available: {', '.join(known)}")
    ref = await requested_norms(ref_id, settings.data_dir, hip, side)
    curves: dict[str, dict] = {}
    for (joint, quantity), c in ref.curves.items():
        curves.setdefault(quantity, {})[joint] = {**curve_json(c), "n": c.n.tolist()}
    return {"id": ref.id, "title": ref.title, "group": ref.group, "population": ref.population,
            "condition": ref.condition, "description": ref.description, "n": ref.n, "source": ref.source,
            "licence": ref.licence, "side": ref.side, "hip": ref.hip, "percent": ref.percent.tolist(),
            "subjects": len(ref.subject_ids), "curves": curves}
