"""Spatiotemporal parameters of a gait cycle (step and stride times and lengths, cadence, speed, stance)."""

from __future__ import annotations

from pathogait.clinical.cycle import LegCycle
from pathogait.engine.results import SimulationResult


def spatiotemporal(result: SimulationResult, cycle: LegCycle) -> dict[str, float]:
    """Step and stride time (s), cadence (steps/min), step and stride length (m), speed (m/s), stance (%)."""
    a, b = (result.steps[k] for k in cycle.steps)
    stride = cycle.duration_s
    return {
        "step_time_s": stride / 2,
        "stance_step_time_s": a.duration_s,
        "swing_step_time_s": b.duration_s,
        "stride_time_s": stride,
        "cadence_steps_per_min": 120.0 / stride,
        "step_length_m": (a.step_length_m + b.step_length_m) / 2,
        "stride_length_m": a.step_length_m + b.step_length_m,
        "speed_m_s": (a.step_length_m + b.step_length_m) / stride,
        "stance_pct": cycle.toe_off_pct,
    }
