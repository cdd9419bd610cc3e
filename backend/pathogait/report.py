"""JSON-ready summaries of simulation results (plain floats, lists and strings; no NaN)."""

from __future__ import annotations

from dataclasses import asdict

import numpy as np

from .gaits import GaitParameters
from .simulate import SimulationResult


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
        "steps": [asdict(s) for s in result.steps],
    }
