"""JSON-ready summaries of simulation results (plain floats, lists and strings; no NaN)."""

from __future__ import annotations

from dataclasses import asdict, fields
from functools import lru_cache

import numpy as np

from pathogait.clinical.cycle import ANGLES, MOMENTS, LegCycle
from pathogait.clinical.norms import load_norms
from pathogait.clinical.scores import scale_moments
from pathogait.control.constraints import GaitParameters
from pathogait.engine.results import SimulationResult, StepSummary

_STEP_FIELDS = tuple(f.name for f in fields(StepSummary))


def gait_dict(gait: GaitParameters) -> dict:
    """The gait parameters with the step-length reading spelled out."""
    out = asdict(gait)
    out["step_length_reading"] = gait.step_length_reading.value
    out["touchdown_separation_m"] = gait.touchdown_separation_m
    out["parabola_c1_per_m"] = gait.parabola_c1
    return out


def steady_state(result: SimulationResult) -> dict:
    """Step period, cadence, speed and step length from the last (up to two) steps: one period-2 orbit."""
    last = result.steps[-2:]
    if not last:
        return {"step_period_s": None, "cadence_steps_per_min": None, "speed_m_s": None, "step_length_m": None}
    period = float(np.mean([s.duration_s for s in last]))
    length = float(np.mean([s.step_length_m for s in last]))
    return {
        "step_period_s": period,
        "cadence_steps_per_min": 60.0 / period,
        "speed_m_s": length / period,
        "step_length_m": length,
    }


def simulation_summary(result: SimulationResult) -> dict:
    """Status, failure, per-step summaries and steady-state figures of a walk."""
    failure = None if result.failure is None else asdict(result.failure)
    return {
        "status": result.status.value,
        "message": result.message,
        "converged": result.converged,
        "period_steps": result.period,
        "failure": failure,
        "gait": gait_dict(result.gait),
        **steady_state(result),
        "steps": [_step_dict(s) for s in result.steps],
    }


def _step_dict(step: StepSummary) -> dict:
    """A step's fields as a dict: asdict's, without its deep copy (they are numbers, strings and tuples)."""
    return {name: getattr(step, name) for name in _STEP_FIELDS}


def cycle_curves(cycle: LegCycle) -> dict:
    """The six clinical curves of a leg cycle as lists (101 samples each)."""
    return {key: cycle.curves[key].tolist() for key in ANGLES + MOMENTS}



def phase_list(phases: dict) -> list[dict]:
    """Phases as a list of {name, start_pct, end_pct}."""
    return [{"name": name, "start_pct": float(a), "end_pct": float(b)} for name, (a, b) in phases.items()]



@lru_cache(maxsize=32)
def norms_block(ref_id: str, data_dir, hip: str, body_mass_kg: float) -> dict:
    """A result's ``reference_curves``: the reference's description and curves as JSON-ready lists (None where
    there is no data), moments scaled to ``body_mass_kg``. Cached and shared between results: do not mutate."""
    reference = load_norms(ref_id, data_dir, hip=hip)
    return {"id": reference.id, "title": reference.title, "group": reference.group,
            "population": reference.population, "n": reference.n,
            **_norms_curves(scale_moments(reference, body_mass_kg))}


def curve_json(curve) -> dict:
    """A reference curve's mean and SD per sample (a sample no subject covers is null), unit and convention."""
    return {"mean": [None if np.isnan(v) else float(v) for v in curve.mean],
            "sd": [None if np.isnan(v) else float(v) for v in curve.sd],
            "unit": curve.unit, "convention": curve.convention}


def _norms_curves(reference) -> dict:
    out = {}
    for (joint, quantity), curve in reference.curves.items():
        out.setdefault(quantity, {})[joint] = curve_json(curve)
    return out
